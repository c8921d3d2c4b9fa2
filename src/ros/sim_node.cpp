/// @file sim_node.cpp
/// @brief The `sim` node: a MuJoCo task stepped in (or faster than) real time, with State,
///        tf2 and marker output.
#include "treward/ros/sim_node.h"
#include "treward/ros/paths.h"
#include "treward/ros/params.h"

#include <sys/stat.h>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/JointState.h>
#include <treward/State.h>

#include "treward/ros/body_transforms.h"

namespace treward::rosio {
namespace {

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

SimNodeParams SimNode::loadParams(const ::ros::NodeHandle& pnh) {
  ParamReader r(pnh, "sim");
  SimNodeParams p;
  p.task = r.getString("task", p.task);
  p.config = r.getPath("config", p.config);
  try {
    p.task = resolveNodeTask(p.task, p.config).name;
  } catch (const std::exception& e) {
    r.fail(p.config.empty() ? "task" : "config", std::string("is invalid: ") + e.what());
  }
  p.rate = r.getDouble("rate", p.rate);  // < 0 real time, 0 as fast as possible
  if (p.rate < 0) p.rate = -1.0;         // real time, resolved to 1/dt by the constructor
  p.policy = r.getPath("policy", p.policy);
  p.action_mode = r.getChoice("action_mode", p.action_mode, {"random", "zero"});
  p.reload_policy = r.getBool("reload_policy", p.reload_policy);
  if (!p.policy.empty() && !p.reload_policy) {
    struct stat st {};
    if (::stat(p.policy.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      r.fail("policy", "= '" + p.policy + "' is not a readable file");
  }
  p.seed = r.getInt("seed", p.seed, 0);
  p.episodes = r.getInt("episodes", p.episodes, 0);  // 0 = for ever
  p.terminate_when_unhealthy = r.getBool("terminate_when_unhealthy", p.terminate_when_unhealthy);
  p.max_episode_steps = r.getInt("max_episode_steps", p.max_episode_steps, -1);
  p.viz_rate = r.getDouble("viz_rate", p.viz_rate, 0.0);  // 0 = every step
  p.world_frame = r.getString("world_frame", p.world_frame, /*required=*/true);
  p.stamps = r.getChoice("stamps", p.stamps, {"wall", "sim"});
  p.episode_gap = r.getDouble("episode_gap", p.episode_gap, 0.0);
  p.joint_states_topic = r.getString("joint_states_topic", p.joint_states_topic);
  r.warnUnread();
  return p;
}

SimNode::SimNode(::ros::NodeHandle& nh, ::ros::NodeHandle& pnh) : params_(loadParams(pnh)) {
  sim::EnvOptions opts;
  opts.terminate_when_unhealthy = params_.terminate_when_unhealthy;
  opts.max_episode_steps = params_.max_episode_steps;
  task_ = sim::Task::make(params_.task, opts);
  maybeLoadPolicy();
  if (params_.rate < 0) params_.rate = 1.0 / task_->dt();  // real time
  frames_ = bodyFrameNames(task_->model(), params_.world_frame);
  obs_.assign(task_->obsDim(), 0.0);
  action_.assign(task_->actDim(), 0.0);
  action_rng_.seed(static_cast<uint64_t>(params_.seed));

  state_pub_ = nh.advertise<treward::State>("state", 100);
  if (!params_.joint_states_topic.empty())
    joint_state_pub_ = nh.advertise<sensor_msgs::JointState>(params_.joint_states_topic, 100);
  start_ = ::ros::Time::now();
  marker_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, /*latch=*/true);
  const std::string actions =
      policy_ ? "policy " + params_.policy + " (deterministic)" : params_.action_mode;
  ROS_INFO("sim: task %s (obs %d, act %d, dt %.3f s), rate %s, actions %s, seed %d, episodes %d",
           sim::taskDisplayName(params_.task).c_str(), task_->obsDim(), task_->actDim(), task_->dt(),
           params_.rate > 0 ? (str(params_.rate) + " Hz").c_str() : "as fast as possible",
           actions.c_str(), params_.seed, params_.episodes);
  resetEpisode();
  publishMarkers();
}

void SimNode::maybeLoadPolicy() {
  if (params_.policy.empty()) return;
  struct stat st {};
  if (::stat(params_.policy.c_str(), &st) != 0) return;  // not there (yet): keep what we have
  const long long mtime = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  if (mtime == policy_mtime_ns_) return;
  try {
    auto p = std::make_unique<rl::Policy>(rl::Policy::load(params_.policy));
    if (p->obsDim() != task_->obsDim() || p->actDim() != task_->actDim()) {
      throw std::invalid_argument("sim node: policy file '" + params_.policy + "' is for obs " +
                                  std::to_string(p->obsDim()) + " / act " +
                                  std::to_string(p->actDim()) + " but task " + params_.task +
                                  " has obs " + std::to_string(task_->obsDim()) + " / act " +
                                  std::to_string(task_->actDim()));
    }
    policy_ = std::move(p);
    policy_mtime_ns_ = mtime;
    if (params_.reload_policy) ROS_INFO("sim: loaded policy %s", params_.policy.c_str());
  } catch (const std::exception& e) {
    if (!params_.reload_policy) throw;
    policy_mtime_ns_ = mtime;  // do not retry the same broken file every episode
    ROS_WARN("sim: cannot load policy %s (keeping the previous actions): %s", params_.policy.c_str(), e.what());
  }
}

void SimNode::resetEpisode() {
  if (params_.reload_policy) maybeLoadPolicy();
  task_->reset(static_cast<uint64_t>(params_.seed) + episode_, obs_.data());
  step_ = 0;
  episode_over_ = false;
  if (episode_ > 0) {
    if (params_.stamps == "sim") sim_clock_ += params_.episode_gap;
    else if (params_.episode_gap > 0) ::ros::WallDuration(params_.episode_gap).sleep();
  }
  const ::ros::Time now = stamp();
  publishState(now);
  publishJointStates(now);
  publishTf(now);
}

::ros::Time SimNode::stamp() const {
  if (params_.stamps == "sim") return start_ + ::ros::Duration(sim_clock_);
  return ::ros::Time::now();
}

void SimNode::publishJointStates(const ::ros::Time& stamp) {
  if (params_.joint_states_topic.empty()) return;
  const mjModel* m = task_->model();
  const mjData* d = task_->data();
  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  for (int j : task_->jointStateJoints()) {
    const char* n = mj_id2name(m, mjOBJ_JOINT, j);
    js.name.emplace_back(n ? n : "joint" + std::to_string(j));
    js.position.push_back(d->qpos[m->jnt_qposadr[j]]);
    js.velocity.push_back(d->qvel[m->jnt_dofadr[j]]);
  }
  joint_state_pub_.publish(js);
}

void SimNode::chooseAction() {
  if (policy_) {
    policy_->act(obs_.data(), action_.data());  // deterministic: tanh(mean), scaled
    return;
  }
  if (params_.action_mode == "zero") {
    std::fill(action_.begin(), action_.end(), 0.0);
    return;
  }
  const auto& lo = task_->actionLow();
  const auto& hi = task_->actionHigh();
  for (size_t a = 0; a < action_.size(); ++a) {
    const double u = static_cast<double>(action_rng_() >> 11) * 0x1.0p-53;
    action_[a] = lo[a] + (hi[a] - lo[a]) * u;
  }
}

bool SimNode::stepOnce() {
  if (episode_over_) {
    ++episode_;
    if (params_.episodes > 0 && episode_ >= static_cast<uint32_t>(params_.episodes)) return false;
    resetEpisode();
    return true;
  }
  chooseAction();
  const sim::StepInfo info = task_->step(action_.data(), obs_.data());
  ++step_;
  sim_clock_ += task_->dt();
  episode_over_ = info.terminated || info.truncated;
  const ::ros::Time now = stamp();
  publishState(now);
  publishJointStates(now);
  publishTf(now);
  if (episode_over_) {
    ROS_DEBUG("sim: episode %u ended after %u steps (%s)", episode_, step_,
              info.terminated ? "terminated" : "truncated");
  }
  if ((::ros::WallTime::now() - last_markers_).toSec() >= 1.0) publishMarkers();
  return true;
}

void SimNode::spin() {
  std::unique_ptr<::ros::WallRate> rate;
  if (params_.rate > 0) rate = std::make_unique<::ros::WallRate>(params_.rate);
  while (::ros::ok()) {
    if (!stepOnce()) {
      ROS_INFO("sim: %d episodes done", params_.episodes);
      break;
    }
    ::ros::spinOnce();
    if (rate) rate->sleep();
  }
}

void SimNode::publishState(const ::ros::Time& stamp) {
  treward::State msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = params_.world_frame;
  msg.episode = episode_;
  msg.step = step_;
  msg.data = obs_;
  state_pub_.publish(msg);
}

void SimNode::publishTf(const ::ros::Time& stamp) {
  const ::ros::WallTime now = ::ros::WallTime::now();
  if (params_.viz_rate > 0 && step_ != 0 && (now - last_tf_).toSec() < 1.0 / params_.viz_rate) {
    return;
  }
  last_tf_ = now;
  // Poses of the current state (data() holds those before the last substep).
  bodyTransforms(task_->model(), task_->kinematics(), frames_, stamp, tf_msgs_);
  tf_.sendTransform(tf_msgs_);
}

void SimNode::publishMarkers() {
  last_markers_ = ::ros::WallTime::now();
  marker_pub_.publish(buildMarkers());
}

visualization_msgs::MarkerArray SimNode::buildMarkers() const {
  using visualization_msgs::Marker;
  const mjModel* m = task_->model();
  visualization_msgs::MarkerArray arr;
  auto base = [&](int g, int sub) {
    Marker mk;
    mk.header.frame_id = frames_[m->geom_bodyid[g]];
    mk.header.stamp = ::ros::Time(0);  // latest available transform
    mk.ns = sim::taskDisplayName(params_.task);
    mk.id = 3 * g + sub;
    mk.action = Marker::ADD;
    mk.frame_locked = true;
    mk.pose.position.x = m->geom_pos[3 * g];
    mk.pose.position.y = m->geom_pos[3 * g + 1];
    mk.pose.position.z = m->geom_pos[3 * g + 2];
    mk.pose.orientation.w = m->geom_quat[4 * g];
    mk.pose.orientation.x = m->geom_quat[4 * g + 1];
    mk.pose.orientation.y = m->geom_quat[4 * g + 2];
    mk.pose.orientation.z = m->geom_quat[4 * g + 3];
    mk.color.r = m->geom_rgba[4 * g];
    mk.color.g = m->geom_rgba[4 * g + 1];
    mk.color.b = m->geom_rgba[4 * g + 2];
    mk.color.a = m->geom_rgba[4 * g + 3];
    return mk;
  };
  for (int g = 0; g < m->ngeom; ++g) {
    const double* s = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_PLANE: {
        Marker mk = base(g, 0);
        mk.type = Marker::CUBE;
        // An infinite plane; draw its rendering extent, capped to keep RViz's view sensible.
        mk.scale.x = 2 * std::min(s[0] > 0 ? s[0] : 10.0, 10.0);
        mk.scale.y = 2 * std::min(s[1] > 0 ? s[1] : 10.0, 10.0);
        mk.scale.z = 0.002;
        mk.pose.position.z -= 0.001;
        arr.markers.push_back(mk);
        break;
      }
      case mjGEOM_SPHERE: {
        Marker mk = base(g, 0);
        mk.type = Marker::SPHERE;
        mk.scale.x = mk.scale.y = mk.scale.z = 2 * s[0];
        arr.markers.push_back(mk);
        break;
      }
      case mjGEOM_ELLIPSOID: {
        Marker mk = base(g, 0);
        mk.type = Marker::SPHERE;
        mk.scale.x = 2 * s[0];
        mk.scale.y = 2 * s[1];
        mk.scale.z = 2 * s[2];
        arr.markers.push_back(mk);
        break;
      }
      case mjGEOM_BOX: {
        Marker mk = base(g, 0);
        mk.type = Marker::CUBE;
        mk.scale.x = 2 * s[0];
        mk.scale.y = 2 * s[1];
        mk.scale.z = 2 * s[2];
        arr.markers.push_back(mk);
        break;
      }
      case mjGEOM_CYLINDER:
      case mjGEOM_CAPSULE: {
        Marker cyl = base(g, 0);
        cyl.type = Marker::CYLINDER;  // along the geom's local z, like MuJoCo
        cyl.scale.x = cyl.scale.y = 2 * s[0];
        cyl.scale.z = 2 * s[1];
        arr.markers.push_back(cyl);
        if (m->geom_type[g] == mjGEOM_CAPSULE) {
          // End caps: spheres at +-half-length along the geom's z axis (in the body frame).
          mjtNum axis[3];
          const mjtNum z[3] = {0, 0, 1};
          mju_rotVecQuat(axis, z, m->geom_quat + 4 * g);
          for (int k = 0; k < 2; ++k) {
            Marker cap = base(g, 1 + k);
            cap.type = Marker::SPHERE;
            cap.scale.x = cap.scale.y = cap.scale.z = 2 * s[0];
            const double sign = k == 0 ? 1.0 : -1.0;
            cap.pose.position.x += sign * s[1] * axis[0];
            cap.pose.position.y += sign * s[1] * axis[1];
            cap.pose.position.z += sign * s[1] * axis[2];
            arr.markers.push_back(cap);
          }
        }
        break;
      }
      default:
        break;  // meshes, height fields: not drawn
    }
  }
  return arr;
}

}  // namespace treward::rosio
