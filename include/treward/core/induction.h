#pragma once
/// @file induction.h
/// @brief Feature induction for the max-ent reward (Della Pietra, Della Pietra and Lafferty
///        1997): the candidate monomials ranked by their expectation gap between the expert's
///        states and a learner's. At weight 0 a candidate's log-likelihood gradient is that
///        gap, so the candidate with the largest normalised gap is the one whose addition
///        raises the likelihood most. ROS-free; used by the IRL loop (learn::IrlLearner).
#include <vector>

#include <Eigen/Core>

#include "treward/core/feature_expectations.h"
#include "treward/core/monomial.h"
#include "treward/core/normalizer.h"
#include "treward/core/types.h"

namespace treward::core {

/// How a candidate's gap is normalised.
enum class InductionGap {
  ExpertStd,  ///< (expert mean - learner mean) / expert std (per-state means and std)
  PooledStd,  ///< the same over the std of the expert and learner states pooled
  /// (mu_e - mu_a) / the std over the expert's trajectories of their feature expectation, with
  /// the IRL's own expectation (sum, mean, discounted): the log-likelihood gradient of the
  /// candidate at weight 0 over its spread across demos. Unlike the per-state gaps it sees how
  /// long the learner's episodes last (a walker that falls early has the expert's early states,
  /// but a smaller sum of its height).
  Trajectory,
  /// (expert mean - learner mean) / the learner's per-state std: the square root of twice the
  /// approximate log-likelihood gain of adding the candidate to the max-ent model, G ~ (E_expert
  /// - E_model)^2 / (2 Var_model) (Della Pietra, Della Pietra and Lafferty 1997), a variance under
  /// the model's (the learner's) distribution. A feature the learner holds nearly still (a robot
  /// that stands has no spread in its velocity) gains most; the learner's std is floored at a
  /// tenth of the expert's, so the gap stays finite (at most ten times the ExpertStd gap).
  Gain
};

/// One candidate's gap (per-state statistics in normalizer units).
struct CandidateGap {
  Monomial term;
  double gap = 0;           ///< signed normalised gap: > 0 when the expert has more of it
  /// per-state mean over the expert's states (InductionGap::Trajectory: the mean over the
  /// expert's trajectories of their feature expectation, mu_e)
  double expert_mean = 0;
  double learner_mean = 0;  ///< the same over the learner's states (trajectories: mu_a)
  double expert_std = 0;    ///< per-state std over the expert's states (trajectories: across them)
  double pooled_std = 0;    ///< per-state std over the expert's and learner's states together
  double learner_std = 0;   ///< per-state std over the learner's states
};

/// @brief The candidate set of the selection (every monomial of degree 1..max_degree of the
///        normalised state) with the expert's per-state moments computed once.
class GapRanker {
 public:
  /// @param normalizer  the reward model's (the selection's) normalizer
  /// @param max_degree  the candidates' largest degree (the selection's, 3)
  /// @param expert      the expert's demonstration states, one trajectory per entry
  /// @param expectation the IRL's feature expectation (InductionGap::Trajectory)
  /// @throw std::invalid_argument if there are no expert states, a trajectory's dimension is not
  ///        the normalizer's, or max_degree < 1.
  GapRanker(Normalizer normalizer, int max_degree, const std::vector<StateTrajectory>& expert,
            ExpectationOptions expectation = {});

  int numCandidates() const { return static_cast<int>(candidates_.size()); }
  const std::vector<Monomial>& candidates() const { return candidates_; }

  /// @brief Every candidate not in @p exclude, by |gap| descending (ties: candidate order).
  ///        Candidates that are constant on the expert's states (std below 1e-9, e.g. a power
  ///        of a clipped dimension) are skipped: their gap is not defined.
  /// @param learner the learner's states (its latest rollouts), one trajectory per entry
  /// @throw std::invalid_argument if @p learner holds no states or has the wrong dimension.
  std::vector<CandidateGap> rank(const std::vector<StateTrajectory>& learner, const std::vector<Monomial>& exclude,
                                 InductionGap how) const;

  /// @brief The terms an induction adds: rank()'s candidates with |gap| >= @p min_gap in order,
  ///        at most @p count, each made as simple as the states allow.
  ///
  /// A candidate is replaced by its lowest-degree divisor (a monomial of some of its factors:
  /// `torso_vx` for `torso_qw^2*torso_vx`) when the two are correlated at |r| >= @p max_correlation
  /// over the expert's and the learner's states and the divisor's own |gap| is >= @p min_gap: a
  /// product with a factor the states hold nearly constant carries the same statistic as the
  /// divisor, with more factors to read. A term correlated at |r| >= @p max_correlation with one
  /// of @p model_terms or with a term chosen before it is skipped (a near-copy adds no statistic
  /// and leaves the reward step ill-conditioned). With @p max_correlation > 1 this is rank()'s
  /// first @p count with |gap| >= @p min_gap.
  /// @param model_terms the reward's current terms (excluded from the candidates, as in rank())
  /// @throw std::invalid_argument as rank(); if @p max_correlation <= 0.
  std::vector<CandidateGap> choose(const std::vector<StateTrajectory>& learner, const std::vector<Monomial>& model_terms,
                                   InductionGap how, int count, double min_gap, double max_correlation) const;

 private:
  Normalizer normalizer_;
  std::vector<Monomial> candidates_;
  FeatureEvaluator evaluator_;
  Eigen::VectorXd mean_e_, std_e_, sq_e_;  ///< per-state mean, std, mean of squares
  double n_e_ = 0;                         ///< expert states
  ExpectationOptions expectation_;
  Eigen::VectorXd traj_mean_e_, traj_std_e_;  ///< mu_e and its std over the expert's trajectories
  RowMatrixXd sample_e_;  ///< evenly spaced normalised expert states (at most 10000), for choose()
};

}  // namespace treward::core
