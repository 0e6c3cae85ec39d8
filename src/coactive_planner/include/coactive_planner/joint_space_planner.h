#pragma once
// OMPL joint-space planning (RRTConnect, RRT) in a CollisionWorld, made deterministic: every random number comes
// from the seed passed to plan() (a seeded state sampler, seeded planner RNGs, exact linear nearest neighbours),
// and plans stop after a number of collision checks rather than after a time (a deadline only bounds the worst
// case). ROS-free. Thread safety: one JointSpacePlanner per thread, each with its own CollisionWorld.

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "coactive_planner/collision_world.h"
#include "coactive_planner/path_tools.h"

namespace coactive {

enum class OmplPlannerType { kRRTConnect, kRRT };

struct JointPlanSettings {
  OmplPlannerType type = OmplPlannerType::kRRTConnect;
  /// Maximum tree extension in rad; 0 keeps OMPL's default (a fifth of the joint space's extent).
  double range = 0.0;
  /// RRT only: probability of extending towards a goal configuration.
  double goal_bias = 0.1;
  /// The plan gives up after this many collision checks.
  std::uint64_t max_checks = 20000;
  /// ... or at this time, whichever comes first.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

class JointSpacePlanner {
 public:
  /// Plans in `world`, which must outlive the planner. Motions are checked at `resolution` (max joint step,
  /// rad). The state space is the chain's joints within their limits (continuous joints as [-pi, pi]).
  JointSpacePlanner(CollisionWorld* world, double resolution);
  ~JointSpacePlanner();
  JointSpacePlanner(const JointSpacePlanner&) = delete;
  JointSpacePlanner& operator=(const JointSpacePlanner&) = delete;

  /// A collision-free path from `start` to one of `goals` (its last configuration equals that goal exactly),
  /// or nullopt when the planner gives up. The same inputs and seed give the same path.
  std::optional<JointPath> plan(const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals,
                                const JointPlanSettings& settings, std::uint32_t seed);

  /// Random shortcutting: `attempts` times, picks two points on the path and replaces the part between them
  /// by a straight segment when that is collision-free at the resolution. Keeps the end points.
  void shortcut(JointPath* path, int attempts, std::mt19937& rng);

  CollisionWorld& world() { return *world_; }
  double resolution() const { return resolution_; }

 private:
  struct Impl;
  CollisionWorld* world_;
  double resolution_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coactive
