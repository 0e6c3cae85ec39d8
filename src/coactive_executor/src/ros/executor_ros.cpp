#include "coactive_executor/executor_ros.h"

#include <algorithm>
#include <cstddef>

#include "coactive_planner/deformation.h"
#include "coactive_planner/path_tools.h"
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
  if (status.ok()) status = readString(nh, p + "held_topic", &s->held_topic);
  if (status.ok()) status = readString(nh, p + "joint_states_topic", &s->joint_states_topic);
  if (status.ok()) status = readPositiveDouble(nh, p + "min_correction", &s->min_correction);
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

ExecutorRos::ExecutorRos(ros::NodeHandle nh, ros::NodeHandle private_nh, ExecutorSettings settings,
                         std::optional<RobotModel> model)
    : nh_(std::move(nh)),
      private_nh_(std::move(private_nh)),
      settings_(std::move(settings)),
      services_(nh_),
      model_(std::move(model)) {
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
  if (!settings_.held_topic.empty()) {
    held_sub_ = nh_.subscribe(settings_.held_topic, 10, &ExecutorRos::onHeld, this);
    joints_sub_ = nh_.subscribe(settings_.joint_states_topic, 100, &ExecutorRos::onJointState, this);
    ROS_INFO_NAMED(kLogger, "recording physical corrections while %s is true (joint states on %s)",
                   nh_.resolveName(settings_.held_topic).c_str(),
                   nh_.resolveName(settings_.joint_states_topic).c_str());
  }
  ROS_INFO_NAMED(kLogger, "executing through the FollowJointTrajectory action %s",
                 nh_.resolveName(settings_.action).c_str());
}

