#include "coactive_planner/detour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace coactive {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kUprightCosine = 0.999;  ///< an object axis this close to vertical counts as upright

double uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

/// Corners of the shape's bounding box in the world.
std::array<Eigen::Vector3d, 8> boundingCorners(const SceneObject& object) {
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (object.shape.type) {
    case Shape::Type::kBox:
      half = 0.5 * object.shape.dimensions;
      break;
    case Shape::Type::kCylinder:
      half =
          Eigen::Vector3d(object.shape.dimensions.x(), object.shape.dimensions.x(), 0.5 * object.shape.dimensions.y());
      break;
    case Shape::Type::kSphere:
      half = Eigen::Vector3d::Constant(object.shape.dimensions.x());
      break;
  }
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                (i & 4) ? half.z() : -half.z());
    corners[i] = object.pose * local;
  }
  return corners;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Convex hull (counter-clockwise) of a few points (Andrew's monotone chain).
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross2(hull[k - 1] - hull[k - 2], points[i - 1] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double polygonDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  bool inside = hull.size() >= 3;
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if (cross2(b - a, p - a) < 0.0) inside = false;
    distance = std::min(distance, segmentDistance(p, a, b));
  }
  return inside ? 0.0 : distance;
}

/// Distance from the rectangle [u_min, u_max] x {0} (the start-goal segment) to a box in the corridor frame.
double distanceToSegment(const PlanarBox& box, double length) {
  const double du = std::max({0.0, box.u_min - length, -box.u_max});
  const double dv = std::max({0.0, box.v_min, -box.v_max});
  return std::hypot(du, dv);
}

/// The held object's orientation at a via pose: the start's, optionally tilted about a random horizontal axis.
Eigen::Matrix3d viaOrientation(const Eigen::Matrix3d& start, double tilt, std::mt19937& rng) {
  const double axis_angle = uniform(rng, -kPi, kPi);
  const Eigen::Vector3d axis(std::cos(axis_angle), std::sin(axis_angle), 0.0);
  return Eigen::AngleAxisd(tilt, axis).toRotationMatrix() * start;
}

}  // namespace

CorridorFrame::CorridorFrame(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) : origin(start.head<2>()) {
  const Eigen::Vector2d delta = goal.head<2>() - origin;
  length = delta.norm();
  u_axis = length > 1e-9 ? Eigen::Vector2d(delta / length) : Eigen::Vector2d::UnitX();
  v_axis = Eigen::Vector2d(-u_axis.y(), u_axis.x());
}

Eigen::Vector2d CorridorFrame::toPlane(const Eigen::Vector3d& point) const {
  const Eigen::Vector2d d = point.head<2>() - origin;
  return {d.dot(u_axis), d.dot(v_axis)};
}

Eigen::Vector3d CorridorFrame::toWorld(double u, double v, double z) const {
  const Eigen::Vector2d xy = origin + u * u_axis + v * v_axis;
  return {xy.x(), xy.y(), z};
}

PlanarBox footprintBox(const SceneObject& object, const CorridorFrame& frame) {
  PlanarBox box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const bool round =
      object.shape.type == Shape::Type::kSphere ||
      (object.shape.type == Shape::Type::kCylinder && std::abs(object.pose.linear()(2, 2)) >= kUprightCosine);
  if (round) {
    const Eigen::Vector2d c = frame.toPlane(object.pose.translation());
    const double r = object.shape.dimensions.x();
    return {c.x() - r, c.x() + r, c.y() - r, c.y() + r};
  }
  for (const Eigen::Vector3d& corner : boundingCorners(object)) {
    const Eigen::Vector2d uv = frame.toPlane(corner);
    box.u_min = std::min(box.u_min, uv.x());
    box.u_max = std::max(box.u_max, uv.x());
    box.v_min = std::min(box.v_min, uv.y());
    box.v_max = std::max(box.v_max, uv.y());
  }
  return box;
}

double footprintDistance(const SceneObject& object, const Eigen::Vector2d& xy) {
  return ObjectFootprint(object).distance(xy);
}

double shapeTop(const SceneObject& object) {
  return object.pose.translation().z() + object.shape.verticalHalfExtent(object.pose.linear());
}

ObjectFootprint::ObjectFootprint(const SceneObject& object) : top_(shapeTop(object)) {
  const Shape& shape = object.shape;
  const bool upright = std::abs(object.pose.linear()(2, 2)) >= kUprightCosine;
  round_ = shape.type == Shape::Type::kSphere || (shape.type == Shape::Type::kCylinder && upright);
  if (round_) {
    centre_ = object.pose.translation().head<2>();
    radius_ = shape.dimensions.x();
    return;
  }
  std::vector<Eigen::Vector2d> points;
  for (const Eigen::Vector3d& corner : boundingCorners(object)) points.push_back(corner.head<2>());
  hull_ = convexHull(std::move(points));
  centre_ = object.pose.translation().head<2>();
  for (const Eigen::Vector2d& vertex : hull_) radius_ = std::max(radius_, (vertex - centre_).norm());
}

