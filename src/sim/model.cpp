/// @file model.cpp
/// @brief Model search path and a strict MJCF loader.
#include "treward/sim/model.h"

#include <sys/stat.h>
#include <array>
#include <cstdlib>
#include <stdexcept>

#include "treward/io/package_paths.h"


namespace treward::sim {
namespace {

bool isRegularFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string joinPath(const std::string& dir, const std::string& file) {
  if (dir.empty() || dir.back() == '/') return dir + file;
  return dir + "/" + file;
}

const char* warningName(int i) {
  static const std::array<const char*, mjNWARNING> names = {
      "near-singular inertia matrix", "contact list full",  "constraint list full",
      "visual geom list full",        "bad number in qpos", "bad number in qvel",
      "bad number in qacc",           "bad number in ctrl"};
  return (i >= 0 && i < mjNWARNING) ? names[i] : "unknown warning";
}

}  // namespace

std::vector<std::string> modelSearchPath(const std::string& model_dir) {
  if (!model_dir.empty()) return {model_dir};
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("TREWARD_MODEL_DIR"); env && *env) dirs.emplace_back(env);
  for (const auto& pkg : io::packageDirs()) dirs.push_back(pkg + "/models");
  return dirs;
}

std::string findModelFile(const std::string& file_name, const std::string& model_dir) {
  const auto dirs = modelSearchPath(model_dir);
  std::string tried;
  for (const auto& dir : dirs) {
    const std::string path = joinPath(dir, file_name);
    if (isRegularFile(path)) return path;
    tried += (tried.empty() ? "" : ", ") + path;
  }
  throw std::runtime_error("treward::sim: model file '" + file_name +
                           "' not found; tried: " + (tried.empty() ? "(no directory)" : tried) +
                           " (set TREWARD_MODEL_DIR to the models directory, TREWARD_PACKAGE_DIR to the treward "
                           "package directory, or EnvOptions::model_dir)");
}

ModelPtr loadModel(const std::string& path) {
  if (!isRegularFile(path)) {
    throw std::runtime_error("treward::sim: model file '" + path + "' does not exist");
  }
  std::array<char, 2048> err{};
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  if (!raw) {
    throw std::runtime_error("treward::sim: MuJoCo could not load model file '" + path +
                             "': " + (err[0] ? err.data() : "unknown error"));
  }
  ModelPtr model(raw, [](mjModel* m) { mj_deleteModel(m); });
  if (err[0]) {
    throw std::runtime_error("treward::sim: model file '" + path +
                             "' loaded with a MuJoCo warning: " + err.data());
  }
  // A forward pass at qpos0 must not raise a runtime warning either (e.g. bad inertia).
  mjData* d = mj_makeData(model.get());
  if (!d) throw std::runtime_error("treward::sim: could not allocate mjData for '" + path + "'");
  mj_forward(model.get(), d);
  std::string warnings;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) {
      warnings += (warnings.empty() ? "" : "; ") + std::string(warningName(i)) + " (info " +
                  std::to_string(d->warning[i].lastinfo) + ")";
    }
  }
  mj_deleteData(d);
  if (!warnings.empty()) {
    throw std::runtime_error("treward::sim: model file '" + path +
                             "' raises MuJoCo warnings at qpos0: " + warnings);
  }
  return model;
}

}  // namespace treward::sim
