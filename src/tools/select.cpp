// treward select: feature selection from a bag, offline (no roscore). Same pipeline as the
// demo_replayer -> feature_selector nodes (treward/ros/selection_pipeline.h).
#include <cstdio>
#include <sstream>

#include "cli.h"
#include "treward/core/io.h"
#include "treward/core/selection_run.h"
#include "treward/core/task_file.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/robot.h"

namespace treward::cli {
namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::string t = s;
  for (char& c : t)
    if (c == ',') c = ' ';
  std::istringstream is(t);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"bag", "demonstration bag (required)"},
      {"topic", "expert state topic (default /<task>/state or the bag's only treward/State topic)"},
      {"non-expert-bag", "robot bags: a second bag of the robot's /joint_states and /tf with non-expert states"},
      {"non-expert-topic",
       "non-expert topic (default /<task>/non_expert_state if present; 'none' = no)"},
      {"task", "task name, e.g. half_cheetah (finds config/tasks/<task>.yaml)"},
      {"config",
       "task config YAML with selection: and state_names: (default config/tasks/<task>.yaml)"},
      {"k", "number of features (default: the config's num_features)"},
      {"mode",
       "proposed (F-test ranking) | linear | random | manual (baselines; default: the config's "
       "mode)"},
      {"manual", "manual mode: monomials, comma-separated, e.g. rootx_vel,rooty^2 (default: the "
                 "config's manual list)"},
      {"max-degree", "maximum monomial degree (default: the config's max_degree)"},
      {"seed", "seed (default: the config's seed)"},
      {"threads", "worker threads, 0 = all cores (default: the config's threads)"},
      {"out", "selection YAML to write (required)"},
      {"dump-scores", "CSV of every candidate: expr,F,p_value,selected"},
      {"dump-labels", "CSV of the ranked trajectories: trajectory,expert,log_p"},
      {"dump-features", "CSV of the matrix X (header = candidate exprs)"},
      {"type", "auto | state | float64_multi_array | joint_state | odometry (default auto)"},
      {"joints", "JointState joints in order, comma-separated (default: the first message's)"},
      {"odom-fields", "Odometry fields, comma-separated, e.g. position.z,orientation,linear.x"},
      {"state-names", "state names, comma-separated (default: message names, then the config's)"},
      {"episode-topic", "topic whose messages each start a new trajectory"},
      {"time-gap", "split on gaps longer than this (s, default 0.5; <= 0 disables)"},
      {"stamp-source", "auto | header | receipt (default auto)"},
      {"max-trajectories", "use the first N trajectories of each topic (default 0 = all)"}};
  const std::vector<std::string> flags = {"no-velocities", "quiet"};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward select --bag B --out selection.yaml [--task T] [--topic T] [options]\n");
      for (const auto& kv : spec)
        std::printf("  --%-18s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf("  --%-18s %s\n  --%-18s %s\n", "no-velocities", "JointState: positions only",
                  "quiet", "no progress lines");
      return 0;
    }
  Args a(argc, argv, 0, spec, flags);
  const std::string out = a.required("out");
  pipeline::DemoSource src;
  src.bag = a.required("bag");
  src.task = sim::resolveTask(a.str("task", ""), a.str("config", ""));
  src.topic = a.str("topic", "");
  src.non_expert_topic = a.str("non-expert-topic", "");
  src.non_expert_bag = a.str("non-expert-bag", "");
  src.read.type = bagio::parseInputType(a.str("type", "auto"));
  src.read.stamp_source = bagio::parseStampSource(a.str("stamp-source", "auto"));
  src.read.joints = splitList(a.str("joints", ""));
  src.read.joint_velocities = !a.flag("no-velocities");
  src.read.odom_fields = splitList(a.str("odom-fields", ""));
  src.read.episode_topic = a.str("episode-topic", "");
  src.read.time_gap = a.number("time-gap", 0.5);
  const long max_traj = a.integer("max-trajectories", 0, 0, std::numeric_limits<int>::max());
  if (max_traj < 0) throw std::invalid_argument("--max-trajectories must be >= 0");
  src.read.max_trajectories = static_cast<std::size_t>(max_traj);
  const bool quiet = a.flag("quiet");

  const core::TaskFile& task = *core::loadTaskFile(src.task, a.str("config", ""));
  core::SelectionConfig cfg = task.selection;
  if (a.has("k")) {
    const long k = a.integer("k", 0, 1, 1000000);
    if (k < 1) throw std::invalid_argument("--k must be >= 1");
    cfg.num_features = static_cast<int>(k);
  }
  if (a.has("mode")) cfg.mode = core::parseSelectionMode(a.str("mode", ""));
  if (a.has("manual")) {  // split on commas only: an expression may contain spaces
    cfg.manual.clear();
    std::istringstream is(a.str("manual", ""));
    for (std::string e; std::getline(is, e, ',');)
      if (e.find_first_not_of(' ') != std::string::npos) cfg.manual.push_back(e);
  }
  if (a.has("max-degree")) cfg.max_degree = static_cast<int>(a.integer("max-degree", 3, 1, 100));
  if (a.has("seed")) {
    const long s = a.integer("seed", 0, 0, std::numeric_limits<long>::max());
    if (s < 0) throw std::invalid_argument("--seed must be >= 0");
    cfg.seed = static_cast<uint64_t>(s);
  }
  if (a.has("threads")) cfg.threads = static_cast<int>(a.integer("threads", 0, 0, 1024));
  cfg.validate();
  if (!quiet)
    std::printf("[select] config %s\n",
                task.path.empty() ? "(built-in defaults)" : task.path.c_str());

  const pipeline::Demos demos = pipeline::loadDemos(src);
  if (!demos.warning.empty()) std::printf("[select] warning: %s\n", demos.warning.c_str());
  const auto& e = demos.expert;
  const std::vector<std::string> names =
      core::resolveStateNames(splitList(a.str("state-names", "")), e.state_names,
                                  task.state_names, e.dim(), task.path);
  if (!quiet) {
    std::printf("[select] %s: %zu expert trajectories (%zu states, dim %zu) from %s (%s)\n",
                src.bag.c_str(), e.trajectories.size(), e.messages_read, e.dim(), e.topic.c_str(),
                e.datatype.c_str());
    if (!demos.non_expert.trajectories.empty())
      std::printf("[select] %zu non-expert trajectories from %s\n",
                  demos.non_expert.trajectories.size(), demos.non_expert.topic.c_str());
    std::fflush(stdout);
  }
  const core::SelectionOutput res =
      core::runSelection(e.trajectories, demos.non_expert.trajectories, names, src.task, cfg,
                             [&](const std::string& line) {
                               if (quiet) return;
                               std::printf("[select] %s\n", line.c_str());
                               std::fflush(stdout);
                             });
  // Everything is computed before anything is written.
  std::vector<std::pair<std::string, std::string>> files;
  if (a.has("dump-scores"))
    files.emplace_back(a.required("dump-scores"), core::scoresCsv(res.result));
  if (a.has("dump-labels"))
    files.emplace_back(a.required("dump-labels"), core::labelsCsv(res.result));
  if (a.has("dump-features"))
    files.emplace_back(a.required("dump-features"), core::featuresCsv(res.result));
  for (const auto& f : files) core::writeFileAtomic(f.first, f.second);
  core::saveSelectionYaml(res.record, out);
  std::printf("[select] %s\n[select] wrote %s", core::describeSelection(res.record).c_str(),
              out.c_str());
  for (const auto& f : files) std::printf(", %s", f.first.c_str());
  std::printf("\n");
  return 0;
}

const Register reg({"select", "feature selection from a demonstration bag (KDE labels + F-test)",
                    run});

}  // namespace
}  // namespace treward::cli
