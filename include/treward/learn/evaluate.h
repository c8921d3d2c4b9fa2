#pragma once
/// @file evaluate.h
/// @brief Evaluation of a learned reward and the policy trained on it (paper section 5):
///        ground-truth return of the learner, expert return and ratio, Pearson correlation of
///        learned and ground-truth returns, Wasserstein distance between expert and learner
///        state distributions, reward size. Shared by `treward evaluate` and any other front end.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "treward/core/reward_model.h"
#include "treward/core/types.h"
#include "treward/core/verdict.h"
#include "treward/sim/task.h"

namespace treward::learn {

/// @brief Settings of an evaluation.
///
/// Reset seeds (every episode starts from a random initial state drawn by Task::reset(seed)):
///  - return evaluation, seed k (0-based), episode e: seed_base + 10000 * k + e, for the learner
///    and, when given, the expert policy (both see the same initial states);
///  - correlation rollouts of group g (0 expert, 1 non-expert, 2 learner), trajectory i:
///    seed_base + 1000000 + 100000 * g + i.
struct EvaluationConfig {
  std::string task = sim::kDefaultTask;
  int episodes = 10;  ///< per seed (paper: 10)
  int seeds = 3;      ///< seeds of the return evaluation (paper: 3)
  uint64_t seed_base = 3000000;
  /// Trajectories of the correlation study (paper: 150). Split in thirds: expert, non-expert,
  /// learner (the learner third gets the remainder); see EvaluationResult::correlation_mix.
  int correlation_trajectories = 150;
  int wasserstein_states = 1000;  ///< states subsampled from each set (see core::wassersteinSubsampled)
  uint64_t wasserstein_seed = 0;
  int max_episode_steps = 1000;
  bool terminate_when_unhealthy = true;  ///< Gymnasium-v4 test semantics
  /// false (default): deterministic actions tanh(mean) for every policy rolled out; true:
  /// actions sampled from the policies (as the demo bags were recorded).
  bool stochastic_actions = false;
  int num_envs = 4;     ///< parallel env copies of the rollouts
  int env_threads = 1;  ///< threads stepping them
  /// The limits of the ground-truth-free verdict (core::VerdictOptions; docs/evaluation.md)
  core::VerdictOptions verdict;

  /// @brief Check every field. @throw std::invalid_argument naming the field.
  void validate() const;
  /// @brief Set an evaluation protocol: "gymnasium" (the default fields: termination on,
  ///        deterministic actions, 3 seeds x 10 episodes) or "paper" (the authors' code:
  ///        termination off, actions sampled from the policy, 5 episodes, one seed).
  /// @throw std::invalid_argument for another name, listing both.
  void setProtocol(const std::string& name);
  /// @brief "gymnasium" or "paper" when the rollout fields are those of a protocol (episode
  ///        counts aside), else "custom".
  std::string protocol() const;
};

/// @brief A learned reward as the evaluation sees it: the return it gives a state trajectory,
///        and the scale of the Wasserstein distance. of() wraps a RewardModel (the transparent
///        reward); the adversarial baselines wrap their network (adversarial.h).
struct TrajectoryReward {
  std::string task;         ///< the task it was learned for ("" = not recorded)
  std::string description;  ///< the expression, or the network's description
  int parameters = 0;       ///< reward terms (weights), or network parameters
  int dim = 0;              ///< state dimension
  /// Sum over the trajectory; empty = no learned reward (a run on the ground truth): the
  /// evaluation then measures returns and W1 only, and the correlation is NaN with a note.
  std::function<double(const StateTrajectory&)> trajectory_return;
  /// What trajectory_return sums, for the results (the "learned_return" of evaluation.yaml).
  std::string return_form = "sum over the trajectory's states of RewardModel::evaluate";
  Eigen::VectorXd scale;    ///< per-dimension divisor of the Wasserstein distance (empty: the
                            ///< expert states' std, floored at 1e-3)
  std::string scale_units;  ///< what scale is, for the results
  std::string scale_label = "normalizer units";  ///< the same in two words, for the table
  /// @brief The transparent reward: sum of RewardModel::evaluate over the states; the
  ///        normalizer's scale for the Wasserstein distance.
  static TrajectoryReward of(const core::RewardModel& model);
};

/// What is evaluated.
struct EvaluationInputs {
  TrajectoryReward reward;           ///< learned reward (TrajectoryReward::of a RewardModel, or a network)
  std::string policy_file;           ///< learner policy (policy.bin of an IRL run)
  std::vector<StateTrajectory> expert;      ///< expert demonstrations (required, >= 1)
  /// Ground-truth return of each expert trajectory (empty = none known; NaN = this one unknown).
  std::vector<double> expert_returns;
  std::vector<StateTrajectory> non_expert;  ///< optional non-expert demonstrations
  std::vector<double> non_expert_returns;   ///< as expert_returns
  std::string expert_policy_file;           ///< optional ("" = none)
  std::string non_expert_policy_file;       ///< optional ("" = none)
};

/// Ground-truth returns of a set of episodes.
struct ReturnStats {
  int episodes = 0;
  double mean = 0;
  double std = 0;  ///< population std (ddof = 0)
  double mean_x_velocity = 0;
  double mean_length = 0;
  std::vector<double> returns;  ///< one per episode
  std::vector<double> x_velocities;
  std::vector<int> lengths;
  /// @brief Statistics of @p returns (x-velocities / lengths may be empty).
  static ReturnStats of(std::vector<double> returns, std::vector<double> x_velocities = {},
                        std::vector<int> lengths = {});
};

/// Returns of one evaluation seed.
struct SeedReturns {
  int seed_index = 0;
  uint64_t first_reset_seed = 0;
  ReturnStats stats;
};

/// A policy evaluated over seeds x episodes.
struct PolicyReturns {
  std::string policy_file;
  std::vector<SeedReturns> per_seed;
  ReturnStats pooled;              ///< all seeds x episodes together
  double std_of_seed_means = 0;    ///< population std of the per-seed means
};

/// One trajectory of the correlation study.
struct CorrelationSample {
  std::string source;  ///< see EvaluationResult::correlation_mix
  double ground_truth_return = 0;
  double learned_return = 0;  ///< sum over the trajectory's states of RewardModel::evaluate
  int length = 0;
};

/// Composition of the correlation set: how many trajectories came from where.
struct CorrelationPart {
  std::string source;  ///< "expert_policy_rollouts", "expert_demos", "non_expert_policy_rollouts", "non_expert_demos", "learner_rollouts"
  int trajectories = 0;
};

/// Everything an evaluation measured.
struct EvaluationResult {
  std::string task;
  /// The task file gives a ground-truth reward. Without one the returns below are 0 and mean
  /// nothing (no ratio, no correlation): W1 and learned_return_gap are the measures.
  bool has_ground_truth = true;
  std::string task_file;  ///< the task file when the task was given as one ("" for a shipped name)
  /// Learned return of the expert demos minus that of the learner's rollouts (means; the
  /// feature-expectation gap seen through the learned weights; NaN without a learned reward).
  double learned_return_gap = 0;
  std::string reward_expression;
  int reward_parameters = 0;  ///< number of reward terms (weights)
  std::string learned_return_form;  ///< TrajectoryReward::return_form ("none" without a learned reward)
  EvaluationConfig config;

