// treward box: the clip box of the bounded normalizer (selection.normalizer: box) from
// random-action rollouts of a simulated task, as the authors' code fits theirs, printed as the
// `box:` mapping for a task config.
#include <cstdio>
#include <sstream>

#include "cli.h"
#include "treward/core/normalizer.h"
#include "treward/learn/rollout.h"
#include "treward/sim/task.h"

namespace treward::cli {
namespace {

std::string list(const Eigen::VectorXd& v) {
  std::ostringstream os;
  os.precision(6);
  os << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"task", "simulated task: hopper | walker2d | half_cheetah | ant (required)"},
      {"episodes", "random-action episodes (default 20)"},
      {"margin", "half width of the box = margin x half the range seen (default 1.5)"},
      {"seed", "seed (default 0)"},
      {"no-termination", ""}};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward box --task T [--episodes 20] [--margin 1.5] [--seed 0] [--no-termination]\n"
          "Prints the `box:` mapping of the task config's selection: section (normalizer: box):\n"
          "each state dimension's range under uniformly random actions, widened by the margin\n"
          "about its centre. Episodes end at the task's health rule unless --no-termination.\n");
      for (const auto& kv : spec) std::printf("  --%-15s %s\n", kv.first.c_str(), kv.second.c_str());
      return 0;
    }
  Args a(argc, argv, 0, spec, {"no-termination"});
  const std::string task = a.required("task");
  const long episodes = a.integer("episodes", 20, 1, 1000000);
  const double margin = a.number("margin", 1.5, 0.0);
  const RowMatrixXd states =
      learn::randomActionStates(task, static_cast<int>(episodes), a.seed("seed", 0),
                                !a.flag("no-termination"));
  const core::Normalizer box = core::Normalizer::fitBox(states, margin);
  std::vector<std::string> names = sim::Task::make(task)->stateNames();
  std::printf("# treward box --task %s --episodes %ld --margin %g: %ld random-action states\n", task.c_str(),
              episodes, margin, static_cast<long>(states.rows()));
  std::printf("# dimension: low .. high\n");
  for (Eigen::Index j = 0; j < states.cols(); ++j)
    std::printf("#   %-12s %9.4f .. %9.4f\n", j < static_cast<Eigen::Index>(names.size()) ? names[j].c_str() : "",
                box.low()[j], box.high()[j]);
  std::printf("box:\n  low: %s\n  high: %s\n", list(box.low()).c_str(), list(box.high()).c_str());
  return 0;
}

const Register reg({"box", "clip box of the bounded normalizer from random-action rollouts", run});

}  // namespace
}  // namespace treward::cli
