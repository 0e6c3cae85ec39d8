#pragma once
// Trajectory optimisation of a joint path under costs, STOMP-style (Kalakrishnan et al., "STOMP: Stochastic
// Trajectory Optimization for Motion Planning", ICRA 2011), and the geometric costs of the "optimized" generator.
//
// Why STOMP and not CHOMP: the costs here (clearance from primitives, height above the surface below, tilt,
// footprints, and later a learned score of whole trajectories) are cheap to evaluate but not smooth, and several have
// no useful gradient (inside a footprint the overlap is flat); STOMP needs costs only, no gradients, and its
// smooth noise keeps every update smooth. Each iteration draws `rollouts` noisy copies of the path (noise with
// covariance R^-1, R = A^T A for the second-difference matrix A of the interior waypoints, so perturbations are
// smooth and vanish at the fixed start and goal), weighs them per waypoint by exp(-h * normalised cost), and moves
// the path by the weighted noise, smoothed by R^-1 (columns scaled to a peak of 1). An update is kept only when it
// lowers the total cost and passes `accept` (e.g. a dense collision check); otherwise the noise shrinks. The best
// path seen is returned, so the result never costs more than the seed. Deterministic in (seed path, rng).
//
// Thread safety: pure functions of their arguments; the cost and accept callbacks are called from the calling
// thread only.

#include <Eigen/Geometry>
#include <functional>
#include <random>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_planner/path_tools.h"
#include "coactive_planner/robot_model.h"

namespace coactive {

/// Cost of every waypoint of a joint path (same length as the path); the path's cost is their sum.
using WaypointCosts = std::function<Eigen::VectorXd(const JointPath& path)>;
/// Whether an improved path may replace the current one (e.g. collision-free at the dense resolution).
using PathAcceptance = std::function<bool(const JointPath& path)>;

struct StompSettings {
  int iterations = 12;
  int rollouts = 8;
  /// rad: standard deviation of the smooth noise at its peak, per joint. Large on purpose: with 0.04-0.08 rad the
  /// search stalls in the seed's local minimum (on the checkout fixture 10% lower cost instead of 50%).
  double noise = 0.2;
  double noise_decay = 0.93;  ///< noise multiplier per iteration
  double sensitivity = 10.0;  ///< h of the exp(-h * normalised cost) weights
  /// Path indices of interior waypoints that stay as they are, like the start and goal (e.g. where a person pushed
  /// the arm): the noise is conditioned on being zero there, so it stays smooth around them. Others are ignored.
  std::vector<std::size_t> held_waypoints = {};
};

struct StompResult {
  JointPath path;
  double seed_cost = 0.0;
  double cost = 0.0;  ///< of `path`; at most seed_cost
  int accepted_updates = 0;
};

/// Optimises the interior waypoints of `seed` (first, last and settings.held_waypoints stay); waypoints are clamped
/// into the joint limits.
/// `seed` needs at least three waypoints (else it is returned unchanged).
StompResult stompOptimize(const JointPath& seed, const RobotModel& model, const WaypointCosts& costs,
                          const PathAcceptance& accept, std::mt19937& rng, const StompSettings& settings = {});

/// Weights of the geometric costs people commonly care about; each a function of the motion and the scene's
/// geometry only (shapes, poses, which objects are tables), never of object attributes. 0 switches a cost off.
struct GeometricCostWeights {
  double clearance = 0.0;         ///< sum over non-table objects of max(0, margin - distance)^2
  double clearance_margin = 0.1;  ///< m between the held object's bounding sphere and an object's shape
  double height = 0.0;            ///< max(0, height above the surface below - height_target)^2
  double height_target = 0.08;    ///< m from the held object's bottom to the highest surface below it
  /// 1 - cos angle between the held object's axis and its axis at the start, farther than approach_radius from the
  /// goal (near the goal the object turns to its goal orientation). Not squared: squared, a 30 degree tilt cost
  /// 0.02 and STOMP's noise tipped held objects over freely.
  double tilt = 0.0;
  double overhang = 0.0;         ///< sum over non-table objects below of (held radius + margin - footprint distance)^2
  double approach = 0.0;         ///< squared horizontal step of the held object within approach_radius of the goal
  double approach_radius = 0.2;  ///< m
  double joint_margin = 0.0;     ///< sum over joints of max(0, 0.1 - distance to the nearer limit / range)^2
  /// The arm's posture: max(0, e - posture_elevation)^2 + max(0, b)^2, e the upper arm's elevation above horizontal
  /// (shoulder -> elbow, the model's arm points) [rad], b how far the wrist is behind the shoulder along the base
  /// frame's +x, over the arm's reach [1]. sample() leaves it off: drawn like the other optional costs (on with
  /// probability 0.7, weight 2-50, posture_elevation 20-60 degrees) the tasks with a candidate the expert labels 4 or
  /// more fell from 47 to 43 of 51 (results/eval/analysis.md), so it is there for callers that ask for it.
  double posture = 0.0;
  double posture_elevation = 0.6;  ///< rad
  double length = 0.0;             ///< squared joint step to the next waypoint
  double smoothness = 0.0;         ///< squared second difference of the joint path
  double collision = 1e3;          ///< per waypoint in collision (the callback's judgement)

  /// Random weights for one candidate: each of clearance, height, overhang and approach is on with probability 0.7,
  /// with a log-uniform weight; margins and targets uniform; tilt, joint margin, length and smoothness always on,
  /// log-uniform (tilt over a wide range: 1-30). Tilt is always on because the seeds are upright or turn once: with
  /// it off, the noise alone tipped the object and such candidates span no trade-off anyone asked for.
  static GeometricCostWeights sample(std::mt19937& rng);
};

/// The geometric costs of `weights` for paths of `model`'s chain in `scene`, the held object at the tool's grasp.
/// `in_collision` judges a waypoint's configuration (e.g. CollisionWorld::inCollision).
/// The scene's geometry is read once, when the costs are made; `model` and `scene` must outlive them.
WaypointCosts geometricCosts(const RobotModel& model, const Scene& scene, const GeometricCostWeights& weights,
                             std::function<bool(const Eigen::VectorXd&)> in_collision);
/// The same costs with `world.inCollision` judging every waypoint (world.model()'s chain): each waypoint's forward
/// kinematics is evaluated once, for the check and the held object's pose, and the costs are exactly those of the
/// overload above. `world` must outlive the costs, which move it and so must not run concurrently with other uses.
WaypointCosts geometricCosts(const Scene& scene, const GeometricCostWeights& weights, CollisionWorld& world);

/// Distance from a point (scene frame) to an object's shape (0 inside): exact for boxes, spheres and cylinders.
double pointToShapeDistance(const SceneObject& object, const Eigen::Vector3d& point);
/// The same for a point already in the shape's frame.
double localShapeDistance(const Shape& shape, const Eigen::Vector3d& point);

}  // namespace coactive
