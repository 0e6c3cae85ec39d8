#include "coactive_sim/baxter_sim_ros.h"

#include <coactive_msgs/Trajectory.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <cmath>

#include "coactive_planner/planner_server.h"
#include "coactive_ros/conversions.h"
#include "coactive_ros/ros_params.h"
#include "coactive_sim/baxter_sim_names.h"

namespace coactive {
namespace sim {
namespace {

constexpr char kLogger[] = "coactive.sim.baxter";
constexpr char kCuffMarker[] = "cuff";
constexpr std::uint32_t kHoldEntry = 1;
constexpr std::uint32_t kLetGoEntry = 2;

using ros_params::badParam;
using ros_params::readDouble;
using ros_params::readRequiredString;

static_assert(coactive_msgs::ExecutionState::HELD == static_cast<int>(ExecutionPhase::kHeld), "phases diverge");
static_assert(coactive_msgs::ExecutionState::ABORTED == static_cast<int>(ExecutionPhase::kAborted), "phases diverge");

bool finite(const geometry_msgs::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Eigen::Vector3d vec(const geometry_msgs::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

bool finite(const geometry_msgs::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) && std::isfinite(p.orientation.z) &&
         std::isfinite(p.orientation.w) &&
         p.orientation.x * p.orientation.x + p.orientation.y * p.orientation.y + p.orientation.z * p.orientation.z +
                 p.orientation.w * p.orientation.w >
             1e-12;
}

Eigen::Isometry3d normalisedPose(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
                      .normalized()
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return pose;
}

}  // namespace

Result<BaxterSimRosSettings> loadBaxterSimSettings(const ros::NodeHandle& nh) {
  namespace n = baxter_sim_names;
  BaxterSimRosSettings s;
  for (const Status& status : {
           readRequiredString(nh, n::kBaseLinkParam, &s.base_link),
           readRequiredString(nh, n::kTipLinkParam, &s.tip_link),
           readDouble(nh, n::kRateParam, 1.0, 1000.0, &s.rate),
           readDouble(nh, n::kWrenchTimeoutParam, 0.0, 10.0, &s.wrench_timeout),
           ros_params::readNumberList(nh, n::kInitialPositionsParam, &s.initial_positions),
           ros_params::readNumberMap(nh, n::kHeldJointsParam, &s.held_joint_positions),
           readDouble(nh, n::kForceAdmittanceParam, 0.0, 1.0, &s.zero_g.force_admittance),
           readDouble(nh, n::kTorqueAdmittanceParam, 0.0, 10.0, &s.zero_g.torque_admittance),
           readDouble(nh, n::kDampingParam, 1e-6, 1.0, &s.zero_g.damping),
           ros_params::readString(nh, n::kActionParam, &s.action),
       }) {
    if (!status.ok()) return status;
  }
  // Unset: the robot config's executor action, the name the real robot serves (robot_config/executor/action).
  if (!nh.hasParam(n::kActionParam)) ros::NodeHandle().getParam("robot_config/executor/action", s.action);
  return s;
}

Result<std::unique_ptr<BaxterSimRos>> BaxterSimRos::create(ros::NodeHandle nh, ros::NodeHandle private_nh,
                                                           const BaxterSimRosSettings& settings) {
  std::string urdf;
  if (!nh.getParam(baxter_sim_names::kRobotDescriptionParam, urdf)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "parameter " + nh.resolveName(baxter_sim_names::kRobotDescriptionParam) + " is missing");
  }
  RobotModelOptions options;  // the robot config the planner reads too, then the simulator's own held joints
  if (Status config = readRobotConfig(nh, &options); !config.ok()) return config;
  for (const auto& [joint, position] : settings.held_joint_positions) options.other_joint_positions[joint] = position;
  Result<RobotModel> model = RobotModel::fromUrdf(urdf, settings.base_link, settings.tip_link, options);
  if (!model.ok()) return model.status();
  if (!settings.initial_positions.empty() && static_cast<int>(settings.initial_positions.size()) != model->dof()) {
    return Status::error(StatusCode::kWrongJointCount, "parameter ~" +
                                                           std::string(baxter_sim_names::kInitialPositionsParam) +
                                                           " has " + std::to_string(settings.initial_positions.size()) +
                                                           " values for " + std::to_string(model->dof()) + " joints");
  }
  return std::unique_ptr<BaxterSimRos>(new BaxterSimRos(nh, private_nh, settings, std::move(model).value()));
}

BaxterSimRos::BaxterSimRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const BaxterSimRosSettings& settings,
                           RobotModel model)
    : nh_(nh),
      private_nh_(private_nh),
      settings_(settings),
      model_(std::move(model)),
      cuff_server_(private_nh_.resolveName(baxter_sim_names::kCuffServerNamespace), "", false) {
  namespace n = baxter_sim_names;
  Eigen::VectorXd initial;
  if (!settings_.initial_positions.empty()) {
    initial = Eigen::Map<const Eigen::VectorXd>(settings_.initial_positions.data(),
                                                static_cast<Eigen::Index>(settings_.initial_positions.size()));
  }
  auto disabled = std::make_shared<const DisabledPairs>(DisabledPairs::compute(model_, CollisionSettings{}));
  sim_ = std::make_unique<BaxterSim>(model_, disabled, settings_.zero_g, CollisionSettings{}, initial);

  joint_pub_ = nh_.advertise<sensor_msgs::JointState>(n::kJointStatesTopic, 10);
  state_pub_ = private_nh_.advertise<coactive_msgs::ExecutionState>(robot_names::kStateTopic, 10, true);
  trajectory_pub_ = private_nh_.advertise<coactive_msgs::Trajectory>(robot_names::kTrajectoryTopic, 1, true);
  cuff_held_pub_ = private_nh_.advertise<std_msgs::Bool>(n::kCuffHeldTopic, 1, true);
  cuff_held_pub_.publish(std_msgs::Bool());
  grasp_sub_ = private_nh_.subscribe(n::kGraspTopic, 10, &BaxterSimRos::onGrasp, this);
  wrench_sub_ = private_nh_.subscribe(n::kWrenchTopic, 10, &BaxterSimRos::onWrench, this);
  target_sub_ = private_nh_.subscribe(n::kWristTargetTopic, 10, &BaxterSimRos::onWristTarget, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / settings_.rate), &BaxterSimRos::onTimer, this);
  if (!settings_.action.empty()) {
    action_server_ = std::make_unique<ActionServer>(
        private_nh_, settings_.action, [this](ActionServer::GoalHandle goal) { onGoal(goal); },
        [this](ActionServer::GoalHandle goal) { onCancelGoal(goal); }, false);
    action_server_->start();
    ROS_INFO_NAMED(kLogger, "serving FollowJointTrajectory on %s", private_nh_.resolveName(settings_.action).c_str());
  }
  last_status_.code = coactive_msgs::Status::OK;
  updateCuffMarker(true);
  ROS_INFO_NAMED(kLogger, "simulated %s: chain %s -> %s, %d joints", model_.name().c_str(), settings_.base_link.c_str(),
                 settings_.tip_link.c_str(), model_.dof());
}

