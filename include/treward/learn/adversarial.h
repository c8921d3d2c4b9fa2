#pragma once
/// @file adversarial.h
/// @brief The adversarial baselines of the results table: state-only GAIL and AIRL over the
///        same SAC, replay, budget and demonstrations as the transparent reward's IRL. ROS-free;
///        `treward learn --mode gail|airl` runs them (learn::runAdversarialLearning).
///
/// The loop: SAC collects irl.sac_steps_first, then irl.sac_steps_per_iteration env steps per
/// iteration, as in IRL. Every adversarial.update_every env steps the discriminator takes
/// adversarial.updates Adam steps on expert (s, s') pairs of the bag against learner
/// transitions from the newest adversarial.learner_window of the replay buffer. SAC's reward
/// is computed from the discriminator of the moment whenever a batch is sampled
/// (rl::ReplayBuffer::setRewardFunction), so the whole buffer follows the discriminator, as
/// the IRL's relabelled replay follows theta. Each iteration ends with the learner's rollouts
/// (ground-truth return, x-velocity, W1), as in IRL.
///
/// Rewards (the network never sees actions):
///  - GAIL: D(s, s') on the standardised pair, learner reward -log(1 - D) = softplus(logit).
///  - AIRL: f(s, s') = g(s) + gamma h(s') - h(s); logit f - log pi(a|s). A learner transition
///    uses log pi of its stored action under the current policy; the bag has no actions, so an
///    expert transition uses log pi of an action sampled from the policy at s (a one-sample
///    estimate of -H(pi(.|s))). SAC's reward is f(s, s'): SAC's own entropy bonus stands for
///    the -log pi of the AIRL reward log D - log(1 - D). g(s) is the recovered reward.
#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "treward/core/types.h"
#include "treward/learn/evaluate.h"
#include "treward/learn/learner.h"
#include "treward/learn/run_config.h"
#include "treward/rl/discriminator.h"
#include "treward/sim/vec_env.h"

namespace treward::learn {

/// The expert's (s, s') pairs of the demonstrations.
struct ExpertTransitions {
  RowMatrixXd s, s_next;
  Eigen::VectorXd terminal;  ///< 1 on the last pair of a trajectory that ended before the time limit
  /// @brief Consecutive pairs of every trajectory (one with fewer than 2 states gives none).
  /// @param max_episode_steps a trajectory shorter than this ended by termination
  /// @throw std::invalid_argument if there is no pair or the dimensions differ.
  static ExpertTransitions of(const std::vector<StateTrajectory>& trajectories, int max_episode_steps);
  Eigen::Index size() const { return s.rows(); }
};

/// @brief The reward of an adversarial run: a discriminator with its input standardisation.
///        One code path computes it for SAC's batches (during learning) and for `treward
///        evaluate` (from discriminator.bin).
class AdversarialReward {
 public:
  /// @brief A new, untrained discriminator of @p kind (gail or airl) with @p cfg's settings.
  /// @param mean, scale the states' standardisation (the expert's mean and std)
  /// @throw std::invalid_argument for kind irl or bad settings.
  AdversarialReward(LearnerKind kind, const AdversarialConfig& cfg, double gamma, Eigen::VectorXd mean, Eigen::VectorXd scale,
                    uint64_t seed);
  /// @brief From a discriminator file (with its optimiser state when it has one).
  /// @throw std::invalid_argument if the file's parameters do not fit its architecture.
  explicit AdversarialReward(const rl::DiscriminatorFile& file);
  /// @brief Read discriminator.bin. @throw std::runtime_error naming the file.
  static AdversarialReward load(const std::string& path);
  /// @brief Take the parameters, standardisation and (when present) optimiser state of @p file,
  ///        keeping this object's training settings (a resumed run).
  /// @throw std::invalid_argument for another kind or architecture.
  void restore(const rl::DiscriminatorFile& file);
  /// @brief The file contents (@p with_optimiser: the Adam state too, for checkpoints).
  rl::DiscriminatorFile toFile(bool with_optimiser) const;

  LearnerKind kind() const { return kind_; }
  /// The same as the rl layer's discriminator kind.
  rl::DiscriminatorKind discriminatorKind() const {
    return kind_ == LearnerKind::Gail ? rl::DiscriminatorKind::Gail : rl::DiscriminatorKind::Airl;
  }
  int stateDim() const { return static_cast<int>(mean_.size()); }
  int parameterCount() const;
  /// "GAIL discriminator D(s, s'), MLP 34-64-64-1, 6337 parameters" and the like.
  std::string description() const;

  /// @brief The learner's reward per transition (GAIL: softplus(logit(s, s')); AIRL: f(s, s')).
  Eigen::VectorXd transitionReward(const RowMatrixXd& s, const RowMatrixXd& s_next,
                                   const Eigen::VectorXd& terminal) const;
  /// @brief What evaluate correlates with the ground truth: GAIL: the sum of the learner's
  ///        reward over the trajectory's pairs; AIRL: the sum of g(s_t) over its states.
  double trajectoryReturn(const StateTrajectory& t) const;
  /// @brief The reward of a trajectory's states, one value per state (AIRL: g(s_t); GAIL:
  ///        reward of (s_t, s_t+1), the last state 0): what `/reward` would serve.
  Eigen::VectorXd stateRewards(const StateTrajectory& t) const;

