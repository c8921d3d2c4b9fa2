#pragma once
/// @file selection_pipeline.h
/// @brief The one code path "bag -> trajectories -> selectFeatures -> SelectionRecord" shared
///        by the `treward select` command, the demo_replayer node (bag side) and the
///        feature_selector node (selection side). See docs/selection_ros.md.
#include <functional>
#include <string>
#include <vector>

#include "treward/core/selection.h"
#include "treward/core/selection_io.h"
#include "treward/ros/bag_reader.h"

namespace treward::pipeline {

/// What a task file (config/tasks/<task>.yaml) holds for the selection.
struct TaskFile {
  std::string task;
  std::string config_path;          ///< file the settings came from; "" = none found, defaults used
  core::SelectionConfig selection;  ///< the file's `selection:` section
  std::vector<std::string> state_names;  ///< the file's `state_names:` (may be empty)
};

/// @brief config/tasks/<task>.yaml in the first package directory holding it
///        (core::findPackageFile()); "" when @p task is empty, not a plain name
///        ([A-Za-z0-9_]) or has no file.
std::string defaultTaskConfigPath(const std::string& task);

/// @brief Read the task settings from @p config_path, or from defaultTaskConfigPath(task)
///        when @p config_path is empty (defaults when there is none).
/// @throw std::invalid_argument "<path>: ..." when the file cannot be read or has a bad value.
TaskFile loadTaskSettings(const std::string& task, const std::string& config_path);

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

/// @brief State names for @p dim dimensions: @p given if non-empty, else @p from_messages
///        (JointState / Odometry), else @p from_config, else empty (the model uses s0, s1, ...).
/// @param config_source  named in the error, e.g. the config file path
/// @throw std::invalid_argument when the chosen list does not have @p dim names, naming where
///        it came from.
std::vector<std::string> resolveStateNames(const std::vector<std::string>& given,
                                           const std::vector<std::string>& from_messages,
                                           const std::vector<std::string>& from_config,
                                           std::size_t dim, const std::string& config_source);

/// A selection and its exchange form.
struct SelectionOutput {
  core::SelectionResult result;
  core::SelectionRecord record;
};

/// @brief The record of a selection: model, scores, mu_e, candidates evaluated, the
///        expectation options and the mean length of the expert trajectories kept (not
///        dropped as outliers).
core::SelectionRecord makeRecord(const core::SelectionResult& result,
                                 const std::vector<StateTrajectory>& expert,
                                 const core::SelectionConfig& config);

/// @brief core::selectFeatures() + makeRecord(): the selection step of every front end
///        (feature_selector's service handler and `treward select` both call this).
/// @throw std::invalid_argument as core::selectFeatures() (fewer than 3 trajectories, ragged
///        dimensions, NaN/Inf, bad names or config).
SelectionOutput runSelection(const std::vector<StateTrajectory>& expert,
                             const std::vector<StateTrajectory>& non_expert,
                             const std::vector<std::string>& state_names, const std::string& task,
                             const core::SelectionConfig& config,
                             const std::function<void(const std::string&)>& progress = {});

/// CSV of all candidates: `expr,F,p_value,selected` (selected 1/0), candidate order.
std::string scoresCsv(const core::SelectionResult& result);
/// CSV of the ranked rows: `trajectory,expert,log_p` (trajectory = index in its input set,
/// expert 1/0), in the row order of the matrix X.
std::string labelsCsv(const core::SelectionResult& result);
/// CSV of the matrix X: header = candidate exprs, one row per ranked trajectory (as labelsCsv()).
std::string featuresCsv(const core::SelectionResult& result);

/// Multi-line summary: the selected terms with their F-scores, best first.
std::string describeSelection(const core::SelectionRecord& record);

}  // namespace treward::pipeline
