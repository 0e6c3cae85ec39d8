#include "synthetic.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

namespace coactive {
namespace synthetic {
namespace {

constexpr double kTableTop = -0.1;
const Eigen::Vector3d kShoulder(0.06, -0.25, 0.35);
constexpr double kUpperArm = 0.37;
constexpr double kForearm = 0.40;

// Platform-independent uniform draws (std::uniform_real_distribution is implementation-defined).
class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * ((rng_() >> 11) * 0x1.0p-53); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return lo + static_cast<int>(rng_() % static_cast<std::uint64_t>(hi - lo + 1)); }

 private:
  std::mt19937_64 rng_;
};

SceneObject object(const std::string& id, const Shape& shape, double x, double y, double yaw,
                   std::initializer_list<Attribute> attributes) {
  SceneObject o;
  o.id = id;
  o.type = id;
  o.shape = shape;
  const double half = shape.verticalHalfExtent(Eigen::Matrix3d::Identity());
  o.pose = Eigen::Translation3d(x, y, kTableTop + half) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  for (Attribute a : attributes) o.attributes.set(static_cast<int>(a));
  return o;
}

Eigen::Vector3d elbowFor(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& wrist, double swivel) {
  Eigen::Vector3d axis = wrist - shoulder;
  const double reach = std::clamp(axis.norm(), 1e-6, kUpperArm + kForearm - 1e-6);
  axis.normalize();
  const double cos_a =
      std::clamp((kUpperArm * kUpperArm + reach * reach - kForearm * kForearm) / (2.0 * kUpperArm * reach), -1.0, 1.0);
  const double sin_a = std::sqrt(1.0 - cos_a * cos_a);
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - axis.z() * axis;
  if (up.norm() < 1e-9) up = Eigen::Vector3d::UnitX();
  up.normalize();
  const Eigen::Vector3d bend = Eigen::AngleAxisd(swivel, axis) * up;
  return shoulder + kUpperArm * (cos_a * axis + sin_a * bend);
}

Waypoint annotate(double time, const Eigen::Isometry3d& object_pose, double swivel, int joints) {
  Waypoint w;
  w.time = time;
  w.object = object_pose;
  w.tool = object_pose * Eigen::Translation3d(0, 0, -0.1);
  w.shoulder = kShoulder;
  w.wrist = object_pose * Eigen::Vector3d(0, 0, 0.15);
  w.elbow = elbowFor(w.shoulder, w.wrist, swivel);
  w.positions = Eigen::VectorXd::Constant(joints, swivel);
  return w;
}

bool over(const SceneObject& o, const Eigen::Vector3d& p, double margin) {
  const Eigen::Vector3d local = o.pose.inverse() * p;
  if (o.shape.type == Shape::Type::kBox) {
    return std::abs(local.x()) <= 0.5 * o.shape.dimensions.x() + margin &&
           std::abs(local.y()) <= 0.5 * o.shape.dimensions.y() + margin && local.z() > 0.0;
  }
  return local.head<2>().norm() <= o.shape.dimensions.x() + margin && local.z() > 0.0;
}

}  // namespace

