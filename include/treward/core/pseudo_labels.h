#pragma once
/// @file pseudo_labels.h
/// @brief Pseudo-labels Y = log P(tau) of trajectories from Gaussian KDEs of the states
///        (paper, section "Pseudo labels").
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/strings.h"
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
/// The names of the modes, for config readers.
const EnumNames<LabelMode>& labelModeNames();

/// Options of computePseudoLabels().
struct PseudoLabelOptions {
  LabelMode mode = LabelMode::Joint;
  /// Used for both KDEs (the pair KDE's rule uses 2d and the number of pairs); when
  /// subsampling, the pair KDE uses seed + 1.
  KdeOptions kde;
  /// Score each trajectory's states (and pairs) by a KDE of the *other* trajectories
  /// (GaussianKde::logDensityAtDataLeaveGroupOut): in many dimensions a point's own kernel
  /// dominates its density, which makes log P(tau) reward atypical trajectories; leaving the
  /// trajectory out removes that. Always exact.
  bool leave_one_out = false;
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

/// @brief log P(tau) of @p queries under KDEs fitted on @p reference (the same formula and
///        KDE options as computePseudoLabels(); leave_one_out does not apply, since the queries
///        are not reference points). Scores e.g. non-expert trajectories on the same footing as
///        leave-one-out expert labels.
/// @throw std::invalid_argument as computePseudoLabels(), or if a query's dimension differs.
Eigen::VectorXd labelTrajectories(const std::vector<StateTrajectory>& reference,
                                  const std::vector<StateTrajectory>& queries,
                                  const PseudoLabelOptions& options = {});

}  // namespace treward::core