void BaxterSimRos::onGrasp(const std_msgs::BoolConstPtr& msg) {
  grasp_topic_held_ = msg->data;
  updateHeld();
}

void BaxterSimRos::onWrench(const geometry_msgs::WrenchStampedConstPtr& msg) {
  if (!finite(msg->wrench.force) || !finite(msg->wrench.torque)) {
    ROS_WARN_NAMED(kLogger, "ignored wrench: non-finite value");
    return;
  }
  Eigen::Vector3d force = vec(msg->wrench.force);
  Eigen::Vector3d torque = vec(msg->wrench.torque);
  if (msg->header.frame_id == settings_.tip_link) {
    const Eigen::Matrix3d r = sim_->toolPose().rotation();
    force = r * force;
    torque = r * torque;
  } else if (msg->header.frame_id != settings_.base_link) {
    ROS_WARN_NAMED(kLogger, "ignored wrench in frame '%s': give it in '%s' or '%s'", msg->header.frame_id.c_str(),
                   settings_.base_link.c_str(), settings_.tip_link.c_str());
    return;
  }
  sim_->setWrench(force, torque);
  wrench_time_ = ros::WallTime::now();
}

void BaxterSimRos::onWristTarget(const geometry_msgs::PoseStampedConstPtr& msg) {
  if (msg->header.frame_id != settings_.base_link || !finite(msg->pose)) {
    ROS_WARN_NAMED(kLogger, "ignored wrist target: frame '%s' (need '%s') or non-finite pose",
                   msg->header.frame_id.c_str(), settings_.base_link.c_str());
    return;
  }
  sim_->setWristTarget(normalisedPose(msg->pose));
}

