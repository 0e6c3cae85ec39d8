#include "coactive_markers/robot_link.h"

#include "coactive_ros/conversions.h"
#include "coactive_ros/names.h"

namespace coactive {
namespace markers {
namespace {

constexpr char kLogger[] = "coactive.markers.robot";
using State = coactive_msgs::ExecutionState;

}  // namespace

RobotLink::RobotLink(ros::NodeHandle nh, const std::string& ns, std::string profile, double speed, Callbacks callbacks)
    : nh_(std::move(nh)),
      namespace_(nh_.resolveName(ns)),
      profile_(std::move(profile)),
      speed_(speed),
      callbacks_(std::move(callbacks)) {
  execute_client_ =
      nh_.serviceClient<coactive_msgs::ExecuteTrajectory>(namespace_ + "/" + robot_names::kExecuteService);
  state_sub_ = nh_.subscribe(namespace_ + "/" + robot_names::kStateTopic, 50, &RobotLink::onState, this);
}

bool RobotLink::held() const { return phase_ == State::HELD || phase_ == State::VALIDATING; }

void RobotLink::reset() { executed_id_.clear(); }

Status RobotLink::play(const Scene& scene, const Trajectory& trajectory, bool force) {
  if (!force && trajectory.id == executed_id_) return Status::success("the robot already played " + trajectory.id);
  if (held()) return Status::success("the wrist is held; " + trajectory.id + " plays once it is released");
  coactive_msgs::ExecuteTrajectory srv;
  srv.request.profile = profile_;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.trajectory = conversions::toMsg(trajectory);
  srv.request.speed = speed_;
  if (!execute_client_.call(srv)) {
    return Status::error(StatusCode::kInternalError,
                         "service " + execute_client_.getService() + " could not be called");
  }
  const Status status = conversions::fromMsg(srv.response.status);
  if (!status.ok()) return status;
  executed_id_ = trajectory.id;
  execution_id_ = srv.response.execution_id;
  corrections_seen_ = 0;
  phase_ = State::EXECUTING;
  ROS_INFO_NAMED(kLogger, "robot executes %s (execution %u)", executed_id_.c_str(), execution_id_);
  return Status::success("the robot executes " + executed_id_);
}

void RobotLink::onState(const coactive_msgs::ExecutionStateConstPtr& state) {
  if (callbacks_.on_tool_pose) callbacks_.on_tool_pose(state->header.frame_id, conversions::fromMsg(state->tool_pose));
  if (state->execution_id != execution_id_ || execution_id_ == 0) return;
  const std::uint8_t previous = phase_;
  phase_ = state->state;
  if (state->corrections > corrections_seen_ && state->weight_version > weight_version_seen_) {
    corrections_seen_ = state->corrections;
    weight_version_seen_ = state->weight_version;
    executed_id_ = state->trajectory_id;
    Result<Trajectory> corrected = conversions::trajectoryFromMsg(state->corrected);
    if (corrected.ok() && corrected->id != state->trajectory_id) {
      corrected = Status::error(StatusCode::kInvalidArgument, "its id is not " + state->trajectory_id);
    }
    if (!corrected.ok()) {
      ROS_WARN_NAMED(kLogger, "execution %u: the corrected trajectory in the state is not usable: %s", execution_id_,
                     corrected.status().toString().c_str());
    } else if (callbacks_.on_correction) {
      callbacks_.on_correction(corrected.value());
    }
  }
  if (state->state == State::FINISHED && previous != phase_ && callbacks_.on_finished) callbacks_.on_finished();
}

}  // namespace markers
}  // namespace coactive
