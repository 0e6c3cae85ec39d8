#pragma once
// Simulated zero-G (Baxter) / interactive (PR2) feedback: the user takes the worst waypoint of the top trajectory
// and moves the tool to a better nearby pose; the planner turns that into a valid trajectory (IK + its waypoint
// correction). The user judges the results with their own noisy s* and keeps the best one if it beats the top.
//
// One round:
// 1. Perceived local badness of interior waypoint j: PenaltyBreakdown::waypoint_cost[j] + eps_j (eps as in
//    feedback.h, judgement_noise); the worst is the argmax. When every cost is zero the user picks the waypoint
//    farthest from the straight line between the first and last object positions.
// 2. Target tool poses for that waypoint (tool = object * grasp^-1, grasp = tool_j^-1 * object_j as annotated):
//    the object turned upright in place; moved max_translation up, down, towards the straight start-goal line
//    (at most the distance to it) and horizontally away from the nearest human (when there is one), keeping its
//    orientation; and random_targets random moves within max_translation, each upright with probability 1/2.
// 3. Each target goes through the WaypointCorrector (the planner); failures are skipped. Every corrected trajectory
//    is perceived once (s* + eps); the best one is the feedback if it beats the perceived top by min_improvement.
//
// Thread safety: respond() is const; the corrector is called from the calling thread only.

#include <Eigen/Geometry>
#include <functional>
#include <random>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_sim/expert.h"
#include "coactive_sim/feedback.h"

namespace coactive {
namespace sim {

/// Moves waypoint `index` of `trajectory` so that the tool reaches `tool_pose` (scene frame) and returns the
/// corrected, validated, annotated trajectory with the same waypoint count, or the reason it could not.
using WaypointCorrector =
    std::function<Result<Trajectory>(const Trajectory& trajectory, int index, const Eigen::Isometry3d& tool_pose)>;

struct CorrectionSettings {
  double judgement_noise = 0.05;  ///< as FeedbackSettings::judgement_noise, >= 0
  double max_translation = 0.15;  ///< m the user moves the tool at most, > 0
  int random_targets = 3;         ///< random targets besides the directed ones, >= 0
  double min_improvement = 0.0;   ///< perceived margin over the top, >= 0
  bool stop_when_satisfied = false;
  double satisfied_score = -0.10;

  /// kInvalidArgument naming the field when a value is out of range.
  Status validate() const;
};

struct CorrectionResponse {
  FeedbackResponse::Outcome outcome = FeedbackResponse::Outcome::kNoBetter;
  Trajectory corrected;        ///< the feedback trajectory (kBetter only)
  int waypoint = -1;           ///< the waypoint the user moved
  int targets = 0;             ///< tool poses sent to the corrector
  int corrector_failures = 0;  ///< of those, how many the planner could not realise
};

class CorrectionSimulator {
 public:
  /// `expert` is the user's hidden score (copied); `settings` must validate.
  CorrectionSimulator(SimulatedExpert expert, CorrectionSettings settings);

  CorrectionResponse respond(const Scene& scene, const Trajectory& top, const WaypointCorrector& corrector,
                             std::mt19937& rng) const;

  const SimulatedExpert& expert() const { return expert_; }
  const CorrectionSettings& settings() const { return settings_; }

 private:
  SimulatedExpert expert_;
  CorrectionSettings settings_;
};

}  // namespace sim
}  // namespace coactive
