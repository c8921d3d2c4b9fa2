#pragma once
/// @file sac_core.h
/// @brief The numerical core of SAC, templated on the scalar: float for training (wrapped by
///        Sac), double for the finite-difference gradient checks of the tests.
///
/// It holds the parameters, optimiser states and every workspace of the update, and knows
/// nothing about replay buffers, files or random number generators: the caller passes the
/// minibatch (actions already normalised to [-1, 1]) and the Gaussian noise.
///
/// Update (SB3 / CleanRL order, one gradient step each):
///  1. critic step: y = r + gamma (1 - d) (min_k Qt_k(s', a') - alpha logp(a'|s')), a' ~ pi(s');
///     loss 0.5 * sum_k mean((Q_k(s, a) - y)^2); Adam on both critics;
///  2. actor step: a~ = tanh(mu + sigma eps) for s; loss mean(alpha logp(a~|s) - min_k Q_k(s, a~))
///     with the critics just updated; Adam on the actor;
///  3. alpha step (auto_alpha): loss -log_alpha mean(logp + target_entropy), logp from step 2;
///  4. Polyak: Qt = (1 - tau) Qt + tau Q.
/// logp(a|s) = sum_j [-eps_j^2 / 2 - log sigma_j - log(2 pi) / 2 - 2 (log 2 - u_j - softplus(-2
/// u_j))], u = mu + sigma eps, log sigma clamped to [log_std_min, log_std_max] (zero gradient
/// outside).
///
/// Work decomposition: every step is split into regions of two lanes (critic 1 | critic 2; the
/// actor's next-state | current-state halves; the actor's weight | input gradients per layer)
/// that run on one or two threads with identical results.
#include <memory>
#include <vector>

#include "treward/rl/adam.h"
#include "treward/rl/mlp.h"
#include "treward/rl/lane_pair.h"
#include "treward/rl/sac_config.h"

namespace treward::rl {

/// @brief A minibatch as row-major arrays of n rows (actions normalised to [-1, 1]).
template <class S>
struct BatchRef {
  int n = 0;
  const S* obs = nullptr;       ///< n x obs_dim
  const S* act = nullptr;       ///< n x act_dim
  const S* reward = nullptr;    ///< n
  const S* next_obs = nullptr;  ///< n x obs_dim
  const S* done = nullptr;      ///< n (1 = terminal)
};

/// @brief Tanh-squashed Gaussian head on the actor output (n x 2A: mean | log_std).
/// All n x A arrays are contiguous row-major.
/// @param eps   standard normal noise, or null for the deterministic action tanh(mean) (then
///              only @p a is written).
/// @param a     output actions in [-1, 1].
/// @param logp  n log-probabilities.
/// @param sigma clamped standard deviations exp(clamp(log_std)).
/// @param work  n x A scratch.
template <class S>
void squashForward(int n, int act_dim, const S* out, const S* eps, S log_std_min, S log_std_max,
                   S* a, S* logp, S* sigma, S* work);

/// @brief Backward of squashForward: given dL/da (n x A) and dL/dlogp (n values), the gradient
///        w.r.t. the actor output dout (n x 2A), through the reparameterisation.
template <class S>
void squashBackward(int n, int act_dim, const S* out, const S* eps, const S* a, const S* sigma,
                    const S* da, const S* dlogp, S log_std_min, S log_std_max, S* dout);

/// @brief Actor forward pass and squashing for n observations (row stride @p ldobs): the one
///        function behind Sac::act, SacCore::policy and Policy, so all give identical actions.
/// @param eps null for the deterministic action tanh(mean); otherwise @p logp and @p sigma
///            (n, n x A) are written too. @p work: n x A scratch.
/// For bit-reproducible results pass Eigen-allocated (aligned) output buffers: vectorised
/// element-wise functions treat the unaligned head of a buffer with scalar code.
template <class S>
void actorPolicy(const MlpShape& shape, const S* params, int n, const S* obs, int ldobs,
                 const S* eps, S log_std_min, S log_std_max, MlpActivations<S>& acts, S* a_norm,
                 S* logp, S* sigma, S* work);

/// @brief Map normalised actions in [-1, 1] to [low, high]: low + (a + 1) (high - low) / 2.
void scaleActions(int n, int act_dim, const float* a_norm, const Eigen::VectorXf& low,
                  const Eigen::VectorXf& high, float* a_env);
/// @brief Inverse of scaleActions (values outside the bounds map outside [-1, 1]).
void unscaleActions(int n, int act_dim, const float* a_env, const Eigen::VectorXf& low,
                    const Eigen::VectorXf& high, float* a_norm);

/// @brief Parameters, optimiser states and workspaces of SAC; see the file comment.
template <class S>
class SacCore {
 public:
  /// @throw std::invalid_argument from SacConfig::validate().
  explicit SacCore(const SacConfig& cfg);
  ~SacCore();

