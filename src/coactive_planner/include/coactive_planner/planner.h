#pragma once
// The planner core behind planner_node's three services: request validation against the robot, sampling,
// completing (validating + annotating) a given joint path, and correcting waypoints by a smooth deformation
// (deformation.h). ROS-free. Every call is bounded in time: sampling by its time budget, corrections by
// PlannerSettings::correct_time_budget (or the request's), and every OMPL plan inside by that wall-clock deadline.
// Thread safety: a Planner is immutable after create(); every method is const and may run concurrently
// (each call builds its own collision world). Copies share the same immutable state.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/services.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/path_optimizer.h"
#include "coactive_planner/robot_model.h"
#include "coactive_planner/sampler.h"

namespace coactive {

/// Size caps of requests (SPEC section 6: request sizes are capped).
struct PlannerLimits {
  int max_count = 200;             ///< trajectories per SampleTrajectories request
  int max_objects = 100;           ///< scene objects
  int max_waypoints = 1000;        ///< waypoints requested or given in a path / trajectory
  double max_time_budget = 120.0;  ///< seconds; larger budgets are clamped to this
};

struct PlannerSettings {
  SamplerSettings sampler;
  CollisionSettings collision;
  PlannerLimits limits;
  double default_time_budget = 10.0;  ///< seconds, used when a sampling request gives 0
  double correct_time_budget = 5.0;   ///< seconds a correction may take when its request gives 0
};

/// Outcome of complete(): the annotated trajectory is filled even when the path is invalid.
struct CompleteResult {
  Status status;  ///< kOk, kInCollision, kLimitsViolated or a validation error
  Trajectory trajectory;
  int first_invalid_waypoint = -1;          ///< waypoint (or start of the segment) that fails, -1 when valid
  std::vector<std::string> colliding_pair;  ///< two body names (see Contact) at the first collision, else empty
};

/// Outcome of correct(): the correction when status is OK.
struct CorrectResult {
  Status status;
  CorrectionResult correction;
};

/// A score of whole trajectories, higher is better (Planner::propose).
using TrajectoryScore = std::function<double(const Trajectory& trajectory)>;

/// Planning for a learned preference: STOMP (path_optimizer.h) over the seed's interior waypoints with the score
/// as the only cost, spread evenly over the waypoints (so STOMP's per-waypoint weights become weights of whole
/// rollouts: a cross-entropy step with smooth noise), a smaller noise than the optimized generator's (the seeds are
/// already good candidates, the proposal should stay recognisably theirs), every accepted update densely
/// collision-checked and within the limits.
struct ProposeSettings {
  StompSettings stomp{10, 8, 0.08, 0.9, 10.0};
  /// STOMP iterations the call spends over all its seeds: each seed gets max(stomp.iterations,
  /// iterations_per_call / seeds), with stomp.noise_decay stretched to noise_decay^(stomp.iterations / iterations)
  /// so that the noise ends where stomp's own schedule ends (e.g. 60: one seed 60 iterations, six or more stomp's
  /// 10). 0 (the default): stomp.iterations for every seed. 60 was tried as the default and not kept: the online
  /// study's satisfied shares fell (results/eval/analysis.md, "the proposer spends its budget on one seed").
  int iterations_per_call = 0;
  double time_budget = 0.45;  ///< s for the whole call (every seed); seeds not reached in time give no proposal
  double min_gain = 1e-9;     ///< a proposal scores more than this above its seed
  /// Empty, or one list per seed (same order): interior waypoint indices of that seed that stay exactly as they are
  /// (StompSettings::held_waypoints; e.g. where the person pushed the arm, so that a refinement of their
  /// correction keeps what they showed). An index outside the interior is kInvalidArgument.
  std::vector<std::vector<std::size_t>> held_waypoints;
};

struct Proposal {
  Trajectory trajectory;
  std::size_t seed = 0;  ///< index of the seed it improves
  double seed_score = 0.0;
  double score = 0.0;
};

struct ProposeResult {
  Status status;
  std::vector<Proposal> proposals;  ///< in seed order; seeds that did not improve give none
};

class Planner {
 public:
  /// Computes the robot's disabled collision pairs (seeded, a few tens of milliseconds) and checks the settings
  /// (kInvalidArgument naming the setting).
  static Result<Planner> create(const RobotModel& model, const PlannerSettings& settings = {});

  const RobotModel& model() const;
  const PlannerSettings& settings() const;
  const DisabledPairs& disabledPairs() const;
  std::shared_ptr<const DisabledPairs> sharedDisabledPairs() const;

