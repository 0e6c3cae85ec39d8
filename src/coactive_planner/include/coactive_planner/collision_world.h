#pragma once
// FCL collision world of one task: the arm's moving primitives, the rest of the robot as static obstacles, the
// held object attached to the tool frame and the scene objects. Robot-vs-environment goes through a broad phase
// (the world boxes of the environment culled against the box of the whole arm, then against each arm body's box;
// for the ~30 bodies of a scene this flat two-level culling costs a fraction of FCL's dynamic AABB tree queries),
// then conservative capsule/box bounds, then FCL's narrow phase (libccd GJK). ROS-free. Thread safety: a CollisionWorld
// is NOT thread-safe (a check moves its FCL objects); copy it, one copy per thread (copies share nothing mutable).
// DisabledPairs is immutable and may be shared freely.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_planner/robot_model.h"

namespace coactive {

struct CollisionSettings {
  /// Contact tolerance of the held object: its collision shape is shrunk by this much on every face (sizes
  /// never below half the true size), so the object resting on the table (or any surface) at the start or
  /// goal placement does not count as a collision, while an overlap deeper than this does. Metres.
  double held_object_margin = 0.01;
  /// Disabled-pair computation (like MoveIt's setup assistant): seeded random configurations tested.
  int disabled_pair_samples = 500;
  /// A pair colliding in at least this fraction of the samples is treated as always in contact.
  double always_colliding_fraction = 0.95;
  std::uint32_t disabled_pair_seed = 1;
};

/// Why a pair of robot primitives is never checked.
enum class DisabledReason {
  kAdjacent,  ///< the links are the same rigid body or neighbours across one joint (RobotModel::ignoreCollision)
  kRigid,     ///< both move with the same chain frame, so their relative pose never changes
  kDefault,   ///< in contact at the zero configuration (clamped into the limits)
  kAlways,    ///< in contact in nearly all sampled configurations
};
const char* disabledReasonName(DisabledReason reason);

/// The robot's self-collision filter: which pairs of robot primitives are never checked. Moving primitives are
/// indexed as in RobotModel::movingGeometry(), static ones as in RobotModel::staticGeometry(). Pairs of two
/// static primitives are never checked at all. Computed once per robot model.
class DisabledPairs {
 public:
  struct Entry {
    int moving = 0;
    int other = 0;  ///< moving or static index, see other_is_static
    bool other_is_static = false;
    DisabledReason reason = DisabledReason::kAdjacent;
  };

  /// Applies the rules of DisabledReason in order: adjacent, rigid, zero configuration, then
  /// `settings.disabled_pair_samples` seeded random configurations.
  static DisabledPairs compute(const RobotModel& model, const CollisionSettings& settings);

  bool movingPair(int a, int b) const { return moving_[a * num_moving_ + b] != 0; }
  bool staticPair(int moving, int static_index) const { return static_[moving * num_static_ + static_index] != 0; }
  const std::vector<Entry>& entries() const { return entries_; }
  /// One line per disabled pair, "link_a link_b: reason", for logs.
  std::vector<std::string> describe(const RobotModel& model) const;

 private:
  int num_moving_ = 0;
  int num_static_ = 0;
  std::vector<char> moving_;  ///< num_moving x num_moving, symmetric
  std::vector<char> static_;  ///< num_moving x num_static
  std::vector<Entry> entries_;
};

/// The two bodies of a detected contact, named "link:<urdf link>", "object:<scene object id>" or
/// "held:<held object name>".
struct Contact {
  std::string body_a;
  std::string body_b;
};

class CollisionWorld {
 public:
  /// The robot alone (no scene objects, no held object). `disabled` must come from the same model.
  CollisionWorld(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled,
                 const CollisionSettings& settings = {});
  /// The robot in a task: adds the scene objects and attaches the held object at `scene.held.grasp`. The held
  /// object is never checked against primitives that move with the last chain frame (the gripper holding it).
  /// The scene must be valid (Scene::validate) and in the chain's base frame.
  CollisionWorld(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled, const Scene& scene,
                 const CollisionSettings& settings = {});
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld&) = delete;
  ~CollisionWorld();

  /// True when configuration `q` (chain order) collides; fills `contact` with the first pair found.
  bool inCollision(const Eigen::VectorXd& q, Contact* contact = nullptr);
  /// Checks the straight joint-space segment from `a` to `b` at configurations spaced at most `resolution`
  /// (max joint step, rad) apart, `a` excluded and `b` included. Returns true on the first colliding one,
  /// filling `contact` and `where` (that configuration).
  bool segmentInCollision(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
                          Contact* contact = nullptr, Eigen::VectorXd* where = nullptr);
  /// Chain frames (RobotModel::forwardKinematics) of the configuration last passed to inCollision, also from
  /// inside segmentInCollision; empty before the first check.
  const std::vector<Eigen::Isometry3d>& lastFrames() const;
  /// Enables or disables the held object (e.g. to check the bare arm).
  void setHeldObjectEnabled(bool enabled) { held_enabled_ = enabled && has_held_; }

  /// Number of configurations checked (inCollision calls, also those inside segment checks) since
  /// construction or the last resetCheckCount(). Copies start at zero.
  std::uint64_t checkCount() const { return checks_; }
  void resetCheckCount() { checks_ = 0; }

  const RobotModel& model() const { return *model_; }
  /// Constant transform from the last chain frame (forwardKinematics().back()) to the tip link.
  const Eigen::Isometry3d& tipOffset() const { return tip_offset_; }

 private:
  struct Impl;
  void build();

  const RobotModel* model_;
  std::shared_ptr<const DisabledPairs> disabled_;
  CollisionSettings settings_;
  Eigen::Isometry3d tip_offset_ = Eigen::Isometry3d::Identity();
  bool has_held_ = false;
  bool held_enabled_ = false;
  std::uint64_t checks_ = 0;
  std::shared_ptr<const Scene> scene_;  ///< null for a robot-only world
  std::unique_ptr<Impl> impl_;
};

}  // namespace coactive
