#include "coactive_planner/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include "coactive_core/scene_yaml.h"

namespace coactive {
namespace {

enum class JointType { kRevolute, kPrismatic };

/// One movable chain joint: child frame = previous frame * origin * motion(axis, q).
struct ChainJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< from the previous movable joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Quaterniond q(w, x, y, z);
  if (q.norm() > 1e-12) result.linear() = q.normalized().toRotationMatrix();
  return result;
}

Eigen::Isometry3d jointMotion(JointType type, const Eigen::Vector3d& axis, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (type == JointType::kRevolute) {
    motion.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  } else {
    motion.translation() = q * axis;
  }
  return motion;
}

bool isMovable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

Eigen::Isometry3d jointTransform(const urdf::Joint& joint, double q) {
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  Eigen::Isometry3d transform = toEigen(joint.parent_to_joint_origin_transform);
  if (!isMovable(joint) || axis.norm() < 1e-12) return transform;
  const JointType type = joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
  return transform * jointMotion(type, axis.normalized(), q);
}

constexpr double kContinuousRange = 2.0 * M_PI;

/// Parses the URDF and checks that both chain ends exist.
Result<urdf::ModelInterfaceSharedPtr> parseUrdf(const std::string& urdf_xml, const std::string& base_link,
                                                const std::string& tip_link) {
  if (urdf_xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    return Status::error(StatusCode::kInvalidArgument, "robot description is empty");
  }
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(urdf_xml);
  if (!urdf_model) return Status::error(StatusCode::kInvalidArgument, "robot description is not a valid URDF");
  if (!urdf_model->getLink(base_link)) {
    return Status::error(StatusCode::kUnknownLink,
                         "base link '" + base_link + "' is not in robot '" + urdf_model->getName() + "'");
  }
  if (!urdf_model->getLink(tip_link)) {
    return Status::error(StatusCode::kUnknownLink,
                         "tip link '" + tip_link + "' is not in robot '" + urdf_model->getName() + "'");
  }
  return urdf_model;
}

/// Every joint from the base down to the tip, in that order (fixed ones included).
Result<std::vector<urdf::JointConstSharedPtr>> chainJoints(const urdf::ModelInterface& urdf_model,
                                                           const std::string& base_link, const std::string& tip_link) {
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr link = urdf_model.getLink(tip_link); link->name != base_link;) {
    urdf::JointConstSharedPtr parent_joint = link->parent_joint;
    if (!parent_joint) {
      return Status::error(StatusCode::kUnknownLink,
                           "tip link '" + tip_link + "' is not below base link '" + base_link + "'");
    }
    chain.push_back(parent_joint);
    link = urdf_model.getLink(parent_joint->parent_link_name);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

/// Planning limits of a movable chain joint; a missing velocity limit becomes 1.0 with a warning.
Result<JointLimits> chainJointLimits(const urdf::Joint& joint, std::vector<std::string>* warnings) {
  JointLimits limits;
  if (joint.type == urdf::Joint::CONTINUOUS) {
    // Two full turns either way: paths through +-pi stay continuous (no wrap jumps between waypoints).
    limits.continuous = true;
    limits.lower = -kContinuousRange;
    limits.upper = kContinuousRange;
  } else if (joint.limits) {
    limits.lower = joint.limits->lower;
    limits.upper = joint.limits->upper;
  }
  if (joint.limits && joint.limits->velocity > 0.0) {
    limits.velocity = joint.limits->velocity;
  } else {
    warnings->push_back("joint '" + joint.name + "' has no positive velocity limit; using 1.0");
  }
  limits.acceleration = kDefaultAccelerationPerVelocity * limits.velocity;
  if (!(limits.lower < limits.upper)) {
    return Status::error(StatusCode::kInvalidArgument, "joint '" + joint.name + "' has an empty position range [" +
                                                           std::to_string(limits.lower) + ", " +
                                                           std::to_string(limits.upper) + "]");
  }
  return limits;
}

/// Meshes already loaded while building one model, by URI and scale (Baxter's two arms share their meshes).
using MeshCache = std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const CollisionMesh>>;

/// The geometry of one URDF collision element: its primitive or its loaded mesh (in `*out`), or nothing (unknown
/// types, non-positive sizes, and with drop_unloadable_meshes a mesh that cannot be loaded: each left out with a
/// warning). A mesh that cannot be loaded is an error naming the link and the URI otherwise.
Status collisionGeometry(const urdf::Link& link, const urdf::Geometry& urdf_geometry, const RobotModelOptions& options,
                         MeshCache* cache, std::vector<std::string>* warnings,
                         std::optional<RobotCollisionGeometry>* out) {
  out->reset();
  RobotCollisionGeometry geometry;
  geometry.link = link.name;
  switch (urdf_geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(urdf_geometry);
      geometry.shape = Shape::box(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(urdf_geometry);
      geometry.shape = Shape::cylinder(cylinder.radius, cylinder.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(urdf_geometry);
      geometry.shape = Shape::sphere(sphere.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(urdf_geometry);
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      const auto key = std::make_pair(mesh.filename, std::array<double, 3>{scale.x(), scale.y(), scale.z()});
      auto cached = cache->find(key);
      if (cached == cache->end()) {
        Result<std::shared_ptr<const CollisionMesh>> loaded =
            loadCollisionMesh(mesh.filename, scale, options.package_path);
        if (!loaded.ok()) {
          const std::string what = "link '" + link.name + "': " + loaded.status().message;
          if (!options.drop_unloadable_meshes) {
            return Status::error(StatusCode::kInvalidArgument,
                                 what +
                                     " (set drop_unloadable_meshes to plan without it, knowing that the planner "
                                     "then does not see that part of the robot)");
          }
          warnings->push_back(what + "; drop_unloadable_meshes is set, so that geometry is left out");
          return Status::success();
        }
        cached = cache->emplace(key, loaded.value()).first;
      }
      geometry.mesh = cached->second;
      *out = geometry;
      return Status::success();
    }
    default:
      warnings->push_back("link '" + link.name + "': unsupported collision geometry left out");
      return Status::success();
  }
  if (!geometry.shape.validate("link '" + link.name + "'").ok()) {
    warnings->push_back("link '" + link.name + "': collision primitive with a non-positive size left out");
    return Status::success();
  }
  *out = geometry;
  return Status::success();
}

/// Pose of every link relative to the URDF root with the chain at zero, and which chain joint moves it.
struct LinkPlacement {
  std::unordered_map<std::string, Eigen::Isometry3d> root_pose;
  std::unordered_map<std::string, int> moved_by;  ///< index of the deepest chain joint above the link, -1 none
};

LinkPlacement placeLinks(const urdf::ModelInterface& urdf_model, const std::vector<std::string>& chain_joint_names,
                         const std::map<std::string, double>& other_positions) {
  LinkPlacement placement;
  std::unordered_map<std::string, int> chain_index;
  for (int i = 0; i < static_cast<int>(chain_joint_names.size()); ++i) chain_index[chain_joint_names[i]] = i;
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& pose, int mover) {
        placement.root_pose[link->name] = pose;
        placement.moved_by[link->name] = mover;
        for (const urdf::JointSharedPtr& joint : link->child_joints) {
          urdf::LinkConstSharedPtr child = urdf_model.getLink(joint->child_link_name);
          if (!child) continue;
          auto chain_it = chain_index.find(joint->name);
          const bool in_chain = chain_it != chain_index.end();
          double q = 0.0;
          if (!in_chain) {
            auto other = other_positions.find(joint->name);
            if (other != other_positions.end()) q = other->second;
          }
          visit(child, pose * jointTransform(*joint, q), in_chain ? chain_it->second : mover);
        }
      };
  visit(urdf_model.getRoot(), Eigen::Isometry3d::Identity(), -1);
  return placement;
}

}  // namespace

struct RobotModel::Data {
  std::string name;
  std::string base_link;
  std::string tip_link;
  std::vector<std::string> joint_names;
  std::vector<JointLimits> limits;
  std::vector<ChainJoint> joints;
  Eigen::Isometry3d tip_offset = Eigen::Isometry3d::Identity();  ///< last joint frame -> tip link
  int shoulder = 0;
  int elbow = 0;
  int wrist = 0;
  /// Each arm point's position in its chain frame (zero: the frame's origin, as for points chosen by index).
  Eigen::Vector3d shoulder_offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d elbow_offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist_offset = Eigen::Vector3d::Zero();
  std::vector<RobotCollisionGeometry> moving;
  std::vector<int> moving_joint;
  std::vector<RobotCollisionGeometry> static_geometry;
  std::map<std::string, double> other_positions;
  std::unordered_map<std::string, int> body_of_link;  ///< links joined by fixed joints share a body
  std::set<std::pair<int, int>> adjacent_bodies;
  std::vector<std::string> warnings;

  /// Movable joints of `chain` (base to tip) with their limits, and the tip offset; fails without any.
  Status setChain(const std::vector<urdf::JointConstSharedPtr>& chain);
  void setArmPoints(const ArmPointSettings& settings);
  /// Checks the requested positions of joints outside the chain and fixes every such joint's position.
  Status setOtherPositions(const urdf::ModelInterface& urdf_model, const std::map<std::string, double>& requested);
  /// Sets the listed joints' acceleration limits (every name a chain joint, every value positive and finite).
  Status setAccelerationLimits(const std::map<std::string, double>& requested);
  /// Replaces the listed joints' velocity limits (the same checks) and their default acceleration limits.
  Status setVelocityLimits(const std::map<std::string, double>& requested);
  /// Arm points by link name (ArmPointSettings::*_link): which chain frame moves each link, and its offset.
  Status setArmLinks(const urdf::ModelInterface& urdf_model, const ArmPointSettings& settings);
  /// Sorts the collision elements of every link into moving (with a chain joint) and static (base frame); fails
  /// on a mesh that cannot be loaded (collisionGeometry).
  Status addCollisionGeometry(const urdf::ModelInterface& urdf_model, const RobotModelOptions& options);
  void assignBodies(const urdf::ModelInterface& urdf_model);
};

Status RobotModel::Data::setChain(const std::vector<urdf::JointConstSharedPtr>& chain) {
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (const urdf::JointConstSharedPtr& joint : chain) {
    pending = pending * toEigen(joint->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!isMovable(*joint)) continue;
    if (axis.norm() < 1e-12) {
      return Status::error(StatusCode::kInvalidArgument, "joint '" + joint->name + "' has a zero axis");
    }
    ChainJoint chain_joint;
    chain_joint.name = joint->name;
    chain_joint.type = joint->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    chain_joint.origin = pending;
    chain_joint.axis = axis.normalized();
    pending = Eigen::Isometry3d::Identity();

    Result<JointLimits> joint_limits = chainJointLimits(*joint, &warnings);
    if (!joint_limits.ok()) return joint_limits.status();
    joints.push_back(chain_joint);
    joint_names.push_back(joint->name);
    limits.push_back(joint_limits.value());
  }
  tip_offset = pending;
  if (joints.empty()) {
    return Status::error(StatusCode::kInvalidArgument,
                         "chain '" + base_link + "' -> '" + tip_link + "' has no movable joint");
  }
  return Status::success();
}

/// Applies `set` to the limits of every listed chain joint after checking the name and that the value is positive
/// and finite; `what` names the limit in messages ("acceleration limit").
template <typename Set>
Status setJointLimits(const std::vector<std::string>& joint_names, const std::string& chain,
                      const std::map<std::string, double>& requested, const std::string& what,
                      std::vector<JointLimits>* limits, Set set) {
  for (const auto& [name, value] : requested) {
    const auto it = std::find(joint_names.begin(), joint_names.end(), name);
    if (it == joint_names.end()) {
      return Status::error(StatusCode::kUnknownJoint,
                           what + " for '" + name + "', which is not a joint of the chain " + chain);
    }
    if (!(value > 0.0) || !std::isfinite(value)) {
      return Status::error(StatusCode::kInvalidArgument,
                           what + " of '" + name + "' is " + std::to_string(value) + " (must be positive)");
    }
    set(&(*limits)[static_cast<std::size_t>(it - joint_names.begin())], value);
  }
  return Status::success();
}

Status RobotModel::Data::setAccelerationLimits(const std::map<std::string, double>& requested) {
  return setJointLimits(joint_names, base_link + " -> " + tip_link, requested, "acceleration limit", &limits,
                        [](JointLimits* l, double value) { l->acceleration = value; });
}

Status RobotModel::Data::setVelocityLimits(const std::map<std::string, double>& requested) {
  return setJointLimits(joint_names, base_link + " -> " + tip_link, requested, "velocity limit", &limits,
                        [](JointLimits* l, double value) {
                          l->velocity = value;
                          l->acceleration = kDefaultAccelerationPerVelocity * value;
                        });
}

Status RobotModel::Data::setArmLinks(const urdf::ModelInterface& urdf_model, const ArmPointSettings& settings) {
  const LinkPlacement placement = placeLinks(urdf_model, joint_names, other_positions);
  const std::pair<const std::string*, std::pair<int*, Eigen::Vector3d*>> points[] = {
      {&settings.shoulder_link, {&shoulder, &shoulder_offset}},
      {&settings.elbow_link, {&elbow, &elbow_offset}},
      {&settings.wrist_link, {&wrist, &wrist_offset}}};
  for (const auto& [link, target] : points) {
    if (link->empty()) continue;
    const auto mover = placement.moved_by.find(*link);
    if (mover == placement.moved_by.end()) {
      return Status::error(StatusCode::kUnknownLink, "arm link '" + *link + "' is not a link of the robot");
    }
    if (mover->second < 0) {
      return Status::error(StatusCode::kInvalidArgument,
                           "arm link '" + *link + "' does not move with the chain " + base_link + " -> " + tip_link);
    }
    const urdf::JointConstSharedPtr joint = urdf_model.getJoint(joint_names[mover->second]);
    const Eigen::Isometry3d frame = placement.root_pose.at(joint->child_link_name);
    *target.first = mover->second;
    *target.second = (frame.inverse() * placement.root_pose.at(*link)).translation();
  }
  return Status::success();
}

void RobotModel::Data::setArmPoints(const ArmPointSettings& settings) {
  const int n = static_cast<int>(joints.size()) - 1;
  auto pick = [&](int requested, int fraction_of_six) {
    if (requested >= 0) return std::min(requested, n);
    return static_cast<int>(std::lround(fraction_of_six * n / 6.0));
  };
  shoulder = pick(settings.shoulder_joint, 1);
  elbow = pick(settings.elbow_joint, 3);
  wrist = pick(settings.wrist_joint, 5);
}

Status RobotModel::Data::setOtherPositions(const urdf::ModelInterface& urdf_model,
                                           const std::map<std::string, double>& requested) {
  const std::set<std::string> chain_joint_names(joint_names.begin(), joint_names.end());
  for (const auto& entry : requested) {
    urdf::JointConstSharedPtr joint = urdf_model.getJoint(entry.first);
    if (!joint) {
      return Status::error(StatusCode::kUnknownJoint, "other joint '" + entry.first + "' is not in the robot");
    }
    if (chain_joint_names.count(entry.first)) {
      return Status::error(StatusCode::kInvalidArgument,
                           "other joint '" + entry.first + "' is part of the planning chain");
    }
    if (!std::isfinite(entry.second)) {
      return Status::error(StatusCode::kNonFinite, "other joint '" + entry.first + "' position is not finite");
    }
  }
  for (const auto& entry : urdf_model.joints_) {
    const urdf::Joint& joint = *entry.second;
    if (!isMovable(joint) || chain_joint_names.count(joint.name)) continue;
    auto it = requested.find(joint.name);
    double q = it == requested.end() ? 0.0 : it->second;
    if (joint.type != urdf::Joint::CONTINUOUS && joint.limits) {
      q = std::clamp(q, joint.limits->lower, joint.limits->upper);
    }
    other_positions[joint.name] = q;
  }
  return Status::success();
}

Status RobotModel::Data::addCollisionGeometry(const urdf::ModelInterface& urdf_model,
                                              const RobotModelOptions& options) {
  MeshCache meshes;
  const LinkPlacement placement = placeLinks(urdf_model, joint_names, other_positions);
  const int dof = static_cast<int>(joints.size());
  const Eigen::Isometry3d base_inverse = placement.root_pose.at(base_link).inverse();
  std::vector<Eigen::Isometry3d> joint_frames_root(dof);
  for (int i = 0; i < dof; ++i) {
    const urdf::JointConstSharedPtr joint = urdf_model.getJoint(joint_names[i]);
    joint_frames_root[i] = placement.root_pose.at(joint->child_link_name);
  }
  // Links above the base move with the base only if the base is in their subtree; a link whose mover is
  // a chain joint moves with it; everything else is static in the base frame.
  for (const auto& entry : urdf_model.links_) {
    const urdf::Link& link = *entry.second;
    const int mover = placement.moved_by.count(link.name) ? placement.moved_by.at(link.name) : -1;
    const Eigen::Isometry3d link_root =
        placement.root_pose.count(link.name) ? placement.root_pose.at(link.name) : Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d attach =
        mover >= 0 ? joint_frames_root[mover].inverse() * link_root : base_inverse * link_root;
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      std::optional<RobotCollisionGeometry> geometry;
      const Status status = collisionGeometry(link, *collision->geometry, options, &meshes, &warnings, &geometry);
      if (!status.ok()) return status;
      if (!geometry) continue;
      geometry->origin = attach * toEigen(collision->origin);
      if (mover >= 0) {
        moving.push_back(*geometry);
        moving_joint.push_back(mover);
      } else {
        static_geometry.push_back(*geometry);
      }
    }
  }
  return Status::success();
}

void RobotModel::Data::assignBodies(const urdf::ModelInterface& urdf_model) {
  // Rigid bodies: links joined through fixed joints (or held joints outside the chain are still separate
  // bodies, so that neighbours across any non-fixed joint count as adjacent).
  for (const auto& entry : urdf_model.links_) body_of_link[entry.first] = -1;
  int next_body = 0;
  std::function<void(const urdf::LinkConstSharedPtr&, int)> assign = [&](const urdf::LinkConstSharedPtr& link,
                                                                         int body) {
    body_of_link[link->name] = body;
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      urdf::LinkConstSharedPtr child = urdf_model.getLink(joint->child_link_name);
      if (!child) continue;
      if (joint->type == urdf::Joint::FIXED) {
        assign(child, body);
      } else {
        const int child_body = next_body++;
        adjacent_bodies.insert({std::min(body, child_body), std::max(body, child_body)});
        assign(child, child_body);
      }
    }
  };
  assign(urdf_model.getRoot(), next_body++);
}

