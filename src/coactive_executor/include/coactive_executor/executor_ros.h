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
//
// Physical corrections (with ~held_topic): while the held topic is true during an execution, the goal is cancelled
// (the arm stops; the person moves it: gravity compensation on a real robot, the simulated Baxter's admittance) and
// the joint states are recorded (state HELD). On release the demonstration becomes a correction of the trajectory
// being executed (correction_recorder.h: the demonstrated stretch replaces the stretch it corresponds to, through
// the planner's correct_waypoint deformation and validation; state VALIDATING), a ZERO_G feedback for the
// request's profile goes to the learner, and the robot finishes along the corrected trajectory from where it was let
// go (state EXECUTING again, same execution id; `corrected`, `corrections` and `weight_version` in the state, as the
// simulated Baxter reports them, so the marker server takes the correction up). When the planner refuses the
// correction, or the arm hardly moved, the robot goes back onto the trajectory at the waypoint ahead and finishes it;
// last_status says why.
// With a robot model (the node's ~base_link and ~tip_link, robot_description and the robot config), the state
// carries the tool pose and the waypoint ahead, and while the arm is held the rest of the motion as the correction
// would deform it is shown on ~trajectory (the deformation of the demonstration so far, a few times a second).
// Threading: callbacks may run on several spinner threads; one mutex guards the goal, the recorder and the state.
// The action client is never called with that mutex held: its feedback and result callbacks (on the client's own
// thread, under its internal lock) take the mutex, so sending or cancelling a goal while holding it deadlocked the
// node (and the marker server waiting on ~execute). A second mutex, never taken by those callbacks, keeps the calls
// to the action client in the order their decisions were made.
// The planner and learner calls on release are made without it.

#include <actionlib/client/simple_action_client.h>
#include <coactive_msgs/ExecuteTrajectory.h>
#include <coactive_msgs/ExecutionState.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Trigger.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_executor/correction_recorder.h"
#include "coactive_executor/executor.h"
#include "coactive_planner/robot_model.h"
#include "coactive_ros/service_client.h"

namespace coactive {

/// The keys action (string), controller_joints (list), joint_name_map (dict), goal_time_tolerance (s),
/// path_tolerance / goal_tolerance (dict joint: position), server_timeout (s), held_topic, joint_states_topic and
/// min_correction (rad): first from the robot config's
/// `executor` section (the global robot_config/executor, resolved in `nh`), then the node's private parameters,
/// which override. kInvalidArgument naming the key.
Result<ExecutorSettings> loadExecutorSettings(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

class ExecutorRos {
 public:
  using Client = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;

  /// `settings` must validate; `model` (optional) of the chain the trajectories are for. The action client connects
  /// in the background.
  ExecutorRos(ros::NodeHandle nh, ros::NodeHandle private_nh, ExecutorSettings settings,
              std::optional<RobotModel> model = std::nullopt);

 private:
  bool onExecute(coactive_msgs::ExecuteTrajectory::Request& req, coactive_msgs::ExecuteTrajectory::Response& res);
  bool onCancel(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void onFeedback(std::uint32_t execution, const control_msgs::FollowJointTrajectoryFeedbackConstPtr& feedback);
  void onDone(std::uint32_t execution, const actionlib::SimpleClientGoalState& state,
              const control_msgs::FollowJointTrajectoryResultConstPtr& result);
  void onHeld(const std_msgs::BoolConstPtr& msg);
  void onJointState(const sensor_msgs::JointStateConstPtr& msg);
  /// The release: the correction, the feedback, the rest of the motion. Called without the mutex.
  void release(std::uint32_t execution);
  /// The goal of `trajectory` (chain joints, unscaled times) at `speed`; the status says why not.
  Result<control_msgs::FollowJointTrajectoryGoal> makeGoal(const Trajectory& trajectory, double speed);
  /// Sends `goal` to the controller; its feedback and result reach onFeedback / onDone for `execution`.
  void sendGoal(const control_msgs::FollowJointTrajectoryGoal& goal, std::uint32_t execution);
  /// The goal that sends `trajectory` from waypoint `from` on (times rebased so that waypoint `from` is at `lead` s)
  /// for the current execution, with the mutex held (the caller sends it once the mutex is released).
  Result<control_msgs::FollowJointTrajectoryGoal> restGoalLocked(const Trajectory& trajectory, std::size_t from,
                                                                 double lead);
  void publishLocked();
  /// The deformation of the demonstration so far on ~trajectory, at most every 0.2 s (with a model).
  void previewLocked();
  /// The arm's tool position by forward kinematics for the recorder (empty without a robot model).
  WristPosition wristPosition() const;

  ros::NodeHandle nh_, private_nh_;
  ExecutorSettings settings_;
  std::unique_ptr<Client> client_;
  ros::ServiceServer execute_server_, cancel_server_;
  ros::Publisher state_pub_, trajectory_pub_;
  std::mutex client_mutex_;  ///< held across a decision and its action-client call; taken before mutex_
  std::mutex mutex_;
  coactive_msgs::ExecutionState state_;
  double duration_ = 0.0;  ///< s, of the trajectory being executed at its speed
  std::uint32_t next_execution_ = 1;

  // What the recorder needs of the execution in progress.
  RosServices services_;  ///< the planner's correct_waypoint and the learner's feedback
  ros::Subscriber held_sub_, joints_sub_;
  std::optional<Scene> scene_;       ///< of the execution; unset when its scene or trajectory did not convert
  std::optional<Trajectory> shown_;  ///< the trajectory being executed (after accepted corrections)
  std::string profile_;
  double speed_ = 1.0;
  double goal_offset_ = 0.0;                   ///< s along shown_ (unscaled) where the running goal's time 0 lies
  double taken_at_ = 0.0;                      ///< s along shown_ (unscaled) where the arm was taken
  std::vector<std::string> controller_names_;  ///< the controller's name of each chain joint, chain order
  Eigen::VectorXd latest_;                     ///< the arm's latest configuration from the joint states, chain order
  bool held_ = false;
  CorrectionRecorder recorder_;
  std::optional<RobotModel> model_;
  ros::WallTime last_preview_;
};

}  // namespace coactive
