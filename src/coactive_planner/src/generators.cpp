#include <algorithm>
#include <cmath>

#include "coactive_planner/detour.h"
#include "coactive_planner/path_optimizer.h"
#include "coactive_planner/trajectory_generator.h"

namespace coactive {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kToolStep = 0.02;     ///< m between IK steps along a tool path
constexpr double kAngleStep = 0.08;    ///< rad between IK steps along a tool path
constexpr double kMaxJointJump = 0.3;  ///< rad; a larger step between IK solutions means a discontinuity
constexpr double kLiftHeight = 0.1;    ///< m: the RRT tree grows between configurations this far above start and goal
constexpr double kPostureGain = 0.05;  ///< fraction of the distance to the preferred posture per IK iteration

double uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

const Eigen::VectorXd& pickGoal(const PlanningTask& task, std::mt19937& rng) {
  return task.goals[std::uniform_int_distribution<std::size_t>(0, task.goals.size() - 1)(rng)];
}

JointPlanSettings planSettings(const PlanningTask& task, OmplPlannerType type) {
  JointPlanSettings settings;
  settings.type = type;
  settings.max_checks = task.max_checks_per_plan;
  settings.deadline = task.deadline;
  return settings;
}

/// Radius of a circle around the centre that contains the object's horizontal footprint.
double footprintRadius(const SceneObject& object) {
  const Shape& shape = object.shape;
  if (std::abs(object.pose.linear()(2, 2)) < 0.99) return shape.boundingRadius();
  switch (shape.type) {
    case Shape::Type::kBox:
      return 0.5 * std::hypot(shape.dimensions.x(), shape.dimensions.y());
    case Shape::Type::kCylinder:
    case Shape::Type::kSphere:
      return shape.dimensions.x();
  }
  return shape.boundingRadius();
}

/// Top of the highest scene object whose footprint covers (x, y); -inf when none.
double surfaceBelow(const Scene& scene, const Eigen::Vector3d& point) {
  double top = -std::numeric_limits<double>::infinity();
  for (const SceneObject& object : scene.objects) {
    const Eigen::Vector3d center = object.pose.translation();
    bool covers = false;
    if (object.is_table && object.shape.type == Shape::Type::kBox) {
      // Tables are large boxes: test the footprint in the table's own frame.
      const Eigen::Vector3d local = object.pose.inverse() * Eigen::Vector3d(point.x(), point.y(), center.z());
      covers = std::abs(local.x()) <= 0.5 * object.shape.dimensions.x() &&
               std::abs(local.y()) <= 0.5 * object.shape.dimensions.y();
    } else {
      covers = (point.head<2>() - center.head<2>()).norm() <= footprintRadius(object);
    }
    if (covers) top = std::max(top, center.z() + object.shape.verticalHalfExtent(object.pose.linear()));
  }
  return top;
}

/// Poses of the held object between start and goal: lift, via, approach.
struct ObjectKeyframes {
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd posture;  ///< joint configuration the arm's redundancy drifts towards along the path
};

Eigen::Quaterniond slerp(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double t) {
  return Eigen::Quaterniond(a).slerp(t, Eigen::Quaterniond(b));
}

Eigen::Vector3d sampleViaPosition(const PlanningTask& task, const Eigen::Vector3d& lift_start,
                                  const Eigen::Vector3d& lift_goal, double held_half_height, std::mt19937& rng,
                                  double* fraction) {
  const Scene& scene = *task.scene;
  std::vector<const SceneObject*> obstacles;
  for (const SceneObject& object : scene.objects) {
    if (object.is_table) continue;
    // Only objects near the start-goal corridor make useful via points.
    const Eigen::Vector3d c = object.pose.translation();
    const Eigen::Vector3d a = lift_start;
    const Eigen::Vector3d ab = lift_goal - lift_start;
    const double t = ab.head<2>().squaredNorm() > 1e-12
                         ? std::clamp((c - a).head<2>().dot(ab.head<2>()) / ab.head<2>().squaredNorm(), 0.0, 1.0)
                         : 0.0;
    if (((a + t * ab) - c).head<2>().norm() < 0.6) obstacles.push_back(&object);
  }
  const double mode = uniform(rng, 0.0, 1.0);
  const double high = std::max(lift_start.z(), lift_goal.z());
  Eigen::Vector3d via;
  if (obstacles.empty() || mode < 0.4) {
    *fraction = uniform(rng, 0.3, 0.7);
    via = lift_start + *fraction * (lift_goal - lift_start);
    Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(lift_goal - lift_start);
    side.z() = 0.0;
    if (side.norm() < 1e-6) side = Eigen::Vector3d::UnitY();
    via += side.normalized() * uniform(rng, -0.3, 0.3);
    via.z() = high + uniform(rng, 0.0, 0.15);
  } else {
    const SceneObject& object = *obstacles[std::uniform_int_distribution<std::size_t>(0, obstacles.size() - 1)(rng)];
    const Eigen::Vector3d center = object.pose.translation();
    const double top = center.z() + object.shape.verticalHalfExtent(object.pose.linear());
    if (mode < 0.75 && !object.is_human) {
      via = center;
      via.z() = std::max(top + held_half_height + uniform(rng, 0.04, 0.15), high - 0.05);
    } else {
      const double angle = uniform(rng, -kPi, kPi);
      const double distance = footprintRadius(object) + held_half_height + uniform(rng, 0.08, 0.25);
      via = center + distance * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
      via.z() = high + uniform(rng, -0.05, 0.1);
    }
    const Eigen::Vector3d ab = lift_goal - lift_start;
    *fraction = ab.squaredNorm() > 1e-12 ? std::clamp((via - lift_start).dot(ab) / ab.squaredNorm(), 0.15, 0.85) : 0.5;
  }
  const double floor = surfaceBelow(scene, via);
  if (std::isfinite(floor)) via.z() = std::max(via.z(), floor + held_half_height + 0.04);
  return via;
}

enum class ViaOrientation { kInterpolated, kTilted, kRandom };

/// Lift pose, via pose and approach pose of the held object (start and goal are not included).
ObjectKeyframes sampleKeyframes(const PlanningTask& task, ViaOrientation orientation, std::mt19937& rng) {
  const Eigen::Isometry3d& start = task.start_object;
  const Eigen::Isometry3d& goal = task.scene->goal;
  const double held_half_height = task.scene->held.shape.verticalHalfExtent(goal.linear());
  Eigen::Isometry3d lift = start;
  lift.translation().z() += uniform(rng, 0.04, 0.15);
  Eigen::Isometry3d approach = goal;
  approach.translation().z() += uniform(rng, 0.04, 0.15);

  double fraction = 0.5;
  Eigen::Isometry3d via = Eigen::Isometry3d::Identity();
  via.translation() =
      sampleViaPosition(task, lift.translation(), approach.translation(), held_half_height, rng, &fraction);
  const Eigen::Matrix3d base = slerp(start.linear(), goal.linear(), fraction).toRotationMatrix();
  double tilt = 0.0;
  if (orientation == ViaOrientation::kTilted) tilt = uniform(rng, 50.0, 110.0) * kPi / 180.0;
  if (orientation == ViaOrientation::kRandom) tilt = uniform(rng, 0.0, 1.0) < 0.5 ? 0.0 : uniform(rng, 0.3, 1.9);
  const double axis_angle = uniform(rng, -kPi, kPi);
  const Eigen::Vector3d axis(std::cos(axis_angle), std::sin(axis_angle), 0.0);
  const double yaw = uniform(rng, -0.6, 0.6);
  via.linear() =
      (Eigen::AngleAxisd(tilt, axis) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())).toRotationMatrix() * base;
  // Different postures make the same tool path a different arm motion (elbow high or low, wrist turned).
  Eigen::VectorXd posture = task.start;
  for (int i = 0; i < posture.size(); ++i) posture[i] += uniform(rng, -0.8, 0.8);
  return {{lift, via, approach}, task.model->clampToLimits(posture)};
}

