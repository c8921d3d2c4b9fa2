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
/// Parameters (private): `task` (default half_cheetah), `profile` (profile YAML path,
/// required), `out` (run directory, required), `resume` (default false), `selection_file`
/// (selection YAML; empty = wait for the latched `feature_selection` topic),
/// `shutdown_when_done` (default true: ros::requestShutdown() after the last iteration, which
/// ends a launch whose node has required="true").
/// Publishes `reward_model` (latched RewardModel, revision = iteration) and `irl_progress`.
class IrlLearnerNode {
 public:
  /// @throw std::runtime_error on bad parameters or an unreadable profile/selection file.
  IrlLearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~IrlLearnerNode();

 private:
  struct Params {
    std::string task, profile, out, selection_file;
    std::string bag, topic;  ///< expert states for the Wasserstein progress metric ("" = none)
    bool resume = false;
    bool shutdown_when_done = true;
  };
  static Params loadParams(ros::NodeHandle& pnh);
  void onSelection(const treward::FeatureSelection::ConstPtr& msg);
  void start(core::SelectionRecord sel);
  void run(core::SelectionRecord sel);

  Params params_;
  learn::IrlConfig cfg_;
  ros::Publisher model_pub_, progress_pub_;
  ros::Subscriber selection_sub_;
  std::thread worker_;
  std::atomic<bool> started_{false};
  std::atomic<bool> stop_{false};
};

}  // namespace treward
