#pragma once
// ROS wiring of the interactive-marker interface (the paper's PR2 interface, Figs. 3 and 4): an
// interactive_markers::InteractiveMarkerServer showing buildDisplay()'s markers, the scene on a MarkerArray, the
// robot animating the top trajectory on joint_states, and the feedback Rviz sends turned into session commands.
//
// Threading: everything runs on the thread that spins the global callback queue (the node calls ros::spin()):
// the feedback subscriber, the animation timer and the InteractiveMarkerServer's own feedback bookkeeping and
// keep-alive (the server is created with spin_thread = false). Planner and learner calls block that thread, so the
// animation pauses while they run. Marker changes reach Rviz at InteractiveMarkerServer::applyChanges(), which is
// called once per redraw.
//
// Feedback is read from <server ns>/feedback by this class's own subscriber rather than through per-marker server
// callbacks, because the server silently drops feedback for names it does not know; this way every message is
// parsed, and malformed ones are logged (logger "markers") and counted on ~display_state. Every redraw re-inserts
// every marker, so a pose the server recorded from a rejected POSE_UPDATE is overwritten before it is published.
//
// With a robot (~robot_namespace, e.g. the simulated Baxter "baxter_sim"), the top trajectory is played on it
// (<ns>/execute_trajectory) whenever it changes and the wrist is not being held, and on "execute on robot". A zero-G
// correction the robot validated and the learner accepted (<ns>/state, <ns>/trajectory) joins the candidate set
// and everything is re-ranked.

#include <coactive_msgs/DisplayState.h>
#include <coactive_msgs/ExecutionState.h>
#include <coactive_msgs/Trajectory.h>
#include <interactive_markers/interactive_marker_server.h>
#include <ros/ros.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coactive_markers/display.h"
#include "coactive_markers/feedback.h"
#include "coactive_markers/session.h"

namespace coactive {
namespace markers {

struct MarkerServerSettings {
  std::vector<std::string> task_files;  ///< at least one; "next task" walks through them in order
  SessionSettings session;
  DisplaySettings display;
  bool animate = true;                                 ///< publish joint_states and the moving held object
  double animation_rate = 25.0;                        ///< Hz
  double animation_pause = 1.0;                        ///< s held at the goal before the animation loops
  std::map<std::string, double> held_joint_positions;  ///< joints outside the trajectory
  double service_timeout = 60.0;                       ///< s to wait for the planner and learner at start
  std::string robot_namespace;                         ///< robot executing the top trajectory; empty: none
  double robot_speed = 1.0;                            ///< playback speed factor sent with each execution
};

/// Reads the private parameters of names.h; the Status names the parameter at fault (missing, wrong type, range).
Result<MarkerServerSettings> loadMarkerServerSettings(const ros::NodeHandle& private_nh);

class MarkerServer {
 public:
  /// Advertises and subscribes; loads nothing yet. `services` must outlive the server.
  MarkerServer(ros::NodeHandle nh, ros::NodeHandle private_nh, MarkerServerSettings settings,
               CoactiveServices& services);

  /// Loads task `index` (blocks while the planner samples and the learner ranks) and redraws.
  Status loadTask(std::size_t index);
  /// Handles one feedback message (what the subscriber calls).
  void handleFeedback(const visualization_msgs::InteractiveMarkerFeedback& feedback);

 private:
  void onFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback);
  void onAnimationTimer(const ros::TimerEvent& event);
  void onRobotState(const coactive_msgs::ExecutionStateConstPtr& state);
  void onRobotTrajectory(const coactive_msgs::TrajectoryConstPtr& trajectory);
  /// Plays the top trajectory on the robot when it changed (or always with `force`) unless the wrist is held.
  Status executeTop(bool force);
  void incorporateRobotCorrection();
  Status execute(const FeedbackCommand& command);
  void redraw();
  void publishDisplayState();

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  MarkerServerSettings settings_;
  InteractionSession session_;
  interactive_markers::InteractiveMarkerServer server_;
  ros::Subscriber feedback_sub_;
  ros::Publisher scene_pub_;
  ros::Publisher held_object_pub_;
  ros::Publisher state_pub_;
  ros::Publisher joint_pub_;
  ros::Timer animation_timer_;
  std::vector<std::pair<std::string, double>> held_joints_;
  ros::ServiceClient execute_client_;
  ros::Subscriber robot_state_sub_;
  ros::Subscriber robot_trajectory_sub_;
  std::uint8_t robot_phase_ = coactive_msgs::ExecutionState::IDLE;
  std::uint32_t robot_execution_id_ = 0;
  std::uint32_t robot_corrections_seen_ = 0;
  std::uint64_t robot_weight_version_ = 0;
  std::string executed_id_;          ///< id of the trajectory last sent to (or corrected on) the robot
  std::string robot_correction_id_;  ///< id of a learned zero-G correction waiting to be incorporated
  coactive_msgs::TrajectoryConstPtr robot_trajectory_;

  Display display_;
  std::size_t task_index_ = 0;
  std::uint64_t drawn_revision_ = ~std::uint64_t{0};
  ros::WallTime animation_start_;
  coactive_msgs::DisplayState state_;
};

}  // namespace markers
}  // namespace coactive
