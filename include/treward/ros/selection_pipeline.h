#pragma once
/// @file selection_pipeline.h
/// @brief The bag side of the one selection path "bag -> trajectories -> selectFeatures ->
///        SelectionRecord": which topics of a bag hold the demos, and reading them. Shared by
///        `treward select` / `treward learn` and the demo_replayer node; the selection side
///        (ROS-free) is treward/core/selection_run.h. See docs/selection_ros.md.
#include <string>
#include <vector>

#include "treward/core/types.h"
#include "treward/ros/bag_reader.h"

namespace treward::pipeline {

/// What to read from a bag.
struct DemoSource {
  std::string bag;
  std::string task;  ///< used to find the default topics
  /// Expert topic; "" = /<task>/state if in the bag, else the bag's only treward/State topic.
  std::string topic;
  /// Non-expert topic; "" = /<task>/non_expert_state (or <prefix>/non_expert_state next to
  /// a <prefix>/state topic) when in the bag; "none" = no non-expert trajectories. Another
  /// topic that is not in the bag is an error, except /<task>/non_expert_state itself.
  std::string non_expert_topic;
  /// A second bag of the robot's own topics holding its non-expert states (robot bags only:
  /// one robot bag has one /joint_states); "" = none.
  std::string non_expert_bag;
  /// Type, joints, fields, splitting, max_trajectories (per topic); topic and
  /// min_trajectories are set by loadDemos().
  bagio::BagReadOptions read;
};

/// Trajectories read from a bag.
struct Demos {
  bagio::TrajectorySet expert;          ///< at least 3 trajectories
  bagio::TrajectorySet non_expert;      ///< empty when there is no non-expert topic
  std::vector<bagio::BagTopic> topics;  ///< all topics of the bag
  std::string warning;                  ///< e.g. a robot bag resampled to the control rate
};

/// @brief Resolve the topics and read them (expert: at least 3 trajectories; non-expert: same
///        dimension as the expert states). With no topic given, no /<task>/state and no
///        treward/State topic in the bag, a bag holding the task's robot.bag.joint_states topic
///        is read as the robot's own bag (bagio::readRobotTrajectories(); no non-expert states).
/// @throw std::runtime_error / std::invalid_argument from bagio::readTrajectories(), or when
///        no expert topic can be chosen (the message lists the bag's topics) or the
///        non-expert dimension differs.
Demos loadDemos(const DemoSource& source);

/// @brief The expert trajectories of @p source (its non-expert topic is not read): the W1
///        reference set, the expert-state resets, feature induction and the adversarial
///        baselines' data. @throw as loadDemos().
std::vector<StateTrajectory> loadExpertTrajectories(DemoSource source);

}  // namespace treward::pipeline
