#pragma once
// Planner's private state, shared by planner.cpp (validation, sampling, completion) and planner_correction.cpp
// (corrections). Immutable after Planner::create().

#include <memory>
#include <string>
#include <vector>

#include "coactive_planner/deformation.h"
#include "coactive_planner/path_tools.h"
#include "coactive_planner/planner.h"

namespace coactive {

struct Planner::Impl {
  Impl(const RobotModel& robot, const PlannerSettings& planner_settings) : model(robot), settings(planner_settings) {}

  RobotModel model;
  PlannerSettings settings;
  std::shared_ptr<const DisabledPairs> disabled;
  std::shared_ptr<const TrajectorySampler> sampler;

  /// order[i] = index in `names` of chain joint i; `names` must be a permutation of the chain's joints.
  Result<std::vector<int>> chainOrder(const std::vector<std::string>& names, const std::string& where) const;
  static Eigen::VectorXd reorder(const Eigen::VectorXd& q, const std::vector<int>& order);
  /// kStartOutOfLimits / kStartInCollision for the prepared scene's start.
  Status startProblem(const Scene& scene) const;
  /// A path in chain order from a trajectory whose joint names may be any permutation of the chain's.
  Result<JointPath> chainPath(const Trajectory& trajectory, const std::string& where) const;
  /// kInvalidTrajectory when `path` leaves the limits or collides in `world` (the message says where).
  Status checkGiven(CollisionWorld& world, const JointPath& path, const std::string& what) const;

  /// The chain path of a trajectory to correct, after its size, id and scene checks.
  Result<JointPath> correctionInput(const Scene& scene, const Trajectory& trajectory) const;
  /// The first valid candidate within the smoothness bound, in the order of correct()'s contract (the trajectory
  /// holds the joint path only; the caller times and annotates it). `replan` false: the deformation and its narrower
  /// spans only, no replanned segments.
  Result<CorrectionResult> searchCorrection(CollisionWorld& world, const JointPath& path,
                                            std::vector<DeformationTarget> targets, std::size_t first, std::size_t last,
                                            double budget, bool replan = true) const;
  /// The chain configuration of one correction target: given joint positions (checked) or IK of a tool pose
  /// seeded with waypoint `target.waypoint` of `path`.
  Result<Eigen::VectorXd> targetConfiguration(CollisionWorld& world, const JointPath& path,
                                              const WaypointTarget& target) const;
  /// For a target targetConfiguration refused (it collides, is out of reach or out of the limits): the
  /// configuration of a tenth of the way (1-9) from the shown waypoint towards it that is valid
  /// (tool poses interpolated, orientation by slerp; joint positions linearly), with `*tenths` set to it; the
  /// refusal when none is found. The tenth is found by bisection between the shown waypoint (valid) and the refused
  /// target, so it is the largest valid tenth when validity ends once along the way (a push into one obstacle, or
  /// beyond the reach) — four tries instead of up to nine, each an IK search with restarts.
  Result<Eigen::VectorXd> partialTargetConfiguration(CollisionWorld& world, const JointPath& path,
                                                     const WaypointTarget& target, const Status& refusal,
                                                     int* tenths) const;
};

/// "a, b, c".
std::string joinNames(const std::vector<std::string>& names);
/// "(x, y, z)" with millimetre precision.
std::string vectorText(const Eigen::Vector3d& v);

}  // namespace coactive
