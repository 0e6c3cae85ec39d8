#pragma once
// Geometry of the carries that go around scene objects or stay close to the surface below, and the tool paths of the
// "via_around" and "via_low" generators (trajectory_generator.h) that follow them. It reads only shapes and poses
// (tables as support surfaces), never object attributes, so the same rules apply to every task. ROS-free; pure
// functions, safe to call concurrently.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <random>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_planner/trajectory_generator.h"

namespace coactive {

/// Horizontal frame of a carry: origin at the start's (x, y), u towards the goal's, v = z x u.
struct CorridorFrame {
  CorridorFrame(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

  Eigen::Vector2d toPlane(const Eigen::Vector3d& point) const;  ///< (u, v) of a world point
  Eigen::Vector3d toWorld(double u, double v, double z) const;  ///< world point at (u, v) and height z

  Eigen::Vector2d origin;
  Eigen::Vector2d u_axis;
  Eigen::Vector2d v_axis;
  double length = 0.0;  ///< horizontal start-goal distance
};

/// Axis-aligned rectangle in a corridor frame.
struct PlanarBox {
  double u_min = 0.0;
  double u_max = 0.0;
  double v_min = 0.0;
  double v_max = 0.0;

  PlanarBox expanded(double margin) const { return {u_min - margin, u_max + margin, v_min - margin, v_max + margin}; }
  bool overlaps(const PlanarBox& other) const {
    return u_min <= other.u_max && other.u_min <= u_max && v_min <= other.v_max && other.v_min <= v_max;
  }
  bool contains(const Eigen::Vector2d& uv) const {
    return uv.x() >= u_min && uv.x() <= u_max && uv.y() >= v_min && uv.y() <= v_max;
  }
};

/// Bounding rectangle, in `frame`, of the horizontal projection of the object's shape (its bounding box corners).
PlanarBox footprintBox(const SceneObject& object, const CorridorFrame& frame);

/// Horizontal distance from (x, y) to the object's footprint (0 inside): exact for boxes and for spheres and
/// cylinders standing upright; otherwise to the projected outline of the shape's bounding box (a superset).
double footprintDistance(const SceneObject& object, const Eigen::Vector2d& xy);

/// World z of the object's top.
double shapeTop(const SceneObject& object);

/// An object's footprint and top computed once, for many queries: distance() returns exactly what
/// footprintDistance returns for the object, top() what shapeTop returns.
class ObjectFootprint {
 public:
  explicit ObjectFootprint(const SceneObject& object);
  double distance(const Eigen::Vector2d& xy) const;
  /// A cheap bound: true only when distance(xy) > `limit` for certain (false: unknown).
  bool fartherThan(const Eigen::Vector2d& xy, double limit) const;
  double top() const { return top_; }

