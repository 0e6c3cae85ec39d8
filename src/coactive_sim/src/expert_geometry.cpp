#include "coactive_sim/expert_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coactive {
namespace sim {
namespace {

constexpr int kMaxCoverSpheres = 32;

}  // namespace

Aabb worldAabb(const Shape& shape, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d extent = shape.worldHalfExtents(pose.rotation());
  const Eigen::Vector3d centre = pose.translation();
  return {centre - extent, centre + extent};
}

double pointShapeDistance(const Eigen::Vector3d& p, const Shape& shape, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d local = pose.inverse() * p;
  switch (shape.type) {
    case Shape::Type::kBox:
      return (local.cwiseAbs() - 0.5 * shape.dimensions).cwiseMax(0.0).norm();
    case Shape::Type::kCylinder: {
      const double radial = std::max(0.0, std::hypot(local.x(), local.y()) - shape.dimensions.x());
      const double axial = std::max(0.0, std::abs(local.z()) - 0.5 * shape.dimensions.y());
      return std::hypot(radial, axial);
    }
    case Shape::Type::kSphere:
      return std::max(0.0, local.norm() - shape.dimensions.x());
  }
  return 0.0;
}

std::vector<Sphere> sphereCover(const Shape& shape, const Eigen::Isometry3d& pose) {
  if (shape.type == Shape::Type::kSphere) return {{pose.translation(), shape.dimensions.x()}};
  int axis = 2;
  double length = 0.0;
  double cross_half = 0.0;
  if (shape.type == Shape::Type::kBox) {
    shape.dimensions.maxCoeff(&axis);
    length = shape.dimensions[axis];
    const double a = shape.dimensions[(axis + 1) % 3];
    const double b = shape.dimensions[(axis + 2) % 3];
    cross_half = 0.5 * std::hypot(a, b);
  } else {
    const double radius = shape.dimensions.x();
    length = shape.dimensions.y();
    cross_half = radius;
    if (length < 2.0 * radius) return {{pose.translation(), std::hypot(radius, 0.5 * length)}};
  }
  cross_half = std::max(cross_half, 1e-6);
  const int count = std::clamp(static_cast<int>(std::ceil(length / (2.0 * cross_half))), 1, kMaxCoverSpheres);
  const double half_slice = 0.5 * length / count;
  const double radius = std::hypot(cross_half, half_slice);
  std::vector<Sphere> cover;
  cover.reserve(count);
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    local[axis] = -0.5 * length + (2 * i + 1) * half_slice;
    cover.push_back({pose * local, radius});
  }
  return cover;
}

double coverClearance(const std::vector<Sphere>& cover, const Shape& shape, const Eigen::Isometry3d& pose) {
  double best = std::numeric_limits<double>::infinity();
  for (const Sphere& s : cover) {
    best = std::min(best, std::max(0.0, pointShapeDistance(s.centre, shape, pose) - s.radius));
  }
  return best;
}

bool footprintsOverlap(const Aabb& a, const Aabb& b, double margin) {
  return a.min.x() - margin <= b.max.x() && b.min.x() <= a.max.x() + margin && a.min.y() - margin <= b.max.y() &&
         b.min.y() <= a.max.y() + margin;
}

bool insideFootprint(const Eigen::Vector3d& p, const Aabb& box) {
  return p.x() >= box.min.x() && p.x() <= box.max.x() && p.y() >= box.min.y() && p.y() <= box.max.y();
}

double tiltFromVertical(const Eigen::Matrix3d& rotation) { return std::acos(std::clamp(rotation(2, 2), -1.0, 1.0)); }

}  // namespace sim
}  // namespace coactive
