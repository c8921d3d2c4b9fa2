#pragma once
/// @file package_paths.h
/// @brief Where the package's shared files (config/, models/, data/) are found (ROS-free).
///
/// The same binaries run from a devel space (the files are in the source tree) and from an
/// install (the files are in <prefix>/share/treward), so the ROS-free layers search a list of
/// package directories instead of one compiled-in path. The ROS layer adds the directory
/// `ros::package::getPath("treward")` reports (treward::rosio::usePackagePath()).
#include <functional>
#include <string>
#include <vector>

namespace treward::io {

/// @brief Give the package directory the ROS layer (or any caller) knows, as a resolver that
///        is called once, on the first lookup, so a program that never looks a file up never
///        pays for it. The resolver returns "" when it knows none; an empty function clears.
void setPackageDirResolver(std::function<std::string()> resolver);

/// @brief Package directories searched for shared files, in order, without duplicates:
///        1. the environment variable TREWARD_PACKAGE_DIR (if set and non-empty);
///        2. the directory given by setPackageDirResolver() (the ROS layer: rospack);
///        3. every ROS_PACKAGE_PATH entry that is, or directly holds, a directory whose
///           package.xml names treward (what rospack finds for a devel space or an install);
///        4. <dir of libtreward_core>/../share/treward if it holds treward's package.xml:
///           the install this library belongs to, found without any ROS environment;
///        5. the source tree the library was built from (compiled in);
///        6. the configured install prefix's share/treward (compiled in).
///        Entries that are not directories are left out.
std::vector<std::string> packageDirs();

/// @brief Full path of @p relative (e.g. "config/tasks/hopper.yaml") in the first directory
///        of packageDirs() that holds it as a regular file; "" when none does.
std::string findPackageFile(const std::string& relative);

/// @brief One line naming every directory packageDirs() searched, for error messages:
///        "searched: A, B (set TREWARD_PACKAGE_DIR to the treward package directory)".
std::string packageSearchDescription();

/// @brief The one name-or-path rule of every task, profile and task-file argument (the CLI,
///        the nodes' parameters, launch arguments, a profile's `base:`, a sweep spec): @p s
///        names a file when it holds a '/' or ends in ".yaml" or ".yml"; anything else is the
///        name of a shipped one (config/tasks/<name>.yaml, config/profiles/<name>.yaml).
bool isFileSpec(const std::string& s);

/// @brief The file of a profile given as a name or a path (isFileSpec()), by the rule of
///        `treward learn --profile`, the irl_learner node's `~profile` (learn.launch
///        `profile:=`), a profile's `base:` and a sweep spec's `profile:`.
/// @param name_or_path a path (absolute, or relative to @p folder; to the working directory
///        when @p folder is empty) or a name ("quick", "long")
/// @param folder where a relative path and, first, a name are looked up (a profile's folder
///        for its `base:`, a sweep spec's folder); "" = the working directory, and a name is
///        then looked up in config/profiles/ only
/// @return the file: a path as resolved; a name as <folder>/<name>.yaml when that exists, else
///         config/profiles/<name>.yaml of the first package directory holding it
/// @throw std::invalid_argument for a path that is no file or an unknown name, naming the
///        shipped profiles and the directories searched
std::string findProfile(const std::string& name_or_path, const std::string& folder = "");

}  // namespace treward::io
