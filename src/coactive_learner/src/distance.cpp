#include "coactive_learner/distance.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "coactive_core/fcl_shapes.h"

namespace coactive {
namespace {

constexpr double kTiny = 1e-12;
// GJK stops when an iteration improves the distance by less than this (m); FCL's default is 1e-6.
constexpr double kGjkTolerance = 1e-5;

struct Distance2d {
  double distance;
  Eigen::Vector2d vector;  // from a's closest point to b's
};

Distance2d fromGap(const Eigen::Vector2d& w, double radius_sum_to_remove) {
  const double length = w.norm();
  const double d = length - radius_sum_to_remove;
  if (d <= 0.0 || length <= 0.0) return {0.0, Eigen::Vector2d::Zero()};
  return {d, w * (d / length)};
}

std::array<Eigen::Vector2d, 4> corners(const Footprint& f) {
  const Eigen::Vector2d a = f.half_u * f.u;
  const Eigen::Vector2d b = f.half_v * f.v;
  return {f.center + a + b, f.center + a - b, f.center - a + b, f.center - a - b};
}

double projectedRadius(const Footprint& f, const Eigen::Vector2d& n) {
  return f.half_u * std::abs(f.u.dot(n)) + f.half_v * std::abs(f.v.dot(n));
}

bool rectanglesOverlap(const Footprint& a, const Footprint& b) {
  const Eigen::Vector2d between = b.center - a.center;
  for (const Eigen::Vector2d& n : {a.u, a.v, b.u, b.v}) {
    if (std::abs(between.dot(n)) > projectedRadius(a, n) + projectedRadius(b, n)) return false;
  }
  return true;
}

Distance2d footprintDistance(const Footprint& a, const Footprint& b) {
  using T = Footprint::Type;
  if (a.type == T::kDisc && b.type == T::kDisc) return fromGap(b.center - a.center, a.half_u + b.half_u);
  if (a.type == T::kDisc) return fromGap(b.closestPoint(a.center) - a.center, a.half_u);
  if (b.type == T::kDisc) return fromGap(b.center - a.closestPoint(b.center), b.half_u);
  if (rectanglesOverlap(a, b)) return {0.0, Eigen::Vector2d::Zero()};
  // Disjoint convex polygons: the closest pair always involves a vertex of one of them.
  Distance2d best{std::numeric_limits<double>::infinity(), Eigen::Vector2d::Zero()};
  for (const Eigen::Vector2d& p : corners(a)) {
    const Eigen::Vector2d w = b.closestPoint(p) - p;
    const double d = w.norm();
    if (d < best.distance) best = {d, w};
  }
  for (const Eigen::Vector2d& p : corners(b)) {
    const Eigen::Vector2d w = p - a.closestPoint(p);
    const double d = w.norm();
    if (d < best.distance) best = {d, w};
  }
  return best;
}

ShapeDistance fromGap3(const Eigen::Vector3d& w, double radius) {
  const double length = w.norm();
  const double d = length - radius;
  if (d <= 0.0 || length <= 0.0) return {};
  return {d, w * (d / length)};
}

// a lies entirely above the plane z = face_z (direction +1) or below it (-1) and its extreme point toward the
// face is inside the prism's footprint: the gap along z is then the exact distance.
std::optional<ShapeDistance> faceGap(const PlacedShape& other, const PlacedShape& prism, bool other_is_a) {
  const Eigen::Vector3d low = other.verticalSupport(-1);
  if (low.z() >= prism.z_max && prism.footprint.contains(low.head<2>())) {
    const double d = low.z() - prism.z_max;
    return ShapeDistance{d, Eigen::Vector3d(0, 0, other_is_a ? -d : d)};
  }
  const Eigen::Vector3d high = other.verticalSupport(+1);
  if (high.z() <= prism.z_min && prism.footprint.contains(high.head<2>())) {
    const double d = prism.z_min - high.z();
    return ShapeDistance{d, Eigen::Vector3d(0, 0, other_is_a ? d : -d)};
  }
  return std::nullopt;
}

std::optional<std::pair<double, double>> slab(double origin, double direction, double half) {
  if (std::abs(direction) < kTiny) {
    if (std::abs(origin) > half) return std::nullopt;
    return std::make_pair(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  }
  double t1 = (-half - origin) / direction;
  double t2 = (half - origin) / direction;
  if (t1 > t2) std::swap(t1, t2);
  return std::make_pair(t1, t2);
}

}  // namespace

bool Footprint::contains(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - center;
  if (type == Type::kDisc) return d.squaredNorm() <= half_u * half_u;
  return std::abs(d.dot(u)) <= half_u && std::abs(d.dot(v)) <= half_v;
}

Eigen::Vector2d Footprint::closestPoint(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - center;
  if (type == Type::kDisc) {
    const double n = d.norm();
    return n <= half_u ? p : Eigen::Vector2d(center + d * (half_u / n));
  }
  return center + std::clamp(d.dot(u), -half_u, half_u) * u + std::clamp(d.dot(v), -half_v, half_v) * v;
}

PlacedShape PlacedShape::place(const Shape& shape, const Eigen::Isometry3d& pose) {
  PlacedShape placed;
  placed.shape = shape;
  placed.bounding_radius = shape.boundingRadius();
  placed.setPose(pose);
  return placed;
}

void PlacedShape::setPose(const Eigen::Isometry3d& new_pose) {
  pose = new_pose;
  const Eigen::Matrix3d r = pose.linear();
  const double half = shape.verticalHalfExtent(r);
  z_min = pose.translation().z() - half;
  z_max = pose.translation().z() + half;
  vertical_prism = false;
  const Eigen::Vector2d center = pose.translation().head<2>();
  switch (shape.type) {
    case Shape::Type::kBox:
      horizontal_radius = 0.0;
      for (int i = 0; i < 3; ++i) horizontal_radius += 0.5 * shape.dimensions[i] * r.col(i).head<2>().norm();
      break;
    case Shape::Type::kCylinder:
      horizontal_radius = 0.5 * shape.dimensions.y() * r.col(2).head<2>().norm() + shape.dimensions.x();
      break;
    case Shape::Type::kSphere:
      horizontal_radius = shape.dimensions.x();
      break;
  }
  if (shape.type == Shape::Type::kCylinder) {
    if (std::abs(r(2, 2)) >= 1.0 - kVerticalTolerance) {
      vertical_prism = true;
      footprint.type = Footprint::Type::kDisc;
      footprint.center = center;
      footprint.half_u = shape.dimensions.x();
      footprint.half_v = shape.dimensions.x();
    }
  } else if (shape.type == Shape::Type::kBox) {
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(r(2, axis)) < 1.0 - kVerticalTolerance) continue;
      const int i = (axis + 1) % 3;
      const int j = (axis + 2) % 3;
      vertical_prism = true;
      footprint.type = Footprint::Type::kRectangle;
      footprint.center = center;
      footprint.u = r.col(i).head<2>().normalized();
      footprint.v = r.col(j).head<2>().normalized();
      footprint.half_u = 0.5 * shape.dimensions[i];
      footprint.half_v = 0.5 * shape.dimensions[j];
      break;
    }
  }
}

