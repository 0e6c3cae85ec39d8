#include "coactive_core/status.h"

namespace coactive {

const char* statusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return "OK";
    case StatusCode::kInvalidArgument:
      return "INVALID_ARGUMENT";
    case StatusCode::kNonFinite:
      return "NON_FINITE";
    case StatusCode::kWrongJointCount:
      return "WRONG_JOINT_COUNT";
    case StatusCode::kUnknownJoint:
      return "UNKNOWN_JOINT";
    case StatusCode::kUnknownFrame:
      return "UNKNOWN_FRAME";
    case StatusCode::kUnknownLink:
      return "UNKNOWN_LINK";
    case StatusCode::kCountOutOfRange:
      return "COUNT_OUT_OF_RANGE";
    case StatusCode::kDuplicateId:
      return "DUPLICATE_ID";
    case StatusCode::kInvalidShape:
      return "INVALID_SHAPE";
    case StatusCode::kRequestTooLarge:
      return "REQUEST_TOO_LARGE";
    case StatusCode::kWaypointCountMismatch:
      return "WAYPOINT_COUNT_MISMATCH";
    case StatusCode::kIndexOutOfRange:
      return "INDEX_OUT_OF_RANGE";
    case StatusCode::kInvalidTrajectory:
      return "INVALID_TRAJECTORY";
    case StatusCode::kStartInCollision:
      return "START_IN_COLLISION";
    case StatusCode::kStartOutOfLimits:
      return "START_OUT_OF_LIMITS";
    case StatusCode::kGoalUnreachable:
      return "GOAL_UNREACHABLE";
    case StatusCode::kPlanningFailed:
      return "PLANNING_FAILED";
    case StatusCode::kInCollision:
      return "IN_COLLISION";
    case StatusCode::kLimitsViolated:
      return "LIMITS_VIOLATED";
    case StatusCode::kTargetUnreachable:
      return "TARGET_UNREACHABLE";
    case StatusCode::kDeadlineExceeded:
      return "DEADLINE_EXCEEDED";
    case StatusCode::kUnknownProfile:
      return "UNKNOWN_PROFILE";
    case StatusCode::kUnknownVersion:
      return "UNKNOWN_VERSION";
    case StatusCode::kDimensionMismatch:
      return "DIMENSION_MISMATCH";
    case StatusCode::kSceneMismatch:
      return "SCENE_MISMATCH";
    case StatusCode::kSameTrajectory:
      return "SAME_TRAJECTORY";
    case StatusCode::kInvalidFeedbackType:
      return "INVALID_FEEDBACK_TYPE";
    case StatusCode::kStoreError:
      return "STORE_ERROR";
    case StatusCode::kInternalError:
      return "INTERNAL_ERROR";
  }
  return "UNKNOWN_STATUS";
}

std::string Status::toString() const {
  std::string text = statusCodeName(code);
  if (!message.empty()) text += ": " + message;
  return text;
}

}  // namespace coactive
