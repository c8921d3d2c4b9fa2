#pragma once
/// @file feature_selector_node.h
/// @brief The feature_selector node: unsupervised feature selection as a ROS service.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ros/ros.h>
#include <treward/FeatureSelection.h>
#include <treward/SelectFeatures.h>

#include "treward/core/selection.h"

namespace treward::rosio {

/// @brief Serves `select_features` (treward/SelectFeatures) and publishes the latest result
///        latched on `feature_selection` (treward/FeatureSelection).
///
/// Parameters (private): `config` (path of a task YAML with `selection:` and `state_names:`;
/// default config/tasks/<task>.yaml of the package when it exists, else the built-in
/// defaults), `task` (free text stored in the model, default ""), `threads` (overrides the
/// config's selection.threads when >= 0, default -1), `spinner_threads` (default 4, >= 2),
/// `max_candidates` (refuse requests whose degree gives more candidates, default 200000),
/// `abort_service` (main() tells this treward/AbortRun service when the node cannot start,
/// reportRunFailure(); "" = none; learn.launch: irl_learner/abort_run).
/// Request fields max_degree / num_features override the config when non-zero; empty
/// state_names in a request fall back to the config's state_names, then to s0, s1, ...
///
/// The selection runs on a worker thread owned by the node; the service callback waits for it
/// while the other spinner threads keep topics and services responsive. A call made while a
/// selection is running gets success = false, message "busy: ...". Every error is answered
/// with success = false and the error message; nothing escapes a callback.
class FeatureSelectorNode {
 public:
  /// @brief Read and validate the parameters (and the config file), advertise.
  /// @throw std::runtime_error naming the parameter or the file on bad values (main() reports
  ///        it and exits non-zero).
  FeatureSelectorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~FeatureSelectorNode();
  FeatureSelectorNode(const FeatureSelectorNode&) = delete;
  FeatureSelectorNode& operator=(const FeatureSelectorNode&) = delete;

  /// Threads the AsyncSpinner of main() should use (parameter `spinner_threads`).
  int spinnerThreads() const { return params_.spinner_threads; }
  /// @brief Ctrl-C: a selection in progress stops within one block of work (core::CancelScope)
  ///        and its call fails with "cancelled"; call before the spinner is destroyed.
  void cancel() { cancel_ = true; }

 private:
  struct Params {
    std::string config_path;  ///< resolved; "" = built-in defaults
    std::string task;
    int threads = -1;
    int spinner_threads = 4;
    int max_candidates = 200000;
    core::SelectionConfig selection;
    std::vector<std::string> state_names;  ///< from the config file
  };
  static Params loadParams(ros::NodeHandle& pnh);

  bool onSelect(treward::SelectFeatures::Request& req, treward::SelectFeatures::Response& res);
  /// The work of one request (runs on the worker thread); throws on bad input.
  void select(const treward::SelectFeatures::Request& req, treward::SelectFeatures::Response& res);
  void workerLoop();

  Params params_;
  ros::Publisher selection_pub_;
  ros::ServiceServer select_srv_;

  std::atomic<bool> busy_{false};
  std::mutex mu_;
  std::condition_variable cv_;
  std::function<void()> job_;  ///< pending job for the worker, guarded by mu_
  bool stop_ = false;
  std::atomic<bool> cancel_{false};
  std::thread worker_;
};

}  // namespace treward::rosio