/// Damped least-squares IK of the held object's pose from `seed`. With `free_yaw` only the object's vertical axis
/// direction is constrained (its rotation about that axis is free), which leaves the arm two redundant degrees
/// of freedom along a carry. The null-space motion pulls joints near a limit towards the middle of their range
/// (RobotModel::inverseKinematics has no such term, and a long tool path would otherwise run into a limit) and,
/// when given, the whole arm towards `posture`.
std::optional<Eigen::VectorXd> trackObject(const RobotModel& model, const Eigen::Isometry3d& grasp,
                                           const Eigen::Isometry3d& target, bool free_yaw, const Eigen::VectorXd& seed,
                                           const IkSettings& settings, const Eigen::VectorXd* posture = nullptr) {
  const int dof = model.dof();
  Eigen::VectorXd middle(dof);
  Eigen::VectorXd half_range(dof);
  for (int i = 0; i < dof; ++i) {
    middle[i] = 0.5 * (model.limits()[i].lower + model.limits()[i].upper);
    half_range[i] = 0.5 * (model.limits()[i].upper - model.limits()[i].lower);
  }
  const double lambda2 = settings.damping * settings.damping;
  const Eigen::Vector3d target_axis = target.linear().col(2);
  const Eigen::Matrix3d yaw_projection = Eigen::Matrix3d::Identity() - target_axis * target_axis.transpose();
  Eigen::VectorXd q = seed;
  Eigen::Matrix<double, 6, 1> error;
  std::vector<Eigen::Isometry3d> frames;
  for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
    model.forwardKinematics(q, &frames);  // once for the pose and the Jacobian
    const Eigen::Isometry3d tool = model.toolPose(frames);
    const Eigen::Isometry3d object = tool * grasp;
    error.head<3>() = target.translation() - object.translation();
    double angle = 0.0;
    if (free_yaw) {
      const Eigen::Vector3d axis = object.linear().col(2);
      const Eigen::Vector3d cross = axis.cross(target_axis);
      angle = std::atan2(cross.norm(), axis.dot(target_axis));
      error.tail<3>() = cross.norm() > 1e-12 ? Eigen::Vector3d(cross.normalized() * angle) : Eigen::Vector3d::Zero();
    } else {
      const Eigen::AngleAxisd rotation(target.linear() * object.linear().transpose());
      angle = rotation.angle();
      error.tail<3>() = rotation.angle() * rotation.axis();
    }
    if (error.head<3>().norm() < settings.position_tolerance && angle < settings.orientation_tolerance) return q;

    Eigen::MatrixXd jacobian = model.jacobian(frames);
    const Eigen::Vector3d lever = object.translation() - tool.translation();
    Eigen::Matrix3d skew;
    skew << 0, -lever.z(), lever.y(), lever.z(), 0, -lever.x(), -lever.y(), lever.x(), 0;
    jacobian.topRows(3) -= skew * jacobian.bottomRows(3);  // velocity of the object's centre
    if (free_yaw) jacobian.bottomRows(3) = yaw_projection * jacobian.bottomRows(3);
    const Eigen::Matrix<double, 6, 6> jjt =
        jacobian * jacobian.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(jjt);
    Eigen::VectorXd step = jacobian.transpose() * solver.solve(error);
    const Eigen::VectorXd offset = (q - middle).cwiseQuotient(half_range);  // -1 .. 1 between the limits
    Eigen::VectorXd centering = -0.2 * offset.cwiseAbs2().cwiseProduct(q - middle);
    if (posture) centering -= kPostureGain * (q - *posture);
    step += centering - jacobian.transpose() * solver.solve(jacobian * centering);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.2) step *= 0.2 / largest;
    q = model.clampToLimits(q + step);
  }
  return std::nullopt;
}

