#include "treward/ros/body_transforms.h"

namespace treward::rosio {

std::vector<std::string> bodyFrameNames(const mjModel* m, const std::string& world_frame) {
  std::vector<std::string> names(m->nbody);
  std::vector<int> children(m->nbody, 0);
  names[0] = world_frame;
  for (int b = 1; b < m->nbody; ++b) {
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    const int parent = m->body_parentid[b];
    ++children[parent];
    names[b] = (n && *n) ? std::string(n) : names[parent] + "_child" + std::to_string(children[parent]);
  }
  return names;
}

void bodyTransforms(const mjModel* m, const mjData* d, const std::vector<std::string>& frames,
                    const ros::Time& stamp, std::vector<geometry_msgs::TransformStamped>& out) {
  out.resize(m->nbody > 0 ? m->nbody - 1 : 0);
  for (int b = 1; b < m->nbody; ++b) {
    geometry_msgs::TransformStamped& t = out[b - 1];
    t.header.stamp = stamp;
    t.header.frame_id = frames[0];
    t.child_frame_id = frames[b];
    t.transform.translation.x = d->xpos[3 * b + 0];
    t.transform.translation.y = d->xpos[3 * b + 1];
    t.transform.translation.z = d->xpos[3 * b + 2];
    t.transform.rotation.w = d->xquat[4 * b + 0];
    t.transform.rotation.x = d->xquat[4 * b + 1];
    t.transform.rotation.y = d->xquat[4 * b + 2];
    t.transform.rotation.z = d->xquat[4 * b + 3];
  }
}

}  // namespace treward::rosio
