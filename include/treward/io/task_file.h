#pragma once
/// @file task_file.h
/// @brief The task file (config/tasks/<task>.yaml, or the file of a robot of your own): found,
///        read and checked here once, each section then handed to its owner. The top-level key
///        table lives here and nowhere else.
///
/// Owners: `state_names:` and `selection:` are parsed here (core::SelectionConfig); `robot:`
/// by sim::RobotSpec::fromYaml(); `irl:`, `sac:`, `adversarial:` and `induction:` by
/// learn::RunConfig::fromYaml() (they are the task's layer of the run settings).
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "treward/core/selection.h"

namespace treward::io {

/// One task file, parsed.
struct TaskFile {
  /// The file it was read from, as given ("" = no file: the built-in defaults).
  std::string path;
  /// `state_names:` (empty when absent; every name non-empty).
  std::vector<std::string> state_names;
  /// `selection:` (the defaults when absent).
  core::SelectionConfig selection;
  /// `robot:` (a null node when absent), for sim::RobotSpec::fromYaml().
  YAML::Node robot;
  /// @brief Whether the file has a `robot:` section (a value other than null).
  bool hasRobot() const { return robot.IsDefined() && !robot.IsNull(); }
  /// The run-setting sections `irl:`, `sac:`, `adversarial:`, `induction:` (absent ones left
  /// out), for learn::RunConfig::fromYaml().
  YAML::Node settings;

  /// @brief The keys a task file may hold at its top level.
  static const std::vector<std::string>& topLevelKeys();
  /// @brief The run-setting sections (a subset of topLevelKeys()).
  static const std::vector<std::string>& settingSections();

  /// @brief Parse a task file's content; @p path names it in errors ("" = none).
  /// @throw std::invalid_argument "<path>: <key>: <problem>" for an unknown top-level key, a bad
  ///        state_names list or a bad selection: value.
  static TaskFile fromYaml(const YAML::Node& root, const std::string& path);

  /// @brief Read and parse @p path (a front end does it once: sim::resolveTask()).
  /// @throw std::invalid_argument "<path>: cannot read ..." or as fromYaml().
  static std::shared_ptr<const TaskFile> load(const std::string& path);
};

/// @brief The task file of @p task: @p task itself when it is a path (io::isFileSpec()), else config/tasks/<task>.yaml of the first package directory holding it.
/// @throw std::invalid_argument naming the path, or the task and the shipped task names.
std::string findTaskFile(const std::string& task);

/// @brief As findTaskFile(), "" instead of an error (no such task, or no task given).
std::string taskFilePath(const std::string& task);

/// @brief Names of the task files shipped in config/tasks (without .yaml), sorted.
std::vector<std::string> shippedTaskNames();

/// @brief The settings of a task: TaskFile::load(@p path), or of taskFilePath(@p task) when
///        @p path is empty; an empty TaskFile (path "", the defaults) when there is neither.
/// @throw std::invalid_argument as TaskFile::load().
std::shared_ptr<const TaskFile> loadTaskFile(const std::string& task, const std::string& path = "");

}  // namespace treward::io
