// planner_node: serves sample_trajectories, complete_trajectory and correct_waypoint (names.h) for the chain
// ~base_link -> ~tip_link of robot_description. Exits non-zero with a ROS_FATAL naming what is wrong at start.
#include <ros/ros.h>

#include "coactive_planner/names.h"
#include "coactive_planner/planner_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, coactive::planner_names::kNodeName);
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  coactive::routeOmplLoggingToRosconsole();
  coactive::Result<coactive::PlannerNodeConfig> config = coactive::loadPlannerNodeConfig(nh, private_nh);
  if (!config.ok()) {
    ROS_FATAL_STREAM_NAMED("coactive.planner.server", "planner_node cannot start: " << config.status().toString());
    return 1;
  }
  auto server = coactive::PlannerServer::create(private_nh, config.value());
  if (!server.ok()) {
    ROS_FATAL_STREAM_NAMED("coactive.planner.server", "planner_node cannot start: " << server.status().toString());
    return 1;
  }
  ros::AsyncSpinner spinner(config->service_threads);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
