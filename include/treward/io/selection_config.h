#pragma once
/// @file selection_config.h
/// @brief The `selection:` mapping of a task file (core::SelectionConfig) read from and written
///        to YAML, through one key table.
#include <string>

#include <yaml-cpp/yaml.h>

#include "treward/core/selection.h"

namespace treward::io {

/// @brief Read the `selection:` mapping of a task file (pass that node, not the root).
///        `preset:` (recipe | paper, default recipe) gives the starting values; other keys
///        override them. Absent keys keep the preset's values; a null node gives the recipe.
///        The result is checked by core::SelectionConfig::validate().
/// @throw std::invalid_argument "selection.<key>: <problem>" for an unknown key, a wrong
///        type or a bad value (the accepted values are listed).
core::SelectionConfig selectionConfigFromYaml(const YAML::Node& node);

/// YAML text of the `selection:` mapping with every key (selectionConfigFromYaml() reads it
/// back).
std::string selectionConfigToYaml(const core::SelectionConfig& config);

}  // namespace treward::io
