#pragma once
// Synthetic but realistic inputs for the learner's tests and benchmarks: a grocery-counter scene, annotated
// 30-waypoint trajectories of the held object with a simple two-link arm, and a hidden geometric preference that
// never calls the feature code (it reads the trajectory's poses directly).

#include <cstdint>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/trajectory.h"

namespace coactive {
namespace synthetic {

/// What the arm carries in the synthetic scene.
enum class Held { kCupOfWater, kKnife, kMetalBox };

/// A counter (table, top at z = -0.1) with ten objects, among them a laptop, a flower vase, an egg carton, hot
/// coffee, a knife, a bowl of water, a heavy metal box and a cashier (human). `variant` moves the objects a little
/// (0 = the nominal layout), so that several tasks share one layout family.
Scene groceryScene(Held held, int variant = 0);

/// A straight, upright, 30-waypoint carry from `from` to `to` at constant speed with a fixed arm; no noise.
Trajectory straightCarry(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int waypoints = 30);

/// Diverse candidates from the scene's start to its goal: random lift heights, lateral detours, tilts, bobbing,
/// elbow poses and (for half of them) non-uniform timing. Deterministic for a seed.
std::vector<Trajectory> candidates(const Scene& scene, int count, std::uint64_t seed, int waypoints = 30);

/// Start position of the held object's centre used by candidates().
Eigen::Vector3d startPosition(const Scene& scene);

/// A hidden preference s*(x, y) (higher is better) from physically meaningful penalties: tilting a liquid, a liquid
/// above an electronic object, a sharp object near the human, a heavy object above a fragile one, lifting high,
/// bobbing (second differences) and detours. Written from the trajectory poses, not from the learner's features.
double hiddenScore(const Scene& scene, const Trajectory& trajectory);

/// Likert labels 1-5 by quintile of `hidden` within the set (the best fifth gets 5).
std::vector<double> likertByQuintile(const std::vector<double>& hidden);

}  // namespace synthetic
}  // namespace coactive
