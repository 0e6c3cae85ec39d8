#include "coactive_sim/expert.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coactive_sim/expert_geometry.h"

namespace coactive {
namespace sim {
namespace {

constexpr std::array<const char*, kNumPenalties> kPenaltyNames = {
    "tilt",        "human_clearance", "above_hazard", "lift_height",    "jerk",
    "arm_posture", "joint_limits",    "detour",       "insert_approach"};

constexpr int idx(Penalty p) { return static_cast<int>(p); }

/// Clamp to [0, 1]; NaN counts as the worst case.
double sat(double v) { return std::isnan(v) ? 1.0 : std::clamp(v, 0.0, 1.0); }

bool finiteWaypoint(const Waypoint& w) {
  return std::isfinite(w.time) && w.positions.allFinite() && w.object.matrix().allFinite() &&
         w.tool.matrix().allFinite() && w.shoulder.allFinite() && w.elbow.allFinite() && w.wrist.allFinite();
}

bool isHuman(const SceneObject& o) { return o.is_human || has(o.attributes, Attribute::kHuman); }

/// Each waypoint's share of the duration (half the intervals on either side); uniform when timing is degenerate.
std::vector<double> timeShares(const Trajectory& t) {
  const std::size_t n = t.size();
  std::vector<double> share(n, 0.0);
  double total = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double dt = std::max(0.0, t.waypoints[j + 1].time - t.waypoints[j].time);
    share[j] += 0.5 * dt;
    share[j + 1] += 0.5 * dt;
    total += dt;
  }
  if (!(total > 1e-9)) {
    std::fill(share.begin(), share.end(), 1.0 / static_cast<double>(n));
    return share;
  }
  for (double& s : share) s /= total;
  return share;
}

double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 1e-12 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

struct PlacedObject {
  const SceneObject* object;
  Aabb box;
};

/// What the penalty terms read: the scene, a judgeable trajectory (>= 2 finite waypoints), the judging profile and
/// limits, and the geometry the terms share, computed once per evaluation.
struct TermInput {
  const Scene& scene;
  const Trajectory& trajectory;
  const UserProfile& profile;
  const JointLimitTable& limits;
  std::size_t n;
  std::vector<Eigen::Vector3d> pos;   ///< held object's centre per waypoint
  std::vector<Aabb> held_box;         ///< held object's world box per waypoint
  std::vector<double> share;          ///< each waypoint's share of the duration
  std::vector<PlacedObject> objects;  ///< scene objects with a finite pose and size
  Eigen::Vector3d goal;
};

TermInput termInput(const Scene& scene, const Trajectory& trajectory, const UserProfile& profile,
                    const JointLimitTable& limits) {
  const std::size_t n = trajectory.size();
  std::vector<Eigen::Vector3d> pos(n);
  std::vector<Aabb> held_box(n);
  for (std::size_t j = 0; j < n; ++j) {
    pos[j] = trajectory.waypoints[j].object.translation();
    held_box[j] = worldAabb(scene.held.shape, trajectory.waypoints[j].object);
  }
  std::vector<PlacedObject> objects;
  for (const SceneObject& o : scene.objects) {
    if (isFinite(o.pose) && o.shape.dimensions.allFinite()) objects.push_back({&o, worldAabb(o.shape, o.pose)});
  }
  return {scene,
          trajectory,
          profile,
          limits,
          n,
          std::move(pos),
          std::move(held_box),
          timeShares(trajectory),
          std::move(objects),
          scene.goal.translation()};
}

// Each term returns its penalty p in [0, 1] and adds its weighted per-waypoint form (effective weight w) to `cost`.
// evaluate() calls a term only when w > 0.

double tiltTerm(const TermInput& in, double w, std::vector<double>* cost) {
  double worst = 0.0;
  for (std::size_t j = 0; j < in.n; ++j) {
    if (in.scene.activity == Activity::kPour && (in.pos[j] - in.goal).norm() < kPourZoneRadius) continue;
    const double excess =
        std::max(0.0, tiltFromVertical(in.trajectory.waypoints[j].object.rotation()) - in.profile.tilt_tolerance);
    worst = std::max(worst, excess);
    (*cost)[j] += w * sat(excess / kTiltSaturation);
  }
  return sat(worst / kTiltSaturation);
}

double humanClearanceTerm(const TermInput& in, double w, std::vector<double>* cost) {
  double worst = 0.0;
  const double safe = in.profile.human_safe_distance;
  for (std::size_t j = 0; j < in.n; ++j) {
    double clearance = std::numeric_limits<double>::infinity();
    const std::vector<Sphere> cover = sphereCover(in.scene.held.shape, in.trajectory.waypoints[j].object);
    for (const PlacedObject& o : in.objects) {
      if (isHuman(*o.object)) clearance = std::min(clearance, coverClearance(cover, o.object->shape, o.object->pose));
    }
    if (!std::isfinite(clearance)) continue;
    const double intrusion = (safe - clearance) / safe;
    worst = std::max(worst, intrusion);
    (*cost)[j] += w * sat(intrusion);
  }
  return sat(worst);
}

/// Whether the held object at waypoint j is above or below a scene object it must not be (liquid over
/// electronics, heavy over fragile, or the reverse pairs).
bool overHazard(const TermInput& in, std::size_t j) {
  const AttributeSet& held = in.scene.held.attributes;
  const Aabb& box = in.held_box[j];
  for (const PlacedObject& o : in.objects) {
    const AttributeSet& a = o.object->attributes;
    const bool held_over = (has(held, Attribute::kLiquid) && has(a, Attribute::kElectronic)) ||
                           (has(held, Attribute::kHeavy) && has(a, Attribute::kFragile));
    const bool held_under = (has(held, Attribute::kElectronic) && has(a, Attribute::kLiquid)) ||
                            (has(held, Attribute::kFragile) && has(a, Attribute::kHeavy));
    if (!(held_over || held_under) || !footprintsOverlap(box, o.box, kAboveMargin)) continue;
    if ((held_over && box.min.z() >= o.box.max.z() - kAboveVerticalSlack) ||
        (held_under && box.max.z() <= o.box.min.z() + kAboveVerticalSlack)) {
      return true;
    }
  }
  return false;
}

double aboveHazardTerm(const TermInput& in, double w, std::vector<double>* cost) {
  double hazardous_share = 0.0;
  for (std::size_t j = 0; j < in.n; ++j) {
    if (overHazard(in, j)) {
      hazardous_share += in.share[j];
      (*cost)[j] += w;
    }
  }
  return sat(hazardous_share / kAboveShareSaturation);
}

/// The lowest surface: kFloorBelowTable under the lowest table top, else the lowest object or held-object bottom.
double floorHeight(const TermInput& in) {
  double floor = std::numeric_limits<double>::infinity();
  for (const PlacedObject& o : in.objects) {
    if (o.object->is_table) floor = std::min(floor, o.box.max.z() - kFloorBelowTable);
  }
  if (!std::isfinite(floor)) {
    for (const PlacedObject& o : in.objects) floor = std::min(floor, o.box.min.z());
  }
  if (!std::isfinite(floor)) {
    for (const Aabb& b : in.held_box) floor = std::min(floor, b.min.z());
  }
  return floor;
}

double liftHeightTerm(const TermInput& in, double w, std::vector<double>* cost) {
  const double floor = floorHeight(in);
  double worst = 0.0;
  for (std::size_t j = 0; j < in.n; ++j) {
    const double bottom = in.held_box[j].min.z();
    double top = floor;
    for (const PlacedObject& o : in.objects) {
      if (insideFootprint(in.pos[j], o.box) && o.box.max.z() <= bottom + kSupportSlack) {
        top = std::max(top, o.box.max.z());
      }
    }
    const double excess = std::max(0.0, bottom - top) - in.profile.lift_tolerance;
    worst = std::max(worst, excess);
    (*cost)[j] += w * sat(excess / kLiftSaturation);
  }
  return sat(worst / kLiftSaturation);
}

double jerkTerm(const TermInput& in, double w, std::vector<double>* cost) {
  const std::size_t n = in.n;
  if (n < 3) return 0.0;
  std::vector<double> dt(n - 1);
  std::vector<Eigen::Vector3d> vel(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    dt[k] = std::max(in.trajectory.waypoints[k + 1].time - in.trajectory.waypoints[k].time, kMinTimeStep);
    vel[k] = (in.pos[k + 1] - in.pos[k]) / dt[k];
  }
  std::vector<Eigen::Vector3d> acc(n, Eigen::Vector3d::Zero());
  double peak = 0.0;
  for (std::size_t j = 1; j + 1 < n; ++j) {
    acc[j] = (vel[j] - vel[j - 1]) / std::max(0.5 * (dt[j - 1] + dt[j]), kMinTimeStep);
    const double a = acc[j].norm();
    peak = std::max(peak, a);
    (*cost)[j] += w * 0.5 * sat((a - in.profile.accel_tolerance) / kAccelSaturation);
  }
  double jerk_sq = 0.0;
  double jerk_time = 0.0;
  for (std::size_t j = 1; j + 2 < n; ++j) {
    jerk_sq += ((acc[j + 1] - acc[j]) / dt[j]).squaredNorm() * dt[j];
    jerk_time += dt[j];
  }
  const double jerk_rms = jerk_time > 0.0 ? std::sqrt(jerk_sq / jerk_time) : 0.0;
  return 0.5 * sat((peak - in.profile.accel_tolerance) / kAccelSaturation) +
         0.5 * sat((jerk_rms - in.profile.jerk_tolerance) / kJerkSaturation);
}

double armPostureTerm(const TermInput& in, double w, std::vector<double>* cost) {
  double worst_elevation = 0.0;
  double worst_behind = 0.0;
  for (std::size_t j = 0; j < in.n; ++j) {
    const Waypoint& wp = in.trajectory.waypoints[j];
    const Eigen::Vector3d upper = wp.elbow - wp.shoulder;
    const double horizontal = std::hypot(upper.x(), upper.y());
    const double elevation = upper.norm() > 1e-9 ? std::atan2(upper.z(), horizontal) : 0.0;
    const double reach = upper.norm() + (wp.wrist - wp.elbow).norm();
    const double behind = reach > 1e-6 ? (wp.shoulder.x() - wp.wrist.x()) / reach : 0.0;
    const double e = std::max(0.0, elevation - in.profile.elbow_tolerance) / kElevationSaturation;
    const double b = std::max(0.0, behind) / kBehindSaturation;
    worst_elevation = std::max(worst_elevation, e);
    worst_behind = std::max(worst_behind, b);
    (*cost)[j] += w * (0.5 * sat(e) + 0.5 * sat(b));
  }
  return 0.5 * sat(worst_elevation) + 0.5 * sat(worst_behind);
}

/// Per joint of the trajectory, its limits when they count (known, not continuous, non-empty range), else nullptr.
std::vector<const JointLimits*> judgedLimits(const TermInput& in) {
  const std::vector<std::string>& names =
      in.trajectory.joint_names.empty() ? in.scene.joint_names : in.trajectory.joint_names;
  std::vector<const JointLimits*> limit(names.size(), nullptr);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto it = in.limits.find(names[k]);
    if (it != in.limits.end() && isBounded(it->second)) {
      limit[k] = &it->second;
    }
  }
  return limit;
}

double jointLimitsTerm(const TermInput& in, double w, std::vector<double>* cost) {
  if (in.limits.empty()) return 0.0;
  const std::vector<const JointLimits*> limit = judgedLimits(in);
  const double margin = in.profile.limit_margin;
  double worst = 0.0;
  for (std::size_t j = 0; j < in.n; ++j) {
    const Eigen::VectorXd& q = in.trajectory.waypoints[j].positions;
    double local = 0.0;
    for (std::size_t k = 0; k < limit.size() && k < static_cast<std::size_t>(q.size()); ++k) {
      if (limit[k] == nullptr) continue;
      local = std::max(local, (margin - jointLimitMargin(q[k], *limit[k])) / margin);
    }
    worst = std::max(worst, local);
    (*cost)[j] += w * sat(local);
  }
  return sat(worst);
}

double detourTerm(const TermInput& in, double w, std::vector<double>* cost) {
  const std::size_t n = in.n;
  const std::vector<Eigen::Vector3d>& pos = in.pos;
  double length = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) length += (pos[j + 1] - pos[j]).norm();
  const double straight = (pos[n - 1] - pos[0]).norm();
  const double p = sat((length / std::max(straight, kMinStraight) - in.profile.detour_tolerance) / kDetourSaturation);
  std::vector<double> off_line(n);
  double farthest = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    off_line[j] = segmentDistance(pos[j], pos[0], pos[n - 1]);
    farthest = std::max(farthest, off_line[j]);
  }
  if (farthest > 1e-9) {
    for (std::size_t j = 0; j < n; ++j) (*cost)[j] += w * p * off_line[j] / farthest;
  }
  return p;
}

