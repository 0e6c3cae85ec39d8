#include "coactive_planner/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>

#include "coactive_planner/joint_space_planner.h"
#include "coactive_planner/ompl_logging.h"
#include "coactive_planner/path_tools.h"

namespace coactive {
namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string vectorText(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return buffer;
}

std::string fingerprint(const JointPath& path) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const Eigen::VectorXd& q : path) {
    for (int i = 0; i < q.size(); ++i) {
      std::uint64_t bits = 0;
      const double value = q[i];
      std::memcpy(&bits, &value, sizeof(bits));
      for (int b = 0; b < 8; ++b) {
        hash ^= (bits >> (8 * b)) & 0xffu;
        hash *= 1099511628211ull;
      }
    }
  }
  char buffer[24];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

}  // namespace

struct Planner::Impl {
  Impl(const RobotModel& robot, const PlannerSettings& planner_settings) : model(robot), settings(planner_settings) {}

  RobotModel model;
  PlannerSettings settings;
  std::shared_ptr<const DisabledPairs> disabled;
  std::shared_ptr<const TrajectorySampler> sampler;

  /// perm[i] = index in `names` of chain joint i.
  Result<std::vector<int>> chainOrder(const std::vector<std::string>& names, const std::string& where) const {
    const std::vector<std::string>& chain = model.jointNames();
    std::map<std::string, int> position;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (std::find(chain.begin(), chain.end(), names[i]) == chain.end()) {
        return Status::error(StatusCode::kUnknownJoint, where + "[" + std::to_string(i) + "] '" + names[i] +
                                                            "' is not a joint of the chain " + model.baseLink() +
                                                            " -> " + model.tipLink() + " (" + joinNames(chain) + ")");
      }
      if (!position.emplace(names[i], static_cast<int>(i)).second) {
        return Status::error(StatusCode::kInvalidArgument, where + " names joint '" + names[i] + "' twice");
      }
    }
    if (names.size() != chain.size()) {
      return Status::error(StatusCode::kWrongJointCount, where + " has " + std::to_string(names.size()) +
                                                             " joints, the chain has " + std::to_string(chain.size()) +
                                                             " (" + joinNames(chain) + ")");
    }
    std::vector<int> order(chain.size());
    for (std::size_t i = 0; i < chain.size(); ++i) order[i] = position.at(chain[i]);
    return order;
  }

  static Eigen::VectorXd reorder(const Eigen::VectorXd& q, const std::vector<int>& order) {
    Eigen::VectorXd result(static_cast<Eigen::Index>(order.size()));
    for (std::size_t i = 0; i < order.size(); ++i) result[i] = q[order[i]];
    return result;
  }

  Status startProblem(const Scene& scene) const {
    for (int j = 0; j < model.dof(); ++j) {
      const JointLimits& limits = model.limits()[j];
      if (scene.start[j] < limits.lower - 1e-6 || scene.start[j] > limits.upper + 1e-6) {
        return Status::error(StatusCode::kStartOutOfLimits,
                             "scene start: joint '" + model.jointNames()[j] + "' at " + std::to_string(scene.start[j]) +
                                 " is outside its limits [" + std::to_string(limits.lower) + ", " +
                                 std::to_string(limits.upper) + "]");
      }
    }
    CollisionWorld world(model, disabled, scene, settings.collision);
    Contact contact;
    if (world.inCollision(scene.start, &contact)) {
      return Status::error(StatusCode::kStartInCollision,
                           "scene start configuration collides: " + contact.body_a + " with " + contact.body_b);
    }
    return Status::success();
  }

  /// A path in chain order from a trajectory whose joint names may be any permutation of the chain's.
  Result<JointPath> chainPath(const Trajectory& trajectory, const std::string& where) const {
    Result<std::vector<int>> order = chainOrder(trajectory.joint_names, where + ".joint_names");
    if (!order.ok()) return order.status();
    JointPath path;
    path.reserve(trajectory.waypoints.size());
    for (std::size_t i = 0; i < trajectory.waypoints.size(); ++i) {
      const Eigen::VectorXd& q = trajectory.waypoints[i].positions;
      const std::string point = where + " waypoint " + std::to_string(i);
      if (q.size() != static_cast<Eigen::Index>(trajectory.joint_names.size())) {
        return Status::error(StatusCode::kWrongJointCount,
                             point + " has " + std::to_string(q.size()) + " positions for " +
                                 std::to_string(trajectory.joint_names.size()) + " joints");
      }
      if (!q.allFinite()) return Status::error(StatusCode::kNonFinite, point + " contains NaN or infinity");
      path.push_back(reorder(q, order.value()));
    }
    return path;
  }

  /// Moves waypoint `index` to `target` and its neighbours up to `radius` away part of the way (raised cosine).
  JointPath blend(const JointPath& path, int index, const Eigen::VectorXd& target, int radius) const {
    const int n = static_cast<int>(path.size());
    const Eigen::VectorXd delta = target - path[index];
    const int left = std::min(radius, index);
    const int right = std::min(radius, n - 1 - index);
    JointPath result = path;
    for (int k = index - left + 1; k < index + right; ++k) {
      double weight = 1.0;
      if (k < index) weight = 0.5 * (1.0 - std::cos(M_PI * (k - (index - left)) / left));
      if (k > index) weight = 0.5 * (1.0 - std::cos(M_PI * ((index + right) - k) / right));
      result[k] = model.clampToLimits(path[k] + weight * delta);
    }
    result[index] = target;
    return result;
  }
};

