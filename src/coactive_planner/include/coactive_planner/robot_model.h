#pragma once
// Kinematic model of one serial chain of a URDF robot: forward kinematics, Jacobian, IK within joint limits,
// and the collision primitives of the chain (moving) and of the rest of the robot (static obstacles).
// ROS-free: built from URDF text with urdfdom; takes every setting as an argument.
// Thread safety: a RobotModel is immutable after construction; all const methods may run concurrently.

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_planner/collision_mesh.h"

namespace coactive {

struct JointLimits {
  double lower = 0.0;  ///< rad (or m for prismatic joints)
  double upper = 0.0;
  double velocity = 1.0;  ///< rad/s from the URDF <limit velocity>; positive
  /// Continuous joints get lower/upper = -2pi/2pi for planning, so a path may pass through +-pi without a
  /// wrap-around jump; values are never wrapped.
  bool continuous = false;
  /// rad/s^2. URDFs carry none: RobotModelOptions::acceleration_limits (a robot's config file, loadRobotConfig),
  /// else kDefaultAccelerationPerVelocity * velocity (full speed within half a second).
  double acceleration = 2.0;
};

/// Whether a joint's limits bound it: not continuous, with a non-empty range.
bool isBounded(const JointLimits& limits);
/// The distance of `q` from the nearer of `limits`, as a fraction of the range (0 at a limit, 0.5 in the middle);
/// for bounded limits only.
double jointLimitMargin(double q, const JointLimits& limits);

/// One collision element of the robot: a primitive, or a mesh (collision_mesh.h).
struct RobotCollisionGeometry {
  std::string link;                                          ///< URDF link it belongs to
  Shape shape;                                               ///< the primitive (unused for a mesh)
  std::shared_ptr<const CollisionMesh> mesh;                 ///< set for a mesh element
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the frame it is attached to (see below)
};

/// Which chain frames give the arm points the learner's phi_robot features use (SPEC section 4).
struct ArmPointSettings {
  /// Index of the chain joint whose origin is the shoulder / elbow / wrist. -1 picks defaults for a
  /// 7-DoF chain (1, 3, 5: Baxter s1/e1/w1, PR2 shoulder_lift/elbow_flex/wrist_flex) and proportional
  /// indices for other lengths.
  int shoulder_joint = -1;
  int elbow_joint = -1;
  int wrist_joint = -1;
  /// By link instead (a robot config's arm_links): the origin of this link, which must move with the chain (its
  /// fixed offset from the chain frame that moves it is kept). Non-empty names take precedence over the indices.
  std::string shoulder_link;
  std::string elbow_link;
  std::string wrist_link;
};

/// Sets the link of arm point `point` ("shoulder", "elbow" or "wrist"; a robot config's arm_links key); false for
/// any other name, leaving `settings` unchanged.
bool setArmLink(ArmPointSettings* settings, const std::string& point, const std::string& link);

/// How the model is built besides the chain ends.
/// Acceleration limit of a joint no limits file names, per rad/s of its velocity limit.
constexpr double kDefaultAccelerationPerVelocity = 2.0;

struct RobotModelOptions {
  ArmPointSettings arm_points;
  /// Acceleration limits (rad/s^2, positive) of chain joints, by joint name; a name that is not a chain joint is
  /// kInvalidArgument. Joints not listed get kDefaultAccelerationPerVelocity * their velocity limit.
  std::map<std::string, double> acceleration_limits;
  /// Velocity limits (rad/s, positive) replacing the URDF's, by chain joint name (kInvalidArgument otherwise). A
  /// joint without an acceleration limit then gets kDefaultAccelerationPerVelocity times the new velocity.
  std::map<std::string, double> velocity_limits;
  /// Positions of joints outside the planning chain (e.g. Baxter's left arm, PR2's head), by joint name.
  /// Joints not listed sit at 0 (clamped into their limits). They fix where the static obstacles are.
  std::map<std::string, double> other_joint_positions;
  /// Resolves package:// mesh URIs (planner_node: ros::package::getPath); null: ROS_PACKAGE_PATH is searched.
  PackagePathFn package_path;
  /// A collision mesh that cannot be loaded is an error naming the link and the URI, unless this is set: then it
  /// is left out with a warning (the robot plans without that geometry, as it did before meshes were loaded).
  bool drop_unloadable_meshes = false;
};

/// Reads a robot config file (what launch/robot.launch loads as the robot_config parameters) into `options`.
/// Every key is optional; e.g. urdf/baxter_config.yaml:
///   acceleration_limits: {right_s0: 1.5, ...}     # rad/s^2 by chain joint
///   velocity_limits: {right_w0: 3.0}              # rad/s by chain joint, replacing the URDF's
///   other_joint_positions: {left_s0: 0.5}         # joints outside the chain
///   arm_links: {shoulder: right_lower_shoulder, elbow: right_lower_elbow, wrist: right_lower_forearm}
///   rviz_fixed_frame: base                         # read by the launch files' users, not by the model
///   executor: {action: ..., controller_joints: [...], goal_tolerance: {...}}   # for executor_node, not the model
/// Errors name the file and the key (kInvalidArgument, kNonFinite), also for an unknown key; joint and link names
/// are checked by fromUrdf.
Status loadRobotConfig(const std::string& path, RobotModelOptions* options);

struct ArmPoints {
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();
  Eigen::Vector3d elbow = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
};

struct IkSettings {
  int max_iterations = 200;             ///< per attempt
  int max_attempts = 20;                ///< the first attempt starts at the seed, later ones at random configurations
  double position_tolerance = 1e-4;     ///< m
  double orientation_tolerance = 1e-3;  ///< rad
  double damping = 1e-3;                ///< damped least squares lambda
  bool position_only = false;           ///< ignore orientation
};

class RobotModel {
 public:
  /// Parses `urdf_xml` and extracts the chain from `base_link` to `tip_link`. Fails with kUnknownLink when a
  /// link is missing or tip is not below base, kInvalidArgument on malformed URDF, a chain without movable joints,
  /// or a collision mesh that cannot be loaded (naming the link and the URI; see drop_unloadable_meshes).
  static Result<RobotModel> fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                     const std::string& tip_link, const RobotModelOptions& options = {});
  static Result<RobotModel> fromUrdfFile(const std::string& path, const std::string& base_link,
                                         const std::string& tip_link, const RobotModelOptions& options = {});

