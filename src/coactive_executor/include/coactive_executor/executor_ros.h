#pragma once
// executor_node's ROS side: the robot interface the marker server and the demo drive (coactive_ros/names.h
// robot_names: ~execute_trajectory, latched ~state; plus ~cancel, std_srvs/Trigger) served by forwarding to a
// control_msgs/FollowJointTrajectory action server — a real Baxter's joint trajectory action server, a PR2 arm
// controller, any ros_control joint_trajectory_controller, or the simulated Baxter's.
//
// An accepted ExecuteTrajectory becomes one goal (joint names mapped, times scaled by the speed, velocities and
// accelerations consistent with them, the configured tolerances); a new request preempts the running goal (its
// state ends ABORTED "replaced by a new request"). The action's feedback sets ~state EXECUTING with the actual
// positions and the progress; its result sets FINISHED (SUCCEEDED) or ABORTED with the controller's error code and
// string in last_status (aborted, rejected or preempted). A request is refused, nothing sent, when its joints do not
// match the controller's or the action server is not there.
// Threading: callbacks may run on several spinner threads; one mutex guards the goal and the state.

#include <actionlib/client/simple_action_client.h>
#include <coactive_msgs/ExecuteTrajectory.h>
#include <coactive_msgs/ExecutionState.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <memory>
#include <mutex>

#include "coactive_executor/executor.h"

namespace coactive {

/// The keys action (string), controller_joints (list), joint_name_map (dict), goal_time_tolerance (s),
/// path_tolerance / goal_tolerance (dict joint: position) and server_timeout (s): first from the robot config's
/// `executor` section (the global robot_config/executor, resolved in `nh`), then the node's private parameters,
/// which override. kInvalidArgument naming the key.
Result<ExecutorSettings> loadExecutorSettings(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

class ExecutorRos {
 public:
  using Client = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;

  /// `settings` must validate. The action client connects in the background.
  ExecutorRos(ros::NodeHandle nh, ros::NodeHandle private_nh, ExecutorSettings settings);

 private:
  bool onExecute(coactive_msgs::ExecuteTrajectory::Request& req, coactive_msgs::ExecuteTrajectory::Response& res);
  bool onCancel(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void onFeedback(std::uint32_t execution, const control_msgs::FollowJointTrajectoryFeedbackConstPtr& feedback);
  void onDone(std::uint32_t execution, const actionlib::SimpleClientGoalState& state,
              const control_msgs::FollowJointTrajectoryResultConstPtr& result);
  /// Builds the goal; the status says why not.
  Result<control_msgs::FollowJointTrajectoryGoal> makeGoal(const coactive_msgs::ExecuteTrajectory::Request& req);
  void publishLocked();

  ros::NodeHandle nh_, private_nh_;
  ExecutorSettings settings_;
  std::unique_ptr<Client> client_;
  ros::ServiceServer execute_server_, cancel_server_;
  ros::Publisher state_pub_, trajectory_pub_;
  std::mutex mutex_;
  coactive_msgs::ExecutionState state_;
  double duration_ = 0.0;  ///< s, of the running goal
  std::uint32_t next_execution_ = 1;
};

}  // namespace coactive
