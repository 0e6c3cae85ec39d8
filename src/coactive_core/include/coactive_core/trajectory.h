#pragma once
// An annotated candidate trajectory: timed joint path plus the forward-kinematics quantities per waypoint.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace coactive {

struct Waypoint {
  double time = 0.0;          ///< seconds from start
  Eigen::VectorXd positions;  ///< joint positions, chain order
  /// rad/s and rad/s^2 per joint, chain order, as the planner's timing set them (empty when not known, e.g. a
  /// trajectory read back from a cache that keeps positions and times only).
  Eigen::VectorXd velocities;
  Eigen::VectorXd accelerations;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();    ///< tip link pose in the scene frame
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();  ///< held object's centre in the scene frame
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();
  Eigen::Vector3d elbow = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
};

struct Trajectory {
  std::string id;
  std::string scene_id;
  std::string generator;
  std::vector<std::string> joint_names;
  std::vector<Waypoint> waypoints;

  std::size_t size() const { return waypoints.size(); }
  double duration() const { return waypoints.empty() ? 0.0 : waypoints.back().time; }
};

/// A proposal for the learned preferences (Planner::propose) has its seed's id followed by this.
constexpr char kProposalIdSuffix[] = "_p";

/// Joint-space path length (sum of Euclidean joint steps).
double jointPathLength(const Trajectory& trajectory);
/// Cartesian path length of the held object's centre.
double objectPathLength(const Trajectory& trajectory);

}  // namespace coactive
