#pragma once
// The simulated expert: a hidden score s*(x, y) that stands in for the paper's human labellers (SPEC section 5).
//
// s* is written independently of the learner's features: it uses its own geometry (expert_geometry.h), never the
// feature code, and is made of physically meaningful penalties. Each penalty p_i is a dimensionless number in
// [0, 1] (0 = no violation, 1 = the violation is as bad as it gets); the profile weighs them:
//
//     s*(x, y) = - sum_i  w_i(profile) * g_i(x) * p_i(x, y)           bounded: -sum_i w_i <= s* <= 0
//
// where g_i(x) is a fixed attribute gate (which held objects a penalty concerns). Notation below: N waypoints
// j = 0..N-1; o_j = held object's centre (Waypoint::object); R_j its rotation; "up" is the scene frame's +z and
// "forward" its +x (task files use the robot base frame, REP 103); a held object is upright when its local +z
// axis points up (task files model containers with the opening along local +z). sat(v) = min(1, max(0, v)).
//
// The penalties (gate g in brackets; the inner quantity's unit in square brackets):
// - tilt (held liquid 1, hot 1, fragile 0.6): tilt_j = angle between R_j's z axis and up [rad]; POUR tasks skip the
//   waypoints within kPourZoneRadius of the goal (pouring tilts there on purpose);
//   p = sat(max_j (tilt_j - tilt_tol) / kTiltSaturation).
// - human_clearance (held sharp 1, hot 1, liquid 0.5): d_j = clearance between the held object's sphere cover and
//   the nearest human solid (head, torso: objects flagged human) [m]; p = sat(max_j (d_safe - d_j) / d_safe).
// - above_hazard (held liquid, heavy, electronic or fragile 1): waypoint j is hazardous when the held object's
//   footprint (grown by kAboveMargin) overlaps a scene object's footprint and the held object is above it for the
//   pairs liquid-over-electronic and heavy-over-fragile, or below it for the reverse pairs (held electronic under
//   a liquid, held fragile under a heavy object); f = time share of hazardous waypoints [1];
//   p = sat(f / kAboveShareSaturation).
// - lift_height (held fragile 1): h_j = held object's bottom - top of the highest surface under o_j (tables and
//   objects; the floor kFloorBelowTable under the lowest table when there is none) [m];
//   p = sat(max_j (h_j - lift_tol) / kLiftSaturation).
// - jerk (held fragile 1, liquid 0.5): a_peak = max_j |o''_j| [m/s^2] and j_rms = RMS of |o'''| over time [m/s^3],
//   by finite differences on the timed path (steps shorter than kMinTimeStep count as that long);
//   p = 0.5 sat((a_peak - a_tol) / kAccelSaturation) + 0.5 sat((j_rms - j_tol) / kJerkSaturation).
// - arm_posture (always 1): e_j = elevation of the upper arm (shoulder -> elbow) above horizontal [rad];
//   b_j = (shoulder_x - wrist_x) / (|elbow - shoulder| + |wrist - elbow|), the wrist behind the shoulder [1];
//   p = 0.5 sat(max_j (e_j - elbow_tol) / kElevationSaturation) + 0.5 sat(max_j b_j / kBehindSaturation).
// - joint_limits (always 1; 0 without a limit table): m_jk = distance of joint k to its nearer limit divided by
//   its range [1]; p = sat(max_jk (limit_margin - m_jk) / limit_margin).
// - detour (always 1): r = path length of o / max(|o_N-1 - o_0|, kMinStraight) [1];
//   p = sat((r - detour_tol) / kDetourSaturation).
// - insert_approach (INSERT tasks 1): phi_j = angle between step o_j -> o_j+1 and straight down, over the steps
//   ending within kApproachRadius of the goal [rad]; p = sat(mean_j (phi_j - approach_tol) / kApproachSaturation),
//   0 when there is no such step.
//
// A trajectory with fewer than 2 waypoints or any non-finite waypoint value gets p = 1 in every gated penalty.
// Scene objects with a non-finite pose are ignored. Continuous joints and joints missing from the limit table
// do not count for joint_limits.
//
// Likert labels (fixed thresholds, identical for every profile): 5 if s* >= -0.10, 4 if s* >= -0.30,
// 3 if s* >= -0.60, 2 if s* >= -1.00, else 1. Label noise (noisyLabel): with probability `rate` the label is
// replaced by a neighbouring one, +1 or -1 with equal probability, reflected at the ends (1 -> 2, 5 -> 4), so
// the replaced label always differs from the true one.
//
// The five profiles (userProfiles(); "careful" is the expert whose labels the evaluation uses). Weights w_i:
//
// | profile      | tilt | human | above | lift | jerk | arm | limits | detour | insert |
// | ------------ | ---- | ----- | ----- | ---- | ---- | --- | ------ | ------ | ------ |
// | careful      | 1.0  | 1.0   | 1.0   | 0.8  | 0.6  | 0.4 | 0.3    | 0.4    | 0.6    |
// | hurried      | 0.8  | 0.8   | 0.6   | 0.3  | 0.2  | 0.2 | 0.2    | 1.0    | 0.4    |
// | safety_first | 0.8  | 1.5   | 1.2   | 0.6  | 0.4  | 0.2 | 0.2    | 0.2    | 0.4    |
// | tidy         | 0.8  | 0.8   | 0.8   | 0.6  | 1.0  | 0.8 | 0.6    | 0.6    | 0.6    |
// | relaxed      | 0.6  | 0.6   | 0.5   | 0.4  | 0.3  | 0.2 | 0.1    | 0.3    | 0.3    |
//
// Tolerances (tilt, elbow, approach in degrees; d_safe, lift in m; a in m/s^2; j in m/s^3; margin a fraction of
// the joint range; detour a ratio; satisfied: the perceived s* at or above which the user accepts the top):
//
// | profile      | tilt | d_safe | lift | a   | j  | elbow | margin | detour | approach | satisfied |
// | ------------ | ---- | ------ | ---- | --- | -- | ----- | ------ | ------ | -------- | --------- |
// | careful      | 10   | 0.40   | 0.10 | 1.0 | 10 | 45    | 0.05   | 1.3    | 20       | -0.10     |
// | hurried      | 20   | 0.25   | 0.25 | 3.0 | 30 | 60    | 0.02   | 1.1    | 35       | -0.30     |
// | safety_first | 15   | 0.60   | 0.15 | 1.5 | 15 | 50    | 0.05   | 1.6    | 20       | -0.10     |
// | tidy         | 12   | 0.35   | 0.10 | 0.5 | 5  | 35    | 0.10   | 1.2    | 15       | -0.10     |
// | relaxed      | 25   | 0.30   | 0.25 | 3.0 | 30 | 60    | 0.02   | 1.5    | 35       | -0.30     |
//
// This definition was fixed before any evaluation result existed; it must not be tuned to results.
//
// Thread safety: SimulatedExpert is immutable after construction; evaluate() may run concurrently.