  /// @brief One discriminator step; @p expert and @p learner are raw states.
  /// @param learner_log_pi, expert_log_pi AIRL only (ignored by GAIL)
  rl::ClassifierLoss update(const ExpertTransitions& expert_batch, const ExpertTransitions& learner_batch,
                            const Eigen::VectorXd& expert_log_pi, const Eigen::VectorXd& learner_log_pi);

 private:
  RowMatrixXd standardise(const RowMatrixXd& s) const;
  LearnerKind kind_;
  std::vector<int> hidden_;
  double gamma_;
  Eigen::VectorXd mean_, scale_;
  std::unique_ptr<rl::GailDiscriminator> gail_;
  std::unique_ptr<rl::AirlDiscriminator> airl_;
};

/// @brief The network's reward for `treward evaluate` (AdversarialReward::trajectoryReturn;
///        the Wasserstein distance in units of the expert's per-dimension std).
TrajectoryReward trajectoryReward(std::shared_ptr<const AdversarialReward> reward, const std::string& task);

/// Discriminator statistics of one iteration (means over its steps).
struct DiscriminatorRecord {
  int iteration = 0;
  int steps = 0;
  double loss = 0;
  double accuracy_expert = 0;
  double accuracy_learner = 0;
  double mean_reward_expert = 0;   ///< learner reward of the last step's expert rows
  double mean_reward_learner = 0;  ///< ... and of its learner rows
};

/// @brief An adversarial baseline (gail, airl) on the one learner loop (learn::Learner).
///
/// Run directory, beyond the loop's: `discriminator.bin` (rl::DiscriminatorFile),
/// `discriminator.yaml` (kind, architecture, parameter count, reward form, standardisation),
/// `discriminator.csv` (one DiscriminatorRecord per iteration). metrics.csv's learning_rate is
/// the discriminator's, its grad_norm the discriminator's mean loss.
class AdversarialLearner : public Learner {
 public:
  /// @param expert the expert's trajectories (the bag's): the discriminator's class 1, the
  ///        standardisation, the expert-state resets and W1
  /// @throw std::invalid_argument if cfg.learner is not gail or airl, there are no
  ///        expert pairs or their dimension is not the task's.
  AdversarialLearner(RunConfig cfg, const std::vector<StateTrajectory>& expert, std::string run_dir);
  ~AdversarialLearner() override;

  /// The discriminator's reward.
  const AdversarialReward* reward() const { return reward_.get(); }
  const std::vector<DiscriminatorRecord>& discriminatorHistory() const { return disc_history_; }
  std::string report(const IterationRecord& r) const override;
  Description describe() const override;

 protected:
  void begin(int it, IterationRecord& rec, const LogFn& log) override;
  void train(int it, long steps, const LogFn& log) override;
  void update(int it, const std::vector<Rollout>& rolls, IterationRecord& rec, const LogFn& log) override;
  io::CheckpointFields save(const IterationRecord& rec, const std::string& checkpoint_dir,
                            const std::string& tag) override;
  std::vector<std::string> restore(const io::CheckpointState& state, const std::string& checkpoint_dir,
                                   const std::string& state_file, std::vector<IterationRecord>& history) override;

 private:
  void discriminatorRound(DiscriminatorRecord& acc);

  ExpertTransitions expert_;
  std::unique_ptr<AdversarialReward> reward_;
  std::mt19937_64 rng_;
  DiscriminatorRecord current_;  ///< the iteration in progress
  std::vector<DiscriminatorRecord> disc_history_;
};

/// The checkpoint's history columns of the discriminator's statistics (DiscriminatorRecord).
const std::vector<std::string>& discriminatorColumns();

/// @brief The per-dimension std of @p states (population; at least 1e-3 for a constant
///        dimension): the adversarial standardisation and the W1 units of the baselines.
Eigen::VectorXd expertScale(const RowMatrixXd& states);

/// @brief @p steps env steps of SAC in rounds: up to each multiple of @p every env steps (the
///        vectorised envs may step past it), then @p round once one is crossed at or after
///        @p warmup env steps; a progress line every 20 s with the mean loss @p loss() (NaN:
///        none yet). The adversarial learners' schedule, which the ground-truth reference keeps.
void trainInRounds(SacTrainer& trainer, int it, long steps, long every, long warmup, const std::function<void()>& round,
                   const std::function<double()>& loss, const LogFn& log);

/// @brief One-line summary of an adversarial iteration, as `treward learn` prints it:
///        "iteration i/M  D loss l (accuracy expert a, learner b; reward expert x, learner y)
///        return(gt) m +- s  vx v  W1 w  env steps n (+k)  t s  ETA e s".
std::string adversarialSummary(const IterationRecord& r, const DiscriminatorRecord& d, int iterations);

}  // namespace treward::learn
