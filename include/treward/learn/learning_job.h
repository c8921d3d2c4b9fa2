#pragma once
/// @file learning_job.h
/// @brief The learning job from a feature selection to a finished run directory: the one
///        orchestration that `treward learn` and the irl_learner node both run. The callers
///        differ only in where the selection comes from and where progress goes (stdout or
///        ROS topics), which they pass in as callbacks.
#include <atomic>
#include <functional>
#include <string>

#include "treward/io/selection_file.h"
#include "treward/learn/irl.h"
#include "treward/learn/learner.h"
#include "treward/learn/run_owner.h"

namespace treward::learn {

/// @brief @p cfg for the selection @p sel: mu_a uses the feature expectation mu_e was computed
///        with (the task file's selection.expectation is its one source).
RunConfig configForSelection(RunConfig cfg, const io::SelectionRecord& sel);

/// @brief The IRL inputs of a selection.
/// @param expert the expert's trajectories, for the Wasserstein metric, the expert-state resets
///        and feature induction (may be empty); stacked into IrlInputs::expert_states, with
///        their lengths in IrlInputs::expert_lengths
IrlInputs irlInputsFromSelection(const io::SelectionRecord& sel, const std::vector<StateTrajectory>& expert);

/// Where runLearning() reports; every member is optional.
struct LearningCallbacks {
  /// Progress lines inside an iteration (SAC steps, resets, induction).
  std::function<void(const std::string&)> log;
  /// The learner before the first iteration of this call (its initial or resumed state), with
  /// the number of iterations already done.
  std::function<void(const Learner&, int completed)> started;
  /// After each iteration, with the learner (Learner::rewardModel() is the updated model for
  /// IRL; Learner::report() the lines to print).
  std::function<void(const IterationRecord&, const Learner&)> iteration;
  /// Polled between iterations: true ends the job after the current one.
  std::function<bool()> should_stop;
  /// Ends an iteration in progress within milliseconds (Learner::setStopFlag): runLearning()
  /// then records the run stopped and returns, and the last checkpoint is complete.
  const std::atomic<bool>* stop_flag = nullptr;
  /// Asked when the run ends before its last iteration: a non-empty reason records it `failed`
  /// with that reason instead of `stopped` (irl_learner's ~abort_run while IRL runs).
  std::function<std::string()> abort_reason;
};

/// What runLearning() ended with.
struct LearningOutcome {
  bool finished = false;   ///< every iteration done
  /// The state runLearning() recorded in status.yaml: done, stopped, or failed (an abort
  /// reason; a failure of the learner itself is thrown).
  std::string state;
  std::string message;     ///< status.yaml's message
  int completed = 0;       ///< iterations done in the run directory
  int resumed_from = 0;    ///< iterations the checkpoint held (resume), else 0
  core::RewardModel model; ///< IRL: the reward the run leaves (Learner::resultRewardModel(); empty otherwise)
  std::string result;      ///< the files the run leaves (Learner::resultFiles())
  /// The ground-truth-free verdict of the last completed iteration; of a finished run, on what it
  /// leaves (Learner::resultVerdict(): the kept iteration's policy check) (not measured without one
  /// or without expert states)
  core::Verdict verdict;
};

/// @brief The learning job of every learner kind into @p out: IRL (cfg.learner irl)
///        from the selection @p sel, the adversarial baselines and the ground-truth reference
///        from the expert trajectories alone.
///
/// IRL runs with configForSelection(cfg, *sel). With @p resume the checkpoint is checked first
/// (settings, kind and, for IRL, the selection: learn::checkResume()): a refused resume throws
/// before anything in @p out is written. Then the learner writes its inputs and settings, IRL's
/// selection is saved as out/selection.yaml, a resume loads the checkpoint, and iterations run
/// until the profile's count is reached or @p cb asks to stop.
///
/// It owns out/status.yaml from the moment the run is accepted (after those checks; a RunOwner
/// with @p owner): `running` at the start and after each iteration, then `done`; `stopped`
/// (with @p owner's resume command) when @p cb stops it between iterations or its stop flag
/// inside one; `failed` with the reason of cb.abort_reason, or with the error of any failure,
/// which is then thrown on.
/// @param sel the selection (IRL: required; the other kinds: must be nullptr)
/// @param expert the expert's trajectories: the discriminator's data, the W1 metric, the
///        expert-state resets, feature induction (IRL: may be empty when none of these is used)
/// @throw std::invalid_argument / std::runtime_error for a missing or mismatched selection or a
///        refused resume (status.yaml untouched), or a learner failure (recorded `failed`).
LearningOutcome runLearning(const RunConfig& cfg, const io::SelectionRecord* sel,
                            const std::vector<StateTrajectory>& expert, const std::string& out, bool resume,
                            const LearningCallbacks& cb = {}, const RunOwnerOptions& owner = {});

}  // namespace treward::learn
