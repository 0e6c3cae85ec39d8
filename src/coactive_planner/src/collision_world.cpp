#include "coactive_planner/collision_world.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "coactive_core/fcl_shapes.h"

namespace coactive {

namespace {

Shape shrink(const Shape& shape, double margin) {
  Shape shrunk = shape;
  auto reduce = [](double size, double amount) { return std::max(size - amount, 0.5 * size); };
  switch (shape.type) {
    case Shape::Type::kBox:
      for (int i = 0; i < 3; ++i) shrunk.dimensions[i] = reduce(shape.dimensions[i], 2.0 * margin);
      break;
    case Shape::Type::kCylinder:
      shrunk.dimensions.x() = reduce(shape.dimensions.x(), margin);
      shrunk.dimensions.y() = reduce(shape.dimensions.y(), 2.0 * margin);
      break;
    case Shape::Type::kSphere:
      shrunk.dimensions.x() = reduce(shape.dimensions.x(), margin);
      break;
  }
  return shrunk;
}

fcl::CollisionRequestd makeRequest() {
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  request.enable_contact = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;  // several times faster than GST_INDEP on cylinders here
  return request;
}

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, const fcl::CollisionRequestd& request) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

std::unique_ptr<fcl::CollisionObjectd> makeObject(const Shape& shape, const Eigen::Isometry3d& pose) {
  auto object = std::make_unique<fcl::CollisionObjectd>(fclGeometry(shape), pose);
  object->computeAABB();
  return object;
}

/// A robot collision element: its mesh's shared BVH model, or its primitive.
std::unique_ptr<fcl::CollisionObjectd> makeObject(const RobotCollisionGeometry& geometry,
                                                  const Eigen::Isometry3d& pose) {
  if (!geometry.mesh) return makeObject(geometry.shape, pose);
  auto object = std::make_unique<fcl::CollisionObjectd>(geometry.mesh->geometry, pose);
  object->computeAABB();
  return object;
}

enum class BodyKind { kMoving, kHeld, kStatic, kObject };

/// The exact solid of a primitive's bound, for separating-axis tests (a mesh has none).
enum class Solid { kNone, kBox, kCylinder, kSphere };

/// Cheap conservative bounds that let most non-colliding pairs skip GJK: every shape lies inside a capsule
/// (segment + radius) and boxes also keep their exact extents.
struct Bound {
  Eigen::Vector3d local_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d local_b = Eigen::Vector3d::Zero();
  double radius = 0.0;  ///< of the capsule; a cylinder's or sphere's own radius
  bool is_box = false;
  Solid solid = Solid::kNone;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  ///< a box's half sizes; z: a cylinder's half length
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();

  void place(const Eigen::Isometry3d& transform) {
    pose = transform;
    a = transform * local_a;
    b = transform * local_b;
  }
};

Bound makeBound(const Shape& shape) {
  Bound bound;
  switch (shape.type) {
    case Shape::Type::kBox: {
      bound.is_box = true;
      bound.solid = Solid::kBox;
      bound.half = 0.5 * shape.dimensions;
      int axis = 0;
      shape.dimensions.maxCoeff(&axis);
      const int i = (axis + 1) % 3;
      const int j = (axis + 2) % 3;
      bound.local_a[axis] = -bound.half[axis];
      bound.local_b[axis] = bound.half[axis];
      bound.radius = std::hypot(bound.half[i], bound.half[j]);
      break;
    }
    case Shape::Type::kCylinder:
      bound.solid = Solid::kCylinder;
      bound.local_a.z() = -0.5 * shape.dimensions.y();
      bound.local_b.z() = 0.5 * shape.dimensions.y();
      bound.half.z() = 0.5 * shape.dimensions.y();
      bound.radius = shape.dimensions.x();
      break;
    case Shape::Type::kSphere:
      bound.solid = Solid::kSphere;
      bound.radius = shape.dimensions.x();
      break;
  }
  return bound;
}

/// A mesh element's bound: the sphere around its vertices.
Bound makeBound(const RobotCollisionGeometry& geometry) {
  if (!geometry.mesh) return makeBound(geometry.shape);
  Bound bound;
  bound.local_a = geometry.mesh->centre;
  bound.local_b = geometry.mesh->centre;
  bound.radius = geometry.mesh->radius;
  return bound;
}

/// Parameters (s, t) of the closest points p1 + s (q1 - p1) and p2 + t (q2 - p2) of segments [p1, q1] and [p2, q2]
/// (clamped to the segments).
Eigen::Vector2d closestParameters(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                                  const Eigen::Vector3d& q2) {
  constexpr double kEpsilon = 1e-12;
  const Eigen::Vector3d d1 = q1 - p1;
  const Eigen::Vector3d d2 = q2 - p2;
  const Eigen::Vector3d r = p1 - p2;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a <= kEpsilon && e <= kEpsilon) return {s, t};
  if (a <= kEpsilon) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEpsilon) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denominator = a * e - b * b;
      s = denominator > kEpsilon ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {s, t};
}

