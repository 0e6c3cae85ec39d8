// Planner::correct: waypoint targets, the minimum-jerk deformation and its fallbacks (planner.h, deformation.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <set>

#include "coactive_planner/deformation.h"
#include "coactive_planner/joint_space_planner.h"
#include "coactive_planner/planner.h"
#include "planner_impl.h"

namespace coactive {
namespace {

using Clock = std::chrono::steady_clock;

std::string indexList(const std::vector<DeformationTarget>& targets, const char* separator) {
  std::string text;
  for (const DeformationTarget& t : targets) text += (text.empty() ? "" : separator) + std::to_string(t.index);
  return text;
}

/// Collects candidate paths for one correction and keeps the first that is valid and within the smoothness bound.
class CandidateFilter {
 public:
  CandidateFilter(CollisionWorld* world, double resolution, double bound, Clock::time_point deadline)
      : world_(world), resolution_(resolution), bound_(bound), deadline_(deadline) {}

  /// True when `path` is taken (then accepted() holds it). Fallbacks are refused once the deadline has passed; the
  /// first candidate (the requested deformation, cheap to check) is always judged.
  bool offer(JointPath path, CorrectionMethod method, std::string note) {
    if (accepted_ || (method != CorrectionMethod::kDeformed && expired())) return false;
    const PathCheck check = checkPath(*world_, path, resolution_);
    if (!check.ok()) {
      problem_ = Status::error(check.code, check.message);
      return false;
    }
    const double jerk = jerkNorm(path);
    if (jerk > bound_) {
      problem_ =
          Status::error(StatusCode::kInCollision, "the only valid paths found have jerk norm " + std::to_string(jerk) +
                                                      ", above the bound " + std::to_string(bound_));
      return false;
    }
    accepted_ = Accepted{std::move(path), method, std::move(note), jerk};
    return true;
  }

  bool expired() const { return Clock::now() > deadline_; }
  bool done() const { return accepted_.has_value() || expired(); }
  Clock::time_point deadline() const { return deadline_; }

  struct Accepted {
    JointPath path;
    CorrectionMethod method = CorrectionMethod::kDeformed;
    std::string note;
    double jerk = 0.0;
  };
  const std::optional<Accepted>& accepted() const { return accepted_; }
  /// Why the last rejected candidate was rejected.
  const Status& problem() const { return problem_; }

