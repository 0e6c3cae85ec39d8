#include "coactive_core/scene_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace coactive {
namespace {

/// Thrown inside the parser and turned into a Status at its boundary.
struct YamlError {
  StatusCode code;
  std::string key;
  std::string message;
};

[[noreturn]] void fail(const std::string& key, const std::string& message,
                       StatusCode code = StatusCode::kInvalidArgument) {
  throw YamlError{code, key, message};
}

std::string join(const std::string& path, const std::string& key);

/// A mapping may not repeat a key: YAML parsers keep one of the values silently, so a typo'd file would load.
void checkUniqueKeys(const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) fail(join(path, key), "duplicate key");
  }
}

YAML::Node child(const YAML::Node& node, const std::string& key, const std::string& path, bool required) {
  if (!node.IsMap()) fail(path, "expected a mapping");
  checkUniqueKeys(node, path);
  YAML::Node value = node[key];
  if (!value.IsDefined() || value.IsNull()) {
    if (required) fail(path.empty() ? key : path + "." + key, "required key is missing");
    static const YAML::Node kEmptyMap(YAML::NodeType::Map);
    return kEmptyMap["absent"];  // an undefined node: false in a boolean context
  }
  return value;
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

double toDouble(const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) fail(path, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(path, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail(path, "must be finite", StatusCode::kNonFinite);
  return value;
}

std::string toString(const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) fail(path, "expected a string");
  return node.Scalar();
}

bool toBool(const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) fail(path, "expected true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(path, "expected true or false, got '" + node.Scalar() + "'");
  }
}

std::vector<double> toNumbers(const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence()) fail(path, "expected a list of numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i)
    values.push_back(toDouble(node[i], path + "[" + std::to_string(i) + "]"));
  return values;
}

Eigen::Vector3d toVector3(const YAML::Node& node, const std::string& path) {
  std::vector<double> v = toNumbers(node, path);
  if (v.size() != 3) fail(path, "expected 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Isometry3d toPose(const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) fail(path, "expected a pose {position: [x, y, z], rpy: [r, p, y]} or {position, quaternion}");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = toVector3(child(node, "position", path, true), join(path, "position"));
  YAML::Node rpy = child(node, "rpy", path, false);
  YAML::Node quaternion = child(node, "quaternion", path, false);
  if (rpy && quaternion) fail(path, "give either rpy or quaternion, not both");
  if (rpy) {
    const Eigen::Vector3d a = toVector3(rpy, join(path, "rpy"));
    pose.linear() =
        (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  } else if (quaternion) {
    std::vector<double> q = toNumbers(quaternion, join(path, "quaternion"));
    if (q.size() != 4) fail(join(path, "quaternion"), "expected 4 numbers [x, y, z, w]");
    Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
    if (quat.norm() < 1e-9) fail(join(path, "quaternion"), "must not be zero");
    pose.linear() = quat.normalized().toRotationMatrix();
  }
  return pose;
}

Shape toShape(const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) fail(path, "expected {type: box|cylinder|sphere, dimensions: [...]}");
  const std::string type_name = toString(child(node, "type", path, true), join(path, "type"));
  std::optional<Shape::Type> type = shapeTypeFromName(type_name);
  if (!type)
    fail(join(path, "type"), "unknown shape '" + type_name + "' (box, cylinder, sphere)", StatusCode::kInvalidShape);
  std::vector<double> dims = toNumbers(child(node, "dimensions", path, true), join(path, "dimensions"));
  const std::size_t expected = *type == Shape::Type::kBox ? 3 : (*type == Shape::Type::kCylinder ? 2 : 1);
  if (dims.size() != expected) {
    fail(join(path, "dimensions"),
         "a " + type_name + " needs " + std::to_string(expected) + " dimensions, got " + std::to_string(dims.size()),
         StatusCode::kInvalidShape);
  }
  Shape shape;
  shape.type = *type;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (dims[i] <= 0.0) {
      fail(join(path, "dimensions") + "[" + std::to_string(i) + "]", "must be positive", StatusCode::kInvalidShape);
    }
    shape.dimensions[static_cast<int>(i)] = dims[i];
  }
  return shape;
}