void BaxterSimRos::onCuffFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback) {
  using visualization_msgs::InteractiveMarkerFeedback;
  if (!finite(feedback->pose) || feedback->header.frame_id != settings_.base_link) {
    ROS_WARN_NAMED(kLogger, "ignored cuff feedback: non-finite pose or frame '%s'", feedback->header.frame_id.c_str());
    updateCuffMarker(false);
    return;
  }
  switch (feedback->event_type) {
    case InteractiveMarkerFeedback::MOUSE_DOWN:
      cuff_held_ = true;
      updateHeld();
      break;
    case InteractiveMarkerFeedback::POSE_UPDATE:
      if (held_) sim_->setWristTarget(normalisedPose(feedback->pose));
      break;
    case InteractiveMarkerFeedback::MOUSE_UP:
      cuff_held_ = false;
      updateHeld();
      break;
    case InteractiveMarkerFeedback::MENU_SELECT:
      if (feedback->menu_entry_id == kHoldEntry || feedback->menu_entry_id == kLetGoEntry) {
        cuff_held_ = feedback->menu_entry_id == kHoldEntry;
        updateHeld();
      } else {
        ROS_WARN_NAMED(kLogger, "ignored cuff menu entry %u", feedback->menu_entry_id);
      }
      break;
    default:
      break;
  }
}

void BaxterSimRos::updateHeld() {
  const bool held = grasp_topic_held_ || cuff_held_;
  if (held == held_) return;
  held_ = held;
  std_msgs::Bool cuff;
  cuff.data = held;
  cuff_held_pub_.publish(cuff);
  if (held) {
    const Status status = sim_->grasp();
    if (status.ok()) {
      ROS_INFO_NAMED(kLogger, "wrist held: zero-G, playback paused");
    } else {
      ROS_WARN_NAMED(kLogger, "grasp ignored: %s", status.message.c_str());
    }
  } else {
    handleRelease();
  }
  publishState();
}

void BaxterSimRos::handleRelease() {
  const bool resumes = sim_->phase() == ExecutionPhase::kHeld && goal_.has_value();
  sim_->release();
  ROS_INFO_NAMED(kLogger, "%s",
                 resumes ? "wrist let go: retracing the hand-guided path, the goal goes on"
                         : "wrist let go: the arm rests where it was let go");
}

