/// @file robot_bag.cpp
/// @brief A robot's own bag (JointState + tf / Odometry) onto a task's model, by name.
#include "treward/ros/robot_bag.h"
#include "treward/ros/robot_state.h"

#include "treward/core/episodes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "treward/core/strings.h"
#include "treward/sim/task.h"

namespace treward::rosio {
namespace {

std::string fmt(double v) { return core::formatNumber(v, 6); }

}  // namespace

TrajectorySet readRobotTrajectories(const std::string& bag_path, const std::string& task_name,
                                    const RobotBagOptions& options, std::string* warning) {
  if (warning) warning->clear();
  RobotStateMapper mapper(task_name);
  const sim::Task& task = mapper.task();
  const sim::RobotSpec& spec = task.spec();
  const sim::BagMapping& map = spec.bag;
  const std::string where = bag_path + ": topic " + map.joint_states;

  rosbag::Bag bag;
  openBag(bag, bag_path);
  const std::vector<BagTopic> topics = listTopics(bag_path);
  auto topicType = [&](const std::string& t) -> std::string {
    for (const auto& b : topics)
      if (b.topic == t) return b.datatype;
    return "";
  };
  const std::string js_type = topicType(map.joint_states);
  if (js_type.empty())
    throw std::runtime_error(bag_path + ": no topic " + map.joint_states + " (robot.bag.joint_states of " +
                             spec.task_file + "); the bag's topics:\n" + describeTopics(topics));
  if (js_type != "sensor_msgs/JointState")
    throw std::runtime_error(where + " has type " + js_type + ", not sensor_msgs/JointState");
  const bool base_from_tf = !map.base_child.empty();
  if (!map.odometry.empty()) {
    const std::string t = topicType(map.odometry);
    if (t.empty())
      throw std::runtime_error(bag_path + ": no topic " + map.odometry + " (robot.bag.odometry of " + spec.task_file +
                               "); the bag's topics:\n" + describeTopics(topics));
    if (t != "nav_msgs/Odometry")
      throw std::runtime_error(bag_path + ": topic " + map.odometry + " has type " + t + ", not nav_msgs/Odometry");
  }
  std::string pose_type;
  if (!map.base_pose.empty()) {
    pose_type = topicType(map.base_pose);
    if (pose_type.empty())
      throw std::runtime_error(bag_path + ": no topic " + map.base_pose + " (robot.bag.base_pose of " + spec.task_file +
                               "); the bag's topics:\n" + describeTopics(topics));
    if (pose_type != "geometry_msgs/PoseStamped" && pose_type != "geometry_msgs/TransformStamped")
      throw std::runtime_error(bag_path + ": topic " + map.base_pose + " has type " + pose_type +
                               ", not geometry_msgs/PoseStamped or geometry_msgs/TransformStamped");
  }

  // The first message decides the name mapping; every problem is named at once.
  {
    rosbag::View view(bag, rosbag::TopicQuery(map.joint_states));
    for (const rosbag::MessageInstance& mi : view) {
      const auto js = mi.instantiate<sensor_msgs::JointState>();
      mapper.bind(js ? js->name : std::vector<std::string>{}, where);
      break;
    }
  }

  // Base poses: a tf buffer of the whole bag, or the odometry messages.
  std::unique_ptr<tf2::BufferCore> tf;
  std::vector<double> base_stamps;  // stamps of the base frame's own /tf messages
  std::vector<std::pair<double, BasePose>> odom;
  if (mapper.needsBasePose() && base_from_tf) {
    if (topicType("/tf").empty() && topicType("/tf_static").empty())
      throw std::runtime_error(bag_path + ": no /tf or /tf_static topic, but robot.bag.base_frames (" +
                               map.base_parent + " -> " + map.base_child + ") asks for the base pose from tf; "
                               "record /tf too (rosbag record /joint_states /tf)");
    // Keep every transform of the bag: stamps may span more than the recording (sim stamps).
    tf = std::make_unique<tf2::BufferCore>(ros::Duration(1.0e9));
    for (const char* topic : {"/tf", "/tf_static"}) {
      if (topicType(topic).empty()) continue;
      rosbag::View view(bag, rosbag::TopicQuery(topic));
      for (const rosbag::MessageInstance& mi : view) {
        const auto msg = mi.instantiate<tf2_msgs::TFMessage>();
        if (!msg) throw std::runtime_error(bag_path + ": topic " + topic + " is not tf2_msgs/TFMessage");
        for (const auto& t : msg->transforms) {
          tf->setTransform(t, "bag", std::string(topic) == "/tf_static");
          if (std::string(topic) == "/tf" && t.child_frame_id == map.base_child) base_stamps.push_back(t.header.stamp.toSec());
        }
      }
    }
    std::sort(base_stamps.begin(), base_stamps.end());
  } else if (mapper.needsBasePose() && !map.base_pose.empty()) {
    // A motion-capture pose: the message nearest in time, as for odometry (no twist).
    rosbag::View view(bag, rosbag::TopicQuery(map.base_pose));
    for (const rosbag::MessageInstance& mi : view) {
      if (pose_type == "geometry_msgs/PoseStamped") {
        const auto p = mi.instantiate<geometry_msgs::PoseStamped>();
        if (p) odom.emplace_back(p->header.stamp.isZero() ? mi.getTime().toSec() : p->header.stamp.toSec(), fromPose(*p));
      } else {
        const auto t = mi.instantiate<geometry_msgs::TransformStamped>();
        if (t) odom.emplace_back(t->header.stamp.isZero() ? mi.getTime().toSec() : t->header.stamp.toSec(), fromTransform(*t));
      }
    }
    std::sort(odom.begin(), odom.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (odom.empty()) throw std::runtime_error(bag_path + ": topic " + map.base_pose + " has no messages");
  } else if (mapper.needsBasePose()) {
    rosbag::View view(bag, rosbag::TopicQuery(map.odometry));
    for (const rosbag::MessageInstance& mi : view) {
      const auto o = mi.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      odom.emplace_back(o->header.stamp.isZero() ? mi.getTime().toSec() : o->header.stamp.toSec(), fromOdometry(*o));
    }
    std::sort(odom.begin(), odom.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (odom.empty()) throw std::runtime_error(bag_path + ": topic " + map.odometry + " has no messages");
  }
  // A base pose is interpolated only between transforms close to the stamp: within two control
  // periods on each side (tf2 would interpolate across an episode gap or a lost stretch).
  const double near = 2.0 * task.dt();
  auto poseAt = [&](const ros::Time& stamp, std::size_t message) {
    const std::string at = where + ": message " + std::to_string(message) + " (stamp " + fmt(stamp.toSec()) + " s)";
    if (tf) {
      if (!base_stamps.empty()) {
        const double t = stamp.toSec();
        const auto hi = std::lower_bound(base_stamps.begin(), base_stamps.end(), t - 1e-9);
        const bool after = hi != base_stamps.end() && *hi - t <= near;
        const bool before = (hi != base_stamps.end() && std::abs(*hi - t) <= 1e-9) ||
                            (hi != base_stamps.begin() && t - *std::prev(hi) <= near);
        if (!after || !before)
          throw std::runtime_error(at + ": no transform " + map.base_parent + " -> " + map.base_child +
                                   " within " + fmt(near) + " s " + (after ? "before" : "after") +
                                   " it in the bag's tf (a lost tf message, or the end of an episode)");
      }
      try {
        return fromTransform(tf->lookupTransform(map.base_parent, map.base_child, stamp));
      } catch (const tf2::TransformException& e) {
        throw std::runtime_error(at + ": no transform " + map.base_parent + " -> " + map.base_child +
                                 " in the bag's tf at that time: " + e.what());
      }
    }
    // Odometry: the message nearest in time, within two control periods.
    const double t = stamp.toSec();
    auto it = std::lower_bound(odom.begin(), odom.end(), t, [](const auto& a, double v) { return a.first < v; });
    if (it == odom.end() || (it != odom.begin() && std::abs(std::prev(it)->first - t) < std::abs(it->first - t)))
      it = std::prev(it);
    if (std::abs(it->first - t) > near)
      throw std::runtime_error(at + ": no " + (map.base_pose.empty() ? "odometry on " + map.odometry
                                                                     : "base pose on " + map.base_pose) +
                               " within " + fmt(near) + " s of it");
    return it->second;
  };

  // Every joint-state message as a model state.
  // A message whose stamp has no base transform (tf lost in recording, or starting later than
  // the joint states) is left out; the bag fails only when more than a tenth of them are.
  std::vector<RobotSample> samples;
  std::size_t index = 0, no_pose = 0;
  std::string first_no_pose;
  {
    rosbag::View view(bag, rosbag::TopicQuery(map.joint_states));
    for (const rosbag::MessageInstance& mi : view) {
      const std::string at = where + ": message " + std::to_string(index);
      const auto js = mi.instantiate<sensor_msgs::JointState>();
      if (!js) throw std::runtime_error(at + " cannot be read as sensor_msgs/JointState");
      const ros::Time stamp = js->header.stamp.isZero() ? mi.getTime() : js->header.stamp;
      BasePose pose;
      if (mapper.needsBasePose()) {
        try {
          pose = poseAt(stamp, index);
        } catch (const std::runtime_error& e) {
          if (no_pose++ == 0) first_no_pose = e.what();
          ++index;
          continue;
        }
      }
      samples.push_back(mapper.map(*js, mapper.needsBasePose() ? &pose : nullptr, stamp.toSec(), at));
      ++index;
    }
  }
  if (index == 0) throw std::runtime_error(where + " has no messages");
  if (no_pose * 10 > index)
    throw std::runtime_error(std::to_string(no_pose) + " of " + std::to_string(index) +
                             " joint-state messages have no base transform at their stamp; the first: " + first_no_pose);
  std::string notes = mapper.ignoredWarning();
  if (no_pose > 0)
    notes += (notes.empty() ? "" : "; ") + std::to_string(no_pose) + " of " + std::to_string(index) +
            " joint-state messages had no base transform at their stamp and were left out (the first: " +
            first_no_pose + ")";
  const double dt = task.dt();
  const int od = task.obsDim();

  // Split into trajectories.
  const double gap = options.time_gap > 0 ? options.time_gap : 10 * dt;
  std::vector<core::StateSample> times(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) times[i].time = samples[i].t;
  core::SplitRule rule;
  rule.time_gap = gap;
  rule.split_when_time_goes_back = true;
  const std::vector<std::size_t> starts = core::episodeStarts(times, rule);
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  for (std::size_t k = 0; k < starts.size(); ++k)
    spans.emplace_back(starts[k], k + 1 < starts.size() ? starts[k + 1] : samples.size());
  if (options.max_trajectories > 0 && spans.size() > options.max_trajectories) spans.resize(options.max_trajectories);

  for (const auto& [s0, s1] : spans)
    for (std::size_t i = s0 + 1; i < s1; ++i) mapper.unwrap(samples[i - 1], samples[i]);

  // Each trajectory's rate (the median period: jitter does not move it) against the control
  // rate; a driver may change its rate between recordings, so each is resampled on its own.
  std::vector<bool> resampled(spans.size(), false);
  std::map<std::string, std::vector<std::size_t>> by_rate;  // "10" Hz -> trajectories resampled
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const auto [s0, s1] = spans[k];
    std::vector<double> periods;
    for (std::size_t i = s0 + 1; i < s1; ++i) periods.push_back(samples[i].t - samples[i - 1].t);
    if (periods.empty()) continue;
    std::nth_element(periods.begin(), periods.begin() + periods.size() / 2, periods.end());
    const double period = periods[periods.size() / 2];
    resampled[k] = period > 0 && std::abs(period - dt) > 0.05 * dt;
    if (resampled[k]) by_rate[core::formatNumber(1.0 / period, 3)].push_back(k);  // 3 digits: jitter
  }
  if (warning) *warning = notes;
  if (!by_rate.empty() && warning) {
    std::string rates;
    for (const auto& [hz, ks] : by_rate) {
      std::string which;
      if (ks.size() == spans.size()) which = "every trajectory";
      else {
        which = ks.size() == 1 ? "trajectory " : "trajectories ";
        for (std::size_t n = 0; n < ks.size() && n < 5; ++n) which += (n ? ", " : "") + std::to_string(ks[n]);
        if (ks.size() > 5) which += ", ...";
      }
      rates += (rates.empty() ? "" : ", ") + hz + " Hz (" + which + ")";
    }
    *warning += (warning->empty() ? "" : "; ") + where + ": the bag's rate " + rates + " differs from the control rate of " +
                spec.name + " (" + fmt(1.0 / dt) + " Hz): those states were resampled to the control rate";
  }

  TrajectorySet out;
  out.topic = map.joint_states;
  out.datatype = js_type;
  out.type = InputType::JointState;
  out.stamp_source = StampSource::Header;
  out.state_names = task.stateNames();
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const auto [s0, s1] = spans[k];
    const bool resample = resampled[k];
    // Velocities the messages did not give: differences of positions (backward; forward at the start).
    for (std::size_t i = s0; i < s1; ++i) {
      const std::size_t a = i > s0 ? i - 1 : i, c = i > s0 ? i : std::min(i + 1, s1 - 1);
      mapper.fillVelocities(samples[a], samples[c], samples[i]);
    }
    std::vector<double> times;
    if (resample) {
      for (double t = samples[s0].t; t <= samples[s1 - 1].t + 1e-9; t += dt) times.push_back(t);
    } else {
      for (std::size_t i = s0; i < s1; ++i) times.push_back(samples[i].t);
    }
    StateTrajectory traj(static_cast<Eigen::Index>(times.size()), od);
    std::size_t i = s0;
    for (std::size_t r = 0; r < times.size(); ++r) {
      const double t = times[r];
      if (!resample) {
        mapper.observe(samples[s0 + r], traj.row(static_cast<Eigen::Index>(r)).data());
        continue;
      }
      while (i + 1 < s1 && samples[i + 1].t < t) ++i;
      const std::size_t j = std::min(i + 1, s1 - 1);
      const double span = samples[j].t - samples[i].t;
      const double u = span > 0 ? std::clamp((t - samples[i].t) / span, 0.0, 1.0) : 0.0;
      RobotSample x = samples[i];
      for (std::size_t q = 0; q < x.qpos.size(); ++q) x.qpos[q] = (1 - u) * samples[i].qpos[q] + u * samples[j].qpos[q];
      for (std::size_t v = 0; v < x.qvel.size(); ++v) x.qvel[v] = (1 - u) * samples[i].qvel[v] + u * samples[j].qvel[v];
      mapper.observe(x, traj.row(static_cast<Eigen::Index>(r)).data());
    }
    out.trajectories.push_back(std::move(traj));
    out.episode_ids.push_back(-1);
    out.start_times.push_back(samples[s0].t);
    out.messages_read += s1 - s0;
  }
  if (options.min_trajectories > 0 && out.trajectories.size() < options.min_trajectories)
    throw std::runtime_error(where + ": found " + std::to_string(out.trajectories.size()) +
                             " trajectories (split on gaps over " + fmt(gap) + " s), at least " +
                             std::to_string(options.min_trajectories) + " are needed");
  return out;
}

}  // namespace treward::rosio