#include <array>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_planner/robot_model.h"

namespace coactive {
namespace sim {

enum class Penalty : int {
  kTilt = 0,
  kHumanClearance,
  kAboveHazard,
  kLiftHeight,
  kJerk,
  kArmPosture,
  kJointLimits,
  kDetour,
  kInsertApproach
};
constexpr int kNumPenalties = 9;
/// snake_case name, e.g. "human_clearance".
const char* penaltyName(Penalty penalty);

// Fixed saturation scales and geometric constants of the penalties (see the table above).
constexpr double kPi = 3.14159265358979323846;
constexpr double kTiltSaturation = kPi / 4;       ///< rad beyond tolerance at which tilt saturates
constexpr double kPourZoneRadius = 0.20;          ///< m around the goal where POUR tasks may tilt
constexpr double kAboveMargin = 0.05;             ///< m added around the held object's footprint
constexpr double kAboveVerticalSlack = 0.01;      ///< m of vertical overlap still counted as above / below
constexpr double kAboveShareSaturation = 0.15;    ///< share of the duration above a hazard that saturates
constexpr double kLiftSaturation = 0.30;          ///< m above lift tolerance that saturates
constexpr double kSupportSlack = 0.02;            ///< m a surface may poke into the held object and still support it
constexpr double kFloorBelowTable = 0.75;         ///< m below the lowest table top where the floor is assumed
constexpr double kAccelSaturation = 10.0;         ///< m/s^2 above tolerance that saturates
constexpr double kJerkSaturation = 100.0;         ///< m/s^3 above tolerance that saturates
constexpr double kMinTimeStep = 1e-3;             ///< s; shorter steps are treated as this long
constexpr double kElevationSaturation = kPi / 4;  ///< rad above elbow tolerance that saturates
constexpr double kBehindSaturation = 0.5;         ///< wrist this far behind the shoulder (in arm reaches) saturates
constexpr double kMinStraight = 0.05;             ///< m, floor on the straight-line distance for the detour ratio
constexpr double kDetourSaturation = 1.5;         ///< detour ratio above tolerance that saturates
constexpr double kApproachRadius = 0.15;          ///< m around the goal where the INSERT approach is judged
constexpr double kApproachSaturation = kPi / 3;   ///< rad above approach tolerance that saturates

/// Likert thresholds on s*: label = 1 + number of thresholds <= s*.
constexpr std::array<double, 4> kLikertThresholds = {-1.00, -0.60, -0.30, -0.10};

/// One simulated user's weights and tolerances (units in the field comments).
struct UserProfile {
  std::string name;
  std::string description;
  std::array<double, kNumPenalties> weights{};  ///< indexed by Penalty, >= 0
  double tilt_tolerance = 0.0;                  ///< rad
  double human_safe_distance = 0.0;             ///< m, > 0
  double lift_tolerance = 0.0;                  ///< m
  double accel_tolerance = 0.0;                 ///< m/s^2
  double jerk_tolerance = 0.0;                  ///< m/s^3
  double elbow_tolerance = 0.0;                 ///< rad of upper-arm elevation
  double limit_margin = 0.0;                    ///< fraction of a joint's range, > 0
  double detour_tolerance = 0.0;                ///< path length / straight line
  double approach_tolerance = 0.0;              ///< rad from straight down
  double satisfied_score = 0.0;                 ///< perceived s* at or above which the top is good enough

