// Tests of the ground-truth-free verdict (core/verdict.h): the sorted 1-D W1 against the
// sorting one, a learner drawn like the demos, one that lacks what the demos do in one state
// feature, one whose episodes end early, and the held-out gap.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/metrics.h"
#include "treward/core/verdict.h"

using namespace treward;
using treward::core::DemoReference;
using treward::core::Verdict;

namespace {

// Trajectories of a "walker": s0 = forward speed around @p speed, s1 = a joint swinging
// sin(t) with amplitude @p swing, s2 = a constant (not judged), plus noise.
std::vector<StateTrajectory> walkers(int n, int length, double speed, double swing, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::uniform_real_distribution<double> phase(0.0, 6.28);
  std::vector<StateTrajectory> out;
  for (int i = 0; i < n; ++i) {
    StateTrajectory t(length, 3);
    const double p = phase(rng);
    for (int r = 0; r < length; ++r) {
      t(r, 0) = speed + noise(rng);
      t(r, 1) = swing * std::sin(0.2 * r + p) + 0.1 * noise(rng);
      t(r, 2) = 1.0;
    }
    out.push_back(t);
  }
  return out;
}

const std::vector<std::string> kNames = {"x_vel", "knee", "constant"};

}  // namespace

TEST(Verdict, SortedW1MatchesTheSortingOne) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> d(0.0, 1.0);
  Eigen::VectorXd a(57), b(91);
  for (auto& v : a) v = d(rng);
  for (auto& v : b) v = 0.5 + 2.0 * d(rng);
  const double expected = core::wasserstein1d(a, b);
  std::sort(a.data(), a.data() + a.size());
  std::sort(b.data(), b.data() + b.size());
  EXPECT_NEAR(core::wasserstein1dSorted(a.data(), a.size(), b.data(), b.size()), expected, 1e-12);
  // ties and equal samples
  const double t1[] = {0, 0, 1, 1}, t2[] = {0, 1, 1, 1};
  EXPECT_NEAR(core::wasserstein1dSorted(t1, 4, t2, 4), 0.25, 1e-12);
  EXPECT_NEAR(core::wasserstein1dSorted(t1, 4, t1, 4), 0.0, 1e-12);
}

TEST(Verdict, ALearnerThatMatchesTheDemosDoesWhatTheyDo) {
  const DemoReference ref(walkers(40, 200, 3.0, 1.0, 1), kNames);
  EXPECT_LT(ref.holdoutGap(), 0.2);
  const Verdict v = ref.judge(walkers(10, 200, 3.0, 1.0, 2));
  ASSERT_TRUE(v.measured);
  EXPECT_TRUE(v.matches) << v.summary();
  EXPECT_EQ(v.word(), "does");
  EXPECT_LT(v.largest_gap, 0.3);
  EXPECT_NEAR(v.length_ratio, 1.0, 1e-12);
  // the constant feature is not judged
  for (const auto& g : v.largest) EXPECT_NE(g.name, "constant");
  EXPECT_NE(v.summary().find("does what the demos do"), std::string::npos) << v.summary();
}

TEST(Verdict, ALearnerThatStandsStillDoesNotAndTheGapIsNamed) {
  const DemoReference ref(walkers(40, 200, 3.0, 1.0, 1), kNames);
  // the demos' speed has spread 0.3 (the noise): a learner at speed 0 is 10 spreads away
  const Verdict v = ref.judge(walkers(10, 200, 0.0, 1.0, 2));
  ASSERT_TRUE(v.measured);
  EXPECT_FALSE(v.matches);
  EXPECT_EQ(v.word(), "does_not");
  EXPECT_EQ(v.largest_gap_name, "x_vel");
  EXPECT_EQ(v.largest_gap_index, 0);
  EXPECT_NEAR(v.largest_gap, 3.0 / 0.3, 0.5);
  EXPECT_NEAR(v.largest.front().learner_mean, 0.0, 0.05);
  EXPECT_NEAR(v.largest.front().demo_mean, 3.0, 0.05);
  const std::string s = v.summary();
  EXPECT_NE(s.find("does not do what the demos do"), std::string::npos) << s;
  EXPECT_NE(s.find("x_vel"), std::string::npos) << s;
}

