#pragma once
/// @file sac.h
/// @brief Soft Actor-Critic agent (float32, Eigen): acting, updates, checkpoints, policy files.
///
/// A training loop outside the rl layer drives it:
/// @code
///   Sac sac(cfg);                      // cfg.obs_dim/act_dim/seed/threads/action bounds
///   ReplayBuffer buf(1000000, cfg.obs_dim, cfg.act_dim);
///   for (step...) {
///     if (step < learning_starts) sac.randomActions(1, a); else sac.act(obs, 1, a, false);
///     env.step(a) -> next_obs, r, terminated, truncated;
///     buf.add(obs, a, r, next_obs, terminated);   // terminated only; NOT truncated
///     if (step >= learning_starts) sac.update(buf);
///     obs = (terminated || truncated) ? env.reset() : next_obs;
///   }
///   sac.savePolicy("expert.policy");
/// @endcode
#include <memory>
#include <random>
#include <string>

#include "treward/core/types.h"
#include "treward/rl/policy.h"
#include "treward/rl/replay_buffer.h"
#include "treward/rl/sac_config.h"

namespace treward::rl {

template <class S>
class SacCore;

/// @brief Soft Actor-Critic with twin critics, target networks and automatic entropy tuning.
///
/// Reproducible: one std::mt19937_64 seeded with cfg.seed drives initialisation, minibatch
/// sampling, the update's noise and stochastic actions, so the same seed and the same sequence
/// of calls give bit-identical results (for any thread count: the update's work decomposition
/// does not depend on it). With cfg.threads = 2 the agent owns one worker thread for update().
/// Not thread-safe: call one method at a time (a Policy copy can act concurrently).
///
/// Checkpoint format (saveCheckpoint), little-endian: magic "TRWSACK1" | u32 version = 1 |
/// i32 obs_dim, act_dim, n_hidden, hidden[n_hidden] | f64 gamma, tau, lr, init_alpha,
/// target_entropy, log_std_min, log_std_max | i32 batch_size | u8 auto_alpha | u64 seed |
/// f32 action_low[act], action_high[act] | i64 updates | string rng state | vectors (u64 n +
/// f32 data) of actor, critics [Q1|Q2], targets, then f32 log_alpha | Adam states of actor,
/// critics, log_alpha (i64 step, vector m, vector v) | u8 has_buffer [+ ReplayBuffer::save dump]
/// | u64 checksum of all preceding bytes. Vectors are (u64 count, data).
class Sac {
 public:
  /// @throw std::invalid_argument from SacConfig::validate().
  explicit Sac(const SacConfig& cfg);
  ~Sac();
  Sac(Sac&&) noexcept;
  Sac& operator=(Sac&&) noexcept;

  /// @brief Actions for n observations (row-major n x obs_dim) into @p actions (n x act_dim),
  ///        scaled into [action_low, action_high]. Stochastic actions draw noise from the
  ///        agent's generator.
  void act(const float* obs, int n, float* actions, bool deterministic);
  /// @brief Uniformly random actions in the bounds (for the warm-up phase), from the agent's
  ///        generator.
  void randomActions(int n, float* actions);

  /// @brief One update: sample batch_size transitions, one gradient step on the critics, the
  ///        actor and alpha, then Polyak averaging of the targets.
  /// @throw std::invalid_argument if the buffer's dims differ from the agent's;
  ///        std::runtime_error if the buffer is empty.
  UpdateStats update(const ReplayBuffer& buffer);

  /// Number of updates done (restored by loadCheckpoint).
  long updates() const { return updates_; }
  /// Current entropy coefficient.
  double alpha() const;
  const SacConfig& config() const { return cfg_; }
  /// Threads used by update().
  int threads() const;
  /// @brief FLOPs of the matrix products of one update (see SacCore::flopsPerUpdate).
  double flopsPerUpdate() const;

  /// @brief Save networks, Adam states, alpha, the update counter, the generator state and,
  ///        when @p buffer is given, the replay buffer, atomically.
  /// @throw std::runtime_error naming the path on I/O failure.
  void saveCheckpoint(const std::string& path, const ReplayBuffer* buffer = nullptr) const;
  /// @brief Restore a checkpoint: continuing afterwards gives bit-identical results to never
  ///        having stopped (with the same SacConfig and thread-independent decomposition).
  ///        Hyper-parameters that do not change shapes (lr, gamma, tau, batch_size, alpha
  ///        settings, threads) are those of this object's config.
  /// @param buffer when not null, replaced by the buffer stored in the checkpoint.
  /// @throw std::runtime_error naming the path and the problem (unreadable, wrong magic,
  ///        version, size mismatch with this agent, truncated, checksum, no buffer stored).
  void loadCheckpoint(const std::string& path, ReplayBuffer* buffer = nullptr);

  /// @brief The actor as a deployable Policy.
  Policy policy() const;
  /// @brief Write the actor-only policy file (see Policy). @throw std::runtime_error.
  void savePolicy(const std::string& path) const;

  /// Numerical core (parameters, optimiser states), for inspection and tests.
  SacCore<float>& core() { return *core_; }
  const SacCore<float>& core() const { return *core_; }
  /// The agent's random generator.
  std::mt19937_64& rng() { return rng_; }

 private:
  SacConfig cfg_;
  std::unique_ptr<SacCore<float>> core_;
  std::mt19937_64 rng_;
  Eigen::VectorXf low_, high_;
  long updates_ = 0;
  Batch batch_;
  RowMatrixXf act_norm_, eps_next_, eps_cur_, act_eps_, act_out_;
};

}  // namespace treward::rl
