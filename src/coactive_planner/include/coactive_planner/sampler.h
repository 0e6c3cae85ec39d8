#pragma once
// The trajectory sampler: many diverse, densely validated, annotated trajectories for one task, from a mix of
// generators (trajectory_generator.h) run on a small thread pool. ROS-free.
//
// Determinism: trajectory slot i of a request with seed s is produced by the generator the schedule assigns to
// slot i, from a random generator seeded with hash(s, i, attempt); candidates are accepted in slot order after
// each parallel round, so the same scene, count, seed and settings give the same set for any thread count and
// timing. Only a time budget that runs out makes the result depend on machine speed.
// Near-duplicates: a candidate whose mean Euclidean joint distance per waypoint to an accepted trajectory is
// below SamplerSettings::min_distance is rejected and its slot tries again.
// A slot whose generator failed attempts_per_slot times falls back to fallback_generator; a candidate is a failure
// when its generator gives up, misses the goal pose, or its resampled path fails the dense check (limits, then
// collisions at `resolution`), so every returned trajectory passed checkPath exactly as returned.
// Thread safety: sample() is const and may run concurrently; it starts its own worker threads.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/robot_model.h"
#include "coactive_planner/trajectory_generator.h"

namespace coactive {

/// A generator's share of the trajectory slots.
struct GeneratorShare {
  std::string name;
  double weight = 1.0;
};

/// IK for each step along a tool path: seeded by the previous step, one attempt, relaxed tolerances.
inline IkSettings defaultPathIkSettings() {
  IkSettings ik;
  ik.max_attempts = 1;
  ik.max_iterations = 30;
  ik.position_tolerance = 1e-3;
  ik.orientation_tolerance = 1e-2;
  return ik;
}

struct SamplerSettings {
  int threads = 2;                        ///< worker threads per request
  int num_waypoints = 30;                 ///< default waypoints per trajectory
  double resolution = 0.03;               ///< rad: max joint step of dense collision checks (planning and validation)
  double velocity_scaling = 0.5;          ///< fraction of the URDF velocity limits used for timing
  double min_distance = 0.1;              ///< rad: near-duplicate threshold (mean joint distance per waypoint)
  int goal_solutions = 4;                 ///< distinct collision-free goal IK solutions kept (farthest from limits)
  int goal_ik_attempts = 24;              ///< IK runs (start seed, then random seeds), all of them run
  double goal_solution_separation = 0.3;  ///< rad (max joint difference) between kept goal solutions
  int attempts_per_slot = 10;             ///< attempts with the slot's own generator
  int fallback_attempts = 6;              ///< further attempts with fallback_generator
  std::string fallback_generator = "rrt_connect";
  std::uint64_t max_checks_per_plan = 20000;     ///< an OMPL plan gives up after this many collision checks
  IkSettings goal_ik;                            ///< IK of single poses (goal, via points); random restarts allowed
  IkSettings path_ik = defaultPathIkSettings();  ///< IK of each step along a tool path
  /// The mix of generators; slots are assigned by smooth weighted round robin in this order. The optimized generator
  /// has about a third of the slots: with a fifth, the motions that only it finds (a pour kept upright away from
  /// the shoulder's limit, a heavy box around the fragile bowl) were single candidates that a reseed lost.
  std::vector<GeneratorShare> generators = {{"via_upright", 2.0}, {"via_around", 4.0},  {"via_tilted", 2.0},
                                            {"via_low", 2.0},     {"rrt_connect", 2.0}, {"via_rrt", 2.0},
                                            {"rrt", 1.0},         {"optimized", 8.0}};
};

struct SampleRequest {
  int count = 10;
  std::uint32_t seed = 0;
  double time_budget = 10.0;  ///< seconds of wall time
  int num_waypoints = 0;      ///< 0: SamplerSettings::num_waypoints
};

struct SampleStats {
  std::uint64_t collision_checks = 0;
  int attempts = 0;
  int generator_failures = 0;  ///< attempts whose generator gave up
  int invalid_resampled = 0;   ///< paths that collided after resampling to the waypoint count
  int duplicates = 0;
  int goal_solutions = 0;
  std::map<std::string, int> per_generator;  ///< accepted trajectories by generator
};

struct SampleResult {
  Status status;  ///< kOk, kGoalUnreachable, or kPlanningFailed with the trajectories found so far
  std::vector<Trajectory> trajectories;
  SampleStats stats;
};

class TrajectorySampler {
 public:
  /// Fails with kInvalidArgument for an unknown generator name or a bad setting.
  static Result<std::shared_ptr<const TrajectorySampler>> create(const RobotModel& model,
                                                                 std::shared_ptr<const DisabledPairs> disabled,
                                                                 const SamplerSettings& settings,
                                                                 const CollisionSettings& collision);

  /// Samples `request.count` trajectories for `scene`, whose joint_names must be the chain's (in chain order) and
  /// whose start must be within limits and collision-free (Planner::prepareScene checks this). Ids are
  /// "<generator>_s<seed>_<index>"; scene_id is scene.id.
  SampleResult sample(const Scene& scene, const SampleRequest& request) const;

  /// Distinct collision-free IK solutions of `goal_tool` in `world` (seeded, deterministic): of every attempt's
  /// solution, the goal_solutions distinct ones with the largest RobotModel::limitMargin, best first. kGoalUnreachable,
  /// naming the colliding pair when IK succeeded only into collisions.
  Result<std::vector<Eigen::VectorXd>> goalConfigurations(CollisionWorld& world, const Eigen::Isometry3d& goal_tool,
                                                          const Eigen::VectorXd& start, std::uint32_t seed) const;

  const SamplerSettings& settings() const { return settings_; }

 private:
  TrajectorySampler(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled, SamplerSettings settings,
                    CollisionSettings collision);

  const RobotModel* model_;
  std::shared_ptr<const DisabledPairs> disabled_;
  SamplerSettings settings_;
  CollisionSettings collision_;
  std::map<std::string, std::unique_ptr<TrajectoryGenerator>> generators_;
  std::vector<std::string> weighted_names_;
  std::vector<double> weights_;
};

}  // namespace coactive