TEST(Verdict, ALearnerThatLacksTheSwingDoesNot) {
  const DemoReference ref(walkers(40, 200, 3.0, 1.0, 1), kNames);
  const Verdict v = ref.judge(walkers(10, 200, 3.0, 0.0, 2));  // the knee held still
  EXPECT_EQ(v.largest_gap_name, "knee");
  // W1(sin amplitude 1, ~0) / std(sin) = (2/pi) / (1/sqrt 2) = 0.90: below the limit of 2,
  // so a stiffer gait alone still "does what the demos do"; with the limit lowered it does not
  EXPECT_NEAR(v.largest_gap, 0.9, 0.1);
  EXPECT_TRUE(v.matches);
  core::VerdictOptions strict;
  strict.max_gap = 0.5;
  const DemoReference strict_ref(walkers(40, 200, 3.0, 1.0, 1), kNames, strict);
  EXPECT_FALSE(strict_ref.judge(walkers(10, 200, 3.0, 0.0, 2)).matches);
}

TEST(Verdict, ALearnerThatFallsEarlyDoesNot) {
  const DemoReference ref(walkers(40, 200, 3.0, 1.0, 1), kNames);
  const Verdict v = ref.judge(walkers(10, 60, 3.0, 1.0, 2));
  EXPECT_FALSE(v.matches);
  EXPECT_NEAR(v.length_ratio, 0.3, 1e-12);
  EXPECT_NE(v.summary().find("episodes last 60 steps"), std::string::npos) << v.summary();
  EXPECT_NE(v.summary().find("within it"), std::string::npos) << v.summary();  // its gaps are fine
  // a step limit below the demos' length caps the demos' length
  EXPECT_TRUE(ref.judge(walkers(10, 60, 3.0, 1.0, 2), 60).matches);
}

// Where the base travels (s0 is its forward velocity), the distance per episode decides.
core::VerdictOptions travelling() {
  core::VerdictOptions o;
  o.travel_states = {0};
  return o;
}

TEST(Verdict, WhereTheBaseTravelsTheDistanceDecides) {
  const DemoReference ref(walkers(40, 200, 3.0, 1.0, 1), kNames, travelling());
  EXPECT_TRUE(ref.travels());
  EXPECT_NEAR(ref.demoSpeed(), 3.0, 0.05);
  // as fast as the demos, with the knee held still beyond a strict gap limit: another gait that
  // covers the same ground does what the demos do; the gap is reported
  core::VerdictOptions strict = travelling();
  strict.max_gap = 0.5;
  const DemoReference strict_ref(walkers(40, 200, 3.0, 1.0, 1), kNames, strict);
  const Verdict stiff = strict_ref.judge(walkers(10, 200, 3.0, 0.0, 2));
  EXPECT_TRUE(stiff.travels);
  EXPECT_TRUE(stiff.matches) << stiff.summary();
  EXPECT_NEAR(stiff.progress_ratio, 1.0, 0.05);
  EXPECT_EQ(stiff.largest_gap_name, "knee");
  EXPECT_NE(stiff.summary().find("moves otherwise than the demos"), std::string::npos) << stiff.summary();
  // at 0.85 of the demos' speed (1.5 spreads) in episodes of 0.9 of theirs, every gap and the
  // length are within their limits, but it covers 0.77 of the demos' distance per episode
  const Verdict slow = ref.judge(walkers(10, 180, 2.55, 1.0, 2));
  EXPECT_LT(slow.largest_gap, 2.0);
  EXPECT_FALSE(slow.matches);
  EXPECT_NEAR(slow.progress_ratio, 0.765, 0.02);
  EXPECT_NE(slow.summary().find("x the demos' distance per episode"), std::string::npos) << slow.summary();
  // without the travel states the same learner "does"
  EXPECT_TRUE(DemoReference(walkers(40, 200, 3.0, 1.0, 1), kNames).judge(walkers(10, 180, 2.55, 1.0, 2)).matches);
  // longer episodes at a lower speed cover the same distance: 0.8 of the speed x 1.25 the length
  const Verdict longer = ref.judge(walkers(10, 250, 2.4, 1.0, 2), 0);
  EXPECT_NEAR(longer.progress_ratio, 1.0, 0.03);
  EXPECT_TRUE(longer.matches) << longer.summary();
  // one that falls early does not, at the demos' speed
  EXPECT_FALSE(ref.judge(walkers(10, 60, 3.0, 1.0, 2)).matches);
  // backwards is negative progress
  EXPECT_LT(ref.judge(walkers(10, 200, -3.0, 1.0, 2)).progress_ratio, 0);
}