/// Follows straight segments between poses of the held object (centre linear, orientation slerp) with IK seeded
/// by the previous step, so the object does what the keyframes say in between. Up to the last keyframe only the
/// object's axis direction is followed (yaw free); the final segment to the goal follows the full pose, starting
/// from the orientation actually reached.
std::optional<JointPath> followObjectPoses(const PlanningTask& task, const std::vector<Eigen::Isometry3d>& poses,
                                           const Eigen::VectorXd& posture) {
  const RobotModel& model = *task.model;
  const Eigen::Isometry3d& grasp = task.scene->held.grasp;
  JointPath path{task.start};
  Eigen::VectorXd q = task.start;
  Eigen::Isometry3d previous = task.start_object;
  std::vector<Eigen::Isometry3d> targets = poses;
  targets.push_back(task.scene->goal);
  IkSettings final_ik = task.path_ik;
  final_ik.position_tolerance = task.goal_ik.position_tolerance;
  final_ik.orientation_tolerance = task.goal_ik.orientation_tolerance;
  final_ik.max_iterations = std::max(final_ik.max_iterations, task.goal_ik.max_iterations);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const bool last_segment = k + 1 == targets.size();
    if (last_segment) previous = model.toolPose(q) * grasp;
    const Eigen::Isometry3d& next = targets[k];
    const double distance = (next.translation() - previous.translation()).norm();
    const double angle = Eigen::AngleAxisd(next.linear() * previous.linear().transpose()).angle();
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(distance / kToolStep, angle / kAngleStep))));
    const Eigen::Quaterniond from(previous.linear());
    const Eigen::Quaterniond to(next.linear());
    for (int i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
      object.translation() = previous.translation() + t * (next.translation() - previous.translation());
      object.linear() = from.slerp(t, to).toRotationMatrix();
      const bool final_step = last_segment && i == steps;
      const std::optional<Eigen::VectorXd> solution =
          trackObject(model, grasp, object, !last_segment, q, final_step ? final_ik : task.path_ik, &posture);
      if (!solution) return std::nullopt;
      if ((*solution - q).cwiseAbs().maxCoeff() > kMaxJointJump) return std::nullopt;
      q = *solution;
      path.push_back(q);
    }
    previous = next;
  }
  return path;
}

