// Tests of the factored readable form (core/factored.h): grouping rule on hand-made examples
// (the paper's HalfCheetah reward, ties, powers), and that the factored form is the same
// polynomial (expansion back to the terms, evaluation on random states).
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/factored.h"
#include "treward/core/reward_model.h"
#include "model_helpers.h"

using namespace treward;
using namespace treward::core;

namespace {

using test::mono;
using test::vec;

// The reward printed in the paper (config/examples/half_cheetah_reward.yaml), in term order.
RewardModel paperCheetah() {
  const std::vector<std::string> names = {"rootz", "rooty", "bthigh", "bshin", "bfoot", "fthigh",
                                          "fshin", "ffoot", "rootx_vel", "rootz_vel", "rooty_vel",
                                          "bthigh_vel", "bshin_vel", "bfoot_vel", "fthigh_vel",
                                          "fshin_vel", "ffoot_vel"};
  const std::vector<Monomial> m = {mono({8}),       mono({0, 8}),     mono({8, 11}),   mono({8, 16}),
                                   mono({0, 0, 8}), mono({0, 8, 11}), mono({1, 6}),    mono({2, 6}),
                                   mono({0, 2, 6}), mono({9, 9}),     mono({5, 10, 10}), mono({1, 3})};
  const Eigen::VectorXd w =
      vec({1.59, -0.03, 0.57, -0.06, 0.21, 0.21, 0.31, -0.38, -0.83, -1.24, 1.03, 0.57});
  return RewardModel("half_cheetah", names, Normalizer::identity(17), m, w);
}

std::vector<int> termsOf(const FactorGroup& g) {
  std::vector<int> t;
  for (const auto& x : g.terms) t.push_back(x.term);
  return t;
}

}  // namespace

TEST(Factored, PaperHalfCheetahGroupsAsPrinted) {
  const RewardModel m = paperCheetah();
  const FactoredReward f = factorReward(m);
  ASSERT_EQ(f.groups.size(), 2u);
  EXPECT_EQ(f.groups[0].factor, 8);  // rootx_vel: in 6 terms
  EXPECT_EQ(termsOf(f.groups[0]), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(f.groups[0].terms[0].rest.index.empty());  // the term rootx_vel itself: rest 1
  EXPECT_EQ(f.groups[0].terms[4].rest, mono({0, 0}));     // rootz^2*rootx_vel -> rootz^2
  EXPECT_EQ(f.groups[0].terms[5].rest, mono({0, 11}));
  EXPECT_EQ(f.groups[1].factor, 6);  // fshin: in 3 of the remaining terms
  EXPECT_EQ(termsOf(f.groups[1]), (std::vector<int>{6, 7, 8}));
  ASSERT_EQ(f.standalone.size(), 3u);  // rootz_vel^2, fthigh*rooty_vel^2, rooty*bshin share nothing
  EXPECT_EQ(f.standalone[0].term, 9);
  EXPECT_EQ(f.standalone[2].term, 11);
  EXPECT_EQ(factoredExpression(f, m.stateNames(), 3),
            "(1.59 - 0.03*rootz + 0.57*bthigh_vel - 0.06*ffoot_vel + 0.21*rootz^2 + "
            "0.21*rootz*bthigh_vel) * rootx_vel + (0.31*rooty - 0.38*bthigh - 0.83*rootz*bthigh) * fshin"
            " - 1.24*rootz_vel^2 + 1.03*fthigh*rooty_vel^2 + 0.57*rooty*bshin");
  // Default names where the list does not cover an index.
  EXPECT_EQ(factoredExpression(f, {}, 3).substr(0, 28), "(1.59 - 0.03*s0 + 0.57*s11 -");
}

TEST(Factored, TiesGoToTheLowestIndexAndPowerOneIsPulledOut) {
  // z2*z3, z2*z4, z3*z5: z2 and z3 are both in 2 terms -> z2; z3*z5 is then alone.
  FactoredReward f = factorTerms({mono({2, 3}), mono({2, 4}), mono({3, 5})}, vec({1.0, -2.0, 0.5}));
  ASSERT_EQ(f.groups.size(), 1u);
  EXPECT_EQ(f.groups[0].factor, 2);
  EXPECT_EQ(factoredExpression(f, {}, 3), "(1*s3 - 2*s4) * s2 + 0.5*s3*s5");
  // z1^3, z1, z0: z1 (power 1) comes out of both z1 terms, z1^3 keeps z1^2.
  f = factorTerms({mono({1, 1, 1}), mono({1}), mono({0})}, vec({-1.5, 2.0, 3.0}));
  ASSERT_EQ(f.groups.size(), 1u);
  EXPECT_EQ(f.groups[0].terms[0].rest, mono({1, 1}));
  EXPECT_EQ(factoredExpression(f, {"a", "b"}, 3), "(-1.5*b^2 + 2) * b + 3*a");
  // Nothing shared: the flat form.
  const RewardModel toy("toy", {"x", "vx", "theta"}, Normalizer::identity(3),
                        {mono({0}), mono({1, 2, 2})}, vec({2.0, -0.5}));
  f = factorReward(toy);
  EXPECT_TRUE(f.groups.empty());
  EXPECT_EQ(factoredExpression(f, toy.stateNames(), 3), toy.expression(3));
  // No terms.
  EXPECT_EQ(factoredExpression(factorTerms({}, Eigen::VectorXd()), {}, 3), "0");
  EXPECT_THROW(factorTerms({mono({0})}, vec({1.0, 2.0})), std::invalid_argument);
}

TEST(Factored, ExpandsBackToTheSamePolynomial) {
  std::mt19937_64 rng(7);
  const int d = 6;
  std::uniform_int_distribution<int> dim(0, d - 1), deg(1, 3), nterms(1, 15);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Monomial> monos;
    std::set<std::vector<int>> seen;
    const int K = nterms(rng);
    while (static_cast<int>(monos.size()) < K) {
      std::vector<int> fac;
      for (int j = deg(rng); j > 0; --j) fac.push_back(dim(rng));
      const Monomial m = mono(fac);
      if (seen.insert(m.factors()).second) monos.push_back(m);
    }
    Eigen::VectorXd w(K);
    for (int k = 0; k < K; ++k) w[k] = g(rng);
    const RewardModel model("rand", {}, Normalizer::identity(d), monos, w);
    const FactoredReward f = factorReward(model);
    // every term exactly once
    std::multiset<int> terms;
    for (const auto& grp : f.groups) {
      EXPECT_GE(grp.terms.size(), 2u);
      for (const auto& t : grp.terms) terms.insert(t.term);
    }
    for (const auto& t : f.standalone) terms.insert(t.term);
    ASSERT_EQ(static_cast<int>(terms.size()), K);
    for (int k = 0; k < K; ++k) EXPECT_EQ(terms.count(k), 1u);
    // expansion is exactly the model's terms, in order
    const auto pairs = expandFactored(f);
    ASSERT_EQ(static_cast<int>(pairs.size()), K);
    for (int k = 0; k < K; ++k) {
      EXPECT_EQ(pairs[static_cast<std::size_t>(k)].first, w[k]);
      EXPECT_EQ(pairs[static_cast<std::size_t>(k)].second, monos[static_cast<std::size_t>(k)]);
    }
    // same values on random states
    for (int r = 0; r < 20; ++r) {
      double z[d];
      for (double& x : z) x = 2.0 * g(rng);
      const double flat = model.evaluate(z);  // identity normalizer: z = s
      EXPECT_NEAR(evaluateFactored(f, z), flat, 1e-12 * (1.0 + std::abs(flat)));
    }
  }
}
