#pragma once
/// @file episodes.h
/// @brief A stream of decoded state messages split into trajectories (episodes). ROS-free: the
///        bag readers (treward/ros/bag_reader.h, robot_bag.h) decode messages into
///        StateSamples and split them here, so the splitting is tested without a bag.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "treward/core/types.h"

namespace treward::core {

/// One state message, decoded, before splitting.
struct StateSample {
  std::size_t offset = 0;      ///< first value in StateSamples::values
  std::size_t size = 0;        ///< number of values
  double time = 0.0;           ///< the message's time (s), from the chosen stamp source
  bool marker_before = false;  ///< an episode-marker message arrived since the previous sample
  int64_t episode = -1;        ///< the message's episode field; -1 = the type has none
  int64_t step = -1;           ///< the message's step field; -1 = the type has none
};

/// The decoded messages of one topic, in order.
struct StateSamples {
  std::vector<StateSample> samples;
  std::vector<double> values;  ///< every sample's values, one after the other
  /// Append a sample holding @p v.
  void add(const std::vector<double>& v, double time, bool marker_before = false, int64_t episode = -1,
           int64_t step = -1);
};

/// What starts a new trajectory. A marker (StateSample::marker_before) always does.
struct SplitRule {
  /// Split where the episode field changes or the step field returns to 0 (and not on time).
  bool episode_field = false;
  /// Otherwise split where consecutive times are more than this many seconds apart, or the time
  /// goes back by more; <= 0 = never on time.
  double time_gap = 0.5;
  /// Also split wherever the time goes back at all (a robot bag replayed twice).
  bool split_when_time_goes_back = false;
};

/// @brief The index of the first sample of every trajectory (0 first when there are samples).
std::vector<std::size_t> episodeStarts(const std::vector<StateSample>& samples, const SplitRule& rule);

/// How many trajectories to keep and how to name things in errors.
struct SplitOptions {
  SplitRule rule;
  std::size_t max_trajectories = 0;  ///< keep the first N; 0 = all
  std::size_t min_trajectories = 0;  ///< fail when fewer (0 = no check)
  std::string where;                 ///< prefix of every error, e.g. "demo.bag: topic /s"
  std::string marker_source;         ///< what the markers are, for the error ("messages on /reset")
  std::vector<std::string> state_names;  ///< for errors naming a dimension (may be empty)
};

/// The trajectories of a split.
struct SplitTrajectories {
  std::vector<StateTrajectory> trajectories;  ///< T_i x d each, in order
  std::vector<int64_t> episode_ids;           ///< each trajectory's first episode field (-1: none)
  std::vector<double> start_times;            ///< each trajectory's first time (s)
  std::size_t samples_used = 0;               ///< samples in the kept trajectories
};

/// @brief Split @p samples at episodeStarts(), keep the first max_trajectories, and copy them
///        into trajectories, checking every state: all of the first state's dimension (> 0) and
///        finite.
/// @throw std::runtime_error "<where>: ..." for no samples, an empty first state, fewer than
///        min_trajectories trajectories (saying what splits them), ragged dimensions or a NaN /
///        Inf value (naming the trajectory, its step, the message index, the episode and the
///        dimension).
SplitTrajectories splitTrajectories(const StateSamples& samples, const SplitOptions& options);

}  // namespace treward::core
