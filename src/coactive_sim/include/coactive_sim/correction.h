#pragma once
// Simulated zero-G (Baxter) / interactive (PR2) feedback: the user fixes what they dislike about the top trajectory
// and the planner turns that into a valid trajectory (its smooth deformation through the moved waypoints). The user
// judges the results with their own noisy s* and keeps the best one if it beats the top.
//
// Two styles (CorrectionSettings::style):
// - kSegment (default; how people correct): the user perceives which of their penalties costs the top most
//   (weight * penalty + eps, among the penalties a hand can fix: tilt, human clearance, above a hazard, lift
//   height, detour, insert approach), finds the stretch of the motion where it happens (the waypoints where that
//   penalty's per-waypoint cost is positive, SimulatedExpert::waypointCosts) and moves the waypoints of that stretch
//   (every one, or up to max_segment_targets) together, each by what fixes it there: the object turned upright; moved
//   horizontally away from the nearest human by the missing clearance; pushed aside off the hazard's footprint, the
//   whole stretch one way (hazard_aside; the other side is one more variant); lowered onto the surface below by the
//   excess height; moved towards the straight start-goal line; for insert_approach (with insert_approach), the
//   sideways steps into the slot and the waypoint where the first of them starts, each moved onto the vertical line
//   through the goal at its distance from the goal (never above the one before it), so the object comes straight
//   down. Each displacement is capped at max_translation.
//   Variants: that correction scaled by 0.6 and 1.4, and random_targets ones with random offsets added. One
//   CorrectionRequest per variant (all its waypoints at once). When no fixable penalty is perceived, the worst-waypoint
//   style below is used. With next_penalty (default), a user none of whose variants looks better than the top tries
//   the next fixable penalty they perceive, in the order of their perceptions, then the worst-waypoint moves; the
//   first of these stages with a variant that looks better gives the feedback.
// - kWorstWaypoint (the first protocol, kept reproducible): the worst interior waypoint by perceived
//   PenaltyBreakdown::waypoint_cost (or, when every cost is zero, the one farthest from the straight start-goal
//   line) gets one target per variant: the object turned upright in place; moved max_translation up, down, towards
//   the straight start-goal line and horizontally away from the nearest human; and random_targets random moves
//   within max_translation, each upright with probability 1/2.
// Every variant goes through the WaypointCorrector (the planner), stopping at contact unless the settings say
// otherwise; failures are skipped. Every corrected trajectory is perceived once (s* + eps); the best one is the
// feedback if it beats the perceived top by min_improvement.
//
// Thread safety: respond() is const; the corrector is called from the calling thread only.

#include <Eigen/Geometry>
#include <functional>
#include <random>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/services.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_sim/expert.h"
#include "coactive_sim/feedback.h"

