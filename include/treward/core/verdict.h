#pragma once
/// @file verdict.h
/// @brief A verdict without a ground truth: does a learner do what the demos do?
///
/// The verdict compares the learner's states with the demos' states, feature by feature, in
/// the demos' own units, and the learner's episode lengths with the demos'. It needs no reward
/// (learned or true), so it applies to a robot that has no ground truth:
///  - the gap of state feature j is the 1-D Wasserstein distance W1 between the learner's
///    values of s_j and the demos' values, divided by the per-state standard deviation of s_j
///    over the demos (its "spread"): a learner whose speed is one spread lower than the
///    demos' throughout has gap 1; one that holds a joint still where the demos swing it
///    about 0.8;
///  - the same gap between two halves of the demos (odd against even trajectories) says how
///    far demos are from each other (the held-out gap);
///  - where the robot has a base that travels in the demos (VerdictOptions::travel_states,
///    the base's horizontal velocity, whose mean along the demos' mean direction is at least
///    VerdictOptions::min_travel_speed of its spread), the demos' purpose is the distance the
///    base covers: the learner "does what the demos do" when its base covers at least
///    VerdictOptions::min_progress_ratio of the demos' distance per episode and its mean
///    episode length is at least VerdictOptions::min_length_ratio of the demos' (a robot that
///    falls early, where the health rule ends episodes). The largest gaps are reported, not
///    judged: demos of one expert show one gait, and another gait that covers the same ground
///    holds its joints elsewhere (docs/evaluation.md, "The verdict");
///  - otherwise (a fixed base, or demos whose base does not travel) the learner does what the
///    demos do when its largest gap is at most max(VerdictOptions::max_gap,
///    VerdictOptions::holdout_factor x the held-out gap) and its episodes are long enough as above.
/// ROS-free, Eigen only.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/types.h"

namespace treward::core {

/// The verdict's limits (docs/evaluation.md, "The verdict"): a gap of two spreads, the
/// conventional two-sigma line, and four fifths of the demos' episode length and of the
/// distance their base covers per episode.
struct VerdictOptions {
  double max_gap = 2.0;           ///< largest gap (spreads) of a learner that does what the demos do
  double holdout_factor = 2.0;    ///< demos far from each other widen the limit to this x their gap
  double min_length_ratio = 0.8;  ///< learner's mean episode length over the demos' (capped at max steps)
  double min_progress_ratio = 0.8;  ///< learner's base distance per episode over the demos'
  /// The demos' base travels when its mean velocity along the mean's direction is at least this
  /// x the per-state spread of that velocity (a net displacement, not a sway).
  double min_travel_speed = 0.5;
  /// State dimensions of the base's horizontal velocity (sim::Task::baseTravelStates()): one
  /// (a planar robot's forward slide) or two (a free base's world vx, vy); empty = no base.
  std::vector<int> travel_states;
  int reported = 3;               ///< gaps listed (largest first; the summary names at most 3)
  /// A feature whose spread over the demos is below this is constant there and is not judged.
  double min_spread = 1e-9;

  /// @throw std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

/// One state feature's gap.
struct StateGap {
  int index = -1;          ///< state dimension
  std::string name;        ///< its name ("s<index>" when no names are known)
  double gap = 0;          ///< W1(learner, demos) / spread
  double learner_mean = 0;
  double demo_mean = 0;
  double demo_spread = 0;  ///< per-state std over the demos
};

/// What a verdict measured, and what it says.
struct Verdict {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool measured = false;   ///< false: no verdict (no demos or no learner states)
  bool matches = false;    ///< "does what the demos do"
  std::vector<StateGap> largest;  ///< the VerdictOptions::reported largest gaps, largest first
  double largest_gap = kNaN;      ///< largest[0].gap
  int largest_gap_index = -1;
  std::string largest_gap_name;
  double mean_gap = kNaN;         ///< mean gap over the judged features
  double holdout_gap = kNaN;      ///< largest gap of odd demos against even ones (NaN: one demo)
  double gap_limit = kNaN;        ///< the limit applied: max(max_gap, holdout_factor x holdout_gap)
  double learner_length = kNaN;   ///< learner's mean episode length (steps)
  double demo_length = kNaN;      ///< demos' mean length, capped at the learner's step limit
  double length_ratio = kNaN;     ///< learner_length / demo_length
  double min_length_ratio = kNaN; ///< the limit applied
  int learner_episodes = 0;
  /// The demos' base travels (VerdictOptions::travel_states): then the distance decides.
  bool travels = false;
  std::string travel_name;        ///< the travel states' names ("rootx_vel", "torso_vx+torso_vy")
  double demo_speed = kNaN;       ///< the demos' mean base velocity along their mean direction
  double learner_speed = kNaN;    ///< the learner's, along the demos' direction
  /// (learner_speed x learner_length) / (demo_speed x demo_length): distance per episode.
  double progress_ratio = kNaN;
  double min_progress_ratio = kNaN;  ///< the limit applied

