// Bounded features (box normalizer with clip bounds in the model, YAML and evaluation),
// leave-one-trajectory-out KDE labels, heredity / redundancy ranking and informed weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>


#include "selection_test_util.h"
#include "treward/core/kde.h"
#include "treward/core/pseudo_labels.h"
#include "treward/core/reward_model.h"
#include "treward/core/selection.h"

using namespace treward;
using namespace treward::core;

namespace {

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

}  // namespace

TEST(BoxNormalizer, ClipsToTheBoxAndMapsToUnitInterval) {
  const Normalizer n = Normalizer::box(vec({-5, 0}), vec({5, 2}));
  ASSERT_TRUE(n.clipped());
  EXPECT_DOUBLE_EQ(n.offset()[0], 0.0);
  EXPECT_DOUBLE_EQ(n.scale()[1], 1.0);
  // inside the box: affine; outside: saturates at +-1
  const Eigen::VectorXd z = n.apply(vec({2.5, 0.5}));
  EXPECT_DOUBLE_EQ(z[0], 0.5);
  EXPECT_DOUBLE_EQ(z[1], -0.5);
  const Eigen::VectorXd zc = n.apply(vec({-40, 7}));
  EXPECT_DOUBLE_EQ(zc[0], -1.0);
  EXPECT_DOUBLE_EQ(zc[1], 1.0);
  // row form agrees with the single-state form
  RowMatrixXd s(3, 2), z3;
  s << 2.5, 0.5, -40, 7, 9, -3;
  n.applyRows(s, z3);
  for (int r = 0; r < 3; ++r) {
    const Eigen::VectorXd one = n.apply(Eigen::VectorXd(s.row(r).transpose()));
    EXPECT_DOUBLE_EQ(z3(r, 0), one[0]);
    EXPECT_DOUBLE_EQ(z3(r, 1), one[1]);
    EXPECT_LE(z3.row(r).cwiseAbs().maxCoeff(), 1.0);
  }
  EXPECT_THROW(Normalizer::box(vec({0, 1}), vec({1, 1})), std::invalid_argument);
  EXPECT_THROW(Normalizer(vec({0}), vec({1}), vec({0, 0}), vec({1, 1})), std::invalid_argument);
}

TEST(BoxNormalizer, FitWidensTheRangeByTheMargin) {
  RowMatrixXd s(3, 2);
  s << 0, 5, 2, 5, 4, 5;  // dim 1 constant
  const Normalizer n = Normalizer::fitBox(s, 1.5);
  EXPECT_DOUBLE_EQ(n.low()[0], 2.0 - 3.0);
  EXPECT_DOUBLE_EQ(n.high()[0], 2.0 + 3.0);
  EXPECT_DOUBLE_EQ(n.low()[1], 4.0);  // half width 1 for a constant dimension
  EXPECT_THROW(Normalizer::fitBox(s, 0.5), std::invalid_argument);
}

TEST(BoxNormalizer, SymmetricBoxIsCentredOnZeroAndKeepsTheSign) {
  RowMatrixXd s(3, 3);
  s << 1, -4, 0, 2, 1, 0, 3, 2, 0;  // dim 0 positive only, dim 1 both signs, dim 2 zero
  const Normalizer n = Normalizer::fitBox(s, 1.5, /*symmetric=*/true);
  EXPECT_DOUBLE_EQ(n.high()[0], 4.5);  // 1.5 x max |s|
  EXPECT_DOUBLE_EQ(n.low()[0], -4.5);
  EXPECT_DOUBLE_EQ(n.high()[1], 6.0);
  EXPECT_DOUBLE_EQ(n.low()[1], -6.0);
  EXPECT_DOUBLE_EQ(n.high()[2], 1.0);  // all-zero dimension: half width 1
  // z keeps the sign of the state, and 0 maps to 0
  double z[3];
  const double rest[3] = {0.0, -2.0, 0.0}, far[3] = {100.0, 100.0, 0.0}, zero[3] = {0.0, 0.0, 0.0};
  n.apply(rest, z);
  EXPECT_DOUBLE_EQ(z[0], 0.0);
  EXPECT_DOUBLE_EQ(z[1], -2.0 / 6.0);
  n.apply(far, z);  // clipped
  EXPECT_DOUBLE_EQ(z[0], 1.0);
  EXPECT_DOUBLE_EQ(z[1], 1.0);
  // a data-centred box ([0.5, 3.5] in dim 0) puts a state at rest on its lower edge
  Normalizer::fitBox(s, 1.5).apply(zero, z);
  EXPECT_DOUBLE_EQ(z[0], -1.0);
}

