#include "treward/ros/irl_learner_node.h"

#include <yaml-cpp/yaml.h>
#include <treward/IrlProgress.h>
#include <treward/RewardModel.h>

#include "treward/core/factored.h"
#include "treward/ros/conversions.h"
#include "treward/ros/paths.h"
#include "treward/ros/selection_pipeline.h"

namespace treward {

IrlLearnerNode::Params IrlLearnerNode::loadParams(ros::NodeHandle& pnh) {
  Params p;
  pnh.param<std::string>("task", p.task, "half_cheetah");
  pnh.param<std::string>("profile", p.profile, "");
  pnh.param<std::string>("out", p.out, "");
  pnh.param<std::string>("selection_file", p.selection_file, "");
  pnh.param<std::string>("bag", p.bag, "");
  pnh.param<std::string>("topic", p.topic, "");
  pnh.param("resume", p.resume, false);
  pnh.param("shutdown_when_done", p.shutdown_when_done, true);
  p.profile = rospath::resolveUserPath(p.profile);
  p.out = rospath::resolveUserPath(p.out);
  p.selection_file = rospath::resolveUserPath(p.selection_file);
  p.bag = rospath::resolveUserPath(p.bag);
  if (p.profile.empty())
    throw std::runtime_error("~profile is required (e.g. $(find treward)/config/profiles/quick.yaml)");
  if (p.out.empty()) throw std::runtime_error("~out (run directory) is required");
  return p;
}

IrlLearnerNode::IrlLearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : params_(loadParams(pnh)) {
  YAML::Node profile;
  try {
    profile = YAML::LoadFile(params_.profile);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(params_.profile + ": " + e.what());
  }
  try {
    cfg_ = learn::IrlConfig::fromYaml(profile, params_.task);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(params_.profile + ": " + e.what());
  }
  model_pub_ = nh.advertise<treward::RewardModel>("reward_model", 1, /*latch=*/true);
  progress_pub_ = nh.advertise<treward::IrlProgress>("irl_progress", 10, /*latch=*/true);
  if (!params_.selection_file.empty()) {
    start(core::loadSelectionYaml(params_.selection_file));
  } else {
    selection_sub_ = nh.subscribe("feature_selection", 1, &IrlLearnerNode::onSelection, this);
    ROS_INFO("irl_learner: waiting for a FeatureSelection on %s", selection_sub_.getTopic().c_str());
  }
}

IrlLearnerNode::~IrlLearnerNode() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
}

void IrlLearnerNode::onSelection(const treward::FeatureSelection::ConstPtr& msg) {
  if (started_) {
    ROS_WARN("irl_learner: ignoring another FeatureSelection: a run is in progress");
    return;
  }
  try {
    start(msgconv::fromMsg(*msg));
  } catch (const std::exception& e) {
    ROS_ERROR("irl_learner: rejected FeatureSelection: %s", e.what());
  }
}

void IrlLearnerNode::start(core::SelectionRecord sel) {
  core::validateSelection(sel);
  if (sel.expectation.kind != cfg_.expectation.kind)
    throw std::runtime_error("the selection's mu_e was computed with expectation '" +
                             core::toString(sel.expectation.kind) + "' but the profile says '" +
                             core::toString(cfg_.expectation.kind) + "'");
  started_ = true;
  worker_ = std::thread([this, s = std::move(sel)]() mutable { run(std::move(s)); });
}

void IrlLearnerNode::run(core::SelectionRecord sel) {
  try {
    learn::IrlInputs in{sel.model, sel.mu_e, sel.expert_mean_length, {}, sel.feature_scale};
    if (!params_.bag.empty()) {
      // The progress metric and expert-state resets use the expert states: without resets a
      // bag problem is a warning (IrlLearner rejects resets without states).
      try {
        pipeline::DemoSource src;
        src.bag = params_.bag;
        src.task = params_.task;
        src.topic = params_.topic;
        in.expert_states = pipeline::loadExpertStates(src);
      } catch (const std::exception& e) {
        ROS_WARN("irl_learner: no Wasserstein metric and no expert-state resets (cannot read expert states: %s)",
                 e.what());
      }
    }
    learn::IrlLearner learner(cfg_, std::move(in), params_.out);
    core::saveSelectionYaml(sel, params_.out + "/selection.yaml");
    if (params_.resume) {
      const int done = learner.resume();
      ROS_INFO("irl_learner: resume: %d of %d iterations already done in %s", done, cfg_.iterations,
               params_.out.c_str());
    }
    // Publish the current model (the initial one, or the resumed one) right away.
    model_pub_.publish(msgconv::toMsg(learner.model()));
    while (!learner.finished() && !stop_ && ros::ok()) {
      const learn::IterationRecord r =
          learner.runIteration([](const std::string& line) { ROS_INFO("irl_learner: %s", line.c_str()); });
      model_pub_.publish(msgconv::toMsg(learner.model()));
      treward::IrlProgress p;
      p.header.stamp = ros::Time::now();
      p.iteration = r.iteration;
      p.iterations = cfg_.iterations;
      p.grad_norm = r.grad_norm;
      p.return_gt_mean = r.return_gt_mean;
      p.return_gt_std = r.return_gt_std;
      p.x_velocity_mean = r.x_velocity_mean;
      p.wasserstein = r.wasserstein;
      p.env_steps = static_cast<uint64_t>(r.env_steps_total);
      p.wall_time_s = r.wall_s_total;
      p.eta_s = r.eta_s;
      p.expression = learner.model().expression(3);
      progress_pub_.publish(p);
      ROS_INFO("irl_learner: %s  R = %s  (factored: %s)", learn::iterationSummary(r, cfg_.iterations).c_str(),
               p.expression.c_str(),
               core::factoredExpression(core::factorReward(learner.model()), learner.model().stateNames()).c_str());
    }
    if (learner.finished())
      ROS_INFO("irl_learner: done: %s/reward.yaml (%d terms): R = %s", params_.out.c_str(),
               learner.model().numTerms(), learner.model().expression(3).c_str());
  } catch (const std::exception& e) {
    ROS_ERROR("irl_learner: IRL failed: %s", e.what());
  }
  if (params_.shutdown_when_done) ros::requestShutdown();
}

}  // namespace treward
