#pragma once
/// @file sac_trainer.h
/// @brief SAC on a MuJoCo task: vectorised env stepping, replay, updates, episode bookkeeping.
///        Used by expert training (ground-truth reward), IRL (learned reward, relabelled replay)
///        and `treward train-policy`.
#include <cstdint>
#include <atomic>
#include <stdexcept>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "treward/core/reward_model.h"
#include "treward/core/types.h"
#include "treward/rl/replay_buffer.h"
#include "treward/rl/sac.h"
#include "treward/sim/vec_env.h"

namespace treward::learn {

/// Configuration of SAC training on a task.
struct TrainConfig {
  std::string task = sim::kDefaultTask;
  int num_envs = 4;         ///< parallel environment copies (paper: 4)
  int env_threads = 1;      ///< threads stepping the envs (the SAC update owns the cores)
  long learning_starts = 10000;          ///< first transitions use uniform random actions
  double updates_per_transition = 1.0;   ///< gradient updates per env transition (UTD ratio)
  std::size_t buffer_capacity = 1000000;
  bool terminate_when_unhealthy = true;  ///< false during IRL (authors' choice)
  /// With terminate_when_unhealthy and a RewardModel: a terminal transition's learned reward
  /// treats the terminal state as absorbing, theta . phi(s_T) / (1 - gamma), the discounted
  /// value of staying in it for ever (what the episode would pay without termination). Without
  /// it, ending the episode is worth 0, so a learned reward that is negative in the states
  /// the learner visits teaches it to fall at once (the survival / termination bias of
  /// rewards learned from states; Kostrikov et al. 2019 add an absorbing state for it).
  bool absorbing_termination = false;
  int max_episode_steps = 1000;
  /// A prior on top of a learned reward, not part of it: the reward SAC trains on is
  /// R(s') - action_penalty * |a|^2 (a state-only reward cannot see torque; the ground truth of
  /// the MuJoCo tasks charges it). 0 = off (the default: the pure learned reward). Only with a
  /// RewardModel; the ground-truth reward already has its control cost.
  double action_penalty = 0.0;
  uint64_t seed = 0;
  rl::SacConfig sac;  ///< obs_dim / act_dim are filled from the task
};

/// One finished training episode.
struct EpisodeRecord {
  long env_steps = 0;          ///< total env transitions when it finished
  int length = 0;              ///< steps in the episode
  double return_gt = 0;        ///< ground-truth return
  double return_train = 0;     ///< return under the training reward (= gt without a model)
  bool terminated = false;     ///< ended by the health rule (not the time limit)
};

/// Progress snapshot passed to the progress callback.
struct TrainProgress {
  long env_steps = 0;
  long target_steps = 0;
  long updates = 0;
  double recent_return_gt = 0;     ///< mean ground-truth return of the last 10 episodes
  double recent_return_train = 0;  ///< same under the training reward
  int episodes = 0;
  double updates_per_s = 0;
  double env_steps_per_s = 0;
  double eta_s = 0;
};

/// @brief Where SacTrainer::train()'s wall time went (seconds, summed since construction or
///        the last resetTiming()).
struct TrainTiming {
  double updates_s = 0;  ///< SAC updates (Sac::update, incl. sampling the replay buffer)
  double env_s = 0;      ///< the rest: acting, env steps, rewards and features, buffer writes
  long updates = 0;      ///< updates counted in updates_s
};

/// @brief Thrown by SacTrainer::train() / resetAgent() when the stop flag is raised: the
///        trainer is then mid-way (use a checkpoint to continue, not this object).
class TrainingStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief Trains SAC on one task with either the ground-truth reward or a RewardModel.
///
/// With a RewardModel the replay buffer stores phi(next state) per transition and rewards are
/// recomputed as theta . phi at sampling time (relabelling), so setRewardWeights() changes the
/// reward of everything already stored. Terminal flags are stored only for health-rule
/// terminations, never for time-limit truncations.
class SacTrainer {
 public:
  /// @param reward  nullptr = ground-truth reward; otherwise the learned reward (its
  ///                monomials fix the feature vector; weights can change later)
  /// @throw std::invalid_argument if the reward model's dimension differs from the task's.
  explicit SacTrainer(const TrainConfig& cfg, std::shared_ptr<const core::RewardModel> reward = nullptr);

  /// @brief New reward weights (same monomials): every stored and future reward becomes
  ///        scale * theta . phi(next state) (minus TrainConfig::action_penalty * |a|^2).
  /// @param scale positive factor on the learned reward SAC trains on (1 = as learned); the
  ///        episodes' return_train stays in the learned reward's own units.
  /// @throw std::invalid_argument on a size mismatch or a scale that is not finite and > 0.
  void setRewardWeights(const Eigen::VectorXd& theta, double scale = 1.0);
  /// @brief A reward with more terms (feature induction): @p model holds the current terms
  ///        first, in the same order, then new ones. The replay buffer keeps its transitions and
  ///        gains the new terms' features, computed from the stored next states (scaled as
  ///        absorbing terminal states are); then setRewardWeights(model->weights(), scale).
  /// @throw std::invalid_argument with the ground-truth reward, or if @p model's first terms,
  ///        dimension or normalizer are not the current model's.
  void setRewardModel(std::shared_ptr<const core::RewardModel> model, double scale = 1.0);
  /// Terms of the learned reward SAC trains on (0 with the ground-truth reward).
  int rewardTerms() const { return reward_ ? reward_->numTerms() : 0; }
  /// The factor of the last setRewardWeights() (1 until then).
  double rewardScale() const { return reward_scale_; }