/// A posture for the arm's redundancy: the start moved by up to `spread` rad in every joint.
Eigen::VectorXd samplePosture(const PlanningTask& task, double spread, std::mt19937& rng) {
  Eigen::VectorXd posture = task.start;
  for (int i = 0; i < posture.size(); ++i) posture[i] += uniform(rng, -spread, spread);
  return task.model->clampToLimits(posture);
}

class RrtConnectGenerator : public TrajectoryGenerator {
 public:
  const std::string& name() const override { return name_; }
  std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& workspace,
                                    std::mt19937& rng) const override {
    const Eigen::VectorXd& goal = pickGoal(task, rng);
    const std::uint32_t seed = static_cast<std::uint32_t>(rng());
    std::optional<JointPath> path =
        workspace.planner.plan(task.start, {goal}, planSettings(task, OmplPlannerType::kRRTConnect), seed);
    if (path) workspace.planner.shortcut(&*path, 10, rng);
    return path;
  }

 private:
  std::string name_ = "rrt_connect";
};

/// The configuration with the tool kLiftHeight above `tool` (IK seeded with `q`), when it and the straight
/// joint-space move from `q` to it are collision-free.
std::optional<Eigen::VectorXd> liftedConfiguration(const PlanningTask& task, GeneratorWorkspace& workspace,
                                                   const Eigen::VectorXd& q, const Eigen::Isometry3d& tool) {
  Eigen::Isometry3d above = tool;
  above.translation().z() += kLiftHeight;
  std::optional<Eigen::VectorXd> lifted =
      trackObject(*task.model, Eigen::Isometry3d::Identity(), above, false, q, task.goal_ik);
  if (!lifted || workspace.world.inCollision(*lifted) ||
      workspace.world.segmentInCollision(q, *lifted, task.resolution)) {
    return std::nullopt;
  }
  return lifted;
}