bool setArmLink(ArmPointSettings* settings, const std::string& point, const std::string& link) {
  std::string* target = point == "shoulder" ? &settings->shoulder_link
                        : point == "elbow"  ? &settings->elbow_link
                        : point == "wrist"  ? &settings->wrist_link
                                            : nullptr;
  if (target == nullptr) return false;
  *target = link;
  return true;
}

Status loadRobotConfig(const std::string& path, RobotModelOptions* options) {
  // executor: read by executor_node from the robot_config parameters (coactive_executor), not by the model.
  Status status = checkTopLevelKeys(path, {"acceleration_limits", "velocity_limits", "other_joint_positions",
                                           "arm_links", "rviz_fixed_frame", "executor"});
  if (!status.ok()) return status;
  RobotModelOptions read = *options;
  const std::pair<const char*, std::map<std::string, double>*> numbers[] = {
      {"acceleration_limits", &read.acceleration_limits},
      {"velocity_limits", &read.velocity_limits},
      {"other_joint_positions", &read.other_joint_positions}};
  for (const auto& [key, out] : numbers) {
    Result<std::map<std::string, double>> values = loadNamedNumbers(path, key, false);
    if (!values.ok()) return values.status();
    for (const auto& [name, value] : values.value()) (*out)[name] = value;
  }
  Result<std::map<std::string, std::string>> arm = loadNamedStrings(path, "arm_links", false);
  if (!arm.ok()) return arm.status();
  for (const auto& [point, link] : arm.value()) {
    if (!setArmLink(&read.arm_points, point, link)) {
      return Status::error(StatusCode::kInvalidArgument,
                           path + ": arm_links." + point + ": unknown arm point (shoulder, elbow, wrist)");
    }
  }
  *options = std::move(read);
  return Status::success();
}

