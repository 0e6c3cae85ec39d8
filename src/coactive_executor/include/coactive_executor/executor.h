#pragma once
// Executing an accepted trajectory on a real (or simulated) arm through its control_msgs/FollowJointTrajectory
// action server: the settings that come from the robot config, the joint-name mapping and the checks done before a
// goal is sent. ROS-free; the action client and the services are in executor_ros.h.
// Thread safety: value types and pure functions.

#include <map>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"

namespace coactive {

struct ExecutorSettings {
  /// The action's name, e.g. Baxter's "/robot/limb/right/follow_joint_trajectory" or a ros_control
  /// joint_trajectory_controller's "/arm_controller/follow_joint_trajectory".
  std::string action = "follow_joint_trajectory";
  /// The joints the controller drives, in its order (empty: whatever the trajectory names, after the mapping).
  std::vector<std::string> controller_joints;
  /// Planning-chain joint name -> the controller's name for it, where they differ (e.g. a prefix).
  std::map<std::string, std::string> joint_name_map;
  double goal_time_tolerance = 0.5;  ///< s the goal may be reached late
  /// Position tolerances (rad or m) by controller joint name: along the path, and at the end. Absent: the
  /// controller's defaults.
  std::map<std::string, double> path_tolerance;
  std::map<std::string, double> goal_tolerance;
  double server_timeout = 10.0;  ///< s to wait for the action server before a goal is refused
  /// Physical corrections (correction_recorder.h): a std_msgs/Bool topic that is true while a person holds the arm
  /// (a cuff button, a foot pedal, a key; the simulated Baxter's /baxter_sim/grasp). Empty: no recorder.
  std::string held_topic;
  std::string joint_states_topic = "joint_states";  ///< sensor_msgs/JointState of the arm, controller joint names
  double min_correction = 1e-3;                     ///< rad a joint must move while held to count as a correction

  /// kInvalidArgument naming the field (an empty action, negative or non-finite tolerances, a tolerance for a joint
  /// the controller does not have, duplicate controller joints, a non-positive min_correction).
  Status validate() const;
};

/// The controller's names for the trajectory's joints (joint_name_map applied), in trajectory order. With
/// controller_joints set, every one of them must be named exactly once: otherwise kUnknownJoint naming the joint the
/// controller does not have, or kWrongJointCount naming the controller joints the trajectory leaves out.
Result<std::vector<std::string>> controllerJointNames(const std::vector<std::string>& trajectory_joints,
                                                      const ExecutorSettings& settings);

/// The trajectory played `speed` times faster (speed in (0, 10]; 0 means 1): times divided by speed, velocities
/// multiplied by it and accelerations by its square, so they stay consistent with the timing. kInvalidArgument for
/// a speed out of range, kInvalidTrajectory for a trajectory without timing.
Result<Trajectory> scaledForSpeed(const Trajectory& trajectory, double speed);

}  // namespace coactive
