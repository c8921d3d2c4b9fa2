#include "treward/ros/run_abort.h"

#include <exception>

#include <ros/ros.h>
#include <treward/AbortRun.h>

namespace treward::rosio {

bool reportRunFailure(ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& source,
                      const std::string& reason, double wait_s) {
  try {
    std::string service;
    if (!pnh.getParam("abort_service", service) || service.empty() || !ros::ok()) return false;
    service = nh.resolveName(service);
    if (!ros::service::waitForService(service, ros::Duration(wait_s))) {
      if (ros::ok())
        ROS_WARN("%s: could not report the failure to %s (not there within %.0f s): the run's "
                 "status.yaml may not say why the launch ended",
                 source.c_str(), service.c_str(), wait_s);
      return false;
    }
    treward::AbortRun srv;
    srv.request.source = source;
    srv.request.reason = reason;
    if (!ros::service::call(service, srv)) {
      ROS_WARN("%s: the call of %s failed: the run's status.yaml may not say why the launch ended",
               source.c_str(), service.c_str());
      return false;
    }
    if (!srv.response.accepted)
      ROS_INFO("%s: %s did not record the failure: %s", source.c_str(), service.c_str(),
               srv.response.message.c_str());
    return srv.response.accepted;
  } catch (const std::exception& e) {
    ROS_WARN("%s: could not report the failure: %s", source.c_str(), e.what());
    return false;
  }
}

}  // namespace treward::rosio