Result<control_msgs::FollowJointTrajectoryGoal> ExecutorRos::makeGoal(const Trajectory& trajectory, double speed) {
  Result<Trajectory> scaled = scaledForSpeed(trajectory, speed);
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
  // Only the timed joint path is executed (the annotations are the planner's, for display and learning).
  Result<Trajectory> path = conversions::jointPathFromMsg(req.trajectory.joint_trajectory);
  Result<control_msgs::FollowJointTrajectoryGoal> goal = path.status();
  if (path.ok()) goal = makeGoal(path.value(), req.speed);
  if (goal.ok() && !client_->isServerConnected() && !client_->waitForServer(ros::Duration(settings_.server_timeout))) {
    goal = Status::error(StatusCode::kDeadlineExceeded, "the FollowJointTrajectory action server " +
                                                            nh_.resolveName(settings_.action) + " is not there");
  }
  if (!goal.ok()) {
    res.status = statusMsg(goal.status());
    ROS_WARN_NAMED(kLogger, "execute refused: %s", goal.status().toString().c_str());
    return true;
  }
  // What a correction needs (the planner and the learner take the full trajectory and the scene).
  Result<Scene> scene = conversions::sceneFromMsg(req.scene);
  Result<Trajectory> shown = conversions::trajectoryFromMsg(req.trajectory);
  std::lock_guard<std::mutex> in_order(client_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  if (state_.state == coactive_msgs::ExecutionState::EXECUTING || state_.state == coactive_msgs::ExecutionState::HELD) {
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
  scene_.reset();
  shown_.reset();
  if (scene.ok() && shown.ok()) {
    scene_ = scene.value();
    shown_ = shown.value();
  } else if (!settings_.held_topic.empty()) {
    ROS_WARN_NAMED(kLogger, "execution %u cannot be corrected: %s", execution,
                   (scene.ok() ? shown.status() : scene.status()).toString().c_str());
  }
  profile_ = req.profile;
  speed_ = req.speed == 0.0 ? 1.0 : req.speed;
  goal_offset_ = 0.0;
  controller_names_ = goal->trajectory.joint_names;
  recorder_ = CorrectionRecorder();
  duration_ = goal->trajectory.points.back().time_from_start.toSec();
  publishLocked();
  trajectory_pub_.publish(req.trajectory);
  lock.unlock();
  sendGoal(goal.value(), execution);
  res.status = statusMsg(Status::success());
  res.execution_id = execution;
  return true;
}

void ExecutorRos::sendGoal(const control_msgs::FollowJointTrajectoryGoal& goal, std::uint32_t execution) {
  client_->sendGoal(
      goal,
      [this, execution](const actionlib::SimpleClientGoalState& s,
                        const control_msgs::FollowJointTrajectoryResultConstPtr& r) { onDone(execution, s, r); },
      Client::SimpleActiveCallback(),
      [this, execution](const control_msgs::FollowJointTrajectoryFeedbackConstPtr& f) { onFeedback(execution, f); });
}

Result<control_msgs::FollowJointTrajectoryGoal> ExecutorRos::restGoalLocked(const Trajectory& trajectory,
                                                                            std::size_t from, double lead) {
  Trajectory rest = trajectory;
  rest.waypoints.erase(rest.waypoints.begin(), rest.waypoints.begin() + static_cast<std::ptrdiff_t>(from));
  const double start = trajectory.waypoints[from].time - lead * speed_;
  for (Waypoint& w : rest.waypoints) w.time -= start;
  Result<control_msgs::FollowJointTrajectoryGoal> goal = makeGoal(rest, speed_);
  if (!goal.ok()) return goal.status();
  goal_offset_ = start;
  duration_ = trajectory.waypoints.back().time / speed_;
  return goal;
}

void ExecutorRos::onJointState(const sensor_msgs::JointStateConstPtr& msg) {
  if (msg->name.size() != msg->position.size()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (controller_names_.empty()) return;
  Eigen::VectorXd q(static_cast<Eigen::Index>(controller_names_.size()));
  for (std::size_t i = 0; i < controller_names_.size(); ++i) {
    const auto found = std::find(msg->name.begin(), msg->name.end(), controller_names_[i]);
    if (found == msg->name.end()) return;  // another group's joint states
    q[static_cast<Eigen::Index>(i)] = msg->position[static_cast<std::size_t>(found - msg->name.begin())];
  }
  if (!q.allFinite()) return;
  latest_ = q;
  if (!recorder_.recording()) return;
  recorder_.add(q);
  state_.positions.assign(q.data(), q.data() + q.size());
  publishLocked();
  previewLocked();
}

WristPosition ExecutorRos::wristPosition() const {
  if (!model_) return {};
  const RobotModel* model = &*model_;
  return [model](const Eigen::VectorXd& q) -> Eigen::Vector3d { return model->toolPose(q).translation(); };
}

void ExecutorRos::previewLocked() {
  if (!model_ || !scene_ || (ros::WallTime::now() - last_preview_).toSec() < 0.2) return;
  last_preview_ = ros::WallTime::now();
  const Result<DemonstratedCorrection> demo = demonstratedCorrection(
      recorder_.shown(), taken_at_, recorder_.demonstration(), settings_.min_correction, wristPosition());
  if (!demo.ok()) return;
  std::vector<DeformationTarget> targets;
  for (const WaypointTarget& t : demo->request.targets) targets.push_back({t.waypoint, t.joint_positions});
  const JointPath path = jointPath(recorder_.shown());
  const Result<JointPath> h = boundedMinimumJerkDeformation(
      path, targets, demo->request.span_begin, demo->request.span_end, model_->lowerLimits(), model_->upperLimits());
  if (!h.ok()) return;
  Trajectory preview = makeTrajectory(*model_, *scene_, addDeformation(path, h.value()), 0.5);
  preview.id = recorder_.shown().id + "_held";
  preview.generator = recorder_.shown().generator;
  trajectory_pub_.publish(conversions::toMsg(preview));
}

void ExecutorRos::onHeld(const std_msgs::BoolConstPtr& msg) {
  std::uint32_t released = 0;
  {
    std::lock_guard<std::mutex> in_order(client_mutex_);
    std::unique_lock<std::mutex> lock(mutex_);
    if (msg->data == held_) return;
    held_ = msg->data;
    if (held_) {
      if (state_.state != coactive_msgs::ExecutionState::EXECUTING || !shown_ ||
          latest_.size() != static_cast<Eigen::Index>(controller_names_.size())) {
        ROS_INFO_NAMED(kLogger, "held, but no execution that can be corrected is running: nothing recorded");
        return;
      }
      taken_at_ = state_.time_from_start * speed_;
      recorder_.begin(*shown_, taken_at_, latest_);
      state_.state = coactive_msgs::ExecutionState::HELD;
      ROS_INFO_NAMED(kLogger, "execution %u held at %.2f s: recording the demonstration", state_.execution_id,
                     taken_at_);
      publishLocked();
      lock.unlock();
      client_->cancelGoal();  // the arm stops where it is; the person moves it
      return;
    }
    if (state_.state != coactive_msgs::ExecutionState::HELD || !recorder_.recording()) return;
    state_.state = coactive_msgs::ExecutionState::VALIDATING;
    publishLocked();
    released = state_.execution_id;
  }
  release(released);
}

void ExecutorRos::release(std::uint32_t execution) {
  Trajectory shown;
  Scene scene;
  std::string profile;
  std::uint32_t corrections = 0;
  Result<DemonstratedCorrection> demo = Status::error(StatusCode::kInternalError, "not recorded");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    demo = recorder_.finish(settings_.min_correction, wristPosition());
    shown = recorder_.shown();
    scene = *scene_;
    profile = profile_;
    corrections = state_.corrections;
  }
  Result<CorrectionResult> correction = demo.status();
  if (demo.ok()) correction = services_.correctWaypoints(scene, shown, demo->request);
  Result<std::uint64_t> version = correction.status();
  if (correction.ok()) {
    correction->trajectory.id = shown.id + "_zero_g_" + std::to_string(corrections + 1);
    correction->trajectory.scene_id = scene.id;
    version = services_.submitFeedback(profile, scene, shown, correction->trajectory, FeedbackType::kZeroG);
  }
  std::lock_guard<std::mutex> in_order(client_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  if (execution != state_.execution_id || state_.state != coactive_msgs::ExecutionState::VALIDATING) return;
  Result<control_msgs::FollowJointTrajectoryGoal> resumed = Status::error(StatusCode::kInternalError, "not resumed");
  if (correction.ok()) {
    shown_ = correction->trajectory;
    state_.trajectory_id = shown_->id;
    ++state_.corrections;
    state_.corrected = conversions::toMsg(*shown_);
    trajectory_pub_.publish(state_.corrected);
    if (version.ok()) state_.weight_version = version.value();
    state_.last_status = statusMsg(version.ok() ? Status::success(correction->message + "; learned as weight version " +
                                                                  std::to_string(version.value()))
                                                : version.status());
    resumed = restGoalLocked(*shown_, demo->continue_from, 0.0);
  } else {
    // Back onto the trajectory at the waypoint ahead of where the arm was taken, reached in a second.
    state_.last_status = statusMsg(correction.status());
    std::size_t ahead = 1;
    while (ahead + 1 < shown.size() && shown.waypoints[ahead].time <= taken_at_) ++ahead;
    resumed = restGoalLocked(shown, std::min(ahead, shown.size() - 1), 1.0);
  }
  state_.state = resumed.ok() ? coactive_msgs::ExecutionState::EXECUTING : coactive_msgs::ExecutionState::ABORTED;
  if (!resumed.ok()) state_.last_status = statusMsg(resumed.status());
  ROS_INFO_NAMED(kLogger, "execution %u released: %s", execution, state_.last_status.message.c_str());
  publishLocked();
  lock.unlock();
  if (resumed.ok()) sendGoal(resumed.value(), execution);
}

bool ExecutorRos::onCancel(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> in_order(client_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  if (state_.state != coactive_msgs::ExecutionState::EXECUTING) {
    res.success = false;
    res.message = "nothing is executing";
    return true;
  }
  res.success = true;
  res.message = "cancel sent for execution " + std::to_string(state_.execution_id);
  lock.unlock();
  client_->cancelGoal();
  return true;
}

void ExecutorRos::onFeedback(std::uint32_t execution,
                             const control_msgs::FollowJointTrajectoryFeedbackConstPtr& feedback) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (execution != state_.execution_id || state_.state != coactive_msgs::ExecutionState::EXECUTING) return;
  state_.positions = feedback->actual.positions;
  state_.time_from_start = feedback->desired.time_from_start.toSec() + goal_offset_ / speed_;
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
    if (latest_.size() == static_cast<Eigen::Index>(state_.joint_names.size())) {
      state_.positions.assign(latest_.data(), latest_.data() + latest_.size());  // where the arm ended
    }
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
  if (model_ && latest_.size() == model_->dof()) state_.tool_pose = conversions::toMsg(model_->toolPose(latest_));
  if (shown_) {
    const double along = state_.time_from_start * speed_;
    std::size_t ahead = 0;
    while (ahead + 1 < shown_->size() && shown_->waypoints[ahead].time <= along) ++ahead;
    state_.next_waypoint = static_cast<std::uint32_t>(ahead);
  }
  state_pub_.publish(state_);
}

}  // namespace coactive