/// Distance between segments [p1, q1] and [p2, q2] (closest points by clamped parameters).
double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                       const Eigen::Vector3d& q2) {
  const Eigen::Vector2d st = closestParameters(p1, q1, p2, q2);
  return ((p1 + (q1 - p1) * st[0]) - (p2 + (q2 - p2) * st[1])).norm();
}

/// True when the capsule of `capsule` lies entirely outside the box `box` along one of the box's axes.
bool capsuleOutsideBox(const Bound& capsule, const Bound& box) {
  const Eigen::Isometry3d inverse = box.pose.inverse();
  const Eigen::Vector3d a = inverse * capsule.a;
  const Eigen::Vector3d b = inverse * capsule.b;
  for (int i = 0; i < 3; ++i) {
    if (std::min(a[i], b[i]) - capsule.radius > box.half[i] || std::max(a[i], b[i]) + capsule.radius < -box.half[i]) {
      return true;
    }
  }
  return false;
}

/// fcl::AABB::overlap without the call into the shared library (it dominates the broad phase otherwise).
/// Without short-circuits: the comparisons are cheaper than the mispredicted branches between them.
inline bool overlap(const fcl::AABBd& a, const fcl::AABBd& b) {
  return (a.min_.x() <= b.max_.x()) & (b.min_.x() <= a.max_.x()) & (a.min_.y() <= b.max_.y()) &
         (b.min_.y() <= a.max_.y()) & (a.min_.z() <= b.max_.z()) & (b.min_.z() <= a.max_.z());
}

/// Half the width of the solid's projection onto the unit direction n (the solid is centred at its pose).
double extent(const Bound& bound, const Eigen::Vector3d& n) {
  const auto axes = bound.pose.linear();
  switch (bound.solid) {
    case Solid::kBox:
      return bound.half.x() * std::abs(axes.col(0).dot(n)) + bound.half.y() * std::abs(axes.col(1).dot(n)) +
             bound.half.z() * std::abs(axes.col(2).dot(n));
    case Solid::kCylinder: {
      const double along = std::abs(axes.col(2).dot(n));
      return bound.half.z() * along + bound.radius * std::sqrt(std::max(0.0, 1.0 - along * along));
    }
    case Solid::kSphere:
      return bound.radius;
    case Solid::kNone:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

/// True when the solids' projections onto `axis` are more than kMargin apart. The margin (far above rounding
/// here, and above the tolerances of libccd's MPR, which reports a contact only when its portal holds the origin
/// of the Minkowski difference) makes such a pair one that FCL's narrow phase reports as free.
bool separatedAlong(const Bound& x, const Bound& y, const Eigen::Vector3d& axis) {
  constexpr double kMargin = 1e-4;  // m
  const double length = axis.norm();
  if (!(length > 1e-9)) return false;
  const Eigen::Vector3d n = axis / length;
  const double gap = std::abs((y.pose.translation() - x.pose.translation()).dot(n)) - extent(x, n) - extent(y, n);
  return gap > kMargin;
}

/// Separating-axis tests on the exact primitives (the capsules overestimate cylinder ends and box edges): the
/// direction between the capsule cores' closest points, the solids' own axes, and their cross products.
bool solidsSeparated(const Bound& x, const Bound& y) {
  if (x.solid == Solid::kNone || y.solid == Solid::kNone) return false;
  const Eigen::Vector2d st = closestParameters(x.a, x.b, y.a, y.b);
  if (separatedAlong(x, y, (y.a + (y.b - y.a) * st[1]) - (x.a + (x.b - x.a) * st[0]))) return true;
  auto axesOf = [](const Bound& bound, Eigen::Vector3d* axes) {
    if (bound.solid == Solid::kSphere) return 0;
    if (bound.solid == Solid::kCylinder) {
      axes[0] = bound.pose.linear().col(2);
      return 1;
    }
    for (int i = 0; i < 3; ++i) axes[i] = bound.pose.linear().col(i);
    return 3;
  };
  Eigen::Vector3d x_axes[3], y_axes[3];
  const int nx = axesOf(x, x_axes);
  const int ny = axesOf(y, y_axes);
  for (int i = 0; i < nx; ++i) {
    if (separatedAlong(x, y, x_axes[i])) return true;
  }
  for (int j = 0; j < ny; ++j) {
    if (separatedAlong(x, y, y_axes[j])) return true;
  }
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      if (separatedAlong(x, y, x_axes[i].cross(y_axes[j]))) return true;
    }
  }
  return false;
}

