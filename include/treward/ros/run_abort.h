#pragma once
/// @file run_abort.h
/// @brief How a step of learn.launch that fails tells irl_learner, so the run's status.yaml
///        says why the launch ended (roslaunch itself always exits 0).
#include <string>

#include <ros/node_handle.h>

namespace treward::rosio {

/// @brief Report a failed step to the learner's `abort_run` service (treward/AbortRun).
///
/// The service is the node's private parameter `abort_service` (resolved in @p nh's namespace;
/// learn.launch sets it to `irl_learner/abort_run`; empty or unset = nobody to tell, nothing is
/// done). Waits at most @p wait_s for the service (the learner may still be starting); does
/// nothing while ROS is shutting down (a Ctrl-C is a stop, not a failure). Never throws: a
/// report that cannot be delivered is a WARN.
/// @param source the reporting node's name, e.g. "demo_replayer"
/// @param reason what failed (the node's own error message)
/// @return true when the learner accepted the report (it marked the run failed)
bool reportRunFailure(ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& source,
                      const std::string& reason, double wait_s = 10.0);

}  // namespace treward::rosio
