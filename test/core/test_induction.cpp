// Feature induction's gap ranking (core::GapRanker).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/induction.h"

using namespace treward;

namespace {

// @p n states of dimension 3: z ~ N(mean, sd) per dimension, seeded.
StateTrajectory gaussianStates(int n, const Eigen::Vector3d& mean, const Eigen::Vector3d& sd, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  StateTrajectory s(n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) s(i, j) = mean[j] + sd[j] * g(rng);
  return s;
}

}  // namespace

TEST(GapRanker, TheDimensionTheLearnerMissesRanksFirstWithItsSignedGap) {
  // The expert holds z1 near 1 (std 0.1); the learner near 0. z0, z2 agree.
  const std::vector<StateTrajectory> expert = {gaussianStates(400, {0, 1, 0}, {1, 0.1, 1}, 1),
                                               gaussianStates(300, {0, 1, 0}, {1, 0.1, 1}, 2)};
  const std::vector<StateTrajectory> learner = {gaussianStates(500, {0, 0, 0}, {1, 0.1, 1}, 3)};
  const core::GapRanker r(core::Normalizer::identity(3), 3, expert);
  EXPECT_EQ(r.numCandidates(), 19);  // 3 + 6 + 10 monomials of degree 1..3 in 3 dimensions
  const auto gaps = r.rank(learner, {}, core::InductionGap::ExpertStd);
  ASSERT_EQ(gaps.size(), 19u);
  EXPECT_EQ(gaps[0].term, core::Monomial::fromFactors({1}));
  // about (1 - 0) / 0.1 = 10 expert std, positive: the expert has more of it
  EXPECT_NEAR(gaps[0].gap, 10.0, 1.0);
  EXPECT_NEAR(gaps[0].expert_mean, 1.0, 0.02);
  EXPECT_NEAR(gaps[0].learner_mean, 0.0, 0.02);
  EXPECT_NEAR(gaps[0].expert_std, 0.1, 0.01);
  for (std::size_t i = 1; i < gaps.size(); ++i) EXPECT_GE(std::abs(gaps[i - 1].gap), std::abs(gaps[i].gap));
  // the gap normalised by the pooled std is smaller (the learner's states widen it)
  const auto pooled = r.rank(learner, {}, core::InductionGap::PooledStd);
  EXPECT_EQ(pooled[0].term, core::Monomial::fromFactors({1}));
  EXPECT_LT(std::abs(pooled[0].gap), std::abs(gaps[0].gap));
  EXPECT_NEAR(pooled[0].gap, gaps[0].gap * gaps[0].expert_std / gaps[0].pooled_std, 1e-9);
  // terms already in the model are not candidates
  const auto rest = r.rank(learner, {core::Monomial::fromFactors({1})}, core::InductionGap::ExpertStd);
  ASSERT_EQ(rest.size(), 18u);
  for (const auto& g : rest) EXPECT_FALSE(g.term == core::Monomial::fromFactors({1}));
  // an expert that does what the learner does leaves no large gap
  const auto none = r.rank(expert, {}, core::InductionGap::ExpertStd);
  EXPECT_LT(std::abs(none[0].gap), 1e-9);
}

TEST(GapRanker, ConstantCandidatesAreSkippedAndBadInputNamed) {
  // z2 is constant on the expert's states: no gap is defined for z2, z2^2, z2^3
  StateTrajectory e = gaussianStates(200, {0, 0, 0}, {1, 1, 0}, 4);
  const core::GapRanker r(core::Normalizer::identity(3), 3, {e});
  const auto gaps = r.rank({gaussianStates(50, {0, 0, 2}, {1, 1, 0}, 5)}, {}, core::InductionGap::ExpertStd);
  for (const auto& g : gaps) {
    EXPECT_FALSE(g.term == core::Monomial::fromFactors({2}));
    EXPECT_FALSE(g.term == core::Monomial::fromFactors({2, 2, 2}));
    EXPECT_TRUE(std::isfinite(g.gap));
  }
  EXPECT_THROW(core::GapRanker(core::Normalizer::identity(3), 3, {}), std::invalid_argument);
  EXPECT_THROW(core::GapRanker(core::Normalizer::identity(3), 0, {e}), std::invalid_argument);
  EXPECT_THROW(r.rank({}, {}, core::InductionGap::ExpertStd), std::invalid_argument);
  try {
    r.rank({StateTrajectory::Zero(4, 5)}, {}, core::InductionGap::ExpertStd);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("learner trajectory 0 has 5 state dimensions"), std::string::npos)
        << err.what();
  }
}

