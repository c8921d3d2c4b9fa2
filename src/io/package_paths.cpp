/// @file package_paths.cpp
/// @brief Search order for the package's shared files (see package_paths.h).
#include "treward/io/package_paths.h"

#include "treward/core/strings.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

// Both are set for this file only by CMakeLists.txt; empty = not known.
#ifndef TREWARD_SOURCE_DIR
#define TREWARD_SOURCE_DIR ""
#endif
#ifndef TREWARD_INSTALL_SHARE_DIR
#define TREWARD_INSTALL_SHARE_DIR ""
#endif

namespace treward::io {

// The math this layer reads and writes.
using namespace core;
namespace {

struct Resolver {
  std::mutex mutex;
  std::function<std::string()> fn;
  bool resolved = false;
  std::string dir;
};

Resolver& resolver() {
  static Resolver r;  // function-local: safe to use from other libraries' static initialisers
  return r;
}

bool isDirectory(const std::string& p) {
  struct stat st {};
  return !p.empty() && ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool isRegularFile(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string normal(const std::string& p) {
  std::string s = std::filesystem::path(p).lexically_normal().string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// True when @p dir holds a package.xml whose <name> is treward.
bool isTrewardPackage(const std::string& dir) {
  std::ifstream f(dir + "/package.xml");
  if (!f) return false;
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string xml = ss.str();
  const auto open = xml.find("<name>");
  if (open == std::string::npos) return false;
  const auto begin = open + 6, end = xml.find("</name>", begin);
  if (end == std::string::npos) return false;
  std::string name = xml.substr(begin, end - begin);
  name.erase(0, name.find_first_not_of(" \t\r\n"));
  name.erase(name.find_last_not_of(" \t\r\n") + 1);
  return name == "treward";
}

std::string resolvedDir() {
  Resolver& r = resolver();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (!r.resolved) {
    r.resolved = true;
    if (r.fn) r.dir = r.fn();
  }
  return r.dir;
}

// <directory of the shared object holding this function>/../share/treward when that is the
// installed package (it has package.xml; a devel space's share/treward has not); "" otherwise.
std::string besideLibrary() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&besideLibrary), &info) == 0 || !info.dli_fname)
    return "";
  std::error_code ec;
  const auto lib = std::filesystem::canonical(info.dli_fname, ec);
  if (ec) return "";
  const std::string dir = (lib.parent_path() / ".." / "share" / "treward").lexically_normal().string();
  return isTrewardPackage(dir) ? dir : "";
}

}  // namespace

void setPackageDirResolver(std::function<std::string()> fn) {
  Resolver& r = resolver();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.fn = std::move(fn);
  r.resolved = false;
  r.dir.clear();
}

std::vector<std::string> packageDirs() {
  std::vector<std::string> dirs;
  auto add = [&](const std::string& d) {
    if (!isDirectory(d)) return;
    const std::string n = normal(d);
    if (std::find(dirs.begin(), dirs.end(), n) == dirs.end()) dirs.push_back(n);
  };
  if (const char* env = std::getenv("TREWARD_PACKAGE_DIR"); env && *env) add(env);
  add(resolvedDir());
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH"); rpp && *rpp) {
    std::stringstream ss(rpp);
    std::string entry;
    while (std::getline(ss, entry, ':')) {
      if (entry.empty()) continue;
      if (isTrewardPackage(entry)) add(entry);
      else if (isTrewardPackage(entry + "/treward")) add(entry + "/treward");
    }
  }
  add(besideLibrary());
  add(TREWARD_SOURCE_DIR);
  add(TREWARD_INSTALL_SHARE_DIR);
  return dirs;
}

std::string findPackageFile(const std::string& relative) {
  for (const auto& dir : packageDirs()) {
    const std::string p = normal(dir + "/" + relative);
    if (isRegularFile(p)) return p;
  }
  return "";
}

std::string packageSearchDescription() {
  const std::string s = join(packageDirs());
  return "searched: " + (s.empty() ? std::string("(no package directory found)") : s) +
         " (set TREWARD_PACKAGE_DIR to the treward package directory)";
}

bool isFileSpec(const std::string& s) {
  return s.find('/') != std::string::npos || core::endsWith(s, ".yaml") || core::endsWith(s, ".yml");
}

std::string findProfile(const std::string& p, const std::string& folder) {
  if (isFileSpec(p)) {
    const std::string file = p[0] == '/' || folder.empty() ? p : folder + "/" + p;
    if (!isRegularFile(file)) throw std::invalid_argument("profile file '" + file + "' does not exist");
    return file;
  }
  if (!p.empty()) {
    if (!folder.empty() && isRegularFile(folder + "/" + p + ".yaml")) return folder + "/" + p + ".yaml";
    const std::string file = findPackageFile("config/profiles/" + p + ".yaml");
    if (!file.empty()) return file;
  }
  throw std::invalid_argument("unknown profile '" + p + "' (quick, standard, long, paper, or a YAML file path); " +
                              (folder.empty() ? std::string() : "no " + folder + "/" + p + ".yaml, ") +
                              "config/profiles/" + p + ".yaml " + packageSearchDescription());
}

}  // namespace treward::io
