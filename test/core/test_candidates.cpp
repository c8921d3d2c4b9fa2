// Candidate monomials for the feature selection: counts and the documented order.
#include <gtest/gtest.h>

#include <set>

#include "selection_test_util.h"
#include "treward/core/monomial.h"

using namespace treward;
using namespace treward::core;

TEST(Candidates, CountsForTheTasks) {
  EXPECT_EQ(candidateMonomials(11, 3).size(), 363u);   // Hopper
  EXPECT_EQ(candidateMonomials(17, 3).size(), 1139u);  // Walker2d, HalfCheetah
  EXPECT_EQ(candidateMonomials(27, 3).size(), 4059u);  // Ant
  EXPECT_EQ(candidateCount(11, 3), 363u);
  EXPECT_EQ(candidateCount(17, 3), 1139u);
  EXPECT_EQ(candidateCount(27, 3), 4059u);
  EXPECT_EQ(candidateMonomials(1, 3).size(), 3u);
  EXPECT_EQ(candidateMonomials(5, 1).size(), 5u);
}

TEST(Candidates, AllDistinctWithDegreeOneToThree) {
  const auto c = candidateMonomials(17, 3);
  std::set<std::vector<int>> seen;
  for (const auto& m : c) {
    EXPECT_GE(m.degree(), 1);
    EXPECT_LE(m.degree(), 3);
    EXPECT_NO_THROW(validateMonomial(m, 17));
    EXPECT_TRUE(seen.insert(m.factors()).second) << m.expr({});
  }
}

// Order: by degree, then lexicographically by the sorted factor list; generated here with
// independent nested loops.
TEST(Candidates, OrderIsDegreeThenLexicographic) {
  const int d = 5;
  std::vector<std::vector<int>> expected;
  for (int a = 0; a < d; ++a) expected.push_back({a});
  for (int a = 0; a < d; ++a)
    for (int b = a; b < d; ++b) expected.push_back({a, b});
  for (int a = 0; a < d; ++a)
    for (int b = a; b < d; ++b)
      for (int c = b; c < d; ++c) expected.push_back({a, b, c});
  const auto got = candidateMonomials(d, 3);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].factors(), expected[i]) << i;
}

// The same order as sklearn's PolynomialFeatures(degree=3, include_bias=False) (fixture).
TEST(Candidates, OrderMatchesSklearnPolynomialFeatures) {
  const test::Csv powers = test::readCsv("candidates_d4_deg3.csv");
  const auto got = candidateMonomials(4, 3);
  ASSERT_EQ(static_cast<Eigen::Index>(got.size()), powers.data.rows());
  for (std::size_t i = 0; i < got.size(); ++i) {
    std::vector<int> factors;
    for (int j = 0; j < 4; ++j)
      for (int p = 0; p < static_cast<int>(powers.data(static_cast<Eigen::Index>(i), j)); ++p)
        factors.push_back(j);
    EXPECT_EQ(got[i].factors(), factors) << "candidate " << i;
  }
}
