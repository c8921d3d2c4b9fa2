#pragma once
/// @file run_config.h
/// @brief The settings of a learning run: the `irl:`, `sac:`, `adversarial:` and `induction:`
///        sections of a profile and a task file, in one struct (RunConfig) for every learner
///        kind. Parsed by RunConfig::fromYaml / fromFile (irl.cpp holds the one key table).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "treward/core/feature_expectations.h"
#include "treward/core/induction.h"
#include "treward/core/verdict.h"
#include "treward/io/task_file.h"
#include "treward/learn/adversarial_config.h"
#include "treward/learn/sac_trainer.h"

namespace treward::learn {

/// How theta follows the gradient mu_e - mu_a.
enum class IrlUpdate {
  GradientAscent,  ///< theta += lr * g (paper), lr decayed per iteration
  Adam             ///< Adam on -g with g clipped to [-clip, clip] (authors' code)
};

/// What SAC's reward is divided by during IRL (`sac.reward_normalization`). Dividing by a
/// positive number leaves the optimal policy of the learned reward unchanged; it only sets the
/// size of the numbers SAC's critic has to fit.
enum class SacRewardNormalization {
  None,      ///< SAC trains on R(s') as learned (the shipped recipe)
  ExpertStd  ///< R(s') / sigma, sigma = the std of R over the expert's demo states, recomputed
             ///< at every reward step (needs IrlInputs::expert_states)
};

/// @brief Which iteration's reward and policy an IRL run leaves when it ends (`irl.keep`).
///        The learner oscillates from one iteration to the next (a Hopper learner's
///        deterministic return goes 900 -> 3400 -> 900 in three iterations), so the last
///        iteration is a draw from that oscillation, not the run's result.
enum class KeepRule {
  Last,    ///< the last iteration's (the paper's)
  Verdict  ///< the iteration whose policy check (irl.check_episodes deterministic episodes) the
           ///< verdict judges best: among the ones that do what the demos do, the nearest to the
           ///< demos' states (W1); when none does, the one closest to passing (learn::keepInstead)
};

/// @brief Feature induction during IRL (the `induction:` section of a profile or task file;
///        docs/irl.md, "Feature induction"). Every `every` iterations from `start` on, while the
///        verdict says the learner does not do what the demos do, each candidate monomial of the
///        selection's set (degree <= max_degree of the normalised state) gets its gap between
///        the expert's states and the learner's latest rollouts (core::GapRanker); the largest
///        |gap| >= min_gap not yet in the model join it, each as simple as the states allow
///        (core::GapRanker::choose()), at most per_step at a time, max_added over the run, never
///        beyond max_terms terms. A new term starts at weight 0 and takes this iteration's
///        reward step with the others. On by default: the selection picks its terms from the
///        demos alone, and a robot whose selection lacks what the demos do (its forward speed)
///        otherwise learns to stand (docs/RESULTS.md, "Terms that do not depend on luck").
struct InductionConfig {
  int every = 5;          ///< iterations between inductions; 0 = off (the selection's terms only)
  int start = 10;         ///< first iteration that may induce (the learner needs time to show its gaps)
  int per_step = 2;       ///< most terms added at one induction
  double min_gap = 1.0;   ///< smallest |gap| that adds a term (in the gap's std units)
  int max_added = 8;      ///< most terms added over the run (the term budget beyond the selection)
  int max_terms = 32;     ///< the model never holds more terms than this
  core::InductionGap gap = core::InductionGap::Gain;  ///< the gap's normalisation
  int max_degree = 3;     ///< the candidates' largest degree (the selection's)
  /// a candidate correlated at |r| >= this with one of its divisors becomes that divisor; one
  /// correlated so with a term already in the reward is skipped (core::GapRanker::choose())
  double max_correlation = 0.95;
  /// induce only at an iteration whose rollouts the verdict judges "does not do what the demos
  /// do" (core::Verdict; where the verdict is not measured, at every induction iteration)
  bool only_while_failing = true;
  bool enabled() const { return every > 0; }
  /// Iteration @p it is one of the schedule's (start, start + every, ...).
  bool scheduled(int it) const { return enabled() && it >= start && (it - start) % every == 0; }
  /// An induction at iteration @p it whose rollouts got @p verdict: scheduled, and (with
  /// only_while_failing) a verdict that is not "does what the demos do" or none at all.
  bool due(int it, const core::Verdict& verdict) const {
    return scheduled(it) && (!only_while_failing || !verdict.measured || !verdict.matches);
  }
};

/// One term added by induction.
struct InducedTerm {
  int iteration = 0;       ///< the iteration whose rollouts showed the gap
  std::string term;        ///< the monomial with state names
  double gap = 0;          ///< signed normalised gap (expert minus learner)
  double expert_mean = 0;  ///< per-state means and the expert's std, normalizer units
  double learner_mean = 0;
  double expert_std = 0;
  double mu_e = 0;         ///< its expert feature expectation (the selection's expectation)
  double scale = 0;        ///< its per-feature scale (std over the expert's and learner's states)
};

/// Adam moments of the theta update (unused by plain gradient ascent).
struct IrlUpdateState {
  Eigen::VectorXd m, v;
};

/// @brief SAC settings of the shipped IRL recipe (RunConfig::train's defaults): 4 envs,
///        5000 random-action steps, 0.5 updates per transition, a 400k buffer, Gymnasium's
///        termination off (a task file turns it on for the tasks that fall).
TrainConfig irlTrainDefaults();

/// @brief A learning run's configuration, for every learner kind (IRL, the adversarial
///        baselines, the ground-truth reference): the `irl:`, `sac:`, `adversarial:` and
///        `induction:` sections of a profile and a task file. The defaults are the shipped
///        recipe (the `standard` profile's budget, 400k env steps); config/profiles/paper.yaml
///        holds the paper's settings. (Called IrlConfig before; that name is deprecated.)
struct RunConfig {
  int iterations = 75;          ///< M (paper: 50)
  double learning_rate = 0.2;   ///< alpha, in feature-std units with precondition (paper: 0.05)
  double lr_decay = 0.99;       ///< alpha_i = alpha * decay^i
  IrlUpdate update = IrlUpdate::GradientAscent;
  double adam_beta1 = 0.9, adam_beta2 = 0.999, adam_eps = 5e-8;
  double grad_clip = 1.0;       ///< Adam only: g clipped element-wise to [-clip, clip]
  int rollouts = 4;             ///< N learner trajectories per iteration for mu_a (paper: 10)
  bool deterministic_rollouts = false;  ///< true: rollouts use the policy mean; false: sampled,
                                        ///< as the shipped demos were recorded
  /// Episodes of the deterministic-action policy check after each iteration's rollouts (the
  /// verdict on the policy a run leaves: metrics.csv's check_* columns); 0 = no check.
  int check_episodes = 8;
  /// What the run leaves at its end (KeepRule): `verdict` needs the check (check_episodes > 0)
  /// and expert states; without them the last iteration is kept.
  KeepRule keep = KeepRule::Verdict;
  long sac_steps_first = 30000;        ///< env transitions in iteration 1 (warm start)
  long sac_steps_per_iteration = 5000; ///< env transitions added per later iteration
  bool fresh_sac_each_iteration = false;  ///< authors: new SAC from scratch every iteration
  /// Gradient scale: with `expectation: sum`, true divides mu_e - mu_a by the expert's mean
  /// trajectory length, i.e. uses per-state feature averages (what the paper's alpha = 0.05 is
  /// sized for); false uses the summed form as is. mean and discounted expectations are
  /// per-state averages already and are never divided.
  bool gradient_per_state = true;
  /// Per-feature step scale: true divides g_k by s_k^2 (s = IrlInputs::feature_scale, the
  /// pooled per-state std), a diagonal Newton step on the max-ent objective whose Hessian is
  /// Cov[phi]; the step is then the same whatever units a feature has. Ignored without scales.
  bool precondition = true;
  /// Keep |theta_k| s_k <= weight_bound (reward per feature std); 0 = unbounded. With
  /// feature scales only.
  double weight_bound = 0.0;
  /// Expert-state resets: probability that a SAC training episode starts from a random expert
  /// state (IrlInputs::expert_states) instead of the task's reset; 0 = off. The rollouts that
  /// estimate mu_a always use the task's own initial states.
  double expert_reset_prob = 0.5;
  /// Agent resets (warm-started SAC only): at iterations 1 + n * sac_reset_every (n >= 1) the
  /// SAC agent is replaced by a fresh one that keeps the relabelled replay buffer
  /// (SacTrainer::resetAgent), followed by sac_reset_updates updates on the buffer; 0 = off.
  int sac_reset_every = 0;
  long sac_reset_updates = 0;
  bool checkpoint_replay_buffer = true;  ///< resume continues with the same replay data
  /// `sac.reward_normalization`: none (default) or expert_std (SacRewardNormalization).
  SacRewardNormalization sac_reward_normalization = SacRewardNormalization::None;
  /// States subsampled from the expert and from the learner's rollouts for the per-iteration
  /// Wasserstein distance (core::wassersteinSubsampled, W_1 in normalizer units); 0 = off.
  /// Only computed when IrlInputs::expert_states is given.
  int wasserstein_states = 1000;
  /// mu_a's feature expectation: always the selection's (runLearning() sets it from the
  ///        selection record; a profile cannot set it, so mu_e and mu_a cannot disagree)
  core::ExpectationOptions expectation;
  TrainConfig train = irlTrainDefaults();  ///< SAC and env settings
  /// The learner kind (settings.yaml's `learner`): irl, or the adversarial baselines and the
  /// ground-truth reference, set by `treward learn --learner`, learn.launch `mode:=`.
  LearnerKind learner = LearnerKind::Irl;
  /// The adversarial baselines' discriminator settings (the `adversarial:` section; unused by IRL).
  AdversarialConfig adversarial;
  InductionConfig induction;  ///< the `induction:` section (off by default)
  uint64_t seed = 0;

