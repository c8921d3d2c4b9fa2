#pragma once
/// @file model.h
/// @brief Finding and loading the MJCF models of the task suite (ROS-free).
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace treward::sim {

/// Shared, immutable-after-load compiled model (deleted with mj_deleteModel).
using ModelPtr = std::shared_ptr<mjModel>;

/// @brief Directories searched for model files, in order.
///
/// If @p model_dir is non-empty it is the only entry. Otherwise: the environment variable
/// TREWARD_MODEL_DIR (if set and non-empty), then the models/ directory of every package
/// directory io::packageDirs() finds (TREWARD_PACKAGE_DIR, the ROS package path, the
/// install beside the library, the source tree built from, the configured install prefix).
/// @param model_dir explicit directory, or empty for the search path above
std::vector<std::string> modelSearchPath(const std::string& model_dir = "");

/// @brief Full path of @p file_name in the first directory of modelSearchPath() holding it.
/// @param file_name e.g. "hopper.xml"
/// @param model_dir explicit directory, or empty for the search path
/// @throw std::runtime_error naming the file and every directory tried when none holds it.
std::string findModelFile(const std::string& file_name, const std::string& model_dir = "");

/// @brief Load and compile an MJCF file with MuJoCo, rejecting anything suspicious.
///
/// Fails when the file does not exist, when MuJoCo cannot parse or compile it, when the
/// parser/compiler reports a warning, or when a forward pass at qpos0 raises a MuJoCo
/// warning (e.g. bad inertia).
/// @param path path of the MJCF file
/// @throw std::runtime_error naming @p path and containing MuJoCo's error/warning text.
ModelPtr loadModel(const std::string& path);

}  // namespace treward::sim
