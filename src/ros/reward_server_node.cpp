#include "treward/ros/reward_server_node.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "treward/io/reward_model_file.h"
#include "treward/ros/conversions.h"
#include "treward/ros/params.h"
#include "treward/ros/paths.h"

namespace treward::rosio {

RewardServer::Params RewardServer::loadParams(ros::NodeHandle& pnh) {
  ParamReader r(pnh, "reward_server");
  Params p;
  p.model_file = r.getPath("model_file");
  p.state_topic = r.getString("state_topic", "state", /*required=*/true);
  p.model_topic = r.getString("model_topic", "reward_model");  // empty = follow no learner
  p.queue_size = r.getInt("queue_size", 2000, 1);
  p.save_directory = r.getPath("save_directory");
  if (p.save_directory.empty()) p.save_directory = defaultSaveDirectory();
  p.max_clock_skew = r.getDouble("max_clock_skew", 10.0, 0.0);
  r.warnUnread();
  return p;
}

RewardServer::RewardServer(ros::NodeHandle& nh, ros::NodeHandle& pnh) : params_(loadParams(pnh)) {
  reward_pub_ = nh.advertise<treward::RewardStamped>("reward", params_.queue_size);
  // Queue 10, not 1: a model replaced right after it was served (a learner's model, then an
  // amendment) still reaches every subscriber, so each /reward model_revision can be looked up.
  model_pub_ = pnh.advertise<treward::RewardModel>("reward_model", 10, /*latch=*/true);
  if (!params_.model_file.empty()) {
    core::RewardModel m = io::loadRewardModelYaml(params_.model_file);  // throws with the path
    serve(std::move(m), "loaded " + params_.model_file);
  }
  state_sub_ = nh.subscribe(params_.state_topic, static_cast<uint32_t>(params_.queue_size),
                            &RewardServer::onState, this, ros::TransportHints().tcpNoDelay());
  if (!params_.model_topic.empty())
    model_sub_ = nh.subscribe(params_.model_topic, 10, &RewardServer::onModel, this);
  amend_srv_ = pnh.advertiseService("amend_weights", &RewardServer::onAmend, this);
  get_srv_ = pnh.advertiseService("get_reward_model", &RewardServer::onGet, this);
  save_srv_ = pnh.advertiseService("save_reward_model", &RewardServer::onSave, this);
  if (params_.save_directory.empty())
    ROS_WARN("reward_server: ~save_reward_model is disabled: no ~save_directory and neither "
             "ROS_HOME nor HOME is set");
  else
    ROS_INFO("reward_server: ~save_reward_model writes inside %s", params_.save_directory.c_str());
  if (!model_)
    ROS_INFO("reward_server: no ~model_file; waiting for a RewardModel on %s",
             model_sub_ ? model_sub_.getTopic().c_str() : "(no ~model_topic)");
}

void RewardServer::serve(core::RewardModel model, const std::string& why) {
  ++served_revision_;
  model.setRevision(served_revision_);
  model_ = std::move(model);
  term_values_.assign(model_->numTerms(), 0.0);
  model_pub_.publish(servedMsg());
  ROS_INFO("reward_server: revision %u (%s): R = %s", served_revision_, why.c_str(),
           model_->expression(3).c_str());
}

treward::RewardModel RewardServer::servedMsg() const {
  treward::RewardModel m = toMsg(*model_);
  m.run_id = last_topic_run_id_;
  return m;
}

void RewardServer::onState(const treward::State::ConstPtr& msg) {
  if (!model_) {
    ROS_WARN_THROTTLE(5.0, "reward_server: dropping states: no reward model yet (give ~model_file "
                           "or publish a RewardModel on %s)",
                      params_.model_topic.c_str());
    return;
  }
  const std::size_t d = static_cast<std::size_t>(model_->dim());
  if (msg->data.size() != d) {
    ROS_WARN_THROTTLE(1.0,
                      "reward_server: dropping state (episode %u, step %u) on %s: expected %zu "
                      "dimensions, received %zu",
                      msg->episode, msg->step, state_sub_.getTopic().c_str(), d, msg->data.size());
    return;
  }
  for (std::size_t i = 0; i < d; ++i) {
    if (!std::isfinite(msg->data[i])) {
      ROS_WARN_THROTTLE(1.0,
                        "reward_server: dropping state (episode %u, step %u): data[%zu] = %f is "
                        "not finite (expected %zu finite dimensions, received %zu)",
                        msg->episode, msg->step, i, msg->data[i], d, msg->data.size());
      return;
    }
  }
  reward_msg_.header = msg->header;
  reward_msg_.model_revision = served_revision_;
  reward_msg_.reward = model_->evaluateTerms(msg->data.data(), term_values_.data());
  reward_msg_.term_values = term_values_;
  reward_pub_.publish(reward_msg_);
}

namespace {
std::string stampText(const ros::Time& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%u.%09u", t.sec, t.nsec);
  return buf;
}

// At most @p max characters of @p s: a refused message may carry megabytes of names or
// expressions, and the ERROR line quoting the reason must stay a line.
std::string bounded(const std::string& s, std::size_t max = 2000) {
  return s.size() <= max ? s : s.substr(0, max) + "... (" + std::to_string(s.size()) + " characters)";
}
}  // namespace

void RewardServer::onModel(const treward::RewardModel::ConstPtr& msg) {
  // The topic is the trust boundary: the newest valid model on it wins (reward_server_node.h, Model
  // updates): a new run_id is a new learner run; within a run, newest by header stamp (zero,
  // or too far in the future, = time of receipt); revision is informational.
  const ros::Time now = ros::Time::now();
  const bool unstamped = msg->header.stamp.isZero();
  ros::Time stamp = unstamped ? now : msg->header.stamp;
  std::string stamp_note = unstamped ? " (unstamped: time of receipt)" : "";
  if (!unstamped && stamp > now + ros::Duration(params_.max_clock_skew)) {
    ROS_WARN("reward_server: RewardModel (revision %u, run_id '%s') on %s is stamped %s, %.1f s ahead "
             "of this clock (%s), more than ~max_clock_skew = %.1f s: taking the time of receipt "
             "as its stamp. Check the publisher's clock (chrony / ntp).",
             msg->revision, bounded(msg->run_id, 200).c_str(), model_sub_.getTopic().c_str(),
             stampText(stamp).c_str(), (stamp - now).toSec(), stampText(now).c_str(),
             params_.max_clock_skew);
    stamp = now;
    stamp_note = " (" + stampText(msg->header.stamp) + " lay in the future: time of receipt)";
  }
  const bool new_run = !msg->run_id.empty() && msg->run_id != last_topic_run_id_;
  // Equal stamps are a re-delivery (a latched model after a reconnect): ignoring it keeps an
  // amendment made since.
  if (!new_run && last_topic_stamp_ && stamp <= *last_topic_stamp_) {
    ROS_INFO("reward_server: ignoring RewardModel (revision %u) on %s: its stamp %s is not newer "
             "than the last accepted one, %s, of the same run_id '%s'",
             msg->revision, model_sub_.getTopic().c_str(), stampText(stamp).c_str(),
             stampText(*last_topic_stamp_).c_str(), bounded(msg->run_id, 200).c_str());
    return;
  }
  try {
    core::RewardModel m = fromMsg(*msg);
    last_topic_stamp_ = stamp;
    last_topic_run_id_ = msg->run_id;
    serve(std::move(m), "RewardModel (revision " + std::to_string(msg->revision) + ", stamp " +
                            stampText(stamp) + stamp_note +
                            (msg->run_id.empty() ? "" : ", run_id " + bounded(msg->run_id, 200)) +
                            (new_run ? ", a new run" : "") + ") from " + model_sub_.getTopic());
  } catch (const std::exception& e) {
    ROS_ERROR("reward_server: rejected RewardModel (revision %u, stamp %s) on %s: %s (the served "
              "model is unchanged)",
              msg->revision, stampText(stamp).c_str(), model_sub_.getTopic().c_str(),
              bounded(e.what()).c_str());
  }
}

bool RewardServer::onAmend(treward::AmendWeights::Request& req,
                           treward::AmendWeights::Response& res) {
  if (!model_) {
    res.success = false;
    res.message = "no reward model is served yet; load one with ~model_file or publish a "
                  "RewardModel on " + params_.model_topic;
    return true;
  }
  core::RewardModel candidate = *model_;
  core::Amendment a{req.index, req.expr, req.weight, req.scale};
  try {
    const std::string what = candidate.amend(a);
    serve(std::move(candidate), "amended: " + what);
    res.success = true;
    res.message = what;
  } catch (const std::exception& e) {
    res.success = false;
    res.message = std::string(e.what()) +
                  ". Nothing changed; list the terms with: rosservice call " +
                  ros::this_node::getName() + "/get_reward_model";
    ROS_WARN("reward_server: amend_weights refused: %s", e.what());
  }
  res.model = servedMsg();
  return true;
}

bool RewardServer::onGet(treward::GetRewardModel::Request&, treward::GetRewardModel::Response& res) {
  if (model_) {
    res.model = servedMsg();
  } else {
    ROS_WARN("reward_server: get_reward_model called before any model was served");
  }
  return true;
}

bool RewardServer::onSave(treward::SaveRewardModel::Request& req,
                          treward::SaveRewardModel::Response& res) {
  res.success = false;
  if (!model_) {
    res.message = "no reward model is served yet";
    return true;
  }
  if (req.path.empty()) {
    res.message = "path is empty; give a file inside " + params_.save_directory +
                  " (~save_directory), e.g. rosservice call " + ros::this_node::getName() +
                  "/save_reward_model \"path: 'reward.yaml'\"";
    return true;
  }
  std::string path;
  try {
    path = confinedSavePath(params_.save_directory, req.path);
  } catch (const std::exception& e) {
    res.message = e.what();
    ROS_WARN("reward_server: save_reward_model %s", e.what());
    return true;
  }
  try {
    io::saveRewardModelYaml(*model_, path);  // temp file in the same directory + rename
    res.success = true;
    res.message = "saved revision " + std::to_string(model_->revision()) + " to " + path;
    ROS_INFO("reward_server: %s", res.message.c_str());
  } catch (const std::exception& e) {
    res.message = e.what();
  }
  return true;
}

}  // namespace treward::rosio