void PlacedShape::addGeometry() { geometry = fclGeometry(shape); }

Eigen::Vector3d PlacedShape::verticalSupport(int direction) const {
  const Eigen::Vector3d n(0, 0, direction > 0 ? 1.0 : -1.0);
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d c = pose.translation();
  switch (shape.type) {
    case Shape::Type::kBox: {
      const Eigen::Vector3d local = r.transpose() * n;
      Eigen::Vector3d corner;
      for (int i = 0; i < 3; ++i) {
        corner[i] = std::abs(local[i]) < kTiny ? 0.0 : std::copysign(0.5 * shape.dimensions[i], local[i]);
      }
      return c + r * corner;
    }
    case Shape::Type::kCylinder: {
      const Eigen::Vector3d axis = r.col(2);
      const double along = axis.dot(n);
      Eigen::Vector3d point = c;
      if (std::abs(along) >= kTiny) point += std::copysign(0.5 * shape.dimensions.y(), along) * axis;
      const Eigen::Vector3d radial = n - along * axis;
      const double radial_norm = radial.norm();
      if (radial_norm >= kTiny) point += (shape.dimensions.x() / radial_norm) * radial;
      return point;
    }
    case Shape::Type::kSphere:
      return c + shape.dimensions.x() * n;
  }
  return c;
}

