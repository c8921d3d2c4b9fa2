#pragma once
/// @file paths.h
/// @brief File paths given to nodes as parameters, resolved the way the user typed them.
///
/// roslaunch starts every node with its working directory set to ROS_HOME (~/.ros), so a
/// relative path such as `roslaunch treward learn.launch bag:=demo.bag` would be looked up in
/// ~/.ros. The user meant the directory roslaunch was started from; roslaunch passes its own
/// environment on, including the shell's PWD, so that directory is still known.
#include <string>

#include "treward/sim/robot.h"

namespace treward::rosio {

/// @brief Absolute form of a path parameter: absolute paths and "~/..." as given (with HOME);
///        a relative path against the directory roslaunch (or rosrun) was started from (the
///        PWD environment variable), or against the working directory when PWD is unset or
///        not a directory. An empty path stays empty.
std::string resolveUserPath(const std::string& path);

/// @brief The default directory the reward_server saves models in: $ROS_HOME/treward/models
///        when ROS_HOME is set, else $HOME/.ros/treward/models (where roslaunch keeps its own
///        files); empty when neither is set.
std::string defaultSaveDirectory();

/// @brief The file a save request may write, for a server that only writes inside
///        @p directory.
///
/// A relative @p request is taken inside @p directory; an absolute one must lie inside it
/// (as configured or with its symbolic links resolved). Refused: an empty request or one
/// holding a NUL byte; a path that leaves the directory, through `..` components or through a
/// symbolic link (the directory the file lands in, std::filesystem::weakly_canonical, must be
/// inside the canonical @p directory, and so must a symbolic link at the file itself); the
/// directory itself or an existing directory as the file. On success @p directory and the
/// subdirectories of the request inside it exist (created as needed, never outside it).
/// @param directory absolute directory saves are confined to (created when missing)
/// @param request   the path a caller asked for
/// @return the absolute file to write, symbolic links resolved, inside @p directory
/// @throw std::runtime_error saying why the request is refused and naming @p directory (then
///        nothing outside it was created), or naming the path that could not be created.
std::string confinedSavePath(const std::string& directory, const std::string& request);

/// @brief Make the ROS-free layers find config/, models/ and data/ where ROS finds the
///        package: registers `ros::package::getPath("treward")` (asked once, on the first
///        lookup; skipped when ROS_PACKAGE_PATH is unset) as the package directory of
///        io::packageDirs(), after TREWARD_PACKAGE_DIR.
///        Every node and the `treward` tool call this first thing in main().
void usePackagePath();

/// @brief A task file whose `robot.model` is `param:<name>` (e.g. `param:/robot_description`):
///        read that parameter's URDF from the parameter server, write it atomically to
///        $ROS_HOME/treward/robot_description/<name>.urdf (else ~/.ros/...) and register it
///        (sim::setRobotDescription) before the task file is loaded. Every node that loads a
///        task file calls this first; other task files (and task names) are left alone.
/// @return the file written, or "" when the task file names no parameter
/// @throw std::runtime_error naming the task file and the parameter, with the command to set
///        it, when the parameter is not set or is not a URDF string.
std::string fetchRobotDescription(const std::string& task_file);

/// @brief The task a node runs, resolved once: fetchRobotDescription(@p config), then
///        sim::resolveTask(@p task, @p config) (a task file with a robot: section is the task).
///        The one way every node that reads `~task` / `~config` resolves them, so none misses
///        the parameter server.
/// @throw std::runtime_error / std::invalid_argument as the two calls.
sim::ResolvedTask resolveNodeTask(const std::string& task, const std::string& config,
                                  sim::RobotNeed need = sim::RobotNeed::Required);

}  // namespace treward::rosio
