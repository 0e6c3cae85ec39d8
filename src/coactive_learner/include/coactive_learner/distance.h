#pragma once
// Distances between placed primitive shapes for the features: exact closed forms where they exist, FCL otherwise.
//
// Closed forms (all exact):
//  - a sphere against any shape: point-to-shape distance minus the radius;
//  - two vertical prisms (a box with one local axis vertical, a cylinder with a vertical axis): both are a 2-D
//    footprint times a z interval, so distance^2 = footprint distance^2 + z-gap^2 (disc/rectangle footprints);
//  - a shape whose lowest (highest) point lies above (below) a vertical prism's top (bottom) face and inside its
//    footprint: the distance is the vertical gap, since the prism lies entirely beyond the face's plane.
// Everything else goes to FCL's GJK. "Vertical" means within kVerticalTolerance of the world z axis in
// cosine (about 4.5e-5 rad; the footprint error this allows is below 1e-5 m for shapes under 0.2 m).

#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "coactive_core/scene.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}  // namespace fcl

namespace coactive {

constexpr double kVerticalTolerance = 1e-9;

/// A horizontal footprint: a disc (half_u = radius, half_v unused) or a rectangle with unit axes u, v.
struct Footprint {
  enum class Type { kDisc, kRectangle };
  Type type = Type::kDisc;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d u = Eigen::Vector2d::UnitX();
  Eigen::Vector2d v = Eigen::Vector2d::UnitY();
  double half_u = 0.0;
  double half_v = 0.0;

  bool contains(const Eigen::Vector2d& p) const;
  /// Closest point of the footprint (a filled region) to p.
  Eigen::Vector2d closestPoint(const Eigen::Vector2d& p) const;
};

/// A shape at a pose with the data the distance queries need. Cheap to build and to move (no allocation);
/// addGeometry() adds an FCL geometry object, needed by fclDistance() and reused by gjkDistance().
struct PlacedShape {
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double bounding_radius = 0.0;
  double z_min = 0.0;  ///< world vertical extent
  double z_max = 0.0;
  /// Radius of a disc about the centre that contains the shape's horizontal projection.
  double horizontal_radius = 0.0;
  bool vertical_prism = false;  ///< footprint is valid
  Footprint footprint;
  std::shared_ptr<const fcl::CollisionGeometry<double>> geometry;  ///< FCL shape of `shape`; may be null

  static PlacedShape place(const Shape& shape, const Eigen::Isometry3d& pose);
  /// Moves the shape to a new pose, keeping its FCL geometry.
  void setPose(const Eigen::Isometry3d& pose);
  /// Creates the FCL geometry for this shape (shared by copies).
  void addGeometry();
  Eigen::Vector3d center() const { return pose.translation(); }
  /// Point of the shape with the smallest (direction -1) or largest (+1) world z; the centre of that face or
  /// edge when the extreme set is not a single point.
  Eigen::Vector3d verticalSupport(int direction) const;
  /// Closest point of the (solid) shape to p.
  Eigen::Vector3d closestPoint(const Eigen::Vector3d& p) const;
  /// Highest z at which the vertical line through (x, y) meets the shape, if it does.
  std::optional<double> topAlongVertical(double x, double y) const;
};

/// Minimum distance (0 when touching or overlapping) and the vector from a's closest point to b's.
struct ShapeDistance {
  double distance = 0.0;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
};

/// Lower bound from the bounding spheres, never above the true distance.
double boundingSphereLowerBound(const PlacedShape& a, const PlacedShape& b);

/// Tighter lower bound: the distance between the vertical prisms that enclose the shapes (a vertical prism's own
/// footprint, else the disc of horizontal_radius, times the exact z extent). Exact when both are vertical prisms.
double enclosingPrismLowerBound(const PlacedShape& a, const PlacedShape& b);

/// The exact distance if one of the closed forms above applies.
std::optional<ShapeDistance> closedFormDistance(const PlacedShape& a, const PlacedShape& b);

/// FCL's generic distance query (fcl::distance, libccd GJK); both shapes must have geometry (addGeometry()).
/// The straightforward reference. Overlap gives distance 0 and a zero vector.
ShapeDistance fclDistance(const PlacedShape& a, const PlacedShape& b);

/// FCL's GJK narrow phase called directly (GJKSolver_indep, no geometry objects needed), warm-started from
/// `guess` (a search direction; UnitX when unknown), which is updated for the next call on a nearby pose.
ShapeDistance gjkDistance(const PlacedShape& a, const PlacedShape& b, Eigen::Vector3d* guess);

/// The closed form when one applies, else gjkDistance (with `guess` when given).
ShapeDistance shapeDistance(const PlacedShape& a, const PlacedShape& b, Eigen::Vector3d* guess = nullptr);

}  // namespace coactive