double ObjectFootprint::distance(const Eigen::Vector2d& xy) const {
  if (round_) return std::max(0.0, (xy - centre_).norm() - radius_);
  return polygonDistance(hull_, xy);
}

bool ObjectFootprint::fartherThan(const Eigen::Vector2d& xy, double limit) const {
  // The polygon lies in the circle, so its distance is at least the circle's; the slack covers rounding.
  constexpr double kSlack = 1e-9;
  if (round_ || !(limit >= 0.0)) return false;
  const double reach = radius_ + limit + kSlack;
  return (xy - centre_).squaredNorm() > reach * reach;
}

std::vector<ObjectFootprint> objectFootprints(const Scene& scene) {
  std::vector<ObjectFootprint> footprints;
  footprints.reserve(scene.objects.size());
  for (const SceneObject& object : scene.objects) footprints.emplace_back(object);
  return footprints;
}

double horizontalRadius(const Shape& shape, const Eigen::Vector3d& axis) {
  const double lateral = std::hypot(axis.x(), axis.y());
  switch (shape.type) {
    case Shape::Type::kBox:
      return 0.5 * std::hypot(shape.dimensions.x(), shape.dimensions.y()) + 0.5 * shape.dimensions.z() * lateral;
    case Shape::Type::kCylinder:
      return shape.dimensions.x() + 0.5 * shape.dimensions.y() * lateral;
    case Shape::Type::kSphere:
      return shape.dimensions.x();
  }
  return shape.boundingRadius();
}

double surfaceHeight(const Scene& scene, const Eigen::Vector2d& xy, double radius) {
  return surfaceHeight(objectFootprints(scene), xy, radius);
}

double surfaceHeight(const std::vector<ObjectFootprint>& footprints, const Eigen::Vector2d& xy, double radius) {
  double top = -std::numeric_limits<double>::infinity();
  for (const ObjectFootprint& footprint : footprints) {
    // Skips exactly the objects that cannot raise the maximum.
    if (!(top < footprint.top()) || footprint.fartherThan(xy, radius)) continue;
    if (footprint.distance(xy) <= radius) top = footprint.top();
  }
  return top;
}