double insertApproachTerm(const TermInput& in, double w, std::vector<double>* cost) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t j = 0; j + 1 < in.n; ++j) {
    if ((in.pos[j + 1] - in.goal).norm() >= kApproachRadius) continue;
    const Eigen::Vector3d step = in.pos[j + 1] - in.pos[j];
    const double length = step.norm();
    if (length < 1e-4) continue;
    const double phi = std::acos(std::clamp(-step.z() / length, -1.0, 1.0));
    const double excess = std::max(0.0, phi - in.profile.approach_tolerance);
    sum += excess;
    ++count;
    (*cost)[j + 1] += w * sat(excess / kApproachSaturation);
  }
  return count > 0 ? sat(sum / count / kApproachSaturation) : 0.0;
}

using PenaltyTerm = double (*)(const TermInput& in, double w, std::vector<double>* cost);
/// Indexed by Penalty; evaluate() runs them in this order, which is also the order their waypoint costs add up in.
constexpr std::array<PenaltyTerm, kNumPenalties> kTerms = {tiltTerm,        humanClearanceTerm, aboveHazardTerm,
                                                           liftHeightTerm,  jerkTerm,           armPostureTerm,
                                                           jointLimitsTerm, detourTerm,         insertApproachTerm};
static_assert(kTerms[kNumPenalties - 1] != nullptr, "one term per Penalty");

