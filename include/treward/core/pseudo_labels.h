#pragma once
/// @file pseudo_labels.h
/// @brief Pseudo-labels Y = log P(tau) of trajectories from Gaussian KDEs of the states
///        (paper, section "Pseudo labels").
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/kde.h"
#include "treward/core/types.h"

namespace treward::core {

/// How log P(tau) is formed.
enum class LabelMode {
  /// log P(s_1) + sum_{t=1}^{T-1} [log P(s_t, s_t+1) - log P(s_t)], with a KDE of the marginal
  /// P(s) and one of consecutive pairs P(s_t, s_t+1) (2d dimensions) (paper, default)
  Joint,
  /// sum_t log P(s_t) with the marginal KDE only (authors' code)
  Marginal
};

/// @brief Parse "joint" / "marginal" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
LabelMode parseLabelMode(const std::string& name);
/// Name as accepted by parseLabelMode().
std::string toString(LabelMode mode);

/// Options of computePseudoLabels().
struct PseudoLabelOptions {
  LabelMode mode = LabelMode::Joint;
  /// Used for both KDEs (the pair KDE's rule uses 2d and the number of pairs); when
  /// subsampling, the pair KDE uses seed + 1.
  KdeOptions kde;
};

/// Labels and what they were computed from.
struct PseudoLabels {
  Eigen::VectorXd log_p;  ///< one label per trajectory
  /// log P(s) at every state, trajectories concatenated in order
  Eigen::VectorXd state_log_density;
  /// log P(s_t, s_t+1) at every consecutive pair, trajectories concatenated (Joint mode only)
  Eigen::VectorXd pair_log_density;
  std::size_t num_states = 0;
  std::size_t num_pairs = 0;
  double marginal_factor = 0.0;  ///< bandwidth factor (scipy) or h (sklearn) of P(s)
  double joint_factor = 0.0;     ///< same for P(s_t, s_t+1) (Joint mode)
  int marginal_rank = 0;         ///< directions kept by the marginal KDE (see GaussianKde::rank)
  int joint_rank = 0;
  double marginal_seconds = 0.0;  ///< fit + evaluation wall time of the marginal KDE
  double joint_seconds = 0.0;
  double marginal_cpu_seconds = 0.0;  ///< the same in process CPU time (all threads)
  double joint_cpu_seconds = 0.0;
  /// Mean estimated relative error of the densities caused by subsampling (0 when exact).
  double marginal_subsample_error = 0.0;
  double joint_subsample_error = 0.0;
};

/// @brief log P(tau) of one trajectory from its per-state log-densities (T values) and, in
///        Joint mode, its per-pair log-densities (T - 1 values). A one-state trajectory gets
///        log P(s_1) in both modes.
/// @throw std::invalid_argument if the sizes do not fit (Joint: pairs = states - 1).
double trajectoryLogProbability(const Eigen::Ref<const Eigen::VectorXd>& state_log_density,
                                const Eigen::Ref<const Eigen::VectorXd>& pair_log_density,
                                LabelMode mode);

/// @brief Fit the KDE(s) on all states (and all consecutive pairs [s_t, s_t+1]) of
///        @p trajectories and label every trajectory. The trajectories should already be
///        normalized (as the selection does).
/// @throw std::invalid_argument if there are no trajectories, one is empty, dimensions differ,
///        a value is not finite, or Joint mode has fewer than 2 consecutive pairs in total.
PseudoLabels computePseudoLabels(const std::vector<StateTrajectory>& trajectories,
                                 const PseudoLabelOptions& options = {});

}  // namespace treward::core
