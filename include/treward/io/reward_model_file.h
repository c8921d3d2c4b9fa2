#pragma once
/// @file reward_model_file.h
/// @brief A reward model's YAML form (reward.yaml, the `yaml` field of messages): save, load and
///        text. The model itself is core::RewardModel.
#include <string>

#include "treward/core/reward_model.h"

namespace treward::io {

/// @brief Save as YAML (atomic write: temp file + rename).
/// @throw std::runtime_error naming the path on I/O failure.
void saveRewardModelYaml(const core::RewardModel& model, const std::string& path);
/// YAML text of a model (what saveRewardModelYaml writes).
std::string rewardModelToYaml(const core::RewardModel& model);
/// @brief Load and validate a YAML reward model (validateRewardModelParts(), with each term's
///        `expr` checked against its index/power when both are given).
/// @throw std::runtime_error "<path>: <yaml path>: <problem>" for the first problem found
///        (missing key, wrong type, dimension mismatch, non-finite number, power out of
///        1..64, index out of range, expr not matching index/power, repeated name, bad scale,
///        revision out of 0..4294967295).
core::RewardModel loadRewardModelYaml(const std::string& path);
/// Same as loadRewardModelYaml on YAML text; @p source names the text in messages.
core::RewardModel rewardModelFromYaml(const std::string& text, const std::string& source);

}  // namespace treward::io
