#include "coactive_sim/baxter_sim.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coactive {
namespace sim {
namespace {

constexpr double kUntimedStep = 0.1;

Eigen::Vector3d rotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd error(target * current.transpose());
  return error.angle() * error.axis();
}

Eigen::VectorXd capNorm(const Eigen::VectorXd& v, double max) {
  const double n = v.norm();
  return n > max && n > 0.0 ? Eigen::VectorXd(v * (max / n)) : v;
}

bool allFinite(const Eigen::VectorXd& v) { return v.allFinite(); }

}  // namespace

const char* executionPhaseName(ExecutionPhase phase) {
  switch (phase) {
    case ExecutionPhase::kIdle:
      return "IDLE";
    case ExecutionPhase::kExecuting:
      return "EXECUTING";
    case ExecutionPhase::kHeld:
      return "HELD";
    case ExecutionPhase::kValidating:
      return "VALIDATING";
    case ExecutionPhase::kFinished:
      return "FINISHED";
    case ExecutionPhase::kAborted:
      return "ABORTED";
  }
  return "?";
}

double waypointTime(const Trajectory& trajectory, std::size_t i) {
  return trajectory.duration() > 0.0 ? trajectory.waypoints[i].time : kUntimedStep * static_cast<double>(i);
}

Eigen::VectorXd sampleJoints(const Trajectory& trajectory, double time) {
  const auto& w = trajectory.waypoints;
  if (w.size() == 1 || !(time > waypointTime(trajectory, 0))) return w.front().positions;
  if (time >= waypointTime(trajectory, w.size() - 1)) return w.back().positions;
  std::size_t i = 1;
  while (i + 1 < w.size() && waypointTime(trajectory, i) < time) ++i;
  const double t0 = waypointTime(trajectory, i - 1);
  const double t1 = waypointTime(trajectory, i);
  const double s = t1 > t0 ? std::clamp((time - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
  return (1.0 - s) * w[i - 1].positions + s * w[i].positions;
}

BaxterSim::BaxterSim(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled, ZeroGSettings settings,
                     CollisionSettings collision, const Eigen::VectorXd& initial)
    : model_(model),
      disabled_(std::move(disabled)),
      settings_(settings),
      collision_settings_(collision),
      world_(std::make_unique<CollisionWorld>(model_, disabled_, collision_settings_)) {
  q_ = initial.size() == model_.dof() ? clampInside(initial) : clampInside(Eigen::VectorXd::Zero(model_.dof()));
  in_collision_ = world_->inCollision(q_);
}

Eigen::VectorXd BaxterSim::clampInside(const Eigen::VectorXd& q) const {
  Eigen::VectorXd clamped = q;
  for (int i = 0; i < model_.dof(); ++i) {
    const JointLimits& l = model_.limits()[i];
    if (l.continuous) continue;
    const double margin = std::min(settings_.limit_margin, 0.5 * (l.upper - l.lower));
    clamped[i] = std::clamp(q[i], l.lower + margin, l.upper - margin);
  }
  return clamped;
}

Status BaxterSim::execute(const Scene& scene, const Trajectory& trajectory, double speed) {
  if (!(speed > 0.0 && speed <= 10.0)) {
    return Status::error(StatusCode::kInvalidArgument, "speed " + std::to_string(speed) + " is outside (0, 10]");
  }
  Status valid = scene.validate();
  if (!valid.ok()) return valid;
  if (scene.frame_id != model_.baseLink()) {
    return Status::error(StatusCode::kUnknownFrame,
                         "scene.frame_id '" + scene.frame_id + "' is not the base link '" + model_.baseLink() + "'");
  }
  if (scene.joint_names != model_.jointNames()) {
    return Status::error(StatusCode::kUnknownJoint, "scene.joint_names are not the chain's joints in chain order");
  }
  if (trajectory.size() < 2) {
    return Status::error(StatusCode::kWaypointCountMismatch,
                         "trajectory has " + std::to_string(trajectory.size()) + " waypoints; at least 2 needed");
  }
  if (trajectory.joint_names != model_.jointNames()) {
    return Status::error(StatusCode::kUnknownJoint, "trajectory.joint_names are not the chain's joints in chain order");
  }
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::VectorXd& q = trajectory.waypoints[i].positions;
    const std::string where = "trajectory waypoint " + std::to_string(i);
    if (q.size() != model_.dof()) {
      return Status::error(StatusCode::kWrongJointCount, where + " has " + std::to_string(q.size()) + " positions");
    }
    if (!allFinite(q) || !std::isfinite(trajectory.waypoints[i].time)) {
      return Status::error(StatusCode::kNonFinite, where + " is not finite");
    }
    if (!model_.withinLimits(q, 1e-6))
      return Status::error(StatusCode::kLimitsViolated, where + " is outside the limits");
  }
  world_ = std::make_unique<CollisionWorld>(model_, disabled_, scene, collision_settings_);
  trajectory_ = trajectory;
  speed_ = speed;
  t_ = 0.0;
  q_ = trajectory_.waypoints.front().positions;
  held_path_.clear();
  retrace_.clear();
  target_.reset();
  force_.setZero();
  torque_.setZero();
  blocked_ = false;
  in_collision_ = world_->inCollision(q_);
  phase_ = ExecutionPhase::kExecuting;
  return Status::success("executing " + trajectory_.id);
}

double BaxterSim::progress() const {
  if (trajectory_.waypoints.empty()) return 0.0;
  const double duration = waypointTime(trajectory_, trajectory_.size() - 1);
  return duration > 0.0 ? std::clamp(t_ / duration, 0.0, 1.0) : 1.0;
}

std::size_t BaxterSim::nextWaypoint() const {
  for (std::size_t i = 0; i < trajectory_.size(); ++i) {
    if (waypointTime(trajectory_, i) > t_) return i;
  }
  return trajectory_.size() == 0 ? 0 : trajectory_.size() - 1;
}

void BaxterSim::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  switch (phase_) {
    case ExecutionPhase::kExecuting:
      if (!retrace_.empty()) {
        retrace(dt);
        break;
      }
      t_ = std::min(t_ + dt * speed_, waypointTime(trajectory_, trajectory_.size() - 1));
      q_ = sampleJoints(trajectory_, t_);
      in_collision_ = world_->inCollision(q_);
      if (t_ >= waypointTime(trajectory_, trajectory_.size() - 1)) phase_ = ExecutionPhase::kFinished;
      break;
    case ExecutionPhase::kHeld:
      moveHeld(dt);
      break;
    default:
      break;
  }
}

