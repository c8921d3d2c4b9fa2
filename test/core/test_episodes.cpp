// core::episodeStarts / splitTrajectories: how decoded state messages become trajectories, without
// a bag (the bag readers decode, this splits).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "treward/core/episodes.h"

using namespace treward::core;

namespace {

std::string errorOf(const StateSamples& s, const SplitOptions& o) {
  try {
    splitTrajectories(s, o);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// 1-D states 0, 1, 2, ... at the given times
StateSamples atTimes(const std::vector<double>& times) {
  StateSamples s;
  for (std::size_t i = 0; i < times.size(); ++i) s.add({static_cast<double>(i)}, times[i]);
  return s;
}

}  // namespace

TEST(Episodes, TimeGapsSplitBothWaysAndMarkersAlways) {
  const StateSamples s = atTimes({0.0, 0.1, 0.2, 1.0, 1.1, 0.3, 0.35});
  SplitRule rule;
  rule.time_gap = 0.5;
  // 0.2 -> 1.0 is a gap forward, 1.1 -> 0.3 one backward; 0.3 -> 0.35 is not
  EXPECT_EQ(episodeStarts(s.samples, rule), (std::vector<std::size_t>{0, 3, 5}));
  rule.time_gap = 0;  // never on time
  EXPECT_EQ(episodeStarts(s.samples, rule), (std::vector<std::size_t>{0}));
  // a robot bag also splits where the time goes back by less than the gap
  const StateSamples back = atTimes({0.0, 0.1, 0.05, 0.15});
  rule.time_gap = 0.5;
  EXPECT_EQ(episodeStarts(back.samples, rule), (std::vector<std::size_t>{0}));
  rule.split_when_time_goes_back = true;
  EXPECT_EQ(episodeStarts(back.samples, rule), (std::vector<std::size_t>{0, 2}));
  // a marker message starts a trajectory whatever the times say
  StateSamples marked = atTimes({0.0, 0.1, 0.2});
  marked.samples[1].marker_before = true;
  EXPECT_EQ(episodeStarts(marked.samples, SplitRule{}), (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(episodeStarts({}, SplitRule{}).empty());
}

TEST(Episodes, TheEpisodeFieldSplitsAndTimeDoesNot) {
  StateSamples s;
  // episode 4 (steps 0-2), episode 5 (0-1), then episode 5 again from step 0 (a restart)
  const int64_t ep[] = {4, 4, 4, 5, 5, 5};
  const int64_t st[] = {0, 1, 2, 0, 1, 0};
  for (int i = 0; i < 6; ++i) s.add({1.0 * i, 10.0 * i}, 100.0 * i, false, ep[i], st[i]);
  SplitOptions o;
  o.rule.episode_field = true;
  const SplitTrajectories t = splitTrajectories(s, o);
  ASSERT_EQ(t.trajectories.size(), 3u);
  EXPECT_EQ(t.trajectories[0].rows(), 3);
  EXPECT_EQ(t.trajectories[1].rows(), 2);
  EXPECT_EQ(t.trajectories[2].rows(), 1);
  EXPECT_EQ(t.trajectories[1](1, 1), 40.0);  // the 5th message's second value
  EXPECT_EQ(t.episode_ids, (std::vector<int64_t>{4, 5, 5}));
  EXPECT_EQ(t.start_times, (std::vector<double>{0.0, 300.0, 500.0}));
  EXPECT_EQ(t.samples_used, 6u);
}

TEST(Episodes, KeepsTheFirstTrajectoriesAndCountsTheirSamples) {
  const StateSamples s = atTimes({0, 0.1, 1, 1.1, 1.2, 2, 3});
  SplitOptions o;
  o.max_trajectories = 2;
  const SplitTrajectories t = splitTrajectories(s, o);
  ASSERT_EQ(t.trajectories.size(), 2u);
  EXPECT_EQ(t.samples_used, 5u);
  EXPECT_EQ(t.trajectories[1](2, 0), 4.0);
  EXPECT_EQ(t.episode_ids, (std::vector<int64_t>{-1, -1}));
}

TEST(Episodes, ErrorsNameWhereWhatAndWhy) {
  SplitOptions o;
  o.where = "demo.bag: topic /s";
  o.state_names = {"x", "y"};
  EXPECT_EQ(errorOf(StateSamples{}, o), "demo.bag: topic /s has no messages");
  // too few trajectories: says what splits them
  o.min_trajectories = 3;
  o.marker_source = "messages on /reset";
  const std::string few = errorOf(atTimes({0, 0.1, 2}), o);
  EXPECT_NE(few.find("demo.bag: topic /s: found 2 trajectories (split on gaps over 0.5"), std::string::npos) << few;
  EXPECT_NE(few.find("or messages on /reset), at least 3 are needed"), std::string::npos) << few;
  o.min_trajectories = 0;
  // ragged dimensions, naming the trajectory, step and message
  StateSamples ragged;
  ragged.add({1, 2}, 0);
  ragged.add({1, 2}, 0.1);
  ragged.add({1, 2}, 2);
  ragged.add({1}, 2.1);
  const std::string r = errorOf(ragged, o);
  EXPECT_NE(r.find("trajectory 1, step 1 (message 3): the state has 1 values, but the first state of the topic has 2"),
            std::string::npos)
      << r;
  // a NaN, naming the dimension and its state name, and the episode
  StateSamples nan;
  nan.add({1, 2}, 0, false, 7, 0);
  nan.add({1, std::numeric_limits<double>::quiet_NaN()}, 0.1, false, 7, 1);
  o.rule.episode_field = true;
  const std::string n = errorOf(nan, o);
  EXPECT_NE(n.find("trajectory 0, step 1 (message 1, episode 7): dimension 1 (y) is nan"), std::string::npos) << n;
  StateSamples empty;
  empty.add({}, 0);
  EXPECT_NE(errorOf(empty, o).find("the state has no values"), std::string::npos);
}
