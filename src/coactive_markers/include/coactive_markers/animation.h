#pragma once
// Playback of a trajectory for display: interpolated joint positions and held-object pose at a time, looping, and
// the positions of the robot's joints outside the trajectory (robot_state_publisher needs every movable joint).
// ROS-free (Eigen, urdfdom); pure functions, safe from any thread.

#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "coactive_core/trajectory.h"

namespace coactive {
namespace markers {

struct TrajectorySample {
  Eigen::VectorXd positions;                                 ///< joint positions, trajectory joint order
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();  ///< held object's centre
};

/// The trajectory at `time` seconds from its start (clamped to [0, duration]): joint positions interpolated linearly,
/// the object pose by lerp and slerp between the neighbouring waypoints. A trajectory without times (all zero) is
/// played at 0.1 s per waypoint. Requires at least one waypoint.
TrajectorySample sampleTrajectory(const Trajectory& trajectory, double time);

/// Playback duration of sampleTrajectory's time axis (duration, or 0.1 s per segment when untimed).
double playbackDuration(const Trajectory& trajectory);

/// Playback time for `elapsed` seconds of looping: play `duration`, hold the end for `pause`, start again.
double loopedTime(double elapsed, double duration, double pause);

/// Every movable (non-fixed, non-mimic) URDF joint not in `trajectory_joints`, at `overrides[name]` when given,
/// otherwise at 0 clamped into the joint's limits. Sorted by name.
std::vector<std::pair<std::string, double>> heldJointPositions(const urdf::ModelInterface& model,
                                                               const std::vector<std::string>& trajectory_joints,
                                                               const std::map<std::string, double>& overrides);

}  // namespace markers
}  // namespace coactive
