#include "coactive_core/services.h"

namespace coactive {

const char* feedbackTypeName(FeedbackType type) {
  switch (type) {
    case FeedbackType::kRerank:
      return "RERANK";
    case FeedbackType::kZeroG:
      return "ZERO_G";
    case FeedbackType::kInteractive:
      return "INTERACTIVE";
  }
  return "?";
}

std::optional<FeedbackType> feedbackTypeFromCode(std::uint8_t code) {
  switch (code) {
    case static_cast<std::uint8_t>(FeedbackType::kRerank):
    case static_cast<std::uint8_t>(FeedbackType::kZeroG):
    case static_cast<std::uint8_t>(FeedbackType::kInteractive):
      return static_cast<FeedbackType>(code);
    default:
      return std::nullopt;
  }
}

WaypointTarget WaypointTarget::toolPose(std::size_t waypoint, const Eigen::Isometry3d& pose) {
  WaypointTarget target;
  target.waypoint = waypoint;
  target.mode = Mode::kToolPose;
  target.tool_pose = pose;
  return target;
}

WaypointTarget WaypointTarget::jointPositions(std::size_t waypoint, const Eigen::VectorXd& positions) {
  WaypointTarget target;
  target.waypoint = waypoint;
  target.mode = Mode::kJointPositions;
  target.joint_positions = positions;
  return target;
}

const char* correctionMethodName(CorrectionMethod method) {
  switch (method) {
    case CorrectionMethod::kDeformed:
      return "deformed";
    case CorrectionMethod::kNarrowed:
      return "narrowed";
    case CorrectionMethod::kReplanned:
      return "replanned";
  }
  return "?";
}

}  // namespace coactive
