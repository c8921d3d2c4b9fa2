// treward sweep: tasks x modes x IRL seeds as one command, on this machine or a lab's ROS machines
// (docs/sweeps.md). The head is a rospy program (it drives roslaunch's multi-machine launching),
// scripts/sweep.py, installed next to this executable; this sub-command runs it.
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.h"
#include "treward/io/files.h"

namespace treward::cli {
namespace {

std::string executablePath() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable's directory (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

std::string scriptPath() {
  std::string dir = executablePath();
  dir = dir.substr(0, dir.rfind('/'));
  const std::string script = dir + "/sweep.py";
  if (!io::fileExists(script))
    throw std::runtime_error("no " + script + " (the sweep head is installed next to treward; rebuild with "
                             "./scripts/setup)");
  return script;
}

int run(int argc, char** argv) {
  std::vector<std::string> args{"/usr/bin/python3", scriptPath()};
  // the Slurm backend's array tasks run this same executable (TREWARD_BIN in the batch script)
  setenv("TREWARD_EXECUTABLE", executablePath().c_str(), 1);
  for (int i = 0; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  std::fflush(stdout);
  execv(cargs[0], cargs.data());
  throw std::runtime_error("cannot run /usr/bin/python3 " + args[1]);
}

const Register reg({"sweep", "tasks x modes x IRL seeds on this machine, ROS machines or Slurm; --report DIR: tables",
                    run});

}  // namespace
}  // namespace treward::cli
