#include "treward/ros/robot_bag.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/robot.h"
#include "treward/sim/task.h"

#include "treward/core/strings.h"
#include "treward/io/task_file.h"

#include <cmath>
#include <algorithm>
#include <stdexcept>

namespace treward::rosio {
namespace {

bool hasTopic(const std::vector<BagTopic>& topics, const std::string& t) {
  return std::any_of(topics.begin(), topics.end(), [&](const BagTopic& b) { return b.topic == t; });
}

// The source's robot: the front end's, else its task's (sim::hasTaskFile(); none without a task
// file); a bad robot: section is reported.
std::shared_ptr<const sim::RobotSpec> robotOf(const DemoSource& source) {
  if (source.robot || !sim::hasTaskFile(source.task)) return source.robot;
  return sim::loadRobot(source.task);
}

// robot.health.demos: drop: the expert trajectories in which the task's robot becomes unhealthy
// leave the set (a demo that falls does not demonstrate the task, and the learner's episodes
// end at the same rule). Reported in d.warning; fewer than 3 left is an error.
void dropUnhealthyDemos(const DemoSource& source, const std::shared_ptr<const sim::RobotSpec>& robot, Demos& d) {
  if (!robot || !robot->drop_unhealthy_demos) return;
  const std::unique_ptr<sim::Task> task = sim::Task::make(robot);
  TrajectorySet& e = d.expert;
  if (static_cast<int>(e.dim()) != task->obsDim())
    throw std::runtime_error(source.bag + ": the expert states of " + e.topic + " have " + std::to_string(e.dim()) +
                             " dimensions but task " + source.task + "'s observation has " +
                             std::to_string(task->obsDim()) +
                             ": robot.health.demos: drop checks the task's health rule on its observation");
  std::vector<std::size_t> keep;
  std::vector<std::string> dropped;
  for (std::size_t i = 0; i < e.trajectories.size(); ++i) {
    const StateTrajectory& t = e.trajectories[i];
    Eigen::Index bad = -1;
    for (Eigen::Index r = 0; r < t.rows() && bad < 0; ++r)
      if (!task->isHealthyObservation(t.row(r).data())) bad = r;
    if (bad < 0) {
      keep.push_back(i);
    } else {
      const bool has_id = i < e.episode_ids.size() && e.episode_ids[i] >= 0;
      dropped.push_back((has_id ? "episode " + std::to_string(e.episode_ids[i]) : "trajectory " + std::to_string(i)) +
                        " (step " + std::to_string(bad) + ")");
    }
  }
  if (dropped.empty()) return;
  if (keep.size() < 3)
    throw std::runtime_error(source.bag + ": only " + std::to_string(keep.size()) + " of " +
                             std::to_string(e.trajectories.size()) + " expert trajectories of " + e.topic +
                             " keep the robot healthy, and at least 3 are needed (robot.health.demos: drop in the " +
                             source.task + " task file): record more demos, or keep them (robot.health.demos: keep)");
  const std::size_t n = e.trajectories.size();
  auto pick = [&keep](auto& v) {
    std::remove_reference_t<decltype(v)> out;
    for (std::size_t i : keep) out.push_back(std::move(v[i]));
    v = std::move(out);
  };
  pick(e.trajectories);
  if (e.episode_ids.size() == n) pick(e.episode_ids);
  if (e.start_times.size() == n) pick(e.start_times);
  const std::size_t shown = std::min<std::size_t>(dropped.size(), 12);
  std::vector<std::string> head(dropped.begin(), dropped.begin() + static_cast<std::ptrdiff_t>(shown));
  d.warning += std::string(d.warning.empty() ? "" : "; ") + "dropped " + std::to_string(dropped.size()) + " of " +
               std::to_string(n) + " expert trajectories in which the robot becomes unhealthy (robot.health.demos: "
               "drop): " + core::join(head, ", ") + (shown < dropped.size() ? ", ..." : "");
}

}  // namespace

const std::vector<DemoOption>& demoOptions() {
  static const std::vector<DemoOption> table{
      {"topic", "topic", "expert state topic (default /<task>/state or the bag's only treward/State topic)"},
      {"non_expert_topic", "non-expert-topic", "non-expert topic (default /<task>/non_expert_state if present; 'none' = no)"},
      {"non_expert_bag", "non-expert-bag",
       "robot bags: a second bag of the robot's /joint_states and /tf with non-expert states"},
      {"type", "type", "auto | state | float64_multi_array | joint_state | odometry (default auto)"},
      {"joints", "joints", "JointState joints in order, comma-separated (default: the first message's)"},
      {"joint_velocities", "no-velocities", "JointState: positions only (the velocities are left out)"},
      {"odom_fields", "odom-fields", "Odometry fields, comma-separated, e.g. position.z,orientation,linear.x"},
      {"episode_topic", "episode-topic", "topic whose messages each start a new trajectory"},
      {"time_gap", "time-gap", "split on gaps longer than this (s, default 0.5; <= 0 disables)"},
      {"stamp_source", "stamp-source", "auto | header | receipt (default auto)"},
      {"max_trajectories", "max-trajectories", "use the first N trajectories of each topic (default 0 = all)"},
  };
  return table;
}

namespace {
const DemoOption& demoOption(const std::string& param) {
  for (const DemoOption& o : demoOptions())
    if (param == o.param) return o;
  throw std::logic_error("no demo option " + param);
}
}  // namespace

void readDemoOptions(DemoOptionReader& r, DemoSource& src) {
  src.topic = r.text(demoOption("topic"), "");
  src.non_expert_topic = r.text(demoOption("non_expert_topic"), "");
  src.non_expert_bag = r.path(demoOption("non_expert_bag"));
  BagReadOptions& read = src.read;
  const DemoOption& type = demoOption("type");
  try {
    read.type = parseInputType(r.text(type, "auto"));
  } catch (const std::invalid_argument& e) {
    r.fail(type, e.what());
  }
  const DemoOption& stamp = demoOption("stamp_source");
  try {
    read.stamp_source = parseStampSource(r.text(stamp, "auto"));
  } catch (const std::invalid_argument& e) {
    r.fail(stamp, e.what());
  }
  read.joints = r.list(demoOption("joints"));
  read.joint_velocities = r.enabled(demoOption("joint_velocities"), true);
  const DemoOption& odom = demoOption("odom_fields");
  read.odom_fields = r.list(odom);
  for (const auto& f : read.odom_fields) {
    try {
      parseOdometryField(f);
    } catch (const std::invalid_argument& e) {
      r.fail(odom, e.what());
    }
  }
  read.episode_topic = r.text(demoOption("episode_topic"), "");
  const DemoOption& gap = demoOption("time_gap");
  read.time_gap = r.number(gap, 0.5);
  src.robot_time_gap = r.given(gap) ? read.time_gap : 0.0;
  read.max_trajectories = static_cast<std::size_t>(r.count(demoOption("max_trajectories")));
}

Demos loadDemos(const DemoSource& source) {
  if (source.bag.empty()) throw std::invalid_argument("no bag given");
  Demos d;
  d.topics = listTopics(source.bag);
  if (d.topics.empty()) throw std::runtime_error(source.bag + ": the bag is empty (no messages)");
  std::string topic = source.topic;
  std::string robot_topic;  // a robot's task file: the JointState topic its bags hold
  if (topic.empty() && !source.task.empty() && !hasTopic(d.topics, "/" + source.task + "/state")) {
    // A bag of the robot's own topics (JointState + tf / odometry), mapped onto its model.
    const std::shared_ptr<const sim::RobotSpec> robot = robotOf(source);
    if (robot) robot_topic = robot->bag.joint_states;
    const bool has_states = std::any_of(d.topics.begin(), d.topics.end(), [](const BagTopic& t) {
      return t.datatype == "treward/State" && t.topic.find("non_expert") == std::string::npos;
    });
    if (robot && !has_states && hasTopic(d.topics, robot->bag.joint_states)) {
      RobotBagOptions ro;
      ro.max_trajectories = source.read.max_trajectories;
      ro.min_trajectories = 3;
      ro.time_gap = source.robot_time_gap;
      d.expert = readRobotTrajectories(source.bag, source.task, ro, &d.warning);
      if (!source.non_expert_bag.empty()) {
        RobotBagOptions no;
        no.min_trajectories = 1;
        no.time_gap = source.robot_time_gap;
        std::string w;
        d.non_expert = readRobotTrajectories(source.non_expert_bag, source.task, no, &w);
        if (!w.empty()) d.warning += (d.warning.empty() ? "" : "; ") + w;
      }
      dropUnhealthyDemos(source, robot, d);
      return d;  // a robot's own bag has one /joint_states: non-expert states come from a second bag
    }
  }
  if (topic.empty()) {
    const std::string task_topic = "/" + source.task + "/state";
    if (!source.task.empty() && hasTopic(d.topics, task_topic)) {
      topic = task_topic;
    } else {
      std::vector<std::string> state_topics;
      for (const auto& t : d.topics)
        if (t.datatype == "treward/State" && t.topic.find("non_expert") == std::string::npos)
          state_topics.push_back(t.topic);
      if (state_topics.size() != 1)
        throw std::runtime_error(
            source.bag + ": cannot choose the expert topic (" +
            (!robot_topic.empty() ? "no " + robot_topic + ", the robot's robot.bag.joint_states"
             : source.task.empty() ? std::string("no task given")
                                   : "no " + task_topic) +
            ", " +
            std::to_string(state_topics.size()) +
            " treward/State topics); give the topic. The bag's topics:\n" +
            describeTopics(d.topics));
      topic = state_topics.front();
    }
  }
  if (!source.non_expert_bag.empty())
    throw std::invalid_argument("a non-expert bag (" + source.non_expert_bag + ") is for robot bags of /joint_states; "
                                "the expert topic " + topic + " is not one: give the non-expert topic instead");
  BagReadOptions opt = source.read;
  opt.topic = topic;
  opt.min_trajectories = 3;
  d.expert = readTrajectories(source.bag, opt);
  if (!source.task.empty()) {
    dropUnhealthyDemos(source, robotOf(source), d);
  }

  std::string non = source.non_expert_topic;
  if (non.empty()) {
    std::vector<std::string> cands;
    if (!source.task.empty()) cands.push_back("/" + source.task + "/non_expert_state");
    const std::string suffix = "/state";
    if (topic.size() > suffix.size() &&
        topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) == 0)
      cands.push_back(topic.substr(0, topic.size() - suffix.size()) + "/non_expert_state");
    for (const auto& c : cands)
      if (c != topic && hasTopic(d.topics, c)) {
        non = c;
        break;
      }
  }
  // The conventional name is optional: absent from the bag = no non-expert trajectories.
  if (!source.task.empty() && non == "/" + source.task + "/non_expert_state" &&
      !hasTopic(d.topics, non))
    non.clear();
  if (!non.empty() && non != "none") {
    if (non == topic)
      throw std::invalid_argument("the non-expert topic is the expert topic " + topic);
    BagReadOptions nopt = source.read;
    nopt.topic = non;
    nopt.min_trajectories = 1;
    d.non_expert = readTrajectories(source.bag, nopt);
    if (d.non_expert.dim() != d.expert.dim())
      throw std::runtime_error(
          source.bag + ": non-expert topic " + non + " has " + std::to_string(d.non_expert.dim()) +
          "-dimensional states, expert topic " + topic + " has " + std::to_string(d.expert.dim()));
    if (!d.expert.state_names.empty() && d.non_expert.state_names != d.expert.state_names)
      throw std::runtime_error(source.bag + ": non-expert topic " + non +
                               " gives other state names than expert topic " + topic);
  }
  return d;
}

std::vector<StateTrajectory> loadExpertTrajectories(DemoSource source) {
  source.non_expert_topic = "none";
  return loadDemos(source).expert.trajectories;
}

}  // namespace treward::rosio