 private:
  CollisionWorld* world_;
  double resolution_;
  double bound_;
  Clock::time_point deadline_;
  std::optional<Accepted> accepted_;
  Status problem_ = Status::error(StatusCode::kInCollision, "no candidate");
};

/// Lowers the jerk of `path` by gradient steps on ||K path||^2 that move only the free waypoints, keeping every
/// step whose path stays valid, until the jerk norm is at most `target` (or the steps stop helping, or time runs
/// out). The step 1/64 is below 2 / lambda_max(K^T K), so each full step lowers the jerk.
void smoothByJerkDescent(CollisionWorld& world, double resolution, const std::vector<bool>& fixed, double target,
                         Clock::time_point deadline, JointPath* path) {
  constexpr double kStencil[4] = {-1.0, 3.0, -3.0, 1.0};
  const std::size_t n = path->size();
  for (int iteration = 0; iteration < 200 && jerkNorm(*path) > target && Clock::now() < deadline; ++iteration) {
    JointPath gradient(n, Eigen::VectorXd::Zero(path->front().size()));
    for (std::size_t i = 0; i + 3 < n; ++i) {
      const Eigen::VectorXd residual = (*path)[i + 3] - 3.0 * (*path)[i + 2] + 3.0 * (*path)[i + 1] - (*path)[i];
      for (int k = 0; k < 4; ++k) gradient[i + k] += kStencil[k] * residual;
    }
    bool improved = false;
    for (double step = 1.0 / 64.0; step > 1.0 / 1024.0 && !improved; step *= 0.5) {
      JointPath next = *path;
      for (std::size_t i = 0; i < n; ++i) {
        if (!fixed[i]) next[i] -= step * gradient[i];
      }
      if (checkPath(world, next, resolution).ok()) {
        *path = std::move(next);
        improved = true;
      }
    }
    if (!improved) return;
  }
}

/// RRTConnect segments from waypoint `first` through the targets to waypoint `last`, each resampled to its old
/// waypoint count, then smoothed by jerk descent with the knots fixed. nullopt when a segment cannot be planned.
std::optional<JointPath> replanThroughTargets(CollisionWorld& world, const PlannerSettings& settings,
                                              const JointPath& path, const std::vector<DeformationTarget>& targets,
                                              std::size_t first, std::size_t last, double smooth_target,
                                              Clock::time_point deadline, std::mt19937& rng) {
  const double resolution = settings.sampler.resolution;
  JointSpacePlanner planner(&world, resolution);
  JointPlanSettings plan_settings;
  plan_settings.max_checks = settings.sampler.max_checks_per_plan;
  plan_settings.deadline = deadline;
  std::vector<std::pair<std::size_t, Eigen::VectorXd>> knots = {{first, path[first]}};
  for (const DeformationTarget& t : targets) knots.emplace_back(t.index, t.positions);
  knots.emplace_back(last, path[last]);
  JointPath result(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(first));
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    std::optional<JointPath> segment = planner.plan(knots[k].second, {knots[k + 1].second}, plan_settings, rng());
    if (!segment) return std::nullopt;
    planner.shortcut(&*segment, 30, rng);
    const JointPath resampled = resamplePath(*segment, static_cast<int>(knots[k + 1].first - knots[k].first + 1));
    result.insert(result.end(), resampled.begin() + (k == 0 ? 0 : 1), resampled.end());
  }
  result.insert(result.end(), path.begin() + static_cast<std::ptrdiff_t>(last) + 1, path.end());
  std::vector<bool> fixed(path.size(), false);
  for (std::size_t i = 0; i <= first; ++i) fixed[i] = true;
  for (std::size_t i = last; i < path.size(); ++i) fixed[i] = true;
  for (const DeformationTarget& t : targets) fixed[t.index] = true;
  smoothByJerkDescent(world, resolution, fixed, smooth_target, deadline, &result);
  return result;
}

/// The bounded deformation of `path` through `targets` on [first, last] (boundedMinimumJerkDeformation), or nullopt
/// when the span is too small for them.
std::optional<JointPath> deformed(const RobotModel& model, const JointPath& path,
                                  const std::vector<DeformationTarget>& targets, std::size_t first, std::size_t last) {
  Result<JointPath> h =
      boundedMinimumJerkDeformation(path, targets, first, last, model.lowerLimits(), model.upperLimits());
  if (!h.ok()) return std::nullopt;
  return addDeformation(path, h.value());
}

/// The spans tried after the requested one: around the targets, each about half as wide as the one before.
std::vector<std::pair<std::size_t, std::size_t>> narrowerSpans(std::size_t first, std::size_t last, std::size_t lo,
                                                               std::size_t hi) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  for (std::size_t margin = (last - first) / 2; margin >= 1; margin /= 2) {
    const std::pair<std::size_t, std::size_t> span(lo > first + margin ? lo - margin : first,
                                                   std::min(last, hi + margin));
    if (span != std::make_pair(first, last) && (spans.empty() || spans.back() != span)) spans.push_back(span);
    if (margin == 1) break;
  }
  return spans;
}

}  // namespace

