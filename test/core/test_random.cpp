// core/random.h: the project's own distributions reproduce the numbers recorded runs were made
// with (libstdc++'s std::uniform_*_distribution) and are fixed values on any standard library.
#include <random>

#include <gtest/gtest.h>

#include "treward/core/random.h"

using namespace treward::core;

TEST(Random, FixedValuesOnEveryStandardLibrary) {
  // mt19937_64's output is fixed by the standard, so these are too (computed once, here).
  std::mt19937_64 r(42);
  EXPECT_DOUBLE_EQ(uniformReal(r, -1.0, 2.0), 1.2654665988636169);
  EXPECT_DOUBLE_EQ(uniformReal(r, -1.0, 2.0), 0.91709418156409228);
  EXPECT_DOUBLE_EQ(uniformReal(r, -1.0, 2.0), 1.2564356022440797);
  std::mt19937_64 q(7);
  for (unsigned long expected : {755UL, 950UL, 120UL, 893UL, 143UL})
    EXPECT_EQ(uniformInt<unsigned long>(q, 3, 1000), expected);
  std::mt19937_64 z(7);
  EXPECT_DOUBLE_EQ(unitDouble(z), 0.75438530415285798);
}

#ifdef __GLIBCXX__
TEST(Random, SameNumbersAsLibstdcxxDistributions) {
  // The runs recorded before core/random.h drew from std::uniform_real_distribution and
  // std::uniform_int_distribution; on libstdc++ the replacements give the same numbers.
  std::mt19937_64 a(123), b(123);
  for (int i = 0; i < 20000; ++i) {
    const double lo = -0.5 * (i % 7), hi = 1.0 + (i % 5);
    std::uniform_real_distribution<double> u(lo, hi);
    ASSERT_EQ(uniformReal(a, lo, hi), u(b)) << "draw " << i;
  }
  for (int i = 0; i < 20000; ++i) {
    const long lo = i % 11, hi = lo + 1 + (i * 7919L) % 100000;
    std::uniform_int_distribution<long> u(lo, hi);
    ASSERT_EQ(uniformInt<long>(a, lo, hi), u(b)) << "draw " << i;
  }
  // a range that is not a power of two and near 2^63 exercises the rejection step
  const std::size_t big = (std::size_t{1} << 63) + 12345;
  for (int i = 0; i < 2000; ++i) {
    std::uniform_int_distribution<std::size_t> u(0, big);
    ASSERT_EQ(uniformInt<std::size_t>(a, 0, big), u(b)) << "draw " << i;
  }
}
#endif

TEST(Random, NamedStreamsKeepTheirSeeds) {
  // The derivations the code used inline before they had names.
  const uint64_t s = 17;
  EXPECT_EQ(streams::kTrainingEpisode.derive(s, 5), s * 1000003ULL + 5);
  EXPECT_EQ(streams::kExpertReset.derive(s), s ^ 0xD1B54A32D192ED03ULL);
  EXPECT_EQ(streams::kAgentReset.derive(s, 3), s + 7919ULL * 3);
  EXPECT_EQ(streams::kIrlRollouts.derive(s, 4), 500000ULL + 1000ULL * 4);
  EXPECT_EQ(streams::kRandomActions.derive(s), s ^ 0x5851F42D4C957F2DULL);
  EXPECT_EQ(streams::kEvaluationActions.derive(s), s * 6364136223846793005ULL + 1442695040888963407ULL);
  EXPECT_EQ(streams::kDemoActions.derive(s), s * 7919ULL + 1);
  EXPECT_NE(mixedStream(s, 1), mixedStream(s, 2));
}

TEST(Random, UniformIntStaysInRangeAndCoversIt) {
  std::mt19937_64 r(1);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    const int v = uniformInt<int>(r, -1, 2);
    ASSERT_GE(v, -1);
    ASSERT_LE(v, 2);
    ++counts[v + 1];
  }
  for (int c : counts) EXPECT_GT(c, 800);  // about 1000 each
}
