#include "treward/ros/selection_pipeline.h"
#include "treward/ros/robot_bag.h"
#include "treward/sim/robot.h"

#include "treward/core/task_file.h"

#include <algorithm>
#include <stdexcept>

namespace treward::pipeline {
namespace {

bool hasTopic(const std::vector<bagio::BagTopic>& topics, const std::string& t) {
  return std::any_of(topics.begin(), topics.end(),
                     [&](const bagio::BagTopic& b) { return b.topic == t; });
}

}  // namespace

Demos loadDemos(const DemoSource& source) {
  if (source.bag.empty()) throw std::invalid_argument("no bag given");
  Demos d;
  d.topics = bagio::listTopics(source.bag);
  if (d.topics.empty()) throw std::runtime_error(source.bag + ": the bag is empty (no messages)");
  std::string topic = source.topic;
  if (topic.empty() && !source.task.empty() && !hasTopic(d.topics, "/" + source.task + "/state")) {
    // A bag of the robot's own topics (JointState + tf / odometry), mapped onto its model.
    std::shared_ptr<const sim::RobotSpec> robot;
    bool has_task_file = true;
    try {
      core::findTaskFile(source.task);
    } catch (const std::invalid_argument&) {
      has_task_file = false;  // a task without a task file: its bag can only hold treward/State (below)
    }
    if (has_task_file) robot = sim::loadRobot(source.task);  // a bad robot: section is reported
    const bool has_states = std::any_of(d.topics.begin(), d.topics.end(), [](const bagio::BagTopic& t) {
      return t.datatype == "treward/State" && t.topic.find("non_expert") == std::string::npos;
    });
    if (robot && !has_states && hasTopic(d.topics, robot->bag.joint_states)) {
      bagio::RobotBagOptions ro;
      ro.max_trajectories = source.read.max_trajectories;
      ro.min_trajectories = 3;
      d.expert = bagio::readRobotTrajectories(source.bag, source.task, ro, &d.warning);
      if (!source.non_expert_bag.empty()) {
        bagio::RobotBagOptions no;
        no.min_trajectories = 1;
        std::string w;
        d.non_expert = bagio::readRobotTrajectories(source.non_expert_bag, source.task, no, &w);
        if (!w.empty()) d.warning += (d.warning.empty() ? "" : "; ") + w;
      }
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
            (source.task.empty() ? std::string("no task given") : "no " + task_topic) + ", " +
            std::to_string(state_topics.size()) +
            " treward/State topics); give the topic. The bag's topics:\n" +
            bagio::describeTopics(d.topics));
      topic = state_topics.front();
    }
  }
  if (!source.non_expert_bag.empty())
    throw std::invalid_argument("a non-expert bag (" + source.non_expert_bag + ") is for robot bags of /joint_states; "
                                "the expert topic " + topic + " is not one: give the non-expert topic instead");
  bagio::BagReadOptions opt = source.read;
  opt.topic = topic;
  opt.min_trajectories = 3;
  d.expert = bagio::readTrajectories(source.bag, opt);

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
    bagio::BagReadOptions nopt = source.read;
    nopt.topic = non;
    nopt.min_trajectories = 1;
    d.non_expert = bagio::readTrajectories(source.bag, nopt);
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

}  // namespace treward::pipeline
