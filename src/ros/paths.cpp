#include "treward/ros/paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <ros/package.h>

#include "treward/core/package_paths.h"

namespace treward::rospath {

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

void usePackagePath() {
  core::setPackageDirResolver([]() -> std::string {
    // Without a ROS environment rospack has nowhere to look (and would print an error).
    const char* rpp = std::getenv("ROS_PACKAGE_PATH");
    if (!rpp || !*rpp) return "";
    return ros::package::getPath("treward");
  });
}

}  // namespace treward::rospath
