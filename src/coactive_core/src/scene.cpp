#include "coactive_core/scene.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace coactive {
namespace {

constexpr std::array<const char*, kNumAttributes> kAttributeNames = {"heavy",  "fragile",    "sharp", "hot",
                                                                     "liquid", "electronic", "human"};

bool finiteVector(const Eigen::VectorXd& v) { return v.allFinite(); }

}  // namespace

const char* attributeName(Attribute attribute) { return kAttributeNames[static_cast<int>(attribute)]; }

std::optional<Attribute> attributeFromName(const std::string& name) {
  for (int i = 0; i < kNumAttributes; ++i) {
    if (name == kAttributeNames[i]) return static_cast<Attribute>(i);
  }
  return std::nullopt;
}

Shape Shape::box(double x, double y, double z) { return {Type::kBox, Eigen::Vector3d(x, y, z)}; }
Shape Shape::cylinder(double radius, double length) { return {Type::kCylinder, Eigen::Vector3d(radius, length, 0)}; }
Shape Shape::sphere(double radius) { return {Type::kSphere, Eigen::Vector3d(radius, 0, 0)}; }

double Shape::boundingRadius() const {
  switch (type) {
    case Type::kBox:
      return 0.5 * dimensions.norm();
    case Type::kCylinder:
      return std::hypot(dimensions.x(), 0.5 * dimensions.y());
    case Type::kSphere:
      return dimensions.x();
  }
  return 0.0;
}

Eigen::Vector3d Shape::worldHalfExtents(const Eigen::Matrix3d& rotation) const {
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  switch (type) {
    case Type::kBox:
      extent = rotation.cwiseAbs() * (0.5 * dimensions);
      break;
    case Type::kCylinder: {
      const Eigen::Vector3d axis = rotation.col(2);
      const double radius = dimensions.x();
      const double half_length = 0.5 * dimensions.y();
      for (int i = 0; i < 3; ++i) {
        extent[i] = std::abs(axis[i]) * half_length + radius * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      }
      break;
    }
    case Type::kSphere:
      extent.setConstant(dimensions.x());
      break;
  }
  return extent;
}

double Shape::verticalHalfExtent(const Eigen::Matrix3d& rotation) const {
  // Row 2 of the rotation gives the world z component of each local axis.
  const Eigen::Vector3d up = rotation.row(2).transpose();
  switch (type) {
    case Type::kBox:
      return 0.5 * (std::abs(up.x()) * dimensions.x() + std::abs(up.y()) * dimensions.y() +
                    std::abs(up.z()) * dimensions.z());
    case Type::kCylinder: {
      const double axial = std::abs(up.z());
      const double radial = std::sqrt(std::max(0.0, 1.0 - axial * axial));
      return axial * 0.5 * dimensions.y() + radial * dimensions.x();
    }
    case Type::kSphere:
      return dimensions.x();
  }
  return 0.0;
}

Status Shape::validate(const std::string& where) const {
  const int used = type == Type::kBox ? 3 : (type == Type::kCylinder ? 2 : 1);
  for (int i = 0; i < used; ++i) {
    if (!std::isfinite(dimensions[i]) || dimensions[i] <= 0.0) {
      return Status::error(StatusCode::kInvalidShape, where + ": " + shapeTypeName(type) + " dimension " +
                                                          std::to_string(i) + " must be finite and positive, got " +
                                                          std::to_string(dimensions[i]));
    }
  }
  return Status::success();
}

const char* shapeTypeName(Shape::Type type) {
  switch (type) {
    case Shape::Type::kBox:
      return "box";
    case Shape::Type::kCylinder:
      return "cylinder";
    case Shape::Type::kSphere:
      return "sphere";
  }
  return "unknown";
}

std::optional<Shape::Type> shapeTypeFromName(const std::string& name) {
  if (name == "box") return Shape::Type::kBox;
  if (name == "cylinder") return Shape::Type::kCylinder;
  if (name == "sphere") return Shape::Type::kSphere;
  return std::nullopt;
}

