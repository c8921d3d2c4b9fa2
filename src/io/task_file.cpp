#include "treward/io/task_file.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "treward/core/strings.h"
#include "treward/io/config.h"
#include "treward/io/files.h"
#include "treward/io/package_paths.h"
#include "treward/io/selection_config.h"

namespace treward::io {

// The math this layer reads and writes.
using namespace core;
namespace {

std::vector<std::string> readStateNames(const YAML::Node& n) {
  if (!n) return {};
  if (!n.IsSequence()) config::fail("state_names", "expected a list");
  std::vector<std::string> names = config::readStrings(n, "state_names");
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].empty()) config::fail("state_names[" + std::to_string(i) + "]", "expected a non-empty string");
  return names;
}

}  // namespace

const std::vector<std::string>& TaskFile::topLevelKeys() {
  static const std::vector<std::string> keys{"state_names", "selection", "irl", "sac",
                                             "adversarial", "induction", "robot"};
  return keys;
}

const std::vector<std::string>& TaskFile::settingSections() {
  static const std::vector<std::string> keys{"irl", "sac", "adversarial", "induction"};
  return keys;
}

TaskFile TaskFile::fromYaml(const YAML::Node& root, const std::string& path) {
  auto parse = [&] {
    TaskFile t;
    t.path = path;
    t.settings = YAML::Node(YAML::NodeType::Map);
    if (!root || root.IsNull()) return t;
    config::requireMap(root, "the top level");
    config::checkKeys(root, "the top level", topLevelKeys());
    t.state_names = readStateNames(root["state_names"]);
    t.selection = selectionConfigFromYaml(root["selection"]);
    if (root["robot"]) t.robot = root["robot"];
    for (const std::string& s : settingSections())
      if (root[s]) t.settings[s] = root[s];
    return t;
  };
  return path.empty() ? parse() : config::withFile(path, parse);
}

std::shared_ptr<const TaskFile> TaskFile::load(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0)
    throw std::invalid_argument(path + ": cannot read the task file (no such file)");
  if (!S_ISREG(st.st_mode)) throw std::invalid_argument(path + ": cannot read the task file (not a regular file)");
  return std::make_shared<const TaskFile>(fromYaml(config::loadFile(path), path));
}

std::string findTaskFile(const std::string& task) {
  if (task.empty()) throw std::invalid_argument("no task given (a task name such as hopper, or a task file)");
  if (isFileSpec(task)) {
    if (!io::isRegularFile(task)) throw std::invalid_argument("task file '" + task + "' does not exist");
    return io::absolutePath(task);
  }
  const std::string found = findPackageFile("config/tasks/" + task + ".yaml");
  if (found.empty())
    throw std::invalid_argument("unknown task '" + task + "': no config/tasks/" + task +
                                ".yaml; shipped tasks: " + join(shippedTaskNames()) +
                                "; for your own robot give its task file's path (docs/robots.md)");
  return found;
}

std::string taskFilePath(const std::string& task) {
  if (task.empty()) return "";
  if (isFileSpec(task)) return io::isRegularFile(task) ? task : "";
  const bool plain = std::all_of(task.begin(), task.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
  return plain ? findPackageFile("config/tasks/" + task + ".yaml") : "";
}

std::vector<std::string> shippedTaskNames() {
  std::vector<std::string> names;
  for (const auto& pkg : packageDirs()) {
    DIR* d = ::opendir((pkg + "/config/tasks").c_str());
    if (!d) continue;
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (core::endsWith(n, ".yaml") && n[0] != '.') names.push_back(n.substr(0, n.size() - 5));
    }
    ::closedir(d);
    if (!names.empty()) break;
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::shared_ptr<const TaskFile> loadTaskFile(const std::string& task, const std::string& path) {
  const std::string file = path.empty() ? taskFilePath(task) : path;
  if (file.empty()) return std::make_shared<const TaskFile>(TaskFile::fromYaml(YAML::Node(), ""));
  return TaskFile::load(file);
}

}  // namespace treward::io