Eigen::Vector3d PlacedShape::closestPoint(const Eigen::Vector3d& p) const {
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d c = pose.translation();
  switch (shape.type) {
    case Shape::Type::kBox: {
      const Eigen::Vector3d half = 0.5 * shape.dimensions;
      const Eigen::Vector3d local = (r.transpose() * (p - c)).cwiseMax(-half).cwiseMin(half);
      return c + r * local;
    }
    case Shape::Type::kCylinder: {
      Eigen::Vector3d local = r.transpose() * (p - c);
      const double radial = local.head<2>().norm();
      if (radial > shape.dimensions.x()) local.head<2>() *= shape.dimensions.x() / radial;
      const double half = 0.5 * shape.dimensions.y();
      local.z() = std::clamp(local.z(), -half, half);
      return c + r * local;
    }
    case Shape::Type::kSphere: {
      const Eigen::Vector3d w = p - c;
      const double n = w.norm();
      return n <= shape.dimensions.x() ? p : Eigen::Vector3d(c + w * (shape.dimensions.x() / n));
    }
  }
  return c;
}

std::optional<double> PlacedShape::topAlongVertical(double x, double y) const {
  const Eigen::Vector3d c = pose.translation();
  if (shape.type == Shape::Type::kSphere) {
    const double rr = shape.dimensions.x() * shape.dimensions.x();
    const double dd = (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y());
    if (dd > rr) return std::nullopt;
    return c.z() + std::sqrt(rr - dd);
  }
  const Eigen::Matrix3d rt = pose.linear().transpose();
  const Eigen::Vector3d origin = rt * (Eigen::Vector3d(x, y, 0.0) - c);
  const Eigen::Vector3d direction = rt.col(2);
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  auto intersect = [&](const std::optional<std::pair<double, double>>& range) {
    if (!range) return false;
    lo = std::max(lo, range->first);
    hi = std::min(hi, range->second);
    return lo <= hi;
  };
  if (shape.type == Shape::Type::kBox) {
    for (int i = 0; i < 3; ++i) {
      if (!intersect(slab(origin[i], direction[i], 0.5 * shape.dimensions[i]))) return std::nullopt;
    }
    return hi;
  }
  const double radius = shape.dimensions.x();
  const double qa = direction.head<2>().squaredNorm();
  const double qb = 2.0 * origin.head<2>().dot(direction.head<2>());
  const double qc = origin.head<2>().squaredNorm() - radius * radius;
  if (qa < kTiny) {
    if (qc > 0.0) return std::nullopt;
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return std::nullopt;
    const double root = std::sqrt(disc);
    if (!intersect(std::make_pair((-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)))) return std::nullopt;
  }
  if (!intersect(slab(origin.z(), direction.z(), 0.5 * shape.dimensions.y()))) return std::nullopt;
  return hi;
}

double boundingSphereLowerBound(const PlacedShape& a, const PlacedShape& b) {
  return (a.center() - b.center()).norm() - a.bounding_radius - b.bounding_radius;
}

double enclosingPrismLowerBound(const PlacedShape& a, const PlacedShape& b) {
  auto enclosing = [](const PlacedShape& p) {
    if (p.vertical_prism) return p.footprint;
    Footprint disc;
    disc.center = p.pose.translation().head<2>();
    disc.half_u = disc.half_v = p.horizontal_radius;
    return disc;
  };
  const double flat = footprintDistance(enclosing(a), enclosing(b)).distance;
  const double dz = std::max({0.0, b.z_min - a.z_max, a.z_min - b.z_max});
  return std::hypot(flat, dz);
}

