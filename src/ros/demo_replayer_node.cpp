#include "treward/ros/demo_replayer_node.h"

#include "treward/ros/paths.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "treward/ros/conversions.h"

namespace treward {
namespace {

/// A list parameter given as a YAML list of strings or as one "a, b c" string.
std::vector<std::string> stringList(ros::NodeHandle& pnh, const std::string& name) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return {};
  const std::string full = pnh.getNamespace() + "/" + name;
  std::vector<std::string> out;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
    std::string s = static_cast<std::string>(v);
    for (char& c : s)
      if (c == ',') c = ' ';
    std::istringstream is(s);
    for (std::string w; is >> w;) out.push_back(w);
    return out;
  }
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::runtime_error(full + " must be a list of strings");
  for (int i = 0; i < v.size(); ++i) {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::runtime_error(full + "[" + std::to_string(i) + "] must be a string");
    out.push_back(static_cast<std::string>(v[i]));
  }
  return out;
}

}  // namespace

DemoReplayerNode::Params DemoReplayerNode::loadParams(ros::NodeHandle& pnh) {
  Params p;
  const std::string ns = pnh.getNamespace();
  auto& src = p.source;
  pnh.param<std::string>("bag", src.bag, "");
  if (src.bag.empty())
    throw std::runtime_error(ns + "/bag is required (path of the demonstration bag)");
  src.bag = rospath::resolveUserPath(src.bag);
  pnh.param<std::string>("task", src.task, "");
  pnh.param<std::string>("topic", src.topic, "");
  pnh.param<std::string>("non_expert_topic", src.non_expert_topic, "");
  std::string type, stamp;
  pnh.param<std::string>("type", type, "auto");
  pnh.param<std::string>("stamp_source", stamp, "auto");
  try {
    src.read.type = bagio::parseInputType(type);
    src.read.stamp_source = bagio::parseStampSource(stamp);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(ns + "/type or stamp_source: " + e.what());
  }
  src.read.joints = stringList(pnh, "joints");
  pnh.param("joint_velocities", src.read.joint_velocities, true);
  src.read.odom_fields = stringList(pnh, "odom_fields");
  try {
    for (const auto& f : src.read.odom_fields) bagio::parseOdometryField(f);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(ns + "/odom_fields: " + e.what());
  }
  pnh.param<std::string>("episode_topic", src.read.episode_topic, "");
  pnh.param("time_gap", src.read.time_gap, 0.5);
  if (!std::isfinite(src.read.time_gap))
    throw std::runtime_error(ns + "/time_gap must be a finite number of seconds (<= 0 disables)");
  int max_traj = 0;
  pnh.param("max_trajectories", max_traj, 0);
  if (max_traj < 0)
    throw std::runtime_error(ns + "/max_trajectories must be >= 0 (0 = all), got " +
                             std::to_string(max_traj));
  src.read.max_trajectories = static_cast<std::size_t>(max_traj);
  p.state_names = stringList(pnh, "state_names");
  pnh.param("max_degree", p.max_degree, 0);
  pnh.param("num_features", p.num_features, 0);
  if (p.max_degree < 0)
    throw std::runtime_error(ns + "/max_degree must be >= 0 (0 = selector's config)");
  if (p.num_features < 0)
    throw std::runtime_error(ns + "/num_features must be >= 0 (0 = selector's config)");
  pnh.param<std::string>("service", p.service, "select_features");
  if (p.service.empty()) throw std::runtime_error(ns + "/service must not be empty");
  pnh.param("wait_timeout", p.wait_timeout, 0.0);
  if (!(p.wait_timeout >= 0))
    throw std::runtime_error(ns + "/wait_timeout must be >= 0 (0 = forever)");
  pnh.param("keep_alive", p.keep_alive, false);
  return p;
}

DemoReplayerNode::DemoReplayerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : nh_(nh), params_(loadParams(pnh)) {}

const pipeline::Demos& DemoReplayerNode::readDemos() {
  if (read_) return demos_;
  demos_ = pipeline::loadDemos(params_.source);
  read_ = true;
  const auto& e = demos_.expert;
  ROS_INFO(
      "demo_replayer: %s: %zu expert trajectories (%zu states of dimension %zu) from %s (%s, times "
      "from %s)",
      params_.source.bag.c_str(), e.trajectories.size(), e.messages_read, e.dim(), e.topic.c_str(),
      e.datatype.c_str(), bagio::toString(e.stamp_source).c_str());
  if (!demos_.non_expert.trajectories.empty())
    ROS_INFO("demo_replayer: %zu non-expert trajectories (%zu states) from %s",
             demos_.non_expert.trajectories.size(), demos_.non_expert.messages_read,
             demos_.non_expert.topic.c_str());
  return demos_;
}

treward::SelectFeatures::Request DemoReplayerNode::makeRequest() {
  const pipeline::Demos& d = readDemos();
  treward::SelectFeatures::Request req;
  for (const auto& t : d.expert.trajectories) req.expert.push_back(msgconv::toMsg(t));
  for (const auto& t : d.non_expert.trajectories) req.non_expert.push_back(msgconv::toMsg(t));
  req.state_names = pipeline::resolveStateNames(params_.state_names, d.expert.state_names, {},
                                                d.expert.dim(), "");
  req.max_degree = static_cast<uint32_t>(params_.max_degree);
  req.num_features = static_cast<uint32_t>(params_.num_features);
  return req;
}

bool DemoReplayerNode::run() {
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

}  // namespace treward
