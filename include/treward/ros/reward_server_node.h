#pragma once
/// @file reward_server_node.h
/// @brief The reward_server node: serves R(s) of the current RewardModel on /reward, follows
///        the models a learner publishes, and lets people amend, inspect and save the model.
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <treward/AmendWeights.h>
#include <treward/GetRewardModel.h>
#include <treward/RewardModel.h>
#include <treward/RewardStamped.h>
#include <treward/SaveRewardModel.h>
#include <treward/State.h>

#include "treward/core/reward_model.h"

namespace treward::rosio {

/// @brief ROS wrapper around core::RewardModel.
///
/// Parameters (private): `model_file` (YAML, optional), `state_topic` (default "state"),
/// `model_topic` (default "reward_model", a learner's latched RewardModel), `queue_size`
/// (default 2000 states: 2 s at 1 kHz), `save_directory` (default $ROS_HOME/treward/models,
/// else ~/.ros/treward/models; "~/..." and relative paths as resolveUserPath()),
/// `max_clock_skew` (default 10 s; see Model updates).
/// Publishes `reward` (RewardStamped) and the served model latched on `~reward_model`; services
/// `~amend_weights`, `~get_reward_model`, `~save_reward_model`. Never throws out of a callback.
///
/// Saving: `~save_reward_model` writes only inside `save_directory` (any caller can call it, so
/// it must not be a way to overwrite any file the process may write). A relative path is taken
/// inside the directory, an absolute one must lie inside it; a path leaving it through `..` or a
/// symbolic link is refused (confinedSavePath()) with success false and a message
/// naming the reason and the directory, and nothing is written. The directory and the
/// request's subdirectories in it are created on demand; the file is written atomically
/// (io::saveRewardModelYaml(): temporary file in the same directory, then rename).
///
/// Model updates: the followed `model_topic` is the trust boundary (ROS 1 has no
/// authentication: whoever can publish there is trusted to set the reward). On it the newest
/// valid model wins, decided by `run_id` and `header.stamp`:
/// - a model whose non-empty `run_id` differs from that of the last model accepted from the
///   topic is a new learner run and is accepted whatever its stamp (a restarted learner, or one
///   on a machine whose clock is behind);
/// - otherwise a model stamped no later than the last one accepted is ignored (INFO log naming
///   both stamps; an equal stamp is a re-delivery, e.g. a latched model after a reconnect, and
///   must not undo an amendment);
/// - a zero stamp counts as the time of receipt (publishers should stamp models), and so does a
///   stamp more than `~max_clock_skew` seconds (default 10) ahead of this server's clock (WARN
///   naming the skew): one message from a publisher with a skewed clock cannot lock out every
///   later model.
/// The message's `revision` is informational only (a restarted learner starts at 0 again). A
/// model that fails validation
/// (core::validateRewardModelParts()) is refused with an ERROR log: the served model stays and
/// /reward keeps being published; the reason is logged cut to 2000 characters (a message may
/// carry megabytes of names or expressions). An `~amend_weights` call always applies to the
/// served model. The served `revision` is this server's own counter: load = 1, + 1 per
/// accepted model or amendment; the served message's `run_id` is that of the last model
/// accepted from the topic (empty for a loaded file). `~reward_model` is published with a
/// queue of 10, so a
/// subscriber gets every revision even when one replaces another at once, and can look up the
/// model of each reward's `model_revision`.
class RewardServer {
 public:
  /// @brief Read parameters, load the model file if given, advertise everything.
  /// @throw std::runtime_error on invalid parameters or an unreadable model_file (the node's
  ///        main() reports it and exits non-zero).
  RewardServer(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  struct Params {
    std::string model_file;
    std::string state_topic;
    std::string model_topic;
    int queue_size;
    std::string save_directory;  ///< absolute; empty = saving disabled (no ROS_HOME / HOME)
    double max_clock_skew;       ///< s a model's stamp may lie ahead of this clock
  };
  static Params loadParams(ros::NodeHandle& pnh);

  void onState(const treward::State::ConstPtr& msg);
  void onModel(const treward::RewardModel::ConstPtr& msg);
  bool onAmend(treward::AmendWeights::Request& req, treward::AmendWeights::Response& res);
  bool onGet(treward::GetRewardModel::Request& req, treward::GetRewardModel::Response& res);
  bool onSave(treward::SaveRewardModel::Request& req, treward::SaveRewardModel::Response& res);
  /// Install @p model as the served one (revision + 1) and publish it latched.
  void serve(core::RewardModel model, const std::string& why);
  /// The served model as a message (with the run_id of the last accepted topic model).
  treward::RewardModel servedMsg() const;

  Params params_;
  std::optional<core::RewardModel> model_;
  uint32_t served_revision_ = 0;
  /// header.stamp (zero = time of receipt) of the last model accepted from model_topic
  std::optional<ros::Time> last_topic_stamp_;
  /// run_id of the last model accepted from model_topic (also the served message's run_id)
  std::string last_topic_run_id_;
  std::vector<double> term_values_;
  treward::RewardStamped reward_msg_;
  ros::Publisher reward_pub_, model_pub_;
  ros::Subscriber state_sub_, model_sub_;
  ros::ServiceServer amend_srv_, get_srv_, save_srv_;
};

}  // namespace treward::rosio
