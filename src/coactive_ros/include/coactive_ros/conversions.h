#pragma once
// Glue between coactive_msgs and the ROS-free core types. Used by every node of the stack.
// fromMsg validates what the message types cannot (enum values, array lengths, finite numbers) and
// names the field at fault; toMsg never fails.

#include <coactive_msgs/CorrectWaypoint.h>
#include <coactive_msgs/Scene.h>
#include <coactive_msgs/Status.h>
#include <coactive_msgs/Trajectory.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <trajectory_msgs/JointTrajectory.h>

#include "coactive_core/scene.h"
#include "coactive_core/services.h"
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

/// A finite pose with a unit quaternion (within 1e-3); `field` names it in the messages (kNonFinite,
/// kInvalidArgument).
Result<Eigen::Isometry3d> unitPoseFromMsg(const geometry_msgs::Pose& pose, const std::string& field);

/// The targets, span and budget of a CorrectWaypoint request (waypoint_indices, or waypoint_index when empty):
/// a known mode, one tool pose per index (TOOL_POSE) or dof values per index (JOINT_POSITIONS; dof from the
/// length, which must divide evenly), finite unit poses. The trajectory and scene are converted separately.
Result<CorrectionRequest> correctionRequestFromMsg(const coactive_msgs::CorrectWaypoint::Request& msg);
/// The request fields for `request` (every target must have the same mode; JOINT_POSITIONS when the first has).
void toMsg(const CorrectionRequest& request, coactive_msgs::CorrectWaypoint::Request* msg);
/// The response fields for a successful correction.
void toMsg(const CorrectionResult& result, coactive_msgs::CorrectWaypoint::Response* msg);
/// The correction of a response whose status is OK.
Result<CorrectionResult> correctionResultFromMsg(const coactive_msgs::CorrectWaypoint::Response& msg);

}  // namespace conversions
}  // namespace coactive
