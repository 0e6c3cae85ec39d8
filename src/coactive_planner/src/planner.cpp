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
#include "planner_impl.h"

namespace coactive {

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

namespace {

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

Result<std::vector<int>> Planner::Impl::chainOrder(const std::vector<std::string>& names,
                                                   const std::string& where) const {
  const std::vector<std::string>& chain = model.jointNames();
  std::map<std::string, int> position;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(chain.begin(), chain.end(), names[i]) == chain.end()) {
      return Status::error(StatusCode::kUnknownJoint, where + "[" + std::to_string(i) + "] '" + names[i] +
                                                          "' is not a joint of the chain " + model.baseLink() + " -> " +
                                                          model.tipLink() + " (" + joinNames(chain) + ")");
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

Eigen::VectorXd Planner::Impl::reorder(const Eigen::VectorXd& q, const std::vector<int>& order) {
  Eigen::VectorXd result(static_cast<Eigen::Index>(order.size()));
  for (std::size_t i = 0; i < order.size(); ++i) result[i] = q[order[i]];
  return result;
}

Status Planner::Impl::startProblem(const Scene& scene) const {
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

Result<JointPath> Planner::Impl::chainPath(const Trajectory& trajectory, const std::string& where) const {
  Result<std::vector<int>> order = chainOrder(trajectory.joint_names, where + ".joint_names");
  if (!order.ok()) return order.status();
  JointPath path;
  path.reserve(trajectory.waypoints.size());
  for (std::size_t i = 0; i < trajectory.waypoints.size(); ++i) {
    const Eigen::VectorXd& q = trajectory.waypoints[i].positions;
    const std::string point = where + " waypoint " + std::to_string(i);
    if (q.size() != static_cast<Eigen::Index>(trajectory.joint_names.size())) {
      return Status::error(StatusCode::kWrongJointCount, point + " has " + std::to_string(q.size()) +
                                                             " positions for " +
                                                             std::to_string(trajectory.joint_names.size()) + " joints");
    }
    if (!q.allFinite()) return Status::error(StatusCode::kNonFinite, point + " contains NaN or infinity");
    path.push_back(reorder(q, order.value()));
  }
  return path;
}

Status Planner::Impl::checkGiven(CollisionWorld& world, const JointPath& path, const std::string& what) const {
  const PathCheck check = checkPath(world, path, settings.sampler.resolution);
  if (check.ok()) return Status::success();
  return Status::error(StatusCode::kInvalidTrajectory, what + " is not valid in this scene: " + check.message);
}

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
  if (!(settings.correct_time_budget > 0.0) || !std::isfinite(settings.correct_time_budget)) {
    return Status::error(StatusCode::kInvalidArgument, "planner correct_time_budget must be positive");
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

}  // namespace coactive