  /// @brief Read the `irl:`, `sac:`, `adversarial:` and `induction:` sections of a profile
  ///        (unknown keys are errors).
  /// @throw std::invalid_argument naming the key and the problem.
  ///
  /// Layers, each overriding the one before: the defaults (the recipe); the `irl:` / `sac:`
  /// sections of @p profile; those of @p task_file (what the task needs whatever the budget,
  /// e.g. termination for a robot that falls); the profile's `tasks.<task>:` block (a preset's
  /// per-task values, e.g. the paper's learning rates).
  ///
  /// From @p task_file (io::TaskFile, read once) come its run-setting sections and the robot's
  /// `episode_steps` / `reset.demos` (sim::RobotRunDefaults); nullptr = no task file.
  static RunConfig fromYaml(const YAML::Node& profile, const std::string& task,
                            const io::TaskFile* task_file = nullptr);
  /// @brief Read the profile file @p path for @p task, with its `base:` chain (a profile may
  ///        extend another: `base: standard`, a name in the same folder or config/profiles/,
  ///        or a path relative to the profile: io::findProfile()), then @p task_file's run
  ///        sections (nullptr = none; a front end's sim::ResolvedTask::settings).
  /// @throw std::invalid_argument "<path>: <key>: <problem>" (unreadable file, YAML error, bad
  ///        key, a base cycle).
  static RunConfig fromFile(const std::string& path, const std::string& task, const io::TaskFile* task_file = nullptr);
  /// @brief The profile file @p path with its `base:` chain merged in (the base first, each
  ///        file's keys override its base's; mappings merge, everything else is replaced),
  ///        without `base:`: what fromFile() reads, and what a sweep sends to its runs
  ///        (`treward settings --merged-profile`).
  /// @throw std::invalid_argument "<path>: <key>: <problem>" (unreadable file, YAML error, a
  ///        base that is not found, a base cycle).
  static YAML::Node mergedProfile(const std::string& path);

