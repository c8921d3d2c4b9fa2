#include "treward/ros/paths.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <ros/package.h>
#include <ros/param.h>
#include <yaml-cpp/yaml.h>

#include "treward/io/files.h"
#include "treward/io/package_paths.h"
#include "treward/io/task_file.h"
#include "treward/sim/robot.h"

namespace treward::rosio {

std::string resolveUserPath(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return path;
  if (path == "~" || path.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    if (home && *home) return (fs::path(home) / path.substr(path.size() > 1 ? 2 : 1)).lexically_normal().string();
    return path;
  }
  const fs::path p(path);
  if (p.is_absolute()) return path;
  std::error_code ec;
  const char* pwd = std::getenv("PWD");
  fs::path base;
  if (pwd && *pwd && fs::path(pwd).is_absolute() && fs::is_directory(pwd, ec)) base = pwd;
  else base = fs::current_path(ec);
  if (ec || base.empty()) return path;
  return (base / p).lexically_normal().string();
}

static std::string parentDir(const std::string& p) { return std::filesystem::path(p).parent_path().string(); }

std::string defaultSaveDirectory() {
  namespace fs = std::filesystem;
  const char* ros_home = std::getenv("ROS_HOME");
  if (ros_home && *ros_home)
    return (fs::path(resolveUserPath(ros_home)) / "treward" / "models").lexically_normal().string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".ros" / "treward" / "models").lexically_normal().string();
  return "";
}

std::string fetchRobotDescription(const std::string& task_file) {
  if (task_file.empty() || !io::isRegularFile(task_file)) return "";
  const std::shared_ptr<const io::TaskFile> tf = io::TaskFile::load(task_file);
  if (!tf->hasRobot()) return "";
  const YAML::Node m = tf->robot["model"];
  if (!m || !m.IsScalar() || m.Scalar().rfind("param:", 0) != 0) return "";
  const std::string name = m.Scalar().substr(6);
  const std::string hint = "load the robot's description first (its package's launch file, e.g. `roslaunch "
                           "my_robot_description upload.launch`, or `rosparam set " + name + " -t my_robot.urdf`)";
  std::string text;
  if (name.empty() || !::ros::param::has(name))
    throw std::runtime_error(task_file + ": robot.model: 'param:" + name + "': the parameter '" + name +
                             "' is not set on the parameter server; " + hint);
  if (!::ros::param::get(name, text) || text.find("<robot") == std::string::npos)
    throw std::runtime_error(task_file + ": robot.model: the parameter '" + name +
                             "' does not hold a URDF (no <robot> element); " + hint);
  std::string home = defaultSaveDirectory();  // .../treward/models
  if (home.empty()) throw std::runtime_error("fetchRobotDescription: neither ROS_HOME nor HOME is set");
  const std::string dir = (parentDir(home) + "/robot_description");
  io::makeDirectories(dir);
  std::string file = name;
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  file = dir + "/" + file + ".urdf";
  io::writeFileAtomic(file, text);
  sim::setRobotDescription(name, file);
  return file;
}

namespace {

namespace fs = std::filesystem;

// @p p without a trailing separator ("/a/b/" -> "/a/b"; "/" stays).
fs::path withoutTrailingSlash(const fs::path& p) {
  return !p.has_filename() && p.has_relative_path() ? p.parent_path() : p;
}

// True when @p p has every component of @p dir and at least one more (both absolute and
// normalised, without a trailing separator).
bool strictlyInside(const fs::path& dir, const fs::path& p) {
  auto q = p.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++q)
    if (q == p.end() || *d != *q) return false;
  return q != p.end();
}

// A request as it may be quoted in a message: control bytes as '?', at most 200 characters.
std::string quoted(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 200)) out.push_back(static_cast<unsigned char>(c) < 0x20 ? '?' : c);
  return "'" + out + (s.size() > 200 ? "...'" : "'");
}

}  // namespace

std::string confinedSavePath(const std::string& directory, const std::string& request) {
  if (directory.empty())
    throw std::runtime_error("no save directory is configured (neither ROS_HOME nor HOME is set): "
                             "set the reward_server's ~save_directory");
  const fs::path dir_given(directory);
  if (!dir_given.is_absolute())
    throw std::runtime_error("the save directory '" + directory + "' is not an absolute path");
  const fs::path root = withoutTrailingSlash(dir_given.lexically_normal());
  const auto refused = [&](const std::string& why) {
    return std::runtime_error("refused " + quoted(request) + ": " + why + "; files are saved only " +
                              "inside " + root.string() + " (the reward_server's ~save_directory): " +
                              "give a path relative to it, e.g. 'reward.yaml', or an absolute " +
                              "path inside it");
  };
  if (request.empty()) throw refused("the path is empty");
  if (request.find('\0') != std::string::npos) throw refused("the path holds a NUL byte");

  // 1. Lexically, before anything is created: '..' must not lead out, an absolute path must be
  //    inside the directory as configured or as its symbolic links resolve.
  const fs::path req(request);
  const fs::path normal = (req.is_absolute() ? req : root / req).lexically_normal();
  const bool names_directory = !normal.has_filename();
  const fs::path target = withoutTrailingSlash(normal);
  std::error_code ec;
  if (target == root) throw refused("it names the save directory itself, not a file");
  if (!strictlyInside(root, target)) {
    const fs::path root_real = fs::exists(root, ec) ? fs::canonical(root, ec) : fs::path();
    if (root_real.empty() || ec || !strictlyInside(root_real, target))
      throw refused(req.is_absolute() ? "the absolute path " + target.string() + " is outside the save directory"
                                      : "its '..' components lead to " + target.string() +
                                            ", outside the save directory");
    if (target == root_real) throw refused("it names the save directory itself, not a file");
  }
  if (names_directory) throw refused("it ends with '/': it names a directory, not a file");

  // 2. The directory itself exists; the file, with every symbolic link resolved, is inside it.
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error(root.string() + ": cannot create the save directory: " + ec.message());
  const fs::path root_real = fs::canonical(root, ec);
  if (ec) throw std::runtime_error(root.string() + ": cannot resolve the save directory: " + ec.message());
  const fs::path real = fs::weakly_canonical(target, ec);
  if (ec) throw refused("it cannot be resolved: " + ec.message());
  if (!strictlyInside(root_real, real))
    throw refused("through a symbolic link it resolves to " + real.string() + ", outside the save directory");
  const fs::file_status st = fs::symlink_status(real, ec);
  if (fs::is_symlink(st)) throw refused("it is a symbolic link that does not resolve (" + real.string() + ")");
  if (fs::is_directory(st)) throw refused(real.string() + " is a directory, not a file");

  // 3. The subdirectories inside it (only inside: the resolved parent is in the directory).
  const fs::path parent = real.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error(parent.string() + ": cannot create the directory: " + ec.message());
  const fs::path parent_real = fs::canonical(parent, ec);  // again, after creating
  if (ec || !(parent_real == root_real || strictlyInside(root_real, parent_real)))
    throw refused("its directory " + parent.string() + " does not resolve inside the save directory");
  return (parent_real / real.filename()).string();
}

void usePackagePath() {
  io::setPackageDirResolver([]() -> std::string {
    // Without a ROS environment rospack has nowhere to look (and would print an error).
    const char* rpp = std::getenv("ROS_PACKAGE_PATH");
    if (!rpp || !*rpp) return "";
    return ros::package::getPath("treward");
  });
}

sim::ResolvedTask resolveNodeTask(const std::string& task, const std::string& config, sim::RobotNeed need) {
  fetchRobotDescription(config);
  return sim::resolveTask(task, config, need);
}

}  // namespace treward::rosio
