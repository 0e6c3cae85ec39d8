#pragma once
// Joint paths to trajectories: resampling, time parameterisation from the URDF velocity limits, forward-kinematics
// annotation, and dense validation (limits, collisions between waypoints). ROS-free; free functions, thread-safe
// as long as each thread passes its own CollisionWorld.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/robot_model.h"

namespace coactive {

/// Joint configurations in chain order, joined by straight joint-space segments.
using JointPath = std::vector<Eigen::VectorXd>;

/// Resamples a polyline to exactly `count` >= 2 waypoints with the same first and last configuration. When the
/// path has at most `count` distinct vertices every vertex is kept and the extra waypoints are spread over the
/// segments in proportion to their length, so the geometry is unchanged. Otherwise waypoints are placed at equal
/// joint-space (Euclidean) arc length, which cuts corners: validate the result again.
JointPath resamplePath(const JointPath& path, int count);

/// Inserts configurations so that consecutive ones differ by at most `max_step` in every joint.
JointPath densifyPath(const JointPath& path, double max_step);

/// Mean over waypoints of the Euclidean joint distance; the paths must have the same length.
double meanJointDistance(const JointPath& a, const JointPath& b);

/// Sets waypoint times, velocities and accelerations within velocity_scaling times each joint's velocity AND
/// acceleration limit (JointLimits; the acceleration limits come from the robot's limits file). The path is a
/// sequence of straight joint-space segments; segment k's velocity is dq_k / dt_k, a waypoint's velocity the mean
/// of its two segments' (zero at the start and the goal, where the arm rests), its acceleration
/// 2 (v_k - v_{k-1}) / (dt_{k-1} + dt_k) (from and to rest at the ends). Segments start as short as the velocity
/// limits allow (at least `min_segment_time`, so times strictly increase); wherever a waypoint's acceleration is
/// too high, its two segments are stretched by the square root of the excess (which divides that acceleration by
/// exactly the excess), until every waypoint is within its limits (after 100 sweeps, all segments are stretched
/// together by what is still missing). Deterministic.
void timeParameterize(const RobotModel& model, double velocity_scaling, Trajectory* trajectory,
                      double min_segment_time = 0.01);

/// Fills every waypoint's tool pose, held-object pose and shoulder/elbow/wrist positions from its positions.
void annotate(const RobotModel& model, const HeldObject& held, Trajectory* trajectory);

/// A timed, annotated trajectory for `scene` through `path` (joint names in chain order, scene_id = scene.id).
Trajectory makeTrajectory(const RobotModel& model, const Scene& scene, const JointPath& path, double velocity_scaling);

JointPath jointPath(const Trajectory& trajectory);
/// The inverse of jointPath: waypoints with positions only (untimed, unannotated), for Planner::complete or a caller
/// that times and annotates them.
Trajectory untimedTrajectory(const std::vector<std::string>& joint_names, const JointPath& path);

/// Outcome of a dense path check.
struct PathCheck {
  StatusCode code = StatusCode::kOk;  ///< kOk, kLimitsViolated or kInCollision
  int first_invalid = -1;             ///< waypoint index, or start index of the colliding segment
  Contact contact;                    ///< the colliding pair when code == kInCollision
  std::string message;

  bool ok() const { return code == StatusCode::kOk; }
};

/// Every waypoint must be within the joint limits (checked first, for all waypoints: kLimitsViolated at the first
/// one outside), then the first waypoint and every straight segment to the next waypoint must be collision-free
/// at `resolution` (max joint step, rad): kInCollision at the first colliding segment's start index.
PathCheck checkPath(CollisionWorld& world, const JointPath& path, double resolution);

/// checkPath plus velocity limits: no joint may exceed its URDF velocity between consecutive waypoint times.
PathCheck checkTrajectory(CollisionWorld& world, const Trajectory& trajectory, double resolution);

}  // namespace coactive