Result<RobotModel> loadRobotModel(const std::string& urdf_path, const std::string& config_path,
                                  const std::string& base_link, const std::string& tip_link) {
  RobotModelOptions options;
  const Status config = loadRobotConfig(config_path, &options);
  if (!config.ok()) return config;
  return RobotModel::fromUrdfFile(urdf_path, base_link, tip_link, options);
}

Result<RobotModel> RobotModel::fromUrdfFile(const std::string& path, const std::string& base_link,
                                            const std::string& tip_link, const RobotModelOptions& options) {
  std::ifstream file(path);
  if (!file) return Status::error(StatusCode::kInvalidArgument, "cannot open URDF file '" + path + "'");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return fromUrdf(buffer.str(), base_link, tip_link, options);
}

Result<RobotModel> RobotModel::fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                        const std::string& tip_link, const RobotModelOptions& options) {
  const Result<urdf::ModelInterfaceSharedPtr> parsed = parseUrdf(urdf_xml, base_link, tip_link);
  if (!parsed.ok()) return parsed.status();
  const urdf::ModelInterface& urdf_model = *parsed.value();
  const Result<std::vector<urdf::JointConstSharedPtr>> chain = chainJoints(urdf_model, base_link, tip_link);
  if (!chain.ok()) return chain.status();

  auto data = std::make_shared<Data>();
  data->name = urdf_model.getName();
  data->base_link = base_link;
  data->tip_link = tip_link;
  Status status = data->setChain(chain.value());
  if (!status.ok()) return status;
  status = data->setVelocityLimits(options.velocity_limits);
  if (!status.ok()) return status;
  status = data->setAccelerationLimits(options.acceleration_limits);
  if (!status.ok()) return status;
  data->setArmPoints(options.arm_points);
  status = data->setOtherPositions(urdf_model, options.other_joint_positions);
  if (!status.ok()) return status;
  status = data->setArmLinks(urdf_model, options.arm_points);
  if (!status.ok()) return status;
  status = data->addCollisionGeometry(urdf_model, options);
  if (!status.ok()) return status;
  data->assignBodies(urdf_model);

  RobotModel model;
  model.data_ = data;
  return model;
}