  /// One line: "does what the demos do (its base covers 1.02 x the demos' distance per episode;
  /// ...)" or "does not do what the demos do: its base covers 0.35 x the demos' distance ...".
  std::string summary() const;
  /// "does" / "does_not" / "not_measured" (metrics.csv, status.yaml).
  std::string word() const;
};

/// @brief The demos as the verdict sees them: every state feature's sorted values, mean and
///        spread, their mean episode length and the held-out gap, computed once; then
///        judge() any number of learners cheaply.
class DemoReference {
 public:
  DemoReference() = default;
  /// @param demos the expert demonstrations, one trajectory each (same dimension; empty ones
  ///        are left out, at least one must hold states)
  /// @param names a name per state dimension (may be empty: "s0", "s1", ...)
  /// @throw std::invalid_argument for no demo states, differing dimensions, a NaN or
  ///        Inf value (names the demo and row), names of the wrong count, bad options or a
  ///        travel state out of range.
  DemoReference(const std::vector<StateTrajectory>& demos, std::vector<std::string> names,
                VerdictOptions options = {});
  /// The same from the demos stacked (@p lengths: their lengths in order; empty = one demo).
  DemoReference(const RowMatrixXd& stacked, const std::vector<Eigen::Index>& lengths,
                std::vector<std::string> names, VerdictOptions options = {});

  bool valid() const { return dim_ > 0; }
  int dim() const { return dim_; }
  const std::vector<std::string>& names() const { return names_; }
  double holdoutGap() const { return holdout_gap_; }
  double meanLength() const { return mean_length_; }
  /// The demos' base travels (see VerdictOptions::travel_states); its speed along its direction.
  bool travels() const { return travels_; }
  double demoSpeed() const { return demo_speed_; }

  /// @brief The verdict on @p learner's episodes.
  /// @param max_episode_steps the learner's step limit (caps the demos' length; 0 = none)
  /// @throw std::invalid_argument when a trajectory's dimension differs or a value is NaN/Inf.
  Verdict judge(const std::vector<StateTrajectory>& learner, int max_episode_steps = 0) const;
  /// The same over trajectories held elsewhere (e.g. rollouts).
  Verdict judge(const std::vector<const StateTrajectory*>& learner, int max_episode_steps = 0) const;

 private:
  void build(const std::vector<const StateTrajectory*>& demos);

  VerdictOptions opt_;
  int dim_ = 0;
  std::vector<std::string> names_;
  std::vector<Eigen::VectorXd> sorted_;  ///< per dimension, the demos' values sorted
  Eigen::VectorXd mean_, spread_;
  double mean_length_ = 0;
  double holdout_gap_ = Verdict::kNaN;
  bool travels_ = false;
  Eigen::VectorXd direction_;  ///< unit vector over opt_.travel_states: the demos' mean direction
  double demo_speed_ = Verdict::kNaN;
  std::string travel_name_;
};

/// @brief W1 of two samples given sorted (ascending), sizes may differ; what
///        core::wasserstein1d() computes, without sorting.
double wasserstein1dSorted(const double* a, Eigen::Index n, const double* b, Eigen::Index m);

}  // namespace treward::core
