// treward: offline tools (no roscore needed). `treward help` lists the sub-commands.
#include <cstdio>
#include <cstring>
#include <exception>

#include <stdexcept>
#include <string>
#include <vector>

#include "cli.h"
#include "treward/io/files.h"
#include "treward/learn/run_dir.h"
#include "treward/ros/paths.h"
#include "treward/sim/robot.h"

namespace {

// `--robot-description FILE` (any command): the URDF a task file's `robot.model:
// param:<name>` stands for, offline. Without it, a run directory (`--run DIR`, or `--out DIR`
// with `--resume`) that keeps robot_description.urdf gives it. Removed from the arguments.
std::vector<char*> takeRobotDescription(int argc, char** argv) {
  std::vector<char*> rest;
  std::string file, run, out;
  bool resume = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--robot-description") {
      if (i + 1 >= argc) throw std::invalid_argument("--robot-description needs a URDF file");
      file = argv[++i];
      if (!treward::io::isRegularFile(file))
        throw std::invalid_argument("--robot-description " + file + ": no such file");
      continue;
    }
    if (a == "--run" && i + 1 < argc) run = argv[i + 1];
    if (a == "--out" && i + 1 < argc) out = argv[i + 1];
    if (a == "--resume") resume = true;
    rest.push_back(argv[i]);
  }
  const std::string dir = !run.empty() ? run : resume ? out : std::string();  // evaluate's --out is a file
  const std::string kept = dir + "/" + treward::learn::run_files::kRobotDescription;
  if (file.empty() && !dir.empty() && treward::io::isRegularFile(kept)) file = kept;
  if (!file.empty()) treward::sim::setRobotDescription("*", treward::io::absolutePath(file));
  rest.push_back(nullptr);  // argv[argc] is NULL, as for main()
  return rest;
}

}  // namespace

int main(int argc, char** argv) {
  treward::rosio::usePackagePath();
  auto& cmds = treward::cli::commands();
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help")) {
    std::printf("usage: treward COMMAND [options]   (treward COMMAND --help for its options)\n\n");
    for (const auto& c : cmds) std::printf("  %-14s %s\n", c.name.c_str(), c.help.c_str());
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : cmds) {
    if (c.name != argv[1]) continue;
    try {
      std::vector<char*> rest = takeRobotDescription(argc - 2, argv + 2);
      return c.run(static_cast<int>(rest.size()) - 1, rest.data());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "treward %s: error: %s\n", argv[1], e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "treward: unknown command '%s' (try: treward help)\n", argv[1]);
  return 2;
}