TEST(LeaveOneOut, KdeMatchesBruteForceOverTheOtherGroups) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> nd;
  RowMatrixXd x(90, 3);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int j = 0; j < 3; ++j) x(i, j) = nd(rng) * (1 + j) + 0.1 * static_cast<double>(i % 30);
  std::vector<int> group(90);
  for (int i = 0; i < 90; ++i) group[static_cast<std::size_t>(i)] = i / 30;  // 3 trajectories of 30
  const GaussianKde kde(x);
  const Eigen::VectorXd loo = kde.logDensityAtDataLeaveGroupOut(group);
  for (int g = 0; g < 3; ++g) {
    RowMatrixXd others(60, 3), mine = x.middleRows(g * 30, 30);
    for (int i = 0, r = 0; i < 90; ++i)
      if (i / 30 != g) others.row(r++) = x.row(i);
    const Eigen::VectorXd want = test::bruteForceLogDensity(others, kde.kernelCovariance(), mine);
    for (int i = 0; i < 30; ++i) EXPECT_NEAR(loo[g * 30 + i], want[i], 1e-10 * std::abs(want[i])) << g << "," << i;
  }
  EXPECT_THROW(kde.logDensityAtDataLeaveGroupOut(std::vector<int>(90, 0)), std::invalid_argument);
  EXPECT_THROW(kde.logDensityAtDataLeaveGroupOut(std::vector<int>(5, 0)), std::invalid_argument);
}

TEST(LeaveOneOut, LabelsRankTypicalTrajectoriesHigher) {
  // 12 trajectories in 6 dimensions: the first 6 share one tight cluster, the others are each
  // spread out on their own. With the own kernel counted, the spread-out (atypical)
  // trajectories score high; leaving each trajectory out ranks the clustered ones first.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> nd;
  std::vector<StateTrajectory> trajs;
  for (int i = 0; i < 12; ++i) {
    StateTrajectory t(40, 6);
    const double spread = i < 6 ? 0.3 : 3.0;
    for (Eigen::Index r = 0; r < t.rows(); ++r)
      for (int j = 0; j < 6; ++j) t(r, j) = spread * nd(rng) + (i < 6 ? 0.0 : 4.0 * (i - 6));
    trajs.push_back(t);
  }
  PseudoLabelOptions o;
  o.mode = LabelMode::Marginal;
  o.leave_one_out = true;
  const PseudoLabels loo = computePseudoLabels(trajs, o);
  for (int typical = 0; typical < 6; ++typical)
    for (int atypical = 6; atypical < 12; ++atypical) EXPECT_GT(loo.log_p[typical], loo.log_p[atypical]);
  o.mode = LabelMode::Joint;
  const PseudoLabels joint = computePseudoLabels(trajs, o);
  EXPECT_EQ(joint.pair_log_density.size(), 12 * 39);
  EXPECT_TRUE(joint.log_p.allFinite());
}

TEST(Heredity, DivisorsOfAMonomial) {
  const Monomial m = Monomial::fromFactors({0, 2, 2});  // z0 * z2^2
  const std::vector<Monomial> d = monomialDivisors(m);
  std::vector<std::vector<int>> f;
  for (const auto& x : d) f.push_back(x.factors());
  const std::vector<std::vector<int>> want{{0}, {2}, {0, 2}, {2, 2}};
  EXPECT_EQ(f, want);
  EXPECT_TRUE(monomialDivisors(Monomial::fromFactors({4})).empty());
}

TEST(Heredity, SelectedSetIsClosedUnderDivision) {
  const std::vector<Monomial> cand = candidateMonomials(4, 3);
  // rank order: the degree-3 candidates first (best), then the rest
  std::vector<int> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < cand.size(); ++i)
      if ((cand[i].degree() == 3) == (pass == 0)) order.push_back(static_cast<int>(i));
  RankingOptions ro;
  ro.heredity = true;
  const std::vector<int> sel = rankProposed(cand, order, Eigen::MatrixXd(), ro, 9);
  ASSERT_EQ(sel.size(), 9u);
  std::set<std::vector<int>> chosen;
  for (int c : sel) chosen.insert(cand[static_cast<std::size_t>(c)].factors());
  EXPECT_EQ(chosen.size(), 9u);  // no repeats
  for (int c : sel)
    for (const Monomial& d : monomialDivisors(cand[static_cast<std::size_t>(c)]))
      EXPECT_TRUE(chosen.count(d.factors())) << cand[static_cast<std::size_t>(c)].expr({}) << " lacks " << d.expr({});
  // the best candidate comes in with its divisors ahead of it
  EXPECT_EQ(sel[0], 0);  // z0 (divisor of z0^3, the first degree-3 candidate)
  // without heredity the same order gives the first 9 degree-3 candidates
  RankingOptions no_heredity;
  no_heredity.heredity = false;
  const std::vector<int> plain = rankProposed(cand, order, Eigen::MatrixXd(), no_heredity, 9);
  EXPECT_EQ(plain, std::vector<int>(order.begin(), order.begin() + 9));
}