const std::string& RobotModel::name() const { return data_->name; }
const std::string& RobotModel::baseLink() const { return data_->base_link; }
const std::string& RobotModel::tipLink() const { return data_->tip_link; }
int RobotModel::dof() const { return static_cast<int>(data_->joints.size()); }
const std::vector<std::string>& RobotModel::jointNames() const { return data_->joint_names; }
const std::vector<JointLimits>& RobotModel::limits() const { return data_->limits; }

Eigen::VectorXd RobotModel::lowerLimits() const {
  Eigen::VectorXd lower(dof());
  for (int j = 0; j < dof(); ++j) lower[j] = data_->limits[j].lower;
  return lower;
}

Eigen::VectorXd RobotModel::upperLimits() const {
  Eigen::VectorXd upper(dof());
  for (int j = 0; j < dof(); ++j) upper[j] = data_->limits[j].upper;
  return upper;
}
const std::map<std::string, double>& RobotModel::otherJointPositions() const { return data_->other_positions; }
const std::vector<std::string>& RobotModel::warnings() const { return data_->warnings; }
const std::vector<RobotCollisionGeometry>& RobotModel::movingGeometry() const { return data_->moving; }
const std::vector<int>& RobotModel::movingGeometryJoint() const { return data_->moving_joint; }
const std::vector<RobotCollisionGeometry>& RobotModel::staticGeometry() const { return data_->static_geometry; }