void BaxterSimRos::onTimer(const ros::TimerEvent& event) {
  double dt = 1.0 / settings_.rate;
  if (!event.last_real.isZero()) dt = std::clamp((event.current_real - event.last_real).toSec(), 0.0, 0.1);
  if ((ros::WallTime::now() - wrench_time_).toSec() > settings_.wrench_timeout) {
    sim_->setWrench(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  sim_->step(dt);
  publishJointStates();
  updateGoal();
  const bool active = sim_->phase() == ExecutionPhase::kExecuting || sim_->phase() == ExecutionPhase::kHeld;
  ++idle_ticks_;
  if (active || sim_->phase() != published_phase_ || idle_ticks_ >= static_cast<int>(settings_.rate / 2.0)) {
    publishState();
  }
  if (++cuff_ticks_ >= static_cast<int>(settings_.rate / 10.0) && !cuff_held_) {
    cuff_ticks_ = 0;
    updateCuffMarker(false);
  }
}

Result<Trajectory> BaxterSimRos::goalTrajectory(const control_msgs::FollowJointTrajectoryGoal& goal) const {
  const trajectory_msgs::JointTrajectory& in = goal.trajectory;
  const std::vector<std::string>& chain = model_.jointNames();
  std::vector<int> column(chain.size(), -1);  // chain joint -> index in the goal
  for (std::size_t k = 0; k < in.joint_names.size(); ++k) {
    const auto found = std::find(chain.begin(), chain.end(), in.joint_names[k]);
    if (found == chain.end()) {
      return Status::error(StatusCode::kUnknownJoint, "joint '" + in.joint_names[k] + "' is not in the chain");
    }
    column[static_cast<std::size_t>(found - chain.begin())] = static_cast<int>(k);
  }
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (column[i] < 0 || in.joint_names.size() != chain.size()) {
      return Status::error(StatusCode::kWrongJointCount,
                           "the goal must name each of the " + std::to_string(chain.size()) + " chain joints once");
    }
  }
  if (in.points.empty()) return Status::error(StatusCode::kWaypointCountMismatch, "the goal has no points");
  Trajectory out;
  out.id = "follow_joint_trajectory";
  out.scene_id = out.id;
  out.joint_names = chain;
  Waypoint now;  // where the arm is, at time 0
  now.positions = sim_->positions();
  if (in.points.front().time_from_start.toSec() > 0.0) out.waypoints.push_back(now);
  double last = 0.0;
  for (std::size_t p = 0; p < in.points.size(); ++p) {
    const trajectory_msgs::JointTrajectoryPoint& point = in.points[p];
    const double t = point.time_from_start.toSec();
    if (point.positions.size() != chain.size() || !std::isfinite(t) || t < last) {
      return Status::error(StatusCode::kInvalidTrajectory,
                           "point " + std::to_string(p) + ": wrong number of positions or a time going back");
    }
    Waypoint w;
    w.time = t;
    w.positions.resize(model_.dof());
    for (std::size_t i = 0; i < chain.size(); ++i)
      w.positions[static_cast<Eigen::Index>(i)] = point.positions[column[i]];
    out.waypoints.push_back(w);
    last = t;
  }
  if (out.waypoints.size() == 1) out.waypoints.insert(out.waypoints.begin(), now);
  return out;
}

void BaxterSimRos::onGoal(ActionServer::GoalHandle goal) {
  using Result = control_msgs::FollowJointTrajectoryResult;
  const auto refuse = [&](int code, const std::string& why) {
    Result result;
    result.error_code = code;
    result.error_string = why;
    ROS_WARN_NAMED(kLogger, "FollowJointTrajectory goal rejected: %s", why.c_str());
    goal.setRejected(result, why);
  };
  const coactive::Result<Trajectory> trajectory = goalTrajectory(*goal.getGoal());
  if (!trajectory.ok()) {
    return refuse(
        trajectory.status().code == StatusCode::kInvalidTrajectory ? Result::INVALID_GOAL : Result::INVALID_JOINTS,
        trajectory.status().message);
  }
  Scene scene;  // a goal has no scene: the robot alone
  scene.id = trajectory->scene_id;
  scene.frame_id = model_.baseLink();
  scene.joint_names = model_.jointNames();
  scene.start = trajectory->waypoints.front().positions;
  scene.goal = model_.toolPose(trajectory->waypoints.back().positions);
  scene.held.name = "nothing";
  scene.held.shape = Shape::sphere(0.01);
  const Status status = sim_->execute(scene, trajectory.value(), 1.0);
  if (!status.ok()) return refuse(Result::INVALID_GOAL, status.message);
  abortGoal("replaced by a new goal");
  goal.setAccepted();
  goal_ = goal;
  ++execution_id_;
  trajectory_pub_.publish(conversions::toMsg(trajectory.value()));
  ROS_INFO_NAMED(kLogger, "FollowJointTrajectory goal: %zu points, %.1f s", trajectory->size(), trajectory->duration());
  publishState();
}

void BaxterSimRos::onCancelGoal(ActionServer::GoalHandle goal) {
  if (!goal_ || !(goal == *goal_)) return;
  sim_->stop();
  control_msgs::FollowJointTrajectoryResult result;
  result.error_string = "cancelled: the arm stopped where it was";
  goal_->setCanceled(result, result.error_string);
  goal_.reset();
  ROS_INFO_NAMED(kLogger, "FollowJointTrajectory goal cancelled%s", held_ ? " (the wrist is held: zero-G)" : "");
  publishState();
}

void BaxterSimRos::abortGoal(const std::string& why) {
  if (!goal_) return;
  control_msgs::FollowJointTrajectoryResult result;
  result.error_code = control_msgs::FollowJointTrajectoryResult::PATH_TOLERANCE_VIOLATED;
  result.error_string = why;
  goal_->setAborted(result, why);
  goal_.reset();
}

void BaxterSimRos::updateGoal() {
  if (!goal_) return;
  if (sim_->phase() == ExecutionPhase::kFinished) {
    control_msgs::FollowJointTrajectoryResult result;
    result.error_code = control_msgs::FollowJointTrajectoryResult::SUCCESSFUL;
    goal_->setSucceeded(result);
    goal_.reset();
    return;
  }
  if (++feedback_ticks_ < static_cast<int>(settings_.rate / 10.0)) return;
  feedback_ticks_ = 0;
  control_msgs::FollowJointTrajectoryFeedback feedback;
  feedback.header.stamp = ros::Time::now();
  feedback.joint_names = model_.jointNames();
  const Eigen::VectorXd desired = sampleJoints(sim_->trajectory(), sim_->time());
  const Eigen::VectorXd& actual = sim_->positions();
  feedback.desired.positions.assign(desired.data(), desired.data() + desired.size());
  feedback.desired.time_from_start = ros::Duration(sim_->time());
  feedback.actual.positions.assign(actual.data(), actual.data() + actual.size());
  feedback.actual.time_from_start = feedback.desired.time_from_start;
  const Eigen::VectorXd error = desired - actual;
  feedback.error.positions.assign(error.data(), error.data() + error.size());
  goal_->publishFeedback(feedback);
}

void BaxterSimRos::publishJointStates() {
  sensor_msgs::JointState joints;
  joints.header.stamp = ros::Time::now();
  joints.name = model_.jointNames();
  const Eigen::VectorXd& q = sim_->positions();
  joints.position.assign(q.data(), q.data() + q.size());
  for (const auto& [name, position] : model_.otherJointPositions()) {
    joints.name.push_back(name);
    joints.position.push_back(position);
  }
  joint_pub_.publish(joints);
}

void BaxterSimRos::publishState() {
  coactive_msgs::ExecutionState state;
  state.header.stamp = ros::Time::now();
  state.header.frame_id = settings_.base_link;
  state.state = static_cast<std::uint8_t>(sim_->phase());
  state.execution_id = execution_id_;
  state.trajectory_id = sim_->trajectory().id;
  state.progress = sim_->progress();
  state.time_from_start = sim_->time();
  state.next_waypoint = static_cast<std::uint32_t>(sim_->nextWaypoint());
  state.joint_names = model_.jointNames();
  const Eigen::VectorXd& q = sim_->positions();
  state.positions.assign(q.data(), q.data() + q.size());
  state.tool_pose = conversions::toMsg(sim_->toolPose());
  state.in_collision = sim_->inCollision();
  state.last_status = last_status_;
  state_pub_.publish(state);
  published_phase_ = sim_->phase();
  idle_ticks_ = 0;
}

void BaxterSimRos::updateCuffMarker(bool full) {
  const geometry_msgs::Pose pose = conversions::toMsg(sim_->toolPose());
  if (!full && cuff_server_.setPose(kCuffMarker, pose)) {
    cuff_server_.applyChanges();
    return;
  }
  visualization_msgs::InteractiveMarker marker;
  marker.header.frame_id = settings_.base_link;
  marker.name = kCuffMarker;
  marker.description = "cuff: press to hold the wrist";
  marker.pose = pose;
  marker.scale = 0.2f;
  visualization_msgs::InteractiveMarkerControl ring;
  ring.name = "hold";
  ring.orientation.w = 1.0;
  ring.interaction_mode = visualization_msgs::InteractiveMarkerControl::MOVE_ROTATE_3D;
  ring.always_visible = true;
  visualization_msgs::Marker cylinder;
  cylinder.type = visualization_msgs::Marker::CYLINDER;
  cylinder.pose.orientation.w = 1.0;
  cylinder.pose.position.z = -0.12;
  cylinder.scale.x = cylinder.scale.y = 0.09;
  cylinder.scale.z = 0.06;
  cylinder.color.r = 0.9f;
  cylinder.color.g = 0.7f;
  cylinder.color.b = 0.1f;
  cylinder.color.a = 0.6f;
  ring.markers.push_back(cylinder);
  marker.controls.push_back(ring);
  for (const std::uint32_t id : {kHoldEntry, kLetGoEntry}) {
    visualization_msgs::MenuEntry entry;
    entry.id = id;
    entry.title = id == kHoldEntry ? "hold wrist (zero-G)" : "let go";
    entry.command_type = visualization_msgs::MenuEntry::FEEDBACK;
    marker.menu_entries.push_back(entry);
  }
  cuff_server_.insert(marker,
                      [this](const visualization_msgs::InteractiveMarkerFeedbackConstPtr& f) { onCuffFeedback(f); });
  cuff_server_.applyChanges();
}

}  // namespace sim
}  // namespace coactive
