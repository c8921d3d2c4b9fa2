#pragma once
/// @file policy_training.h
/// @brief SAC from scratch on a task with a fixed reward (a RewardModel file or the task's
///        ground truth), with its output directory: the core of `treward train-policy`, and
///        the pieces `treward train-expert` shares with it (learning-curve CSV, training to
///        step marks, deterministic evaluation).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "treward/core/reward_model.h"
#include "treward/learn/sac_trainer.h"

namespace treward::learn {

/// @brief CSV of training episodes, one row per finished episode in finishing order:
///        `env_steps,episode,length,return_gt,terminated`, with @p with_learned_return a
///        `return_learned` column (EpisodeRecord::return_train) after `return_gt`.
std::string learningCurveCsv(const std::vector<EpisodeRecord>& episodes, bool with_learned_return);

/// @brief Train until trainer.envSteps() reaches @p total_steps, stopping at every mark of
///        @p marks (env-step counts; unsorted, duplicates and marks outside (0, total) are
///        dropped, total is always a mark) and calling @p on_mark(mark) there.
/// @param progress passed to SacTrainer::train, every @p progress_every_s seconds
void trainToMarks(SacTrainer& trainer, long total_steps, std::vector<long> marks,
                  const std::function<void(long)>& on_mark,
                  const std::function<void(const TrainProgress&)>& progress = {},
                  double progress_every_s = 15.0);

/// Ground-truth returns of deterministic evaluation episodes.
struct PolicyEvaluation {
  std::vector<double> returns;
  double mean = 0;
  double std = 0;  ///< population standard deviation
};

/// @brief @p episodes deterministic episodes of the trainer's policy in a fresh env of its
///        task with Gymnasium-v4 semantics (default sim::EnvOptions: early termination on,
///        1000 steps), episode e reset with seed @p seed_base + e; at most 4 envs at a time.
PolicyEvaluation evaluateDeterministic(SacTrainer& trainer, int episodes, uint64_t seed_base);

/// Settings of one fixed-reward training run.
struct PolicyTrainingOptions {
  TrainConfig train;  ///< task, env and SAC settings (seed, num_envs, termination, ...)
  long steps = 300000;  ///< env transitions
  std::string out_dir;  ///< created if missing
  /// Reward to train on (relabelled replay, the IRL code path); nullptr = the task's
  /// ground-truth reward.
  std::shared_ptr<const core::RewardModel> reward;
  std::string reward_source;   ///< recorded in train_policy.yaml (e.g. the reward file)
  std::string profile_source;  ///< recorded in train_policy.yaml (e.g. the profile file)
  /// Also write policy.bin and learning_curve.csv every this many env steps (0 = at the end)
  long save_every = 50000;
  int eval_episodes = 10;  ///< deterministic evaluation episodes at the end (0 = none)
  double progress_every_s = 15.0;
};

/// Outcome of trainPolicy().
struct PolicyTrainingSummary {
  long env_steps = 0;
  long updates = 0;
  int episodes = 0;               ///< finished training episodes (rows of the curve)
  double recent_return_gt = 0;    ///< mean ground-truth return of the last 10 episodes
  double recent_return_learned = 0;  ///< same under the reward model (NaN without one)
  double wall_s = 0;
  PolicyEvaluation evaluation;    ///< empty with eval_episodes = 0
};

/// @brief Train a fresh SAC agent on a fixed reward and write the output directory.
///
/// Files (each written atomically): `policy.bin` (rl::Policy file, as IRL's and
/// train-expert's), `learning_curve.csv` (learningCurveCsv() with the `return_learned`
/// column: the episode's return under the reward model, `nan` for ground-truth training),
/// `train_policy.yaml` (settings, `finished: false` at the start; at the end `finished: true`
/// and a `summary:` mapping). policy.bin and the curve are also written every save_every
/// steps.
/// @param progress SacTrainer's progress snapshots, every progress_every_s seconds (may be empty)
/// @param log      receives one-line messages: start, evaluation, files written (may be empty)
/// @throw std::invalid_argument for steps <= 0, an empty out_dir, or a reward model whose
///        dimension differs from the task's; std::runtime_error on I/O failure.
PolicyTrainingSummary trainPolicy(const PolicyTrainingOptions& options,
                                  const std::function<void(const TrainProgress&)>& progress = {},
                                  const std::function<void(const std::string&)>& log = {});

}  // namespace treward::learn
