// treward learn: the main job offline (no roscore): expert bag -> feature selection -> max-ent
// IRL over SAC -> run directory. Same code path as learn.launch (selection pipeline + IrlLearner).
#include <csignal>
#include <cstdio>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cli.h"
#include "treward/core/selection.h"
#include "treward/core/strings.h"
#include "treward/io/files.h"
#include "treward/io/selection_run.h"
#include "treward/io/task_file.h"
#include "treward/learn/adversarial.h"
#include "treward/learn/irl.h"
#include "treward/learn/learning_job.h"
#include "treward/learn/run_dir.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/robot.h"
#include "treward/sim/task.h"

namespace treward::cli {
namespace {

using io::fileExists;

// The bag's expert trajectories for a learner without a selection (--mode gail | airl |
// ground_truth): the discriminator's data, the W1 metric and the expert-state resets.
std::vector<StateTrajectory> baselineExpert(const Args& a, const sim::ResolvedTask& task, const std::string& kind) {
  if (a.has("selection")) throw std::invalid_argument("--selection does not apply to --mode " + kind + " (no selection)");
  rosio::DemoSource src;
  src.bag = a.str("bag", "");
  src.task = task.name;
  src.robot = task.robot;
  readDemoOptionFlags(a, src);
  src.non_expert_topic = "none";
  if (src.bag.empty()) throw std::invalid_argument("--mode " + kind + " needs --bag (the expert's transitions)");
  const rosio::Demos demos = rosio::loadDemos(src);
  std::printf("[learn] %s: %zu expert trajectories from %s (mode %s)\n", src.bag.c_str(),
              demos.expert.trajectories.size(), demos.expert.topic.c_str(), kind.c_str());
  return demos.expert.trajectories;
}

int run(int argc, char** argv) {
  std::map<std::string, std::string> spec = {
      {"bag", "expert demonstration bag (with --selection: only for the Wasserstein metric)"},
      {"task", "half_cheetah | hopper | walker2d | ant, or a task file (default half_cheetah)"},
      {"profile", "quick | standard | long | paper, or a path to a profile YAML (default " + std::string(kDefaultProfile) + ")"},
      {"out", "run directory"},
      {"config", "task file (default config/tasks/<task>.yaml); one with robot: defines the robot"},
      {"selection", "use this selection YAML instead of selecting from the bag"},
      {"iterations", "override irl.iterations"},
      {"learner", "irl (default: the transparent reward) | gail | airl (the adversarial baselines: no selection, "
                  "a discriminator network instead of a RewardModel) | ground_truth (the reference: the same SAC "
                  "and budget on the task's own reward)"},
      {"mode", core::join(core::selectionModeNames().names(), " | ") +
                   " (the selection mode; default: the config's); the older --mode gail | airl | ground_truth "
                   "still works and means --learner"}};
  std::vector<std::string> flags = {"resume", "overwrite"};
  addDemoOptionFlags(spec, flags);
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf("usage: treward learn --bag B.bag --task T --profile quick --out DIR [--resume | --overwrite]\n");
      for (const auto& kv : spec)
        if (!isDemoOptionFlag(kv.first)) std::printf("  --%-18s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf("  --%-18s %s\n", "resume", "continue the run in --out after a stop, or extend a finished run");
      std::printf("  %-20s %s\n", "", "(a profile with more irl.iterations and a larger sac.buffer_capacity)");
      std::printf("  --%-18s %s\n", "overwrite", "replace a previous run's outputs in --out (without --resume or");
      std::printf("  %-20s %s\n", "", "--overwrite, a directory holding a previous run is refused)");
      printDemoOptionFlags();
      return 0;
    }
  Args a(argc, argv, 0, spec, flags);
  // --config with a robot: section is the task (a robot of your own, docs/robots.md).
  const sim::ResolvedTask resolved = sim::resolveTask(a.str("task", sim::kDefaultTask), a.str("config", ""));
  const std::string& task = resolved.name;
  const std::string out = a.required("out");
  learn::RunConfig cfg =
      learn::RunConfig::fromFile(io::findProfile(a.str("profile", kDefaultProfile)), task, resolved.settings.get());
  if (a.has("iterations")) cfg.iterations = static_cast<int>(a.integer("iterations", cfg.iterations, 1, 1000000));
  const bool resume = a.flag("resume");
  if (resume && a.flag("overwrite")) throw std::invalid_argument("--resume and --overwrite exclude each other");
  // the learner kind: --learner, or a learner kind given as --mode (the older spelling)
  const std::string mode = a.str("mode", "");
  const auto& kinds = learn::learnerKindNames();
  if (a.has("learner")) {
    cfg.learner = kinds.parse(a.str("learner", ""));
    if (a.has("mode") && kinds.has(mode) && kinds.parse(mode) != cfg.learner)
      throw std::invalid_argument("--learner " + a.str("learner", "") + " and --mode " + mode + " disagree");
  } else if (kinds.has(mode) && kinds.parse(mode) != learn::LearnerKind::Irl) {
    cfg.learner = kinds.parse(mode);
    std::printf("[learn] warning: --mode %s is deprecated (it goes in the next release): read as --learner %s; "
                "--mode is the selection mode (proposed, linear, random, manual)\n",
                mode.c_str(), kinds.name(cfg.learner).c_str());
  }
  const bool learner_mode = kinds.has(mode);  // --mode named a learner, not a selection mode
  learn::prepareRunDir(out,
                       resume                ? learn::RunDirPolicy::Resume
                       : a.flag("overwrite") ? learn::RunDirPolicy::Overwrite
                                             : learn::RunDirPolicy::Fresh,
                       "--resume", "--overwrite");
  const bool irl = cfg.learner == learn::LearnerKind::Irl;
  if (resume) {  // the settings now, the selection below
    const std::string stale = learn::staleEvaluationWarning(out, learn::checkResume(out, cfg, nullptr), cfg.iterations);
    if (!stale.empty()) std::printf("[learn] warning: %s\n", stale.c_str());
  }

  io::SelectionRecord sel;
  std::vector<StateTrajectory> expert;  // progress metric, resets, induction, discriminator (needs --bag)
  if (!irl) {
    if (a.has("mode") && !learner_mode)
      std::printf("[learn] --mode %s is ignored: the %s learner has no selection\n", mode.c_str(),
                  kinds.name(cfg.learner).c_str());
    expert = baselineExpert(a, resolved, kinds.name(cfg.learner));
  } else {
    const std::string sel_file = out + "/selection.yaml";
    rosio::DemoSource src;
    src.bag = a.str("bag", "");
    src.task = task;
    src.robot = resolved.robot;
    readDemoOptionFlags(a, src);
    const bool select_now = !a.has("selection") && !(resume && fileExists(sel_file));
    if (!select_now && a.has("mode") && !learner_mode)
      std::printf("[learn] --mode is ignored: the selection comes from %s\n",
                  a.has("selection") ? a.required("selection").c_str() : sel_file.c_str());
    if (!select_now && !src.bag.empty()) expert = rosio::loadExpertTrajectories(src);
    if (a.has("selection")) {
      sel = io::loadSelectionYaml(a.required("selection"));
    } else if (!select_now) {
      sel = io::loadSelectionYaml(sel_file);
      std::printf("[learn] resume: using %s\n", sel_file.c_str());
    } else {
      if (src.bag.empty()) throw std::invalid_argument("missing required option --bag (or give --selection)");
      const std::shared_ptr<const io::TaskFile>& ts = resolved.settings;
      const rosio::Demos demos = rosio::loadDemos(src);
      if (!demos.warning.empty()) std::printf("[learn] warning: %s\n", demos.warning.c_str());
      expert = demos.expert.trajectories;
      const auto names = io::resolveStateNames({}, demos.expert.state_names, ts->state_names,
                                                     demos.expert.dim(), ts->path);
      std::printf("[learn] %s: %zu expert trajectories from %s, %zu non-expert\n", src.bag.c_str(),
                  demos.expert.trajectories.size(), demos.expert.topic.c_str(),
                  demos.non_expert.trajectories.size());
      std::fflush(stdout);
      core::SelectionConfig scfg = ts->selection;
      if (a.has("mode") && !learner_mode) scfg.mode = core::parseSelectionMode(mode);
      const io::SelectionOutput res = io::runSelection(
          demos.expert.trajectories, demos.non_expert.trajectories, names, task, scfg,
          [](const std::string& line) {
            std::printf("[select] %s\n", line.c_str());
            std::fflush(stdout);
          });
      sel = res.record;
      std::printf("[select] %s\n", io::describeSelection(sel).c_str());
    }
  }
  if (irl && expert.empty()) std::printf("[learn] no --bag: no Wasserstein metric per iteration\n");
  // How to continue a stopped run: this command with --resume (and without --overwrite).
  std::vector<std::string> words = {"treward", "learn"};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) != "--overwrite") words.push_back(argv[i]);
  if (!resume) words.push_back("--resume");
  learn::RunOwnerOptions owner;
  owner.resume = shellCommand(words);
  // From here on Ctrl-C, kill (SIGTERM), Slurm's scancel and a closed terminal (SIGHUP) stop
  // the run: the iteration in progress ends within milliseconds and runLearning() records it
  // stopped, with the command above (a second signal ends the process at once).
  const StopSignals stop;
  learn::LearningCallbacks cb;
  cb.stop_flag = stop.flag();
  cb.should_stop = [&stop] { return stop.raised(); };
  cb.log = [](const std::string& line) {
    std::printf("[learn] %s\n", line.c_str());
    std::fflush(stdout);
  };
  cb.started = [&](const learn::Learner&, int done) {
    if (resume) std::printf("[learn] resume: %d of %d iterations already done\n", done, cfg.iterations);
    learn::writeRunDemos(out, a.str("bag", ""), a.str("non-expert-bag", ""));  // for evaluate --run
  };
  cb.iteration = [&](const learn::IterationRecord& r, const learn::Learner& l) {
    std::istringstream lines(l.report(r));
    for (std::string line; std::getline(lines, line);) std::printf("[learn] %s\n", line.c_str());
    std::fflush(stdout);
  };
  // runLearning() owns status.yaml: running, done, failed (a failure is thrown on) or stopped.
  const learn::LearningOutcome res = learn::runLearning(cfg, irl ? &sel : nullptr, expert, out, resume, cb, owner);
  if (!res.finished) {
    const int sig = stop.signal() ? stop.signal() : SIGINT;
    std::printf("[learn] %s: %s\n", StopSignals::name(sig).c_str(), res.message.c_str());
    std::fflush(stdout);
    return StopSignals::exitStatus(sig);
  }
  std::printf("[learn] done: %s\n", res.result.c_str());
  if (res.verdict.measured) std::printf("[learn] verdict: the learner %s\n", res.verdict.summary().c_str());
  return 0;
}

const Register reg({"learn", "expert bag -> selection -> max-ent IRL over SAC (offline learn.launch)", run});

}  // namespace
}  // namespace treward::cli