AttributeSet toAttributes(const YAML::Node& node, const std::string& path) {
  AttributeSet set;
  if (!node) return set;
  if (!node.IsSequence()) fail(path, "expected a list of attributes");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    const std::string name = toString(node[i], item);
    std::optional<Attribute> attribute = attributeFromName(name);
    if (!attribute) {
      fail(item, "unknown attribute '" + name + "' (heavy, fragile, sharp, hot, liquid, electronic, human)");
    }
    if (set.test(static_cast<int>(*attribute))) fail(item, "attribute '" + name + "' listed twice");
    set.set(static_cast<int>(*attribute));
  }
  return set;
}

void checkKeys(const YAML::Node& node, const std::string& path, std::initializer_list<const char*> allowed) {
  checkUniqueKeys(node, path);
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) fail(join(path, key), "unknown key");
  }
}

Scene parse(const YAML::Node& root) {
  if (!root.IsMap()) fail("", "the file must hold a mapping");
  checkKeys(root, "",
            {"id", "frame_id", "robot", "arm", "environment", "category", "activity", "joint_names", "start", "goal",
             "held_object", "objects", "description"});
  Scene scene;
  scene.id = toString(child(root, "id", "", true), "id");
  scene.frame_id = toString(child(root, "frame_id", "", true), "frame_id");
  scene.robot = toString(child(root, "robot", "", true), "robot");
  if (YAML::Node arm = child(root, "arm", "", false)) scene.arm = toString(arm, "arm");
  scene.environment = toString(child(root, "environment", "", true), "environment");
  const std::string category = toString(child(root, "category", "", true), "category");
  std::optional<TaskCategory> c = categoryFromName(category);
  if (!c)
    fail("category", "unknown category '" + category + "' (manipulation_centric, environment_centric, human_centric)");
  scene.category = *c;
  const std::string activity = toString(child(root, "activity", "", true), "activity");
  std::optional<Activity> a = activityFromName(activity);
  if (!a) fail("activity", "unknown activity '" + activity + "' (pick_place, pour, insert)");
  scene.activity = *a;

  YAML::Node names = child(root, "joint_names", "", true);
  if (!names.IsSequence() || names.size() == 0) fail("joint_names", "expected a non-empty list of joint names");
  for (std::size_t i = 0; i < names.size(); ++i) {
    scene.joint_names.push_back(toString(names[i], "joint_names[" + std::to_string(i) + "]"));
  }
  std::vector<double> start = toNumbers(child(root, "start", "", true), "start");
  if (start.size() != scene.joint_names.size()) {
    fail("start",
         "has " + std::to_string(start.size()) + " values for " + std::to_string(scene.joint_names.size()) +
             " joint_names",
         StatusCode::kWrongJointCount);
  }
  scene.start = Eigen::Map<Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  scene.goal = toPose(child(root, "goal", "", true), "goal");

  YAML::Node held = child(root, "held_object", "", true);
  if (!held.IsMap()) fail("held_object", "expected a mapping");
  checkKeys(held, "held_object", {"name", "type", "shape", "attributes", "grasp"});
  scene.held.name = toString(child(held, "name", "held_object", true), "held_object.name");
  if (YAML::Node type = child(held, "type", "held_object", false)) scene.held.type = toString(type, "held_object.type");
  scene.held.shape = toShape(child(held, "shape", "held_object", true), "held_object.shape");
  scene.held.attributes = toAttributes(child(held, "attributes", "held_object", false), "held_object.attributes");
  if (YAML::Node grasp = child(held, "grasp", "held_object", false)) {
    scene.held.grasp = toPose(grasp, "held_object.grasp");
  }

  YAML::Node objects = child(root, "objects", "", false);
  if (objects && !objects.IsSequence()) fail("objects", "expected a list");
  for (std::size_t i = 0; objects && i < objects.size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "]";
    const YAML::Node& node = objects[i];
    if (!node.IsMap()) fail(path, "expected a mapping");
    checkKeys(node, path, {"id", "type", "shape", "pose", "attributes", "table", "human"});
    SceneObject object;
    object.id = toString(child(node, "id", path, true), join(path, "id"));
    for (const SceneObject& other : scene.objects) {
      if (other.id == object.id)
        fail(join(path, "id"), "id '" + object.id + "' is used twice", StatusCode::kDuplicateId);
    }
    if (YAML::Node type = child(node, "type", path, false)) object.type = toString(type, join(path, "type"));
    object.shape = toShape(child(node, "shape", path, true), join(path, "shape"));
    object.pose = toPose(child(node, "pose", path, true), join(path, "pose"));
    object.attributes = toAttributes(child(node, "attributes", path, false), join(path, "attributes"));
    if (YAML::Node table = child(node, "table", path, false)) object.is_table = toBool(table, join(path, "table"));
    if (YAML::Node human = child(node, "human", path, false)) object.is_human = toBool(human, join(path, "human"));
    if (object.is_human) object.attributes.set(static_cast<int>(Attribute::kHuman));
    scene.objects.push_back(object);
  }
  return scene;
}

