/// @file robot_state.cpp
/// @brief JointState + base pose onto a task's model state, by name.
#include "treward/ros/robot_state.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "treward/core/strings.h"

namespace treward::rosio {
namespace {

void quatMul(const double* a, const double* b, double* out) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

void rotate(const double* q, const double* v, double* out) {
  mjtNum qq[4] = {q[0], q[1], q[2], q[3]}, vv[3] = {v[0], v[1], v[2]}, r[3];
  mju_rotVecQuat(r, vv, qq);
  for (int k = 0; k < 3; ++k) out[k] = r[k];
}

std::string jointName(const mjModel* m, int j) {
  const char* n = mj_id2name(m, mjOBJ_JOINT, j);
  return n ? n : "joint" + std::to_string(j);
}

}  // namespace

BasePose fromTransform(const geometry_msgs::TransformStamped& ts) {
  BasePose p;
  p.p[0] = ts.transform.translation.x, p.p[1] = ts.transform.translation.y, p.p[2] = ts.transform.translation.z;
  p.q[0] = ts.transform.rotation.w, p.q[1] = ts.transform.rotation.x;
  p.q[2] = ts.transform.rotation.y, p.q[3] = ts.transform.rotation.z;
  return p;
}

BasePose fromPose(const geometry_msgs::PoseStamped& s) {
  geometry_msgs::TransformStamped t;
  t.transform.translation.x = s.pose.position.x, t.transform.translation.y = s.pose.position.y;
  t.transform.translation.z = s.pose.position.z;
  t.transform.rotation = s.pose.orientation;
  return fromTransform(t);
}

BasePose fromOdometry(const nav_msgs::Odometry& o) {
  BasePose p;
  p.p[0] = o.pose.pose.position.x, p.p[1] = o.pose.pose.position.y, p.p[2] = o.pose.pose.position.z;
  p.q[0] = o.pose.pose.orientation.w, p.q[1] = o.pose.pose.orientation.x;
  p.q[2] = o.pose.pose.orientation.y, p.q[3] = o.pose.pose.orientation.z;
  p.has_twist = true;
  p.v[0] = o.twist.twist.linear.x, p.v[1] = o.twist.twist.linear.y, p.v[2] = o.twist.twist.linear.z;
  p.w[0] = o.twist.twist.angular.x, p.w[1] = o.twist.twist.angular.y, p.w[2] = o.twist.twist.angular.z;
  return p;
}

RobotStateMapper::RobotStateMapper(const std::string& task) : task_(sim::Task::make(task)) {}

void RobotStateMapper::bind(const std::vector<std::string>& names, const std::string& where) {
  const mjModel* m = task_->model();
  const sim::RobotSpec& spec = task_->spec();
  const sim::BagMapping& map = spec.bag;
  std::vector<bool> observed_qpos(m->nq, false), observed_qvel(m->nv, false);
  for (int i : task_->observedQpos()) observed_qpos[i] = true;
  for (int i : task_->observedQvel()) observed_qvel[i] = true;
  auto observed = [&](int j) {
    const int nq = m->jnt_type[j] == mjJNT_FREE ? 7 : m->jnt_type[j] == mjJNT_BALL ? 4 : 1;
    const int nv = m->jnt_type[j] == mjJNT_FREE ? 6 : m->jnt_type[j] == mjJNT_BALL ? 3 : 1;
    for (int k = 0; k < nq; ++k)
      if (observed_qpos[m->jnt_qposadr[j] + k]) return true;
    for (int k = 0; k < nv; ++k)
      if (observed_qvel[m->jnt_dofadr[j] + k]) return true;
    return false;
  };
  std::vector<std::string> unknown, missing, base_missing;
  std::set<int> given;
  for (const auto& n : names) {
    if (std::find(map.ignore_joints.begin(), map.ignore_joints.end(), n) != map.ignore_joints.end()) continue;
    const int j = mj_name2id(m, mjOBJ_JOINT, n.c_str());
    if (j < 0 || (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)) unknown.push_back(n);
    else given.insert(j);
  }
  const std::vector<int>& base = task_->baseJoints();
  const bool base_source = !map.base_child.empty() || !map.odometry.empty() || !map.base_pose.empty();
  for (int j = 0; j < m->njnt; ++j) {
    if (given.count(j) || !observed(j)) continue;
    const bool is_base = std::find(base.begin(), base.end(), j) != base.end();
    if (is_base && base_source) continue;
    (is_base ? base_missing : missing).push_back(jointName(m, j));
  }
  ignored_warning_.clear();
  if (!unknown.empty())
    ignored_warning_ = where + ": joint names without a hinge or slide joint of that name in the model '" + spec.model +
                       "' are ignored: " + core::join(unknown) +
                       " (list them in robot.bag.ignore_joints of " + spec.task_file + " to say so and silence this)";
  if (!missing.empty() || !base_missing.empty()) {
    std::string msg = where + " does not map onto the model '" + spec.model + "' of " + spec.task_file + ":";
    if (!unknown.empty())
      msg += "\n  joint names without a hinge or slide joint of that name in the model (ignored): " + core::join(unknown);
    if (!missing.empty()) msg += "\n  observed joints of the model the joint states lack: " + core::join(missing);
    if (!base_missing.empty())
      msg += "\n  the base joints " + core::join(base_missing) +
             " are observed but no base pose is configured: give robot.bag.base_frames {parent, child}, "
             "robot.bag.odometry or robot.bag.base_pose (a motion-capture pose topic)";
    std::vector<std::string> jsj;
    for (int j : task_->jointStateJoints()) jsj.push_back(jointName(m, j));
    msg += "\n  (the model's joint-state joints: " + core::join(jsj) + "; the message's names: " +
           (names.empty() ? std::string("none") : core::join(names)) + ")";
    throw std::runtime_error(msg);
  }
  bound_.assign(given.begin(), given.end());

  solved_.clear();
  free_joint_ = -1;
  int hinges = 0;
  for (int j : base)
    if (!given.count(j)) solved_.push_back(j);
  for (int j : solved_) {
    if (m->jnt_type[j] == mjJNT_FREE) free_joint_ = j;
    if (m->jnt_type[j] == mjJNT_BALL)
      throw std::runtime_error(spec.task_file + ": the base joint '" + jointName(m, j) +
                               "' is a ball joint, which a base pose cannot be mapped onto (use a free joint)");
    if (m->jnt_type[j] == mjJNT_HINGE) {
      ++hinges;
      const double* pos = m->jnt_pos + 3 * j;
      if (std::abs(pos[0]) + std::abs(pos[1]) + std::abs(pos[2]) > 1e-9 || m->jnt_bodyid[j] != task_->baseBody())
        throw std::runtime_error(spec.task_file + ": the base hinge '" + jointName(m, j) +
                                 "' must sit at the origin of the base body for its angle to be read from the base pose");
    }
  }
  if (free_joint_ >= 0 && solved_.size() > 1)
    throw std::runtime_error(spec.task_file + ": a free base joint cannot be combined with other base joints");
  if (hinges > 1)
    throw std::runtime_error(spec.task_file + ": a base chain with more than one hinge cannot be read from a pose "
                             "(use a free joint, or publish those joints in the joint states)");
  need_pose_ = base_source && !solved_.empty();
  // Calibration at the reference configuration: base pose and joint axes at qpos0.
  task_->resetWithoutNoise(nullptr);
  const mjData* d0 = task_->data();
  const int bb = task_->baseBody();
  if (bb >= 0) {
    for (int k = 0; k < 3; ++k) p0_[k] = d0->xpos[3 * bb + k];
    for (int k = 0; k < 4; ++k) r0_[k] = d0->xquat[4 * bb + k];
  }
  axis_.clear();
  for (int j : solved_) axis_.push_back({d0->xaxis[3 * j], d0->xaxis[3 * j + 1], d0->xaxis[3 * j + 2]});
}

RobotSample RobotStateMapper::map(const sensor_msgs::JointState& js, const BasePose* pose, double t,
                                  const std::string& where) const {
  const mjModel* m = task_->model();
  RobotSample s;
  s.t = t;
  s.qpos.assign(m->qpos0, m->qpos0 + m->nq);
  s.qvel.assign(m->nv, 0.0);
  s.vel_known.assign(m->nv, false);
  if (js.position.size() != js.name.size())
    throw std::runtime_error(where + " has " + std::to_string(js.name.size()) + " names but " +
                             std::to_string(js.position.size()) + " positions");
  const bool has_vel = js.velocity.size() == js.name.size();
  std::size_t seen = 0;
  for (std::size_t k = 0; k < js.name.size(); ++k) {
    const int j = mj_name2id(m, mjOBJ_JOINT, js.name[k].c_str());
    if (j < 0 || !std::binary_search(bound_.begin(), bound_.end(), j)) continue;
    ++seen;
    if (!std::isfinite(js.position[k]) || (has_vel && !std::isfinite(js.velocity[k])))
      throw std::runtime_error(where + ": joint " + js.name[k] + " has a value that is not finite");
    s.qpos[m->jnt_qposadr[j]] = js.position[k];
    if (has_vel) {
      s.qvel[m->jnt_dofadr[j]] = js.velocity[k];
      s.vel_known[m->jnt_dofadr[j]] = true;
    }
  }
  if (seen < bound_.size()) {
    std::vector<std::string> lack;
    for (int j : bound_)
      if (std::find(js.name.begin(), js.name.end(), jointName(m, j)) == js.name.end()) lack.push_back(jointName(m, j));
    throw std::runtime_error(where + " lacks joint(s) " + core::join(lack) + " that the first message has");
  }
  if (need_pose_) {
    if (!pose) throw std::runtime_error(where + ": no base pose");
    const BasePose& p = *pose;
    if (free_joint_ >= 0) {
      const int qa = m->jnt_qposadr[free_joint_], va = m->jnt_dofadr[free_joint_];
      for (int k = 0; k < 3; ++k) s.qpos[qa + k] = p.p[k];
      for (int k = 0; k < 4; ++k) s.qpos[qa + 3 + k] = p.q[k];
      if (p.has_twist) {
        rotate(p.q, p.v, &s.qvel[va]);                            // world linear velocity
        for (int k = 0; k < 3; ++k) s.qvel[va + 3 + k] = p.w[k];  // body angular velocity
        for (int k = 0; k < 6; ++k) s.vel_known[va + k] = true;
      }
    } else {
      const double r0c[4] = {r0_[0], -r0_[1], -r0_[2], -r0_[3]};
      double rel[4], lv[3] = {0, 0, 0}, wv[3] = {0, 0, 0};
      quatMul(p.q, r0c, rel);
      if (p.has_twist) {
        rotate(p.q, p.v, lv);
        rotate(p.q, p.w, wv);
      }
      for (std::size_t i = 0; i < solved_.size(); ++i) {
        const int j = solved_[i];
        const auto& a = axis_[i];
        const int qa = m->jnt_qposadr[j], va = m->jnt_dofadr[j];
        if (m->jnt_type[j] == mjJNT_SLIDE) {
          s.qpos[qa] = m->qpos0[qa] + a[0] * (p.p[0] - p0_[0]) + a[1] * (p.p[1] - p0_[1]) + a[2] * (p.p[2] - p0_[2]);
          if (p.has_twist) s.qvel[va] = a[0] * lv[0] + a[1] * lv[1] + a[2] * lv[2];
        } else {
          s.qpos[qa] = m->qpos0[qa] + 2.0 * std::atan2(a[0] * rel[1] + a[1] * rel[2] + a[2] * rel[3], rel[0]);
          if (p.has_twist) s.qvel[va] = a[0] * wv[0] + a[1] * wv[1] + a[2] * wv[2];
        }
        if (p.has_twist) s.vel_known[va] = true;
      }
    }
  }
  for (double v : s.qpos)
    if (!std::isfinite(v)) throw std::runtime_error(where + ": a base pose value is not finite");
  return s;
}

void RobotStateMapper::unwrap(const RobotSample& prev, RobotSample& s) const {
  const mjModel* m = task_->model();
  for (int j : solved_)
    if (m->jnt_type[j] == mjJNT_HINGE) {
      const int qa = m->jnt_qposadr[j];
      s.qpos[qa] += 2 * M_PI * std::round((prev.qpos[qa] - s.qpos[qa]) / (2 * M_PI));
    }
}

void RobotStateMapper::fillVelocities(const RobotSample& a, const RobotSample& b, RobotSample& s) const {
  const mjModel* m = task_->model();
  const double h = b.t - a.t;
  std::vector<double> fd(m->nv, 0.0);
  if (h > 0) mj_differentiatePos(m, fd.data(), h, a.qpos.data(), b.qpos.data());
  for (int v = 0; v < m->nv; ++v)
    if (!s.vel_known[v]) s.qvel[v] = fd[v];
}

void RobotStateMapper::observe(const RobotSample& s, double* obs) {
  task_->setState(s.qpos.data(), s.qvel.data());  // normalises an interpolated quaternion
  task_->observe(obs);
}

}  // namespace treward::rosio
