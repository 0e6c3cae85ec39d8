#pragma once
// ROS wiring of the interactive-marker interface (the paper's PR2 interface, Figs. 3 and 4): an
// interactive_markers::InteractiveMarkerServer showing buildDisplay()'s markers, the scene on a MarkerArray, the
// robot animating the top trajectory on joint_states, and the feedback Rviz sends turned into session commands.
//
// Threading: feedback is received and screened on the FeedbackIntake's own thread (so a flood of messages never
// starves a real click); everything else runs on the thread that spins the global callback queue (the node calls
// ros::spin()): draining the intake (a timer), the animation timer, the robot link and the InteractiveMarkerServer's
// own bookkeeping (spin_thread = false). Planner and learner calls block that thread, so the animation pauses while
// they run. Marker changes reach Rviz at InteractiveMarkerServer::applyChanges(), called once per redraw.
//
// Feedback is read from <server ns>/feedback by the intake rather than through per-marker server callbacks, because
// the server silently drops feedback for names it does not know; this way every message is parsed, and malformed
// ones are logged (logger "coactive.markers.intake") and counted on ~display_state. Every redraw re-inserts every
// marker, so a pose the server recorded from a rejected POSE_UPDATE is overwritten before it is published. While a
// waypoint marker is dragged (POSE_UPDATE), the deformation the drag would give is shown live (preview_path, at most
// every ~preview_interval); the release (MOUSE_UP) adds it to the pending correction.
//
// A scene from no task file (a perception pipeline's, a script's) is shown through ~set_scene (coactive_msgs/SetScene):
// its poses may be in any TF frame and its start may be left to /joint_states (scene_input.h); it replaces the task
// shown, and "next task" goes on with the task files after the last one shown.
//
// With a robot (~robot_namespace, e.g. the simulated Baxter "baxter_sim"), a RobotLink plays the top trajectory on it
// whenever it changes and the wrist is not being held, and on "execute on robot"; a zero-G correction the robot
// validated and the learner accepted joins the candidate set and everything is re-ranked.

#include <coactive_msgs/DisplayState.h>
#include <coactive_msgs/SetScene.h>
#include <interactive_markers/interactive_marker_server.h>
#include <ros/ros.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coactive_markers/display.h"
#include "coactive_markers/feedback.h"
#include "coactive_markers/feedback_intake.h"
#include "coactive_markers/robot_link.h"
#include "coactive_markers/scene_input.h"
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
  double preview_interval = 0.1;                       ///< s between two live previews of a drag
  std::string base_link;  ///< the frame ~set_scene resolves scenes into; empty: the frame of the task shown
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
  /// Loads the first task from `index` on that loads, so one bad task file never blocks the ones after it; the
  /// status names every file skipped.
  Status loadTaskFrom(std::size_t index);
  /// Handles one screened feedback message (what draining the intake does for each).
  void handleFeedback(const visualization_msgs::InteractiveMarkerFeedback& feedback);

 private:
  /// Samples and ranks `scene` (blocks) and shows it; `source` names it in the display state (task_file), `where`
  /// in the log. On failure the task shown stays.
  Status showTask(const Scene& scene, std::uint32_t seed, const std::string& source, const std::string& where);
  /// ~set_scene: resolves the scene (frame, start; scene_input.h) and shows it.
  bool setScene(coactive_msgs::SetScene::Request& req, coactive_msgs::SetScene::Response& res);
  Status setScene(const coactive_msgs::SetScene::Request& req, coactive_msgs::Scene* resolved);
  void onDrainTimer(const ros::TimerEvent& event);
  void onAnimationTimer(const ros::TimerEvent& event);
  /// Plays the top trajectory on the robot when it changed (or always with `force`) unless the wrist is held.
  Status executeTop(bool force);
  void onRobotCorrection(const Trajectory& corrected);
  void onRobotToolPose(const std::string& frame_id, const Eigen::Isometry3d& tool);
  Status execute(const FeedbackCommand& command);
  /// Shows the latest drag pose's deformation, at most every preview_interval.
  void showPendingPreview();
  void redraw();
  void publishDisplayState();
  /// DisplayState.feedback_messages: the messages handled so far (those rejected on arrival, those drained and
  /// handled, and drag poses a later one superseded), never one still waiting in the intake.
  std::uint32_t handledMessages() const { return handled_ + intake_.rejectedOnArrival(); }

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  MarkerServerSettings settings_;
  InteractionSession session_;
  interactive_markers::InteractiveMarkerServer server_;
  FeedbackIntake intake_;
  ros::Timer drain_timer_;
  std::optional<PreviewWaypointCommand> pending_preview_;
  ros::WallTime last_preview_;
  ros::Publisher scene_pub_;
  ros::Publisher held_object_pub_;
  ros::Publisher state_pub_;
  ros::Publisher joint_pub_;
  ros::Timer animation_timer_;
  std::vector<std::pair<std::string, double>> held_joints_;
  std::unique_ptr<RobotLink> robot_;  ///< null without ~robot_namespace
  SceneSource scene_source_;
  ros::ServiceServer set_scene_server_;

  Display display_;
  std::size_t task_index_ = 0;  ///< of the last task file shown
  std::string task_source_;     ///< the task file shown, or "set_scene" for a scene given at run time
  std::uint64_t drawn_revision_ = ~std::uint64_t{0};
  std::uint32_t handled_ = 0;  ///< drained messages handled or superseded (handledMessages)
  ros::WallTime animation_start_;
  coactive_msgs::DisplayState state_;
};

}  // namespace markers
}  // namespace coactive