Result<Planner> Planner::create(const RobotModel& model, const PlannerSettings& settings) {
  ensureOmplLoggingRouted();
  const PlannerLimits& limits = settings.limits;
  if (limits.max_count < 1 || limits.max_objects < 0 || limits.max_waypoints < 2 || !(limits.max_time_budget > 0.0)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "planner limits: max_count >= 1, max_objects >= 0, max_waypoints >= 2 and a positive "
                         "max_time_budget are required");
  }
  if (!(settings.default_time_budget > 0.0) || !std::isfinite(settings.default_time_budget)) {
    return Status::error(StatusCode::kInvalidArgument, "planner default_time_budget must be positive");
  }
  if (!(settings.collision.held_object_margin >= 0.0)) {
    return Status::error(StatusCode::kInvalidArgument, "collision held_object_margin must not be negative");
  }
  auto impl = std::make_shared<Impl>(model, settings);
  impl->disabled = std::make_shared<const DisabledPairs>(DisabledPairs::compute(impl->model, settings.collision));
  Result<std::shared_ptr<const TrajectorySampler>> sampler =
      TrajectorySampler::create(impl->model, impl->disabled, settings.sampler, settings.collision);
  if (!sampler.ok()) return sampler.status();
  impl->sampler = sampler.value();
  return Planner(impl);
}

const RobotModel& Planner::model() const { return impl_->model; }
const PlannerSettings& Planner::settings() const { return impl_->settings; }
const DisabledPairs& Planner::disabledPairs() const { return *impl_->disabled; }
std::shared_ptr<const DisabledPairs> Planner::sharedDisabledPairs() const { return impl_->disabled; }

Result<Scene> Planner::prepareScene(const Scene& scene, bool check_start) const {
  const Impl& impl = *impl_;
  Status status = scene.validate();
  if (!status.ok()) return status;
  if (static_cast<int>(scene.objects.size()) > impl.settings.limits.max_objects) {
    return Status::error(StatusCode::kRequestTooLarge, "scene has " + std::to_string(scene.objects.size()) +
                                                           " objects, the cap is " +
                                                           std::to_string(impl.settings.limits.max_objects));
  }
  if (scene.frame_id != impl.model.baseLink()) {
    return Status::error(StatusCode::kUnknownFrame, "scene frame_id '" + scene.frame_id +
                                                        "' is not the planning chain's base link '" +
                                                        impl.model.baseLink() + "'");
  }
  Result<std::vector<int>> order = impl.chainOrder(scene.joint_names, "scene joint_names");
  if (!order.ok()) return order.status();
  Scene prepared = scene;
  prepared.joint_names = impl.model.jointNames();
  prepared.start = Impl::reorder(scene.start, order.value());
  if (check_start) {
    status = impl.startProblem(prepared);
    if (!status.ok()) return status;
  }
  return prepared;
}