  /// Checks a scene against this robot and returns it with joint_names in chain order (the start reordered;
  /// any permutation of the chain's joint names is accepted). In order: Scene::validate (ids, NaN, shapes,
  /// duplicate ids, joint count), the object cap (kRequestTooLarge), frame_id == base link (kUnknownFrame),
  /// joint names (kUnknownJoint, kInvalidArgument for a repeated name, kWrongJointCount); with `check_start`,
  /// the start within limits (kStartOutOfLimits) and collision-free (kStartInCollision naming the pair).
  Result<Scene> prepareScene(const Scene& scene, bool check_start) const;

  /// SampleTrajectories: count in 1..max_count (kCountOutOfRange), num_waypoints 0 or 2..max_waypoints, a finite
  /// non-negative time budget (0: default), then prepareScene and the sampler (kGoalUnreachable, kPlanningFailed).
  SampleResult sample(const Scene& scene, const SampleRequest& request) const;

  /// CompleteTrajectory: reorders `path` (joint_names any permutation of the chain's) into chain order, resamples
  /// it to `num_waypoints` when that is not 0, times it from the velocity limits, annotates it and validates it
  /// densely. Path times are ignored.
  CompleteResult complete(const Scene& scene, const Trajectory& path, int num_waypoints) const;

  /// CorrectWaypoint. Checks the scene (prepareScene), the trajectory (chain joints, finite, at least 3 waypoints,
  /// for this scene) and that it is valid in this scene — within the limits and collision-free (kInvalidTrajectory
  /// otherwise: a trajectory planned before an object was added, or edited by hand) — and the targets: interior
  /// waypoints inside the span, each at most once (kIndexOutOfRange, kInvalidArgument); joint positions of the right
  /// size, finite, within the limits and collision-free (kWrongJointCount, kNonFinite, kLimitsViolated, kInCollision);
  /// tool poses reachable (IK seeded with the old waypoint, then seeds scattered around it, keeping the
  /// collision-free solution nearest the old waypoint: kTargetUnreachable, kInCollision). With
  /// request.stop_at_contact such a target (and one out of the limits) moves its waypoint the largest tenth of the
  /// way towards it that passes these checks (found by bisection: the largest when validity ends once along the
  /// way), or stays at its shown waypoint ("held at contact") when not even a tenth does, as long as another target
  /// moves; and when no valid correction reaches the targets (within half the budget), the whole push goes less far:
  /// every target's joint move is scaled to the largest tenth, found by bisection, whose deformation or a narrower
  /// one is valid (each try an eighth of the budget, no replanned segments). The message then begins "stopped at
  /// contact" and says how far each target, and the whole push, went.
  /// Then, until the deadline (the request's time budget, else correct_time_budget; kDeadlineExceeded when it
  /// passes): the minimum-jerk deformation over the span through every target, kept between the shown path
  /// and the targets and within the joint limits (boundedMinimumJerkDeformation); when it collides, the same over
  /// narrower spans around the targets; when those fail too, replanned segments (RRTConnect) through the targets,
  /// smoothed by jerk descent while they stay valid. Whatever is returned passed the dense check and satisfies the
  /// smoothness bound: its jerk norm is at most the shown path's plus the deformation's (kInCollision naming the best
  /// candidate's problem otherwise); the message says when a fallback was used. The result keeps the waypoint count;
  /// its id is the original id + "_c" + the target indices joined by "+", its generator the original's.
  CorrectResult correct(const Scene& scene, const Trajectory& trajectory, const CorrectionRequest& request) const;

  /// Planning for a learned preference (ProposeSettings): each seed trajectory improved under `score`, a score of
  /// whole trajectories (higher is better; e.g. the learner's w . phi, which the planner never sees). Checks the
  /// scene (prepareScene) and the seeds (chain joints, at least 3 waypoints, valid in the scene: kInvalidTrajectory
  /// naming the seed otherwise) and settings.held_waypoints. A proposal is returned for every seed whose optimised path
  /// scores more than min_gain above it within the budget; it is timed, annotated and densely validated like a sampled
  /// trajectory, its id the seed's + "_p", its generator "proposed". Deterministic in (scene, seeds, seed) while the
  /// budget does not run out. `score` is called from the calling thread only.
  ProposeResult propose(const Scene& scene, const std::vector<Trajectory>& seeds, const TrajectoryScore& score,
                        std::uint32_t seed, const ProposeSettings& settings = {}) const;
  /// One target (waypoint `index`), the whole trajectory as the span, the default time budget.
  CorrectResult correct(const Scene& scene, const Trajectory& trajectory, int index,
                        const WaypointTarget& target) const;

 private:
  struct Impl;
  explicit Planner(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace coactive
