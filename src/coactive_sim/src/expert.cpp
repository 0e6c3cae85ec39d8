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
  const std::size_t n = trajectory.size();
  out.waypoint_cost.assign(n, 0.0);
  auto finish = [&out]() {
    double s = 0.0;
    for (int i = 0; i < kNumPenalties; ++i) s -= out.weight[i] * out.penalty[i];
    out.score = s;
    return out;
  };

  bool valid = n >= 2 && scene.goal.matrix().allFinite();
  for (std::size_t j = 0; valid && j < n; ++j) valid = finiteWaypoint(trajectory.waypoints[j]);
  if (!valid) {
    for (int i = 0; i < kNumPenalties; ++i) out.penalty[i] = out.weight[i] > 0.0 ? 1.0 : 0.0;
    return finish();
  }

  const Shape& held_shape = scene.held.shape;
  const AttributeSet& held = scene.held.attributes;
  std::vector<Eigen::Vector3d> pos(n);
  std::vector<Aabb> held_box(n);
  for (std::size_t j = 0; j < n; ++j) {
    pos[j] = trajectory.waypoints[j].object.translation();
    held_box[j] = worldAabb(held_shape, trajectory.waypoints[j].object);
  }
  const std::vector<double> share = timeShares(trajectory);
  std::vector<PlacedObject> objects;
  for (const SceneObject& o : scene.objects) {
    if (isFinite(o.pose) && o.shape.dimensions.allFinite()) objects.push_back({&o, worldAabb(o.shape, o.pose)});
  }
  const Eigen::Vector3d goal = scene.goal.translation();

  if (const double w = out.weight[idx(Penalty::kTilt)]; w > 0.0) {
    double worst = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (scene.activity == Activity::kPour && (pos[j] - goal).norm() < kPourZoneRadius) continue;
      const double excess =
          std::max(0.0, tiltFromVertical(trajectory.waypoints[j].object.rotation()) - profile_.tilt_tolerance);
      worst = std::max(worst, excess);
      out.waypoint_cost[j] += w * sat(excess / kTiltSaturation);
    }
    out.penalty[idx(Penalty::kTilt)] = sat(worst / kTiltSaturation);
  }

  if (const double w = out.weight[idx(Penalty::kHumanClearance)]; w > 0.0) {
    double worst = 0.0;
    const double safe = profile_.human_safe_distance;
    for (std::size_t j = 0; j < n; ++j) {
      double clearance = std::numeric_limits<double>::infinity();
      const std::vector<Sphere> cover = sphereCover(held_shape, trajectory.waypoints[j].object);
      for (const PlacedObject& o : objects) {
        if (isHuman(*o.object)) clearance = std::min(clearance, coverClearance(cover, o.object->shape, o.object->pose));
      }
      if (!std::isfinite(clearance)) continue;
      const double intrusion = (safe - clearance) / safe;
      worst = std::max(worst, intrusion);
      out.waypoint_cost[j] += w * sat(intrusion);
    }
    out.penalty[idx(Penalty::kHumanClearance)] = sat(worst);
  }

  if (const double w = out.weight[idx(Penalty::kAboveHazard)]; w > 0.0) {
    double hazardous_share = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      bool hazard = false;
      for (const PlacedObject& o : objects) {
        const AttributeSet& a = o.object->attributes;
        const bool held_over = (has(held, Attribute::kLiquid) && has(a, Attribute::kElectronic)) ||
                               (has(held, Attribute::kHeavy) && has(a, Attribute::kFragile));
        const bool held_under = (has(held, Attribute::kElectronic) && has(a, Attribute::kLiquid)) ||
                                (has(held, Attribute::kFragile) && has(a, Attribute::kHeavy));
        if (!(held_over || held_under) || !footprintsOverlap(held_box[j], o.box, kAboveMargin)) continue;
        if ((held_over && held_box[j].min.z() >= o.box.max.z() - kAboveVerticalSlack) ||
            (held_under && held_box[j].max.z() <= o.box.min.z() + kAboveVerticalSlack)) {
          hazard = true;
          break;
        }
      }
      if (hazard) {
        hazardous_share += share[j];
        out.waypoint_cost[j] += w;
      }
    }
    out.penalty[idx(Penalty::kAboveHazard)] = sat(hazardous_share / kAboveShareSaturation);
  }

  if (const double w = out.weight[idx(Penalty::kLiftHeight)]; w > 0.0) {
    double floor = std::numeric_limits<double>::infinity();
    for (const PlacedObject& o : objects) {
      if (o.object->is_table) floor = std::min(floor, o.box.max.z() - kFloorBelowTable);
    }
    if (!std::isfinite(floor)) {
      for (const PlacedObject& o : objects) floor = std::min(floor, o.box.min.z());
    }
    if (!std::isfinite(floor)) {
      for (const Aabb& b : held_box) floor = std::min(floor, b.min.z());
    }
    double worst = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double bottom = held_box[j].min.z();
      double top = floor;
      for (const PlacedObject& o : objects) {
        if (insideFootprint(pos[j], o.box) && o.box.max.z() <= bottom + kSupportSlack) {
          top = std::max(top, o.box.max.z());
        }
      }
      const double excess = std::max(0.0, bottom - top) - profile_.lift_tolerance;
      worst = std::max(worst, excess);
      out.waypoint_cost[j] += w * sat(excess / kLiftSaturation);
    }
    out.penalty[idx(Penalty::kLiftHeight)] = sat(worst / kLiftSaturation);
  }

  if (const double w = out.weight[idx(Penalty::kJerk)]; w > 0.0 && n >= 3) {
    std::vector<double> dt(n - 1);
    std::vector<Eigen::Vector3d> vel(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      dt[k] = std::max(trajectory.waypoints[k + 1].time - trajectory.waypoints[k].time, kMinTimeStep);
      vel[k] = (pos[k + 1] - pos[k]) / dt[k];
    }
    std::vector<Eigen::Vector3d> acc(n, Eigen::Vector3d::Zero());
    double peak = 0.0;
    for (std::size_t j = 1; j + 1 < n; ++j) {
      acc[j] = (vel[j] - vel[j - 1]) / std::max(0.5 * (dt[j - 1] + dt[j]), kMinTimeStep);
      const double a = acc[j].norm();
      peak = std::max(peak, a);
      out.waypoint_cost[j] += w * 0.5 * sat((a - profile_.accel_tolerance) / kAccelSaturation);
    }
    double jerk_sq = 0.0;
    double jerk_time = 0.0;
    for (std::size_t j = 1; j + 2 < n; ++j) {
      jerk_sq += ((acc[j + 1] - acc[j]) / dt[j]).squaredNorm() * dt[j];
      jerk_time += dt[j];
    }
    const double jerk_rms = jerk_time > 0.0 ? std::sqrt(jerk_sq / jerk_time) : 0.0;
    out.penalty[idx(Penalty::kJerk)] = 0.5 * sat((peak - profile_.accel_tolerance) / kAccelSaturation) +
                                       0.5 * sat((jerk_rms - profile_.jerk_tolerance) / kJerkSaturation);
  }

  if (const double w = out.weight[idx(Penalty::kArmPosture)]; w > 0.0) {
    double worst_elevation = 0.0;
    double worst_behind = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const Waypoint& wp = trajectory.waypoints[j];
      const Eigen::Vector3d upper = wp.elbow - wp.shoulder;
      const double horizontal = std::hypot(upper.x(), upper.y());
      const double elevation = upper.norm() > 1e-9 ? std::atan2(upper.z(), horizontal) : 0.0;
      const double reach = upper.norm() + (wp.wrist - wp.elbow).norm();
      const double behind = reach > 1e-6 ? (wp.shoulder.x() - wp.wrist.x()) / reach : 0.0;
      const double e = std::max(0.0, elevation - profile_.elbow_tolerance) / kElevationSaturation;
      const double b = std::max(0.0, behind) / kBehindSaturation;
      worst_elevation = std::max(worst_elevation, e);
      worst_behind = std::max(worst_behind, b);
      out.waypoint_cost[j] += w * (0.5 * sat(e) + 0.5 * sat(b));
    }
    out.penalty[idx(Penalty::kArmPosture)] = 0.5 * sat(worst_elevation) + 0.5 * sat(worst_behind);
  }

  if (const double w = out.weight[idx(Penalty::kJointLimits)]; w > 0.0 && !limits_.empty()) {
    const std::vector<std::string>& names = trajectory.joint_names.empty() ? scene.joint_names : trajectory.joint_names;
    std::vector<const JointLimits*> limit(names.size(), nullptr);
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto it = limits_.find(names[k]);
      if (it != limits_.end() && !it->second.continuous && it->second.upper - it->second.lower > 1e-9) {
        limit[k] = &it->second;
      }
    }
    const double margin = profile_.limit_margin;
    double worst = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::VectorXd& q = trajectory.waypoints[j].positions;
      double local = 0.0;
      for (std::size_t k = 0; k < limit.size() && k < static_cast<std::size_t>(q.size()); ++k) {
        if (limit[k] == nullptr) continue;
        const double range = limit[k]->upper - limit[k]->lower;
        const double m = std::min(q[k] - limit[k]->lower, limit[k]->upper - q[k]) / range;
        local = std::max(local, (margin - m) / margin);
      }
      worst = std::max(worst, local);
      out.waypoint_cost[j] += w * sat(local);
    }
    out.penalty[idx(Penalty::kJointLimits)] = sat(worst);
  }

  if (const double w = out.weight[idx(Penalty::kDetour)]; w > 0.0) {
    double length = 0.0;
    for (std::size_t j = 0; j + 1 < n; ++j) length += (pos[j + 1] - pos[j]).norm();
    const double straight = (pos[n - 1] - pos[0]).norm();
    const double p = sat((length / std::max(straight, kMinStraight) - profile_.detour_tolerance) / kDetourSaturation);
    out.penalty[idx(Penalty::kDetour)] = p;
    std::vector<double> off_line(n);
    double farthest = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      off_line[j] = segmentDistance(pos[j], pos[0], pos[n - 1]);
      farthest = std::max(farthest, off_line[j]);
    }
    if (farthest > 1e-9) {
      for (std::size_t j = 0; j < n; ++j) out.waypoint_cost[j] += w * p * off_line[j] / farthest;
    }
  }

  if (const double w = out.weight[idx(Penalty::kInsertApproach)]; w > 0.0) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t j = 0; j + 1 < n; ++j) {
      if ((pos[j + 1] - goal).norm() >= kApproachRadius) continue;
      const Eigen::Vector3d step = pos[j + 1] - pos[j];
      const double length = step.norm();
      if (length < 1e-4) continue;
      const double phi = std::acos(std::clamp(-step.z() / length, -1.0, 1.0));
      const double excess = std::max(0.0, phi - profile_.approach_tolerance);
      sum += excess;
      ++count;
      out.waypoint_cost[j + 1] += w * sat(excess / kApproachSaturation);
    }
    out.penalty[idx(Penalty::kInsertApproach)] = count > 0 ? sat(sum / count / kApproachSaturation) : 0.0;
  }

  return finish();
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
