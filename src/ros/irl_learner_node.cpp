#include "treward/ros/irl_learner_node.h"
#include "treward/sim/robot.h"

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>

#include <treward/IrlProgress.h>
#include <treward/RewardModel.h>

#include "treward/io/package_paths.h"
#include "treward/io/selection_run.h"
#include "treward/io/task_file.h"
#include "treward/learn/adversarial.h"
#include "treward/learn/learning_job.h"
#include "treward/learn/run_dir.h"
#include "treward/ros/conversions.h"
#include "treward/ros/params.h"
#include "treward/ros/paths.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/task.h"

namespace treward::rosio {
namespace {

// "<node>@<host>:<pid>:<UTC start time>": differs between two learner processes, so a
// reward_server can tell a new learner run from an old model of the same run (RewardModel.run_id).
std::string makeRunId() {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  char when[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(when, sizeof when, "%Y%m%dT%H%M%SZ", &tm);
  return ros::this_node::getName() + "@" + host + ":" + std::to_string(getpid()) + ":" + when;
}

// The pid of this process's parent when it is roslaunch (its command line runs a program named
// roslaunch), else 0: rosrun execs the node from a shell, rostest is not roslaunch.
pid_t parentRoslaunch() {
  const pid_t parent = getppid();
  if (parent <= 1) return 0;
  std::ifstream f("/proc/" + std::to_string(parent) + "/cmdline", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::istringstream words(text);
  int n = 0;
  for (std::string w; std::getline(words, w, '\0') && n < 2; ++n)  // "roslaunch ..." or "python3 roslaunch ..."
    if (w == "roslaunch" || (w.size() > 10 && w.compare(w.size() - 10, 10, "/roslaunch") == 0)) return parent;
  return 0;
}

}  // namespace

IrlLearnerNode::Params IrlLearnerNode::loadParams(ros::NodeHandle& pnh) {
  ParamReader r(pnh, "irl_learner");
  Params p;
  p.task = r.getString("task", sim::kDefaultTask);
  // a name (quick, standard, ...) or a path, by the rule of `treward learn --profile`
  const std::string profile = r.getString("profile", "", /*required=*/true);
  try {
    p.profile = io::findProfile(io::isFileSpec(profile) ? resolveUserPath(profile) : profile);
  } catch (const std::invalid_argument& e) {
    r.fail("profile", e.what());
  }
  // the task file's irl: / sac: sections (default: the package's config/tasks/<task>.yaml);
  // a task file with a robot: section also defines the robot (a robot of your own)
  p.config = r.getPath("config");
  try {
    const sim::ResolvedTask resolved = resolveNodeTask(p.task, p.config);
    p.task = resolved.name;
    p.config = resolved.file;
    p.task_file = resolved.settings;
  } catch (const std::exception& e) {
    r.fail(p.config.empty() ? "task" : "config", std::string("is invalid: ") + e.what());
  }
  p.out = r.getPath("out", "", /*required=*/true);
  p.selection_file = r.getPath("selection_file");
  p.bag = r.getPath("bag");
  p.non_expert_bag = r.getPath("non_expert_bag");  // recorded in the run's demos.yaml
  p.topic = r.getString("topic", "");
  p.mode = r.getChoice("mode", learn::learnerKindNames().name(learn::LearnerKind::Irl), learn::learnerKindNames().names());
  if (learn::learnerKindNames().parse(p.mode) != learn::LearnerKind::Irl && p.bag.empty())
    r.fail("bag", "is required with ~mode " + p.mode + " (the expert's transitions for the discriminator)");
  p.resume = r.getBool("resume", false);
  p.overwrite = r.getBool("overwrite", false);
  if (p.resume && p.overwrite) r.fail("overwrite", "and ~resume are both true: choose one");
  p.keep_alive = r.getBool("keep_alive", false);
  p.end_launch = r.getBool("end_launch", false);
  p.selection_timeout = r.getDouble("selection_timeout", 600.0, 0.0);
  r.warnUnread();
  return p;
}

IrlLearnerNode::IrlLearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : params_(loadParams(pnh)), run_id_(makeRunId()) {
  try {
    cfg_ = learn::RunConfig::fromFile(params_.profile, params_.task, params_.task_file.get());
    const learn::LearnerKind kind = learn::learnerKindNames().parse(params_.mode);
    if (kind != learn::LearnerKind::Irl) cfg_.learner = kind;  // ~mode irl: the profile's
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  owner_.emplace(params_.out, cfg_.iterations, learn::RunOwnerOptions{run_id_, "resume:=true"});
  // The checks that can refuse the run directory come before anything is written into it.
  if (params_.resume) {
    // The settings now; the selection when it arrives (start()). Until then nothing is written.
    const int done = learn::checkResume(params_.out, cfg_, nullptr);
    const std::string stale = learn::staleEvaluationWarning(params_.out, done, cfg_.iterations);
    if (!stale.empty()) ROS_WARN("irl_learner: %s", stale.c_str());
    if (cfg_.learner == learn::LearnerKind::Irl)
      ROS_INFO("irl_learner: resume: %s holds %d of %d iterations; the run continues once its "
               "selection arrives and matches the checkpoint",
               params_.out.c_str(), done, cfg_.iterations);
  } else {
    learn::prepareRunDir(params_.out, params_.overwrite ? learn::RunDirPolicy::Overwrite : learn::RunDirPolicy::Fresh,
                         "resume:=true", "overwrite:=true");
    accepted_ = true;
    record([&] { owner_->running(0, "waiting for the feature selection"); });
  }
  model_pub_ = nh.advertise<treward::RewardModel>("reward_model", 1, /*latch=*/true);
  progress_pub_ = nh.advertise<treward::IrlProgress>("irl_progress", 10, /*latch=*/true);
  abort_srv_ = pnh.advertiseService("abort_run", &IrlLearnerNode::onAbort, this);
  if (cfg_.learner != learn::LearnerKind::Irl) {
    // no selection: the baseline learns from the bag's expert transitions at once
    if (!accepted_) {  // resume: the settings were checked above
      completed_ = learn::checkResume(params_.out, cfg_, nullptr);
      learn::prepareRunDir(params_.out, learn::RunDirPolicy::Resume, "resume:=true", "overwrite:=true");
      accepted_ = true;
      record([&] { owner_->running(completed_, "resuming"); });
    }
    ROS_INFO("irl_learner: mode %s: %s, not a RewardModel (nothing is published on %s; /reward is not served "
             "for this run)",
             params_.mode.c_str(),
             cfg_.learner == learn::LearnerKind::GroundTruth ? "SAC on the task's ground-truth reward"
                                                                       : "a discriminator network",
             model_pub_.getTopic().c_str());
    started_ = true;
    worker_ = std::thread([this] { run(std::nullopt); });
  } else if (!params_.selection_file.empty()) {
    try {
      start(io::loadSelectionYaml(params_.selection_file));
    } catch (const std::exception& e) {
      fail("selection_file " + params_.selection_file + ": " + e.what());
    }
  } else {
    selection_sub_ = nh.subscribe("feature_selection", 1, &IrlLearnerNode::onSelection, this);
    wait_start_ = ros::WallTime::now();
    wait_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &IrlLearnerNode::onWaitTimer, this);
    ROS_INFO("irl_learner: waiting for a FeatureSelection on %s (published by feature_selector when "
             "demo_replayer calls select_features)%s",
             selection_sub_.getTopic().c_str(),
             params_.selection_timeout > 0
                 ? (", for at most " + std::to_string(static_cast<int>(params_.selection_timeout)) + " s").c_str()
                 : "");
  }
}

treward::RewardModel IrlLearnerNode::modelMsg(const core::RewardModel& m) const {
  treward::RewardModel msg = toMsg(m);
  msg.run_id = run_id_;
  return msg;
}

bool IrlLearnerNode::onAbort(treward::AbortRun::Request& req, treward::AbortRun::Response& res) {
  const std::string reason = (req.source.empty() ? std::string("abort_run") : req.source) + ": " +
                             (req.reason.empty() ? std::string("(no reason given)") : req.reason);
  res.accepted = false;
  if (finished_) {
    res.message = "the run is done (" + params_.out + "/reward.yaml); nothing to abort";
  } else if (failed_) {
    res.message = "the run has failed already";
  } else if (!started_) {
    const bool recorded = accepted_;
    // The reporter exits right after this call; ending a moment later lets the launch name it
    // (REQUIRED process [demo_replayer] has died) rather than this node.
    fail(reason, 3.0);
    res.accepted = recorded;
    res.message = recorded ? "the run is marked failed in " + params_.out + "/status.yaml; irl_learner ends"
                           : "the resumed run had not started (its selection had not arrived): " + params_.out +
                                 " is left as it was; irl_learner ends";
  } else {
    {
      std::lock_guard<std::mutex> l(abort_mu_);
      abort_reason_ = reason;
    }
    stop_ = true;  // the iteration in progress ends within milliseconds; runLearning() records it
    res.accepted = true;
    res.message = "stopping the IRL run; " + params_.out + "/status.yaml will say failed";
  }
  ROS_WARN("irl_learner: abort_run from '%s': %s", req.source.c_str(), res.message.c_str());
  return true;
}

void IrlLearnerNode::onWaitTimer(const ros::WallTimerEvent&) {
  if (started_ || failed_) {
    wait_timer_.stop();
    return;
  }
  const double waited = (ros::WallTime::now() - wait_start_).toSec();
  if (params_.selection_timeout > 0 && waited >= params_.selection_timeout) {
    wait_timer_.stop();
    fail("no FeatureSelection on " + selection_sub_.getTopic() + " within ~selection_timeout = " +
         std::to_string(static_cast<int>(params_.selection_timeout)) +
         " s: is feature_selector running, and did demo_replayer call select_features? "
         "(rosnode list; rosservice list | grep select_features)");
    return;
  }
  const int w = static_cast<int>(waited);
  if (w > 0 && w % 30 == 0)
    ROS_INFO("irl_learner: still waiting for a FeatureSelection on %s (%d s)", selection_sub_.getTopic().c_str(), w);
}

void IrlLearnerNode::record(const std::function<void()>& write) {
  try {
    write();
  } catch (const std::exception& e) {
    ROS_WARN("irl_learner: %s", e.what());
  }
}

void IrlLearnerNode::fail(const std::string& what, double shutdown_delay_s, bool recorded) {
  failed_ = true;
  ROS_ERROR("irl_learner: %s", what.c_str());
  if (accepted_ && !recorded)
    record([&] { owner_->failed(completed_, what); });
  else if (!accepted_)
    ROS_ERROR("irl_learner: the run was not started: nothing in %s was changed", params_.out.c_str());
  if (shutdown_delay_s > 0)
    shutdown_timer_ = ros::NodeHandle().createWallTimer(
        ros::WallDuration(shutdown_delay_s), [](const ros::WallTimerEvent&) { ros::requestShutdown(); },
        /*oneshot=*/true);
  else
    ros::requestShutdown();
}

void IrlLearnerNode::endLaunch() {
  const pid_t launcher = params_.end_launch ? parentRoslaunch() : 0;
  if (!launcher) {
    ros::requestShutdown();
    return;
  }
  // roslaunch reports a required node that exits, even with status 0, as "REQUIRED process
  // [...] has died!"; its own Ctrl-C ends every node without that. So the launch is ended as by
  // a Ctrl-C, and this node stops when roslaunch stops it, like the others.
  ROS_INFO("irl_learner: ending the launch (keep_serving:=false)");
  if (kill(launcher, SIGINT) != 0) {
    ros::requestShutdown();
    return;
  }
  shutdown_timer_ = ros::NodeHandle().createWallTimer(
      ros::WallDuration(20.0), [](const ros::WallTimerEvent&) { ros::requestShutdown(); }, /*oneshot=*/true);
}

IrlLearnerNode::~IrlLearnerNode() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
  // Shut down (Ctrl-C, or the launch ended) before the selection arrived: the worker never ran,
  // so the run's status is written here.
  if (accepted_ && !started_ && !failed_) {
    const std::string msg = "stopped before the feature selection arrived (Ctrl-C, or the launch ended); "
                            "nothing was learned";
    ROS_INFO("irl_learner: %s", msg.c_str());
    record([&] { owner_->stopped(0, msg); });
  }
}

void IrlLearnerNode::onSelection(const treward::FeatureSelection::ConstPtr& msg) {
  if (started_) {
    ROS_WARN("irl_learner: ignoring another FeatureSelection: a run is in progress");
    return;
  }
  try {
    start(fromMsg(*msg));
  } catch (const std::exception& e) {
    fail(std::string("rejected the FeatureSelection on ") + selection_sub_.getTopic() + ": " + e.what());
  }
}

void IrlLearnerNode::start(io::SelectionRecord sel) {
  io::validateSelection(sel);
  cfg_ = learn::configForSelection(cfg_, sel);  // mu_a as mu_e
  const learn::IrlInputs probe = learn::irlInputsFromSelection(sel, {});
  if (!accepted_) {
    // resume: the selection must be the checkpoint's before anything in the run directory changes
    completed_ = learn::checkResume(params_.out, cfg_, &probe);
    learn::prepareRunDir(params_.out, learn::RunDirPolicy::Resume, "resume:=true", "overwrite:=true");
    accepted_ = true;
    record([&] { owner_->running(completed_, "resuming"); });
  }
  started_ = true;
  worker_ = std::thread([this, s = std::move(sel)]() mutable { run(std::move(s)); });
}

void IrlLearnerNode::run(std::optional<io::SelectionRecord> sel) {
  const bool irl = sel.has_value();
  bool learning = false;
  try {
    std::vector<StateTrajectory> expert;
    if (!params_.bag.empty()) {
      DemoSource src;
      src.bag = params_.bag;
      src.task = params_.task;
      src.topic = params_.topic;
      if (irl) {
        // IRL uses the expert states for the progress metric, expert-state resets and induction:
        // without resets and induction a bag problem is a warning (IrlLearner rejects those
        // without states).
        try {
          expert = loadExpertTrajectories(src);
        } catch (const std::exception& e) {
          ROS_WARN("irl_learner: no Wasserstein metric and no expert-state resets (cannot read expert states: %s)",
                   e.what());
        }
      } else {
        expert = loadExpertTrajectories(src);  // the baselines' data: a bag problem is an error
        ROS_INFO("irl_learner: %s: %zu expert trajectories (mode %s)", src.bag.c_str(), expert.size(),
                 params_.mode.c_str());
      }
    }
    learn::LearningCallbacks cb;
    cb.stop_flag = &stop_;  // Ctrl-C: the iteration in progress ends within milliseconds
    cb.should_stop = [this] { return stop_ || !ros::ok(); };
    cb.abort_reason = [this] {  // ~abort_run while IRL runs: failed with its reason, not stopped
      std::lock_guard<std::mutex> l(abort_mu_);
      return abort_reason_;
    };
    cb.log = [](const std::string& line) { ROS_INFO("irl_learner: %s", line.c_str()); };
    cb.started = [this](const learn::Learner& l, int done) {
      if (params_.resume)
        ROS_INFO("irl_learner: resume: %d of %d iterations already done in %s", done, cfg_.iterations,
                 params_.out.c_str());
      if (const core::RewardModel* m = l.rewardModel()) model_pub_.publish(modelMsg(*m));  // initial or resumed
      completed_ = done;
      learn::writeRunDemos(params_.out, params_.bag, params_.non_expert_bag);  // for evaluate --run
    };
    cb.iteration = [this](const learn::IterationRecord& r, const learn::Learner& l) {
      // a transparent reward is published; a baseline's progress names its network instead
      if (const core::RewardModel* m = l.rewardModel()) model_pub_.publish(modelMsg(*m));
      publishProgress(r, l.rewardDescription());
      std::istringstream lines(l.report(r));
      for (std::string line; std::getline(lines, line);) ROS_INFO("irl_learner: %s", line.c_str());
    };
    // From here the run's status is runLearning()'s (learn::RunOwner): running, done, stopped,
    // failed; a failure it throws is recorded already.
    learning = true;
    const learn::LearningOutcome res =
        learn::runLearning(cfg_, irl ? &*sel : nullptr, expert, params_.out, params_.resume, cb, owner_->options());
    completed_ = res.completed;
    if (res.finished) {
      finished_ = true;
      if (irl) {
        model_pub_.publish(modelMsg(res.model));  // what the run leaves (the kept iteration's, irl.keep)
        ROS_INFO("irl_learner: done: %s: R = %s", res.result.c_str(), res.model.expression(3).c_str());
      }
      else
        ROS_INFO("irl_learner: done: %s (mode %s; no RewardModel: /reward is not served)", res.result.c_str(),
                 params_.mode.c_str());
      if (irl && params_.keep_alive)
        ROS_INFO("irl_learner: keeping the final reward on %s (reward_server serves /reward); "
                 "Ctrl-C ends the launch", model_pub_.getTopic().c_str());
      // the last line of the run: does the learner do what the demos do (no ground truth in it)
      if (res.verdict.measured) ROS_INFO("irl_learner: verdict: the learner %s", res.verdict.summary().c_str());
      if (!params_.keep_alive) endLaunch();
    } else if (res.state == "failed") {  // ~abort_run
      fail(res.message, 0.0, /*recorded=*/true);
    } else {
      ROS_INFO("irl_learner: %s", res.message.c_str());
    }
  } catch (const std::exception& e) {
    fail(std::string(irl ? "IRL" : params_.mode) + " failed: " + e.what(), 0.0, /*recorded=*/learning);
  }
}

void IrlLearnerNode::publishProgress(const learn::IterationRecord& r, const std::string& expression) {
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
  p.expression = expression;
  p.verdict = r.verdict.word();
  p.verdict_summary = r.verdict.summary();
  p.largest_gap = r.verdict.measured ? r.verdict.largest_gap : std::nan("");
  p.largest_gap_state = r.verdict.largest_gap_name;
  p.length_ratio = r.verdict.measured ? r.verdict.length_ratio : std::nan("");
  p.progress_ratio = r.verdict.measured && r.verdict.travels ? r.verdict.progress_ratio : std::nan("");
  progress_pub_.publish(p);
  completed_ = r.iteration;
}

}  // namespace treward::rosio
