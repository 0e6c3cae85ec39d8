#pragma once
// Parses visualization_msgs/InteractiveMarkerFeedback (as Rviz publishes it) into a command, checked against the
// markers currently shown. ROS-light: message types only, pure function.
//
// Rviz's event sequence: MOUSE_DOWN on press, POSE_UPDATE while dragging a 6-DoF control, MOUSE_UP on release
// (each carrying the marker's current pose in header.frame_id), MENU_SELECT with menu_entry_id, KEEP_ALIVE while
// a control is held. A waypoint correction is requested on MOUSE_UP; POSE_UPDATE only previews it (the server shows
// the deformation the drag would give, and moves the marker). Anything that does not fit the shown markers is Rejected
// with a reason and must change nothing.

#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include <Eigen/Geometry>
#include <string>
#include <variant>

#include "coactive_markers/display.h"

namespace coactive {
namespace markers {

/// "prefer this trajectory" on the path of `rank` (2 or 3): re-rank feedback.
struct PreferCommand {
  int rank = 0;
};
/// A waypoint marker released at a new pose of the held object: ask the planner for the corrected trajectory.
struct CorrectWaypointCommand {
  std::size_t waypoint = 0;
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  ///< held object's centre, scene frame
};
/// A waypoint marker being dragged (POSE_UPDATE): show the deformation the drag would give, commit nothing.
struct PreviewWaypointCommand {
  std::size_t waypoint = 0;
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  ///< held object's centre, scene frame
};
struct SubmitCorrectionCommand {};
struct DiscardCorrectionCommand {};
struct NextTaskCommand {};
/// "show other paths": the lower shown paths move on to the next ranks.
struct ShowOthersCommand {};
/// "execute on robot": play the top trajectory on the robot.
struct ExecuteCommand {};
/// Well-formed feedback that needs no action (KEEP_ALIVE, MOUSE_DOWN, clicks on paths).
struct NoOpCommand {
  std::string what;
};
/// Malformed or inapplicable feedback; `reason` names the field at fault.
struct Rejected {
  std::string reason;
};

using FeedbackCommand =
    std::variant<PreferCommand, CorrectWaypointCommand, PreviewWaypointCommand, SubmitCorrectionCommand,
                 DiscardCorrectionCommand, NextTaskCommand, ExecuteCommand, ShowOthersCommand, NoOpCommand, Rejected>;

/// Name of the command alternative, e.g. "prefer" or "rejected", for logs.
const char* commandName(const FeedbackCommand& command);

/// Checks: the marker is in `shown`; the event type exists and suits the marker (POSE_UPDATE only for movable
/// markers, MENU_SELECT only with an entry that marker offers, no BUTTON_CLICK controls exist); the pose is finite
/// with a non-degenerate quaternion (normalised here); pose-carrying events on waypoints are in `frame_id`.
FeedbackCommand parseFeedback(const visualization_msgs::InteractiveMarkerFeedback& feedback,
                              const MarkerRegistry& shown, const std::string& frame_id);

}  // namespace markers
}  // namespace coactive
