#pragma once
// Glue between coactive_msgs and the ROS-free core types. Used by every node of the stack.
// fromMsg validates what the message types cannot (enum values, array lengths, finite numbers) and
// names the field at fault; toMsg never fails.

#include <coactive_msgs/Scene.h>
#include <coactive_msgs/Status.h>
#include <coactive_msgs/Trajectory.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <trajectory_msgs/JointTrajectory.h>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"

namespace coactive {
namespace conversions {

Eigen::Isometry3d fromMsg(const geometry_msgs::Pose& pose);
geometry_msgs::Pose toMsg(const Eigen::Isometry3d& pose);
geometry_msgs::Point toPointMsg(const Eigen::Vector3d& point);

Result<Scene> sceneFromMsg(const coactive_msgs::Scene& msg);
coactive_msgs::Scene toMsg(const Scene& scene);

/// Checks that every per-waypoint array has one entry per joint_trajectory point and every number is finite.
Result<Trajectory> trajectoryFromMsg(const coactive_msgs::Trajectory& msg);
coactive_msgs::Trajectory toMsg(const Trajectory& trajectory);

/// Joint names and positions only (times are kept); annotations stay default. For CompleteTrajectory requests.
Result<Trajectory> jointPathFromMsg(const trajectory_msgs::JointTrajectory& msg);

coactive_msgs::Status toMsg(const Status& status);
Status fromMsg(const coactive_msgs::Status& msg);

}  // namespace conversions
}  // namespace coactive