TEST(GapRanker, TheTrajectoryGapSeesALearnerWhoseEpisodesEndEarly) {
  // The learner visits the expert's states (per-state gaps near 0) but its episodes last 20
  // states, the expert's 100: with summed expectations its mu_a of a term the expert holds
  // near 1 (z1, a height) is a fifth of mu_e. Only the trajectory gap sees it.
  std::vector<StateTrajectory> expert, learner;
  for (unsigned e = 0; e < 8; ++e) expert.push_back(gaussianStates(100, {0, 1, 0}, {1, 0.1, 1}, 10 + e));
  for (unsigned e = 0; e < 8; ++e) learner.push_back(gaussianStates(20, {0, 1, 0}, {1, 0.1, 1}, 30 + e));
  core::ExpectationOptions sum;  // the IRL's default
  const core::GapRanker r(core::Normalizer::identity(3), 2, expert, sum);
  const auto per_state = r.rank(learner, {}, core::InductionGap::ExpertStd);
  EXPECT_LT(std::abs(per_state[0].gap), 3.0) << "per-state gaps should be small";
  const auto traj = r.rank(learner, {}, core::InductionGap::Trajectory);
  ASSERT_FALSE(traj.empty());
  // z1 or z1^2 (both about 1 per state, tight): mu_e about 100, mu_a about 20
  EXPECT_TRUE(traj[0].term == core::Monomial::fromFactors({1}) || traj[0].term == core::Monomial::fromFactors({1, 1}))
      << traj[0].term.expr({});
  EXPECT_GT(traj[0].gap, 20.0);
  EXPECT_NEAR(traj[0].learner_mean / traj[0].expert_mean, 0.2, 0.03);
  // with mean expectations the length no longer counts
  core::ExpectationOptions mean;
  mean.kind = core::ExpectationKind::Mean;
  const core::GapRanker rm(core::Normalizer::identity(3), 2, expert, mean);
  EXPECT_LT(std::abs(rm.rank(learner, {}, core::InductionGap::Trajectory)[0].gap), 6.0);
}

TEST(GapRanker, TheGainPicksTheDegreeOneTermALearnerThatStandsLacks) {
  // The demos move at z0 ~ N(1, 1) (speed: wide spread); they hold a posture z1 ~ N(0.5, 0.1).
  // The learner stands: z0 ~ N(0, 0.02), and leans a little: z1 ~ N(0.3, 0.1).
  // The expert-std gap prefers the posture (2 expert std against 1); the Della Pietra gain
  // (expert - learner over the learner's std) prefers the speed the learner lacks.
  const std::vector<StateTrajectory> expert = {gaussianStates(800, {1, 0.5, 0}, {1, 0.1, 1}, 1)};
  const std::vector<StateTrajectory> learner = {gaussianStates(800, {0, 0.3, 0}, {0.02, 0.1, 1}, 2)};
  const core::GapRanker r(core::Normalizer::identity(3), 1, expert);
  const auto by_expert = r.rank(learner, {}, core::InductionGap::ExpertStd);
  EXPECT_EQ(by_expert[0].term, core::Monomial::fromFactors({1}));
  const auto by_gain = r.rank(learner, {}, core::InductionGap::Gain);
  ASSERT_FALSE(by_gain.empty());
  EXPECT_EQ(by_gain[0].term, core::Monomial::fromFactors({0}));
  EXPECT_GT(by_gain[0].gap, 0);  // the expert has more of it
  EXPECT_NEAR(by_gain[0].learner_std, 0.02, 0.005);
  // floored at a tenth of the expert's std: (1 - 0) / max(0.02, 0.1 * 1) = 10
  EXPECT_NEAR(by_gain[0].gap, 10.0, 1.0);
  // the posture's gain: (0.5 - 0.3) / 0.1 = 2
  EXPECT_NEAR(by_gain[1].gap, 2.0, 0.3);
}

