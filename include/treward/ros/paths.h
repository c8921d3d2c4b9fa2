#pragma once
/// @file paths.h
/// @brief File paths given to nodes as parameters, resolved the way the user typed them.
///
/// roslaunch starts every node with its working directory set to ROS_HOME (~/.ros), so a
/// relative path such as `roslaunch treward learn.launch bag:=demo.bag` would be looked up in
/// ~/.ros. The user meant the directory roslaunch was started from; roslaunch passes its own
/// environment on, including the shell's PWD, so that directory is still known.
#include <string>

namespace treward::rospath {

/// @brief Absolute form of a path parameter: absolute paths and "~/..." as given (with HOME);
///        a relative path against the directory roslaunch (or rosrun) was started from (the
///        PWD environment variable), or against the working directory when PWD is unset or
///        not a directory. An empty path stays empty.
std::string resolveUserPath(const std::string& path);

/// @brief Make the ROS-free layers find config/, models/ and data/ where ROS finds the
///        package: registers `ros::package::getPath("treward")` (asked once, on the first
///        lookup; skipped when ROS_PACKAGE_PATH is unset) as the package directory of
///        core::packageDirs(), after TREWARD_PACKAGE_DIR.
///        Every node and the `treward` tool call this first thing in main().
void usePackagePath();

}  // namespace treward::rospath
