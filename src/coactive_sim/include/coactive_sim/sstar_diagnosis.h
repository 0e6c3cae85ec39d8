#pragma once
// The s*-as-cost diagnosis of a candidate set (issue 12): the planner's STOMP optimises the candidates the expert
// likes best with the expert's own s* as the cost, every accepted path densely valid. When even that stays below
// label 4, no acceptable motion lies near the sampled ones and the task's layout is the next suspect. It reads s*,
// so it is a diagnosis only: its paths are never candidates (coactive_candidates --diagnose prints it).
// Thread safety: a pure function of its arguments (the planner and expert are only read).

#include <array>
#include <cstdint>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/trajectory.h"
#include "coactive_planner/path_optimizer.h"
#include "coactive_planner/planner.h"
#include "coactive_sim/expert.h"

namespace coactive {
namespace sim {

struct SstarDiagnosis {
  double best_candidate = 0.0;  ///< s* of the best candidate
  double optimised = 0.0;       ///< s* of the best path found (at least best_candidate)
  Trajectory best;              ///< that path, timed and annotated by Planner::complete (valid)
};

/// STOMP under s* from the `seeds` candidates with the highest s* (ties: the earlier), deterministic in
/// `rng_seed`. `candidates` must not be empty (else both scores are -infinity and `best` is empty).
/// What every motion of the task must cost under `expert`, whatever path it takes: the penalties that are a maximum
/// over waypoints (tilt, human_clearance, lift_height: at the start and at the goal; arm_posture and joint_limits: at
/// the start, since the goal configuration is the IK's choice) evaluated at the fixed ends: the first waypoint of
/// `any_motion` (the start configuration) and the object at the task's goal pose. Each of those penalties is its worst
/// waypoint's, so s*(x) <= -total for every motion x of the task (up to the planner's goal tolerance: a motion ends
/// within it of the goal), and a total above a profile's |satisfied score| proves that profile cannot be satisfied
/// on this layout.
struct EndpointBound {
  double total = 0.0;                        ///< the sum of `cost`
  std::array<double, kNumPenalties> cost{};  ///< per Penalty: its least weighted value (0 for the others)
};
EndpointBound endpointBound(const Scene& scene, const Trajectory& any_motion, const SimulatedExpert& expert);

SstarDiagnosis optimiseForExpert(const Scene& scene, const std::vector<Trajectory>& candidates, const Planner& planner,
                                 const SimulatedExpert& expert, std::uint32_t rng_seed, int seeds = 5,
                                 const StompSettings& settings = {40, 10});

}  // namespace sim
}  // namespace coactive
