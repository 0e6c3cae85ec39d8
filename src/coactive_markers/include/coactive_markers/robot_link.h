#pragma once
// The robot that executes what the marker server shows (the simulated Baxter, or any node serving the robot interface
// of coactive_ros/names.h below a namespace): plays a trajectory on request, follows the robot's ExecutionState, and
// reports a zero-G correction the robot validated and the learner accepted (ExecutionState carries the corrected
// trajectory), the tool's pose and the end of an execution. The marker server wires it to its session; this class
// knows nothing of markers.
//
// Threading: the state subscriber and the callbacks run on the thread spinning `nh`'s callback queue (the marker
// server's); play() must be called from that thread too.

#include <coactive_msgs/ExecuteTrajectory.h>
#include <coactive_msgs/ExecutionState.h>
#include <ros/ros.h>

#include <cstdint>
#include <functional>
#include <string>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"

namespace coactive {
namespace markers {

class RobotLink {
 public:
  struct Callbacks {
    /// A correction made on the robot and accepted by the learner (already learned: no feedback to send).
    std::function<void(const Trajectory& corrected)> on_correction;
    /// The tool pose now, in `frame_id`, from every state message.
    std::function<void(const std::string& frame_id, const Eigen::Isometry3d& tool)> on_tool_pose;
    /// The execution that play() started has finished.
    std::function<void()> on_finished;
  };

  /// `ns` is resolved in `nh`; `profile` receives the robot's ZERO_G feedback; `speed` is the playback factor.
  RobotLink(ros::NodeHandle nh, const std::string& ns, std::string profile, double speed, Callbacks callbacks);

  /// Plays `trajectory` for `scene` unless it is what the robot played last (then OK, unless `force`) or the wrist is
  /// held (OK: it plays once released, through on_finished).
  Status play(const Scene& scene, const Trajectory& trajectory, bool force);
  /// Forgets what was played (a new task).
  void reset();

  bool held() const;
  std::uint32_t executionId() const { return execution_id_; }
  const std::string& executedId() const { return executed_id_; }
  const std::string& resolvedNamespace() const { return namespace_; }

 private:
  void onState(const coactive_msgs::ExecutionStateConstPtr& state);

  ros::NodeHandle nh_;
  std::string namespace_;
  std::string profile_;
  double speed_;
  Callbacks callbacks_;
  ros::ServiceClient execute_client_;
  ros::Subscriber state_sub_;
  std::uint8_t phase_ = coactive_msgs::ExecutionState::IDLE;
  std::uint32_t execution_id_ = 0;
  std::uint32_t corrections_seen_ = 0;
  std::uint64_t weight_version_seen_ = 0;
  std::string executed_id_;  ///< id of the trajectory last sent to (or corrected on) the robot
};

}  // namespace markers
}  // namespace coactive
