#pragma once
/// @file demo_replayer_node.h
/// @brief The demo_replayer node: reads demonstrations from a bag (rosbag C++ API, no
///        real-time play), splits them into trajectories and calls `select_features`.
#include <string>
#include <vector>

#include <ros/ros.h>
#include <treward/SelectFeatures.h>

#include "treward/ros/selection_pipeline.h"

namespace treward::rosio {

/// @brief Bag -> trajectories -> SelectFeatures call.
///
/// Parameters (private): `bag` (required), `topic` ("" = /<task>/state or the bag's only
/// treward/State topic), `non_expert_topic` ("" = /<task>/non_expert_state when in the bag,
/// "none" = no non-expert), `type` (auto | state | float64_multi_array | joint_state |
/// odometry), `joints` (list), `joint_velocities` (default true), `odom_fields` (list),
/// `state_names` (list), `episode_topic`, `time_gap` (s, default 0.5), `stamp_source`
/// (auto | header | receipt), `max_trajectories` (0 = all), `task`, `max_degree` and
/// `num_features` (0 = the selector's config), `service` (default "select_features"),
/// `wait_timeout` (s to wait for the service, 0 = forever), `keep_alive` (default false),
/// `abort_service` (the learner's treward/AbortRun service that main() tells about a failure,
/// reportRunFailure(); "" = none; learn.launch: irl_learner/abort_run).
class DemoReplayerNode {
 public:
  /// @brief Read and validate the parameters (the bag is read by run()).
  /// @throw std::runtime_error naming the parameter on a missing or bad value.
  DemoReplayerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

  /// @brief Read the bag into trajectories (the same loadDemos() as `treward select`).
  /// @throw std::runtime_error / std::invalid_argument with the bag reader's message.
  const Demos& readDemos();
  /// @brief The request for the trajectories read by readDemos() (reads the bag if not yet).
  /// @throw as readDemos(), or std::invalid_argument when ~state_names does not fit.
  treward::SelectFeatures::Request makeRequest();
  /// @brief readDemos(), wait for the service, call it and log the result.
  /// @return true when the selection succeeded; false when the call failed, the service said
  ///         success = false, or it did not appear within wait_timeout (all logged).
  /// @throw as readDemos() for a bad bag.
  bool run();

  bool keepAlive() const { return params_.keep_alive; }
  /// @brief Why the last run() returned false ("" after a success or a shutdown), e.g.
  ///        "selection failed (feature_selector): at least 3 expert trajectories are needed".
  std::string failure() const;
  /// Response of the last call made by run().
  const treward::SelectFeatures::Response& response() const { return response_; }

 private:
  struct Params {
    DemoSource source;
    std::vector<std::string> state_names;
    int max_degree = 0;
    int num_features = 0;
    std::string service;
    double wait_timeout = 0.0;
    bool keep_alive = false;
  };
  static Params loadParams(ros::NodeHandle& pnh);

  ros::NodeHandle nh_;
  Params params_;
  bool read_ = false;
  Demos demos_;
  treward::SelectFeatures::Response response_;
  bool failed_call_ = false;  ///< the service answered success = false
};

}  // namespace treward::rosio
