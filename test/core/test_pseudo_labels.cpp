// Pseudo-labels log P(tau): the paper's formula and the marginal-only variant.
#include <gtest/gtest.h>

#include <random>

#include "selection_test_util.h"
#include "treward/core/pseudo_labels.h"

using namespace treward;
using namespace treward::core;

TEST(PseudoLabels, FormulaOnAHandCase) {
  Eigen::VectorXd s(3), p(2);
  s << -1.0, -2.5, -4.0;  // log P(s_1), log P(s_2), log P(s_3)
  p << -3.0, -6.0;        // log P(s_1, s_2), log P(s_2, s_3)
  // log P(s1) + [log P(s1,s2) - log P(s1)] + [log P(s2,s3) - log P(s2)] = -3 - 6 + 2.5
  EXPECT_DOUBLE_EQ(trajectoryLogProbability(s, p, LabelMode::Joint), -6.5);
  EXPECT_DOUBLE_EQ(trajectoryLogProbability(s, p, LabelMode::Marginal), -7.5);
  const Eigen::VectorXd one = Eigen::VectorXd::Constant(1, -1.25), none;
  EXPECT_DOUBLE_EQ(trajectoryLogProbability(one, none, LabelMode::Joint), -1.25);
  EXPECT_THROW(trajectoryLogProbability(s, one, LabelMode::Joint), std::invalid_argument);
  EXPECT_EQ(parseLabelMode("Marginal"), LabelMode::Marginal);
  EXPECT_THROW(parseLabelMode("conditional"), std::invalid_argument);
}

// Three tiny 1-d trajectories; the densities are recomputed here by brute force with the KDEs
// fitted on all states (9) and all consecutive pairs (6).
TEST(PseudoLabels, TinyCaseAgainstBruteForceKde) {
  std::vector<StateTrajectory> trajs(3);
  trajs[0].resize(3, 1);
  trajs[0] << 0.1, 0.4, 0.2;
  trajs[1].resize(2, 1);
  trajs[1] << -0.5, -0.1;
  trajs[2].resize(4, 1);
  trajs[2] << 1.0, 0.7, 0.9, 1.3;
  RowMatrixXd states(9, 1), pairs(6, 2);
  int r = 0, q = 0;
  for (const auto& t : trajs) {
    for (int i = 0; i < t.rows(); ++i) states(r++, 0) = t(i, 0);
    for (int i = 0; i + 1 < t.rows(); ++i) {
      pairs(q, 0) = t(i, 0);
      pairs(q++, 1) = t(i + 1, 0);
    }
  }
  ASSERT_EQ(r, 9);
  ASSERT_EQ(q, 6);
  const double fs = std::pow(9.0, -1.0 / 5), fp = std::pow(6.0, -1.0 / 6);  // Scott
  const Eigen::VectorXd ls =
      test::bruteForceLogDensity(states, fs * fs * test::covarianceDdof1(states), states);
  const Eigen::VectorXd lp =
      test::bruteForceLogDensity(pairs, fp * fp * test::covarianceDdof1(pairs), pairs);
  // expected labels by the formula, written out per trajectory
  const double y0 = ls[0] + (lp[0] - ls[0]) + (lp[1] - ls[1]);
  const double y1 = ls[3] + (lp[2] - ls[3]);
  const double y2 = ls[5] + (lp[3] - ls[5]) + (lp[4] - ls[6]) + (lp[5] - ls[7]);
  const PseudoLabels joint = computePseudoLabels(trajs);
  ASSERT_EQ(joint.log_p.size(), 3);
  EXPECT_NEAR(joint.log_p[0], y0, 1e-12);
  EXPECT_NEAR(joint.log_p[1], y1, 1e-12);
  EXPECT_NEAR(joint.log_p[2], y2, 1e-12);
  EXPECT_EQ(joint.num_states, 9u);
  EXPECT_EQ(joint.num_pairs, 6u);
  EXPECT_NEAR(joint.marginal_factor, fs, 1e-15);
  EXPECT_NEAR(joint.joint_factor, fp, 1e-15);

  PseudoLabelOptions marginal;
  marginal.mode = LabelMode::Marginal;
  const PseudoLabels m = computePseudoLabels(trajs, marginal);
  EXPECT_NEAR(m.log_p[0], ls[0] + ls[1] + ls[2], 1e-12);
  EXPECT_NEAR(m.log_p[1], ls[3] + ls[4], 1e-12);
  EXPECT_NEAR(m.log_p[2], ls.segment(5, 4).sum(), 1e-12);
  EXPECT_EQ(m.pair_log_density.size(), 0);
}

TEST(PseudoLabels, BadInputIsRejected) {
  std::vector<StateTrajectory> single(3, StateTrajectory::Ones(1, 2));
  single[1](0, 0) = 2.0;
  single[2](0, 1) = -1.0;
  EXPECT_THROW(computePseudoLabels(single), std::invalid_argument);  // no pairs
  PseudoLabelOptions marginal;
  marginal.mode = LabelMode::Marginal;
  EXPECT_NO_THROW(computePseudoLabels(single, marginal));
  std::vector<StateTrajectory> ragged = {StateTrajectory::Random(5, 2),
                                         StateTrajectory::Random(5, 3)};
  EXPECT_THROW(computePseudoLabels(ragged), std::invalid_argument);
  EXPECT_THROW(computePseudoLabels({}), std::invalid_argument);
}