TEST(Verdict, ABaseThatOnlySwaysDoesNotTravel) {
  // s0 around 0.1 with spread 0.3: no net displacement, so the gap rule decides
  const DemoReference ref(walkers(40, 200, 0.1, 1.0, 1), kNames, travelling());
  EXPECT_FALSE(ref.travels());
  const Verdict v = ref.judge(walkers(10, 200, 0.1, 1.0, 2));
  EXPECT_FALSE(v.travels);
  EXPECT_TRUE(v.matches);
  EXPECT_TRUE(std::isnan(v.progress_ratio));
  // a two-dimensional base velocity: the demos move along (3, 4)/5 at speed 5
  std::vector<StateTrajectory> demos = walkers(20, 100, 3.0, 1.0, 1);
  for (auto& t : demos) t.col(1) = t.col(0) * (4.0 / 3.0);
  core::VerdictOptions two;
  two.travel_states = {0, 1};
  const DemoReference planar(demos, kNames, two);
  EXPECT_TRUE(planar.travels());
  EXPECT_NEAR(planar.demoSpeed(), 5.0, 0.1);
  std::vector<StateTrajectory> sideways = walkers(5, 100, 4.0, 0.0, 2);
  for (auto& t : sideways) t.col(1) = -0.75 * t.col(0);  // along (4, -3)/5: at right angles
  EXPECT_NEAR(planar.judge(sideways).progress_ratio, 0.0, 0.05);
  // a travel state out of range is refused
  core::VerdictOptions bad;
  bad.travel_states = {3};
  EXPECT_THROW(DemoReference(walkers(3, 20, 3.0, 1.0, 1), kNames, bad), std::invalid_argument);
  bad.travel_states = {0, 0};
  EXPECT_THROW(DemoReference(walkers(3, 20, 3.0, 1.0, 1), kNames, bad), std::invalid_argument);
}

TEST(Verdict, DemosFarFromEachOtherWidenTheLimit) {
  // the even demos run at 3; half the odd ones at 9: odd against even demos differ
  std::vector<StateTrajectory> demos;
  const auto slow = walkers(10, 100, 3.0, 1.0, 1), fast = walkers(10, 100, 9.0, 1.0, 2);
  for (int i = 0; i < 10; ++i) {
    demos.push_back(slow[i]);
    demos.push_back(i % 2 ? fast[i] : slow[i]);  // odd demos: half of them fast
  }
  const DemoReference ref(demos, kNames);
  EXPECT_GT(ref.holdoutGap(), 0.5);
  const Verdict v = ref.judge(walkers(4, 100, 3.0, 1.0, 3));
  EXPECT_NEAR(v.gap_limit, std::max(2.0, 2.0 * ref.holdoutGap()), 1e-12);
}

TEST(Verdict, StackedDemosGiveTheSameReference) {
  const auto demos = walkers(6, 50, 3.0, 1.0, 1);
  const DemoReference a(demos, kNames);
  const DemoReference b(stackTrajectories(demos), std::vector<Eigen::Index>(6, 50), kNames);
  const auto learner = walkers(3, 50, 2.0, 1.0, 5);
  EXPECT_DOUBLE_EQ(a.judge(learner).largest_gap, b.judge(learner).largest_gap);
  EXPECT_DOUBLE_EQ(a.holdoutGap(), b.holdoutGap());
  EXPECT_THROW(DemoReference(stackTrajectories(demos), std::vector<Eigen::Index>(5, 50), kNames),
               std::invalid_argument);
}

TEST(Verdict, BadInputIsRefusedWithItsPlace) {
  EXPECT_THROW(DemoReference({}, kNames), std::invalid_argument);
  EXPECT_THROW(DemoReference({StateTrajectory(0, 3)}, kNames), std::invalid_argument);  // no demo states
  {  // an empty demo among others is left out, in either form
    auto with_empty = walkers(4, 20, 3.0, 1.0, 1);
    with_empty.insert(with_empty.begin() + 1, StateTrajectory(0, 3));
    const DemoReference a(with_empty, kNames);
    const DemoReference b(stackTrajectories(with_empty), trajectoryLengths(with_empty), kNames);
    EXPECT_DOUBLE_EQ(a.meanLength(), 20.0);
    EXPECT_DOUBLE_EQ(b.meanLength(), 20.0);
  }
  auto demos = walkers(3, 20, 3.0, 1.0, 1);
  EXPECT_THROW(DemoReference(demos, {"a", "b"}), std::invalid_argument);
  const DemoReference ref(demos, kNames);
  auto bad = walkers(2, 20, 3.0, 1.0, 2);
  bad[1](7, 1) = std::nan("");
  try {
    ref.judge(bad);
    FAIL() << "a NaN state was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("learner trajectory 1, state 7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ref.judge({StateTrajectory(5, 2)}), std::invalid_argument);
  // no learner states: no verdict, never "does"
  const Verdict none = ref.judge(std::vector<StateTrajectory>{});
  EXPECT_FALSE(none.measured);
  EXPECT_FALSE(none.matches);
  EXPECT_EQ(none.word(), "not_measured");
}