void emitPose(YAML::Emitter& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << pose.translation().x()
      << pose.translation().y() << pose.translation().z() << YAML::EndSeq;
  out << YAML::Key << "quaternion" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.x() << q.y() << q.z() << q.w()
      << YAML::EndSeq;
  out << YAML::EndMap;
}

void emitShape(YAML::Emitter& out, const Shape& shape) {
  const int used = shape.type == Shape::Type::kBox ? 3 : (shape.type == Shape::Type::kCylinder ? 2 : 1);
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << shapeTypeName(shape.type);
  out << YAML::Key << "dimensions" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < used; ++i) out << shape.dimensions[i];
  out << YAML::EndSeq << YAML::EndMap;
}

void emitAttributes(YAML::Emitter& out, const AttributeSet& set) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < kNumAttributes; ++i) {
    if (set.test(i)) out << attributeName(static_cast<Attribute>(i));
  }
  out << YAML::EndSeq;
}

}  // namespace

Result<Scene> parseSceneYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return Status::error(StatusCode::kInvalidArgument, source + ": YAML syntax error: " + e.what());
  }
  try {
    Scene scene = parse(root);
    Status status = scene.validate();
    if (!status.ok()) return Status::error(status.code, source + ": " + status.message);
    return scene;
  } catch (const YamlError& e) {
    return Status::error(e.code,
                         source + ": " + (e.key.empty() ? std::string("(top level)") : e.key) + ": " + e.message);
  } catch (const YAML::Exception& e) {
    return Status::error(StatusCode::kInvalidArgument, source + ": " + e.what());
  }
}

Result<Scene> loadSceneFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) return Status::error(StatusCode::kInvalidArgument, path + ": cannot open task file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return parseSceneYaml(buffer.str(), path);
}

namespace {

/// The file's YAML root, or the status naming the file.
Result<YAML::Node> loadRoot(const std::string& path) {
  std::ifstream file(path);
  if (!file) return Status::error(StatusCode::kInvalidArgument, path + ": cannot open");
  std::stringstream buffer;
  buffer << file.rdbuf();
  try {
    return YAML::Load(buffer.str());
  } catch (const YAML::Exception& e) {
    return Status::error(StatusCode::kInvalidArgument, path + ": YAML syntax error: " + e.what());
  }
}

/// Every entry of the mapping under `key` through `convert` (name, value node, key path).
template <typename Value, typename Convert>
Result<std::map<std::string, Value>> loadNamed(const std::string& path, const std::string& key, bool required,
                                               Convert convert) {
  Result<YAML::Node> root = loadRoot(path);
  if (!root.ok()) return root.status();
  try {
    std::map<std::string, Value> out;
    if (root->IsNull() && !required) return out;
    const YAML::Node values = child(root.value(), key, "", required);
    if (!values.IsDefined()) return out;
    if (!values.IsMap()) fail(key, "expected a mapping of names to values");
    checkUniqueKeys(values, key);
    for (const auto& entry : values) {
      const std::string name = entry.first.Scalar();
      out[name] = convert(entry.second, join(key, name));
    }
    return out;
  } catch (const YamlError& e) {
    return Status::error(e.code, path + ": " + e.key + ": " + e.message);
  } catch (const YAML::Exception& e) {
    return Status::error(StatusCode::kInvalidArgument, path + ": " + e.what());
  }
}

}  // namespace