class RrtGenerator : public TrajectoryGenerator {
 public:
  const std::string& name() const override { return name_; }
  std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& workspace,
                                    std::mt19937& rng) const override {
    const Eigen::VectorXd& goal = pickGoal(task, rng);
    JointPlanSettings settings = planSettings(task, OmplPlannerType::kRRT);
    settings.range = 0.6;
    settings.goal_bias = 0.2;
    // Unidirectional RRT either finds its way quickly or wanders for a long time; give up early and retry.
    settings.max_checks = std::min<std::uint64_t>(settings.max_checks, 2500);
    // A start or goal resting on a surface is a trap for a single tree (extensions towards most samples run
    // into the surface), so the tree grows between configurations lifted above them, joined by straight moves.
    const std::optional<Eigen::VectorXd> lifted =
        liftedConfiguration(task, workspace, task.start, task.model->toolPose(task.start));
    const std::optional<Eigen::VectorXd> pregoal = liftedConfiguration(task, workspace, goal, task.goal_tool);
    std::optional<JointPath> path = workspace.planner.plan(lifted ? *lifted : task.start, {pregoal ? *pregoal : goal},
                                                           settings, static_cast<std::uint32_t>(rng()));
    if (!path) return std::nullopt;
    if (lifted) path->insert(path->begin(), task.start);
    if (pregoal) path->push_back(goal);
    return path;
  }

 private:
  std::string name_ = "rrt";
};

class ViaPoseGenerator : public TrajectoryGenerator {
 public:
  ViaPoseGenerator(std::string name, ViaOrientation orientation) : name_(std::move(name)), orientation_(orientation) {}
  const std::string& name() const override { return name_; }
  std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& /*workspace*/,
                                    std::mt19937& rng) const override {
    const ObjectKeyframes keyframes = sampleKeyframes(task, orientation_, rng);
    return followObjectPoses(task, keyframes.poses, keyframes.posture);
  }

 private:
  std::string name_;
  ViaOrientation orientation_;
};

class ViaRrtGenerator : public TrajectoryGenerator {
 public:
  const std::string& name() const override { return name_; }
  std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& workspace,
                                    std::mt19937& rng) const override {
    const ObjectKeyframes keyframes = sampleKeyframes(task, ViaOrientation::kRandom, rng);
    IkSettings ik = task.goal_ik;
    ik.max_iterations = std::max(ik.max_iterations, 300);
    const std::optional<Eigen::VectorXd> via =
        trackObject(*task.model, task.scene->held.grasp, keyframes.poses[1], true, task.start, ik, &keyframes.posture);
    if (!via || workspace.world.inCollision(*via)) return std::nullopt;
    const JointPlanSettings settings = planSettings(task, OmplPlannerType::kRRTConnect);
    std::optional<JointPath> first =
        workspace.planner.plan(task.start, {*via}, settings, static_cast<std::uint32_t>(rng()));
    if (!first) return std::nullopt;
    std::optional<JointPath> second =
        workspace.planner.plan(*via, {pickGoal(task, rng)}, settings, static_cast<std::uint32_t>(rng()));
    if (!second) return std::nullopt;
    workspace.planner.shortcut(&*first, 5, rng);
    workspace.planner.shortcut(&*second, 5, rng);
    first->insert(first->end(), second->begin() + 1, second->end());
    return first;
  }

 private:
  std::string name_ = "via_rrt";
};

class ViaAroundGenerator : public TrajectoryGenerator {
 public:
  const std::string& name() const override { return name_; }
  std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& /*workspace*/,
                                    std::mt19937& rng) const override {
    std::optional<DetourPlan> plan = planViaAround(task, rng);
    if (!plan) return std::nullopt;
    return std::move(plan->path);
  }

 private:
  std::string name_ = "via_around";
};

class ViaLowGenerator : public TrajectoryGenerator {
 public:
  const std::string& name() const override { return name_; }
  std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& /*workspace*/,
                                    std::mt19937& rng) const override {
    std::optional<LowCarryPlan> plan = planViaLow(task, rng);
    if (!plan) return std::nullopt;
    return std::move(plan->path);
  }

 private:
  std::string name_ = "via_low";
};

