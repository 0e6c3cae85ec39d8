#include "coactive_ros/conversions.h"

#include <cmath>

namespace coactive {
namespace conversions {
namespace {

static_assert(coactive_msgs::Status::OK == static_cast<int>(StatusCode::kOk), "status codes diverge");
static_assert(coactive_msgs::Status::WRONG_JOINT_COUNT == static_cast<int>(StatusCode::kWrongJointCount), "");
static_assert(coactive_msgs::Status::INDEX_OUT_OF_RANGE == static_cast<int>(StatusCode::kIndexOutOfRange), "");
static_assert(coactive_msgs::Status::INVALID_TRAJECTORY == static_cast<int>(StatusCode::kInvalidTrajectory), "");
static_assert(coactive_msgs::Status::DEADLINE_EXCEEDED == static_cast<int>(StatusCode::kDeadlineExceeded), "");
static_assert(coactive_msgs::CorrectWaypoint::Response::REPLANNED == static_cast<int>(CorrectionMethod::kReplanned),
              "");
static_assert(coactive_msgs::Status::TARGET_UNREACHABLE == static_cast<int>(StatusCode::kTargetUnreachable), "");
static_assert(coactive_msgs::Status::INVALID_FEEDBACK_TYPE == static_cast<int>(StatusCode::kInvalidFeedbackType), "");
static_assert(coactive_msgs::Status::INTERNAL_ERROR == static_cast<int>(StatusCode::kInternalError), "");
static_assert(coactive_msgs::SceneObject::HUMAN == static_cast<int>(Attribute::kHuman), "attributes diverge");
static_assert(coactive_msgs::Scene::HUMAN_CENTRIC == static_cast<int>(TaskCategory::kHumanCentric), "");
static_assert(coactive_msgs::Scene::INSERT == static_cast<int>(Activity::kInsert), "");

bool finite(const geometry_msgs::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) && std::isfinite(p.orientation.z) &&
         std::isfinite(p.orientation.w);
}

bool finite(const geometry_msgs::Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

Eigen::Vector3d pointFromMsg(const geometry_msgs::Point& p) { return Eigen::Vector3d(p.x, p.y, p.z); }

Result<Shape> shapeFromMsg(const shape_msgs::SolidPrimitive& msg, const std::string& where) {
  Shape shape;
  std::size_t expected = 0;
  switch (msg.type) {
    case shape_msgs::SolidPrimitive::BOX:
      shape.type = Shape::Type::kBox;
      expected = 3;
      break;
    case shape_msgs::SolidPrimitive::CYLINDER:
      shape.type = Shape::Type::kCylinder;
      expected = 2;
      break;
    case shape_msgs::SolidPrimitive::SPHERE:
      shape.type = Shape::Type::kSphere;
      expected = 1;
      break;
    default:
      return Status::error(StatusCode::kInvalidShape,
                           where + ": shape type " + std::to_string(msg.type) + " is not BOX, CYLINDER or SPHERE");
  }
  if (msg.dimensions.size() != expected) {
    return Status::error(StatusCode::kInvalidShape, where + ": a " + shapeTypeName(shape.type) + " needs " +
                                                        std::to_string(expected) + " dimensions, got " +
                                                        std::to_string(msg.dimensions.size()));
  }
  if (shape.type == Shape::Type::kBox) {
    shape.dimensions = Eigen::Vector3d(msg.dimensions[0], msg.dimensions[1], msg.dimensions[2]);
  } else if (shape.type == Shape::Type::kCylinder) {
    shape.dimensions = Eigen::Vector3d(msg.dimensions[shape_msgs::SolidPrimitive::CYLINDER_RADIUS],
                                       msg.dimensions[shape_msgs::SolidPrimitive::CYLINDER_HEIGHT], 0.0);
  } else {
    shape.dimensions = Eigen::Vector3d(msg.dimensions[0], 0.0, 0.0);
  }
  Status status = shape.validate(where);
  if (!status.ok()) return status;
  return shape;
}

shape_msgs::SolidPrimitive toMsg(const Shape& shape) {
  shape_msgs::SolidPrimitive msg;
  switch (shape.type) {
    case Shape::Type::kBox:
      msg.type = shape_msgs::SolidPrimitive::BOX;
      msg.dimensions = {shape.dimensions.x(), shape.dimensions.y(), shape.dimensions.z()};
      break;
    case Shape::Type::kCylinder:
      msg.type = shape_msgs::SolidPrimitive::CYLINDER;
      msg.dimensions.resize(2);
      msg.dimensions[shape_msgs::SolidPrimitive::CYLINDER_HEIGHT] = shape.dimensions.y();
      msg.dimensions[shape_msgs::SolidPrimitive::CYLINDER_RADIUS] = shape.dimensions.x();
      break;
    case Shape::Type::kSphere:
      msg.type = shape_msgs::SolidPrimitive::SPHERE;
      msg.dimensions = {shape.dimensions.x()};
      break;
  }
  return msg;
}

Result<AttributeSet> attributesFromMsg(const std::vector<uint8_t>& values, const std::string& where) {
  AttributeSet set;
  for (uint8_t value : values) {
    if (value >= kNumAttributes) {
      return Status::error(StatusCode::kInvalidArgument,
                           where + ": attribute value " + std::to_string(value) + " is not in HEAVY..HUMAN (0..6)");
    }
    set.set(value);
  }
  return set;
}

std::vector<uint8_t> toMsg(const AttributeSet& set) {
  std::vector<uint8_t> values;
  for (int i = 0; i < kNumAttributes; ++i) {
    if (set.test(i)) values.push_back(static_cast<uint8_t>(i));
  }
  return values;
}

Result<Eigen::Isometry3d> poseFromMsg(const geometry_msgs::Pose& msg, const std::string& where) {
  if (!finite(msg)) return Status::error(StatusCode::kNonFinite, where + " contains NaN or infinity");
  const double norm = std::sqrt(msg.orientation.x * msg.orientation.x + msg.orientation.y * msg.orientation.y +
                                msg.orientation.z * msg.orientation.z + msg.orientation.w * msg.orientation.w);
  if (std::abs(norm - 1.0) > 1e-3) {
    return Status::error(StatusCode::kInvalidArgument,
                         where + " has a quaternion of norm " + std::to_string(norm) + " (must be unit)");
  }
  return fromMsg(msg);
}

}  // namespace

Eigen::Isometry3d fromMsg(const geometry_msgs::Pose& pose) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  if (q.norm() > 1e-12) result.linear() = q.normalized().toRotationMatrix();
  return result;
}

geometry_msgs::Pose toMsg(const Eigen::Isometry3d& pose) {
  geometry_msgs::Pose msg;
  msg.position.x = pose.translation().x();
  msg.position.y = pose.translation().y();
  msg.position.z = pose.translation().z();
  const Eigen::Quaterniond q(pose.linear());
  msg.orientation.x = q.x();
  msg.orientation.y = q.y();
  msg.orientation.z = q.z();
  msg.orientation.w = q.w();
  return msg;
}

geometry_msgs::Point toPointMsg(const Eigen::Vector3d& point) {
  geometry_msgs::Point msg;
  msg.x = point.x();
  msg.y = point.y();
  msg.z = point.z();
  return msg;
}

Result<Scene> sceneFromMsg(const coactive_msgs::Scene& msg) {
  Scene scene;
  scene.id = msg.id;
  scene.frame_id = msg.header.frame_id;
  scene.robot = msg.robot;
  scene.arm = msg.arm;
  scene.environment = msg.environment;
  if (msg.category > coactive_msgs::Scene::HUMAN_CENTRIC) {
    return Status::error(StatusCode::kInvalidArgument,
                         "scene.category " + std::to_string(msg.category) + " is unknown");
  }
  if (msg.activity > coactive_msgs::Scene::INSERT) {
    return Status::error(StatusCode::kInvalidArgument,
                         "scene.activity " + std::to_string(msg.activity) + " is unknown");
  }
  scene.category = static_cast<TaskCategory>(msg.category);
  scene.activity = static_cast<Activity>(msg.activity);
  scene.joint_names = msg.joint_names;
  scene.start = Eigen::Map<const Eigen::VectorXd>(msg.start_positions.data(),
                                                  static_cast<Eigen::Index>(msg.start_positions.size()));
  Result<Eigen::Isometry3d> goal = poseFromMsg(msg.goal_pose, "scene.goal_pose");
  if (!goal.ok()) return goal.status();
  scene.goal = goal.value();

  scene.held.name = msg.held_object.name;
  scene.held.type = msg.held_object.type;
  Result<Shape> held_shape = shapeFromMsg(msg.held_object.shape, "scene.held_object.shape");
  if (!held_shape.ok()) return held_shape.status();
  scene.held.shape = held_shape.value();
  Result<AttributeSet> held_attributes = attributesFromMsg(msg.held_object.attributes, "scene.held_object.attributes");
  if (!held_attributes.ok()) return held_attributes.status();
  scene.held.attributes = held_attributes.value();
  Result<Eigen::Isometry3d> grasp = poseFromMsg(msg.held_object.grasp, "scene.held_object.grasp");
  if (!grasp.ok()) return grasp.status();
  scene.held.grasp = grasp.value();

  scene.objects.reserve(msg.objects.size());
  for (std::size_t i = 0; i < msg.objects.size(); ++i) {
    const coactive_msgs::SceneObject& o = msg.objects[i];
    const std::string where = "scene.objects[" + std::to_string(i) + "] '" + o.id + "'";
    SceneObject object;
    object.id = o.id;
    object.type = o.type;
    Result<Shape> shape = shapeFromMsg(o.shape, where + ".shape");
    if (!shape.ok()) return shape.status();
    object.shape = shape.value();
    Result<Eigen::Isometry3d> pose = poseFromMsg(o.pose, where + ".pose");
    if (!pose.ok()) return pose.status();
    object.pose = pose.value();
    Result<AttributeSet> attributes = attributesFromMsg(o.attributes, where + ".attributes");
    if (!attributes.ok()) return attributes.status();
    object.attributes = attributes.value();
    object.is_table = o.is_table;
    object.is_human = o.is_human;
    if (object.is_human) object.attributes.set(static_cast<int>(Attribute::kHuman));
    scene.objects.push_back(object);
  }
  Status status = scene.validate();
  if (!status.ok()) return status;
  return scene;
}

coactive_msgs::Scene toMsg(const Scene& scene) {
  coactive_msgs::Scene msg;
  msg.id = scene.id;
  msg.header.frame_id = scene.frame_id;
  msg.robot = scene.robot;
  msg.arm = scene.arm;
  msg.environment = scene.environment;
  msg.category = static_cast<uint8_t>(scene.category);
  msg.activity = static_cast<uint8_t>(scene.activity);
  msg.joint_names = scene.joint_names;
  msg.start_positions.assign(scene.start.data(), scene.start.data() + scene.start.size());
  msg.goal_pose = toMsg(scene.goal);
  msg.held_object.name = scene.held.name;
  msg.held_object.type = scene.held.type;
  msg.held_object.shape = toMsg(scene.held.shape);
  msg.held_object.attributes = toMsg(scene.held.attributes);
  msg.held_object.grasp = toMsg(scene.held.grasp);
  for (const SceneObject& object : scene.objects) {
    coactive_msgs::SceneObject o;
    o.id = object.id;
    o.type = object.type;
    o.shape = toMsg(object.shape);
    o.pose = toMsg(object.pose);
    o.attributes = toMsg(object.attributes);
    o.is_table = object.is_table;
    o.is_human = object.is_human;
    msg.objects.push_back(o);
  }
  return msg;
}

Result<Trajectory> jointPathFromMsg(const trajectory_msgs::JointTrajectory& msg) {
  Trajectory trajectory;
  trajectory.joint_names = msg.joint_names;
  const std::size_t dof = msg.joint_names.size();
  trajectory.waypoints.resize(msg.points.size());
  for (std::size_t i = 0; i < msg.points.size(); ++i) {
    const trajectory_msgs::JointTrajectoryPoint& point = msg.points[i];
    const std::string where = "joint_trajectory.points[" + std::to_string(i) + "]";
    if (point.positions.size() != dof) {
      return Status::error(StatusCode::kWrongJointCount, where + " has " + std::to_string(point.positions.size()) +
                                                             " positions for " + std::to_string(dof) + " joint_names");
    }
    Waypoint& waypoint = trajectory.waypoints[i];
    waypoint.positions = Eigen::Map<const Eigen::VectorXd>(point.positions.data(), static_cast<Eigen::Index>(dof));
    if (!waypoint.positions.allFinite()) {
      return Status::error(StatusCode::kNonFinite, where + ".positions contains NaN or infinity");
    }
    waypoint.time = point.time_from_start.toSec();
    // Velocities and accelerations are optional (empty), else one finite value per joint.
    const std::pair<const std::vector<double>*, Eigen::VectorXd*> rates[] = {
        {&point.velocities, &waypoint.velocities}, {&point.accelerations, &waypoint.accelerations}};
    for (const auto& [values, target] : rates) {
      if (values->empty()) continue;
      const char* field = values == &point.velocities ? "velocities" : "accelerations";
      if (values->size() != dof) {
        return Status::error(StatusCode::kWrongJointCount, where + " has " + std::to_string(values->size()) + " " +
                                                               field + " for " + std::to_string(dof) + " joint_names");
      }
      *target = Eigen::Map<const Eigen::VectorXd>(values->data(), static_cast<Eigen::Index>(dof));
      if (!target->allFinite()) {
        return Status::error(StatusCode::kNonFinite, where + "." + field + " contains NaN or infinity");
      }
    }
  }
  return trajectory;
}

Result<Trajectory> trajectoryFromMsg(const coactive_msgs::Trajectory& msg) {
  Result<Trajectory> path = jointPathFromMsg(msg.joint_trajectory);
  if (!path.ok()) return path.status();
  Trajectory trajectory = std::move(path).value();
  trajectory.id = msg.id;
  trajectory.scene_id = msg.scene_id;
  trajectory.generator = msg.generator;
  const std::size_t n = trajectory.waypoints.size();
  auto mismatch = [&](const char* field, std::size_t size) {
    return Status::error(StatusCode::kWaypointCountMismatch, "trajectory '" + msg.id + "': " + field + " has " +
                                                                 std::to_string(size) + " entries for " +
                                                                 std::to_string(n) + " waypoints");
  };
  if (msg.object_poses.size() != n) return mismatch("object_poses", msg.object_poses.size());
  if (msg.tool_poses.size() != n) return mismatch("tool_poses", msg.tool_poses.size());
  if (msg.shoulder_positions.size() != n) return mismatch("shoulder_positions", msg.shoulder_positions.size());
  if (msg.elbow_positions.size() != n) return mismatch("elbow_positions", msg.elbow_positions.size());
  if (msg.wrist_positions.size() != n) return mismatch("wrist_positions", msg.wrist_positions.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string where = "trajectory '" + msg.id + "' waypoint " + std::to_string(i);
    if (!finite(msg.object_poses[i]) || !finite(msg.tool_poses[i]) || !finite(msg.shoulder_positions[i]) ||
        !finite(msg.elbow_positions[i]) || !finite(msg.wrist_positions[i])) {
      return Status::error(StatusCode::kNonFinite, where + ": an annotation contains NaN or infinity");
    }
    for (const geometry_msgs::Pose* pose : {&msg.object_poses[i], &msg.tool_poses[i]}) {
      const auto& q = pose->orientation;
      const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
      if (std::abs(norm - 1.0) > 0.1) {
        return Status::error(StatusCode::kInvalidArgument,
                             where + ": " + (pose == &msg.object_poses[i] ? "object" : "tool") +
                                 " pose orientation has norm " + std::to_string(norm) + " (must be a unit quaternion)");
      }
    }
    if (i > 0 && trajectory.waypoints[i].time < trajectory.waypoints[i - 1].time) {
      return Status::error(StatusCode::kInvalidArgument, where + ": time_from_start goes back from " +
                                                             std::to_string(trajectory.waypoints[i - 1].time) + " to " +
                                                             std::to_string(trajectory.waypoints[i].time) + " s");
    }
    Waypoint& waypoint = trajectory.waypoints[i];
    waypoint.object = fromMsg(msg.object_poses[i]);
    waypoint.tool = fromMsg(msg.tool_poses[i]);
    waypoint.shoulder = pointFromMsg(msg.shoulder_positions[i]);
    waypoint.elbow = pointFromMsg(msg.elbow_positions[i]);
    waypoint.wrist = pointFromMsg(msg.wrist_positions[i]);
    if (!std::isfinite(waypoint.time)) return Status::error(StatusCode::kNonFinite, where + ": time is not finite");
  }
  return trajectory;
}

coactive_msgs::Trajectory toMsg(const Trajectory& trajectory) {
  coactive_msgs::Trajectory msg;
  msg.id = trajectory.id;
  msg.scene_id = trajectory.scene_id;
  msg.generator = trajectory.generator;
  msg.joint_trajectory.joint_names = trajectory.joint_names;
  msg.joint_trajectory.points.resize(trajectory.waypoints.size());
  for (std::size_t i = 0; i < trajectory.waypoints.size(); ++i) {
    const Waypoint& waypoint = trajectory.waypoints[i];
    trajectory_msgs::JointTrajectoryPoint& point = msg.joint_trajectory.points[i];
    point.positions.assign(waypoint.positions.data(), waypoint.positions.data() + waypoint.positions.size());
    point.velocities.assign(waypoint.velocities.data(), waypoint.velocities.data() + waypoint.velocities.size());
    point.accelerations.assign(waypoint.accelerations.data(),
                               waypoint.accelerations.data() + waypoint.accelerations.size());
    point.time_from_start = ros::Duration(waypoint.time);
    msg.object_poses.push_back(toMsg(waypoint.object));
    msg.tool_poses.push_back(toMsg(waypoint.tool));
    msg.shoulder_positions.push_back(toPointMsg(waypoint.shoulder));
    msg.elbow_positions.push_back(toPointMsg(waypoint.elbow));
    msg.wrist_positions.push_back(toPointMsg(waypoint.wrist));
  }
  return msg;
}

coactive_msgs::Status toMsg(const Status& status) {
  // A message quotes ids and names from the request; however long those were, the answer stays small.
  constexpr std::size_t kMaxMessage = 2000;
  coactive_msgs::Status msg;
  msg.code = static_cast<uint8_t>(status.code);
  msg.message = status.message.size() <= kMaxMessage ? status.message
                                                     : status.message.substr(0, kMaxMessage) + "... (" +
                                                           std::to_string(status.message.size()) + " characters)";
  return msg;
}

Status fromMsg(const coactive_msgs::Status& msg) { return {static_cast<StatusCode>(msg.code), msg.message}; }

Result<Eigen::Isometry3d> unitPoseFromMsg(const geometry_msgs::Pose& pose, const std::string& field) {
  const auto& p = pose.position;
  const auto& q = pose.orientation;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
      !std::isfinite(q.z) || !std::isfinite(q.w)) {
    return Status::error(StatusCode::kNonFinite, field + " contains NaN or infinity");
  }
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::abs(norm - 1.0) > 1e-3) {
    return Status::error(StatusCode::kInvalidArgument,
                         field + " orientation has norm " + std::to_string(norm) + " (must be a unit quaternion)");
  }
  return fromMsg(pose);
}

