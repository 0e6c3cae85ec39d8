#include "coactive_markers/marker_server.h"

#include <coactive_msgs/ExecuteTrajectory.h>
#include <sensor_msgs/JointState.h>
#include <urdf_parser/urdf_parser.h>
#include <visualization_msgs/MarkerArray.h>

#include "coactive_core/scene_yaml.h"
#include "coactive_markers/animation.h"
#include "coactive_markers/names.h"
#include "coactive_ros/bounded_service.h"
#include "coactive_ros/conversions.h"

namespace coactive {
namespace markers {
namespace {

constexpr char kLogger[] = "coactive.markers.server";
/// ~set_scene requests above this are refused before decoding (a scene of a few hundred objects is ~100 KB).
constexpr std::size_t kMaxSetSceneBytes = 1 << 20;
constexpr double kMaxSetSceneTimeout = 60.0;

}  // namespace

MarkerServer::MarkerServer(ros::NodeHandle nh, ros::NodeHandle private_nh, MarkerServerSettings settings,
                           CoactiveServices& services)
    : nh_(nh),
      private_nh_(private_nh),
      settings_(std::move(settings)),
      session_(services, settings_.session),
      server_(marker_names::kServerTopicNamespace, "", false),
      intake_(nh_, std::string(marker_names::kServerTopicNamespace) + marker_names::kFeedbackTopicSuffix),
      scene_source_(nh_, marker_names::kJointStatesTopic) {
  drain_timer_ = nh_.createTimer(ros::Duration(0.01), &MarkerServer::onDrainTimer, this);
  scene_pub_ = private_nh_.advertise<visualization_msgs::MarkerArray>(marker_names::kSceneMarkersTopic, 1, true);
  held_object_pub_ = private_nh_.advertise<visualization_msgs::Marker>(marker_names::kHeldObjectTopic, 10);
  state_pub_ = private_nh_.advertise<coactive_msgs::DisplayState>(marker_names::kDisplayStateTopic, 1, true);
  if (settings_.animate) {
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>(marker_names::kJointStatesTopic, 10);
    animation_timer_ =
        nh_.createTimer(ros::Duration(1.0 / settings_.animation_rate), &MarkerServer::onAnimationTimer, this);
  }
  if (!settings_.robot_namespace.empty()) {
    RobotLink::Callbacks callbacks;
    callbacks.on_correction = [this](const Trajectory& corrected) { onRobotCorrection(corrected); };
    callbacks.on_tool_pose = [this](const std::string& frame, const Eigen::Isometry3d& tool) {
      onRobotToolPose(frame, tool);
    };
    callbacks.on_finished = [this] {
      const Status executed = executeTop(false);
      if (!executed.ok()) ROS_WARN_NAMED(kLogger, "%s", executed.toString().c_str());
      publishDisplayState();
    };
    robot_ = std::make_unique<RobotLink>(nh_, settings_.robot_namespace, settings_.session.profile,
                                         settings_.robot_speed, std::move(callbacks));
    state_.robot_namespace = robot_->resolvedNamespace();
  }
  set_scene_server_ = advertiseBoundedService<coactive_msgs::SetScene>(
      private_nh_, marker_names::kSetSceneService, kMaxSetSceneBytes, &MarkerServer::setScene, this);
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
  if (!scene.ok()) {
    ROS_ERROR_NAMED(kLogger, "task %s: %s", file.c_str(), scene.status().toString().c_str());
    state_.last_status = conversions::toMsg(scene.status());
    publishDisplayState();
    return scene.status();
  }
  const std::size_t previous = task_index_;
  task_index_ = index;
  const std::string where =
      "task " + std::to_string(index + 1) + "/" + std::to_string(settings_.task_files.size()) + " " + file;
  const Status status =
      showTask(scene.value(), settings_.session.sampling.seed + static_cast<std::uint32_t>(index), file, where);
  if (!status.ok()) task_index_ = previous;
  return status;
}

Status MarkerServer::showTask(const Scene& scene, std::uint32_t seed, const std::string& source,
                              const std::string& where) {
  Status status = session_.startTask(scene, seed);
  if (!status.ok()) {
    ROS_ERROR_NAMED(kLogger, "%s: %s", where.c_str(), status.toString().c_str());
    state_.last_status = conversions::toMsg(status);
    publishDisplayState();
    return status;
  }
  task_source_ = source;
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
  ROS_INFO_NAMED(kLogger, "%s: %s", where.c_str(), status.message.c_str());
  state_.last_status = conversions::toMsg(status);
  scene_pub_.publish(sceneMarkers(session_.scene(), settings_.display));
  redraw();
  if (robot_) {
    robot_->reset();
    const Status executed = executeTop(false);
    if (!executed.ok()) state_.last_status = conversions::toMsg(executed);
  }
  publishDisplayState();
  return status;
}

bool MarkerServer::setScene(coactive_msgs::SetScene::Request& req, coactive_msgs::SetScene::Response& res) {
  Status status;
  try {
    status = setScene(req, &res.resolved);
  } catch (const std::exception& error) {
    status = Status::error(StatusCode::kInternalError, std::string("set_scene: ") + error.what());
  }
  if (!status.ok()) {
    ROS_WARN_NAMED(kLogger, "set_scene '%s' refused: %s", req.scene.id.c_str(), status.toString().c_str());
    state_.last_status = conversions::toMsg(status);
    publishDisplayState();
  }
  res.status = conversions::toMsg(status);
  return true;
}

Status MarkerServer::setScene(const coactive_msgs::SetScene::Request& req, coactive_msgs::Scene* resolved) {
  const std::string base =
      !settings_.base_link.empty() ? settings_.base_link : (session_.hasTask() ? session_.scene().frame_id : "");
  if (base.empty()) {
    return Status::error(StatusCode::kUnknownFrame,
                         std::string("no base link to resolve the scene into: set ~") + marker_names::kBaseLinkParam);
  }
  if (!std::isfinite(req.timeout) || req.timeout < 0.0 || req.timeout > kMaxSetSceneTimeout) {
    return Status::error(StatusCode::kInvalidArgument, "timeout " + std::to_string(req.timeout) + " is not in [0, " +
                                                           std::to_string(kMaxSetSceneTimeout) + "] s");
  }
  const std::vector<std::string> shown_joints =
      session_.hasTask() ? session_.scene().joint_names : std::vector<std::string>{};
  Result<coactive_msgs::Scene> msg =
      scene_source_.resolve(req.scene, base, shown_joints, req.timeout > 0.0 ? req.timeout : 1.0);
  if (!msg.ok()) return msg.status();
  Result<Scene> scene = conversions::sceneFromMsg(msg.value());
  if (!scene.ok()) return scene.status();
  const Status shown = showTask(scene.value(), req.seed != 0 ? req.seed : settings_.session.sampling.seed,
                                marker_names::kSetSceneService, "set_scene '" + req.scene.id + "'");
  if (shown.ok()) *resolved = msg.value();
  return shown;
}

Status MarkerServer::loadTaskFrom(std::size_t index) {
  std::string skipped;
  Status status = Status::error(StatusCode::kIndexOutOfRange, "no task " + std::to_string(index + 1));
  for (std::size_t i = index; i < settings_.task_files.size(); ++i) {
    status = loadTask(i);
    if (status.ok()) break;
    skipped += (skipped.empty() ? "" : "; ") + settings_.task_files[i] + ": " + status.message;
  }
  if (skipped.empty()) return status;
  const Status result =
      status.ok()
          ? Status::success(status.message + " (skipped " + skipped + ")")
          : Status::error(status.code, "no task from " + std::to_string(index + 1) + " on loads (" + skipped + ")");
  state_.last_status = conversions::toMsg(result);
  publishDisplayState();
  return result;
}

void MarkerServer::onDrainTimer(const ros::TimerEvent&) {
  const std::uint32_t rejected = intake_.rejected();
  std::uint32_t superseded = 0;
  const std::vector<visualization_msgs::InteractiveMarkerFeedback> batch = intake_.drain(&superseded);
  handled_ += superseded;  // a later pose of the same drag replaces them
  for (const visualization_msgs::InteractiveMarkerFeedback& feedback : batch) handleFeedback(feedback);
  showPendingPreview();
  if (intake_.rejected() != rejected || intake_.rejected() != state_.rejected_messages ||
      handledMessages() != state_.feedback_messages) {
    publishDisplayState();
  }
}

void MarkerServer::handleFeedback(const visualization_msgs::InteractiveMarkerFeedback& feedback) {
  ++handled_;  // counted before any state is published for it
  const FeedbackCommand command =
      session_.hasTask()
          ? parseFeedback(feedback, display_.registry, session_.scene().frame_id)
          : FeedbackCommand{Rejected{"feedback on marker '" + feedback.marker_name + "': no task loaded"}};
  if (const auto* rejected = std::get_if<Rejected>(&command)) {
    // Screened on arrival, but the markers changed since: it no longer fits.
    ROS_WARN_NAMED(kLogger, "ignored %s", rejected->reason.c_str());
    intake_.countRejection(rejected->reason);
    publishDisplayState();
    return;
  }
  if (const auto* noop = std::get_if<NoOpCommand>(&command)) {
    ROS_DEBUG_NAMED(kLogger, "%s on %s", noop->what.c_str(), feedback.marker_name.c_str());
    return;
  }
  if (const auto* preview = std::get_if<PreviewWaypointCommand>(&command)) {
    pending_preview_ = *preview;
    return;
  }
  pending_preview_.reset();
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
  if (robot_ && status.ok() && !std::holds_alternative<ExecuteCommand>(command)) {
    const Status executed = executeTop(false);
    if (!executed.ok()) state_.last_status = conversions::toMsg(executed);
  }
  publishDisplayState();
}

void MarkerServer::showPendingPreview() {
  if (!pending_preview_ || (ros::WallTime::now() - last_preview_).toSec() < settings_.preview_interval) return;
  const PreviewWaypointCommand preview = *pending_preview_;
  pending_preview_.reset();
  last_preview_ = ros::WallTime::now();
  const Status status = session_.previewWaypoint(preview.waypoint, preview.object_pose);
  if (!status.ok()) {
    ROS_DEBUG_NAMED(kLogger, "no preview of waypoint %zu: %s", preview.waypoint, status.toString().c_str());
    return;
  }
  redraw();
  publishDisplayState();
}

Status MarkerServer::execute(const FeedbackCommand& command) {
  if (const auto* prefer = std::get_if<PreferCommand>(&command)) {
    // path_rank_<k> shows the k-th of the session's shown ranks (the top, then 2-3 or a later page).
    const std::vector<std::size_t> ranks = session_.shownRanks();
    if (prefer->rank < 1 || static_cast<std::size_t>(prefer->rank) > ranks.size()) {
      return Status::error(StatusCode::kIndexOutOfRange, "path_rank_" + std::to_string(prefer->rank) + " is not shown");
    }
    return session_.prefer(static_cast<int>(ranks[static_cast<std::size_t>(prefer->rank) - 1]));
  }
  if (std::holds_alternative<ShowOthersCommand>(command)) return session_.showOtherPaths();
  if (const auto* drag = std::get_if<CorrectWaypointCommand>(&command)) {
    return session_.correctWaypoint(drag->waypoint, drag->object_pose);
  }
  if (std::holds_alternative<SubmitCorrectionCommand>(command)) return session_.submitCorrection();
  if (std::holds_alternative<DiscardCorrectionCommand>(command)) {
    return session_.discardCorrection() ? Status::success("correction discarded")
                                        : Status::error(StatusCode::kInvalidArgument, "no correction pending");
  }
  if (std::holds_alternative<ExecuteCommand>(command)) {
    if (!robot_) return Status::error(StatusCode::kInvalidArgument, "no robot is configured");
    return executeTop(true);
  }
  if (std::holds_alternative<NextTaskCommand>(command)) {
    if (task_index_ + 1 >= settings_.task_files.size()) {
      return Status::error(StatusCode::kIndexOutOfRange, "already at the last task");
    }
    return loadTaskFrom(task_index_ + 1);
  }
  return Status::error(StatusCode::kInternalError, "unhandled command");
}

Status MarkerServer::executeTop(bool force) {
  const Trajectory* top = session_.hasTask() ? session_.topTrajectory() : nullptr;
  if (!top) return Status::error(StatusCode::kInvalidArgument, "no top trajectory");
  const Status status = robot_->play(session_.scene(), *top, force);
  if (status.ok()) {
    state_.robot_execution_id = robot_->executionId();
    state_.executed_trajectory_id = robot_->executedId();
  }
  return status;
}

void MarkerServer::onRobotToolPose(const std::string& frame_id, const Eigen::Isometry3d& tool) {
  // The held object rides on the robot's tool; draw it where the robot has it now.
  if (session_.hasTask() && frame_id == session_.scene().frame_id) {
    held_object_pub_.publish(heldObjectMarker(session_.scene(), tool * session_.scene().held.grasp));
  }
}

void MarkerServer::onRobotCorrection(const Trajectory& corrected) {
  const Status status = session_.addExternalCorrection(corrected);
  if (status.ok()) {
    ROS_INFO_NAMED(kLogger, "zero-G correction %s from the robot re-ranked: %s", corrected.id.c_str(),
                   status.message.c_str());
  } else {
    ROS_WARN_NAMED(kLogger, "zero-G correction %s from the robot not added: %s", corrected.id.c_str(),
                   status.toString().c_str());
  }
  state_.executed_trajectory_id = robot_->executedId();
  state_.last_status = conversions::toMsg(status);
  redraw();
  publishDisplayState();
}

void MarkerServer::redraw() {
  display_ =
      buildDisplay(session_.scene(), ShownPaths(session_.shown(), session_.shownRanks(), session_.hasOtherPaths()),
                   session_.correction(), settings_.display, session_.preview());
  intake_.show(display_.registry, session_.scene().frame_id);
  server_.clear();
  for (const auto& marker : display_.markers) server_.insert(marker);
  server_.applyChanges();
  drawn_revision_ = session_.revision();
  animation_start_ = ros::WallTime::now();
}

void MarkerServer::publishDisplayState() {
  state_.header.stamp = ros::Time::now();
  state_.feedback_messages = handledMessages();
  state_.rejected_messages = intake_.rejected();
  state_.last_rejection = intake_.lastRejection();
  state_.revision = static_cast<std::uint32_t>(drawn_revision_);
  state_.top.clear();
  state_.top_scores.clear();
  state_.waypoint_markers.clear();
  state_.waypoint_indices.clear();
  state_.corrected = coactive_msgs::Trajectory();
  state_.preview = coactive_msgs::Trajectory();
  state_.corrected_waypoints.clear();
  state_.correction_pending = false;
  state_.kept_ids.clear();
  state_.proposed_ids.clear();
  if (session_.hasTask()) {
    const Scene& scene = session_.scene();
    state_.header.frame_id = scene.frame_id;
    state_.scene = conversions::toMsg(scene);
    state_.task_index = static_cast<std::uint32_t>(task_index_);
    state_.task_file = task_source_;
    state_.weight_version = session_.ranking().weight_version;
    state_.num_candidates = static_cast<std::uint32_t>(session_.candidates().size());
    state_.kept_ids = session_.keptIds();
    state_.proposed_ids = session_.proposedIds();
    state_.feedback_count = static_cast<std::uint32_t>(session_.feedbackCount());
    const auto& order = session_.ranking().order;
    const auto& scores = session_.ranking().scores;
    state_.ranked.clear();
    state_.ranked_scores.clear();
    for (std::size_t i = 0; i < order.size(); ++i) {
      state_.ranked.push_back(conversions::toMsg(session_.candidates()[order[i]]));
      state_.ranked_scores.push_back(order[i] < scores.size() ? scores[order[i]] : 0.0);
    }
    state_.shown_ranks.clear();
    for (std::size_t rank : session_.shownRanks()) {
      state_.shown_ranks.push_back(static_cast<std::uint32_t>(rank));
      state_.top.push_back(state_.ranked[rank - 1]);
      state_.top_scores.push_back(state_.ranked_scores[rank - 1]);
    }
    state_.other_paths = session_.hasOtherPaths();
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
    if (session_.preview()) state_.preview = conversions::toMsg(session_.preview()->corrected);
  }
  state_.preview_shown = session_.hasTask() && session_.preview().has_value();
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
