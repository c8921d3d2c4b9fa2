#pragma once
/// @file selection_run.h
/// @brief The selection step every front end shares (`treward select`, `treward learn`, the
///        feature_selector node): state names, core::selectFeatures() and its record, and the
///        CSV and text forms of a selection. ROS-free; the bag side is
///        treward/ros/selection_pipeline.h. See docs/selection_ros.md.
#include <functional>
#include <string>
#include <vector>

#include "treward/core/selection.h"
#include "treward/io/selection_file.h"

namespace treward::io {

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
  SelectionRecord record;
};

/// @brief The record of a selection: model, scores, mu_e, candidates evaluated, the
///        expectation options and the mean length of the expert trajectories kept (not
///        dropped as outliers).
SelectionRecord makeRecord(const core::SelectionResult& result,
                           const std::vector<StateTrajectory>& expert,
                           const core::SelectionConfig& config);

/// @brief selectFeatures() + makeRecord(): the selection step of every front end
///        (feature_selector's service handler and `treward select` both call this).
/// @throw std::invalid_argument as selectFeatures() (fewer than 3 trajectories, ragged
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
std::string describeSelection(const SelectionRecord& record);

}  // namespace treward::io