 private:
  bool round_ = false;                 ///< a circle (sphere, upright cylinder) rather than a convex polygon
  Eigen::Vector2d centre_;             ///< of the circle; the object's (x, y) for a polygon
  double radius_ = 0.0;                ///< of the circle; for a polygon, of a circle about centre_ containing it
  std::vector<Eigen::Vector2d> hull_;  ///< counter-clockwise outline of the bounding box's projection
  double top_ = 0.0;
};

/// The footprints of every scene object, in scene order.
std::vector<ObjectFootprint> objectFootprints(const Scene& scene);

/// Radius of the vertical cylinder about the shape's centre that contains it for any rotation about its own z axis,
/// when that axis points along `axis` (unit, world).
double horizontalRadius(const Shape& shape, const Eigen::Vector3d& axis);

/// Highest top among the scene objects (tables included) whose footprint comes within `radius` of (x, y);
/// -infinity when none does.
double surfaceHeight(const Scene& scene, const Eigen::Vector2d& xy, double radius);
/// The same from the scene's footprints (objectFootprints), for repeated queries.
double surfaceHeight(const std::vector<ObjectFootprint>& footprints, const Eigen::Vector2d& xy, double radius);

/// A carry around a group of scene objects: the held object is lifted, moved to the first via point beside the
/// group, along its side to the second, and lowered onto the goal. Both via points and the straight segment between
/// them keep the held object's centre outside the group's footprint rectangle (in the corridor frame) grown by
/// held_radius + clearance, so the held object keeps at least `clearance` from every skirted footprint there.
/// The lift and approach segments keep that only when the start and goal themselves are that far from the group.
struct Detour {
  std::vector<Eigen::Isometry3d> poses;  ///< held object's centre: lift, via 1, via 2, approach
  std::vector<std::size_t> skirted;      ///< indices into scene.objects
  double clearance = 0.0;                ///< m between the held object's and the skirted objects' footprints
  double held_radius = 0.0;              ///< horizontalRadius of the held object at the via poses
  int side = 1;                          ///< +1: the group is passed on its +v side, -1: on its -v side
  double height = 0.0;                   ///< m from the held object's bottom to the surface below at the via points
  bool tilted = false;                   ///< the via poses tilt the object (else upright as start and goal allow)
  /// The approach pose keeps the via orientation: the object turns to the goal's orientation on the way down to the
  /// goal (else it turns on the way from the via segment to the approach pose).
  bool turns_over_goal = false;
};

struct DetourSettings {
  double min_clearance = 0.05;     ///< m, sampled uniformly up to max_clearance
  double max_clearance = 0.35;     ///< m
  double corridor_width = 0.6;     ///< m: objects whose footprint is farther from the start-goal segment are ignored
  double group_probability = 0.3;  ///< skirt the anchor object's direct neighbours with it
  double max_offset = 0.45;        ///< m: farthest the via segment may lie from the straight start-goal line
  double tilt_probability = 0.2;   ///< tilt the object 30-100 degrees at the via poses
  double nearer_side_probability = 0.7;     ///< pass the group on the side nearer the straight line
  double turn_over_goal_probability = 0.5;  ///< Detour::turns_over_goal
  /// Heights of the held object's bottom above the surface below at the via points, sampled from one of three
  /// bands with these probabilities: low (2-8 cm), middle (8-25 cm), high (25-45 cm).
  double low_probability = 0.4;
  double middle_probability = 0.35;
};

/// Samples a detour for a carry from `start` to `goal` (held object's centre poses) in `scene`. One object near the
/// corridor is the anchor; with group_probability the objects whose grown footprint overlaps the anchor's are skirted
/// with it. Anchors are tried in a random order until the group can be passed within max_offset of the straight
/// line. Tables and the objects whose footprint holds the start or the goal (a receptacle) are never skirted; the
/// via segment passes over other objects at the sampled height. nullopt when no object near the corridor can be
/// skirted.
std::optional<Detour> sampleDetour(const Scene& scene, const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal,
                                   std::mt19937& rng, const DetourSettings& settings = {});

/// A carry that follows the surfaces below closely: poses every `spacing` along the straight start-goal line,
/// bowed sideways by `bow` * sin(pi t), with the held object's bottom `clearance` above the highest surface within
/// its horizontal radius + `spacing` (so it rises over an object one step before reaching it).
struct LowCarry {
  std::vector<Eigen::Isometry3d> poses;  ///< held object's centre, start and goal excluded
  double clearance = 0.0;
  double bow = 0.0;  ///< m, lateral offset at the middle (along v)
  double spacing = 0.0;
  double held_radius = 0.0;
};

struct LowCarrySettings {
  double min_clearance = 0.015;
  double max_clearance = 0.05;
  double spacing = 0.04;
  double bow_probability = 0.6;  ///< else the straight line
  double max_bow = 0.25;
};

LowCarry sampleLowCarry(const Scene& scene, const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal,
                        std::mt19937& rng, const LowCarrySettings& settings = {});

/// What "via_around" does for one random draw: the joint path (nullopt when no object is near the corridor or IK
/// cannot follow the tool path) and the detour it follows. The generator returns exactly this path.
struct DetourPlan {
  JointPath path;
  Detour detour;
};
std::optional<DetourPlan> planViaAround(const PlanningTask& task, std::mt19937& rng);

/// What "via_low" does for one random draw (see planViaAround).
struct LowCarryPlan {
  JointPath path;
  LowCarry carry;
};
std::optional<LowCarryPlan> planViaLow(const PlanningTask& task, std::mt19937& rng);

}  // namespace coactive
