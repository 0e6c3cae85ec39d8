// executor_node: executes accepted trajectories through a FollowJointTrajectory action (executor_ros.h).
#include <ros/ros.h>

#include "coactive_executor/executor_ros.h"
#include "coactive_planner/planner_server.h"

namespace {

/// The chain's model when ~base_link and ~tip_link are set (robot_description and the robot config as the planner
/// reads them); nullopt without them; the status says what is wrong.
coactive::Result<std::optional<coactive::RobotModel>> loadModel(const ros::NodeHandle& nh,
                                                                const ros::NodeHandle& private_nh) {
  std::string base, tip, urdf;
  private_nh.param<std::string>("base_link", base, "");
  private_nh.param<std::string>("tip_link", tip, "");
  if (base.empty() && tip.empty()) return std::optional<coactive::RobotModel>();
  if (!nh.getParam("robot_description", urdf)) {
    return coactive::Status::error(coactive::StatusCode::kInvalidArgument,
                                   "~base_link and ~tip_link are set but robot_description is missing");
  }
  coactive::RobotModelOptions options;
  if (coactive::Status config = coactive::readRobotConfig(nh, &options); !config.ok()) return config;
  coactive::Result<coactive::RobotModel> model = coactive::RobotModel::fromUrdf(urdf, base, tip, options);
  if (!model.ok()) return model.status();
  return std::optional<coactive::RobotModel>(std::move(model).value());
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "coactive_executor");
  ros::NodeHandle nh, private_nh("~");
  coactive::Result<coactive::ExecutorSettings> settings = coactive::loadExecutorSettings(nh, private_nh);
  coactive::Result<std::optional<coactive::RobotModel>> model =
      settings.ok() ? loadModel(nh, private_nh)
                    : coactive::Result<std::optional<coactive::RobotModel>>(settings.status());
  if (!model.ok()) {
    ROS_FATAL_NAMED("coactive.executor.node", "%s", model.status().toString().c_str());
    return 1;
  }
  coactive::ExecutorRos executor(nh, private_nh, settings.value(), std::move(model).value());
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