Result<std::map<std::string, double>> loadNamedNumbers(const std::string& path, const std::string& key, bool required) {
  return loadNamed<double>(path, key, required,
                           [](const YAML::Node& node, const std::string& at) { return toDouble(node, at); });
}

Result<std::map<std::string, std::string>> loadNamedStrings(const std::string& path, const std::string& key,
                                                            bool required) {
  return loadNamed<std::string>(path, key, required, [](const YAML::Node& node, const std::string& at) {
    if (!node.IsScalar() || node.Scalar().empty()) fail(at, "expected a non-empty string");
    return node.Scalar();
  });
}

Status checkTopLevelKeys(const std::string& path, const std::vector<std::string>& allowed) {
  Result<YAML::Node> root = loadRoot(path);
  if (!root.ok()) return root.status();
  if (root->IsNull()) return Status::success();
  if (!root->IsMap()) return Status::error(StatusCode::kInvalidArgument, path + ": expected a mapping");
  for (const auto& entry : root.value()) {
    const std::string key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string known;
    for (const std::string& a : allowed) known += (known.empty() ? "" : ", ") + a;
    return Status::error(StatusCode::kInvalidArgument, path + ": " + key + ": unknown key (known: " + known + ")");
  }
  return Status::success();
}

std::string sceneToYaml(const Scene& scene) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap;
  out << YAML::Key << "id" << YAML::Value << scene.id;
  out << YAML::Key << "frame_id" << YAML::Value << scene.frame_id;
  out << YAML::Key << "robot" << YAML::Value << scene.robot;
  if (!scene.arm.empty()) out << YAML::Key << "arm" << YAML::Value << scene.arm;
  out << YAML::Key << "environment" << YAML::Value << scene.environment;
  out << YAML::Key << "category" << YAML::Value << categoryName(scene.category);
  out << YAML::Key << "activity" << YAML::Value << activityName(scene.activity);
  out << YAML::Key << "joint_names" << YAML::Value << YAML::Flow << scene.joint_names;
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < scene.start.size(); ++i) out << scene.start[i];
  out << YAML::EndSeq;
  out << YAML::Key << "goal" << YAML::Value;
  emitPose(out, scene.goal);
  out << YAML::Key << "held_object" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << scene.held.name;
  if (!scene.held.type.empty()) out << YAML::Key << "type" << YAML::Value << scene.held.type;
  out << YAML::Key << "shape" << YAML::Value;
  emitShape(out, scene.held.shape);
  out << YAML::Key << "attributes" << YAML::Value;
  emitAttributes(out, scene.held.attributes);
  out << YAML::Key << "grasp" << YAML::Value;
  emitPose(out, scene.held.grasp);
  out << YAML::EndMap;
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const SceneObject& object : scene.objects) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << object.id;
    if (!object.type.empty()) out << YAML::Key << "type" << YAML::Value << object.type;
    out << YAML::Key << "shape" << YAML::Value;
    emitShape(out, object.shape);
    out << YAML::Key << "pose" << YAML::Value;
    emitPose(out, object.pose);
    out << YAML::Key << "attributes" << YAML::Value;
    emitAttributes(out, object.attributes);
    if (object.is_table) out << YAML::Key << "table" << YAML::Value << true;
    if (object.is_human) out << YAML::Key << "human" << YAML::Value << true;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace coactive
