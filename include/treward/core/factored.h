#pragma once
/// @file factored.h
/// @brief A factored, readable form of a reward: terms that share a state variable are grouped
///        under it, e.g.
///        `(1.59 - 0.03*rootz + 0.57*bthigh_vel) * rootx_vel + (0.31*rooty - 0.38*bthigh) * fshin
///         - 1.24*rootz_vel^2`.
///
/// The factored form is for reading (the `treward export` text and LaTeX output, the demo's
/// summary); it is the same polynomial as the flat RewardModel::expression(), which keeps its
/// meaning. expandFactored() gives back the model's (weight, monomial) pairs exactly.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "treward/core/monomial.h"

namespace treward::core {

class RewardModel;

/// One term inside a factored form: weight * rest, where rest is what is left of the term's
/// monomial once the group's factor is pulled out.
struct FactoredTerm {
  double weight = 0.0;
  Monomial rest;  ///< canonical; empty index = the constant 1 (the term was the factor itself)
  int term = -1;  ///< index of the term in the model (term order)
};

/// A group: factor * (sum of its terms). A standalone term is not in a group.
struct FactorGroup {
  int factor = -1;                  ///< state index of the factor z[factor] (power 1)
  std::vector<FactoredTerm> terms;  ///< at least 2, in model term order
};

/// @brief The factored form of a polynomial: groups first (in the order they were picked), then
///        the terms that share no factor with another remaining term (standalone, term order).
struct FactoredReward {
  std::vector<FactorGroup> groups;
  std::vector<FactoredTerm> standalone;  ///< rest = the whole monomial
};

/// @brief Group terms greedily by their most shared factor.
///
/// Repeat: among the terms not yet grouped, count for every state index i the terms whose
/// monomial contains z_i (any power); take the i counted most often (ties: the lowest index);
/// if fewer than 2 terms contain it, stop; else pull z_i (power 1: one factor z_i, so a term
/// with z_i^2 keeps z_i in its rest) out of each of those terms into a new group. Terms left at
/// the end stand alone. Power 1 is chosen (not the highest common power) so that a term that
/// *is* the factor (rest = 1) and terms with higher powers of it share one group, as in the
/// paper's printed HalfCheetah reward. Only one level is factored (rests are not factored
/// again). Deterministic: depends only on the monomials' order and content.
/// @param monomials the terms (valid monomials)
/// @param weights   one per monomial
/// @throw std::invalid_argument if the sizes differ.
FactoredReward factorTerms(const std::vector<Monomial>& monomials, const Eigen::VectorXd& weights);
/// factorTerms() of a model's terms.
FactoredReward factorReward(const RewardModel& model);

/// @brief The (weight, monomial) pairs of a factored form, in model term order (by
///        FactoredTerm::term): for a form from factorTerms() exactly the input pairs.
std::vector<std::pair<double, Monomial>> expandFactored(const FactoredReward& f);

/// @brief Value of the factored form at the normalized state @p z (evaluated in its factored
///        shape; equal to the flat polynomial up to rounding).
double evaluateFactored(const FactoredReward& f, const double* z);

/// @brief Readable factored expression, weights with @p precision significant digits, e.g.
///        `(1.59 - 0.03*rootz + 0.21*rootz^2) * rootx_vel - 1.24*rootz_vel^2`; "0" when there
///        are no terms. Names from @p names (s<i> where it does not cover an index). Groups are
///        joined with " + "; inside a group and between standalone terms the sign of each
///        weight is written as " + " / " - ".
std::string factoredExpression(const FactoredReward& f, const std::vector<std::string>& names,
                               int precision = 3);

}  // namespace treward::core
