#include "coactive_markers/marker_server.h"

#include <coactive_msgs/ExecuteTrajectory.h>
#include <sensor_msgs/JointState.h>
#include <urdf_parser/urdf_parser.h>
#include <visualization_msgs/MarkerArray.h>

#include "coactive_core/scene_yaml.h"
#include "coactive_markers/animation.h"
#include "coactive_markers/names.h"
#include "coactive_ros/conversions.h"

namespace coactive {
namespace markers {
namespace {

constexpr char kLogger[] = "markers";

}  // namespace

MarkerServer::MarkerServer(ros::NodeHandle nh, ros::NodeHandle private_nh, MarkerServerSettings settings,
                           CoactiveServices& services)
    : nh_(nh),
      private_nh_(private_nh),
      settings_(std::move(settings)),
      session_(services, settings_.session),
      server_(marker_names::kServerTopicNamespace, "", false) {
  feedback_sub_ = nh_.subscribe(std::string(marker_names::kServerTopicNamespace) + marker_names::kFeedbackTopicSuffix,
                                100, &MarkerServer::onFeedback, this);
  scene_pub_ = private_nh_.advertise<visualization_msgs::MarkerArray>(marker_names::kSceneMarkersTopic, 1, true);
  held_object_pub_ = private_nh_.advertise<visualization_msgs::Marker>(marker_names::kHeldObjectTopic, 10);
  state_pub_ = private_nh_.advertise<coactive_msgs::DisplayState>(marker_names::kDisplayStateTopic, 1, true);
  if (settings_.animate) {
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>(marker_names::kJointStatesTopic, 10);
    animation_timer_ =
        nh_.createTimer(ros::Duration(1.0 / settings_.animation_rate), &MarkerServer::onAnimationTimer, this);
  }
  if (!settings_.robot_namespace.empty()) {
    const std::string& ns = settings_.robot_namespace;
    execute_client_ = nh_.serviceClient<coactive_msgs::ExecuteTrajectory>(ns + "/" + robot_names::kExecuteService);
    robot_state_sub_ = nh_.subscribe(ns + "/" + robot_names::kStateTopic, 50, &MarkerServer::onRobotState, this);
    robot_trajectory_sub_ =
        nh_.subscribe(ns + "/" + robot_names::kTrajectoryTopic, 5, &MarkerServer::onRobotTrajectory, this);
    state_.robot_namespace = nh_.resolveName(ns);
  }
  state_.task_count = static_cast<std::uint32_t>(settings_.task_files.size());
  state_.profile = settings_.session.profile;
}

Status MarkerServer::loadTask(std::size_t index) {
  if (index >= settings_.task_files.size()) {
    return Status::error(StatusCode::kIndexOutOfRange, "no task " + std::to_string(index + 1) + " (the list has " +
                                                           std::to_string(settings_.task_files.size()) + ")");
  }
  const std::string& file = settings_.task_files[index];
  Result<Scene> scene = loadSceneFile(file);
  Status status = scene.status();
  if (scene.ok())
    status = session_.startTask(scene.value(), settings_.session.sampling.seed + static_cast<std::uint32_t>(index));
  if (!status.ok()) {
    ROS_ERROR_NAMED(kLogger, "task %s: %s", file.c_str(), status.toString().c_str());
    state_.last_status = conversions::toMsg(status);
    publishDisplayState();
    return status;
  }
  task_index_ = index;
  held_joints_.clear();
  std::string urdf_xml;
  if (nh_.getParam(marker_names::kRobotDescriptionParam, urdf_xml)) {
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
    if (model) {
      held_joints_ = heldJointPositions(*model, session_.scene().joint_names, settings_.held_joint_positions);
    } else {
      ROS_WARN_NAMED(kLogger, "robot_description does not parse; joint_states carries the arm joints only");
    }
  } else if (settings_.animate) {
    ROS_WARN_NAMED(kLogger, "no robot_description; joint_states carries the arm joints only");
  }
  ROS_INFO_NAMED(kLogger, "task %zu/%zu %s: %s", index + 1, settings_.task_files.size(), file.c_str(),
                 status.message.c_str());
  state_.last_status = conversions::toMsg(status);
  scene_pub_.publish(sceneMarkers(session_.scene(), settings_.display));
  redraw();
  executed_id_.clear();
  robot_correction_id_.clear();
  if (execute_client_) {
    const Status executed = executeTop(false);
    if (!executed.ok()) state_.last_status = conversions::toMsg(executed);
  }
  publishDisplayState();
  return status;
}

void MarkerServer::onFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback) {
  handleFeedback(*feedback);
}

void MarkerServer::handleFeedback(const visualization_msgs::InteractiveMarkerFeedback& feedback) {
  ++state_.feedback_messages;
  const FeedbackCommand command =
      session_.hasTask()
          ? parseFeedback(feedback, display_.registry, session_.scene().frame_id)
          : FeedbackCommand{Rejected{"feedback on marker '" + feedback.marker_name + "': no task loaded"}};
  if (const auto* rejected = std::get_if<Rejected>(&command)) {
    ROS_WARN_NAMED(kLogger, "ignored %s", rejected->reason.c_str());
    ++state_.rejected_messages;
    state_.last_rejection = rejected->reason;
    publishDisplayState();
    return;
  }
  if (const auto* noop = std::get_if<NoOpCommand>(&command)) {
    ROS_DEBUG_NAMED(kLogger, "%s on %s", noop->what.c_str(), feedback.marker_name.c_str());
    return;
  }
  const Status status = execute(command);
  if (status.ok()) {
    ROS_INFO_NAMED(kLogger, "%s on %s: %s", commandName(command), feedback.marker_name.c_str(), status.message.c_str());
  } else {
    ROS_WARN_NAMED(kLogger, "%s on %s failed: %s", commandName(command), feedback.marker_name.c_str(),
                   status.toString().c_str());
  }
  state_.last_status = conversions::toMsg(status);
  // A failed drag leaves the marker where Rviz dropped it; redrawing puts it back on the path.
  if (std::holds_alternative<CorrectWaypointCommand>(command) || session_.revision() != drawn_revision_) redraw();
  if (execute_client_ && status.ok() && !std::holds_alternative<ExecuteCommand>(command)) {
    const Status executed = executeTop(false);
    if (!executed.ok()) state_.last_status = conversions::toMsg(executed);
  }
  publishDisplayState();
}

Status MarkerServer::execute(const FeedbackCommand& command) {
  if (const auto* prefer = std::get_if<PreferCommand>(&command)) return session_.prefer(prefer->rank);
  if (const auto* drag = std::get_if<CorrectWaypointCommand>(&command)) {
    return session_.correctWaypoint(drag->waypoint, drag->object_pose);
  }
  if (std::holds_alternative<SubmitCorrectionCommand>(command)) return session_.submitCorrection();
  if (std::holds_alternative<DiscardCorrectionCommand>(command)) {
    return session_.discardCorrection() ? Status::success("correction discarded")
                                        : Status::error(StatusCode::kInvalidArgument, "no correction pending");
  }
  if (std::holds_alternative<ExecuteCommand>(command)) {
    if (!execute_client_) return Status::error(StatusCode::kInvalidArgument, "no robot is configured");
    return executeTop(true);
  }
  if (std::holds_alternative<NextTaskCommand>(command)) {
    if (task_index_ + 1 >= settings_.task_files.size()) {
      return Status::error(StatusCode::kIndexOutOfRange, "already at the last task");
    }
    return loadTask(task_index_ + 1);
  }
  return Status::error(StatusCode::kInternalError, "unhandled command");
}

Status MarkerServer::executeTop(bool force) {
  const Trajectory* top = session_.hasTask() ? session_.topTrajectory() : nullptr;
  if (!top) return Status::error(StatusCode::kInvalidArgument, "no top trajectory");
  if (!force && top->id == executed_id_) return Status::success("the robot already played " + top->id);
  if (robot_phase_ == coactive_msgs::ExecutionState::HELD ||
      robot_phase_ == coactive_msgs::ExecutionState::VALIDATING) {
    return Status::success("the wrist is held; " + top->id + " plays once it is released");
  }
  coactive_msgs::ExecuteTrajectory srv;
  srv.request.profile = settings_.session.profile;
  srv.request.scene = conversions::toMsg(session_.scene());
  srv.request.trajectory = conversions::toMsg(*top);
  srv.request.speed = settings_.robot_speed;
  if (!execute_client_.call(srv)) {
    return Status::error(StatusCode::kInternalError,
                         "service " + execute_client_.getService() + " could not be called");
  }
  const Status status = conversions::fromMsg(srv.response.status);
  if (!status.ok()) return status;
  executed_id_ = top->id;
  robot_execution_id_ = srv.response.execution_id;
  robot_corrections_seen_ = 0;
  robot_phase_ = coactive_msgs::ExecutionState::EXECUTING;
  state_.robot_execution_id = robot_execution_id_;
  state_.executed_trajectory_id = executed_id_;
  ROS_INFO_NAMED(kLogger, "robot executes %s (execution %u)", executed_id_.c_str(), robot_execution_id_);
  return Status::success("the robot executes " + executed_id_);
}

void MarkerServer::onRobotState(const coactive_msgs::ExecutionStateConstPtr& state) {
  if (session_.hasTask() && state->header.frame_id == session_.scene().frame_id) {
    // The held object rides on the robot's tool; draw it where the robot has it now.
    const Eigen::Isometry3d object = conversions::fromMsg(state->tool_pose) * session_.scene().held.grasp;
    held_object_pub_.publish(heldObjectMarker(session_.scene(), object));
  }
  if (state->execution_id != robot_execution_id_ || robot_execution_id_ == 0) return;
  const std::uint8_t previous = robot_phase_;
  robot_phase_ = state->state;
  if (state->corrections > robot_corrections_seen_ && state->weight_version > robot_weight_version_) {
    robot_corrections_seen_ = state->corrections;
    robot_weight_version_ = state->weight_version;
    robot_correction_id_ = state->trajectory_id;
    executed_id_ = state->trajectory_id;
    incorporateRobotCorrection();
  }
  if (state->state == coactive_msgs::ExecutionState::FINISHED && previous != robot_phase_) {
    const Status executed = executeTop(false);
    if (!executed.ok()) ROS_WARN_NAMED(kLogger, "%s", executed.toString().c_str());
    publishDisplayState();
  }
}

void MarkerServer::onRobotTrajectory(const coactive_msgs::TrajectoryConstPtr& trajectory) {
  robot_trajectory_ = trajectory;
  incorporateRobotCorrection();
}

void MarkerServer::incorporateRobotCorrection() {
  if (robot_correction_id_.empty() || !robot_trajectory_ || robot_trajectory_->id != robot_correction_id_) return;
  robot_correction_id_.clear();
  Result<Trajectory> corrected = conversions::trajectoryFromMsg(*robot_trajectory_);
  Status status = corrected.status();
  if (corrected.ok()) status = session_.addExternalCorrection(std::move(corrected).value());
  if (status.ok()) {
    ROS_INFO_NAMED(kLogger, "zero-G correction %s from the robot re-ranked: %s", robot_trajectory_->id.c_str(),
                   status.message.c_str());
  } else {
    ROS_WARN_NAMED(kLogger, "zero-G correction %s from the robot not added: %s", robot_trajectory_->id.c_str(),
                   status.toString().c_str());
  }
  state_.last_status = conversions::toMsg(status);
  redraw();
  publishDisplayState();
}

void MarkerServer::redraw() {
  display_ = buildDisplay(session_.scene(), session_.top(3), session_.correction(), settings_.display);
  server_.clear();
  for (const auto& marker : display_.markers) server_.insert(marker);
  server_.applyChanges();
  drawn_revision_ = session_.revision();
  animation_start_ = ros::WallTime::now();
}

void MarkerServer::publishDisplayState() {
  state_.header.stamp = ros::Time::now();
  state_.revision = static_cast<std::uint32_t>(drawn_revision_);
  state_.top.clear();
  state_.top_scores.clear();
  state_.waypoint_markers.clear();
  state_.waypoint_indices.clear();
  state_.corrected = coactive_msgs::Trajectory();
  state_.corrected_waypoints.clear();
  state_.correction_pending = false;
  if (session_.hasTask()) {
    const Scene& scene = session_.scene();
    state_.header.frame_id = scene.frame_id;
    state_.scene = conversions::toMsg(scene);
    state_.task_index = static_cast<std::uint32_t>(task_index_);
    state_.task_file = settings_.task_files[task_index_];
    state_.weight_version = session_.ranking().weight_version;
    state_.num_candidates = static_cast<std::uint32_t>(session_.candidates().size());
    state_.feedback_count = static_cast<std::uint32_t>(session_.feedbackCount());
    const auto& order = session_.ranking().order;
    const auto& scores = session_.ranking().scores;
    state_.ranked.clear();
    state_.ranked_scores.clear();
    for (std::size_t i = 0; i < order.size(); ++i) {
      state_.ranked.push_back(conversions::toMsg(session_.candidates()[order[i]]));
      state_.ranked_scores.push_back(order[i] < scores.size() ? scores[order[i]] : 0.0);
      if (i < 3) {
        state_.top.push_back(state_.ranked.back());
        state_.top_scores.push_back(state_.ranked_scores.back());
      }
    }
    for (const auto& [name, info] : display_.registry) {
      if (info.kind != MarkerKind::kWaypoint) continue;
      state_.waypoint_markers.push_back(name);
      state_.waypoint_indices.push_back(static_cast<std::uint32_t>(info.waypoint));
    }
    if (session_.correction()) {
      state_.correction_pending = true;
      state_.corrected = conversions::toMsg(session_.correction()->corrected);
      for (std::size_t j : session_.correction()->moved)
        state_.corrected_waypoints.push_back(static_cast<std::uint32_t>(j));
    }
  }
  state_pub_.publish(state_);
}

void MarkerServer::onAnimationTimer(const ros::TimerEvent&) {
  if (!session_.hasTask() || !session_.topTrajectory()) return;
  const Trajectory& shown = session_.correction() ? session_.correction()->corrected : *session_.topTrajectory();
  if (shown.waypoints.empty()) return;
  const double t =
      loopedTime((ros::WallTime::now() - animation_start_).toSec(), playbackDuration(shown), settings_.animation_pause);
  const TrajectorySample sample = sampleTrajectory(shown, t);
  sensor_msgs::JointState joints;
  joints.header.stamp = ros::Time::now();
  for (std::size_t i = 0; i < shown.joint_names.size() && i < static_cast<std::size_t>(sample.positions.size()); ++i) {
    joints.name.push_back(shown.joint_names[i]);
    joints.position.push_back(sample.positions[static_cast<Eigen::Index>(i)]);
  }
  for (const auto& [name, position] : held_joints_) {
    joints.name.push_back(name);
    joints.position.push_back(position);
  }
  joint_pub_.publish(joints);
  held_object_pub_.publish(heldObjectMarker(session_.scene(), sample.object));
}

}  // namespace markers
}  // namespace coactive