Result<Eigen::VectorXd> Planner::Impl::targetConfiguration(CollisionWorld& world, const JointPath& path,
                                                           const WaypointTarget& target) const {
  const std::string where = "target of waypoint " + std::to_string(target.waypoint);
  Contact contact;
  if (target.mode == WaypointTarget::Mode::kJointPositions) {
    const Eigen::VectorXd& q = target.joint_positions;
    if (q.size() != model.dof()) {
      return Status::error(StatusCode::kWrongJointCount, where + ": joint_positions has " + std::to_string(q.size()) +
                                                             " values, the chain has " + std::to_string(model.dof()));
    }
    if (!q.allFinite()) return Status::error(StatusCode::kNonFinite, where + ": joint_positions contains NaN");
    if (!model.withinLimits(q, 1e-6)) {
      return Status::error(StatusCode::kLimitsViolated, where + ": joint_positions are outside the joint limits");
    }
    if (world.inCollision(q, &contact)) {
      return Status::error(StatusCode::kInCollision, "the new configuration of waypoint " +
                                                         std::to_string(target.waypoint) +
                                                         " collides: " + contact.body_a + " with " + contact.body_b);
    }
    return q;
  }
  if (!isFinite(target.tool_pose)) return Status::error(StatusCode::kNonFinite, where + ": tool_pose contains NaN");
  // IK seeded with the old waypoint; when that fails or collides, seeds scattered ever wider around it, keeping the
  // collision-free solution closest to the old waypoint (a dragged marker should not flip the elbow).
  const Eigen::VectorXd& old = path[target.waypoint];
  std::mt19937 rng(static_cast<std::uint32_t>(target.waypoint) * 2654435761u + 17u);
  IkSettings ik = settings.sampler.goal_ik;
  ik.max_attempts = 1;
  constexpr int kSeeds = 24;
  bool reached = false;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd chosen;
  for (int attempt = 0; attempt <= kSeeds; ++attempt) {
    Eigen::VectorXd seed = old;
    if (attempt > 0) {
      std::normal_distribution<double> spread(0.0, 1.5 * attempt / kSeeds);
      for (int i = 0; i < seed.size(); ++i) seed[i] += spread(rng);
      seed = model.clampToLimits(seed);
    }
    const Result<Eigen::VectorXd> solution = model.inverseKinematics(target.tool_pose, seed, rng, ik);
    if (!solution.ok()) continue;
    reached = true;
    const double distance = (solution.value() - old).norm();
    if (distance < best && !world.inCollision(solution.value(), &contact)) {
      best = distance;
      chosen = solution.value();
    }
    if (attempt == 0 && chosen.size() > 0) break;
  }
  if (!reached) {
    return Status::error(StatusCode::kTargetUnreachable, "no IK solution within the joint limits for tool_pose " +
                                                             vectorText(target.tool_pose.translation()) + " (" + where +
                                                             ")");
  }
  if (chosen.size() == 0) {
    return Status::error(StatusCode::kInCollision, "every IK solution for tool_pose " +
                                                       vectorText(target.tool_pose.translation()) + " collides (e.g. " +
                                                       contact.body_a + " with " + contact.body_b + ")");
  }
  return chosen;
}

Result<Eigen::VectorXd> Planner::Impl::partialTargetConfiguration(CollisionWorld& world, const JointPath& path,
                                                                  const WaypointTarget& target, const Status& refusal,
                                                                  int* tenths) const {
  const Eigen::VectorXd& old = path[target.waypoint];
  const Eigen::Isometry3d old_tool = model.toolPose(old);
  const Eigen::Quaternion<double> from(old_tool.rotation());
  const Eigen::Quaternion<double> to(target.tool_pose.rotation());
  const auto partialAt = [&](int k) {
    const double f = k / 10.0;
    WaypointTarget partial = target;
    if (target.mode == WaypointTarget::Mode::kJointPositions) {
      partial.joint_positions = old + f * (target.joint_positions - old);
    } else {
      partial.tool_pose = Eigen::Isometry3d::Identity();
      partial.tool_pose.linear() = from.slerp(f, to).toRotationMatrix();
      partial.tool_pose.translation() =
          old_tool.translation() + f * (target.tool_pose.translation() - old_tool.translation());
    }
    return targetConfiguration(world, path, partial);
  };
  // Bisection on the tenths: `valid` tenths are known to work (0: the shown waypoint), `refused` ones not.
  int valid = 0;
  int refused = 10;  // the whole way was refused
  Result<Eigen::VectorXd> best = refusal;
  while (refused - valid > 1) {
    const int k = (valid + refused) / 2;
    Result<Eigen::VectorXd> q = partialAt(k);
    if (q.ok()) {
      valid = k;
      best = std::move(q);
    } else {
      refused = k;
    }
  }
  if (valid == 0) return refusal;
  *tenths = valid;
  return best;
}

CorrectResult Planner::correct(const Scene& scene, const Trajectory& trajectory, int index,
                               const WaypointTarget& target) const {
  CorrectionRequest request;
  request.targets = {target};
  request.targets.front().waypoint =
      index < 0 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(index);
  return correct(scene, trajectory, request);
}

