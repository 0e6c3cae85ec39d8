#include "coactive_sim/correction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "coactive_sim/expert_geometry.h"

namespace coactive {
namespace sim {
namespace {

Eigen::Isometry3d uprightPose(const Eigen::Isometry3d& object) {
  Eigen::Isometry3d out = object;
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(object.linear().col(2), Eigen::Vector3d::UnitZ());
  out.linear() = (turn * Eigen::Quaterniond(object.linear())).normalized().toRotationMatrix();
  return out;
}

Eigen::Isometry3d moved(const Eigen::Isometry3d& object, const Eigen::Vector3d& offset) {
  Eigen::Isometry3d out = object;
  out.translation() += offset;
  return out;
}

}  // namespace

Status CorrectionSettings::validate() const {
  auto error = [](const std::string& field, const std::string& why) {
    return Status::error(StatusCode::kInvalidArgument, "correction settings: " + field + " " + why);
  };
  if (!std::isfinite(judgement_noise) || judgement_noise < 0.0) return error("judgement_noise", "must be >= 0");
  if (!std::isfinite(max_translation) || max_translation <= 0.0) return error("max_translation", "must be > 0");
  if (random_targets < 0) return error("random_targets", "must be >= 0");
  if (!std::isfinite(min_improvement) || min_improvement < 0.0) return error("min_improvement", "must be >= 0");
  if (!std::isfinite(satisfied_score)) return error("satisfied_score", "must be finite");
  if (max_segment_targets < 0) return error("max_segment_targets", "must be >= 0");
  return Status::success();
}

CorrectionSimulator::CorrectionSimulator(SimulatedExpert expert, CorrectionSettings settings)
    : expert_(std::move(expert)), settings_(settings) {}

namespace {

/// The closest point of the straight start-goal line of the object's path, minus p.
Eigen::Vector3d lineOffset(const Trajectory& top, const Eigen::Vector3d& p) {
  const Eigen::Vector3d first = top.waypoints.front().object.translation();
  const Eigen::Vector3d d = top.waypoints.back().object.translation() - first;
  const double len2 = d.squaredNorm();
  const double u = len2 > 1e-12 ? std::clamp((p - first).dot(d) / len2, 0.0, 1.0) : 0.0;
  return first + u * d - p;
}

const SceneObject* nearestHuman(const Scene& scene, const Eigen::Vector3d& p, double* distance) {
  const SceneObject* nearest = nullptr;
  *distance = std::numeric_limits<double>::infinity();
  for (const SceneObject& o : scene.objects) {
    if (!(o.is_human || has(o.attributes, Attribute::kHuman)) || !isFinite(o.pose)) continue;
    const double d = (o.pose.translation() - p).head<2>().norm();
    if (d < *distance) {
      *distance = d;
      nearest = &o;
    }
  }
  return nearest;
}

Eigen::Vector3d capped(const Eigen::Vector3d& v, double cap) {
  const double n = v.norm();
  return n > cap && n > 0.0 ? Eigen::Vector3d(v * (cap / n)) : v;
}

/// Whether a held object with attributes `held` must not pass above or below a scene object with `a` (the
/// above_hazard pairs of expert.h).
bool hazardPair(const AttributeSet& held, const AttributeSet& a) {
  return (has(held, Attribute::kLiquid) && has(a, Attribute::kElectronic)) ||
         (has(held, Attribute::kHeavy) && has(a, Attribute::kFragile)) ||
         (has(held, Attribute::kElectronic) && has(a, Attribute::kLiquid)) ||
         (has(held, Attribute::kFragile) && has(a, Attribute::kHeavy));
}

/// The horizontal axis directions a hand pushes along: +x, -x, +y, -y.
constexpr int kDirections = 4;
Eigen::Vector3d direction(int d) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[d / 2] = d % 2 == 0 ? 1.0 : -1.0;
  return v;
}

/// How far the held object's footprint at `object` (grown by kAboveMargin) must move along direction `d` to leave
/// the footprint of `hazard` (1 cm beyond), or 0 when the footprints do not overlap.
double clearanceAlong(const Aabb& box, const Aabb& hazard, int d) {
  if (!footprintsOverlap(box, hazard, kAboveMargin)) return 0.0;
  const int axis = d / 2;
  return d % 2 == 0 ? hazard.max[axis] - box.min[axis] + kAboveMargin + 0.01
                    : box.max[axis] - hazard.min[axis] + kAboveMargin + 0.01;
}

/// The footprints of the scene objects the held object must not be above or below.
std::vector<Aabb> hazards(const Scene& scene) {
  std::vector<Aabb> out;
  for (const SceneObject& o : scene.objects) {
    if (isFinite(o.pose) && hazardPair(scene.held.attributes, o.attributes)) out.push_back(worldAabb(o.shape, o.pose));
  }
  return out;
}

/// How far the held object (`held` its shape) at `object` must move along direction `d` to clear every one of
/// `hazards` (hazards(scene)) it overlaps.
double offHazardAlong(const Shape& held, const std::vector<Aabb>& hazards, const Eigen::Isometry3d& object, int d) {
  const Aabb box = worldAabb(held, object);
  double length = 0.0;
  for (const Aabb& hazard : hazards) length = std::max(length, clearanceAlong(box, hazard, d));
  return length;
}

/// The shortest horizontal move that takes the held object's footprint at `object` off every hazard it overlaps
/// (per hazard its shortest axis move, the longest of those), or zero when there is none: the protocol before
/// CorrectionSettings::hazard_aside.
Eigen::Vector3d offHazard(const Scene& scene, const Eigen::Isometry3d& object) {
  const Aabb box = worldAabb(scene.held.shape, object);
  Eigen::Vector3d move = Eigen::Vector3d::Zero();
  for (const Aabb& hazard : hazards(scene)) {
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    double best_length = std::numeric_limits<double>::infinity();
    for (int d = 0; d < kDirections; ++d) {
      const double length = clearanceAlong(box, hazard, d);
      if (length > 0.0 && length < best_length) {
        best_length = length;
        best = direction(d) * length;
      }
    }
    if (best.norm() > move.norm()) move = best;
  }
  return move;
}

/// The side to push a stretch above a hazard to: of +-x and +-y, the one whose longest move off the hazard over
/// the stretch's waypoints is shortest (a hand pushes the stretch as far as its worst waypoint needs), ties by the
/// total move, then in direction order.
int asideDirection(const Shape& held, const std::vector<Aabb>& hazards, const Trajectory& top,
                   const std::vector<std::size_t>& stretch) {
  int best = 0;
  std::pair<double, double> best_need{std::numeric_limits<double>::infinity(), 0.0};
  for (int d = 0; d < kDirections; ++d) {
    std::pair<double, double> need{0.0, 0.0};
    for (std::size_t j : stretch) {
      const double length = offHazardAlong(held, hazards, top.waypoints[j].object, d);
      need = {std::max(need.first, length), need.second + length};
    }
    if (need < best_need) {
      best_need = need;
      best = d;
    }
  }
  return best;
}

/// Penalties a hand can fix by moving the object, in Penalty order (insert_approach with
/// CorrectionSettings::insert_approach).
bool fixable(Penalty penalty, const CorrectionSettings& settings) {
  return penalty == Penalty::kTilt || penalty == Penalty::kHumanClearance || penalty == Penalty::kAboveHazard ||
         penalty == Penalty::kLiftHeight || penalty == Penalty::kDetour ||
         (penalty == Penalty::kInsertApproach && settings.insert_approach);
}

/// insert_approach: the stretch with the waypoint before its first one prepended (the start of the first sideways
/// step into the slot), when that is an interior waypoint.
std::vector<std::size_t> withStepStart(std::vector<std::size_t> stretch) {
  if (!stretch.empty() && stretch.front() >= 2) stretch.insert(stretch.begin(), stretch.front() - 1);
  return stretch;
}

/// insert_approach: per waypoint of `stretch` (in order), the height above `goal` on the vertical line through it
/// that the person brings the object to: its distance from the goal, never above the one before it.
std::vector<double> lineHeights(const Trajectory& top, const std::vector<std::size_t>& stretch,
                                const Eigen::Vector3d& goal) {
  std::vector<double> heights;
  double ceiling = std::numeric_limits<double>::infinity();
  for (std::size_t j : stretch) {
    ceiling = std::min(ceiling, (top.waypoints[j].object.translation() - goal).norm());
    heights.push_back(ceiling);
  }
  return heights;
}

/// The object pose that fixes `penalty` at waypoint j (cost = that penalty's weighted per-waypoint cost there).
Eigen::Isometry3d fixedPose(const Scene& scene, const Trajectory& top, std::size_t j, Penalty penalty, double cost,
                            double weight, const UserProfile& profile, double cap) {
  const Eigen::Isometry3d& object = top.waypoints[j].object;
  switch (penalty) {
    case Penalty::kTilt:
      return uprightPose(object);
    case Penalty::kHumanClearance: {
      double distance = 0.0;
      const SceneObject* human = nearestHuman(scene, object.translation(), &distance);
      if (!human || distance < 1e-6) return object;
      Eigen::Vector3d away = object.translation() - human->pose.translation();
      away.z() = 0.0;
      const double missing = std::min(1.0, cost / weight) * profile.human_safe_distance + 0.03;
      return moved(object, capped(away.normalized() * missing, cap));
    }
    case Penalty::kAboveHazard:
      return moved(object, capped(offHazard(scene, object), cap));
    case Penalty::kLiftHeight: {
      const double excess = std::min(1.0, cost / weight) * kLiftSaturation + 0.01;
      return moved(object, Eigen::Vector3d(0.0, 0.0, -std::min(cap, excess)));
    }
    case Penalty::kDetour:
      return moved(object, capped(lineOffset(top, object.translation()), cap));
    default:
      return object;
  }
}

/// Held-object poses for waypoints, by index.
using ObjectTargets = std::vector<std::pair<std::size_t, Eigen::Isometry3d>>;

/// The segment style's fix of `penalty` on `top`: the waypoints of the stretch where it costs (every one, or up to
/// max_segment_targets evenly spread), each moved by what fixes it there. Above a hazard with hazard_aside the whole
/// stretch goes to one side, and `other_side` gets the same push to the opposite side; otherwise `other_side` stays
/// empty.
ObjectTargets segmentFixes(const SimulatedExpert& expert, const CorrectionSettings& settings, const Scene& scene,
                           const Trajectory& top, const PenaltyBreakdown& breakdown, int penalty,
                           ObjectTargets* other_side) {
  const double cap = 2.0 * settings.max_translation;
  const std::vector<double> cost = expert.waypointCosts(scene, top)[penalty];
  std::vector<std::size_t> stretch;
  for (std::size_t j = 1; j + 1 < top.size(); ++j) {
    if (!cost.empty() && cost[j] > 0.0) stretch.push_back(j);
  }
  const bool approach = penalty == static_cast<int>(Penalty::kInsertApproach);
  if (approach) stretch = withStepStart(std::move(stretch));
  const Eigen::Vector3d goal = top.waypoints.back().object.translation();
  const std::vector<double> heights = approach ? lineHeights(top, stretch, goal) : std::vector<double>{};
  const std::size_t k =
      settings.max_segment_targets == 0
          ? stretch.size()
          : std::min<std::size_t>(stretch.size(), static_cast<std::size_t>(settings.max_segment_targets));
  const bool aside = penalty == static_cast<int>(Penalty::kAboveHazard) && settings.hazard_aside;
  const std::vector<Aabb> around = aside ? hazards(scene) : std::vector<Aabb>{};
  const int side = aside ? asideDirection(scene.held.shape, around, top, stretch) : 0;
  ObjectTargets fixes;
  for (std::size_t t = 0; t < k; ++t) {
    const std::size_t at = (2 * t + 1) * stretch.size() / (2 * k);
    const std::size_t j = stretch[at];
    const Eigen::Isometry3d& object = top.waypoints[j].object;
    if (approach) {
      const Eigen::Vector3d on_line = goal + Eigen::Vector3d(0.0, 0.0, heights[at]);
      fixes.emplace_back(j, moved(object, capped(on_line - object.translation(), cap)));
      continue;
    }
    if (!aside) {
      fixes.emplace_back(j, fixedPose(scene, top, j, static_cast<Penalty>(penalty), cost[j], breakdown.weight[penalty],
                                      expert.profile(), cap));
      continue;
    }
    for (auto [d, into] : {std::pair{side, &fixes}, std::pair{side ^ 1, other_side}}) {
      into->emplace_back(
          j, moved(object, capped(direction(d) * offHazardAlong(scene.held.shape, around, object, d), cap)));
    }
  }
  return fixes;
}

}  // namespace

const char* correctionStyleName(CorrectionStyle style) {
  return style == CorrectionStyle::kSegment ? "segment" : "worst_waypoint";
}

namespace {

/// The inverse of the grasp (the held object in the tool frame) as waypoint `j` of `top` has it.
Eigen::Isometry3d graspInverse(const Trajectory& top, std::size_t j) {
  const Waypoint& wp = top.waypoints[j];
  return (wp.tool.inverse() * wp.object).inverse();
}

/// Tool-pose targets of `objects` (held object poses by waypoint).
CorrectionRequest targetsRequest(const Eigen::Isometry3d& grasp_inverse, const ObjectTargets& objects,
                                 bool stop_at_contact) {
  CorrectionRequest r;
  r.stop_at_contact = stop_at_contact;
  for (const auto& [j, object] : objects) r.targets.push_back(WaypointTarget::toolPose(j, object * grasp_inverse));
  return r;
}

/// A random offset within `radius` (uniform in the ball). One pair of distributions serves a whole stage (the normal
/// one keeps a second value between calls), as it always did, so that a protocol's draws repeat.
Eigen::Vector3d randomOffset(double radius, std::normal_distribution<double>& gauss,
                             std::uniform_real_distribution<double>& unit, std::mt19937& rng) {
  Eigen::Vector3d direction(gauss(rng), gauss(rng), gauss(rng));
  if (direction.norm() < 1e-9) direction = Eigen::Vector3d::UnitZ();
  const double length = radius * std::cbrt(unit(rng));
  return Eigen::Vector3d(direction.normalized() * length);
}

}  // namespace

std::vector<CorrectionRequest> CorrectionSimulator::segmentRequests(const Scene& scene, const Trajectory& top,
                                                                    const PenaltyBreakdown& breakdown, int penalty,
                                                                    std::size_t waypoint, std::mt19937& rng) const {
  const Eigen::Isometry3d grasp_inverse = graspInverse(top, waypoint);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<CorrectionRequest> requests;
  ObjectTargets other_side;
  const ObjectTargets fixes = segmentFixes(expert_, settings_, scene, top, breakdown, penalty, &other_side);
  if (fixes.empty()) return requests;
  requests.push_back(targetsRequest(grasp_inverse, fixes, settings_.stop_at_contact));
  if (!other_side.empty()) requests.push_back(targetsRequest(grasp_inverse, other_side, settings_.stop_at_contact));
  for (double scale : {0.6, 1.4}) {
    ObjectTargets scaled = fixes;
    for (auto& [j, object] : scaled) {
      const Eigen::Isometry3d& old = top.waypoints[j].object;
      object.translation() = old.translation() + scale * (object.translation() - old.translation());
    }
    requests.push_back(targetsRequest(grasp_inverse, scaled, settings_.stop_at_contact));
  }
  for (int r = 0; r < settings_.random_targets; ++r) {
    ObjectTargets jittered = fixes;
    for (auto& [j, object] : jittered) {
      object = moved(object, randomOffset(0.3 * settings_.max_translation, gauss, unit, rng));
    }
    requests.push_back(targetsRequest(grasp_inverse, jittered, settings_.stop_at_contact));
  }
  return requests;
}

std::vector<CorrectionRequest> CorrectionSimulator::waypointRequests(const Scene& scene, const Trajectory& top,
                                                                     std::size_t waypoint, std::mt19937& rng) const {
  const Eigen::Isometry3d& object = top.waypoints[waypoint].object;
  const double step = settings_.max_translation;
  std::vector<Eigen::Isometry3d> objects = {uprightPose(object), moved(object, Eigen::Vector3d(0.0, 0.0, step)),
                                            moved(object, Eigen::Vector3d(0.0, 0.0, -step))};
  const Eigen::Vector3d to_line = lineOffset(top, object.translation());
  if (to_line.norm() > 1e-6) objects.push_back(moved(object, to_line.normalized() * std::min(step, to_line.norm())));
  double human_distance = 0.0;
  const SceneObject* human = nearestHuman(scene, object.translation(), &human_distance);
  if (human != nullptr && human_distance > 1e-6) {
    Eigen::Vector3d away = object.translation() - human->pose.translation();
    away.z() = 0.0;
    objects.push_back(moved(object, away.normalized() * step));
  }
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < settings_.random_targets; ++k) {
    Eigen::Isometry3d target = moved(object, randomOffset(step, gauss, unit, rng));
    if (unit(rng) < 0.5) target = uprightPose(target);
    objects.push_back(target);
  }
  const Eigen::Isometry3d grasp_inverse = graspInverse(top, waypoint);
  std::vector<CorrectionRequest> requests;
  for (const Eigen::Isometry3d& target : objects) {
    requests.push_back(targetsRequest(grasp_inverse, {{waypoint, target}}, settings_.stop_at_contact));
  }
  return requests;
}

