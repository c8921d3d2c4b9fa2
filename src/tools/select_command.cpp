// treward select: feature selection from a bag, offline (no roscore). Same pipeline as the
// demo_replayer -> feature_selector nodes (treward/ros/selection_pipeline.h).
#include <cstdio>
#include <sstream>

#include "cli.h"
#include "treward/io/files.h"
#include "treward/io/selection_run.h"
#include "treward/io/task_file.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/robot.h"

namespace treward::cli {
namespace {


int run(int argc, char** argv) {
  std::map<std::string, std::string> spec = {
      {"bag", "demonstration bag (required)"},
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
      {"state-names", "state names, comma-separated (default: message names, then the config's)"},
  };
  std::vector<std::string> flags = {"quiet"};
  addDemoOptionFlags(spec, flags);
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward select --bag B --out selection.yaml [--task T] [--topic T] [options]\n");
      for (const auto& kv : spec)
        if (!isDemoOptionFlag(kv.first)) std::printf("  --%-18s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf("  --%-18s %s\n", "quiet", "no progress lines");
      printDemoOptionFlags();
      return 0;
    }
  Args a(argc, argv, 0, spec, flags);
  const std::string out = a.required("out");
  rosio::DemoSource src;
  src.bag = a.required("bag");
  const sim::ResolvedTask resolved = sim::resolveTask(a.str("task", ""), a.str("config", ""), sim::RobotNeed::IfAny);
  src.task = resolved.name;
  src.robot = resolved.robot;
  readDemoOptionFlags(a, src);
  const bool quiet = a.flag("quiet");

  const io::TaskFile& task = *resolved.settings;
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

  const rosio::Demos demos = rosio::loadDemos(src);
  if (!demos.warning.empty()) std::printf("[select] warning: %s\n", demos.warning.c_str());
  const auto& e = demos.expert;
  const std::vector<std::string> names =
      io::resolveStateNames(splitList(a.str("state-names", "")), e.state_names,
                                  task.state_names, e.dim(), task.path);
  if (!quiet) {
    std::printf("[select] %s: %zu expert trajectories (%zu states, dim %zu) from %s (%s)\n",
                src.bag.c_str(), e.trajectories.size(), e.states(), e.dim(), e.topic.c_str(),
                e.datatype.c_str());
    if (!demos.non_expert.trajectories.empty())
      std::printf("[select] %zu non-expert trajectories from %s\n",
                  demos.non_expert.trajectories.size(), demos.non_expert.topic.c_str());
    std::fflush(stdout);
  }
  const io::SelectionOutput res =
      io::runSelection(e.trajectories, demos.non_expert.trajectories, names, src.task, cfg,
                             [&](const std::string& line) {
                               if (quiet) return;
                               std::printf("[select] %s\n", line.c_str());
                               std::fflush(stdout);
                             });
  // Everything is computed before anything is written.
  std::vector<std::pair<std::string, std::string>> files;
  if (a.has("dump-scores"))
    files.emplace_back(a.required("dump-scores"), io::scoresCsv(res.result));
  if (a.has("dump-labels"))
    files.emplace_back(a.required("dump-labels"), io::labelsCsv(res.result));
  if (a.has("dump-features"))
    files.emplace_back(a.required("dump-features"), io::featuresCsv(res.result));
  for (const auto& f : files) io::writeFileAtomic(f.first, f.second);
  io::saveSelectionYaml(res.record, out);
  std::printf("[select] %s\n[select] wrote %s", io::describeSelection(res.record).c_str(),
              out.c_str());
  for (const auto& f : files) std::printf(", %s", f.first.c_str());
  std::printf("\n");
  return 0;
}

const Register reg({"select", "feature selection from a demonstration bag (KDE labels + F-test)",
                    run});

}  // namespace
}  // namespace treward::cli
