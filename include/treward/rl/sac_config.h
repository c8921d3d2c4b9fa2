#pragma once
/// @file sac_config.h
/// @brief Hyper-parameters of Soft Actor-Critic and the statistics of one update.
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "treward/core/numbers.h"
#include "treward/rl/gemm.h"

namespace treward::rl {

/// @brief SAC hyper-parameters (defaults: SB3 / the paper's appendix).
struct SacConfig {
  int obs_dim = 0;                    ///< observation size (> 0)
  int act_dim = 0;                    ///< action size (> 0)
  std::vector<int> hidden{256, 256};  ///< hidden layer widths of actor and critics
  double gamma = 0.99;                ///< discount
  double tau = 0.005;                 ///< Polyak coefficient of the target critics
  double lr = 3e-4;                   ///< Adam learning rate (actor, critics and log alpha)
  int batch_size = 256;               ///< minibatch size of update()
  double init_alpha = 1.0;            ///< initial entropy coefficient
  bool auto_alpha = true;             ///< tune alpha towards target_entropy
  double target_entropy = std::numeric_limits<double>::quiet_NaN();  ///< NaN = -act_dim
  double log_std_min = -20.0;  ///< clamp of the policy's log standard deviation
  double log_std_max = 2.0;
  std::uint64_t seed = 0;      ///< seeds initialisation, sampling and exploration noise
  /// Threads of update(): 1, or 2 (the update has two lanes; more counts as 2); 0 = auto, two
  /// where this process may use two CPUs or more (autoThreads()). Results do not depend on it.
  int threads = 1;
  /// Arithmetic of the update's matrix products: fp32, or bf16 operands with fp32 accumulation,
  /// fp32 master weights and fp32 Adam (gemm::Precision; Bf16 needs gemm::bf16Available()), or
  /// Auto: bf16 where it is available, else fp32. The policy's actions (act()) stay fp32.
  gemm::Precision precision = gemm::Precision::Fp32;
  Eigen::VectorXf action_low;  ///< per-dimension action bounds; empty = [-1, 1]
  Eigen::VectorXf action_high;

  /// The ranges of the numeric fields, written once: validate() checks them, and the profile
  /// key table (learn::RunConfig's sac.* keys) reads them.
  static constexpr core::Interval kGammaRange{0.0, 1.0};
  static constexpr core::Interval kTauRange{0.0, 1.0, /*lo_open=*/true};
  static constexpr core::Interval kLrRange = core::above(0.0);
  static constexpr core::Interval kInitAlphaRange = core::above(0.0);

  /// @brief The threads update() runs on: threads, or autoThreads() when it is 0; in {1, 2}.
  int resolvedThreads() const;
  /// @brief Two when this process may use two CPUs or more (its affinity mask:
  ///        core::availableCpus()), else one.
  static int autoThreads();
  /// @brief The precision update() runs at: precision, with Auto resolved (Bf16 where
  ///        gemm::bf16Available(), else Fp32).
  gemm::Precision resolvedPrecision() const;
  /// @brief Check every field.
  /// @throw std::invalid_argument naming the field and the bad value.
  void validate() const;
  /// Target entropy actually used (-act_dim when target_entropy is NaN).
  double targetEntropy() const;
  /// Lower action bound actually used (the given one, or -1s).
  Eigen::VectorXf low() const;
  /// Upper action bound actually used (the given one, or +1s).
  Eigen::VectorXf high() const;
};

/// @brief Statistics of one update (all computed on that update's minibatch).
struct UpdateStats {
  double critic_loss = 0;  ///< 0.5 * (MSE(Q1, y) + MSE(Q2, y))
  double actor_loss = 0;   ///< mean(alpha * logp - min(Q1, Q2))
  double alpha = 0;        ///< entropy coefficient used in this update (before its own step)
  double entropy = 0;      ///< -mean(logp) of the policy samples of the batch
  double alpha_loss = 0;   ///< -log_alpha * mean(logp + target_entropy) (0 if !auto_alpha)
  double q_mean = 0;       ///< mean of Q1 and Q2 on the batch
};

}  // namespace treward::rl