Result<CorrectionRequest> correctionRequestFromMsg(const coactive_msgs::CorrectWaypoint::Request& msg) {
  using Request = coactive_msgs::CorrectWaypoint::Request;
  const bool several = !msg.waypoint_indices.empty();
  const std::vector<std::uint32_t> indices =
      several ? msg.waypoint_indices : std::vector<std::uint32_t>{msg.waypoint_index};
  CorrectionRequest request;
  request.span_begin = msg.span_begin;
  request.span_end = msg.span_end;
  request.time_budget = msg.time_budget;
  request.stop_at_contact = msg.stop_at_contact;
  if (!std::isfinite(msg.time_budget)) return Status::error(StatusCode::kNonFinite, "time_budget is not finite");
  if (msg.mode == Request::TOOL_POSE) {
    if (several && msg.tool_poses.size() != indices.size()) {
      return Status::error(StatusCode::kWaypointCountMismatch,
                           "tool_poses has " + std::to_string(msg.tool_poses.size()) + " entries for " +
                               std::to_string(indices.size()) + " waypoint_indices");
    }
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const std::string field = several ? "tool_poses[" + std::to_string(k) + "]" : "tool_pose";
      Result<Eigen::Isometry3d> pose = unitPoseFromMsg(several ? msg.tool_poses[k] : msg.tool_pose, field);
      if (!pose.ok()) return pose.status();
      request.targets.push_back(WaypointTarget::toolPose(indices[k], pose.value()));
    }
  } else if (msg.mode == Request::JOINT_POSITIONS) {
    const std::size_t values = msg.joint_positions.size();
    if (values == 0 || values % indices.size() != 0) {
      return Status::error(StatusCode::kWrongJointCount, "joint_positions has " + std::to_string(values) +
                                                             " values, not a multiple of the " +
                                                             std::to_string(indices.size()) + " waypoints");
    }
    const std::size_t dof = values / indices.size();
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const Eigen::VectorXd q =
          Eigen::Map<const Eigen::VectorXd>(msg.joint_positions.data() + k * dof, static_cast<Eigen::Index>(dof));
      request.targets.push_back(WaypointTarget::jointPositions(indices[k], q));
    }
  } else {
    return Status::error(StatusCode::kInvalidArgument,
                         "mode " + std::to_string(msg.mode) + " is neither TOOL_POSE nor JOINT_POSITIONS");
  }
  return request;
}