std::optional<Detour> sampleDetour(const Scene& scene, const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal,
                                   std::mt19937& rng, const DetourSettings& settings) {
  const CorridorFrame frame(start.translation(), goal.translation());
  Detour detour;
  detour.clearance = uniform(rng, settings.min_clearance, settings.max_clearance);
  detour.tilted = uniform(rng, 0.0, 1.0) < settings.tilt_probability;
  const double tilt = detour.tilted ? uniform(rng, 30.0, 100.0) * kPi / 180.0 : 0.0;
  const Eigen::Matrix3d orientation = viaOrientation(start.linear(), tilt, rng);
  detour.held_radius = horizontalRadius(scene.held.shape, orientation.col(2));
  const double margin = detour.held_radius + detour.clearance;

  std::vector<std::size_t> candidates;
  std::vector<PlanarBox> boxes(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    if (object.is_table) continue;
    if (footprintDistance(object, start.translation().head<2>()) <= 0.0 ||
        footprintDistance(object, goal.translation().head<2>()) <= 0.0) {
      continue;
    }
    boxes[i] = footprintBox(object, frame);
    if (distanceToSegment(boxes[i], frame.length) > settings.corridor_width) continue;
    if (boxes[i].u_max + margin <= 0.0 || boxes[i].u_min - margin >= frame.length) continue;
    candidates.push_back(i);
  }
  if (candidates.empty()) return std::nullopt;

  // Anchors in a random order; the first whose group can be passed within max_offset of the straight line is used.
  std::shuffle(candidates.begin(), candidates.end(), rng);
  const bool with_neighbours = uniform(rng, 0.0, 1.0) < settings.group_probability;
  const bool nearer = uniform(rng, 0.0, 1.0) < settings.nearer_side_probability;
  bool found = false;
  PlanarBox group;
  double v = 0.0;
  for (std::size_t anchor : candidates) {
    // The anchor and, sometimes, the objects whose grown footprint overlaps the anchor's (not transitively: in a
    // cluttered scene a chain of neighbours would span the whole workspace).
    group = boxes[anchor];
    detour.skirted = {anchor};
    if (with_neighbours) {
      for (std::size_t i : candidates) {
        if (i == anchor || !boxes[i].expanded(margin).overlaps(boxes[anchor].expanded(margin))) continue;
        detour.skirted.push_back(i);
        group = {std::min(group.u_min, boxes[i].u_min), std::max(group.u_max, boxes[i].u_max),
                 std::min(group.v_min, boxes[i].v_min), std::max(group.v_max, boxes[i].v_max)};
      }
    }
    const double v_plus = std::max(group.v_max + margin, 0.0);
    const double v_minus = std::min(group.v_min - margin, 0.0);
    const bool plus_nearer = std::abs(v_plus) <= std::abs(v_minus);
    detour.side = (plus_nearer == nearer) ? 1 : -1;
    v = detour.side > 0 ? v_plus : v_minus;
    if (std::abs(v) > settings.max_offset) {  // the far side is out of reach; try the nearer one
      detour.side = -detour.side;
      v = detour.side > 0 ? v_plus : v_minus;
    }
    if (std::abs(v) <= settings.max_offset) {
      found = true;
      break;
    }
  }
  if (!found) return std::nullopt;
  std::sort(detour.skirted.begin(), detour.skirted.end());
  const double u1 = std::clamp(group.u_min - margin, 0.0, frame.length);
  const double u2 = std::clamp(group.u_max + margin, 0.0, frame.length);

  const double band = uniform(rng, 0.0, 1.0);
  if (band < settings.low_probability) {
    detour.height = uniform(rng, 0.02, 0.08);
  } else if (band < settings.low_probability + settings.middle_probability) {
    detour.height = uniform(rng, 0.08, 0.25);
  } else {
    detour.height = uniform(rng, 0.25, 0.45);
  }
  // The via segment is level, above the highest surface along it (and never below the start's or goal's support).
  const double start_bottom = start.translation().z() - scene.held.shape.verticalHalfExtent(start.linear());
  const double goal_bottom = goal.translation().z() - scene.held.shape.verticalHalfExtent(goal.linear());
  double floor = std::min(start_bottom, goal_bottom) - 0.02;
  const int samples = std::max(2, static_cast<int>(std::ceil((u2 - u1) / 0.04)) + 1);
  for (int i = 0; i < samples; ++i) {
    const double u = u1 + (u2 - u1) * i / (samples - 1);
    floor = std::max(floor, surfaceHeight(scene, frame.toWorld(u, v, 0.0).head<2>(), detour.held_radius));
  }
  const double via_z = floor + scene.held.shape.verticalHalfExtent(orientation) + detour.height;

  Eigen::Isometry3d lift = start;
  lift.translation().z() += std::max(0.03, detour.height * uniform(rng, 0.5, 1.0));
  Eigen::Isometry3d approach = goal;
  approach.translation().z() += std::max(0.03, detour.height * uniform(rng, 0.5, 1.0));
  detour.turns_over_goal = uniform(rng, 0.0, 1.0) < settings.turn_over_goal_probability;
  if (detour.turns_over_goal) approach.linear() = orientation;
  Eigen::Isometry3d via1 = Eigen::Isometry3d::Identity();
  via1.linear() = orientation;
  via1.translation() = frame.toWorld(u1, v, via_z);
  Eigen::Isometry3d via2 = via1;
  via2.translation() = frame.toWorld(u2, v, via_z);
  detour.poses = {lift, via1, via2, approach};
  return detour;
}

LowCarry sampleLowCarry(const Scene& scene, const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal,
                        std::mt19937& rng, const LowCarrySettings& settings) {
  const CorridorFrame frame(start.translation(), goal.translation());
  LowCarry carry;
  carry.clearance = uniform(rng, settings.min_clearance, settings.max_clearance);
  carry.bow =
      uniform(rng, 0.0, 1.0) < settings.bow_probability ? uniform(rng, -settings.max_bow, settings.max_bow) : 0.0;
  carry.spacing = settings.spacing;
  carry.held_radius = horizontalRadius(scene.held.shape, start.linear().col(2));
  const double half_height = scene.held.shape.verticalHalfExtent(start.linear());
  const double start_bottom = start.translation().z() - half_height;
  const double goal_bottom = goal.translation().z() - scene.held.shape.verticalHalfExtent(goal.linear());
  const double floor = std::min(start_bottom, goal_bottom) - 0.02;
  // Consecutive poses differ by |du| = length / steps and |dv| <= pi |bow| / steps, so at most `spacing`.
  const double extent = std::hypot(frame.length, kPi * carry.bow);
  const int steps = std::max(2, static_cast<int>(std::ceil(extent / settings.spacing)));
  for (int i = 1; i < steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    Eigen::Vector3d point = frame.toWorld(t * frame.length, carry.bow * std::sin(kPi * t), 0.0);
    const double surface = surfaceHeight(scene, point.head<2>(), carry.held_radius + settings.spacing);
    point.z() = std::max(surface, floor) + carry.clearance + half_height;
    Eigen::Isometry3d pose = start;
    pose.translation() = point;
    carry.poses.push_back(pose);
  }
  return carry;
}

}  // namespace coactive