Eigen::VectorXd BaxterSim::admittanceVelocity() const {
  Eigen::VectorXd twist(6);
  if (target_) {
    const Eigen::Isometry3d tool = model_.toolPose(q_);
    twist.head<3>() = settings_.target_gain * (target_->translation() - tool.translation());
    twist.tail<3>() = settings_.target_gain * rotationError(target_->rotation(), tool.rotation());
  } else {
    twist.head<3>() = settings_.force_admittance * force_;
    twist.tail<3>() = settings_.torque_admittance * torque_;
  }
  twist.head<3>() = capNorm(twist.head<3>(), settings_.max_linear_speed);
  twist.tail<3>() = capNorm(twist.tail<3>(), settings_.max_angular_speed);
  return twist;
}

bool BaxterSim::collides(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
  return world_->segmentInCollision(from, to, settings_.collision_resolution);
}

void BaxterSim::moveHeld(double dt) {
  blocked_ = false;
  const Eigen::VectorXd twist = admittanceVelocity();
  if (twist.norm() < 1e-12) return;
  const Eigen::MatrixXd J = model_.jacobian(q_);
  const double lambda2 = settings_.damping * settings_.damping;
  const Eigen::MatrixXd JJt = J * J.transpose() + lambda2 * Eigen::MatrixXd::Identity(6, 6);
  Eigen::VectorXd dq = J.transpose() * JJt.ldlt().solve(twist) * dt;
  const double max_step = settings_.max_joint_speed * dt;
  const double largest = dq.cwiseAbs().maxCoeff();
  if (largest > max_step) dq *= max_step / largest;
  Eigen::VectorXd next = clampInside(q_ + dq);
  if ((next - (q_ + dq)).cwiseAbs().maxCoeff() > 1e-12) blocked_ = true;
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (!collides(q_, next)) {
      q_ = next;
      held_path_.push_back(q_);
      in_collision_ = false;
      return;
    }
    blocked_ = true;
    next = q_ + 0.5 * (next - q_);
  }
}

void BaxterSim::retrace(double dt) {
  double budget = settings_.retrace_speed * dt;
  while (!retrace_.empty() && budget > 0.0) {
    const Eigen::VectorXd delta = retrace_.back() - q_;
    const double distance = delta.cwiseAbs().maxCoeff();
    if (distance <= budget) {
      q_ = retrace_.back();
      retrace_.pop_back();
      budget -= distance;
    } else {
      q_ += delta * (budget / distance);
      budget = 0.0;
    }
  }
  in_collision_ = world_->inCollision(q_);
}

Status BaxterSim::grasp() {
  if (phase_ == ExecutionPhase::kHeld) return Status::success("already held");
  if (!retrace_.empty()) {
    return Status::error(StatusCode::kInvalidArgument, std::string("cannot take the wrist while ") +
                                                           executionPhaseName(phase_) +
                                                           (retrace_.empty() ? "" : " (retracing)"));
  }
  resumable_ = phase_ == ExecutionPhase::kExecuting;
  held_path_ = {q_};
  force_.setZero();
  torque_.setZero();
  target_.reset();
  phase_ = ExecutionPhase::kHeld;
  return Status::success("wrist held: zero-G");
}

void BaxterSim::release() {
  if (phase_ != ExecutionPhase::kHeld) return;
  force_.setZero();
  torque_.setZero();
  target_.reset();
  if (resumable_) {
    retrace_ = held_path_;  // visited back to front: the last entry is consumed first
    if (!retrace_.empty()) retrace_.pop_back();
    phase_ = ExecutionPhase::kExecuting;
  } else {
    phase_ = ExecutionPhase::kAborted;
  }
  held_path_.clear();
}

void BaxterSim::stop() {
  retrace_.clear();
  if (phase_ == ExecutionPhase::kHeld) {
    resumable_ = false;
  } else if (phase_ == ExecutionPhase::kExecuting) {
    phase_ = ExecutionPhase::kAborted;
  }
}

void BaxterSim::setWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  if (!force.allFinite() || !torque.allFinite()) return;
  force_ = force;
  torque_ = torque;
}

void BaxterSim::setWristTarget(const std::optional<Eigen::Isometry3d>& target) {
  if (target && !isFinite(*target)) return;
  target_ = target;
}

}  // namespace sim
}  // namespace coactive
