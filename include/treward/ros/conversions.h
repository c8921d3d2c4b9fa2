#pragma once
/// @file conversions.h
/// @brief Conversions between the ROS-free core types and treward messages.
#include <string>
#include <vector>

#include <treward/FeatureSelection.h>
#include <treward/RewardModel.h>
#include <treward/Trajectory.h>

#include "treward/core/reward_model.h"
#include "treward/core/types.h"
#include "treward/io/selection_file.h"

namespace treward::rosio {

/// @brief Core model -> message (header.stamp = now if @p stamp is zero).
treward::RewardModel toMsg(const core::RewardModel& model);
/// @brief Message -> validated core model: core::validateRewardModelParts() (through the
///        RewardModel constructor), with each term's non-empty @c expr checked against its
///        index/power.
/// @throw std::invalid_argument "RewardModel: ..." naming the offending field or term, e.g.
///        "RewardModel: term 3 (rootx_vel^2): power[0] = 65535 is out of range 1..64".
core::RewardModel fromMsg(const treward::RewardModel& msg);

/// Row-major T x dim trajectory -> message.
treward::Trajectory toMsg(const StateTrajectory& traj);
/// @brief Message -> trajectory.
/// @throw std::invalid_argument if dim is 0 or data.size() is not a multiple of dim.
StateTrajectory fromMsg(const treward::Trajectory& msg);

/// @brief Selection record -> message (header.stamp = now when ROS time is available).
///        The message carries the expectation kind only; its gamma is not transmitted.
treward::FeatureSelection toMsg(const io::SelectionRecord& selection);
/// @brief Message -> validated record (expectation gamma = the core default, 0.99).
/// @throw std::invalid_argument naming the offending field (model, sizes, expectation).
io::SelectionRecord fromMsg(const treward::FeatureSelection& msg);

}  // namespace treward::rosio
