#pragma once
/// @file learning_job.h
/// @brief The learning job from a feature selection to a finished run directory: the one
///        orchestration that `treward learn` and the irl_learner node both run. The callers
///        differ only in where the selection comes from and where progress goes (stdout or
///        ROS topics), which they pass in as callbacks.
#include <atomic>
#include <functional>
#include <string>

#include "treward/core/selection_io.h"
#include "treward/learn/irl.h"

namespace treward::learn {

/// @brief @p cfg for the selection @p sel: mu_a uses the feature expectation mu_e was computed
///        with (the task file's selection.expectation is its one source).
/// @throw std::invalid_argument when an older profile's irl.expectation names another kind.
IrlConfig configForSelection(IrlConfig cfg, const core::SelectionRecord& sel);

/// @brief The IRL inputs of a selection.
/// @param expert the expert's trajectories, for the Wasserstein metric, the expert-state resets
///        and feature induction (may be empty); stacked into IrlInputs::expert_states, with
///        their lengths in IrlInputs::expert_lengths
IrlInputs irlInputsFromSelection(const core::SelectionRecord& sel, const std::vector<StateTrajectory>& expert);

/// @brief The lines reported after an iteration: the summary (iterationSummary()), the reward
///        and its factored form, each on its own line.
std::string iterationReport(const IterationRecord& r, const core::RewardModel& model, int iterations);

/// Where runLearning() reports; every member is optional.
struct LearningCallbacks {
  /// Progress lines inside an iteration (SAC steps, resets).
  std::function<void(const std::string&)> log;
  /// The model before the first iteration of this call (the initial one, or the resumed one),
  /// with the number of iterations already done.
  std::function<void(const core::RewardModel&, int completed)> started;
  /// After each iteration, with the updated model.
  std::function<void(const IterationRecord&, const core::RewardModel&)> iteration;
  /// Polled between iterations: true ends the job after the current one.
  std::function<bool()> should_stop;
  /// Ends an iteration in progress within milliseconds (IrlLearner::setStopFlag): runLearning()
  /// then throws TrainingStopped, and the last checkpoint is complete.
  const std::atomic<bool>* stop_flag = nullptr;
};

/// What runLearning() ended with.
struct LearningOutcome {
  bool finished = false;   ///< every iteration done (reward.yaml is the final reward)
  int completed = 0;       ///< iterations done in the run directory
  int resumed_from = 0;    ///< iterations the checkpoint held (resume), else 0
  core::RewardModel model; ///< the reward after the last completed iteration
};

/// @brief Run the IRL job of @p sel into @p out.
///
/// The IRL runs with configForSelection(cfg, sel). With @p resume the checkpoint is checked first (settings and selection,
/// learn::checkResume()): a refused resume throws before anything in @p out is written. Then
/// IrlLearner writes its inputs and settings, the selection is saved as out/selection.yaml, a
/// resume loads the checkpoint, and iterations run until the profile's count is reached or
/// @p cb asks to stop.
/// @throw std::invalid_argument / std::runtime_error for a mismatched selection, a refused
///        resume or an IRL failure; TrainingStopped when stopped inside an iteration.
LearningOutcome runLearning(const IrlConfig& cfg, const core::SelectionRecord& sel,
                            const std::vector<StateTrajectory>& expert,
                            const std::string& out, bool resume, const LearningCallbacks& cb = {});

}  // namespace treward::learn
