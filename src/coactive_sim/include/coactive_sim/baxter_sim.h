#pragma once
// Simulated Baxter arm: plays back a trajectory and emulates zero-G. While the wrist is held, playback pauses and
// the arm follows a wrench (or a target pose) applied at the wrist through an admittance law and a damped
// Jacobian pseudo-inverse, within the joint limits and collision-checked in the planner core's CollisionWorld. The
// simulation is the robot only, as a real Baxter in zero-G is: what the person demonstrated becomes a correction in
// whoever drives the robot (executor_node's recorder, coactive_executor/correction_recorder.h), which stops the
// playback (stop()) and later sends the corrected motion as a new execution. Let go without such a stop, the arm
// retraces its hand-guided path and playback goes on where it paused.
// ROS-free: settings are plain structs, time advances only through step(dt).
// Threading: not thread-safe; one owner thread calls every method.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/path_tools.h"
#include "coactive_planner/robot_model.h"

namespace coactive {
namespace sim {

/// The admittance law: commanded wrist twist = admittance * wrench (or target_gain * pose error), capped.
struct ZeroGSettings {
  double force_admittance = 0.02;      ///< m/s of wrist velocity per N of applied force
  double torque_admittance = 0.5;      ///< rad/s of wrist angular velocity per N m of applied torque
  double target_gain = 3.0;            ///< 1/s: twist = gain * (target - wrist) when a target pose is set
  double max_linear_speed = 0.3;       ///< m/s cap of the commanded wrist velocity
  double max_angular_speed = 1.0;      ///< rad/s cap of the commanded wrist angular velocity
  double damping = 0.05;               ///< damped least-squares lambda of the pseudo-inverse
  double max_joint_speed = 1.0;        ///< rad/s cap of every joint (the step is scaled as a whole)
  double limit_margin = 1e-3;          ///< rad kept inside every joint limit
  double collision_resolution = 0.01;  ///< rad, max joint change between checked configurations of a step
  double min_correction = 1e-3;        ///< rad: a release after a smaller (max-joint) displacement is no correction
  double retrace_speed = 1.0;          ///< rad/s along the hand-guided path when a correction is rejected
};

/// Mirrors coactive_msgs/ExecutionState's state constants.
enum class ExecutionPhase : std::uint8_t { kIdle = 0, kExecuting, kHeld, kValidating, kFinished, kAborted };
const char* executionPhaseName(ExecutionPhase phase);

class BaxterSim {
 public:
  /// `model` must outlive the sim; `disabled` from DisabledPairs::compute on the same model. The arm starts at
  /// `initial` (clamped into the limits; the zero configuration when empty).
  BaxterSim(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled, ZeroGSettings settings,
            CollisionSettings collision = {}, const Eigen::VectorXd& initial = Eigen::VectorXd());

  /// Starts playing `trajectory` from its first waypoint (the arm is placed there) at `speed` (0, 10]. Checks the
  /// scene (valid, in the chain's base frame, joint_names in chain order), the trajectory (>= 2 waypoints, chain
  /// joints, finite, within limits). Replaces (aborts) a running execution. Clears a held grasp.
  Status execute(const Scene& scene, const Trajectory& trajectory, double speed);
  /// Advances time by `dt` seconds: playback, or the admittance motion while held.
  void step(double dt);

  /// The wrist is taken: playback pauses (kExecuting -> kHeld). At rest (kIdle, kFinished, kAborted) the arm goes
  /// into zero-G too, with nothing to resume (a real Baxter's cuff works at any time). kInvalidArgument while a
  /// correction is validated or the arm retraces.
  Status grasp();
  /// The wrist is let go. A paused playback goes on (kExecuting) after the arm retraced its hand-guided path to
  /// where it was taken; with nothing to resume (held at rest, or stopped while held) the arm stays where it was let
  /// go (kAborted).
  void release();
  /// Ends the playback where the arm is (a cancelled action goal): kExecuting -> kAborted. While held, the arm stays
  /// in zero-G with nothing to resume.
  void stop();

  /// Wrench at the wrist (tip link origin), base frame; applies while held until changed.
  void setWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque);
  /// A wrist (tip link) target pose, base frame; while set it overrides the wrench. std::nullopt clears it.
  void setWristTarget(const std::optional<Eigen::Isometry3d>& target);

  ExecutionPhase phase() const { return phase_; }
  const Eigen::VectorXd& positions() const { return q_; }
  Eigen::Isometry3d toolPose() const { return model_.toolPose(q_); }
  /// The trajectory being played (after accepted corrections); empty before the first execute().
  const Trajectory& trajectory() const { return trajectory_; }
  /// Playback time within trajectory() and its fraction of the duration.
  double time() const { return t_; }
  double progress() const;
  /// Index of the waypoint the arm moves towards.
  std::size_t nextWaypoint() const;
  /// The configurations passed while held, from the grasp on (empty when not held).
  const std::vector<Eigen::VectorXd>& heldPath() const { return held_path_; }
  bool inCollision() const { return in_collision_; }
  /// The last admittance step was cut short by a collision or a joint limit.
  bool blocked() const { return blocked_; }
  const RobotModel& model() const { return model_; }

 private:
  Eigen::VectorXd admittanceVelocity() const;
  void moveHeld(double dt);
  void retrace(double dt);
  Eigen::VectorXd clampInside(const Eigen::VectorXd& q) const;
  bool collides(const Eigen::VectorXd& from, const Eigen::VectorXd& to);

  const RobotModel& model_;
  std::shared_ptr<const DisabledPairs> disabled_;
  ZeroGSettings settings_;
  CollisionSettings collision_settings_;
  std::unique_ptr<CollisionWorld> world_;

  ExecutionPhase phase_ = ExecutionPhase::kIdle;
  Trajectory trajectory_;
  double speed_ = 1.0;
  double t_ = 0.0;
  Eigen::VectorXd q_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Isometry3d> target_;
  std::vector<Eigen::VectorXd> held_path_;  ///< configurations passed while held, from the grasp on
  std::vector<Eigen::VectorXd> retrace_;    ///< still to visit (back to the grasp configuration)
  bool resumable_ = false;  ///< while held: a playback is paused (false when held at rest or after stop())
  bool in_collision_ = false;
  bool blocked_ = false;
};

/// The configuration of `trajectory` at `time` (linear in joint space between waypoints; clamped to the ends). An
/// untimed trajectory (duration 0) runs at 0.1 s per waypoint.
Eigen::VectorXd sampleJoints(const Trajectory& trajectory, double time);
/// Time of waypoint `i` on sampleJoints' time axis.
double waypointTime(const Trajectory& trajectory, std::size_t i);

}  // namespace sim
}  // namespace coactive