Scene groceryScene(Held held, int variant) {
  Scene scene;
  scene.frame_id = "base";
  scene.robot = "baxter";
  scene.arm = "right";
  scene.environment = "synthetic_counter";
  scene.joint_names = {"j0", "j1", "j2", "j3", "j4", "j5", "j6"};
  scene.start = Eigen::VectorXd::Zero(7);
  using A = Attribute;
  SceneObject counter = object("counter", Shape::box(0.9, 1.8, 0.05), 0.75, 0.0, 0.0, {});
  counter.pose.translation().z() = kTableTop - 0.025;
  counter.is_table = true;
  scene.objects.push_back(counter);
  scene.objects.push_back(object("laptop", Shape::box(0.34, 0.24, 0.02), 0.75, 0.05, 0.1, {A::kElectronic}));
  scene.objects.push_back(object("flower_vase", Shape::cylinder(0.05, 0.25), 0.9, -0.35, 0.0, {A::kFragile}));
  scene.objects.push_back(object("egg_carton", Shape::box(0.3, 0.1, 0.07), 0.55, 0.35, 0.0, {A::kFragile}));
  scene.objects.push_back(object("hot_coffee", Shape::cylinder(0.04, 0.12), 1.0, 0.3, 0.0, {A::kHot, A::kLiquid}));
  scene.objects.push_back(object("knife", Shape::box(0.25, 0.03, 0.02), 0.6, -0.2, 0.5, {A::kSharp}));
  scene.objects.push_back(object("bowl_of_water", Shape::cylinder(0.08, 0.07), 1.05, -0.05, 0.0, {A::kLiquid}));
  scene.objects.push_back(object("metal_box", Shape::box(0.15, 0.15, 0.12), 0.5, 0.0, 0.3, {A::kHeavy}));
  scene.objects.push_back(object("cereal_box", Shape::box(0.2, 0.07, 0.3), 1.1, 0.6, 0.0, {}));
  scene.objects.push_back(object("tomatoes", Shape::sphere(0.04), 0.95, 0.1, 0.0, {A::kFragile}));
  SceneObject cashier = object("cashier", Shape::cylinder(0.2, 1.7), 1.45, 0.0, 0.0, {A::kHuman});
  cashier.is_human = true;
  scene.objects.push_back(cashier);
  if (variant != 0) {
    Random random(static_cast<std::uint64_t>(variant) * 7919u);
    for (std::size_t i = 1; i + 1 < scene.objects.size(); ++i) {
      scene.objects[i].pose.pretranslate(Eigen::Vector3d(random.uniform(-0.06, 0.06), random.uniform(-0.06, 0.06), 0));
    }
  }

  switch (held) {
    case Held::kCupOfWater:
      scene.held.name = "cup_of_water";
      scene.held.shape = Shape::cylinder(0.04, 0.1);
      scene.held.attributes.set(static_cast<int>(A::kLiquid));
      break;
    case Held::kKnife:
      scene.held.name = "knife";
      scene.held.shape = Shape::box(0.22, 0.03, 0.02);
      scene.held.attributes.set(static_cast<int>(A::kSharp));
      break;
    case Held::kMetalBox:
      scene.held.name = "metal_box";
      scene.held.shape = Shape::box(0.12, 0.12, 0.1);
      scene.held.attributes.set(static_cast<int>(A::kHeavy));
      break;
  }
  scene.held.type = scene.held.name;
  scene.held.grasp = Eigen::Translation3d(0, 0, 0.1) * Eigen::Quaterniond::Identity();
  const double rest = kTableTop + scene.held.shape.verticalHalfExtent(Eigen::Matrix3d::Identity()) + 0.01;
  scene.goal = Eigen::Translation3d(0.75, 0.65, rest) * Eigen::Quaterniond::Identity();
  scene.id = "synthetic/grocery_" + scene.held.name + "_" + std::to_string(variant);
  return scene;
}

Eigen::Vector3d startPosition(const Scene& scene) { return Eigen::Vector3d(0.4, -0.7, scene.goal.translation().z()); }

Trajectory straightCarry(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int waypoints) {
  Trajectory trajectory;
  trajectory.id = "straight";
  trajectory.generator = "synthetic";
  for (int j = 0; j < waypoints; ++j) {
    const double u = waypoints > 1 ? static_cast<double>(j) / (waypoints - 1) : 0.0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1.0 - u) * from + u * to;
    trajectory.waypoints.push_back(annotate(u * 3.0, pose, 0.0, 7));
  }
  return trajectory;
}

std::vector<Trajectory> candidates(const Scene& scene, int count, std::uint64_t seed, int waypoints) {
  Random random(seed);
  const Eigen::Vector3d start = startPosition(scene);
  const Eigen::Vector3d goal = scene.goal.translation();
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(goal - start).normalized();
  std::vector<Trajectory> out;
  out.reserve(count);
  for (int c = 0; c < count; ++c) {
    const double lift = random.uniform(0.02, 0.45);
    const double detour = random.chance(0.6) ? random.uniform(-0.35, 0.35) : 0.0;
    const double tilt = random.chance(0.4) ? random.uniform(0.1, 1.3) : 0.0;
    const double tilt_axis = random.uniform(0.0, 2.0 * M_PI);
    const double bob = random.chance(0.3) ? random.uniform(0.005, 0.04) : 0.0;
    const int bob_cycles = random.integer(3, 9);
    const double yaw_turn = random.uniform(-1.0, 1.0);
    const double swivel = random.uniform(-0.8, 0.8);
    const bool eased = random.chance(0.5);
    Trajectory trajectory;
    trajectory.id = "candidate_" + std::to_string(c);
    trajectory.scene_id = scene.id;
    trajectory.generator = c % 3 == 0 ? "birrt" : (c % 3 == 1 ? "rrt" : "via_point");
    trajectory.joint_names = scene.joint_names;
    const double duration = 3.0 + 2.0 * lift;
    for (int j = 0; j < waypoints; ++j) {
      const double u = static_cast<double>(j) / (waypoints - 1);
      const double arc = std::sin(M_PI * u);
      Eigen::Vector3d p = (1.0 - u) * start + u * goal;
      p += lift * arc * Eigen::Vector3d::UnitZ() + detour * arc * across;
      p.z() += bob * std::sin(2.0 * M_PI * bob_cycles * u) * arc;
      const Eigen::Vector3d tilt_direction(std::cos(tilt_axis), std::sin(tilt_axis), 0.0);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() =
          (Eigen::AngleAxisd(tilt * arc, tilt_direction) * Eigen::AngleAxisd(yaw_turn * u, Eigen::Vector3d::UnitZ()))
              .toRotationMatrix();
      pose.translation() = p;
      const double time = duration * (eased ? u - std::sin(2.0 * M_PI * u) / (2.0 * M_PI) * 0.8 : u);
      trajectory.waypoints.push_back(annotate(time, pose, swivel, static_cast<int>(scene.joint_names.size())));
    }
    out.push_back(std::move(trajectory));
  }
  return out;
}

