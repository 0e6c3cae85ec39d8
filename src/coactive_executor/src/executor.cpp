#include "coactive_executor/executor.h"

#include <cmath>
#include <set>

namespace coactive {
namespace {

Status invalid(const std::string& message) { return Status::error(StatusCode::kInvalidArgument, message); }

Status checkTolerances(const std::map<std::string, double>& tolerances, const std::string& field,
                       const std::set<std::string>& joints) {
  for (const auto& [joint, value] : tolerances) {
    if (!std::isfinite(value) || value < 0.0) return invalid(field + "." + joint + " must be finite and >= 0");
    if (!joints.empty() && !joints.count(joint)) {
      return invalid(field + "." + joint + ": the controller has no joint '" + joint + "'");
    }
  }
  return Status::success();
}

}  // namespace

Status ExecutorSettings::validate() const {
  if (action.empty()) return invalid("action must not be empty");
  const std::set<std::string> joints(controller_joints.begin(), controller_joints.end());
  if (joints.size() != controller_joints.size()) return invalid("controller_joints names a joint twice");
  if (!std::isfinite(goal_time_tolerance) || goal_time_tolerance < 0.0) {
    return invalid("goal_time_tolerance must be finite and >= 0");
  }
  if (!std::isfinite(server_timeout) || server_timeout <= 0.0) return invalid("server_timeout must be positive");
  if (!std::isfinite(min_correction) || min_correction <= 0.0) return invalid("min_correction must be positive");
  if (Status s = checkTolerances(path_tolerance, "path_tolerance", joints); !s.ok()) return s;
  return checkTolerances(goal_tolerance, "goal_tolerance", joints);
}

Result<std::vector<std::string>> controllerJointNames(const std::vector<std::string>& trajectory_joints,
                                                      const ExecutorSettings& settings) {
  std::vector<std::string> names;
  names.reserve(trajectory_joints.size());
  for (const std::string& joint : trajectory_joints) {
    const auto mapped = settings.joint_name_map.find(joint);
    names.push_back(mapped == settings.joint_name_map.end() ? joint : mapped->second);
  }
  if (settings.controller_joints.empty()) return names;
  const std::set<std::string> controller(settings.controller_joints.begin(), settings.controller_joints.end());
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!controller.count(names[i])) {
      return Status::error(StatusCode::kUnknownJoint, "trajectory joint '" + trajectory_joints[i] +
                                                          "' (controller name '" + names[i] +
                                                          "') is not a joint of the controller");
    }
    if (!seen.insert(names[i]).second) {
      return Status::error(StatusCode::kInvalidArgument, "controller joint '" + names[i] + "' is named twice");
    }
  }
  std::string missing;
  for (const std::string& joint : settings.controller_joints) {
    if (!seen.count(joint)) missing += (missing.empty() ? "" : ", ") + joint;
  }
  if (!missing.empty()) {
    return Status::error(StatusCode::kWrongJointCount, "the trajectory leaves out the controller's joints " + missing);
  }
  return names;
}

Result<Trajectory> scaledForSpeed(const Trajectory& trajectory, double speed) {
  if (speed == 0.0) speed = 1.0;
  if (!std::isfinite(speed) || speed <= 0.0 || speed > 10.0) return invalid("speed must be in (0, 10] (0 means 1)");
  if (trajectory.waypoints.size() < 2 || !(trajectory.waypoints.back().time > 0.0)) {
    return Status::error(StatusCode::kInvalidTrajectory, "trajectory '" + trajectory.id + "' has no timing");
  }
  Trajectory scaled = trajectory;
  for (Waypoint& w : scaled.waypoints) {
    w.time /= speed;
    if (w.velocities.size() > 0) w.velocities *= speed;
    if (w.accelerations.size() > 0) w.accelerations *= speed * speed;
  }
  return scaled;
}

}  // namespace coactive
