#pragma once
// The sampler's strategies behind one small interface. A generator proposes one joint path for a task from a
// seeded random generator; the sampler resamples, validates densely, removes near-duplicates and annotates.
// ROS-free. Thread safety: generators are immutable; generate() may run concurrently on different workspaces.

#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/joint_space_planner.h"
#include "coactive_planner/path_tools.h"
#include "coactive_planner/robot_model.h"

namespace coactive {

/// What a generator may read about the task; built once per request and shared read-only by all threads.
struct PlanningTask {
  const RobotModel* model = nullptr;
  const Scene* scene = nullptr;                                    ///< joint_names in chain order
  Eigen::VectorXd start;                                           ///< chain order, collision-free, within limits
  Eigen::Isometry3d start_object = Eigen::Isometry3d::Identity();  ///< held object's pose at the start
  Eigen::Isometry3d goal_tool = Eigen::Isometry3d::Identity();     ///< scene.goal * grasp^-1
  std::vector<Eigen::VectorXd> goals;  ///< distinct collision-free IK solutions of goal_tool, at least one
  double resolution = 0.03;            ///< dense collision-check step (max joint step, rad)
  IkSettings path_ik;                  ///< IK while following a tool path (seeded by the previous step)
  IkSettings goal_ik;                  ///< IK of single poses (via points, the goal)
  std::uint64_t max_checks_per_plan = 20000;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Mutable per-thread state: a copy of the task's collision world and an OMPL planner on it.
struct GeneratorWorkspace {
  explicit GeneratorWorkspace(const CollisionWorld& base, double resolution)
      : world(base), planner(&world, resolution) {}
  GeneratorWorkspace(const GeneratorWorkspace&) = delete;
  GeneratorWorkspace& operator=(const GeneratorWorkspace&) = delete;

  CollisionWorld world;
  JointSpacePlanner planner;
};

class TrajectoryGenerator {
 public:
  virtual ~TrajectoryGenerator() = default;
  /// Short name stored in Trajectory::generator, e.g. "rrt_connect".
  virtual const std::string& name() const = 0;
  /// A joint path from task.start to a configuration whose tool pose is task.goal_tool, or nullopt when this
  /// attempt failed. Deterministic in (task, rng). The sampler resamples and validates the path afterwards.
  virtual std::optional<JointPath> generate(const PlanningTask& task, GeneratorWorkspace& workspace,
                                            std::mt19937& rng) const = 0;
};

/// The built-in generators:
///  - "rrt_connect": OMPL RRTConnect (BiRRT) to one of the goal IK solutions, lightly shortcut;
///  - "rrt": OMPL RRT with goal bias between the start and goal lifted 10 cm (straight moves to and from them),
///    not smoothed (wandering paths);
///  - "via_upright": a tool path (IK step by step) that lifts the object, passes a via pose sampled between
///    start and goal, above or beside a scene object, and lowers it onto the goal, the object's orientation
///    interpolated between start and goal (upright when both are) with a random yaw at the via pose;
///  - "via_tilted": the same with the object tilted 50-110 degrees about a random horizontal axis at the via;
///  - "via_rrt": RRTConnect through a configuration that puts the object at a sampled via point (axis upright or
///    tilted, yaw free), each half lightly shortcut.
///  - "via_around": a tool path around a group of scene objects near the start-goal corridor (sampleDetour and
///  planViaAround
///    in detour.h): lift, two via points beside the group with a sampled clearance, at a sampled height above the
///    surface below (low, middle or high), object upright (tilted in a fifth of the samples), then lower onto the
///    goal; objects far from the corridor push nothing, so skirting an object beside the corridor keeps the path
///    at least the clearance away from it;
///  - "via_low": a tool path that stays just above the surfaces below (sampleLowCarry), straight or bowed sideways,
///    object upright;
///  - "optimized": a seed from via_around, via_low, via_upright or rrt_connect, resampled to 30 waypoints and
///    optimised by STOMP under geometric costs (clearance from objects, height above the surface below, tilt of the
///    held object, footprints of objects below, length, smoothness) whose weights are drawn per candidate, some
///    switched off (path_optimizer.h).
/// The via-pose generators follow the tool path with damped least-squares IK whose null space drifts towards a
/// random posture, so one tool path can become different arm motions.
/// Returns nullptr for an unknown name.
/// Generators use only geometry (shapes, poses, tables as support surfaces, start and goal), never object
/// attributes.
std::unique_ptr<TrajectoryGenerator> makeGenerator(const std::string& name);
const std::vector<std::string>& builtinGeneratorNames();

}  // namespace coactive