SampleResult Planner::sample(const Scene& scene, const SampleRequest& request) const {
  const Impl& impl = *impl_;
  const PlannerLimits& limits = impl.settings.limits;
  SampleResult result;
  if (request.count < 1 || request.count > limits.max_count) {
    result.status =
        Status::error(StatusCode::kCountOutOfRange,
                      "count " + std::to_string(request.count) + " is outside 1.." + std::to_string(limits.max_count));
    return result;
  }
  if (request.num_waypoints == 1 || request.num_waypoints < 0) {
    result.status =
        Status::error(StatusCode::kInvalidArgument,
                      "num_waypoints " + std::to_string(request.num_waypoints) + " must be 0 or at least 2");
    return result;
  }
  if (request.num_waypoints > limits.max_waypoints) {
    result.status =
        Status::error(StatusCode::kRequestTooLarge, "num_waypoints " + std::to_string(request.num_waypoints) +
                                                        " is above the cap " + std::to_string(limits.max_waypoints));
    return result;
  }
  if (!std::isfinite(request.time_budget)) {
    result.status = Status::error(StatusCode::kNonFinite, "time_budget is NaN or infinite");
    return result;
  }
  if (request.time_budget < 0.0) {
    result.status = Status::error(StatusCode::kInvalidArgument, "time_budget must not be negative");
    return result;
  }
  Result<Scene> prepared = prepareScene(scene, true);
  if (!prepared.ok()) {
    result.status = prepared.status();
    return result;
  }
  SampleRequest effective = request;
  effective.time_budget = request.time_budget == 0.0 ? impl.settings.default_time_budget
                                                     : std::min(request.time_budget, limits.max_time_budget);
  return impl.sampler->sample(prepared.value(), effective);
}

CompleteResult Planner::complete(const Scene& scene, const Trajectory& path, int num_waypoints) const {
  const Impl& impl = *impl_;
  const PlannerLimits& limits = impl.settings.limits;
  CompleteResult result;
  auto fail = [&](Status status) {
    result.status = std::move(status);
    return result;
  };
  Result<Scene> prepared = prepareScene(scene, false);
  if (!prepared.ok()) return fail(prepared.status());
  if (path.waypoints.empty()) return fail(Status::error(StatusCode::kInvalidArgument, "path has no points"));
  if (static_cast<int>(path.waypoints.size()) > limits.max_waypoints) {
    return fail(Status::error(StatusCode::kRequestTooLarge, "path has " + std::to_string(path.waypoints.size()) +
                                                                " points, the cap is " +
                                                                std::to_string(limits.max_waypoints)));
  }
  if (num_waypoints == 1 || num_waypoints < 0) {
    return fail(Status::error(StatusCode::kInvalidArgument,
                              "num_waypoints " + std::to_string(num_waypoints) + " must be 0 or at least 2"));
  }
  if (num_waypoints > limits.max_waypoints) {
    return fail(Status::error(StatusCode::kRequestTooLarge, "num_waypoints " + std::to_string(num_waypoints) +
                                                                " is above the cap " +
                                                                std::to_string(limits.max_waypoints)));
  }
  Result<JointPath> joints = impl.chainPath(path, "path");
  if (!joints.ok()) return fail(joints.status());
  JointPath q = num_waypoints > 0 ? resamplePath(joints.value(), num_waypoints) : joints.value();

  result.trajectory = makeTrajectory(impl.model, prepared.value(), q, impl.settings.sampler.velocity_scaling);
  result.trajectory.generator = "completed";
  result.trajectory.id = "completed_" + fingerprint(q);
  CollisionWorld world(impl.model, impl.disabled, prepared.value(), impl.settings.collision);
  const PathCheck check = checkTrajectory(world, result.trajectory, impl.settings.sampler.resolution);
  result.first_invalid_waypoint = check.first_invalid;
  if (check.code == StatusCode::kInCollision) result.colliding_pair = {check.contact.body_a, check.contact.body_b};
  result.status = check.ok() ? Status::success() : Status::error(check.code, check.message);
  return result;
}

