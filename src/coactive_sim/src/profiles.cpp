#include <cmath>
#include <sstream>

#include "coactive_sim/expert.h"

namespace coactive {
namespace sim {
namespace {

constexpr double kDeg = kPi / 180.0;

UserProfile makeProfile(const char* name, const char* description, std::array<double, kNumPenalties> weights,
                        double tilt_deg, double safe_m, double lift_m, double accel, double jerk, double elbow_deg,
                        double margin, double detour, double approach_deg, double satisfied) {
  UserProfile p;
  p.name = name;
  p.description = description;
  p.weights = weights;
  p.tilt_tolerance = tilt_deg * kDeg;
  p.human_safe_distance = safe_m;
  p.lift_tolerance = lift_m;
  p.accel_tolerance = accel;
  p.jerk_tolerance = jerk;
  p.elbow_tolerance = elbow_deg * kDeg;
  p.limit_margin = margin;
  p.detour_tolerance = detour;
  p.approach_tolerance = approach_deg * kDeg;
  p.satisfied_score = satisfied;
  return p;
}

std::vector<UserProfile> buildProfiles() {
  // Weight order: tilt, human, above, lift, jerk, arm, limits, detour, insert (the Penalty enum).
  return {
      makeProfile("careful", "strict about spills, people and fragile goods; moderate about posture and detours",
                  {1.0, 1.0, 1.0, 0.8, 0.6, 0.4, 0.3, 0.4, 0.6}, 10, 0.40, 0.10, 1.0, 10, 45, 0.05, 1.3, 20, -0.10),
      makeProfile("hurried", "wants short direct motions; tolerant of tilt, height and posture",
                  {0.8, 0.8, 0.6, 0.3, 0.2, 0.2, 0.2, 1.0, 0.4}, 20, 0.25, 0.25, 3.0, 30, 60, 0.02, 1.1, 35, -0.30),
      makeProfile("safety_first", "keeps a wide berth around people and hazards; does not mind long detours",
                  {0.8, 1.5, 1.2, 0.6, 0.4, 0.2, 0.2, 0.2, 0.4}, 15, 0.60, 0.15, 1.5, 15, 50, 0.05, 1.6, 20, -0.10),
      makeProfile("tidy", "wants smooth, natural-looking arm motion away from joint limits",
                  {0.8, 0.8, 0.8, 0.6, 1.0, 0.8, 0.6, 0.6, 0.6}, 12, 0.35, 0.10, 0.5, 5, 35, 0.10, 1.2, 15, -0.10),
      makeProfile("relaxed", "cares about everything a little and is easily satisfied",
                  {0.6, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.3, 0.3}, 25, 0.30, 0.25, 3.0, 30, 60, 0.02, 1.5, 35, -0.30),
  };
}

Status fieldError(const UserProfile& p, const std::string& field, const std::string& why) {
  return Status::error(StatusCode::kInvalidArgument, "profile '" + p.name + "': " + field + " " + why);
}

}  // namespace

Status UserProfile::validate() const {
  for (int i = 0; i < kNumPenalties; ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0.0) {
      return fieldError(*this, std::string("weights.") + penaltyName(static_cast<Penalty>(i)),
                        "must be finite and >= 0");
    }
  }
  const std::pair<const char*, double> non_negative[] = {
      {"tilt_tolerance", tilt_tolerance},   {"lift_tolerance", lift_tolerance},
      {"accel_tolerance", accel_tolerance}, {"jerk_tolerance", jerk_tolerance},
      {"elbow_tolerance", elbow_tolerance}, {"approach_tolerance", approach_tolerance}};
  for (const auto& [field, value] : non_negative) {
    if (!std::isfinite(value) || value < 0.0) return fieldError(*this, field, "must be finite and >= 0");
  }
  if (!std::isfinite(human_safe_distance) || human_safe_distance <= 0.0) {
    return fieldError(*this, "human_safe_distance", "must be finite and > 0");
  }
  if (!std::isfinite(limit_margin) || limit_margin <= 0.0 || limit_margin >= 0.5) {
    return fieldError(*this, "limit_margin", "must be in (0, 0.5)");
  }
  if (!std::isfinite(detour_tolerance) || detour_tolerance < 1.0) {
    return fieldError(*this, "detour_tolerance", "must be finite and >= 1");
  }
  if (!std::isfinite(satisfied_score) || satisfied_score > 0.0) {
    return fieldError(*this, "satisfied_score", "must be finite and <= 0");
  }
  return Status::success();
}

const std::vector<UserProfile>& userProfiles() {
  static const std::vector<UserProfile> profiles = buildProfiles();
  return profiles;
}

Result<UserProfile> userProfileByName(const std::string& name) {
  std::ostringstream known;
  for (const UserProfile& p : userProfiles()) {
    if (p.name == name) return p;
    known << (known.tellp() > 0 ? ", " : "") << p.name;
  }
  return Status::error(StatusCode::kInvalidArgument,
                       "unknown user profile '" + name + "' (known: " + known.str() + ")");
}

}  // namespace sim
}  // namespace coactive
