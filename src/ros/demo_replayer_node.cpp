#include "treward/ros/demo_replayer_node.h"
#include "treward/sim/robot.h"

#include "treward/ros/params.h"
#include "treward/ros/paths.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "treward/io/selection_run.h"
#include "treward/ros/conversions.h"

namespace treward::rosio {

namespace {

// The DemoSource options (demoOptions()) as ROS parameters: ~topic, ~time_gap, ...
class ParamOptions : public DemoOptionReader {
 public:
  explicit ParamOptions(ParamReader& r) : r_(r) {}
  std::string text(const DemoOption& o, const std::string& def) override { return r_.getString(o.param, def); }
  std::string path(const DemoOption& o) override { return r_.getPath(o.param); }
  std::vector<std::string> list(const DemoOption& o) override { return r_.getStringList(o.param); }
  bool enabled(const DemoOption& o, bool def) override { return r_.getBool(o.param, def); }
  double number(const DemoOption& o, double def) override { return r_.getDouble(o.param, def); }
  bool given(const DemoOption& o) override { return r_.has(o.param); }
  long count(const DemoOption& o) override { return r_.getInt(o.param, 0, 0); }
  [[noreturn]] void fail(const DemoOption& o, const std::string& why) override { r_.fail(o.param, why); }

 private:
  ParamReader& r_;
};

}  // namespace

DemoReplayerNode::Params DemoReplayerNode::loadParams(ros::NodeHandle& pnh) {
  ParamReader r(pnh, "demo_replayer");
  Params p;
  auto& src = p.source;
  src.bag = r.getPath("bag", "", /*required=*/true);
  src.task = r.getString("task", "");
  // ~config: a task file; one with a robot: section defines the robot whose bag this is
  const std::string config = r.getPath("config");
  try {
    const sim::ResolvedTask resolved = resolveNodeTask(src.task, config, sim::RobotNeed::IfAny);
    src.task = resolved.name;
    src.robot = resolved.robot;
  } catch (const std::exception& e) {
    r.fail("config", std::string("is invalid: ") + e.what());
  }
  ParamOptions options(r);
  readDemoOptions(options, src);
  p.state_names = r.getStringList("state_names");
  p.max_degree = r.getInt("max_degree", 0, 0);      // 0 = the selector's config
  p.num_features = r.getInt("num_features", 0, 0);  // 0 = the selector's config
  p.service = r.getString("service", "select_features", /*required=*/true);
  p.wait_timeout = r.getDouble("wait_timeout", 0.0, 0.0);  // 0 = for ever
  p.keep_alive = r.getBool("keep_alive", false);
  r.getString("abort_service", "");  // used by reportRunFailure() in main()
  r.warnUnread();
  return p;
}

DemoReplayerNode::DemoReplayerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : nh_(nh), params_(loadParams(pnh)) {}

const Demos& DemoReplayerNode::readDemos() {
  if (read_) return demos_;
  demos_ = loadDemos(params_.source);
  if (!demos_.warning.empty()) ROS_WARN("demo_replayer: %s", demos_.warning.c_str());
  read_ = true;
  const auto& e = demos_.expert;
  ROS_INFO(
      "demo_replayer: %s: %zu expert trajectories (%zu states of dimension %zu) from %s (%s, times "
      "from %s)",
      params_.source.bag.c_str(), e.trajectories.size(), e.states(), e.dim(), e.topic.c_str(),
      e.datatype.c_str(), toString(e.stamp_source).c_str());
  if (!demos_.non_expert.trajectories.empty())
    ROS_INFO("demo_replayer: %zu non-expert trajectories (%zu states) from %s",
             demos_.non_expert.trajectories.size(), demos_.non_expert.states(),
             demos_.non_expert.topic.c_str());
  return demos_;
}

treward::SelectFeatures::Request DemoReplayerNode::makeRequest() {
  const Demos& d = readDemos();
  treward::SelectFeatures::Request req;
  for (const auto& t : d.expert.trajectories) req.expert.push_back(toMsg(t));
  for (const auto& t : d.non_expert.trajectories) req.non_expert.push_back(toMsg(t));
  req.state_names = io::resolveStateNames(params_.state_names, d.expert.state_names, {},
                                                d.expert.dim(), "");
  req.max_degree = static_cast<uint32_t>(params_.max_degree);
  req.num_features = static_cast<uint32_t>(params_.num_features);
  return req;
}

std::string DemoReplayerNode::failure() const {
  if (response_.success || response_.message.empty()) return "";
  return failed_call_ ? "selection failed (" + nh_.resolveName(params_.service) + "): " + response_.message
                      : response_.message;
}

bool DemoReplayerNode::run() {
  failed_call_ = false;
  treward::SelectFeatures srv;
  srv.request = makeRequest();
  response_ = treward::SelectFeatures::Response();
  const std::string service = nh_.resolveName(params_.service);
  const ros::WallTime start = ros::WallTime::now();
  while (ros::ok()) {
    if (ros::service::waitForService(service, ros::Duration(5.0))) break;
    const double waited = (ros::WallTime::now() - start).toSec();
    if (params_.wait_timeout > 0 && waited >= params_.wait_timeout) {
      response_.message = "service " + service + " did not appear within " +
                          std::to_string(params_.wait_timeout) + " s";
      ROS_ERROR("demo_replayer: %s", response_.message.c_str());
      return false;
    }
    ROS_INFO("demo_replayer: waiting for service %s (%.0f s)", service.c_str(), waited);
  }
  if (!ros::ok()) return false;
  ROS_INFO("demo_replayer: calling %s with %zu expert and %zu non-expert trajectories",
           service.c_str(), srv.request.expert.size(), srv.request.non_expert.size());
  if (!ros::service::call(service, srv)) {
    response_.message = "call of " + service + " failed (service died or the request was rejected)";
    ROS_ERROR("demo_replayer: %s", response_.message.c_str());
    return false;
  }
  response_ = srv.response;
  if (!response_.success) {
    failed_call_ = true;
    ROS_ERROR("demo_replayer: selection failed: %s", response_.message.c_str());
    return false;
  }
  std::ostringstream os;
  for (std::size_t k = 0; k < response_.model.terms.size(); ++k)
    os << "\n  " << k + 1 << ". F = " << (k < response_.scores.size() ? response_.scores[k] : 0.0)
       << "  " << response_.model.terms[k].expr;
  ROS_INFO("demo_replayer: %s%s", response_.message.c_str(), os.str().c_str());
  return true;
}

}  // namespace treward::rosio
