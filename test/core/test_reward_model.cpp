// Tests of the ROS-free reward model: normalizer, monomials, evaluator, amendment (its YAML
// form: test/io/test_reward_model_file.cpp).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "treward/core/monomial.h"
#include "treward/core/reward_model.h"
#include "model_helpers.h"

using namespace treward;
using namespace treward::core;
using treward::test::smallModel;

TEST(Normalizer, ZScoreAndMinMaxFit) {
  RowMatrixXd s(4, 2);
  s << 1, 10, 2, 10, 3, 10, 4, 10;
  const Normalizer z = Normalizer::fit(s, NormalizerKind::ZScore);
  EXPECT_DOUBLE_EQ(z.offset()[0], 2.5);
  EXPECT_DOUBLE_EQ(z.scale()[0], std::sqrt(1.25));  // population std
  EXPECT_DOUBLE_EQ(z.scale()[1], 1.0);              // constant column -> scale 1
  const Normalizer mm = Normalizer::fit(s, NormalizerKind::MinMax);
  Eigen::VectorXd lo(2), hi(2);
  lo << 1, 10;
  hi << 4, 10;
  EXPECT_DOUBLE_EQ(mm.apply(lo)[0], -1.0);
  EXPECT_DOUBLE_EQ(mm.apply(hi)[0], 1.0);
  EXPECT_THROW(Normalizer(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(parseNormalizerKind("robust"), std::invalid_argument);
}

TEST(RewardModel, EvaluatesHandComputedValue) {
  const RewardModel m = smallModel();
  const double s[3] = {3.0, 2.0, -0.5};
  // z = (1, 2, 1): R = 2*1 - 0.5*2*1 + 1.5*1 = 2.5
  EXPECT_NEAR(m.evaluate(s), 2.5, 1e-12);
  const double s2[3] = {0.0, -1.0, 0.0};
  // z = (-0.5, -1, 2): R = -1 - 0.5*(-1)*4 + 1.5*0.25 = 1.375
  EXPECT_NEAR(m.evaluate(s2), 1.375, 1e-12);
}

TEST(RewardModel, TermValuesSumToReward) {
  const RewardModel m = smallModel();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 2.0);
  for (int rep = 0; rep < 50; ++rep) {
    double s[3] = {n(rng), n(rng), n(rng)};
    double terms[3];
    const double r = m.evaluateTerms(s, terms);
    EXPECT_NEAR(terms[0] + terms[1] + terms[2], r, 1e-12);
    EXPECT_NEAR(r, m.evaluate(s), 1e-12);
    const double z0 = (s[0] - 1.0) / 2.0;
    EXPECT_NEAR(terms[2], 1.5 * z0 * z0, 1e-12);
  }
}

TEST(RewardModel, BatchMatchesSingleEvaluation) {
  const RewardModel m = smallModel();
  RowMatrixXd s = RowMatrixXd::Random(37, 3);
  const Eigen::VectorXd r = m.evaluateBatch(s);
  for (int i = 0; i < s.rows(); ++i) EXPECT_NEAR(r[i], m.evaluate(s.row(i).data()), 1e-12);
  EXPECT_THROW(m.evaluate(Eigen::VectorXd::Zero(4)), std::invalid_argument);
}

TEST(FeatureEvaluator, SharesPrefixesAndMatchesDirectEvaluation) {
  const auto cands = candidateMonomials(5, 3);
  ASSERT_EQ(cands.size(), candidateCount(5, 3));
  const FeatureEvaluator ev(cands, 5);
  RowMatrixXd z = RowMatrixXd::Random(20, 5);
  Eigen::MatrixXd phi;
  ev.evaluateBatch(z, phi);
  std::vector<double> one(cands.size());
  std::vector<double> sums(cands.size(), 0.0);
  ev.accumulateBatch(z, nullptr, sums.data());
  for (int i = 0; i < z.rows(); ++i) {
    ev.evaluate(z.row(i).data(), one.data());
    for (std::size_t k = 0; k < cands.size(); ++k) {
      const double direct = cands[k].evaluate(z.row(i).data());
      EXPECT_NEAR(phi(i, k), direct, 1e-12);
      EXPECT_NEAR(one[k], direct, 1e-12);
    }
  }
  for (std::size_t k = 0; k < cands.size(); ++k) EXPECT_NEAR(sums[k], phi.col(k).sum(), 1e-10);
}

TEST(Monomial, CandidateCountsAndOrder) {
  EXPECT_EQ(candidateCount(11, 3), 363u);
  EXPECT_EQ(candidateCount(17, 3), 1139u);
  EXPECT_EQ(candidateCount(27, 3), 4059u);
  EXPECT_EQ(candidateMonomials(17, 3).size(), 1139u);
  const auto c = candidateMonomials(3, 2);
  const std::vector<std::string> expect = {"s0", "s1", "s2", "s0^2", "s0*s1",
                                           "s0*s2", "s1^2", "s1*s2", "s2^2"};
  ASSERT_EQ(c.size(), expect.size());
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i].expr({}), expect[i]);
}