/// True when the pair certainly does not collide: capsule and box bounds, then separating axes of the solids.
bool separated(const Bound& x, const Bound& y) {
  if (segmentDistance(x.a, x.b, y.a, y.b) > x.radius + y.radius) return true;
  if (y.is_box && capsuleOutsideBox(x, y)) return true;
  if (x.is_box && capsuleOutsideBox(y, x)) return true;
  return solidsSeparated(x, y);
}

}  // namespace

const char* disabledReasonName(DisabledReason reason) {
  switch (reason) {
    case DisabledReason::kAdjacent:
      return "adjacent";
    case DisabledReason::kRigid:
      return "rigid";
    case DisabledReason::kDefault:
      return "default";
    case DisabledReason::kAlways:
      return "always";
  }
  return "unknown";
}

DisabledPairs DisabledPairs::compute(const RobotModel& model, const CollisionSettings& settings) {
  const auto& moving = model.movingGeometry();
  const auto& moving_joint = model.movingGeometryJoint();
  const auto& fixed = model.staticGeometry();
  DisabledPairs pairs;
  pairs.num_moving_ = static_cast<int>(moving.size());
  pairs.num_static_ = static_cast<int>(fixed.size());
  pairs.moving_.assign(moving.size() * moving.size(), 0);
  pairs.static_.assign(moving.size() * fixed.size(), 0);

  struct Candidate {
    int moving;
    int other;
    bool other_is_static;
    int hits = 0;
  };
  std::vector<Candidate> candidates;
  auto disable = [&](int a, int b, bool is_static, DisabledReason reason) {
    if (is_static) {
      pairs.static_[a * pairs.num_static_ + b] = 1;
    } else {
      pairs.moving_[a * pairs.num_moving_ + b] = 1;
      pairs.moving_[b * pairs.num_moving_ + a] = 1;
    }
    pairs.entries_.push_back({a, b, is_static, reason});
  };
  for (int a = 0; a < pairs.num_moving_; ++a) {
    for (int b = a + 1; b < pairs.num_moving_; ++b) {
      if (model.ignoreCollision(moving[a].link, moving[b].link)) {
        disable(a, b, false, DisabledReason::kAdjacent);
      } else if (moving_joint[a] == moving_joint[b]) {
        disable(a, b, false, DisabledReason::kRigid);
      } else {
        candidates.push_back({a, b, false});
      }
    }
    for (int s = 0; s < pairs.num_static_; ++s) {
      if (model.ignoreCollision(moving[a].link, fixed[s].link)) {
        disable(a, s, true, DisabledReason::kAdjacent);
      } else {
        candidates.push_back({a, s, true});
      }
    }
  }

  std::vector<std::unique_ptr<fcl::CollisionObjectd>> moving_objects;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> static_objects;
  for (const auto& geometry : moving) moving_objects.push_back(makeObject(geometry.shape, geometry.origin));
  for (const auto& geometry : fixed) static_objects.push_back(makeObject(geometry.shape, geometry.origin));
  const fcl::CollisionRequestd request = makeRequest();
  std::vector<Eigen::Isometry3d> frames;
  auto place = [&](const Eigen::VectorXd& q) {
    model.forwardKinematics(q, &frames);
    for (std::size_t k = 0; k < moving.size(); ++k) {
      moving_objects[k]->setTransform(frames[moving_joint[k]] * moving[k].origin);
      moving_objects[k]->computeAABB();
    }
  };
  auto hit = [&](const Candidate& c) {
    const fcl::CollisionObjectd& other = c.other_is_static ? *static_objects[c.other] : *moving_objects[c.other];
    return collide(*moving_objects[c.moving], other, request);
  };

  place(model.clampToLimits(Eigen::VectorXd::Zero(model.dof())));
  std::vector<Candidate> remaining;
  for (const Candidate& c : candidates) {
    if (hit(c)) {
      disable(c.moving, c.other, c.other_is_static, DisabledReason::kDefault);
    } else {
      remaining.push_back(c);
    }
  }
  std::mt19937 rng(settings.disabled_pair_seed);
  const int samples = std::max(0, settings.disabled_pair_samples);
  for (int i = 0; i < samples; ++i) {
    place(model.randomConfiguration(rng));
    for (Candidate& c : remaining) c.hits += hit(c) ? 1 : 0;
  }
  for (const Candidate& c : remaining) {
    if (samples > 0 && c.hits >= settings.always_colliding_fraction * samples) {
      disable(c.moving, c.other, c.other_is_static, DisabledReason::kAlways);
    }
  }
  return pairs;
}