bool judgeable(const Scene& scene, const Trajectory& trajectory) {
  bool valid = trajectory.size() >= 2 && scene.goal.matrix().allFinite();
  for (std::size_t j = 0; valid && j < trajectory.size(); ++j) valid = finiteWaypoint(trajectory.waypoints[j]);
  return valid;
}

}  // namespace

const char* penaltyName(Penalty penalty) { return kPenaltyNames[idx(penalty)]; }

JointLimitTable jointLimitTable(const RobotModel& model) {
  JointLimitTable table;
  for (int i = 0; i < model.dof(); ++i) table[model.jointNames()[i]] = model.limits()[i];
  return table;
}

SimulatedExpert::SimulatedExpert(UserProfile profile, JointLimitTable limits)
    : profile_(std::move(profile)), limits_(std::move(limits)) {}

std::array<double, kNumPenalties> SimulatedExpert::gates(const Scene& scene) {
  const AttributeSet& a = scene.held.attributes;
  const bool liquid = has(a, Attribute::kLiquid);
  const bool hot = has(a, Attribute::kHot);
  const bool fragile = has(a, Attribute::kFragile);
  const bool sharp = has(a, Attribute::kSharp);
  const bool heavy = has(a, Attribute::kHeavy);
  const bool electronic = has(a, Attribute::kElectronic);
  std::array<double, kNumPenalties> g{};
  g[idx(Penalty::kTilt)] = std::max({liquid ? 1.0 : 0.0, hot ? 1.0 : 0.0, fragile ? 0.6 : 0.0});
  g[idx(Penalty::kHumanClearance)] = std::max({sharp ? 1.0 : 0.0, hot ? 1.0 : 0.0, liquid ? 0.5 : 0.0});
  g[idx(Penalty::kAboveHazard)] = (liquid || heavy || electronic || fragile) ? 1.0 : 0.0;
  g[idx(Penalty::kLiftHeight)] = fragile ? 1.0 : 0.0;
  g[idx(Penalty::kJerk)] = std::max(fragile ? 1.0 : 0.0, liquid ? 0.5 : 0.0);
  g[idx(Penalty::kArmPosture)] = 1.0;
  g[idx(Penalty::kJointLimits)] = 1.0;
  g[idx(Penalty::kDetour)] = 1.0;
  g[idx(Penalty::kInsertApproach)] = scene.activity == Activity::kInsert ? 1.0 : 0.0;
  return g;
}