CorrectionSimulator::Attempts CorrectionSimulator::attempts(const Scene& scene, const Trajectory& top,
                                                            const PenaltyBreakdown& breakdown,
                                                            std::mt19937& rng) const {
  const UserJudgement judgement(settings_.judgement_noise);
  const int n = static_cast<int>(top.size());
  Attempts out;
  // The worst waypoint (both styles report it).
  double worst_cost = 0.0;
  for (int j = 1; j + 1 < n; ++j) {
    const double cost = breakdown.waypoint_cost[j] > 0.0 ? judgement.perceive(breakdown.waypoint_cost[j], rng) : 0.0;
    if (cost > worst_cost) {
      worst_cost = cost;
      out.waypoint = j;
    }
  }
  if (out.waypoint < 0) {
    double farthest = -1.0;
    for (int j = 1; j + 1 < n; ++j) {
      const double d = lineOffset(top, top.waypoints[j].object.translation()).norm();
      if (d > farthest) {
        farthest = d;
        out.waypoint = j;
      }
    }
  }
  // The penalties a hand can fix that the user perceives as costing something, costliest first (ties in penalty
  // order); each is perceived once.
  std::vector<std::pair<double, int>> perceived;
  if (settings_.style == CorrectionStyle::kSegment) {
    for (int i = 0; i < kNumPenalties; ++i) {
      const double cost = breakdown.cost(i);
      if (!fixable(static_cast<Penalty>(i), settings_) || cost <= 0.0) continue;
      const double p = judgement.perceive(cost, rng);
      if (p > 0.0) perceived.emplace_back(p, i);
    }
    std::stable_sort(perceived.begin(), perceived.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
  }
  // Without next_penalty only the costliest is tried; when it has nothing to move, the worst-waypoint moves.
  const std::size_t considered = settings_.next_penalty ? perceived.size() : std::min<std::size_t>(1, perceived.size());
  for (std::size_t k = 0; k < considered; ++k) {
    std::vector<CorrectionRequest> requests =
        segmentRequests(scene, top, breakdown, perceived[k].second, static_cast<std::size_t>(out.waypoint), rng);
    if (requests.empty()) continue;
    out.requests = std::move(requests);
    out.penalty = perceived[k].second;
    for (std::size_t later = k + 1; later < considered; ++later) out.next_penalties.push_back(perceived[later].second);
    return out;
  }
  out.requests = waypointRequests(scene, top, static_cast<std::size_t>(out.waypoint), rng);
  return out;
}

CorrectionResponse CorrectionSimulator::respond(const Scene& scene, const Trajectory& top,
                                                const WaypointCorrector& corrector, std::mt19937& rng) const {
  CorrectionResponse response;
  const UserJudgement judgement(settings_.judgement_noise);
  const PenaltyBreakdown breakdown = expert_.evaluate(scene, top);
  const double top_score = judgement.perceive(breakdown.score, rng);
  if (settings_.stop_when_satisfied && top_score >= settings_.satisfied_score) {
    response.outcome = FeedbackResponse::Outcome::kSatisfied;
    return response;
  }
  if (top.size() < 3) return response;
  const Attempts tries = attempts(scene, top, breakdown, rng);
  response.waypoint = tries.waypoint;
  response.penalty = tries.penalty;
  double best_score = top_score + settings_.min_improvement;
  // Tries every request of a stage and keeps the best that looks better than the top (and than the kept one).
  const auto tryStage = [&](const std::vector<CorrectionRequest>& requests) {
    for (const CorrectionRequest& request : requests) {
      ++response.targets;
      Result<Trajectory> corrected = corrector(top, request);
      if (!corrected.ok()) {
        ++response.corrector_failures;
        continue;
      }
      const double s = judgement.perceive(expert_.score(scene, corrected.value()), rng);
      if (s > best_score) {
        best_score = s;
        response.outcome = FeedbackResponse::Outcome::kBetter;
        response.corrected = std::move(corrected).value();
        response.moved.clear();
        for (const WaypointTarget& t : request.targets) response.moved.push_back(t.waypoint);
      }
    }
    return response.outcome == FeedbackResponse::Outcome::kBetter;
  };
  if (tryStage(tries.requests) || !settings_.next_penalty || tries.penalty < 0) return response;
  for (int penalty : tries.next_penalties) {
    if (tryStage(segmentRequests(scene, top, breakdown, penalty, static_cast<std::size_t>(tries.waypoint), rng))) {
      response.penalty = penalty;
      return response;
    }
  }
  if (tryStage(waypointRequests(scene, top, static_cast<std::size_t>(tries.waypoint), rng))) response.penalty = -1;
  return response;
}

}  // namespace sim
}  // namespace coactive