CorrectResult Planner::correct(const Scene& scene, const Trajectory& trajectory, int index,
                               const WaypointTarget& target) const {
  const Impl& impl = *impl_;
  const RobotModel& model = impl.model;
  const double resolution = impl.settings.sampler.resolution;
  CorrectResult result;
  auto fail = [&](Status status) {
    result.status = std::move(status);
    return result;
  };
  Result<Scene> prepared = prepareScene(scene, false);
  if (!prepared.ok()) return fail(prepared.status());
  const int n = static_cast<int>(trajectory.waypoints.size());
  if (n > impl.settings.limits.max_waypoints) {
    return fail(Status::error(StatusCode::kRequestTooLarge, "trajectory has " + std::to_string(n) +
                                                                " waypoints, the cap is " +
                                                                std::to_string(impl.settings.limits.max_waypoints)));
  }
  if (n < 3) {
    return fail(Status::error(StatusCode::kInvalidArgument,
                              "trajectory has " + std::to_string(n) + " waypoints; correcting one needs at least 3"));
  }
  if (!trajectory.scene_id.empty() && trajectory.scene_id != scene.id) {
    return fail(Status::error(StatusCode::kSceneMismatch, "trajectory '" + trajectory.id + "' is for scene '" +
                                                              trajectory.scene_id + "', not '" + scene.id + "'"));
  }
  Result<JointPath> joints = impl.chainPath(trajectory, "trajectory");
  if (!joints.ok()) return fail(joints.status());
  if (index <= 0 || index >= n - 1) {
    return fail(Status::error(StatusCode::kIndexOutOfRange, "waypoint_index " + std::to_string(index) +
                                                                " is outside 1.." + std::to_string(n - 2) +
                                                                " (the first and last waypoints are fixed)"));
  }
  const JointPath& path = joints.value();
  CollisionWorld world(model, impl.disabled, prepared.value(), impl.settings.collision);
  std::mt19937 rng(static_cast<std::uint32_t>(index) * 2654435761u + 17u);

  Eigen::VectorXd q_new;
  if (target.mode == WaypointTarget::Mode::kJointPositions) {
    if (target.joint_positions.size() != model.dof()) {
      return fail(Status::error(StatusCode::kWrongJointCount,
                                "joint_positions has " + std::to_string(target.joint_positions.size()) +
                                    " values, the chain has " + std::to_string(model.dof())));
    }
    if (!target.joint_positions.allFinite()) {
      return fail(Status::error(StatusCode::kNonFinite, "joint_positions contains NaN or infinity"));
    }
    if (!model.withinLimits(target.joint_positions, 1e-6)) {
      return fail(Status::error(StatusCode::kLimitsViolated, "joint_positions are outside the joint limits"));
    }
    q_new = target.joint_positions;
  } else {
    if (!isFinite(target.tool_pose)) return fail(Status::error(StatusCode::kNonFinite, "tool_pose contains NaN"));
    // IK seeded with the old waypoint; when that fails or collides, seeds scattered ever wider around it, keeping
    // the collision-free solution closest to the old waypoint (a dragged marker should not flip the elbow).
    IkSettings ik = impl.settings.sampler.goal_ik;
    ik.max_attempts = 1;
    constexpr int kSeeds = 24;
    bool reached = false;
    Contact contact;
    double best = std::numeric_limits<double>::infinity();
    for (int attempt = 0; attempt <= kSeeds; ++attempt) {
      Eigen::VectorXd seed = path[index];
      if (attempt > 0) {
        std::normal_distribution<double> spread(0.0, 1.5 * attempt / kSeeds);
        for (int i = 0; i < seed.size(); ++i) seed[i] += spread(rng);
        seed = model.clampToLimits(seed);
      }
      const Result<Eigen::VectorXd> solution = model.inverseKinematics(target.tool_pose, seed, rng, ik);
      if (!solution.ok()) continue;
      reached = true;
      const double distance = (solution.value() - path[index]).norm();
      if (distance < best && !world.inCollision(solution.value(), &contact)) {
        best = distance;
        q_new = solution.value();
      }
      if (attempt == 0 && q_new.size() > 0) break;
    }
    if (!reached) {
      return fail(Status::error(
          StatusCode::kTargetUnreachable,
          "no IK solution within the joint limits for tool_pose " + vectorText(target.tool_pose.translation())));
    }
    if (q_new.size() == 0) {
      return fail(Status::error(StatusCode::kInCollision,
                                "every IK solution for tool_pose " + vectorText(target.tool_pose.translation()) +
                                    " collides (e.g. " + contact.body_a + " with " + contact.body_b + ")"));
    }
  }
  Contact contact;
  if (world.inCollision(q_new, &contact)) {
    return fail(Status::error(StatusCode::kInCollision, "the new configuration of waypoint " + std::to_string(index) +
                                                            " collides: " + contact.body_a + " with " +
                                                            contact.body_b));
  }

  const int base_radius = std::max(2, n / 6);
  std::vector<int> radii = {base_radius, std::max(2, n / 3), n, 1};
  PathCheck last_check;
  std::optional<JointPath> corrected;
  for (int radius : radii) {
    JointPath candidate = impl.blend(path, index, q_new, radius);
    last_check = checkPath(world, candidate, resolution);
    if (last_check.ok()) {
      corrected = std::move(candidate);
      break;
    }
  }
  if (!corrected) {
    // Replan the parts between the nearest kept waypoints and the new one, each resampled to its old waypoint
    // count (the shortcut paths have few vertices, so resampling keeps their geometry); wider windows give a
    // detour more waypoints.
    JointSpacePlanner planner(&world, resolution);
    JointPlanSettings plan_settings;
    plan_settings.max_checks = impl.settings.sampler.max_checks_per_plan;
    for (int radius : {std::max(3, n / 4), std::max(3, n / 2), n}) {
      const int a = std::max(0, index - radius);
      const int b = std::min(n - 1, index + radius);
      std::optional<JointPath> first = planner.plan(path[a], {q_new}, plan_settings, rng());
      std::optional<JointPath> second = first ? planner.plan(q_new, {path[b]}, plan_settings, rng()) : std::nullopt;
      if (!first || !second) continue;
      planner.shortcut(&*first, 30, rng);
      planner.shortcut(&*second, 30, rng);
      const JointPath left = resamplePath(*first, index - a + 1);
      const JointPath right = resamplePath(*second, b - index + 1);
      JointPath candidate(path.begin(), path.begin() + a);
      candidate.insert(candidate.end(), left.begin(), left.end());
      candidate.insert(candidate.end(), right.begin() + 1, right.end());
      candidate.insert(candidate.end(), path.begin() + b + 1, path.end());
      candidate[index] = q_new;
      last_check = checkPath(world, candidate, resolution);
      if (last_check.ok()) {
        corrected = std::move(candidate);
        break;
      }
    }
  }
  if (!corrected) {
    return fail(Status::error(last_check.code == StatusCode::kOk ? StatusCode::kInCollision : last_check.code,
                              "no valid correction of waypoint " + std::to_string(index) + ": " + last_check.message));
  }
  result.trajectory = makeTrajectory(model, prepared.value(), *corrected, impl.settings.sampler.velocity_scaling);
  result.trajectory.generator = trajectory.generator.empty() ? "corrected" : trajectory.generator;
  result.trajectory.id = (trajectory.id.empty() ? "trajectory" : trajectory.id) + "_c" + std::to_string(index);
  result.waypoint_positions = q_new;
  result.status = Status::success();
  return result;
}

}  // namespace coactive
