#pragma once
// ROS glue of planner_node: its settings from parameters, OMPL's console routed into rosconsole, and the three
// services as thin wrappers that convert coactive_msgs to core types, call the Planner and fill the status.
//
// Threading: callbacks run on an AsyncSpinner with ~service_threads threads, so a long sampling or correction never
// blocks the other services; the Planner they call is immutable and re-entrant, and each sample call runs its own
// worker threads (~threads). Every call is bounded by a wall-clock deadline (planner.h).

#include <coactive_msgs/CompleteTrajectory.h>
#include <coactive_msgs/CorrectWaypoint.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <ros/ros.h>

#include <memory>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_planner/planner.h"
#include "coactive_planner/robot_model.h"

namespace coactive {

/// Everything planner_node reads at start.
struct PlannerNodeConfig {
  std::string robot_description;  ///< URDF text
  std::string base_link;
  std::string tip_link;
  RobotModelOptions model_options;
  PlannerSettings planner;
  int service_threads = 4;  ///< AsyncSpinner threads: one slow call never blocks the others
  /// Requests above this many bytes are refused before they are decoded (bounded_service.h).
  std::size_t max_request_bytes = 64u << 20;
};

/// The robot config (launch/robot.launch loads a config YAML into the global `robot_config` namespace; the keys of
/// loadRobotConfig in robot_model.h), resolved in `nh`, added to `options`; absent keys change nothing. Every node
/// that builds a RobotModel of the robot (planner_node, the simulated Baxter, the demo user) reads it, so they agree
/// on limits, arm links and the joints outside the chain. kInvalidArgument naming the resolved key.
Status readRobotConfig(const ros::NodeHandle& nh, RobotModelOptions* options);

/// Reads `robot_description` (resolved in `nh`) and the private parameters of names.h from `private_nh`.
/// Missing required keys, wrong types and out-of-range values are kInvalidArgument naming the resolved key.
Result<PlannerNodeConfig> loadPlannerNodeConfig(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

/// Sends OMPL's messages to rosconsole (logger ros.coactive_planner.ompl); OMPL debug and info become DEBUG.
void routeOmplLoggingToRosconsole();

/// Builds the robot model and the planner and advertises the services on `private_nh` for as long as it lives.
class PlannerServer {
 public:
  /// kInvalidArgument for a robot description that is not URDF, kUnknownLink for a base or tip link it lacks.
  static Result<std::unique_ptr<PlannerServer>> create(ros::NodeHandle private_nh, const PlannerNodeConfig& config);

  bool sampleTrajectories(coactive_msgs::SampleTrajectories::Request& req,
                          coactive_msgs::SampleTrajectories::Response& res);
  bool completeTrajectory(coactive_msgs::CompleteTrajectory::Request& req,
                          coactive_msgs::CompleteTrajectory::Response& res);
  bool correctWaypoint(coactive_msgs::CorrectWaypoint::Request& req, coactive_msgs::CorrectWaypoint::Response& res);

  const Planner& planner() const { return planner_; }

 private:
  PlannerServer(ros::NodeHandle private_nh, Planner planner, std::size_t max_request_bytes);

  ros::NodeHandle nh_;
  Planner planner_;
  std::size_t max_request_bytes_;
  std::vector<ros::ServiceServer> servers_;
};

}  // namespace coactive