namespace coactive {
namespace sim {

/// Deforms `trajectory` through the request's targets (tool poses, scene frame) and returns the corrected,
/// validated, annotated trajectory with the same waypoint count, or the reason it could not.
using WaypointCorrector =
    std::function<Result<Trajectory>(const Trajectory& trajectory, const CorrectionRequest& request)>;

enum class CorrectionStyle { kSegment, kWorstWaypoint };
/// "segment" or "worst_waypoint".
const char* correctionStyleName(CorrectionStyle style);

struct CorrectionSettings {
  CorrectionStyle style = CorrectionStyle::kSegment;
  /// kSegment: waypoints of the stretch moved together (evenly spread), >= 0; 0: every waypoint of the stretch (a
  /// variant, `coactive_eval --correction-targets 0`: it raised the grocery Fig. 8 alpha but made the demo's person
  /// give up on g15 at seed 2, results/eval/analysis.md).
  int max_segment_targets = 8;
  double judgement_noise = 0.05;  ///< as FeedbackSettings::judgement_noise, >= 0
  double max_translation = 0.15;  ///< m the user moves the tool at most, > 0
  int random_targets = 3;         ///< random targets besides the directed ones, >= 0
  double min_improvement = 0.0;   ///< perceived margin over the top, >= 0
  /// Every request asks the planner to stop at contact (CorrectionRequest::stop_at_contact): a target out of reach or
  /// in collision moves its waypoint as far towards it as stays valid, as a hand pushing the arm or a dragged marker
  /// stops (the demo's person and the marker server ask so too). false: the first protocol, where such a request is
  /// refused whole.
  bool stop_at_contact = true;
  /// kSegment, above a hazard: the person pushes the whole stretch one way, off the hazard to the side (of +-x,
  /// +-y) whose largest move over the stretch is least, each waypoint by what it needs along it; the opposite side
  /// is tried too.
  /// false: each waypoint by its own shortest move off the footprint (the protocol before 2026-12-21), which sends
  /// the near half of the stretch back and the far half on, leaping over the hazard between two waypoints.
  bool hazard_aside = true;
  /// kSegment: when no variant of the costliest penalty's fix looks better than the top, go on to the next penalty
  /// perceived, then to the worst-waypoint moves (`coactive_eval --correction-fallback next`, default since
  /// 2026-12-21's fifth session). false: one stage only (`none`, the protocol before), whose random draws it repeats.
  bool next_penalty = true;
  /// kSegment: insert_approach is a penalty a hand can fix, by lining the object up above the slot (`coactive_eval
  /// --correction-approach vertical`, default since 2026-12-21's eighth session). false: it is not (`none`, the
  /// protocol before).
  bool insert_approach = true;
  bool stop_when_satisfied = false;
  double satisfied_score = -0.10;

  /// kInvalidArgument naming the field when a value is out of range.
  Status validate() const;
};

struct CorrectionResponse {
  FeedbackResponse::Outcome outcome = FeedbackResponse::Outcome::kNoBetter;
  Trajectory corrected;            ///< the feedback trajectory (kBetter only)
  int waypoint = -1;               ///< the (worst) waypoint the user moved
  std::vector<std::size_t> moved;  ///< every waypoint the kept correction moved
  /// kSegment: the Penalty whose fix the user kept (or, without a kept one, first tried); -1 for the worst-waypoint
  /// moves
  int penalty = -1;
  int targets = 0;             ///< tool poses sent to the corrector
  int corrector_failures = 0;  ///< of those, how many the planner could not realise
};

class CorrectionSimulator {
 public:
  /// `expert` is the user's hidden score (copied); `settings` must validate.
  CorrectionSimulator(SimulatedExpert expert, CorrectionSettings settings);

  CorrectionResponse respond(const Scene& scene, const Trajectory& top, const WaypointCorrector& corrector,
                             std::mt19937& rng) const;

  /// The variants a user would try (each a request of tool-pose targets), with the worst waypoint and the penalty
  /// fixed; public for the tests.
  struct Attempts {
    std::vector<CorrectionRequest> requests;  ///< the first stage's
    int waypoint = -1;
    int penalty = -1;  ///< the first stage's; -1 for the worst-waypoint moves
    /// next_penalty: the penalties perceived after `penalty`, in order, whose stages respond() tries when no request
    /// before looks better; the worst-waypoint moves come after them (when `penalty` >= 0).
    std::vector<int> next_penalties;
  };
  Attempts attempts(const Scene& scene, const Trajectory& top, const PenaltyBreakdown& breakdown,
                    std::mt19937& rng) const;

  const SimulatedExpert& expert() const { return expert_; }
  const CorrectionSettings& settings() const { return settings_; }

 private:
  /// The fix of `penalty` over its stretch and its variants, one request each (empty when nothing there moves); the
  /// grasp is read at `waypoint`.
  std::vector<CorrectionRequest> segmentRequests(const Scene& scene, const Trajectory& top,
                                                 const PenaltyBreakdown& breakdown, int penalty, std::size_t waypoint,
                                                 std::mt19937& rng) const;
  /// One target at `waypoint` per move: upright, up, down, towards the start-goal line, away from the nearest
  /// human, and random_targets random ones.
  std::vector<CorrectionRequest> waypointRequests(const Scene& scene, const Trajectory& top, std::size_t waypoint,
                                                  std::mt19937& rng) const;

  SimulatedExpert expert_;
  CorrectionSettings settings_;
};

}  // namespace sim
}  // namespace coactive