PenaltyBreakdown SimulatedExpert::evaluate(const Scene& scene, const Trajectory& trajectory) const {
  PenaltyBreakdown out;
  const std::array<double, kNumPenalties> g = gates(scene);
  for (int i = 0; i < kNumPenalties; ++i) out.weight[i] = profile_.weights[i] * g[i];
  out.waypoint_cost.assign(trajectory.size(), 0.0);
  if (judgeable(scene, trajectory)) {
    const TermInput in = termInput(scene, trajectory, profile_, limits_);
    for (int i = 0; i < kNumPenalties; ++i) {
      if (out.weight[i] > 0.0) out.penalty[i] = kTerms[i](in, out.weight[i], &out.waypoint_cost);
    }
  } else {
    for (int i = 0; i < kNumPenalties; ++i) out.penalty[i] = out.weight[i] > 0.0 ? 1.0 : 0.0;
  }
  double s = 0.0;
  for (int i = 0; i < kNumPenalties; ++i) s -= out.cost(i);
  out.score = s;
  return out;
}

std::array<std::vector<double>, kNumPenalties> SimulatedExpert::waypointCosts(const Scene& scene,
                                                                              const Trajectory& trajectory) const {
  std::array<std::vector<double>, kNumPenalties> costs;
  if (!judgeable(scene, trajectory)) return costs;
  const std::array<double, kNumPenalties> g = gates(scene);
  const TermInput in = termInput(scene, trajectory, profile_, limits_);
  for (int i = 0; i < kNumPenalties; ++i) {
    const double w = profile_.weights[i] * g[i];
    if (w <= 0.0) continue;
    costs[i].assign(trajectory.size(), 0.0);
    kTerms[i](in, w, &costs[i]);
  }
  return costs;
}

int likertLabel(double score) {
  int label = 1;
  for (double t : kLikertThresholds) {
    if (score >= t) ++label;
  }
  return label;
}

int noisyLabel(int label, double rate, std::mt19937& rng) {
  const double p = std::isnan(rate) ? 0.0 : std::clamp(rate, 0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(rng) >= p) return label;
  const int step = unit(rng) < 0.5 ? -1 : 1;
  int noisy = label + step;
  if (noisy < 1 || noisy > 5) noisy = label - step;
  return std::clamp(noisy, 1, 5);
}

}  // namespace sim
}  // namespace coactive
