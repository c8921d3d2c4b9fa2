// treward paths: where this treward finds its shared files (config/, models/, data/): the
// package directories in search order and the files a task resolves to. Answers "which
// config does this binary read?" for a devel space, an install or an override.
#include <cstdio>
#include <cstdlib>

#include "cli.h"
#include "treward/io/package_paths.h"
#include "treward/io/task_file.h"
#include "treward/sim/model.h"
#include "treward/sim/task.h"

namespace treward::cli {
namespace {

std::string orNone(const std::string& s) { return s.empty() ? "(none)" : s; }

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"task", "also resolve this task's config, model and expert policy (e.g. hopper)"}};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward paths [--task T]\n"
          "Prints the package directories searched for config/, models/ and data/, in order\n"
          "(TREWARD_PACKAGE_DIR, the ROS package path, the install beside the libraries, the\n"
          "source tree, the configured install prefix), the model directories (TREWARD_MODEL_DIR\n"
          "first), the profiles, and with --task the files the task resolves to.\n");
      for (const auto& kv : spec) std::printf("  --%-15s %s\n", kv.first.c_str(), kv.second.c_str());
      return 0;
    }
  Args a(argc, argv, 0, spec);
  std::printf("package directories:\n");
  for (const auto& d : io::packageDirs()) std::printf("  %s\n", d.c_str());
  std::printf("model directories:\n");
  for (const auto& d : sim::modelSearchPath()) std::printf("  %s\n", d.c_str());
  for (const char* p : {"quick", "standard", "paper"})
    std::printf("profile %s: %s\n", p,
                orNone(io::findPackageFile(std::string("config/profiles/") + p + ".yaml")).c_str());
  if (a.has("task")) {
    const sim::ResolvedTask resolved = sim::resolveTask(a.required("task"), "");
    const std::string& task = resolved.name;
    std::printf("task config: %s\n", orNone(resolved.file).c_str());
    std::printf("model: %s\n", resolved.robot->model_path.c_str());
    std::printf("expert policy: %s\n",
                orNone(io::findPackageFile("data/policies/" + task + "_expert.bin")).c_str());
  }
  return 0;
}

const Register reg({"paths", "where config, models and data are found (install, source, overrides)", run});

}  // namespace
}  // namespace treward::cli
