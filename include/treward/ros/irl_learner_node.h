#pragma once
/// @file irl_learner_node.h
/// @brief irl_learner node: runs the max-ent IRL loop (learn::IrlLearner) off the ROS thread
///        on a feature selection, publishing the reward after every iteration.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <ros/ros.h>
#include <treward/FeatureSelection.h>

#include "treward/core/selection_io.h"
#include "treward/learn/irl.h"

namespace treward {

/// @brief ROS wrapper of learn::IrlLearner.
///
/// Parameters (private, read with rosparam::ParamReader: a wrong type is an error):
/// `task` (default half_cheetah), `profile` (profile YAML path, required), `out` (run
/// directory, required), `resume` (default false: continue the run in `out`), `overwrite`
/// (default false: replace a previous run's outputs in `out`; without either, a directory
/// holding a previous run is refused), `selection_file` (selection YAML; empty = wait for the
/// latched `feature_selection` topic), `selection_timeout` (seconds to wait for it, default
/// 600, 0 = for ever), `bag`/`topic` (expert states for the Wasserstein metric and the
/// expert-state resets), `keep_alive` (default false: after the last iteration the node
/// stays up, so a launch whose node is required keeps running and serving; false ends it).
/// Publishes `reward_model` (latched RewardModel, revision = iteration) and `irl_progress`,
/// and writes `status.yaml` (learn::RunStatus: running, done, failed or stopped) in `out`.
/// A failure (bad selection, selection timeout, an IRL error) logs an ERROR, writes state
/// failed, shuts the node down and makes exitCode() 1.
class IrlLearnerNode {
 public:
  /// @throw std::runtime_error on bad parameters or an unreadable profile/selection file.
  IrlLearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~IrlLearnerNode();
  /// @brief 0 while running and after success or a stop, 1 after a failure.
  int exitCode() const { return failed_ ? 1 : 0; }

 private:
  struct Params {
    std::string task, profile, out, selection_file;
    std::string bag, topic;  ///< expert states for the Wasserstein progress metric ("" = none)
    bool resume = false;
    bool overwrite = false;
    bool keep_alive = false;
    double selection_timeout = 600;
  };
  static Params loadParams(ros::NodeHandle& pnh);
  void onSelection(const treward::FeatureSelection::ConstPtr& msg);
  void start(core::SelectionRecord sel);
  void run(core::SelectionRecord sel);
  void onWaitTimer(const ros::WallTimerEvent&);
  /// Log @p what as an ERROR, record it in status.yaml and shut the node down (exit code 1).
  void fail(const std::string& what);
  void writeStatus(const std::string& state, const std::string& message, int done);

  Params params_;
  learn::IrlConfig cfg_;
  ros::Publisher model_pub_, progress_pub_;
  ros::Subscriber selection_sub_;
  ros::WallTimer wait_timer_;
  ros::WallTime wait_start_;
  std::thread worker_;
  std::atomic<bool> started_{false};
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::atomic<int> completed_{0};  ///< iterations done (for status.yaml at a stop or failure)
};

}  // namespace treward