void toMsg(const CorrectionRequest& request, coactive_msgs::CorrectWaypoint::Request* msg) {
  using Request = coactive_msgs::CorrectWaypoint::Request;
  const bool joints = !request.targets.empty() && request.targets.front().mode == WaypointTarget::Mode::kJointPositions;
  msg->mode = joints ? Request::JOINT_POSITIONS : Request::TOOL_POSE;
  msg->waypoint_indices.clear();
  msg->tool_poses.clear();
  msg->joint_positions.clear();
  for (const WaypointTarget& target : request.targets) {
    msg->waypoint_indices.push_back(static_cast<std::uint32_t>(target.waypoint));
    if (joints) {
      msg->joint_positions.insert(msg->joint_positions.end(), target.joint_positions.data(),
                                  target.joint_positions.data() + target.joint_positions.size());
    } else {
      msg->tool_poses.push_back(toMsg(target.tool_pose));
    }
  }
  if (request.targets.size() == 1) {
    msg->waypoint_index = msg->waypoint_indices.front();
    if (!joints) msg->tool_pose = msg->tool_poses.front();
  }
  msg->span_begin = static_cast<std::uint32_t>(request.span_begin);
  msg->span_end = static_cast<std::uint32_t>(request.span_end);
  msg->time_budget = request.time_budget;
  msg->stop_at_contact = request.stop_at_contact;
}