// flatten: the transform products and joint motions inline here instead of out-of-line calls (same arithmetic);
// every collision check starts with this.
__attribute__((flatten)) void RobotModel::forwardKinematics(const Eigen::VectorXd& q,
                                                            std::vector<Eigen::Isometry3d>* joint_frames) const {
  const int n = dof();
  joint_frames->resize(n);
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = data_->joints[i];
    frame = frame * joint.origin * jointMotion(joint.type, joint.axis, q[i]);
    (*joint_frames)[i] = frame;
  }
}

Eigen::Isometry3d RobotModel::toolPose(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) {
    const ChainJoint& joint = data_->joints[i];
    frame = frame * joint.origin * jointMotion(joint.type, joint.axis, q[i]);
  }
  return frame * data_->tip_offset;
}

Eigen::Isometry3d RobotModel::toolPose(const std::vector<Eigen::Isometry3d>& joint_frames) const {
  return joint_frames.back() * data_->tip_offset;
}

ArmPoints RobotModel::armPoints(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> frames;
  forwardKinematics(q, &frames);
  return armPoints(frames);
}

ArmPoints RobotModel::armPoints(const std::vector<Eigen::Isometry3d>& frames) const {
  ArmPoints points;
  points.shoulder = frames[data_->shoulder] * data_->shoulder_offset;
  points.elbow = frames[data_->elbow] * data_->elbow_offset;
  points.wrist = frames[data_->wrist] * data_->wrist_offset;
  return points;
}

