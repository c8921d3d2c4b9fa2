#pragma once
/// @file conversions.h
/// @brief Conversions between the ROS-free core types and treward messages.
#include <string>
#include <vector>

#include <treward/RewardModel.h>
#include <treward/Trajectory.h>

#include "treward/core/reward_model.h"
#include "treward/core/types.h"

namespace treward::msgconv {

/// @brief Core model -> message (header.stamp = now if @p stamp is zero).
treward::RewardModel toMsg(const core::RewardModel& model);
/// @brief Message -> validated core model.
/// @throw std::invalid_argument naming the offending field (sizes, names, terms, scale).
core::RewardModel fromMsg(const treward::RewardModel& msg);

/// Row-major T x dim trajectory -> message.
treward::Trajectory toMsg(const StateTrajectory& traj);
/// @brief Message -> trajectory.
/// @throw std::invalid_argument if dim is 0 or data.size() is not a multiple of dim.
StateTrajectory fromMsg(const treward::Trajectory& msg);

}  // namespace treward::msgconv
