#pragma once
/// @file feature_expectations.h
/// @brief Per-trajectory feature expectations phi(tau) of monomial features of the normalized
///        state, shared by feature selection (the matrix X, mu_e) and the IRL learner (mu_a), so
///        that expert and learner expectations are computed by one code path.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/monomial.h"
#include "treward/core/strings.h"
#include "treward/core/normalizer.h"
#include "treward/core/types.h"

namespace treward::core {

/// How the states of a trajectory are combined into its feature expectation.
enum class ExpectationKind {
  Sum,        ///< phi(tau) = sum_t phi(z(s_t)) (paper, default)
  Mean,       ///< sum / T
  Discounted  ///< sum_t gamma^t phi(z(s_t)) / T, t = 0..T-1 (authors' code)
};

/// @brief Parse "sum" / "mean" / "discounted" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
ExpectationKind parseExpectationKind(const std::string& name);
/// Name as accepted by parseExpectationKind().
std::string toString(ExpectationKind kind);
/// The names of the kinds (sum, mean, discounted), for config readers.
const EnumNames<ExpectationKind>& expectationNames();

/// Options of the feature expectation.
struct ExpectationOptions {
  ExpectationKind kind = ExpectationKind::Sum;
  double gamma = 0.99;  ///< discount, used by ExpectationKind::Discounted only; in (0, 1]
};

/// @brief Check the options.
/// @throw std::invalid_argument if gamma is not in (0, 1] for the discounted kind.
void validateExpectationOptions(const ExpectationOptions& options);

/// @brief Feature expectation of one trajectory of raw states (T x d): every state is
///        normalized with @p normalizer, the features are evaluated with @p features (in row
///        blocks, sharing partial products) and combined as @p options says.
///
/// For the authors' discounted form the division is by the trajectory's own length T; with
/// trajectories of equal length the mean over trajectories is then their "divided by the total
/// number of states".
/// @return features.numFeatures() values
/// @throw std::invalid_argument if the trajectory is empty, its column count differs from
///        the normalizer's or the evaluator's dimension, or the options are invalid.
Eigen::VectorXd featureExpectation(const FeatureEvaluator& features, const Normalizer& normalizer,
                                   const StateTrajectory& trajectory,
                                   const ExpectationOptions& options = {});

/// @brief Feature expectations of many trajectories, one row per trajectory
///        (trajectories.size() x numFeatures()), computed on @p threads threads (0 = all cores).
/// @throw std::invalid_argument as featureExpectation(), naming the trajectory index.
Eigen::MatrixXd featureExpectations(const FeatureEvaluator& features, const Normalizer& normalizer,
                                    const std::vector<StateTrajectory>& trajectories,
                                    const ExpectationOptions& options = {}, int threads = 0);

/// @brief Mean over trajectories of their feature expectations: mu_e for expert trajectories,
///        mu_a for learner rollouts.
/// @throw std::invalid_argument if @p trajectories is empty, or as featureExpectations().
Eigen::VectorXd meanFeatureExpectation(const FeatureEvaluator& features,
                                       const Normalizer& normalizer,
                                       const std::vector<StateTrajectory>& trajectories,
                                       const ExpectationOptions& options = {}, int threads = 0);

}  // namespace treward::core