  const std::string& name() const;
  const std::string& baseLink() const;
  const std::string& tipLink() const;
  int dof() const;
  const std::vector<std::string>& jointNames() const;
  const std::vector<JointLimits>& limits() const;
  /// The chain's lower and upper position limits, one entry per joint.
  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  /// Positions used for the joints outside the chain, by name (every non-fixed joint outside the chain).
  const std::map<std::string, double>& otherJointPositions() const;
  /// Human-readable warnings from loading (dropped meshes, unsupported geometry).
  const std::vector<std::string>& warnings() const;

  /// Pose of every moving body frame in the base frame: entry i is the child link frame of chain joint i.
  void forwardKinematics(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>* joint_frames) const;
  /// Tip link pose in the base frame.
  Eigen::Isometry3d toolPose(const Eigen::VectorXd& q) const;
  /// The same from the frames forwardKinematics gave for q (exactly the same value, without evaluating them again).
  Eigen::Isometry3d toolPose(const std::vector<Eigen::Isometry3d>& joint_frames) const;
  ArmPoints armPoints(const Eigen::VectorXd& q) const;
  /// The same from the frames forwardKinematics gave for q.
  ArmPoints armPoints(const std::vector<Eigen::Isometry3d>& joint_frames) const;
  /// Geometric Jacobian of the tip link origin (rows: linear x y z, angular x y z) in the base frame.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;
  /// The same from the frames forwardKinematics gave for q.
  Eigen::MatrixXd jacobian(const std::vector<Eigen::Isometry3d>& joint_frames) const;

  /// Damped least-squares IK from `seed`, with random restarts drawn from `rng`; the solution lies within the
  /// joint limits. kTargetUnreachable when no attempt converges.
  Result<Eigen::VectorXd> inverseKinematics(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                            std::mt19937& rng, const IkSettings& settings = {}) const;

  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;
  /// Uniform random configuration within the limits.
  Eigen::VectorXd randomConfiguration(std::mt19937& rng) const;
  Eigen::VectorXd clampToLimits(const Eigen::VectorXd& q) const;
  /// The smallest distance of a joint of `q` from its nearer limit, as a fraction of the joint's range (0.5: every
  /// joint in the middle; continuous joints and empty ranges do not count, 0.5 when none counts).
  double limitMargin(const Eigen::VectorXd& q) const;

  /// Collision elements (primitives and meshes) attached to chain joint frames; `attached_joint[k]` is the
  /// forwardKinematics index the k-th geometry moves with.
  const std::vector<RobotCollisionGeometry>& movingGeometry() const;
  const std::vector<int>& movingGeometryJoint() const;
  /// Collision primitives of links not moved by the chain, with origin in the base frame (zero configuration
  /// of any joint outside the chain).
  const std::vector<RobotCollisionGeometry>& staticGeometry() const;
  /// True when two links should not be checked against each other (adjacent in the kinematic tree, or both
  /// fixed to the same chain body).
  bool ignoreCollision(const std::string& link_a, const std::string& link_b) const;

 private:
  RobotModel() = default;
  struct Data;
  std::shared_ptr<const Data> data_;
};

/// RobotModel::fromUrdfFile with the options of the settings file at `config_path` (loadRobotConfig; its error when
/// it fails).
Result<RobotModel> loadRobotModel(const std::string& urdf_path, const std::string& config_path,
                                  const std::string& base_link, const std::string& tip_link);

}  // namespace coactive
