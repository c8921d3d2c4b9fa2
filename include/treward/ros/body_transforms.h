#pragma once
/// @file body_transforms.h
/// @brief MuJoCo body poses as tf2 transforms (world -> body), shared by the sim node and the
///        demo recorder.
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <mujoco/mujoco.h>
#include <ros/time.h>

namespace treward::rosio {

/// @brief tf frame name of every body (index = body id): the body's name, or
///        "<parent frame>_child<k>" for an unnamed body; body 0 is @p world_frame.
std::vector<std::string> bodyFrameNames(const mjModel* m, const std::string& world_frame = "world");

/// @brief One transform per body (bodies 1..nbody-1), parent @p world_frame, from data.xpos and
///        data.xquat (world coordinates), stamped @p stamp.
void bodyTransforms(const mjModel* m, const mjData* d, const std::vector<std::string>& frames,
                    const ros::Time& stamp, std::vector<geometry_msgs::TransformStamped>& out);

}  // namespace treward::rosio