double hiddenScore(const Scene& scene, const Trajectory& trajectory) {
  const auto& wps = trajectory.waypoints;
  if (wps.empty()) return 0.0;
  const AttributeSet& held = scene.held.attributes;
  const bool spills = has(held, Attribute::kLiquid) || has(held, Attribute::kHot);
  double max_tilt = 0.0, max_height = 0.0, jerk = 0.0, length = 0.0;
  int over_electronic = 0, over_fragile = 0;
  double human_clearance = 1e9;
  for (std::size_t j = 0; j < wps.size(); ++j) {
    const Eigen::Vector3d p = wps[j].object.translation();
    const double up = std::clamp(wps[j].object.linear()(2, 2), -1.0, 1.0);
    max_tilt = std::max(max_tilt, std::acos(up));
    max_height = std::max(max_height, p.z() - kTableTop);
    if (j > 0) length += (p - wps[j - 1].object.translation()).norm();
    if (j > 0 && j + 1 < wps.size()) {
      jerk += (wps[j + 1].object.translation() - 2.0 * p + wps[j - 1].object.translation()).squaredNorm();
    }
    bool electronic_below = false, fragile_below = false;
    for (const SceneObject& o : scene.objects) {
      if (o.is_table) continue;
      if (o.is_human || has(o.attributes, Attribute::kHuman)) {
        const double d = (p.head<2>() - o.pose.translation().head<2>()).norm() - o.shape.dimensions.x();
        human_clearance = std::min(human_clearance, d);
      }
      if (has(o.attributes, Attribute::kElectronic) && over(o, p, 0.05)) electronic_below = true;
      if (has(o.attributes, Attribute::kFragile) && over(o, p, 0.05)) fragile_below = true;
    }
    over_electronic += electronic_below;
    over_fragile += fragile_below;
  }
  const double n = static_cast<double>(wps.size());
  const double straight = (wps.back().object.translation() - wps.front().object.translation()).norm();
  double score = 0.0;
  if (spills) score -= 4.0 * max_tilt + 5.0 * over_electronic / n + 2.0 * max_height;
  if (has(held, Attribute::kFragile)) score -= 1.0 * max_tilt + 2.0 * max_height;
  if (has(held, Attribute::kSharp) && human_clearance < 0.4) score -= 5.0 * (0.4 - human_clearance) / 0.4;
  if (has(held, Attribute::kHeavy)) score -= 4.0 * over_fragile / n + 1.0 * max_height;
  score -= 20.0 * jerk + 1.0 * (straight > 1e-9 ? length / straight - 1.0 : 0.0) + 0.5 * max_height;
  return score;
}

std::vector<double> likertByQuintile(const std::vector<double>& hidden) {
  std::vector<std::size_t> ascending(hidden.size());
  std::iota(ascending.begin(), ascending.end(), 0u);
  std::stable_sort(ascending.begin(), ascending.end(),
                   [&](std::size_t a, std::size_t b) { return hidden[a] < hidden[b]; });
  std::vector<double> labels(hidden.size());
  for (std::size_t r = 0; r < ascending.size(); ++r) labels[ascending[r]] = 1.0 + (5 * r) / ascending.size();
  return labels;
}

}  // namespace synthetic
}  // namespace coactive