TEST(Redundancy, SkipsACandidateCorrelatedWithAChosenOne) {
  std::vector<Monomial> cand{Monomial::fromFactors({0}), Monomial::fromFactors({1}), Monomial::fromFactors({2})};
  Eigen::MatrixXd X(6, 3);
  X.col(0) << 1, 2, 3, 4, 5, 6;
  X.col(1) = 2.0 * X.col(0) + Eigen::VectorXd::Constant(6, 0.01);  // a near copy of column 0
  X.col(2) << 1, -1, 1, -1, 1, -1;
  RankingOptions ro;
  ro.max_correlation = 0.9;
  EXPECT_EQ(rankProposed(cand, {0, 1, 2}, X, ro, 2), (std::vector<int>{0, 2}));
  ro.max_correlation = 1.0;
  EXPECT_EQ(rankProposed(cand, {0, 1, 2}, X, ro, 2), (std::vector<int>{0, 1}));
}

TEST(InformedWeights, OneScaledStepWithTheRequestedGap) {
  TermStatistics st;
  st.expert_mean = vec({1.0, 0.2, -0.5});
  st.non_expert_mean = vec({0.0, 0.2, 0.5});
  st.pooled_std = vec({0.5, 1.0, 2.0});
  const Eigen::VectorXd w = informedWeights(st, 3.0);
  // direction (m_e - m_n) / v = (4, 0, -0.25); gap sum w (m_e - m_n) = 3
  EXPECT_NEAR(w[1], 0.0, 1e-15);
  EXPECT_NEAR(w[0] / w[2], 4.0 / -0.25, 1e-12);
  EXPECT_NEAR(w.dot(st.expert_mean - st.non_expert_mean), 3.0, 1e-12);
  st.non_expert_mean.resize(0);
  EXPECT_THROW(informedWeights(st, 1.0), std::invalid_argument);
}

TEST(InformedWeights, SelectionUsesThemAndReportsFeatureScales) {
  // experts move at speed ~2 in dim 0, non-experts at ~0: the informed weight of z0 is positive
  std::mt19937_64 rng(5);
  std::normal_distribution<double> nd;
  auto make = [&](double speed) {
    StateTrajectory t(50, 3);
    for (Eigen::Index r = 0; r < t.rows(); ++r) t.row(r) << speed + 0.3 * nd(rng), nd(rng), nd(rng);
    return t;
  };
  std::vector<StateTrajectory> expert, non;
  for (int i = 0; i < 8; ++i) expert.push_back(make(2.0));
  for (int i = 0; i < 4; ++i) non.push_back(make(0.0));
  SelectionConfig cfg;
  cfg.mode = SelectionMode::Linear;
  cfg.max_degree = 1;
  cfg.label_mode = LabelMode::Marginal;
  cfg.normalizer = NormalizerKind::Box;
  cfg.init_weights = InitWeightsMode::Informed;
  cfg.init_gap = 2.0;
  const SelectionResult r = selectFeatures(expert, non, {"vx", "a", "b"}, "toy", cfg);
  ASSERT_TRUE(r.model.normalizer().clipped());
  EXPECT_GT(r.model.weights()[0], 0.0);
  EXPECT_GT(std::abs(r.model.weights()[0]), 5 * std::abs(r.model.weights()[1]));
  ASSERT_EQ(r.feature_scale.size(), 3);
  EXPECT_TRUE((r.feature_scale.array() > 0).all());
  // the expected expert - non-expert reward gap per state is the configured one
  double re = 0, rn = 0, ne = 0, nn = 0;
  for (const auto& t : expert)
    for (Eigen::Index s = 0; s < t.rows(); ++s, ne += 1) re += r.model.evaluate(Eigen::VectorXd(t.row(s).transpose()));
  for (const auto& t : non)
    for (Eigen::Index s = 0; s < t.rows(); ++s, nn += 1) rn += r.model.evaluate(Eigen::VectorXd(t.row(s).transpose()));
  EXPECT_NEAR(re / ne - rn / nn, 2.0, 1e-9);
  // no non-expert trajectories: falls back to Unif[-1, 1]
  const SelectionResult u = selectFeatures(expert, {}, {"vx", "a", "b"}, "toy", cfg);
  EXPECT_LE(u.model.weights().cwiseAbs().maxCoeff(), 1.0);
}
