#pragma once
// Status and result types of the ROS-free core. The codes mirror coactive_msgs/Status one to one
// (the glue static_asserts this), so a core failure reaches a service client unchanged.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace coactive {

enum class StatusCode : std::uint8_t {
  kOk = 0,
  kInvalidArgument = 1,
  kNonFinite = 2,
  kWrongJointCount = 3,
  kUnknownJoint = 4,
  kUnknownFrame = 5,
  kUnknownLink = 6,
  kCountOutOfRange = 7,
  kDuplicateId = 8,
  kInvalidShape = 9,
  kRequestTooLarge = 10,
  kWaypointCountMismatch = 11,
  kIndexOutOfRange = 12,
  kInvalidTrajectory = 13,
  kStartInCollision = 20,
  kStartOutOfLimits = 21,
  kGoalUnreachable = 22,
  kPlanningFailed = 23,
  kInCollision = 24,
  kLimitsViolated = 25,
  kTargetUnreachable = 26,
  kDeadlineExceeded = 27,
  kUnknownProfile = 40,
  kUnknownVersion = 41,
  kDimensionMismatch = 42,
  kSceneMismatch = 43,
  kSameTrajectory = 44,
  kInvalidFeedbackType = 45,
  kStoreError = 60,
  kInternalError = 61,
};

/// Short upper-case name of a code, e.g. "START_IN_COLLISION" (the coactive_msgs constant name).
const char* statusCodeName(StatusCode code);

/// A status code with a human-readable message naming the field, index or id at fault.
struct Status {
  StatusCode code = StatusCode::kOk;
  std::string message;

  bool ok() const { return code == StatusCode::kOk; }
  static Status success(std::string message = "") { return {StatusCode::kOk, std::move(message)}; }
  static Status error(StatusCode code, std::string message) { return {code, std::move(message)}; }
  /// "CODE: message", for logs and exceptions.
  std::string toString() const;
};

/// A value or the status explaining why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : status_(Status::success()), value_(std::move(value)) {}  // NOLINT: implicit on purpose
  Result(Status status) : status_(std::move(status)) {}                      // NOLINT: implicit on purpose

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace coactive
