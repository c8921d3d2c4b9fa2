#include "treward/ros/feature_selector_node.h"
#include "treward/ros/paths.h"
#include "treward/sim/robot.h"

#include "treward/core/strings.h"
#include "treward/ros/params.h"

#include <chrono>
#include <future>
#include <stdexcept>

#include "treward/core/parallel.h"
#include "treward/io/selection_run.h"
#include "treward/io/task_file.h"
#include "treward/ros/conversions.h"
#include "treward/ros/selection_pipeline.h"

namespace treward::rosio {

FeatureSelectorNode::Params FeatureSelectorNode::loadParams(ros::NodeHandle& pnh) {
  ParamReader r(pnh, "feature_selector");
  Params p;
  const std::string config = r.getPath("config");
  p.task = r.getString("task", "");
  sim::ResolvedTask resolved;
  try {
    resolved = resolveNodeTask(p.task, config, sim::RobotNeed::IfAny);  // a task file with robot: is the task
    p.task = resolved.name;
  } catch (const std::exception& e) {
    throw std::runtime_error(pnh.getNamespace() + "/config: " + e.what());
  }
  p.threads = r.getInt("threads", -1, -1);  // -1 = the config's, 0 = all cores
  p.spinner_threads = r.getInt("spinner_threads", 4, 2);  // one waits for the worker
  p.max_candidates = r.getInt("max_candidates", 200000, 1);
  r.getString("abort_service", "");  // used by reportRunFailure() in main()
  r.warnUnread();
  p.config_path = resolved.settings->path;
  p.selection = resolved.settings->selection;
  p.state_names = resolved.settings->state_names;
  if (p.threads >= 0) p.selection.threads = p.threads;
  return p;
}

FeatureSelectorNode::FeatureSelectorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : params_(loadParams(pnh)) {
  selection_pub_ = nh.advertise<treward::FeatureSelection>("feature_selection", 1, /*latch=*/true);
  worker_ = std::thread(&FeatureSelectorNode::workerLoop, this);
  select_srv_ = nh.advertiseService("select_features", &FeatureSelectorNode::onSelect, this);
  if (params_.config_path.empty() && !params_.task.empty())
    ROS_WARN(
        "feature_selector: no config/tasks/%s.yaml found and no ~config given: built-in defaults",
        params_.task.c_str());
  ROS_INFO("feature_selector: config %s, task '%s', k = %d, max degree %d; serving %s",
           params_.config_path.empty() ? "(built-in defaults)" : params_.config_path.c_str(),
           params_.task.c_str(), params_.selection.num_features, params_.selection.max_degree,
           select_srv_.getService().c_str());
}

FeatureSelectorNode::~FeatureSelectorNode() {
  cancel_ = true;  // a running selection ends at its next block of work
  select_srv_.shutdown();
  {
    std::lock_guard<std::mutex> l(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FeatureSelectorNode::workerLoop() {
  const core::CancelScope scope(&cancel_);  // every parallelFor of the selection checks it
  while (true) {
    std::function<void()> job;
    {
      std::unique_lock<std::mutex> l(mu_);
      cv_.wait(l, [&] { return stop_ || job_; });
      if (!job_) return;  // stop requested and nothing pending
      job = std::move(job_);
      job_ = nullptr;
    }
    job();
  }
}

bool FeatureSelectorNode::onSelect(treward::SelectFeatures::Request& req,
                                   treward::SelectFeatures::Response& res) {
  bool expected = false;
  if (!busy_.compare_exchange_strong(expected, true)) {
    res.success = false;
    res.message = "busy: a selection is already running; call again when it has finished";
    ROS_WARN("feature_selector: rejected a call: %s", res.message.c_str());
    return true;
  }
  std::promise<void> done;
  {
    std::lock_guard<std::mutex> l(mu_);
    if (stop_) {
      busy_ = false;
      res.success = false;
      res.message = "shutting down";
      return true;
    }
    job_ = [&] {
      try {
        select(req, res);
      } catch (const core::OperationCancelled&) {
        res = treward::SelectFeatures::Response();
        res.success = false;
        res.message = "cancelled: feature_selector is shutting down";
      } catch (const std::exception& e) {
        res = treward::SelectFeatures::Response();
        res.success = false;
        res.message = e.what();
      } catch (...) {
        res = treward::SelectFeatures::Response();
        res.success = false;
        res.message = "unknown error";
      }
      done.set_value();
    };
  }
  cv_.notify_one();
  done.get_future().wait();
  if (!res.success) ROS_ERROR("feature_selector: selection failed: %s", res.message.c_str());
  busy_ = false;
  return true;
}

void FeatureSelectorNode::select(const treward::SelectFeatures::Request& req,
                                 treward::SelectFeatures::Response& res) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto convert = [](const std::vector<treward::Trajectory>& in, const char* what) {
    std::vector<StateTrajectory> out;
    out.reserve(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      try {
        out.push_back(fromMsg(in[i]));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(what) + "[" + std::to_string(i) + "]: " + e.what());
      }
    }
    return out;
  };
  const std::vector<StateTrajectory> expert = convert(req.expert, "expert");
  const std::vector<StateTrajectory> non_expert = convert(req.non_expert, "non_expert");
  if (expert.size() < 3)
    throw std::invalid_argument("at least 3 expert trajectories are needed, got " +
                                std::to_string(expert.size()));
  core::SelectionConfig cfg = params_.selection;
  if (req.max_degree > 0)
    cfg.max_degree = static_cast<int>(std::min<uint32_t>(req.max_degree, 1000));
  if (req.num_features > 0)
    cfg.num_features = static_cast<int>(std::min<uint32_t>(req.num_features, 1000000));
  cfg.validate();
  const std::size_t dim = static_cast<std::size_t>(expert.front().cols());
  const std::size_t count = core::candidateCount(static_cast<int>(dim), cfg.max_degree);
  if (count > static_cast<std::size_t>(params_.max_candidates))
    throw std::invalid_argument(
        "max_degree " + std::to_string(cfg.max_degree) + " on " + std::to_string(dim) +
        " dimensions gives " + std::to_string(count) +
        " candidates, more than ~max_candidates = " + std::to_string(params_.max_candidates));
  const std::vector<std::string> names = io::resolveStateNames(
      req.state_names, {}, params_.state_names, dim, params_.config_path);
  ROS_INFO(
      "feature_selector: selecting %d of %zu candidates (degree <= %d) from %zu expert and %zu "
      "non-expert "
      "trajectories of dimension %zu",
      cfg.num_features, count, cfg.max_degree, expert.size(), non_expert.size(), dim);
  const io::SelectionOutput out = io::runSelection(
      expert, non_expert, names, params_.task, cfg,
      [](const std::string& line) { ROS_INFO("feature_selector: %s", line.c_str()); });
  const treward::FeatureSelection msg = toMsg(out.record);
  res.success = true;
  res.model = msg.model;
  res.scores = msg.scores;
  res.expert_feature_expectations = msg.expert_feature_expectations;
  res.candidates_evaluated = msg.candidates_evaluated;
  const double secs = core::secondsSince(t0);
  char buf[200];
  std::snprintf(
      buf, sizeof buf,
      "selected %d of %u candidates from %zu expert + %zu non-expert trajectories in %.2f s",
      out.record.model.numTerms(), msg.candidates_evaluated, expert.size(), non_expert.size(),
      secs);
  res.message = buf;
  selection_pub_.publish(msg);
  ROS_INFO("feature_selector: %s; published on %s\n%s", res.message.c_str(),
           selection_pub_.getTopic().c_str(), io::describeSelection(out.record).c_str());
}

}  // namespace treward::rosio
