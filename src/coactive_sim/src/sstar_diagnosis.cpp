#include "coactive_sim/sstar_diagnosis.h"

#include <algorithm>
#include <limits>
#include <random>
#include <utility>

#include "coactive_planner/path_tools.h"

namespace coactive {
namespace sim {

EndpointBound endpointBound(const Scene& scene, const Trajectory& any_motion, const SimulatedExpert& expert) {
  EndpointBound bound;
  if (any_motion.waypoints.size() < 2) return bound;
  // The two fixed ends only: the start as the motion has it, the goal exactly as the task asks.
  Trajectory ends = any_motion;
  ends.waypoints = {any_motion.waypoints.front(), any_motion.waypoints.back()};
  ends.waypoints.back().object = scene.goal;
  const std::array<std::vector<double>, kNumPenalties> costs = expert.waypointCosts(scene, ends);
  const std::size_t last = 1;
  for (Penalty p :
       {Penalty::kTilt, Penalty::kHumanClearance, Penalty::kLiftHeight, Penalty::kArmPosture, Penalty::kJointLimits}) {
    const std::vector<double>& cost = costs[static_cast<int>(p)];
    if (cost.size() != ends.waypoints.size()) continue;
    // The arm's posture and its joints are fixed at the start only: the goal configuration is the IK's choice.
    const bool start_only = p == Penalty::kJointLimits || p == Penalty::kArmPosture;
    const double at_goal = start_only ? 0.0 : cost[last];
    bound.cost[static_cast<int>(p)] = std::max(cost.front(), at_goal);
    bound.total += bound.cost[static_cast<int>(p)];
  }
  return bound;
}

SstarDiagnosis optimiseForExpert(const Scene& scene, const std::vector<Trajectory>& candidates, const Planner& planner,
                                 const SimulatedExpert& expert, std::uint32_t rng_seed, int seeds,
                                 const StompSettings& settings) {
  SstarDiagnosis diagnosis;
  diagnosis.best_candidate = diagnosis.optimised = -std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t i = 0; i < candidates.size(); ++i) ranked.emplace_back(expert.score(scene, candidates[i]), i);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (ranked.empty()) return diagnosis;

  const auto completed = [&](const JointPath& path) {
    return planner.complete(scene, untimedTrajectory(planner.model().jointNames(), path), 0);
  };
  // s* spread evenly over the waypoints: a path's cost is -s*, and STOMP weighs whole rollouts by it.
  const WaypointCosts costs = [&](const JointPath& path) {
    const double score = expert.score(scene, completed(path).trajectory);
    return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(path.size()), -score / static_cast<double>(path.size()));
  };
  const PathAcceptance valid = [&](const JointPath& path) { return completed(path).status.ok(); };

  std::mt19937 rng(rng_seed);
  diagnosis.best_candidate = ranked.front().first;
  for (std::size_t k = 0; k < ranked.size() && k < static_cast<std::size_t>(seeds); ++k) {
    const Trajectory& seed = candidates[ranked[k].second];
    const StompResult result = stompOptimize(jointPath(seed), planner.model(), costs, valid, rng, settings);
    const CompleteResult done = completed(result.path);
    const double score = expert.score(scene, done.trajectory);
    if (done.status.ok() && score > diagnosis.optimised) {
      diagnosis.optimised = score;
      diagnosis.best = done.trajectory;
    }
  }
  if (diagnosis.optimised < diagnosis.best_candidate) {  // the seeds themselves (STOMP returns them unchanged then)
    diagnosis.optimised = diagnosis.best_candidate;
    diagnosis.best = completed(jointPath(candidates[ranked.front().second])).trajectory;
  }
  return diagnosis;
}

}  // namespace sim
}  // namespace coactive
