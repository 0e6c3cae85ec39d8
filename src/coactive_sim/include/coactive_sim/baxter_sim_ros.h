#pragma once
// ROS wiring of the simulated Baxter (BaxterSim), the robot side only, as a real Baxter is: joint_states for every
// movable joint, the control_msgs/FollowJointTrajectory action the real Baxter's joint trajectory action server
// serves (~action), ~state (coactive_msgs/ExecutionState: phase, positions, tool pose) and ~trajectory (the goal
// being played), the grasp, wrench and wrist-target inputs, the Rviz cuff marker, and ~cuff_held (std_msgs/Bool,
// latched: true while the wrist is held, as a real cuff's state). Corrections are made by whoever drives it:
// executor_node serves the stack's robot interface (execute_trajectory) and records a physical correction while
// ~cuff_held is true (coactive_executor/correction_recorder.h).
//
// Threading: everything runs on the thread spinning the global callback queue (ros::spin): the simulation timer,
// the subscribers, the action server and the cuff marker's InteractiveMarkerServer (spin_thread = false). Cuff marker
// changes reach Rviz at applyChanges().
//
// Cuff marker (~cuff/update): pressing it (MOUSE_DOWN) takes the wrist, dragging (POSE_UPDATE) sets the wrist target,
// letting go (MOUSE_UP) releases; its menu has "hold wrist (zero-G)" and "let go" for clients without a held button.
// The grasp is held while either ~grasp says true or the cuff is pressed.
//
// FollowJointTrajectory (~action; robot.launch gives it the real name, /robot/limb/right/follow_joint_trajectory,
// from the robot config): a goal names the chain joints in any order; a first point later than 0 s starts from
// where the arm is. Feedback streams while it plays; cancelling stops the arm where it is (a hand on the cuff keeps
// it in zero-G). Let go during a goal nobody cancelled, the arm retraces its hand-guided path and the goal goes on.

#include <actionlib/server/action_server.h>
#include <coactive_msgs/ExecutionState.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <interactive_markers/interactive_marker_server.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coactive_sim/baxter_sim.h"

namespace coactive {
namespace sim {

struct BaxterSimRosSettings {
  std::string base_link;
  std::string tip_link;
  double rate = 50.0;            ///< Hz
  double wrench_timeout = 0.25;  ///< s: a wrench message acts this long (a person pushes continuously)
  std::string action;            ///< FollowJointTrajectory action name (resolved in the private namespace); empty: none
  std::vector<double> initial_positions;
  std::map<std::string, double> held_joint_positions;
  ZeroGSettings zero_g;
};

/// Reads the private parameters of baxter_sim_names.h; the Status names the parameter at fault.
Result<BaxterSimRosSettings> loadBaxterSimSettings(const ros::NodeHandle& private_nh);

class BaxterSimRos {
 public:
  using ActionServer = actionlib::ActionServer<control_msgs::FollowJointTrajectoryAction>;

  /// Builds the robot model from robot_description and the chain parameters, computes the collision filter,
  /// advertises everything. Fails (naming the parameter or link) without advertising anything.
  static Result<std::unique_ptr<BaxterSimRos>> create(ros::NodeHandle nh, ros::NodeHandle private_nh,
                                                      const BaxterSimRosSettings& settings);

 private:
  BaxterSimRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const BaxterSimRosSettings& settings, RobotModel model);

  void onGrasp(const std_msgs::BoolConstPtr& msg);
  void onWrench(const geometry_msgs::WrenchStampedConstPtr& msg);
  void onWristTarget(const geometry_msgs::PoseStampedConstPtr& msg);
  void onCuffFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback);
  void onTimer(const ros::TimerEvent& event);
  void onGoal(ActionServer::GoalHandle goal);
  void onCancelGoal(ActionServer::GoalHandle goal);
  /// The goal's trajectory in chain order; the status says why not (the goal is then rejected).
  Result<Trajectory> goalTrajectory(const control_msgs::FollowJointTrajectoryGoal& goal) const;
  /// While a goal plays: feedback, and its result once the arm finished or stopped.
  void updateGoal();
  /// Ends the goal being played (if any) as aborted, e.g. when an ExecuteTrajectory request replaces it.
  void abortGoal(const std::string& why);

  void updateHeld();
  void handleRelease();
  void publishState();
  void publishJointStates();
  void updateCuffMarker(bool full);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  BaxterSimRosSettings settings_;
  RobotModel model_;
  std::unique_ptr<BaxterSim> sim_;
  interactive_markers::InteractiveMarkerServer cuff_server_;

  ros::Subscriber grasp_sub_, wrench_sub_, target_sub_;
  ros::Publisher joint_pub_, state_pub_, trajectory_pub_, cuff_held_pub_;
  ros::Timer timer_;

  std::unique_ptr<ActionServer> action_server_;   ///< null without ~action
  std::optional<ActionServer::GoalHandle> goal_;  ///< the goal being played
  int feedback_ticks_ = 0;

  std::uint32_t execution_id_ = 0;  ///< counts the goals played
  coactive_msgs::Status last_status_;
  bool grasp_topic_held_ = false;
  bool cuff_held_ = false;
  bool held_ = false;
  ros::WallTime wrench_time_;
  ExecutionPhase published_phase_ = ExecutionPhase::kIdle;
  int cuff_ticks_ = 0;
  int idle_ticks_ = 0;
};

}  // namespace sim
}  // namespace coactive