std::optional<ShapeDistance> closedFormDistance(const PlacedShape& a, const PlacedShape& b) {
  if (a.shape.type == Shape::Type::kSphere) {
    return fromGap3(b.closestPoint(a.center()) - a.center(), a.shape.dimensions.x());
  }
  if (b.shape.type == Shape::Type::kSphere) {
    return fromGap3(b.center() - a.closestPoint(b.center()), b.shape.dimensions.x());
  }
  if (a.vertical_prism && b.vertical_prism) {
    const Distance2d flat = footprintDistance(a.footprint, b.footprint);
    double dz = 0.0;
    if (a.z_max < b.z_min) {
      dz = b.z_min - a.z_max;
    } else if (b.z_max < a.z_min) {
      dz = b.z_max - a.z_min;
    }
    return ShapeDistance{std::hypot(flat.distance, dz), Eigen::Vector3d(flat.vector.x(), flat.vector.y(), dz)};
  }
  if (b.vertical_prism) {
    if (auto gap = faceGap(a, b, true)) return gap;
  }
  if (a.vertical_prism) {
    if (auto gap = faceGap(b, a, false)) return gap;
  }
  return std::nullopt;
}

ShapeDistance fclDistance(const PlacedShape& a, const PlacedShape& b) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  const double d = fcl::distance(a.geometry.get(), a.pose, b.geometry.get(), b.pose, request, result);
  if (!(d > 0.0)) return {};
  return {d, result.nearest_points[1] - result.nearest_points[0]};
}

namespace {

template <typename ShapeA, typename ShapeB>
ShapeDistance gjk(const ShapeA& a, const Eigen::Isometry3d& pa, const ShapeB& b, const Eigen::Isometry3d& pb,
                  Eigen::Vector3d* guess) {
  fcl::detail::GJKSolver_indep<double> solver;
  solver.enable_cached_guess = true;
  solver.gjk_tolerance = kGjkTolerance;
  solver.cached_guess = *guess;
  double d = 0.0;
  Eigen::Vector3d p1, p2;
  const bool separated = solver.shapeDistance(a, pa, b, pb, &d, &p1, &p2);
  *guess = solver.cached_guess;
  if (!separated || !(d > 0.0)) return {};
  return {d, p2 - p1};
}

// Calls f with the FCL shape of p: its stored geometry when it has one, else a temporary.
template <typename F>
ShapeDistance withFclShape(const PlacedShape& p, F&& f) {
  const Eigen::Vector3d& dims = p.shape.dimensions;
  switch (p.shape.type) {
    case Shape::Type::kBox:
      return p.geometry ? f(static_cast<const fcl::Boxd&>(*p.geometry)) : f(fcl::Boxd(dims.x(), dims.y(), dims.z()));
    case Shape::Type::kCylinder:
      return p.geometry ? f(static_cast<const fcl::Cylinderd&>(*p.geometry)) : f(fcl::Cylinderd(dims.x(), dims.y()));
    case Shape::Type::kSphere:
      return p.geometry ? f(static_cast<const fcl::Sphered&>(*p.geometry)) : f(fcl::Sphered(dims.x()));
  }
  return {};
}

}  // namespace

ShapeDistance gjkDistance(const PlacedShape& a, const PlacedShape& b, Eigen::Vector3d* guess) {
  return withFclShape(a, [&](const auto& shape_a) {
    return withFclShape(b, [&](const auto& shape_b) { return gjk(shape_a, a.pose, shape_b, b.pose, guess); });
  });
}

ShapeDistance shapeDistance(const PlacedShape& a, const PlacedShape& b, Eigen::Vector3d* guess) {
  if (auto exact = closedFormDistance(a, b)) return *exact;
  Eigen::Vector3d local_guess = Eigen::Vector3d::UnitX();
  return gjkDistance(a, b, guess ? guess : &local_guess);
}

}  // namespace coactive