  /// @brief Every setting as (profile key, value text), e.g. ("irl.learning_rate", "0.2"):
  ///        what a checkpoint records so that a resume can refuse a different configuration.
  std::vector<std::pair<std::string, std::string>> settings() const;
  /// @brief This configuration with its machine-dependent values resolved as a run here uses
  ///        them: `sac.threads` 0 (auto) and `sac.precision` auto (rl::SacConfig::
  ///        resolvedThreads(), resolvedPrecision()). What settings.yaml records and a resume
  ///        compares.
  RunConfig resolvedHere() const;
  /// @brief Whether a run with setting @p key at @p now (settings() text) may resume a
  ///        checkpoint that recorded @p was. Every setting must be the same but
  ///        irl.iterations (extend or shorten a run), the thread counts (speed only) and
  ///        sac.buffer_capacity, which may be raised, not lowered (the replay buffer grows and
  ///        keeps every transition). One rule per key in the key table (io::config::OnResume).
  /// @return empty when it may, else the next step for the user (io::config::FieldTable::
  ///         resumeConflict())
  static std::string resumeConflict(const std::string& key, const std::string& was, const std::string& now);
};

/// @deprecated The run configuration's old name; use RunConfig (removed in the next release).
using IrlConfig [[deprecated("use treward::learn::RunConfig")]] = RunConfig;

}  // namespace treward::learn
