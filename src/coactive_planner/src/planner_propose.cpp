// Planner::propose: planning for a learned preference (planner.h, ProposeSettings).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "coactive_planner/path_tools.h"
#include "coactive_planner/planner.h"
#include "planner_impl.h"

namespace coactive {
namespace {

/// kInvalidArgument unless every held index is an interior waypoint of `path`.
Status checkHeld(const std::vector<std::size_t>& held, const JointPath& path, const std::string& what) {
  for (std::size_t index : held) {
    if (index == 0 || index + 1 >= path.size()) {
      return Status::error(StatusCode::kInvalidArgument, what + ": held waypoint " + std::to_string(index) +
                                                             " is not an interior waypoint (1 .. " +
                                                             std::to_string(path.size() - 2) + ")");
    }
  }
  return Status::success();
}

/// The STOMP schedule of each seed: the call's iterations shared out over its seeds, never fewer than stomp's own,
/// the noise decay stretched so that the last iteration's noise is that of stomp's schedule.
StompSettings seedSchedule(const ProposeSettings& settings, std::size_t seeds) {
  StompSettings stomp = settings.stomp;
  const int share = settings.iterations_per_call / static_cast<int>(std::max<std::size_t>(seeds, 1));
  if (share > stomp.iterations && stomp.iterations > 0) {
    stomp.noise_decay = std::pow(stomp.noise_decay, static_cast<double>(stomp.iterations) / share);
    stomp.iterations = share;
  }
  return stomp;
}

}  // namespace

ProposeResult Planner::propose(const Scene& scene, const std::vector<Trajectory>& seeds, const TrajectoryScore& score,
                               std::uint32_t seed, const ProposeSettings& settings) const {
  const Impl& impl = *impl_;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(settings.time_budget);
  ProposeResult result;
  Result<Scene> prepared = prepareScene(scene, false);
  if (!prepared.ok()) {
    result.status = prepared.status();
    return result;
  }
  if (seeds.empty() || !score) {
    result.status = Status::error(StatusCode::kInvalidArgument, "propose needs seeds and a score");
    return result;
  }
  if (settings.iterations_per_call < 0) {
    result.status = Status::error(StatusCode::kInvalidArgument, "iterations_per_call must be >= 0");
    return result;
  }
  if (!settings.held_waypoints.empty() && settings.held_waypoints.size() != seeds.size()) {
    result.status = Status::error(StatusCode::kInvalidArgument,
                                  "held_waypoints has " + std::to_string(settings.held_waypoints.size()) +
                                      " lists for " + std::to_string(seeds.size()) + " seeds (give none or one each)");
    return result;
  }
  CollisionWorld world(impl.model, impl.disabled, prepared.value(), impl.settings.collision);
  std::vector<JointPath> paths;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const std::string what = "seed " + std::to_string(i) + " '" + seeds[i].id + "'";
    Result<JointPath> path = impl.chainPath(seeds[i], what);
    Status problem = path.status();
    if (path.ok() && path->size() < 3)
      problem = Status::error(StatusCode::kInvalidArgument, what + " has < 3 waypoints");
    if (problem.ok()) problem = impl.checkGiven(world, path.value(), what);
    if (problem.ok() && !settings.held_waypoints.empty())
      problem = checkHeld(settings.held_waypoints[i], path.value(), what);
    if (!problem.ok()) {
      result.status = problem;
      return result;
    }
    paths.push_back(std::move(path).value());
  }
  const double scaling = impl.settings.sampler.velocity_scaling;
  const double resolution = impl.settings.sampler.resolution;
  const auto scoreOf = [&](const JointPath& path) {
    return score(makeTrajectory(impl.model, prepared.value(), path, scaling));
  };
  std::mt19937 rng(seed);
  const StompSettings schedule = seedSchedule(settings, paths.size());
  for (std::size_t i = 0; i < paths.size() && std::chrono::steady_clock::now() < deadline; ++i) {
    const double seed_score = scoreOf(paths[i]);
    const WaypointCosts costs = [&](const JointPath& path) {
      return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(path.size()),
                                       -scoreOf(path) / static_cast<double>(path.size()));
    };
    const PathAcceptance accept = [&](const JointPath& path) {
      return std::chrono::steady_clock::now() < deadline && checkPath(world, path, resolution).ok();
    };
    StompSettings stomp = schedule;
    if (!settings.held_waypoints.empty()) stomp.held_waypoints = settings.held_waypoints[i];
    const StompResult optimised = stompOptimize(paths[i], impl.model, costs, accept, rng, stomp);
    if (optimised.accepted_updates == 0) continue;
    Proposal proposal;
    proposal.seed = i;
    proposal.seed_score = seed_score;
    proposal.trajectory = makeTrajectory(impl.model, prepared.value(), optimised.path, scaling);
    proposal.score = score(proposal.trajectory);
    if (!(proposal.score > seed_score + settings.min_gain)) continue;
    if (!checkTrajectory(world, proposal.trajectory, resolution).ok()) continue;  // timing within the limits too
    proposal.trajectory.id = seeds[i].id + kProposalIdSuffix;
    proposal.trajectory.scene_id = scene.id;
    proposal.trajectory.generator = "proposed";
    result.proposals.push_back(std::move(proposal));
  }
  result.status = Status::success(std::to_string(result.proposals.size()) + " of " + std::to_string(seeds.size()) +
                                  " seeds improved");
  return result;
}

}  // namespace coactive
