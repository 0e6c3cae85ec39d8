#include "coactive_markers/animation.h"

#include <algorithm>
#include <cmath>

namespace coactive {
namespace markers {
namespace {

constexpr double kUntimedStep = 0.1;

bool timed(const Trajectory& trajectory) { return trajectory.duration() > 0.0; }

double waypointTime(const Trajectory& trajectory, std::size_t i) {
  return timed(trajectory) ? trajectory.waypoints[i].time : kUntimedStep * static_cast<double>(i);
}

}  // namespace

double playbackDuration(const Trajectory& trajectory) {
  if (trajectory.waypoints.empty()) return 0.0;
  return waypointTime(trajectory, trajectory.size() - 1);
}

TrajectorySample sampleTrajectory(const Trajectory& trajectory, double time) {
  const auto& w = trajectory.waypoints;
  if (w.size() == 1 || !(time > waypointTime(trajectory, 0))) return {w.front().positions, w.front().object};
  if (time >= playbackDuration(trajectory)) return {w.back().positions, w.back().object};
  std::size_t i = 1;
  while (i + 1 < w.size() && waypointTime(trajectory, i) < time) ++i;
  const double t0 = waypointTime(trajectory, i - 1);
  const double t1 = waypointTime(trajectory, i);
  const double s = t1 > t0 ? std::clamp((time - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
  TrajectorySample sample;
  sample.positions = (1.0 - s) * w[i - 1].positions + s * w[i].positions;
  const Eigen::Quaterniond q0(w[i - 1].object.rotation());
  const Eigen::Quaterniond q1(w[i].object.rotation());
  sample.object.linear() = q0.slerp(s, q1).toRotationMatrix();
  sample.object.translation() = (1.0 - s) * w[i - 1].object.translation() + s * w[i].object.translation();
  return sample;
}

double loopedTime(double elapsed, double duration, double pause) {
  const double period = std::max(0.0, duration) + std::max(0.0, pause);
  if (!(period > 0.0) || !(elapsed > 0.0)) return 0.0;
  return std::min(std::fmod(elapsed, period), std::max(0.0, duration));
}

std::vector<std::pair<std::string, double>> heldJointPositions(const urdf::ModelInterface& model,
                                                               const std::vector<std::string>& trajectory_joints,
                                                               const std::map<std::string, double>& overrides) {
  std::vector<std::pair<std::string, double>> held;
  for (const auto& [name, joint] : model.joints_) {
    if (!joint || joint->type == urdf::Joint::FIXED || joint->type == urdf::Joint::UNKNOWN || joint->mimic) continue;
    if (std::find(trajectory_joints.begin(), trajectory_joints.end(), name) != trajectory_joints.end()) continue;
    double position = 0.0;
    const auto given = overrides.find(name);
    if (given != overrides.end()) {
      position = given->second;
    } else if (joint->limits && joint->type != urdf::Joint::CONTINUOUS &&
               joint->limits->lower <= joint->limits->upper) {
      position = std::clamp(0.0, joint->limits->lower, joint->limits->upper);
    }
    held.emplace_back(name, position);
  }
  std::sort(held.begin(), held.end());
  return held;
}

}  // namespace markers
}  // namespace coactive
