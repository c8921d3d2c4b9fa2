#pragma once
/// @file selection_pipeline.h
/// @brief The bag side of the one selection path "bag -> trajectories -> selectFeatures ->
///        SelectionRecord": which topics of a bag hold the demos, and reading them. Shared by
///        `treward select` / `treward learn` and the demo_replayer node; the selection side
///        (ROS-free) is treward/io/selection_run.h. See docs/selection_ros.md.
#include <string>
#include <vector>

#include "treward/core/types.h"
#include "treward/ros/bag_reader.h"
#include "treward/sim/robot.h"

namespace treward::rosio {

/// What to read from a bag.
struct DemoSource {
  std::string bag;
  std::string task;  ///< used to find the default topics
  /// The task's robot as the front end resolved it (sim::ResolvedTask::robot): a robot bag's
  /// JointState topic and health rule; null = sim::loadRobot(task) when a task is given.
  std::shared_ptr<const sim::RobotSpec> robot;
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
  BagReadOptions read;
  /// A robot bag's split gap (s) when `time_gap` / `--time-gap` is given; 0 = 10 control periods.
  double robot_time_gap = 0;
};

/// One option of a DemoSource as every front end names it: the ROS parameter of the nodes that
/// read a bag (demo_replayer's `~time_gap`) and the flag of `treward select` (`--time-gap`).
struct DemoOption {
  const char* param;  ///< ROS parameter name, e.g. "time_gap"
  const char* flag;   ///< command-line flag without "--", e.g. "time-gap"
  const char* help;   ///< one line, with the default
};

/// @brief The table of a DemoSource's options (topics, message type, joints, odometry fields,
///        splitting, how many trajectories), in the order a help text lists them. The bag path
///        itself and the task are each front end's own.
const std::vector<DemoOption>& demoOptions();

/// A front end's access to its options (ROS parameters or command-line flags), by table entry.
class DemoOptionReader {
 public:
  virtual ~DemoOptionReader() = default;
  /// The option's text, or @p def when it is not given.
  virtual std::string text(const DemoOption& o, const std::string& def) = 0;
  /// A path as the user typed it ("" when not given).
  virtual std::string path(const DemoOption& o) = 0;
  /// A list ("a,b" on the command line; a YAML list or "a, b" as a ROS parameter).
  virtual std::vector<std::string> list(const DemoOption& o) = 0;
  /// A yes/no option: the ROS parameter's value, or on the command line the absence of the flag
  /// (`--no-velocities` turns `joint_velocities` off).
  virtual bool enabled(const DemoOption& o, bool def) = 0;
  /// A finite number (@p def when not given).
  virtual double number(const DemoOption& o, double def) = 0;
  /// True when the option was given (a default that depends on the bag's kind).
  virtual bool given(const DemoOption& o) = 0;
  /// A count >= 0 (0 when not given).
  virtual long count(const DemoOption& o) = 0;
  /// @brief Refuse the option's value, naming it as this front end does.
  [[noreturn]] virtual void fail(const DemoOption& o, const std::string& why) = 0;
};

/// @brief Fill @p src's topics and read options from @p r through demoOptions(), checking the
///        message type, stamp source and odometry fields (r.fail() names the bad option).
void readDemoOptions(DemoOptionReader& r, DemoSource& src);

/// Trajectories read from a bag.
struct Demos {
  TrajectorySet expert;          ///< at least 3 trajectories
  TrajectorySet non_expert;      ///< empty when there is no non-expert topic
  std::vector<BagTopic> topics;  ///< all topics of the bag
  std::string warning;           ///< e.g. a robot bag resampled to the control rate
};

/// @brief Resolve the topics and read them (expert: at least 3 trajectories; non-expert: same
///        dimension as the expert states). With no topic given, no /<task>/state and no
///        treward/State topic in the bag, a bag holding the task's robot.bag.joint_states topic
///        is read as the robot's own bag (readRobotTrajectories(); no non-expert states).
/// @throw std::runtime_error / std::invalid_argument from readTrajectories(), or when
///        no expert topic can be chosen (the message lists the bag's topics) or the
///        non-expert dimension differs.
Demos loadDemos(const DemoSource& source);

/// @brief The expert trajectories of @p source (its non-expert topic is not read): the W1
///        reference set, the expert-state resets, feature induction and the adversarial
///        baselines' data. @throw as loadDemos().
std::vector<StateTrajectory> loadExpertTrajectories(DemoSource source);

}  // namespace treward::rosio