Eigen::MatrixXd RobotModel::jacobian(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> frames;
  forwardKinematics(q, &frames);
  return jacobian(frames);
}

Eigen::MatrixXd RobotModel::jacobian(const std::vector<Eigen::Isometry3d>& frames) const {
  const Eigen::Vector3d tip = (frames.back() * data_->tip_offset).translation();
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(6, dof());
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d axis = frames[i].linear() * data_->joints[i].axis;
    if (data_->joints[i].type == JointType::kRevolute) {
      jacobian.block<3, 1>(0, i) = axis.cross(tip - frames[i].translation());
      jacobian.block<3, 1>(3, i) = axis;
    } else {
      jacobian.block<3, 1>(0, i) = axis;
    }
  }
  return jacobian;
}

bool RobotModel::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    if (!std::isfinite(q[i]) || q[i] < data_->limits[i].lower - tolerance ||
        q[i] > data_->limits[i].upper + tolerance) {
      return false;
    }
  }
  return true;
}

Eigen::VectorXd RobotModel::randomConfiguration(std::mt19937& rng) const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) {
    std::uniform_real_distribution<double> uniform(data_->limits[i].lower, data_->limits[i].upper);
    q[i] = uniform(rng);
  }
  return q;
}

Eigen::VectorXd RobotModel::clampToLimits(const Eigen::VectorXd& q) const {
  Eigen::VectorXd clamped = q;
  for (int i = 0; i < dof(); ++i) {
    const JointLimits& limits = data_->limits[i];
    clamped[i] = std::clamp(clamped[i], limits.lower, limits.upper);
  }
  return clamped;
}

