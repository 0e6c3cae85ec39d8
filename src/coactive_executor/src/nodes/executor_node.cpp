// executor_node: executes accepted trajectories through a FollowJointTrajectory action (executor_ros.h).
#include <ros/ros.h>

#include "coactive_executor/executor_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "coactive_executor");
  ros::NodeHandle nh, private_nh("~");
  coactive::Result<coactive::ExecutorSettings> settings = coactive::loadExecutorSettings(nh, private_nh);
  if (!settings.ok()) {
    ROS_FATAL_NAMED("coactive.executor.node", "%s", settings.status().toString().c_str());
    return 1;
  }
  coactive::ExecutorRos executor(nh, private_nh, settings.value());
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
