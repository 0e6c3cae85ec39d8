#include "coactive_markers/feedback.h"

#include <algorithm>
#include <cmath>

namespace coactive {
namespace markers {
namespace {

using visualization_msgs::InteractiveMarkerFeedback;

const char* eventName(std::uint8_t type) {
  switch (type) {
    case InteractiveMarkerFeedback::KEEP_ALIVE:
      return "KEEP_ALIVE";
    case InteractiveMarkerFeedback::POSE_UPDATE:
      return "POSE_UPDATE";
    case InteractiveMarkerFeedback::MENU_SELECT:
      return "MENU_SELECT";
    case InteractiveMarkerFeedback::BUTTON_CLICK:
      return "BUTTON_CLICK";
    case InteractiveMarkerFeedback::MOUSE_DOWN:
      return "MOUSE_DOWN";
    case InteractiveMarkerFeedback::MOUSE_UP:
      return "MOUSE_UP";
    default:
      return nullptr;
  }
}

std::optional<Eigen::Isometry3d> poseFrom(const geometry_msgs::Pose& p, std::string* reason) {
  const double values[] = {p.position.x,    p.position.y,    p.position.z,   p.orientation.x,
                           p.orientation.y, p.orientation.z, p.orientation.w};
  if (!std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); })) {
    *reason = "pose has a non-finite value";
    return std::nullopt;
  }
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  if (q.norm() < 1e-6) {
    *reason = "pose.orientation is a zero quaternion";
    return std::nullopt;
  }
  q.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return pose;
}

Rejected reject(const InteractiveMarkerFeedback& f, const std::string& why) {
  return Rejected{"feedback " + std::string(eventName(f.event_type) ? eventName(f.event_type) : "?") + " on marker '" +
                  f.marker_name + "' from client '" + f.client_id + "': " + why};
}

}  // namespace

const char* commandName(const FeedbackCommand& command) {
  static const char* const kNames[] = {"prefer",
                                       "correct_waypoint",
                                       "preview_waypoint",
                                       "submit_correction",
                                       "discard_correction",
                                       "next_task",
                                       "execute",
                                       "show_others",
                                       "no_op",
                                       "rejected"};
  return kNames[command.index()];
}

FeedbackCommand parseFeedback(const InteractiveMarkerFeedback& f, const MarkerRegistry& shown,
                              const std::string& frame_id) {
  if (!eventName(f.event_type)) return reject(f, "unknown event_type " + std::to_string(f.event_type));
  const auto it = shown.find(f.marker_name);
  if (it == shown.end()) return reject(f, "unknown marker name (not shown now)");
  const MarkerInfo& info = it->second;

  std::string pose_problem;
  const std::optional<Eigen::Isometry3d> pose = poseFrom(f.pose, &pose_problem);
  if (!pose) return reject(f, pose_problem);

  switch (f.event_type) {
    case InteractiveMarkerFeedback::KEEP_ALIVE:
    case InteractiveMarkerFeedback::MOUSE_DOWN:
      return NoOpCommand{eventName(f.event_type)};
    case InteractiveMarkerFeedback::BUTTON_CLICK:
      return reject(f, "no marker has a BUTTON control");
    case InteractiveMarkerFeedback::MENU_SELECT: {
      if (std::find(info.menu.begin(), info.menu.end(), f.menu_entry_id) == info.menu.end()) {
        return reject(f, "menu_entry_id " + std::to_string(f.menu_entry_id) + " is not in this marker's menu");
      }
      switch (f.menu_entry_id) {
        case kPreferEntry:
          return PreferCommand{info.rank};
        case kNextTaskEntry:
          return NextTaskCommand{};
        case kSubmitCorrectionEntry:
          return SubmitCorrectionCommand{};
        case kDiscardCorrectionEntry:
          return DiscardCorrectionCommand{};
        case kExecuteEntry:
          return ExecuteCommand{};
        case kShowOthersEntry:
          return ShowOthersCommand{};
        default:
          return reject(f, "menu_entry_id " + std::to_string(f.menu_entry_id) + " has no command");
      }
    }
    case InteractiveMarkerFeedback::POSE_UPDATE:
    case InteractiveMarkerFeedback::MOUSE_UP: {
      if (!info.movable) {
        if (f.event_type == InteractiveMarkerFeedback::MOUSE_UP) return NoOpCommand{"MOUSE_UP on a fixed marker"};
        return reject(f, "marker has no move or rotate control");
      }
      if (f.header.frame_id != frame_id) {
        return reject(f, "header.frame_id '" + f.header.frame_id + "' is not the scene frame '" + frame_id + "'");
      }
      if (f.event_type == InteractiveMarkerFeedback::POSE_UPDATE) return PreviewWaypointCommand{info.waypoint, *pose};
      return CorrectWaypointCommand{info.waypoint, *pose};
    }
  }
  return reject(f, "unhandled event");
}

}  // namespace markers
}  // namespace coactive
