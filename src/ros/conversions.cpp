#include "treward/ros/conversions.h"

#include <stdexcept>

#include <ros/time.h>

namespace treward::rosio {

treward::RewardModel toMsg(const core::RewardModel& model) {
  treward::RewardModel msg;
  msg.header.stamp = ros::Time::isValid() ? ros::Time::now() : ros::Time(0);
  msg.revision = model.revision();
  msg.task = model.task();
  msg.state_names = model.stateNames();
  const auto& off = model.normalizer().offset();
  const auto& sc = model.normalizer().scale();
  msg.state_offset.assign(off.data(), off.data() + off.size());
  msg.state_scale.assign(sc.data(), sc.data() + sc.size());
  if (model.normalizer().clipped()) {
    const auto& lo = model.normalizer().low();
    const auto& hi = model.normalizer().high();
    msg.state_low.assign(lo.data(), lo.data() + lo.size());
    msg.state_high.assign(hi.data(), hi.data() + hi.size());
  }
  for (int k = 0; k < model.numTerms(); ++k) {
    treward::Monomial t;
    t.index = model.monomials()[k].index;
    t.power = model.monomials()[k].power;
    t.weight = model.weights()[k];
    t.expr = model.termExpr(k);
    msg.terms.push_back(t);
  }
  msg.expression = model.expression(4);
  return msg;
}

core::RewardModel fromMsg(const treward::RewardModel& msg) {
  core::Normalizer norm;
  try {
    const auto vec = [](const std::vector<double>& v) {
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    };
    norm = core::Normalizer(vec(msg.state_offset), vec(msg.state_scale), vec(msg.state_low), vec(msg.state_high));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("RewardModel ") + e.what());
  }
  std::vector<core::Monomial> monos;
  std::vector<std::string> exprs;
  Eigen::VectorXd w(static_cast<Eigen::Index>(msg.terms.size()));
  for (std::size_t k = 0; k < msg.terms.size(); ++k) {
    const auto& t = msg.terms[k];
    core::Monomial m;
    m.index = t.index;
    m.power = t.power;
    monos.push_back(std::move(m));
    exprs.push_back(t.expr);
    w[static_cast<Eigen::Index>(k)] = t.weight;
  }
  try {
    // Every check of the model (and of each term's expr against its index/power) is
    // core::validateRewardModelParts(), run by the constructor.
    core::RewardModel model(msg.task, msg.state_names, norm, monos, w, exprs);
    model.setRevision(msg.revision);
    return model;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("RewardModel: ") + e.what());
  }
}

treward::Trajectory toMsg(const StateTrajectory& traj) {
  treward::Trajectory msg;
  msg.dim = static_cast<uint32_t>(traj.cols());
  msg.data.assign(traj.data(), traj.data() + traj.size());
  return msg;
}

StateTrajectory fromMsg(const treward::Trajectory& msg) {
  if (msg.dim == 0) throw std::invalid_argument("Trajectory.dim is 0");
  if (msg.data.size() % msg.dim != 0)
    throw std::invalid_argument("Trajectory.data has " + std::to_string(msg.data.size()) +
                                " values, not a multiple of dim = " + std::to_string(msg.dim));
  const Eigen::Index rows = static_cast<Eigen::Index>(msg.data.size() / msg.dim);
  return Eigen::Map<const StateTrajectory>(msg.data.data(), rows, msg.dim);
}

treward::FeatureSelection toMsg(const io::SelectionRecord& s) {
  treward::FeatureSelection msg;
  msg.header.stamp = ros::Time::isValid() ? ros::Time::now() : ros::Time(0);
  msg.model = toMsg(s.model);
  msg.scores = s.scores;
  msg.expert_feature_expectations.assign(s.mu_e.data(), s.mu_e.data() + s.mu_e.size());
  msg.expert_mean_length = s.expert_mean_length;
  msg.expectation = core::toString(s.expectation.kind);
  msg.candidates_evaluated = static_cast<uint32_t>(s.candidates_evaluated);
  msg.feature_scale.assign(s.feature_scale.data(), s.feature_scale.data() + s.feature_scale.size());
  msg.selection_frequency = s.selection_frequency;
  return msg;
}

io::SelectionRecord fromMsg(const treward::FeatureSelection& msg) {
  io::SelectionRecord s;
  s.model = fromMsg(msg.model);
  s.scores = msg.scores;
  s.mu_e = Eigen::Map<const Eigen::VectorXd>(
      msg.expert_feature_expectations.data(),
      static_cast<Eigen::Index>(msg.expert_feature_expectations.size()));
  s.expert_mean_length = msg.expert_mean_length;
  try {
    s.expectation.kind =
        core::parseExpectationKind(msg.expectation.empty() ? "sum" : msg.expectation);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("FeatureSelection.expectation: ") + e.what());
  }
  s.candidates_evaluated = msg.candidates_evaluated;
  s.feature_scale = Eigen::Map<const Eigen::VectorXd>(msg.feature_scale.data(),
                                                      static_cast<Eigen::Index>(msg.feature_scale.size()));
  s.selection_frequency = msg.selection_frequency;
  try {
    io::validateSelection(s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("FeatureSelection: ") + e.what());
  }
  return s;
}

}  // namespace treward::rosio