void toMsg(const CorrectionResult& result, coactive_msgs::CorrectWaypoint::Response* msg) {
  msg->trajectory = toMsg(result.trajectory);
  msg->waypoint_positions.clear();
  for (const Eigen::VectorXd& q : result.positions) {
    msg->waypoint_positions.insert(msg->waypoint_positions.end(), q.data(), q.data() + q.size());
  }
  msg->method = static_cast<std::uint8_t>(result.method);
  msg->smoothness_shown = result.smoothness_shown;
  msg->smoothness_corrected = result.smoothness_corrected;
  msg->smoothness_required = result.smoothness_required;
}

Result<CorrectionResult> correctionResultFromMsg(const coactive_msgs::CorrectWaypoint::Response& msg) {
  Result<Trajectory> trajectory = trajectoryFromMsg(msg.trajectory);
  if (!trajectory.ok()) return trajectory.status();
  if (msg.method > static_cast<std::uint8_t>(CorrectionMethod::kReplanned)) {
    return Status::error(StatusCode::kInvalidArgument, "method " + std::to_string(msg.method) + " is unknown");
  }
  CorrectionResult result;
  result.trajectory = std::move(trajectory).value();
  result.method = static_cast<CorrectionMethod>(msg.method);
  result.message = msg.status.message;
  result.smoothness_shown = msg.smoothness_shown;
  result.smoothness_corrected = msg.smoothness_corrected;
  result.smoothness_required = msg.smoothness_required;
  const std::size_t dof = result.trajectory.joint_names.size();
  for (std::size_t k = 0; dof > 0 && k + dof <= msg.waypoint_positions.size(); k += dof) {
    result.positions.push_back(
        Eigen::Map<const Eigen::VectorXd>(msg.waypoint_positions.data() + k, static_cast<Eigen::Index>(dof)));
  }
  return result;
}

}  // namespace conversions
}  // namespace coactive
