// Per-trajectory feature expectations (the rows of X, mu_e and mu_a).
#include <gtest/gtest.h>

#include <random>

#include "selection_test_util.h"
#include "treward/core/feature_expectations.h"

using namespace treward;
using namespace treward::core;

namespace {
// Straightforward reference: normalize each state, evaluate each monomial, combine.
Eigen::VectorXd reference(const std::vector<Monomial>& ms, const Normalizer& nz,
                          const StateTrajectory& tr, const ExpectationOptions& o) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ms.size()));
  for (Eigen::Index t = 0; t < tr.rows(); ++t) {
    const Eigen::VectorXd z = nz.apply(tr.row(t).transpose());
    const double w = o.kind == ExpectationKind::Discounted ? std::pow(o.gamma, double(t)) : 1.0;
    for (std::size_t k = 0; k < ms.size(); ++k)
      out[static_cast<Eigen::Index>(k)] += w * ms[k].evaluate(z.data());
  }
  if (o.kind != ExpectationKind::Sum) out /= double(tr.rows());
  return out;
}
}  // namespace

TEST(FeatureExpectations, SumMeanDiscountedMatchDirectLoops) {
  std::mt19937_64 rng(21);
  const int d = 4;
  const auto ms = candidateMonomials(d, 3);
  const FeatureEvaluator fe(ms, d);
  const StateTrajectory tr = test::smoothTrajectory(rng, 600, d);  // > one 256-row block
  const Normalizer nz = Normalizer::fit(tr, NormalizerKind::ZScore);
  for (const auto kind :
       {ExpectationKind::Sum, ExpectationKind::Mean, ExpectationKind::Discounted}) {
    ExpectationOptions o;
    o.kind = kind;
    o.gamma = 0.97;
    const Eigen::VectorXd got = featureExpectation(fe, nz, tr, o);
    const Eigen::VectorXd want = reference(ms, nz, tr, o);
    ASSERT_EQ(got.size(), want.size());
    for (Eigen::Index k = 0; k < got.size(); ++k)
      EXPECT_NEAR(got[k], want[k], 1e-10 * std::max(1.0, std::abs(want[k])))
          << toString(kind) << " feature " << k;
  }
}

TEST(FeatureExpectations, MatrixAndMeanVersions) {
  std::mt19937_64 rng(22);
  const int d = 3;
  const auto ms = candidateMonomials(d, 2);
  const FeatureEvaluator fe(ms, d);
  std::vector<StateTrajectory> trajs;
  for (int i = 0; i < 7; ++i) trajs.push_back(test::smoothTrajectory(rng, 50 + 40 * i, d));
  const Normalizer nz = Normalizer::fit(trajs[3], NormalizerKind::MinMax);
  ExpectationOptions o;
  o.kind = ExpectationKind::Discounted;
  const Eigen::MatrixXd X1 = featureExpectations(fe, nz, trajs, o, 1);
  const Eigen::MatrixXd X2 = featureExpectations(fe, nz, trajs, o, 2);
  ASSERT_EQ(X1.rows(), 7);
  ASSERT_EQ(X1.cols(), static_cast<Eigen::Index>(ms.size()));
  EXPECT_EQ(X1, X2);  // each row is computed by one thread in the same order
  for (int i = 0; i < 7; ++i)
    EXPECT_LT(
        (X1.row(i).transpose() - featureExpectation(fe, nz, trajs[i], o)).cwiseAbs().maxCoeff(),
        1e-14);
  const Eigen::VectorXd mu = meanFeatureExpectation(fe, nz, trajs, o);
  EXPECT_LT((mu - X1.colwise().mean().transpose()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(FeatureExpectations, BadInputIsRejected) {
  const auto ms = candidateMonomials(3, 2);
  const FeatureEvaluator fe(ms, 3);
  const Normalizer nz = Normalizer::identity(3);
  EXPECT_THROW(featureExpectation(fe, nz, StateTrajectory(0, 3)), std::invalid_argument);
  EXPECT_THROW(featureExpectation(fe, nz, StateTrajectory::Ones(4, 2)), std::invalid_argument);
  ExpectationOptions bad;
  bad.kind = ExpectationKind::Discounted;
  bad.gamma = 1.5;
  EXPECT_THROW(featureExpectation(fe, nz, StateTrajectory::Ones(4, 3), bad), std::invalid_argument);
  try {
    featureExpectations(fe, nz, {StateTrajectory::Ones(4, 3), StateTrajectory::Ones(4, 5)});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(meanFeatureExpectation(fe, nz, {}), std::invalid_argument);
  EXPECT_THROW(featureExpectation(fe, Normalizer::identity(4), StateTrajectory::Ones(4, 4)),
               std::invalid_argument);
  EXPECT_EQ(parseExpectationKind("Discounted"), ExpectationKind::Discounted);
  EXPECT_THROW(parseExpectationKind("average"), std::invalid_argument);
}