TEST(GapRanker, ChooseTakesTheDivisorAProductWithANearConstantFactorCopies) {
  // z2 ~ N(1, 0.01) is nearly constant (an upright torso's qw), so z0*z2 and z0*z2^2 carry z0's
  // statistic; the demos move forwards (z0 ~ N(1, 0.2): z0^2 too is nearly z0), the learner
  // stands (z0 ~ 0 with little spread). The gain ranks a product first (its spread under the
  // learner is a little smaller), and choose() takes z0 itself.
  const std::vector<StateTrajectory> expert = {gaussianStates(800, {1, 0.5, 1}, {0.2, 0.1, 0.01}, 1)};
  const std::vector<StateTrajectory> learner = {gaussianStates(800, {0, 0.5, 1}, {0.02, 0.1, 0.01}, 2)};
  const core::GapRanker r(core::Normalizer::identity(3), 3, expert);
  const core::Monomial z0 = core::Monomial::fromFactors({0});
  const auto ranked = r.rank(learner, {}, core::InductionGap::Gain);
  ASSERT_FALSE(ranked.empty());
  const auto chosen = r.choose(learner, {}, core::InductionGap::Gain, 2, 3.0, 0.95);
  ASSERT_FALSE(chosen.empty());
  EXPECT_NE(ranked[0].term, z0) << "the case needs a product ranked first";
  EXPECT_EQ(chosen[0].term, z0) << "ranked first: " << ranked[0].term.expr({});
  EXPECT_GT(chosen[0].gap, 3.0);
  // z0's near-copies (z0*z2, z0*z2^2, ...) are not added beside it: nothing else has a gap of 3
  ASSERT_EQ(chosen.size(), 1u) << chosen[1].term.expr({});
  // a reward that already holds z0 gets none of its copies either
  EXPECT_TRUE(r.choose(learner, {z0}, core::InductionGap::Gain, 2, 3.0, 0.95).empty());
  // above 1 the choice is the ranking's own order
  const auto plain = r.choose(learner, {}, core::InductionGap::Gain, 2, 3.0, 1.5);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(plain[0].term, ranked[0].term);
  EXPECT_EQ(plain[1].term, ranked[1].term);
  EXPECT_THROW(r.choose(learner, {}, core::InductionGap::Gain, 2, 3.0, 0.0), std::invalid_argument);
}

TEST(GapRanker, ChooseKeepsAProductThatIsNotACopyOfItsFactors) {
  // The learner flails: its pitch z1 swings widely around the demos' mean 0 (N(0, 2) against
  // N(0, 0.1)), so z1's mean matches and only z1^2 tells them apart; z1^2 is not correlated with
  // z1 (a symmetric swing), so choose() keeps the square.
  const std::vector<StateTrajectory> expert = {gaussianStates(2000, {1, 0, 0}, {0.1, 0.1, 1}, 3)};
  const std::vector<StateTrajectory> learner = {gaussianStates(2000, {1, 0, 0}, {0.1, 2, 1}, 4)};
  const core::GapRanker r(core::Normalizer::identity(3), 2, expert);
  const auto chosen = r.choose(learner, {}, core::InductionGap::PooledStd, 1, 0.5, 0.95);
  ASSERT_EQ(chosen.size(), 1u);
  EXPECT_EQ(chosen[0].term, core::Monomial::fromFactors({1, 1}));
  EXPECT_LT(chosen[0].gap, 0);  // the learner has more of it
}
