#pragma once
// The task context x as plain data: scene objects with attributes, the held object, start and goal.
// Shared by the planner, the learner (which needs no robot model) and the simulated users.

#include <Eigen/Geometry>
#include <array>
#include <bitset>
#include <optional>
#include <string>
#include <vector>

#include "coactive_core/status.h"

namespace coactive {

/// Object attributes in the fixed order of the learner's feature blocks (SPEC section 3.1).
enum class Attribute : int { kHeavy = 0, kFragile, kSharp, kHot, kLiquid, kElectronic, kHuman };
constexpr int kNumAttributes = 7;
using AttributeSet = std::bitset<kNumAttributes>;

/// Lower-case name used in task files, e.g. "electronic".
const char* attributeName(Attribute attribute);
std::optional<Attribute> attributeFromName(const std::string& name);
inline bool has(const AttributeSet& set, Attribute a) { return set.test(static_cast<int>(a)); }

/// A primitive collision shape centred on its pose. Cylinders run along their local z axis.
struct Shape {
  enum class Type { kBox, kCylinder, kSphere };
  Type type = Type::kBox;
  /// Box: full sizes (x, y, z). Cylinder: (radius, length, unused). Sphere: (radius, unused, unused).
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();

  static Shape box(double x, double y, double z);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);

  /// Radius of the smallest sphere around the centre that contains the shape.
  double boundingRadius() const;
  /// Half extent along the world vertical when placed with rotation `rotation`.
  double verticalHalfExtent(const Eigen::Matrix3d& rotation) const;
  /// Half sizes, along the world axes, of the smallest axis-aligned box around the shape placed with `rotation`.
  Eigen::Vector3d worldHalfExtents(const Eigen::Matrix3d& rotation) const;
  /// kInvalidShape unless every used dimension is finite and positive.
  Status validate(const std::string& where) const;
};

/// Longest id (scene, object, trajectory) or name a request may carry; longer ones are refused, so no answer echoes
/// megabytes back.
constexpr std::size_t kMaxIdLength = 256;
/// kInvalidArgument naming `field` when `value` is longer than kMaxIdLength (the message shows its start only).
Status checkIdLength(const std::string& field, const std::string& value);

const char* shapeTypeName(Shape::Type type);
std::optional<Shape::Type> shapeTypeFromName(const std::string& name);

struct SceneObject {
  std::string id;
  std::string type;
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< shape centre in the scene frame
  AttributeSet attributes;
  bool is_table = false;
  bool is_human = false;
};

/// The object carried by the arm, rigidly attached to the tool frame.
struct HeldObject {
  std::string name;
  std::string type;
  Shape shape;
  AttributeSet attributes;
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();  ///< object centre in the tool frame
};

enum class TaskCategory { kManipulationCentric = 0, kEnvironmentCentric = 1, kHumanCentric = 2 };
enum class Activity { kPickPlace = 0, kPour = 1, kInsert = 2 };

const char* categoryName(TaskCategory category);
std::optional<TaskCategory> categoryFromName(const std::string& name);
const char* activityName(Activity activity);
std::optional<Activity> activityFromName(const std::string& name);

struct Scene {
  std::string id;
  std::string frame_id;
  std::string robot;
  std::string arm;
  std::string environment;
  TaskCategory category = TaskCategory::kManipulationCentric;
  Activity activity = Activity::kPickPlace;
  std::vector<SceneObject> objects;
  HeldObject held;
  std::vector<std::string> joint_names;
  Eigen::VectorXd start;                                   ///< one value per joint_names entry
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();  ///< goal pose of the held object's centre

  /// Checks what needs no robot model: non-empty id, unique object ids, finite poses and start,
  /// valid shapes, start length equal to joint_names length. The message names the field at fault.
  Status validate() const;
  const SceneObject* findObject(const std::string& object_id) const;
};

/// True when every coefficient of the transform is finite.
bool isFinite(const Eigen::Isometry3d& pose);

}  // namespace coactive
