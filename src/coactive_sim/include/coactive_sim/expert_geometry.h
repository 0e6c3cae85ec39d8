#pragma once
// The simulated expert's own geometry: closed-form point-to-primitive distances, world-aligned boxes, and a
// sphere cover of the held object. Written for the simulated users only, independently of the learner's features.
// All functions are pure and thread-safe.

#include <Eigen/Geometry>
#include <vector>

#include "coactive_core/scene.h"

namespace coactive {
namespace sim {

/// World-axis-aligned bounding box.
struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// Tight world-aligned box of `shape` placed at `pose` (exact for boxes, spheres and cylinders).
Aabb worldAabb(const Shape& shape, const Eigen::Isometry3d& pose);

/// Euclidean distance from world point `p` to the solid `shape` at `pose` in metres; 0 inside the solid.
double pointShapeDistance(const Eigen::Vector3d& p, const Shape& shape, const Eigen::Isometry3d& pose);

struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Spheres whose union contains `shape` at `pose`: centres along the shape's longest axis, each sphere covering
/// one slice (a conservative stand-in for the held object when measuring clearances; overestimates by at most
/// the cross-section's half diagonal).
std::vector<Sphere> sphereCover(const Shape& shape, const Eigen::Isometry3d& pose);

/// Clearance in metres between a sphere cover and a solid: min over spheres of max(0, distance(centre) - radius).
double coverClearance(const std::vector<Sphere>& cover, const Shape& shape, const Eigen::Isometry3d& pose);

/// True when the xy rectangles of `a` (grown by `margin` metres on every side) and `b` overlap.
bool footprintsOverlap(const Aabb& a, const Aabb& b, double margin);

/// True when the xy point `p` lies inside the xy rectangle of `box`.
bool insideFootprint(const Eigen::Vector3d& p, const Aabb& box);

/// Angle in radians between the local +z axis of `rotation` and the world +z axis, in [0, pi].
double tiltFromVertical(const Eigen::Matrix3d& rotation);

}  // namespace sim
}  // namespace coactive