/// A seed from one of the other generators, then STOMP under geometric costs with weights drawn per candidate
/// (path_optimizer.h), so the candidate set spans the trade-offs between clearance, height, uprightness,
/// footprints, length and smoothness. Every accepted update passes the dense collision check.
class OptimizedGenerator : public TrajectoryGenerator {
 public:
  OptimizedGenerator() {
    for (const char* seed : {"via_around", "via_low", "via_upright", "rrt_connect"})
      seeds_.push_back(makeGenerator(seed));
  }
  const std::string& name() const override { return name_; }
  std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& workspace,
                                    std::mt19937& rng) const override {
    const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, seeds_.size() - 1)(rng);
    std::optional<JointPath> seed = seeds_[pick]->generate(task, workspace, rng);
    if (!seed) return std::nullopt;
    const JointPath path = resamplePath(*seed, kOptimizedWaypoints);
    if (!checkPath(workspace.world, path, task.resolution).ok()) return std::nullopt;
    const GeometricCostWeights weights = GeometricCostWeights::sample(rng);
    CollisionWorld& world = workspace.world;
    const WaypointCosts costs = geometricCosts(*task.scene, weights, world);
    const PathAcceptance accept = [&](const JointPath& candidate) {
      return std::chrono::steady_clock::now() < task.deadline && checkPath(world, candidate, task.resolution).ok();
    };
    return stompOptimize(path, *task.model, costs, accept, rng, settings_).path;
  }

 private:
  static constexpr int kOptimizedWaypoints = 30;
  std::string name_ = "optimized";
  std::vector<std::unique_ptr<TrajectoryGenerator>> seeds_;
  StompSettings settings_;
};

}  // namespace

std::optional<DetourPlan> planViaAround(const PlanningTask& task, std::mt19937& rng) {
  std::optional<Detour> detour = sampleDetour(*task.scene, task.start_object, task.scene->goal, rng);
  if (!detour) return std::nullopt;
  const Eigen::VectorXd posture = samplePosture(task, uniform(rng, 0.2, 0.8), rng);
  std::optional<JointPath> path = followObjectPoses(task, detour->poses, posture);
  if (!path) return std::nullopt;
  return DetourPlan{std::move(*path), std::move(*detour)};
}

std::optional<LowCarryPlan> planViaLow(const PlanningTask& task, std::mt19937& rng) {
  LowCarry carry = sampleLowCarry(*task.scene, task.start_object, task.scene->goal, rng);
  const Eigen::VectorXd posture = samplePosture(task, uniform(rng, 0.2, 0.8), rng);
  std::optional<JointPath> path = followObjectPoses(task, carry.poses, posture);
  if (!path) return std::nullopt;
  return LowCarryPlan{std::move(*path), std::move(carry)};
}

std::unique_ptr<TrajectoryGenerator> makeGenerator(const std::string& name) {
  if (name == "rrt_connect") return std::make_unique<RrtConnectGenerator>();
  if (name == "rrt") return std::make_unique<RrtGenerator>();
  if (name == "via_upright") return std::make_unique<ViaPoseGenerator>(name, ViaOrientation::kInterpolated);
  if (name == "via_tilted") return std::make_unique<ViaPoseGenerator>(name, ViaOrientation::kTilted);
  if (name == "via_rrt") return std::make_unique<ViaRrtGenerator>();
  if (name == "via_around") return std::make_unique<ViaAroundGenerator>();
  if (name == "via_low") return std::make_unique<ViaLowGenerator>();
  if (name == "optimized") return std::make_unique<OptimizedGenerator>();
  return nullptr;
}

const std::vector<std::string>& builtinGeneratorNames() {
  static const std::vector<std::string> names = {"rrt_connect", "rrt",        "via_upright", "via_tilted",
                                                 "via_rrt",     "via_around", "via_low",     "optimized"};
  return names;
}

}  // namespace coactive