  /// @brief PyTorch-style initialisation of actor and critics; targets copy the critics;
  ///        log alpha = log(init_alpha); optimiser states reset.
  void initParams(std::mt19937_64& rng);

  /// @brief One SAC update on @p batch with noise @p eps_next (for a' ~ pi(s')) and
  ///        @p eps_cur (for the actor step), both n x act_dim.
  UpdateStats update(const BatchRef<S>& batch, const S* eps_next, const S* eps_cur);

  /// @brief Critic loss of the critic step (no parameter change); when @p grad is not null it
  ///        receives dLoss/d(critic parameters), 2 * criticSize() values [critic 1 | critic 2].
  S criticLoss(const BatchRef<S>& batch, const S* eps_next, S* grad);
  /// @brief Actor loss of the actor step at the current parameters; when @p grad is not null
  ///        it receives dLoss/d(actor parameters). @p mean_logp receives mean(logp).
  S actorLoss(const BatchRef<S>& batch, const S* eps_cur, S* grad, S* mean_logp = nullptr);
  /// @brief Alpha loss -log_alpha (mean_logp + target_entropy) and its derivative w.r.t.
  ///        log alpha.
  S alphaLoss(S mean_logp, S* grad) const;

  /// @brief Policy actions in [-1, 1] for n observations (eps null = deterministic).
  void policy(int n, const S* obs, const S* eps, S* a_norm, S* logp = nullptr);

  const SacConfig& config() const { return cfg_; }
  const MlpShape& actorShape() const { return actor_shape_; }
  /// Parameters of one critic.
  std::size_t criticSize() const { return critic_shape_.paramCount(); }
  std::vector<S>& actorParams() { return actor_; }
  const std::vector<S>& actorParams() const { return actor_; }
  /// Both critics, [critic 1 | critic 2].
  std::vector<S>& criticParams() { return critics_; }
  const std::vector<S>& criticParams() const { return critics_; }
  /// Both target critics, same layout.
  std::vector<S>& targetParams() { return targets_; }
  const std::vector<S>& targetParams() const { return targets_; }
  S& logAlpha() { return log_alpha_; }
  S logAlpha() const { return log_alpha_; }
  S alpha() const;
  Adam<S>& actorAdam() { return actor_adam_; }
  Adam<S>& criticAdam() { return critic_adam_; }
  Adam<S>& alphaAdam() { return alpha_adam_; }
  const Adam<S>& actorAdam() const { return actor_adam_; }
  const Adam<S>& criticAdam() const { return critic_adam_; }
  const Adam<S>& alphaAdam() const { return alpha_adam_; }
  /// Threads used by update() (1 or 2).
  int threads() const { return lanes_->threads(); }
  /// @brief Floating-point operations of the matrix products of one update at @p batch rows
  ///        (2 m n k per product; element-wise work not counted).
  double flopsPerUpdate(int batch) const;

 private:
  struct Lane;  // per-critic workspaces
  void resize(int n);
  void loadBatch(const BatchRef<S>& b);
  void actorForward(bool next, const S* eps);
  void criticForward(int k, int which);
  S criticTargetsAndLoss(const BatchRef<S>& b, S alpha);
  void criticBackward(int k);
  S actorLossAndSelect(S alpha);
  void criticBackwardPi(int k);
  void squashBackwardCur(S alpha);
  void actorBackwardParams(int l);
  void actorBackwardInput(int l);
  void adamCriticRange(int k);
  void polyakRange(int k);

  SacConfig cfg_;
  int O_, A_, X_;  // obs, act, critic input widths
  MlpShape actor_shape_, critic_shape_;
  std::vector<S> actor_, critics_, targets_;
  std::vector<S> actor_grad_, critic_grad_;
  S log_alpha_ = 0;
  Adam<S> actor_adam_, critic_adam_, alpha_adam_;
  std::unique_ptr<LanePair> lanes_;

  int n_ = -1;                            // rows the workspaces are sized for
  RowMat<S> xc_, xn_, xp_;                // critic inputs [obs | act], [next_obs | a'], [obs | a~]
  MlpActivations<S> act_next_, act_cur_;  // actor activations
  RowMat<S> sigma_next_, sigma_cur_, a_next_, a_cur_, eps_cur_, work_next_, work_cur_;
  Vec<S> logp_next_, logp_cur_, y_;
  MlpBackwardScratch<S> actor_scratch_;
  RowMat<S> dact_;  // dLoss/da~ (n x A)
  Vec<S> dlogp_;
  std::vector<std::unique_ptr<Lane>> lane_;
  MlpActivations<S> pol_acts_;  // policy() workspaces
  RowMat<S> pol_sigma_, pol_work_, pol_a_;
  Vec<S> pol_logp_;
};

extern template class SacCore<float>;
extern template class SacCore<double>;

}  // namespace treward::rl