  /// kInvalidArgument naming the field unless weights are finite and >= 0 and tolerances finite and in range.
  Status validate() const;
};

/// The five profiles of the table above, in that order.
const std::vector<UserProfile>& userProfiles();
/// kInvalidArgument naming the known profiles when `name` is not one of them.
Result<UserProfile> userProfileByName(const std::string& name);
constexpr char kExpertProfile[] = "careful";

/// Joint limits by joint name (the expert judges joints it knows; others are ignored).
using JointLimitTable = std::map<std::string, JointLimits>;
/// The chain's limits of `model`, by joint name.
JointLimitTable jointLimitTable(const RobotModel& model);

/// What s* is made of for one trajectory.
struct PenaltyBreakdown {
  std::array<double, kNumPenalties> penalty{};  ///< p_i in [0, 1]
  std::array<double, kNumPenalties> weight{};   ///< w_i * g_i, the effective weight
  double score = 0.0;                           ///< s* = -sum weight * penalty
  /// Weighted local badness per waypoint (same terms, per-waypoint form); used to find the worst waypoint.
  std::vector<double> waypoint_cost;

  /// What penalty i costs s*: weight[i] * penalty[i].
  double cost(int i) const { return weight[static_cast<std::size_t>(i)] * penalty[static_cast<std::size_t>(i)]; }
};

/// The hidden score of one user profile.
class SimulatedExpert {
 public:
  /// `profile` must validate (checked by the caller; userProfiles() entries do). `limits` may be empty.
  explicit SimulatedExpert(UserProfile profile, JointLimitTable limits = {});

  PenaltyBreakdown evaluate(const Scene& scene, const Trajectory& trajectory) const;
  /// Where each penalty happens: per penalty (indexed by Penalty) its weighted per-waypoint form, the terms that sum
  /// to PenaltyBreakdown::waypoint_cost. Empty vectors for penalties with no weight or an unjudgeable trajectory.
  /// (What a person sees: which stretch of the motion they dislike, and why.) evaluate() is unaffected.
  std::array<std::vector<double>, kNumPenalties> waypointCosts(const Scene& scene, const Trajectory& trajectory) const;
  double score(const Scene& scene, const Trajectory& trajectory) const { return evaluate(scene, trajectory).score; }
  /// The attribute and activity gates g_i for this scene (weights before the profile).
  static std::array<double, kNumPenalties> gates(const Scene& scene);

  const UserProfile& profile() const { return profile_; }
  const JointLimitTable& limits() const { return limits_; }

 private:
  UserProfile profile_;
  JointLimitTable limits_;
};

/// Likert label 1..5 of a score by kLikertThresholds.
int likertLabel(double score);
/// With probability `rate` (clamped to [0, 1]) a neighbouring label (+/-1, reflected at 1 and 5), else `label`.
int noisyLabel(int label, double rate, std::mt19937& rng);

}  // namespace sim
}  // namespace coactive