  PolicyReturns learner;
  bool has_expert_policy = false;
  PolicyReturns expert_policy;     ///< valid when has_expert_policy
  bool has_expert_demo_returns = false;
  ReturnStats expert_demos;        ///< known returns of the expert demonstrations
  /// Reference for the ratio: "expert_demos" when demo returns are known, else
  /// "expert_policy", else "none".
  std::string expert_reference = "none";
  double expert_return = 0;        ///< mean return of the reference
  double return_ratio = 0;         ///< learner pooled mean / expert_return (NaN without reference)

  /// @brief Correlation set (target EvaluationConfig::correlation_trajectories): a third from
  ///        the expert (expert_policy rollouts if an expert policy is given, else expert demos
  ///        with known returns, first ones in order), a third from the non-expert (non-expert
  ///        policy rollouts, else non-expert demos with known returns), the rest from learner
  ///        rollouts; every shortfall of the first two parts is filled with learner rollouts.
  std::vector<CorrelationPart> correlation_mix;
  std::vector<CorrelationSample> correlation_samples;
  double pearson = 0;  ///< Pearson(learned, ground truth) over correlation_samples (NaN if undefined)
  std::string pearson_note;  ///< why pearson is NaN ("" when defined)
  /// Pearson over the expert and non-expert samples only: whether the reward orders trajectories
  /// it was not trained against (the learner's own rollouts can dominate @c pearson).
  double pearson_without_learner = 0;
  std::string pearson_without_learner_note;  ///< why it is NaN ("" when defined)

  /// W_1 / W_2 between expert demo states and the learner's evaluation-rollout states, both
  /// divided by the reward model's normalizer scale (z-score: expert-std units).
  double wasserstein1 = 0;
  double wasserstein2 = 0;
  int wasserstein_states_used = 0;
  int expert_states = 0;
  int learner_states = 0;
  std::string wasserstein_units;  ///< e.g. "zscore (normalizer scale)"
  std::string wasserstein_label = "normalizer units";  ///< TrajectoryReward::scale_label

  /// @brief The verdict without a ground truth (core::DemoReference): the learner's
  ///        evaluation-rollout states against the expert demos' states, and episode lengths.
  core::Verdict verdict;
  /// The same verdict on the non-expert demos (not measured when none are given): what a
  /// learner that does not do what the demos do looks like to it.
  core::Verdict non_expert_verdict;
  /// The same verdict on the expert policy's evaluation rollouts (not measured without one):
  /// what a learner that does it looks like to it.
  core::Verdict expert_policy_verdict;

  double wall_s = 0;

  /// YAML document of every field (the correlation samples as one flow row each).
  std::string toYaml() const;
  /// Readable summary table.
  std::string table() const;
};

/// @brief Run the evaluation.
/// @param log receives progress lines (may be empty)
/// @throw std::invalid_argument for a bad config, no expert trajectories, a returns vector
///        whose size differs from its trajectories, a trajectory or policy whose dimensions
///        do not match the task or the reward model (names which).
/// @throw std::runtime_error when a policy file cannot be read (names the file).
/// @brief The expert policy `treward evaluate` compares with by default: for a task file,
///        `<its name>_expert.bin` beside it, else the package's
///        `data/policies/<name>_expert.bin` (name: the shipped task's, or the robot's
///        `robot.name`, else the file's stem); "" when neither exists.
std::string defaultExpertPolicy(const std::string& task);

EvaluationResult evaluatePolicy(const EvaluationConfig& config, const EvaluationInputs& inputs,
                                const std::function<void(const std::string&)>& log = {});

}  // namespace treward::learn