const char* categoryName(TaskCategory category) {
  switch (category) {
    case TaskCategory::kManipulationCentric:
      return "manipulation_centric";
    case TaskCategory::kEnvironmentCentric:
      return "environment_centric";
    case TaskCategory::kHumanCentric:
      return "human_centric";
  }
  return "unknown";
}

std::optional<TaskCategory> categoryFromName(const std::string& name) {
  for (auto c : {TaskCategory::kManipulationCentric, TaskCategory::kEnvironmentCentric, TaskCategory::kHumanCentric}) {
    if (name == categoryName(c)) return c;
  }
  return std::nullopt;
}

const char* activityName(Activity activity) {
  switch (activity) {
    case Activity::kPickPlace:
      return "pick_place";
    case Activity::kPour:
      return "pour";
    case Activity::kInsert:
      return "insert";
  }
  return "unknown";
}

std::optional<Activity> activityFromName(const std::string& name) {
  for (auto a : {Activity::kPickPlace, Activity::kPour, Activity::kInsert}) {
    if (name == activityName(a)) return a;
  }
  return std::nullopt;
}

bool isFinite(const Eigen::Isometry3d& pose) { return pose.matrix().allFinite(); }

Status checkIdLength(const std::string& field, const std::string& value) {
  if (value.size() <= kMaxIdLength) return Status::success();
  return Status::error(StatusCode::kInvalidArgument, field + " is " + std::to_string(value.size()) +
                                                         " characters long, at most " + std::to_string(kMaxIdLength) +
                                                         " allowed ('" + value.substr(0, 32) + "...')");
}

Status Scene::validate() const {
  if (id.empty()) return Status::error(StatusCode::kInvalidArgument, "scene id is empty");
  for (const auto& [field, value] : {std::make_pair("scene id", &id), std::make_pair("scene frame_id", &frame_id),
                                     std::make_pair("held object name", &held.name)}) {
    const Status length = checkIdLength(field, *value);
    if (!length.ok()) return length;
  }
  if (frame_id.empty()) return Status::error(StatusCode::kUnknownFrame, "scene frame_id is empty");
  if (joint_names.empty()) return Status::error(StatusCode::kWrongJointCount, "scene joint_names is empty");
  if (static_cast<std::size_t>(start.size()) != joint_names.size()) {
    return Status::error(StatusCode::kWrongJointCount, "scene start has " + std::to_string(start.size()) +
                                                           " values for " + std::to_string(joint_names.size()) +
                                                           " joint_names");
  }
  if (!finiteVector(start)) return Status::error(StatusCode::kNonFinite, "scene start contains NaN or infinity");
  if (!isFinite(goal)) return Status::error(StatusCode::kNonFinite, "scene goal pose contains NaN or infinity");
  if (!isFinite(held.grasp)) {
    return Status::error(StatusCode::kNonFinite, "held object grasp pose contains NaN or infinity");
  }
  Status shape_status = held.shape.validate("held object '" + held.name + "'");
  if (!shape_status.ok()) return shape_status;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const SceneObject& object = objects[i];
    const Status length = checkIdLength("objects[" + std::to_string(i) + "].id", object.id);
    if (!length.ok()) return length;
    const std::string where = "objects[" + std::to_string(i) + "] '" + object.id + "'";
    if (object.id.empty()) return Status::error(StatusCode::kInvalidArgument, where + ": id is empty");
    if (!ids.insert(object.id).second) {
      return Status::error(StatusCode::kDuplicateId, where + ": id '" + object.id + "' is used twice");
    }
    if (!isFinite(object.pose)) return Status::error(StatusCode::kNonFinite, where + ": pose contains NaN or infinity");
    shape_status = object.shape.validate(where);
    if (!shape_status.ok()) return shape_status;
  }
  return Status::success();
}

const SceneObject* Scene::findObject(const std::string& object_id) const {
  auto it = std::find_if(objects.begin(), objects.end(), [&](const SceneObject& o) { return o.id == object_id; });
  return it == objects.end() ? nullptr : &*it;
}

}  // namespace coactive
