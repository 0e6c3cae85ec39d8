#pragma once
// ROS wiring of the simulated Baxter (BaxterSim): joint_states for every movable joint, the ExecuteTrajectory
// service with ~state / ~trajectory, the grasp, wrench and wrist-target inputs, the Rviz cuff marker, and on release
// the planner's CorrectWaypoint (JOINT_POSITIONS) followed by ZERO_G feedback to the learner.
//
// Threading: everything runs on the thread spinning the global callback queue (ros::spin): the simulation timer,
// the subscribers, the service and the cuff marker's InteractiveMarkerServer (spin_thread = false). The planner and
// learner calls on release block that thread; the arm is paused (VALIDATING) meanwhile. Cuff marker changes reach
// Rviz at applyChanges().
//
// Cuff marker (~cuff/update): pressing it (MOUSE_DOWN) takes the wrist, dragging (POSE_UPDATE) sets the wrist target,
// letting go (MOUSE_UP) releases; its menu has "hold wrist (zero-G)" and "let go" for clients without a held button.
// The grasp is held while either ~grasp says true or the cuff is pressed.
//
// FollowJointTrajectory: the node also serves the control_msgs/FollowJointTrajectory action the real Baxter's joint
// trajectory action server serves (~action; robot.launch gives it the real name, /robot/limb/right/
// follow_joint_trajectory, from the robot config), so executor_node drives the simulation exactly as it drives the
// robot. A goal names the chain joints in any order; a first point later than 0 s starts from where the arm is.
// Feedback streams while it plays; cancelling stops the arm where it is (a hand on the cuff keeps it in zero-G). A
// goal carries no scene and no profile, so the simulation makes no correction of its own for it: whoever sent it
// records the correction (executor_node's recorder, correction_recorder.h) from ~grasp and joint_states; a release
// during a goal nobody cancelled retraces the hand-guided path and the goal goes on.

#include <actionlib/server/action_server.h>
#include <coactive_msgs/ExecuteTrajectory.h>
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

#include "coactive_ros/service_client.h"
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

  bool onExecute(coactive_msgs::ExecuteTrajectory::Request& request,
                 coactive_msgs::ExecuteTrajectory::Response& response);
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
  bool playing() const;
  /// Publishes ABORTED for the service execution that was playing, if any (an action goal or a new request replaced
  /// it).
  void endServiceExecution(bool was_playing);
  void updateHeld();
  void handleRelease();
  void publishState();
  void publishJointStates();
  void publishDeformedRemainder();
  void updateCuffMarker(bool full);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  BaxterSimRosSettings settings_;
  RobotModel model_;
  RosServices services_;  ///< the planner's correct_waypoint and the learner's feedback
  std::unique_ptr<BaxterSim> sim_;
  interactive_markers::InteractiveMarkerServer cuff_server_;

  ros::ServiceServer execute_srv_;
  ros::Subscriber grasp_sub_, wrench_sub_, target_sub_;
  ros::Publisher joint_pub_, state_pub_, trajectory_pub_;
  ros::Timer timer_;

  std::unique_ptr<ActionServer> action_server_;   ///< null without ~action
  std::optional<ActionServer::GoalHandle> goal_;  ///< the goal being played
  int feedback_ticks_ = 0;

  Scene scene_;
  std::string profile_;  ///< of the service execution; empty while an action goal plays
  std::uint32_t execution_id_ = 0;
  std::uint64_t weight_version_ = 0;
  coactive_msgs::Status last_status_;
  bool grasp_topic_held_ = false;
  bool cuff_held_ = false;
  bool held_ = false;
  ros::WallTime wrench_time_;
  ExecutionPhase published_phase_ = ExecutionPhase::kIdle;
  int cuff_ticks_ = 0;
  int preview_ticks_ = 0;
  int idle_ticks_ = 0;
};

}  // namespace sim
}  // namespace coactive
