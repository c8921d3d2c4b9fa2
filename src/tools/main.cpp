// treward: offline tools (no roscore needed). `treward help` lists the sub-commands.
#include <cstdio>
#include <cstring>
#include <exception>

#include "cli.h"
#include "treward/ros/paths.h"

int main(int argc, char** argv) {
  treward::rospath::usePackagePath();
  auto& cmds = treward::cli::commands();
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help")) {
    std::printf("usage: treward COMMAND [options]   (treward COMMAND --help for its options)\n\n");
    for (const auto& c : cmds) std::printf("  %-14s %s\n", c.name.c_str(), c.help.c_str());
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : cmds) {
    if (c.name != argv[1]) continue;
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "treward %s: error: %s\n", argv[1], e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "treward: unknown command '%s' (try: treward help)\n", argv[1]);
  return 2;
}