  /// @brief A reward computed per sampled batch (rl::ReplayBuffer::setRewardFunction): every
  ///        SAC update then trains on @p fn's rewards for the stored transitions, whatever was
  ///        stored (the adversarial baselines' discriminator reward). Empty = off.
  void setRewardFunction(std::function<void(rl::Batch&)> fn) { buffer_->setRewardFunction(std::move(fn)); }

  /// @brief Expert-state resets ("IRL without RL", Swamy et al. 2023): from now on each
  ///        training episode starts, with probability @p probability, from a random row of
  ///        @p observations (the task's observation layout) instead of the normal reset. The
  ///        coordinates the observation leaves out (x, and y for Ant) keep their reset value;
  ///        the dynamics do not depend on them. Episodes in progress are not touched.
  /// @throw std::invalid_argument if the columns differ from the task's observation size,
  ///        there are no rows while probability > 0, or probability is outside [0, 1].
  void setResetStates(RowMatrixXd observations, double probability);

  /// @brief Replace the agent (actor, critics, temperature and their optimizers) by a fresh
///        one seeded with @p seed, keeping the replay buffer, the environments and the counters,
///        then run @p extra_updates gradient updates on the (relabelled) buffer. Against the
///        primacy bias (Nikishin et al. 2022): an agent trained on early IRL rewards stays in
///        the gait it found first; a fresh one relearns from all the data under the current
///        reward.
  void resetAgent(uint64_t seed, long extra_updates = 0);

  /// @brief Collect @p env_steps more transitions (and the matching updates).
  /// @param progress called about every @p progress_every_s seconds and at the end
  void train(long env_steps, const std::function<void(const TrainProgress&)>& progress = {},
             double progress_every_s = 10.0);

  /// @brief A flag that train() and resetAgent() check every env step / update: when it
  ///        becomes true they throw TrainingStopped within milliseconds (Ctrl-C). nullptr = none.
  void setStopFlag(const std::atomic<bool>* stop) { stop_ = stop; }

  /// Deterministic actions for a batch of observations (n x obs_dim) -> (n x act_dim).
  void act(const Eigen::Ref<const RowMatrixXd>& obs, RowMatrixXd& actions);

  rl::Sac& sac() { return *sac_; }
  const rl::ReplayBuffer& buffer() const { return *buffer_; }
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  long envSteps() const { return env_steps_; }
  /// Wall time of train() and resetAgent() by phase, since construction or resetTiming().
  const TrainTiming& timing() const { return timing_; }
  void resetTiming() { timing_ = TrainTiming{}; }
  const TrainConfig& config() const { return cfg_; }
  int obsDim() const { return env_->obsDim(); }
  int actDim() const { return env_->actDim(); }

  /// @brief Save SAC (@p path + ".sac"), the trainer's counters (@p path, written last) and,
  ///        when @p with_buffer, the replay buffer incrementally: a new file beside @p path holds
  ///        the transitions added since this trainer's last save, and @p path lists the files
  ///        that together hold the buffer (a whole state, then chunks in order). The whole state
  ///        is written again on the first save, after stored transitions changed (feature
  ///        induction appends columns) and once the chunks since it exceed the capacity.
  /// @throw std::runtime_error naming the file that could not be written.
  void saveCheckpoint(const std::string& path, bool with_buffer) const;
  /// @brief Remove the replay-buffer files in the folder of the last saveCheckpoint() that it
  ///        does not list. Call it once that checkpoint is the one a resume reads (an earlier
  ///        checkpoint names files of its own until then).
  void removeUnlistedBufferFiles() const;
  /// @brief Restore what saveCheckpoint wrote (also the format before the incremental buffer,
  ///        the buffer inside the ".sac" file). Episodes in progress restart from a reset. A
  ///        buffer saved with a smaller capacity than this trainer's `buffer_capacity` grows to
  ///        it, keeping every transition (rl::ReplayBuffer::growCapacity()).
  /// @throw std::runtime_error naming the file that is missing, corrupted or does not fit
  ///        (also a buffer saved with a larger capacity than this trainer's).
  void loadCheckpoint(const std::string& path, bool with_buffer);

 private:
  void resetEnv(int i);
  TrainConfig cfg_;
  std::shared_ptr<const core::RewardModel> reward_;
  double reward_scale_ = 1.0;
  std::unique_ptr<sim::VecEnv> env_;
  std::unique_ptr<rl::Sac> sac_;
  std::unique_ptr<rl::ReplayBuffer> buffer_;
  std::mt19937_64 rng_;
  long env_steps_ = 0;
  uint64_t episode_counter_ = 0;
  RowMatrixXd obs_, next_obs_, actions_;
  std::vector<sim::StepInfo> info_;
  std::vector<double> ep_gt_, ep_train_;
  std::vector<int> ep_len_;
  std::vector<EpisodeRecord> episodes_;
  double update_debt_ = 0;
  TrainTiming timing_;
  // The replay-buffer files of the last saveCheckpoint() (or of the loaded checkpoint).
  struct BufferFiles {
    std::string dir;                 // their folder
    std::vector<std::string> names;  // a whole state, then chunks
    std::uint64_t saved_to = 0;      // buffer_->added() at the newest
    std::uint64_t whole_at = 0;      // buffer_->added() at the whole state
    std::uint64_t layout = 0;        // buffer_->layoutRevision() then
  };
  mutable BufferFiles buffer_files_;
  RowMatrixXd reset_states_;   // expert observations for expert-state resets
  double reset_prob_ = 0.0;
  const std::atomic<bool>* stop_ = nullptr;
  void checkStop() const {
    if (stop_ && stop_->load(std::memory_order_relaxed)) throw TrainingStopped("SAC training stopped");
  }
};

}  // namespace treward::learn