std::vector<std::string> DisabledPairs::describe(const RobotModel& model) const {
  std::vector<std::string> lines;
  for (const Entry& entry : entries_) {
    const std::string& a = model.movingGeometry()[entry.moving].link;
    const std::string& b =
        entry.other_is_static ? model.staticGeometry()[entry.other].link : model.movingGeometry()[entry.other].link;
    lines.push_back(a + " " + b + ": " + disabledReasonName(entry.reason));
  }
  return lines;
}

struct CollisionWorld::Impl {
  struct Body {
    BodyKind kind;
    int index;  ///< into the model's moving/static geometry or the scene's objects
    std::string name;
    int frame = -1;  ///< chain frame index for moving bodies, dof for the held object (tool frame)
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    std::unique_ptr<fcl::CollisionObjectd> object;  ///< its geometry; its transform and box are the initial ones
    Bound bound;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< where the body is now (robot bodies move per check)
    fcl::AABBd box = fcl::AABBd();                           ///< world box at `pose`
    bool bound_placed = true;  ///< whether `bound` is at `pose` (placed on first use, most checks never need it)

    /// Moves the body. The box is what fcl::CollisionObject::computeAABB gives (the same expressions), without
    /// moving the FCL object: the narrow phase takes geometry and pose (fcl::collide's overload for them).
    void place(const Eigen::Isometry3d& new_pose) {
      pose = new_pose;
      const fcl::CollisionGeometryd& geometry = *object->collisionGeometry();
      if (pose.linear().isIdentity()) {
        box = fcl::translate(geometry.aabb_local, pose.translation());
      } else {
        const Eigen::Vector3d center = pose * geometry.aabb_center;
        const Eigen::Vector3d delta = Eigen::Vector3d::Constant(geometry.aabb_radius);
        box.min_ = center - delta;
        box.max_ = center + delta;
      }
      bound_placed = false;
    }
    const Bound& placedBound() {
      if (!bound_placed) {
        bound.place(pose);
        bound_placed = true;
      }
      return bound;
    }
    bool collides(const Body& other, const fcl::CollisionRequestd& request) const {
      fcl::CollisionResultd result;
      fcl::collide(object->collisionGeometry().get(), pose, other.object->collisionGeometry().get(), other.pose,
                   request, result);
      return result.isCollision();
    }
  };
  std::vector<Body> bodies;  ///< moving first, then the held object, then the environment
  int num_moving = 0;
  int held = -1;                                ///< body index of the held object, -1 without
  std::vector<std::pair<int, int>> self_pairs;  ///< moving-moving pairs to check
  std::vector<int> held_pairs;                  ///< moving bodies the held object is checked against
  /// Broad phase over the environment (static robot primitives and scene objects): their fixed world boxes,
  /// culled first against the box around the whole arm, then against each arm body's box.
  std::vector<int> environment;
  std::vector<fcl::AABBd> environment_boxes;
  std::vector<int> candidates;  ///< scratch: environment entries overlapping the arm's box
  fcl::CollisionRequestd request = makeRequest();
  std::vector<Eigen::Isometry3d> frames;
};