bool isBounded(const JointLimits& limits) { return !limits.continuous && limits.upper - limits.lower > 1e-9; }

double jointLimitMargin(double q, const JointLimits& limits) {
  return std::min(q - limits.lower, limits.upper - q) / (limits.upper - limits.lower);
}

double RobotModel::limitMargin(const Eigen::VectorXd& q) const {
  double margin = 0.5;
  for (int i = 0; i < dof() && i < q.size(); ++i) {
    if (isBounded(data_->limits[i])) margin = std::min(margin, jointLimitMargin(q[i], data_->limits[i]));
  }
  return margin;
}

Result<Eigen::VectorXd> RobotModel::inverseKinematics(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                                      std::mt19937& rng, const IkSettings& settings) const {
  if (seed.size() != dof()) {
    return Status::error(StatusCode::kWrongJointCount, "IK seed has " + std::to_string(seed.size()) + " values for " +
                                                           std::to_string(dof()) + " joints");
  }
  if (!isFinite(target) || !seed.allFinite()) {
    return Status::error(StatusCode::kNonFinite, "IK target or seed contains NaN or infinity");
  }
  const int rows = settings.position_only ? 3 : 6;
  const double lambda2 = settings.damping * settings.damping;
  std::vector<Eigen::Isometry3d> frames;
  for (int attempt = 0; attempt < settings.max_attempts; ++attempt) {
    Eigen::VectorXd q = attempt == 0 ? clampToLimits(seed) : randomConfiguration(rng);
    for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
      forwardKinematics(q, &frames);
      const Eigen::Isometry3d current = toolPose(frames);
      Eigen::Matrix<double, 6, 1> error;
      error.head<3>() = target.translation() - current.translation();
      const Eigen::AngleAxisd rotation_error(target.linear() * current.linear().transpose());
      error.tail<3>() = rotation_error.angle() * rotation_error.axis();
      const bool position_ok = error.head<3>().norm() < settings.position_tolerance;
      const bool orientation_ok = settings.position_only || rotation_error.angle() < settings.orientation_tolerance;
      if (position_ok && orientation_ok) return q;

      const Eigen::MatrixXd jacobian = this->jacobian(frames).topRows(rows);
      const Eigen::MatrixXd jjt = jacobian * jacobian.transpose() + lambda2 * Eigen::MatrixXd::Identity(rows, rows);
      Eigen::VectorXd step = jacobian.transpose() * jjt.ldlt().solve(error.head(rows));
      // Limit the step so that linearisation stays valid far from the target.
      const double max_step = 0.5;
      if (step.cwiseAbs().maxCoeff() > max_step) step *= max_step / step.cwiseAbs().maxCoeff();
      q = clampToLimits(q + step);
    }
  }
  return Status::error(StatusCode::kTargetUnreachable, "no IK solution within the joint limits after " +
                                                           std::to_string(settings.max_attempts) + " attempts");
}

bool RobotModel::ignoreCollision(const std::string& link_a, const std::string& link_b) const {
  auto a = data_->body_of_link.find(link_a);
  auto b = data_->body_of_link.find(link_b);
  if (a == data_->body_of_link.end() || b == data_->body_of_link.end()) return false;
  if (a->second == b->second) return true;
  return data_->adjacent_bodies.count({std::min(a->second, b->second), std::max(a->second, b->second)}) > 0;
}

}  // namespace coactive
