// proposer_node: planning for the learned preferences (proposer_ros.h).
#include <ros/ros.h>

#include "coactive_planner/planner_server.h"
#include "coactive_proposer/proposer_ros.h"
#include "coactive_ros/names.h"
#include "coactive_ros/ros_params.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, coactive::proposer_names::kNodeName);
  ros::NodeHandle nh, private_nh("~");
  coactive::routeOmplLoggingToRosconsole();
  coactive::Result<coactive::PlannerNodeConfig> config = coactive::loadPlannerNodeConfig(nh, private_nh);
  coactive::ProposerSettings settings;
  coactive::Status status = config.status();
  if (status.ok()) status = coactive::ros_params::readInt(private_nh, "max_seeds", 1, 64, &settings.max_seeds);
  if (status.ok()) {
    status = coactive::ros_params::readDouble(private_nh, "default_time_budget", 0.01, settings.max_time_budget,
                                              &settings.default_time_budget);
  }
  if (status.ok()) {
    status = coactive::ros_params::readInt(private_nh, "iterations_per_call", 0, 10000, &settings.iterations_per_call);
  }
  coactive::Result<coactive::RobotModel> model =
      status.ok() ? coactive::RobotModel::fromUrdf(config->robot_description, config->base_link, config->tip_link,
                                                   config->model_options)
                  : coactive::Result<coactive::RobotModel>(status);
  coactive::Result<coactive::Planner> planner = model.ok() ? coactive::Planner::create(model.value(), config->planner)
                                                           : coactive::Result<coactive::Planner>(model.status());
  if (!planner.ok()) {
    ROS_FATAL_NAMED("coactive.proposer.node", "%s", planner.status().toString().c_str());
    return 1;
  }
  coactive::ProposerRos proposer(nh, private_nh, std::move(planner).value(), settings);
  ROS_INFO_NAMED("coactive.proposer.node", "proposing for %s -> %s", config->base_link.c_str(),
                 config->tip_link.c_str());
  ros::spin();
  return 0;
}