namespace {

/// The request's span with 0..0 read as the whole trajectory, and its targets checked against it.
struct CheckedRequest {
  std::size_t first = 0;
  std::size_t last = 0;
  double budget = 0.0;
};

Result<CheckedRequest> checkRequest(const CorrectionRequest& request, std::size_t n, const PlannerSettings& settings) {
  if (!std::isfinite(request.time_budget) || request.time_budget < 0.0) {
    return Status::error(StatusCode::kInvalidArgument, "time_budget must be finite and not negative");
  }
  CheckedRequest checked;
  checked.budget = request.time_budget > 0.0 ? std::min(request.time_budget, settings.limits.max_time_budget)
                                             : settings.correct_time_budget;
  checked.first = request.span_begin;
  checked.last = request.span_begin == 0 && request.span_end == 0 ? n - 1 : request.span_end;
  if (checked.last >= n || checked.first + 2 > checked.last) {
    return Status::error(StatusCode::kIndexOutOfRange, "span " + std::to_string(checked.first) + ".." +
                                                           std::to_string(checked.last) + " does not fit the " +
                                                           std::to_string(n) + " waypoints");
  }
  if (request.targets.empty()) return Status::error(StatusCode::kInvalidArgument, "no waypoint to correct");
  std::set<std::size_t> indices;
  for (const WaypointTarget& target : request.targets) {
    if (target.waypoint <= checked.first || target.waypoint >= checked.last) {
      const std::string shown =
          target.waypoint == std::numeric_limits<std::size_t>::max() ? "-1" : std::to_string(target.waypoint);
      return Status::error(StatusCode::kIndexOutOfRange,
                           "waypoint_index " + shown + " is outside " + std::to_string(checked.first + 1) + ".." +
                               std::to_string(checked.last - 1) + " (the first and last waypoints are fixed)");
    }
    if (!indices.insert(target.waypoint).second) {
      return Status::error(StatusCode::kInvalidArgument,
                           "waypoint " + std::to_string(target.waypoint) + " has two targets");
    }
  }
  return checked;
}

/// The deformation over the span with the waypoints where it is not valid held at the shown path (targets with
/// no displacement), added one invalid segment at a time: the deformation gives way around an obstacle instead of
/// shrinking everywhere. nullopt when a segment that cannot be held (a target's own) stays invalid.
std::optional<std::pair<JointPath, std::string>> deformedWithHolds(CollisionWorld& world, double resolution,
                                                                   const RobotModel& model, const JointPath& path,
                                                                   std::vector<DeformationTarget> targets,
                                                                   std::size_t first, std::size_t last,
                                                                   Clock::time_point deadline) {
  std::set<std::size_t> fixed;
  for (const DeformationTarget& t : targets) fixed.insert(t.index);
  std::string held;
  for (std::size_t round = 0; round < path.size() && Clock::now() < deadline; ++round) {
    std::sort(targets.begin(), targets.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
    const std::optional<JointPath> candidate = deformed(model, path, targets, first, last);
    if (!candidate) return std::nullopt;
    const PathCheck check = checkPath(world, *candidate, resolution);
    if (check.ok()) return std::make_pair(*candidate, held);
    bool added = false;
    for (int offset : {0, 1}) {
      const std::size_t k = static_cast<std::size_t>(std::max(check.first_invalid, 0)) + offset;
      if (k <= first || k >= last || fixed.count(k)) continue;
      targets.push_back({k, path[k]});
      fixed.insert(k);
      held += (held.empty() ? "" : ", ") + std::to_string(k);
      added = true;
    }
    if (!added) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

CorrectResult Planner::correct(const Scene& scene, const Trajectory& trajectory,
                               const CorrectionRequest& request) const {
  const Impl& impl = *impl_;
  CorrectResult result;
  auto fail = [&](Status status) {
    result.status = std::move(status);
    return result;
  };
  Result<Scene> prepared = prepareScene(scene, false);
  if (!prepared.ok()) return fail(prepared.status());
  Result<JointPath> joints = impl.correctionInput(scene, trajectory);
  if (!joints.ok()) return fail(joints.status());
  const JointPath& path = joints.value();
  Result<CheckedRequest> checked = checkRequest(request, path.size(), impl.settings);
  if (!checked.ok()) return fail(checked.status());

  CollisionWorld world(impl.model, impl.disabled, prepared.value(), impl.settings.collision);
  const Status given = impl.checkGiven(world, path, "trajectory '" + trajectory.id + "'");
  if (!given.ok()) return fail(given);
  // Targets stopped at contact: request index, the tenths of the way taken (0: held at the shown waypoint), why the
  // whole way was refused.
  struct Stop {
    std::size_t target = 0;
    int tenths = 0;
    Status refusal;
  };
  std::vector<Stop> stops;
  std::vector<DeformationTarget> targets;
  for (std::size_t i = 0; i < request.targets.size(); ++i) {
    const WaypointTarget& target = request.targets[i];
    Result<Eigen::VectorXd> q = impl.targetConfiguration(world, path, target);
    const StatusCode code = q.status().code;
    if (!q.ok() && request.stop_at_contact &&
        (code == StatusCode::kInCollision || code == StatusCode::kTargetUnreachable ||
         code == StatusCode::kLimitsViolated)) {
      // The largest tenth of the way that is valid; held at the shown waypoint when none is.
      Stop stop{i, 0, q.status()};
      q = impl.partialTargetConfiguration(world, path, target, stop.refusal, &stop.tenths);
      if (!q.ok()) q = path[target.waypoint];
      stops.push_back(stop);
    }
    if (!q.ok()) return fail(q.status());
    targets.push_back({target.waypoint, q.value()});
  }
  const bool all_held = stops.size() == targets.size() &&
                        std::all_of(stops.begin(), stops.end(), [](const Stop& stop) { return stop.tenths == 0; });
  if (all_held) return fail(stops.front().refusal);
  // The push as asked (the whole budget; half of it with stop_at_contact), then, with stop_at_contact, when no valid
  // correction reaches the targets, the whole push less far: every target's joint move scaled to the largest tenth
  // (by bisection, each try an eighth of the budget) whose deformation, or a narrower one, is valid; no replanned
  // detours in these tries. A hand pushing a stretch onto the counter stops where it meets it.
  const double first_share = request.stop_at_contact ? checked->budget / 2.0 : checked->budget;
  Result<CorrectionResult> found =
      impl.searchCorrection(world, path, targets, checked->first, checked->last, first_share);
  std::string scaled;  // "; then the whole push 5/10 as far (beyond: ...)"
  if (!found.ok() && request.stop_at_contact) {
    const std::vector<DeformationTarget> whole = targets;
    const auto scaleTo = [&](int tenths) {
      for (std::size_t i = 0; i < targets.size(); ++i) {
        const Eigen::VectorXd& old = path[whole[i].index];
        targets[i].positions = old + (tenths / 10.0) * (whole[i].positions - old);
      }
    };
    Result<CorrectionResult> best = found.status();
    int valid = 0, refused = 10;
    while (refused - valid > 1) {
      const int k = (valid + refused) / 2;
      scaleTo(k);
      Result<CorrectionResult> tried =
          impl.searchCorrection(world, path, targets, checked->first, checked->last, checked->budget / 8.0, false);
      if (tried.ok()) {
        valid = k;
        best = std::move(tried);
      } else {
        refused = k;
      }
    }
    if (valid > 0) {
      scaleTo(valid);
      scaled = "the whole push " + std::to_string(valid) + "/10 as far (beyond: " + found.status().message + ")";
      found = std::move(best);
    }
  }
  if (!found.ok()) return fail(found.status());
  std::string stopped;  // "waypoint 9 moved 7/10 of the way to its target (beyond: ...)"
  for (const Stop& stop : stops) {
    const std::string waypoint = "waypoint " + std::to_string(request.targets[stop.target].waypoint);
    const std::string how = stop.tenths == 0 ? " held at contact"
                                             : " moved " + std::to_string(stop.tenths) + "/10 of the way to its target";
    stopped += (stopped.empty() ? "" : "; ") + waypoint + how + " (beyond: " + stop.refusal.message + ")";
  }
  if (!scaled.empty()) stopped += (stopped.empty() ? "" : "; then ") + scaled;
  CorrectionResult& correction = result.correction;
  correction = std::move(found).value();
  const JointPath corrected = jointPath(correction.trajectory);
  correction.trajectory =
      makeTrajectory(impl.model, prepared.value(), corrected, impl.settings.sampler.velocity_scaling);
  correction.trajectory.generator = trajectory.generator.empty() ? "corrected" : trajectory.generator;
  std::vector<DeformationTarget> sorted = targets;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  correction.trajectory.id = (trajectory.id.empty() ? "trajectory" : trajectory.id) + "_c" + indexList(sorted, "+");
  for (const DeformationTarget& target : targets) correction.positions.push_back(target.positions);
  if (!stopped.empty()) correction.message = "stopped at contact: " + stopped + "; " + correction.message;
  result.status = Status::success(correction.message);
  return result;
}

Result<JointPath> Planner::Impl::correctionInput(const Scene& scene, const Trajectory& trajectory) const {
  const std::size_t n = trajectory.waypoints.size();
  if (n > static_cast<std::size_t>(settings.limits.max_waypoints)) {
    return Status::error(StatusCode::kRequestTooLarge, "trajectory has " + std::to_string(n) +
                                                           " waypoints, the cap is " +
                                                           std::to_string(settings.limits.max_waypoints));
  }
  if (n < 3) {
    return Status::error(StatusCode::kInvalidArgument,
                         "trajectory has " + std::to_string(n) + " waypoints; correcting one needs at least 3");
  }
  const Status id_length = checkIdLength("trajectory id", trajectory.id);
  if (!id_length.ok()) return id_length;
  if (!trajectory.scene_id.empty() && trajectory.scene_id != scene.id) {
    return Status::error(StatusCode::kSceneMismatch, "trajectory '" + trajectory.id + "' is for scene '" +
                                                         trajectory.scene_id + "', not '" + scene.id + "'");
  }
  return chainPath(trajectory, "trajectory");
}

Result<CorrectionResult> Planner::Impl::searchCorrection(CollisionWorld& world, const JointPath& path,
                                                         std::vector<DeformationTarget> targets, std::size_t first,
                                                         std::size_t last, double budget, bool replan) const {
  std::sort(targets.begin(), targets.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget));
  Result<JointPath> h =
      boundedMinimumJerkDeformation(path, targets, first, last, model.lowerLimits(), model.upperLimits());
  if (!h.ok()) return h.status();
  // The bound on every candidate: the shown path's jerk norm plus what the targets and the joint limits require (the
  // deformation's own); the triangle inequality makes the deformed path meet it.
  const double shown = jerkNorm(path);
  const double needed = jerkNorm(h.value());
  const double resolution = settings.sampler.resolution;
  CandidateFilter filter(&world, resolution, (shown + needed) * (1.0 + 1e-9) + 1e-12, deadline);
  const std::string span = std::to_string(first) + ".." + std::to_string(last);
  const std::string through = " through waypoint(s) " + indexList(targets, ", ");
  filter.offer(addDeformation(path, h.value()), CorrectionMethod::kDeformed, "deformed waypoints " + span + through);
  const std::string why = filter.accepted() ? "" : " (" + filter.problem().message + ")";
  if (!filter.done()) {
    const auto holding = deformedWithHolds(world, resolution, model, path, targets, first, last, deadline);
    if (holding) {
      filter.offer(holding->first, CorrectionMethod::kNarrowed,
                   "fell back: the deformation over " + span + " was not valid" + why + "; deformed it" + through +
                       " holding waypoint(s) " + holding->second + " at the shown path");
    }
  }
  for (const auto& [a, b] : narrowerSpans(first, last, targets.front().index, targets.back().index)) {
    if (filter.done()) break;
    const std::optional<JointPath> narrow = deformed(model, path, targets, a, b);
    if (narrow) {
      filter.offer(*narrow, CorrectionMethod::kNarrowed,
                   "fell back: the deformation over " + span + " was not valid" + why + "; deformed " +
                       std::to_string(a) + ".." + std::to_string(b) + " instead");
    }
  }
  std::mt19937 rng(static_cast<std::uint32_t>(targets.front().index) * 2654435761u + 17u);
  const std::size_t n = path.size();
  for (std::size_t margin : {n / 4, n / 2, n}) {
    if (filter.done() || !replan) break;
    const std::size_t a = targets.front().index > first + margin ? targets.front().index - margin : first;
    const std::size_t b = std::min(last, targets.back().index + std::max<std::size_t>(margin, 1));
    std::optional<JointPath> replanned =
        replanThroughTargets(world, settings, path, targets, a, b, shown + needed, deadline, rng);
    if (replanned) {
      filter.offer(*replanned, CorrectionMethod::kReplanned,
                   "fell back: every deformation was not valid" + why + "; replanned waypoints " + std::to_string(a) +
                       ".." + std::to_string(b) + through + " and smoothed them");
    }
  }
  if (!filter.accepted()) {
    // Both reasons: why the requested deformation failed, and why the last fallback did.
    const std::string what = "no valid correction of waypoint(s) " + indexList(targets, ", ") +
                             ": the deformation over " + span + " was not valid" + why;
    if (filter.expired()) {
      return Status::error(StatusCode::kDeadlineExceeded, what + "; no fallback found one within " +
                                                              std::to_string(budget) +
                                                              " s, last problem: " + filter.problem().message);
    }
    return Status::error(filter.problem().code == StatusCode::kOk ? StatusCode::kInCollision : filter.problem().code,
                         what + "; fallbacks: " + filter.problem().message);
  }
  const CandidateFilter::Accepted& accepted = *filter.accepted();
  CorrectionResult correction;
  correction.trajectory = untimedTrajectory(model.jointNames(), accepted.path);
  correction.method = accepted.method;
  correction.message = accepted.note;
  correction.smoothness_shown = shown;
  correction.smoothness_corrected = accepted.jerk;
  correction.smoothness_required = needed;
  return correction;
}

}  // namespace coactive
