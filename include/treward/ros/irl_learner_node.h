#pragma once
/// @file irl_learner_node.h
/// @brief irl_learner node: runs the max-ent IRL loop (learn::IrlLearner) off the ROS thread
///        on a feature selection, publishing the reward after every iteration.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <ros/ros.h>
#include <treward/AbortRun.h>
#include <treward/FeatureSelection.h>
#include <treward/RewardModel.h>

#include "treward/io/selection_file.h"
#include "treward/learn/irl.h"
#include "treward/learn/run_owner.h"

namespace treward::rosio {

/// @brief ROS wrapper of learn::IrlLearner.
///
/// Parameters (private, read with ParamReader: a wrong type is an error):
/// `task` (default half_cheetah), `profile` (required: a profile name such as quick or long,
/// or a profile YAML path, by the rule of `treward learn --profile`, io::findProfile()), `config` (task
/// file whose `irl:` / `sac:` sections apply; default config/tasks/<task>.yaml), `out` (run
/// directory, required), `resume` (default false: continue the run in `out`), `overwrite`
/// (default false: replace a previous run's outputs in `out`; without either, a directory
/// holding a previous run is refused), `selection_file` (selection YAML; empty = wait for the
/// latched `feature_selection` topic), `selection_timeout` (seconds to wait for it, default
/// 600, 0 = for ever), `bag`/`topic` (expert states for the Wasserstein metric and the
/// expert-state resets; with `mode` gail or airl, the expert's transitions, required), `mode`
/// (irl, default: wait for the selection; gail | airl: the adversarial baselines, which start at
/// once from the bag and publish no reward_model, see learn/adversarial.h), `keep_alive`
/// (default false: after the last iteration the node
/// stays up, so a launch whose node is required keeps running and serving; false ends it),
/// `end_launch` (default false: with keep_alive false, a finished run ends the roslaunch that
/// started this node as a Ctrl-C does, instead of only this node; learn.launch sets it).
/// Publishes `reward_model` (latched RewardModel, revision = iteration, `run_id` = this
/// process's run id) and `irl_progress`, serves `~abort_run` (treward/AbortRun), and writes
/// `status.yaml` (learn::RunStatus: running, done, failed or stopped) in `out`.
///
/// Who writes what, and when (docs/architecture.md, "How a run ends"):
/// - Every check that can refuse the run directory (a used directory without resume or
///   overwrite; a resume whose checkpoint has other settings, learn::checkResume(); a resume
///   whose selection differs, checked when the selection arrives) comes before anything is
///   written into it. A refused run leaves every file there byte-identical, status.yaml
///   included: the refusal is the ERROR/FATAL on the console and the exit status 1.
/// - Once the run is accepted its status.yaml is written through one learn::RunOwner: by the
///   node while it waits for the selection (`running`; `failed` with the message for a failure
///   of its own, such as a bad selection or the selection timeout, or one reported on
///   `~abort_run`: demo_replayer's unusable bag or failed selection, feature_selector that could
///   not start; `stopped` when ROS shuts it down first), then by learn::runLearning() for the
///   learning itself (`running` after each iteration, `done`, `stopped` at Ctrl-C, `failed`
///   for an error or an `~abort_run` while IRL runs).
/// A failure logs an ERROR, shuts the node down and makes exitCode() 1.
class IrlLearnerNode {
 public:
  /// @throw std::runtime_error on bad parameters or an unreadable profile/selection file.
  IrlLearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~IrlLearnerNode();
  /// @brief 0 while running and after success or a stop, 1 after a failure.
  int exitCode() const { return failed_ ? 1 : 0; }

 private:
  struct Params {
    std::string task, profile, config, out, selection_file;
    std::shared_ptr<const io::TaskFile> task_file;  ///< config parsed (sim::ResolvedTask::settings)
    std::string bag, topic;  ///< expert states for the Wasserstein progress metric ("" = none)
    std::string non_expert_bag;  ///< a robot's second bag (only recorded in demos.yaml)
    std::string mode = "irl";  ///< irl | gail | airl
    bool resume = false;
    bool overwrite = false;
    bool keep_alive = false;
    bool end_launch = false;
    double selection_timeout = 600;
  };
  static Params loadParams(ros::NodeHandle& pnh);
  void onSelection(const treward::FeatureSelection::ConstPtr& msg);
  void start(io::SelectionRecord sel);
  /// The worker's job: the learning run (learn::runLearning) of ~mode's learner; @p sel is the
  /// selection for IRL and nullopt for gail / airl / ground_truth.
  void run(std::optional<io::SelectionRecord> sel);
  void publishProgress(const learn::IterationRecord& r, const std::string& expression);
  void onWaitTimer(const ros::WallTimerEvent&);
  bool onAbort(treward::AbortRun::Request& req, treward::AbortRun::Response& res);
  /// Log @p what as an ERROR, record it in status.yaml (once the run is accepted, unless
  /// @p recorded: runLearning() did) and shut the node down (exit code 1), after
  /// @p shutdown_delay_s seconds (0 = at once).
  void fail(const std::string& what, double shutdown_delay_s = 0.0, bool recorded = false);
  /// keep_alive false after a finished run: with ~end_launch and roslaunch as this node's parent,
  /// end the launch as a Ctrl-C does (roslaunch then stops every node, this one included, and
  /// prints no "REQUIRED process has died"); else shut this node down.
  void endLaunch();
  /// Run @p write (a status.yaml write); a failure to write is a warning.
  void record(const std::function<void()>& write);
  treward::RewardModel modelMsg(const core::RewardModel& m) const;

  Params params_;
  learn::RunConfig cfg_;
  /// status.yaml: the node's own early states (waiting for the selection, a failure or a stop
  /// before it arrives); the learning's are runLearning()'s, with the same options
  std::optional<learn::RunOwner> owner_;
  const std::string run_id_;  ///< node name, host, pid and start time: one id per process
  ros::Publisher model_pub_, progress_pub_;
  ros::Subscriber selection_sub_;
  ros::ServiceServer abort_srv_;
  ros::WallTimer wait_timer_;
  ros::WallTimer shutdown_timer_;  ///< fail() with a delay
  ros::WallTime wait_start_;
  std::thread worker_;
  std::atomic<bool> started_{false};
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  /// the run directory is this run's to write (fresh or overwrite: at once; resume: once the
  /// selection passed learn::checkResume())
  std::atomic<bool> accepted_{false};
  std::atomic<bool> finished_{false};
  std::mutex abort_mu_;
  std::string abort_reason_;  ///< set by ~abort_run while IRL runs
  std::atomic<int> completed_{0};  ///< iterations done (for status.yaml at a stop or failure)
};

}  // namespace treward::rosio
