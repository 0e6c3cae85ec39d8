#include "coactive_executor/executor_ros.h"

#include <algorithm>

#include "coactive_ros/conversions.h"
#include "coactive_ros/names.h"
#include "coactive_ros/ros_params.h"

namespace coactive {
namespace {

constexpr char kLogger[] = "coactive.executor.node";

const char* errorName(int code) {
  using R = control_msgs::FollowJointTrajectoryResult;
  switch (code) {
    case R::SUCCESSFUL:
      return "SUCCESSFUL";
    case R::INVALID_GOAL:
      return "INVALID_GOAL";
    case R::INVALID_JOINTS:
      return "INVALID_JOINTS";
    case R::OLD_HEADER_TIMESTAMP:
      return "OLD_HEADER_TIMESTAMP";
    case R::PATH_TOLERANCE_VIOLATED:
      return "PATH_TOLERANCE_VIOLATED";
    case R::GOAL_TOLERANCE_VIOLATED:
      return "GOAL_TOLERANCE_VIOLATED";
  }
  return "UNKNOWN_ERROR";
}

coactive_msgs::Status statusMsg(const Status& status) { return conversions::toMsg(status); }

std::vector<control_msgs::JointTolerance> tolerances(const std::map<std::string, double>& positions) {
  std::vector<control_msgs::JointTolerance> out;
  for (const auto& [joint, position] : positions) {
    control_msgs::JointTolerance t;
    t.name = joint;
    t.position = position;
    out.push_back(t);
  }
  return out;
}

}  // namespace

namespace {

/// The executor keys under `ns` of `nh` (an empty ns: the node's private handle) into `s`; absent keys keep it.
Status readExecutorKeys(const ros::NodeHandle& nh, const std::string& ns, ExecutorSettings* s) {
  using namespace ros_params;
  const std::string p = ns.empty() ? "" : ns + "/";
  Status status = readString(nh, p + "action", &s->action);
  if (status.ok() && nh.hasParam(p + "controller_joints")) {
    s->controller_joints.clear();
    if (!nh.getParam(p + "controller_joints", s->controller_joints)) {
      status = badParam(nh, p + "controller_joints", "must be a list of joint names");
    }
  }
  if (status.ok()) status = readStringMap(nh, p + "joint_name_map", &s->joint_name_map);
  if (status.ok()) status = readPositiveDouble(nh, p + "server_timeout", &s->server_timeout);
  if (status.ok()) status = readNumberMap(nh, p + "path_tolerance", &s->path_tolerance);
  if (status.ok()) status = readNumberMap(nh, p + "goal_tolerance", &s->goal_tolerance);
  if (status.ok() && nh.hasParam(p + "goal_time_tolerance") &&
      !nh.getParam(p + "goal_time_tolerance", s->goal_time_tolerance)) {
    status = badParam(nh, p + "goal_time_tolerance", "must be a number of seconds");
  }
  return status;
}

}  // namespace

Result<ExecutorSettings> loadExecutorSettings(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh) {
  ExecutorSettings s;
  // The robot config's executor section (robot.launch loads it as robot_config), then the node's own parameters.
  Status status = readExecutorKeys(nh, "robot_config/executor", &s);
  if (status.ok()) status = readExecutorKeys(private_nh, "", &s);
  if (!status.ok()) return status;
  if (Status valid = s.validate(); !valid.ok()) return ros_params::badParam(private_nh, "", valid.message);
  return s;
}

ExecutorRos::ExecutorRos(ros::NodeHandle nh, ros::NodeHandle private_nh, ExecutorSettings settings)
    : nh_(std::move(nh)), private_nh_(std::move(private_nh)), settings_(std::move(settings)) {
  client_ = std::make_unique<Client>(nh_, settings_.action, true);
  state_pub_ = private_nh_.advertise<coactive_msgs::ExecutionState>(robot_names::kStateTopic, 10, true);
  trajectory_pub_ = private_nh_.advertise<coactive_msgs::Trajectory>(robot_names::kTrajectoryTopic, 1, true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_.state = coactive_msgs::ExecutionState::IDLE;
    publishLocked();
  }
  execute_server_ = private_nh_.advertiseService(robot_names::kExecuteService, &ExecutorRos::onExecute, this);
  cancel_server_ = private_nh_.advertiseService("cancel", &ExecutorRos::onCancel, this);
  ROS_INFO_NAMED(kLogger, "executing through the FollowJointTrajectory action %s",
                 nh_.resolveName(settings_.action).c_str());
}

Result<control_msgs::FollowJointTrajectoryGoal> ExecutorRos::makeGoal(
    const coactive_msgs::ExecuteTrajectory::Request& req) {
  // Only the timed joint path is executed (the annotations are the planner's, for display and learning).
  Result<Trajectory> trajectory = conversions::jointPathFromMsg(req.trajectory.joint_trajectory);
  if (!trajectory.ok()) return trajectory.status();
  trajectory->id = req.trajectory.id;
  Result<Trajectory> scaled = scaledForSpeed(trajectory.value(), req.speed);
  if (!scaled.ok()) return scaled.status();
  Result<std::vector<std::string>> names = controllerJointNames(scaled->joint_names, settings_);
  if (!names.ok()) return names.status();
  control_msgs::FollowJointTrajectoryGoal goal;
  goal.trajectory = conversions::toMsg(scaled.value()).joint_trajectory;
  goal.trajectory.joint_names = names.value();
  goal.trajectory.header.stamp = ros::Time(0);  // start now
  goal.path_tolerance = tolerances(settings_.path_tolerance);
  goal.goal_tolerance = tolerances(settings_.goal_tolerance);
  goal.goal_time_tolerance = ros::Duration(settings_.goal_time_tolerance);
  return goal;
}

bool ExecutorRos::onExecute(coactive_msgs::ExecuteTrajectory::Request& req,
                            coactive_msgs::ExecuteTrajectory::Response& res) {
  Result<control_msgs::FollowJointTrajectoryGoal> goal = makeGoal(req);
  if (goal.ok() && !client_->isServerConnected() && !client_->waitForServer(ros::Duration(settings_.server_timeout))) {
    goal = Status::error(StatusCode::kDeadlineExceeded, "the FollowJointTrajectory action server " +
                                                            nh_.resolveName(settings_.action) + " is not there");
  }
  if (!goal.ok()) {
    res.status = statusMsg(goal.status());
    ROS_WARN_NAMED(kLogger, "execute refused: %s", goal.status().toString().c_str());
    return true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (state_.state == coactive_msgs::ExecutionState::EXECUTING) {
    state_.state = coactive_msgs::ExecutionState::ABORTED;
    state_.last_status = statusMsg(Status::error(StatusCode::kInternalError, "replaced by a new request"));
    publishLocked();
  }
  const std::uint32_t execution = next_execution_++;
  state_ = coactive_msgs::ExecutionState();
  state_.state = coactive_msgs::ExecutionState::EXECUTING;
  state_.execution_id = execution;
  state_.trajectory_id = req.trajectory.id;
  state_.joint_names = req.trajectory.joint_trajectory.joint_names;
  state_.header.frame_id = req.scene.header.frame_id;
  state_.last_status = statusMsg(Status::success());
  duration_ = goal->trajectory.points.back().time_from_start.toSec();
  publishLocked();
  trajectory_pub_.publish(req.trajectory);
  client_->sendGoal(
      goal.value(),
      [this, execution](const actionlib::SimpleClientGoalState& s,
                        const control_msgs::FollowJointTrajectoryResultConstPtr& r) { onDone(execution, s, r); },
      Client::SimpleActiveCallback(),
      [this, execution](const control_msgs::FollowJointTrajectoryFeedbackConstPtr& f) { onFeedback(execution, f); });
  res.status = statusMsg(Status::success());
  res.execution_id = execution;
  return true;
}

bool ExecutorRos::onCancel(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (state_.state != coactive_msgs::ExecutionState::EXECUTING) {
    res.success = false;
    res.message = "nothing is executing";
    return true;
  }
  client_->cancelGoal();
  res.success = true;
  res.message = "cancel sent for execution " + std::to_string(state_.execution_id);
  return true;
}

void ExecutorRos::onFeedback(std::uint32_t execution,
                             const control_msgs::FollowJointTrajectoryFeedbackConstPtr& feedback) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (execution != state_.execution_id || state_.state != coactive_msgs::ExecutionState::EXECUTING) return;
  state_.positions = feedback->actual.positions;
  state_.time_from_start = feedback->desired.time_from_start.toSec();
  state_.progress = duration_ > 0.0 ? std::clamp(state_.time_from_start / duration_, 0.0, 1.0) : 0.0;
  publishLocked();
}

void ExecutorRos::onDone(std::uint32_t execution, const actionlib::SimpleClientGoalState& state,
                         const control_msgs::FollowJointTrajectoryResultConstPtr& result) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (execution != state_.execution_id || state_.state != coactive_msgs::ExecutionState::EXECUTING) return;
  const int code = result ? result->error_code : control_msgs::FollowJointTrajectoryResult::SUCCESSFUL;
  if (state == actionlib::SimpleClientGoalState::SUCCEEDED && code == 0) {
    state_.state = coactive_msgs::ExecutionState::FINISHED;
    state_.progress = 1.0;
    state_.last_status = statusMsg(Status::success("the controller reached the goal"));
  } else {
    state_.state = coactive_msgs::ExecutionState::ABORTED;
    state_.last_status = statusMsg(Status::error(
        StatusCode::kInternalError, std::string("the controller ended the goal ") + state.toString() + ": " +
                                        errorName(code) + " (" + std::to_string(code) + ")" +
                                        (result && !result->error_string.empty() ? ": " + result->error_string : "")));
  }
  ROS_INFO_NAMED(kLogger, "execution %u: %s", execution, state_.last_status.message.c_str());
  publishLocked();
}

void ExecutorRos::publishLocked() {
  state_.header.stamp = ros::Time::now();
  state_pub_.publish(state_);
}

}  // namespace coactive