TEST(Monomial, ParseNamesPowersAndErrors) {
  const std::vector<std::string> names = {"x", "vx", "theta"};
  EXPECT_EQ(parseMonomial("vx*theta^2", names), Monomial::fromFactors({1, 2, 2}));
  EXPECT_EQ(parseMonomial(" theta * vx * theta ", names), Monomial::fromFactors({1, 2, 2}));
  EXPECT_EQ(parseMonomial("s0^3", names), Monomial::fromFactors({0, 0, 0}));
  EXPECT_THROW(parseMonomial("vy", names), std::invalid_argument);
  EXPECT_THROW(parseMonomial("x**vx", names), std::invalid_argument);
  EXPECT_THROW(parseMonomial("x^0", names), std::invalid_argument);
  EXPECT_THROW(parseMonomial("s7", names), std::invalid_argument);
  EXPECT_THROW(parseMonomial("", names), std::invalid_argument);
}

TEST(RewardModel, ExpressionIsReadable) {
  const RewardModel m = smallModel();
  EXPECT_EQ(m.expression(3), "2*x - 0.5*vx*theta^2 + 1.5*x^2");
  EXPECT_EQ(m.termExpr(1), "vx*theta^2");
  EXPECT_EQ(m.findTerm("theta^2*vx"), 1);
  EXPECT_EQ(m.findTerm("vx"), -1);
}

TEST(RewardModel, AmendByIndexAndExpression) {
  RewardModel m = smallModel();
  Amendment a;
  a.index = {0, 2};
  a.weight = {4.0, -1.0};
  m.amend(a);
  EXPECT_DOUBLE_EQ(m.weights()[0], 4.0);
  EXPECT_DOUBLE_EQ(m.weights()[2], -1.0);
  Amendment b;
  b.expr = {"theta^2*vx"};
  b.scale = {2.0};
  const std::string msg = m.amend(b);
  EXPECT_DOUBLE_EQ(m.weights()[1], -1.0);
  EXPECT_NE(msg.find("vx*theta^2"), std::string::npos);
  const double s[3] = {3.0, 2.0, -0.5};  // z = (1, 2, 1)
  EXPECT_NEAR(m.evaluate(s), 4.0 - 2.0 - 1.0, 1e-12);
}

TEST(RewardModel, BadAmendmentsLeaveModelUntouched) {
  RewardModel m = smallModel();
  const Eigen::VectorXd before = m.weights();
  const auto bad = [&](Amendment a, const std::string& needle) {
    try {
      m.amend(a);
      ADD_FAILURE() << "amendment accepted, expected error containing '" << needle << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_EQ(m.weights(), before);
  };
  bad({}, "empty request");
  bad({{5}, {}, {1.0}, {}}, "out of range");
  bad({{}, {"vy"}, {1.0}, {}}, "unknown state name");
  bad({{}, {"vx"}, {1.0}, {}}, "not a term");
  bad({{0}, {}, {std::nan("")}, {}}, "not finite");
  bad({{0, 1}, {}, {1.0}, {}}, "has 2 entries");
  bad({{0}, {"x"}, {1.0}, {}}, "not both");
  bad({{0}, {}, {1.0}, {2.0}}, "not both");
  bad({{0}, {}, {}, {}}, "no new value");
  bad({{1, 1}, {}, {1.0, 2.0}, {}}, "addressed twice");
  // second entry is bad: the first must not be applied either
  bad({{0, 9}, {}, {7.0, 1.0}, {}}, "out of range");
}
