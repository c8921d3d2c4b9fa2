// treward settings: the settings a run would use, resolved from the defaults, a profile
// (with its base chain), the task file and the profile's tasks.<task> block, without running
// anything. The same text as the run's settings.yaml.
#include <cstdio>

#include <yaml-cpp/yaml.h>

#include "cli.h"
#include "treward/core/selection.h"
#include "treward/learn/adversarial_config.h"
#include "treward/learn/irl.h"
#include "treward/sim/robot.h"
#include "treward/sim/task.h"

namespace treward::cli {
namespace {

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"task", "half_cheetah | hopper | walker2d | ant (default half_cheetah)"},
      {"profile", "quick | standard | long | paper, or a path to a profile YAML (default " + std::string(kDefaultProfile) + ")"},
      {"config", "task file (default config/tasks/<task>.yaml)"},
      {"profile-folder", "with --merged-profile: a relative --profile path and, first, a profile name are looked up "
                         "in this folder (a sweep spec's; io::findProfile)"},
      {"merged-profile", "print the profile with its base: chain merged in instead (YAML; what a sweep sends)"},
      {"learners", "print the learners without a selection instead, one a line (what `treward learn --learner` "
                   "takes besides irl)"},
      {"modes", "print the modes `treward learn --mode` accepts instead, one a line: the selection modes, then "
                "the learners without a selection (what a sweep's modes: may list)"}};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward settings [--task T] [--profile P] [--config TASK.yaml] [--merged-profile | --modes | --learners]\n"
          "Prints every IRL setting a run of `treward learn` / learn.launch would use, as YAML (the\n"
          "run's settings.yaml): the defaults, then the profile and the profiles it extends, then\n"
          "the task file, then the profile's tasks.<task> block. irl.expectation is the\n"
          "selection's at run time (sum unless the task file says otherwise).\n");
      for (const auto& kv : spec) std::printf("  --%-10s %s\n", kv.first.c_str(), kv.second.c_str());
      return 0;
    }
  Args a(argc, argv, 0, spec, {"merged-profile", "modes", "learners"});
  if (a.flag("learners")) {
    for (const std::string& k : learn::learnerKindNames().names())
      if (learn::learnerKindNames().parse(k) != learn::LearnerKind::Irl) std::printf("%s\n", k.c_str());
    return 0;
  }
  if (a.flag("modes")) {
    for (const std::string& m : core::selectionModeNames().names()) std::printf("%s\n", m.c_str());
    for (const std::string& k : learn::learnerKindNames().names())
      if (learn::learnerKindNames().parse(k) != learn::LearnerKind::Irl) std::printf("%s\n", k.c_str());
    return 0;
  }
  if (a.flag("merged-profile")) {
    const std::string profile = io::findProfile(a.str("profile", kDefaultProfile), a.str("profile-folder", ""));
    YAML::Emitter y;
    y << learn::RunConfig::mergedProfile(profile);
    std::printf("# treward settings --merged-profile --profile %s\n%s\n", profile.c_str(), y.c_str());
    return 0;
  }
  // an unknown task or a bad robot: section is refused, naming it
  const sim::ResolvedTask resolved = sim::resolveTask(a.str("task", sim::kDefaultTask), a.str("config", ""));
  const std::string& task = resolved.name;
  const std::string profile = io::findProfile(a.str("profile", kDefaultProfile));
  const learn::RunConfig cfg = learn::RunConfig::fromFile(profile, task, resolved.settings.get());
  std::printf("# treward settings --task %s --profile %s\n", task.c_str(), profile.c_str());
  for (const auto& [key, value] : cfg.settings()) std::printf("%s: \"%s\"\n", key.c_str(), value.c_str());
  return 0;
}

const Register reg({"settings", "the settings a run would use (profile + task file), as settings.yaml", run});

}  // namespace
}  // namespace treward::cli
