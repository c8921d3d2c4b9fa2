#include "treward/core/feature_expectations.h"

#include "treward/core/strings.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "treward/core/parallel.h"

namespace treward::core {

namespace {
// States per block: the prefix-tree scratch is rows x (dim + nodes) doubles
// (256 x ~1200 x 8 B = 2.4 MB for HalfCheetah's 1139 candidates).
constexpr Eigen::Index kRowBlock = 256;

void accumulate(const FeatureEvaluator& features, const Normalizer& normalizer,
                const StateTrajectory& trajectory, const ExpectationOptions& options, double* out) {
  const Eigen::Index T = trajectory.rows();
  const int K = features.numFeatures();
  for (int k = 0; k < K; ++k) out[k] = 0.0;
  thread_local RowMatrixXd z;
  thread_local std::vector<double> w;
  for (Eigen::Index t0 = 0; t0 < T; t0 += kRowBlock) {
    const Eigen::Index nb = std::min(kRowBlock, T - t0);
    normalizer.applyRows(trajectory.middleRows(t0, nb), z);
    const double* wp = nullptr;
    if (options.kind == ExpectationKind::Discounted) {
      w.resize(static_cast<std::size_t>(nb));
      for (Eigen::Index t = 0; t < nb; ++t)
        w[static_cast<std::size_t>(t)] = std::pow(options.gamma, static_cast<double>(t0 + t));
      wp = w.data();
    }
    features.accumulateBatch(z, wp, out);
  }
  if (options.kind != ExpectationKind::Sum) {
    const double inv = 1.0 / static_cast<double>(T);
    for (int k = 0; k < K; ++k) out[k] *= inv;
  }
}

void check(const FeatureEvaluator& features, const Normalizer& normalizer,
           const StateTrajectory& trajectory, const std::string& what) {
  if (features.dim() != normalizer.dim())
    throw std::invalid_argument(
        "feature expectation: the features are over " + std::to_string(features.dim()) +
        " dimensions but the normalizer has " + std::to_string(normalizer.dim()));
  if (trajectory.rows() == 0) throw std::invalid_argument(what + " has no states");
  if (trajectory.cols() != normalizer.dim())
    throw std::invalid_argument(what + " has " + std::to_string(trajectory.cols()) +
                                " state dimensions, expected " + std::to_string(normalizer.dim()));
}
}  // namespace

namespace {
const EnumNames<ExpectationKind> kExpectationNames{
    "feature expectation",
    {{"sum", ExpectationKind::Sum}, {"mean", ExpectationKind::Mean}, {"discounted", ExpectationKind::Discounted}}};
}  // namespace

ExpectationKind parseExpectationKind(const std::string& name) { return kExpectationNames.parse(name); }

std::string toString(ExpectationKind kind) { return kExpectationNames.name(kind); }

const EnumNames<ExpectationKind>& expectationNames() { return kExpectationNames; }

void validateExpectationOptions(const ExpectationOptions& options) {
  if (options.kind == ExpectationKind::Discounted && !(options.gamma > 0.0 && options.gamma <= 1.0))
    throw std::invalid_argument("feature expectation: gamma must be in (0, 1], got " +
                                std::to_string(options.gamma));
}

Eigen::VectorXd featureExpectation(const FeatureEvaluator& features, const Normalizer& normalizer,
                                   const StateTrajectory& trajectory,
                                   const ExpectationOptions& options) {
  validateExpectationOptions(options);
  check(features, normalizer, trajectory, "trajectory");
  Eigen::VectorXd out(features.numFeatures());
  accumulate(features, normalizer, trajectory, options, out.data());
  return out;
}

Eigen::MatrixXd featureExpectations(const FeatureEvaluator& features, const Normalizer& normalizer,
                                    const std::vector<StateTrajectory>& trajectories,
                                    const ExpectationOptions& options, int threads) {
  validateExpectationOptions(options);
  for (std::size_t i = 0; i < trajectories.size(); ++i)
    check(features, normalizer, trajectories[i], "trajectory " + std::to_string(i));
  const int K = features.numFeatures();
  // Row-major so that each trajectory's row is contiguous for the accumulation.
  RowMatrixXd out(static_cast<Eigen::Index>(trajectories.size()), K);
  parallelFor(trajectories.size(), threads, [&](std::size_t i, int) {
    accumulate(features, normalizer, trajectories[i], options,
               out.row(static_cast<Eigen::Index>(i)).data());
  });
  return out;
}

Eigen::VectorXd meanFeatureExpectation(const FeatureEvaluator& features,
                                       const Normalizer& normalizer,
                                       const std::vector<StateTrajectory>& trajectories,
                                       const ExpectationOptions& options, int threads) {
  if (trajectories.empty())
    throw std::invalid_argument("mean feature expectation: no trajectories");
  const Eigen::MatrixXd X =
      featureExpectations(features, normalizer, trajectories, options, threads);
  return X.colwise().mean().transpose();
}

}  // namespace treward::core