CollisionWorld::CollisionWorld(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled,
                               const CollisionSettings& settings)
    : model_(&model), disabled_(std::move(disabled)), settings_(settings) {
  build();
}

CollisionWorld::CollisionWorld(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled,
                               const Scene& scene, const CollisionSettings& settings)
    : model_(&model), disabled_(std::move(disabled)), settings_(settings), scene_(std::make_shared<Scene>(scene)) {
  build();
}

CollisionWorld::CollisionWorld(const CollisionWorld& other)
    : model_(other.model_), disabled_(other.disabled_), settings_(other.settings_), scene_(other.scene_) {
  build();
  held_enabled_ = other.held_enabled_;
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::build() {
  impl_ = std::make_unique<Impl>();
  Impl& impl = *impl_;
  const RobotModel& model = *model_;
  const int dof = model.dof();
  std::vector<Eigen::Isometry3d> frames;
  const Eigen::VectorXd zero = model.clampToLimits(Eigen::VectorXd::Zero(dof));
  model.forwardKinematics(zero, &frames);
  tip_offset_ = frames.back().inverse() * model.toolPose(zero);

  const auto& moving = model.movingGeometry();
  for (std::size_t k = 0; k < moving.size(); ++k) {
    Impl::Body body{BodyKind::kMoving,        static_cast<int>(k),
                    "link:" + moving[k].link, model.movingGeometryJoint()[k],
                    moving[k].origin,         nullptr,
                    makeBound(moving[k])};
    body.object = makeObject(moving[k], frames[body.frame] * body.origin);
    impl.bodies.push_back(std::move(body));
  }
  impl.num_moving = static_cast<int>(moving.size());
  for (int a = 0; a < impl.num_moving; ++a) {
    for (int b = a + 1; b < impl.num_moving; ++b) {
      if (!disabled_->movingPair(a, b)) impl.self_pairs.push_back({a, b});
    }
  }
  has_held_ = false;
  if (scene_) {
    has_held_ = true;
    const Shape held_shape = shrink(scene_->held.shape, settings_.held_object_margin);
    Impl::Body body{
        BodyKind::kHeld,      0, "held:" + scene_->held.name, dof, tip_offset_ * scene_->held.grasp, nullptr,
        makeBound(held_shape)};
    body.object = makeObject(held_shape, frames.back() * body.origin);
    impl.held = static_cast<int>(impl.bodies.size());
    impl.bodies.push_back(std::move(body));
    for (int k = 0; k < impl.num_moving; ++k) {
      if (impl.bodies[k].frame != dof - 1) impl.held_pairs.push_back(k);
    }
  }
  held_enabled_ = has_held_;
  const auto& fixed = model.staticGeometry();
  for (std::size_t s = 0; s < fixed.size(); ++s) {
    Impl::Body body{BodyKind::kStatic, static_cast<int>(s), "link:" + fixed[s].link, -1, fixed[s].origin,
                    nullptr,           makeBound(fixed[s])};
    body.object = makeObject(fixed[s], fixed[s].origin);
    impl.bodies.push_back(std::move(body));
  }
  if (scene_) {
    for (std::size_t i = 0; i < scene_->objects.size(); ++i) {
      const SceneObject& object = scene_->objects[i];
      Impl::Body body{BodyKind::kObject, static_cast<int>(i),    "object:" + object.id, -1, object.pose,
                      nullptr,           makeBound(object.shape)};
      body.object = makeObject(object.shape, object.pose);
      impl.bodies.push_back(std::move(body));
    }
  }
  for (std::size_t i = 0; i < impl.bodies.size(); ++i) {
    Impl::Body& body = impl.bodies[i];
    body.pose = body.object->getTransform();
    body.box = body.object->getAABB();
    body.bound.place(body.pose);
    if (body.kind == BodyKind::kStatic || body.kind == BodyKind::kObject) {
      impl.environment.push_back(static_cast<int>(i));
      impl.environment_boxes.push_back(body.object->getAABB());
    }
  }
}

// flatten: the body placements and bound tests inline (same arithmetic).
__attribute__((flatten)) bool CollisionWorld::inCollision(const Eigen::VectorXd& q, Contact* contact) {
  ++checks_;
  Impl& impl = *impl_;
  model_->forwardKinematics(q, &impl.frames);
  for (int k = 0; k < impl.num_moving; ++k) {
    Impl::Body& body = impl.bodies[k];
    body.place(impl.frames[body.frame] * body.origin);
  }
  const bool held = held_enabled_ && impl.held >= 0;
  if (held) {
    Impl::Body& body = impl.bodies[impl.held];
    body.place(impl.frames.back() * body.origin);
  }
  auto report = [&](const Impl::Body& a, const Impl::Body& b) {
    if (contact) *contact = {a.name, b.name};
    return true;
  };

  const int robot_bodies = held ? impl.held + 1 : impl.num_moving;
  if (robot_bodies > 0) {
    fcl::AABBd arm = impl.bodies[0].box;
    for (int k = 1; k < robot_bodies; ++k) {  // fcl::AABB::operator+=, inline
      arm.min_ = arm.min_.cwiseMin(impl.bodies[k].box.min_);
      arm.max_ = arm.max_.cwiseMax(impl.bodies[k].box.max_);
    }
    impl.candidates.clear();
    for (std::size_t i = 0; i < impl.environment.size(); ++i) {
      if (overlap(arm, impl.environment_boxes[i])) impl.candidates.push_back(static_cast<int>(i));
    }
    for (int k = 0; k < robot_bodies && !impl.candidates.empty(); ++k) {
      Impl::Body& body = impl.bodies[k];
      for (int i : impl.candidates) {
        if (!overlap(body.box, impl.environment_boxes[i])) continue;
        Impl::Body& other = impl.bodies[impl.environment[i]];
        if (body.kind == BodyKind::kMoving && other.kind == BodyKind::kStatic &&
            disabled_->staticPair(body.index, other.index)) {
          continue;
        }
        if (separated(body.placedBound(), other.placedBound())) continue;
        if (body.collides(other, impl.request)) return report(body, other);
      }
    }
  }
  auto pairCollides = [&](Impl::Body& a, Impl::Body& b) {
    if (!overlap(a.box, b.box) || separated(a.placedBound(), b.placedBound())) return false;
    return a.collides(b, impl.request);
  };
  for (const auto& pair : impl.self_pairs) {
    if (pairCollides(impl.bodies[pair.first], impl.bodies[pair.second])) {
      return report(impl.bodies[pair.first], impl.bodies[pair.second]);
    }
  }
  if (held) {
    Impl::Body& held_body = impl.bodies[impl.held];
    for (int k : impl.held_pairs) {
      if (pairCollides(held_body, impl.bodies[k])) return report(held_body, impl.bodies[k]);
    }
  }
  return false;
}

const std::vector<Eigen::Isometry3d>& CollisionWorld::lastFrames() const { return impl_->frames; }

bool CollisionWorld::segmentInCollision(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
                                        Contact* contact, Eigen::VectorXd* where) {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / std::max(resolution, 1e-6))));
  Eigen::VectorXd q(a.size());
  for (int i = 1; i <= steps; ++i) {
    q = a + (b - a) * (static_cast<double>(i) / steps);
    if (inCollision(q, contact)) {
      if (where) *where = q;
      return true;
    }
  }
  return false;
}

}  // namespace coactive
