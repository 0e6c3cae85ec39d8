#pragma once
// A physical correction from any robot: the joint path a person demonstrated by hand (the arm in gravity
// compensation on a real robot, the simulated Baxter's admittance in simulation) becomes the correction of the
// trajectory the robot was executing, as a CorrectWaypoint request for the planner's deformation and validation.
//
// The arm was taken at time `taken_at` along the shown trajectory, moving towards waypoint k (the first one later
// than taken_at). The person's path d_0 .. d_M (d_0 where the arm was taken, d_M where it was let go) replaces the
// stretch of the shown trajectory it corresponds to: waypoints k .. e, e the waypoint (from k on, never the goal)
// nearest d_M (by the wrist's position when the forward kinematics are given, else in joint space), so a push along the
// path covers the waypoints it passed and a push aside the one it replaces; m = e - k + 1. Waypoint e is exactly where
// the person let go. The others get demonstrated configurations: by default at (i + 1) / m of the demonstration's
// joint-space length (waypoint k + i); given the robot's forward kinematics (executor_node has them with a robot
// model), at the moments whose wrist positions reproduce the shown stretch carried by the smoothest offset
// (demonstratedCorrection below). The deformation spans from waypoint k - 1 (already passed, kept) to the goal, so the
// robot leaves the demonstrated stretch smoothly and still ends where the task ends; the planner validates the whole
// path. The robot finishes along the corrected trajectory from waypoint k + m - 1 (the release configuration).
// The request stops at contact (CorrectionRequest::stop_at_contact): a demonstrated configuration in collision (a
// simulated arm passes through objects; a real arm's collision model is padded) or beyond the limits moves its
// waypoint only as far towards it as stays valid, instead of refusing the whole push.
//
// ROS-free. Thread safety: not thread-safe; one owner (executor_node's recorder, under its mutex).

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "coactive_core/services.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"

namespace coactive {

/// What a demonstration gives: the request for the planner, and the waypoint the robot continues from.
struct DemonstratedCorrection {
  CorrectionRequest request;
  std::size_t continue_from = 0;  ///< waypoint of the corrected trajectory where the person let go
};

/// The correction of `shown` by `demonstrated` (chain-order configurations, at least two) taken at `taken_at` s
/// along `shown`. kInvalidArgument for a shown trajectory of fewer than 3 waypoints, fewer than two samples, a
/// sample of another size or not finite, and a demonstration that hardly moved (every joint within `min_motion` rad
/// of d_0: "moved less than ...").
///
/// With `wrist` (the tool position of a configuration, scene frame: the robot's forward kinematics) the stretch ends
/// at the waypoint nearest the release by the wrist, and the push is read as the shown stretch carried by an offset
/// that changes as little as possible from waypoint to waypoint. The demonstrated samples t_k <= .. <= t_e (t_e the
/// release) that stand for waypoints k .. e minimise sum_i |(p(t_i) - s_i) - (p(t_i-1) - s_i-1)|^2, p the
/// demonstrated wrist positions and s the shown ones (dynamic programming over at most 400 evenly spaced samples).
/// The first offset is free, so the lift or the step aside a person makes on taking the arm costs nothing. A person
/// guides the wrist, and neither the joints' path length (an elbow swinging turns the joints far for a short wrist
/// move) nor the wrist's (the step aside comes before the first waypoint) says where each waypoint lies. A wrist
/// that did not travel falls back to the joint-space reading. On the demo's held push round g15's glass bowl
/// (waypoints 5-12) the recorded tool positions lie 0.025 m from the poses the person guided the wrist through,
/// against 0.070 m read at the shown path's shares of the wrist's travel and 0.094 m ending the stretch in joint
/// space (results/eval/analysis.md). Cost: 2.4 ms for 30 waypoints and 1000 joint states with Baxter's forward
/// kinematics, against 0.03 ms by joint length (`make bench`, bench_recorder).
using WristPosition = std::function<Eigen::Vector3d(const Eigen::VectorXd& configuration)>;
Result<DemonstratedCorrection> demonstratedCorrection(const Trajectory& shown, double taken_at,
                                                      const std::vector<Eigen::VectorXd>& demonstrated,
                                                      double min_motion = 1e-3, const WristPosition& wrist = {});

/// Collects a demonstration: begin() when the arm is taken, add() every joint state while it is held, finish() on
/// release.
class CorrectionRecorder {
 public:
  /// Starts recording a correction of `shown` taken at `taken_at` s along it; `at` is where the arm is now.
  void begin(const Trajectory& shown, double taken_at, const Eigen::VectorXd& at);
  /// One configuration while held (chain order); samples closer than 1e-4 rad to the previous one are dropped.
  void add(const Eigen::VectorXd& q);
  bool recording() const { return recording_; }
  const std::vector<Eigen::VectorXd>& demonstration() const { return path_; }
  const Trajectory& shown() const { return shown_; }
  /// Stops recording and returns demonstratedCorrection() of what was recorded.
  Result<DemonstratedCorrection> finish(double min_motion = 1e-3, const WristPosition& wrist = {});

 private:
  bool recording_ = false;
  Trajectory shown_;
  double taken_at_ = 0.0;
  std::vector<Eigen::VectorXd> path_;
};

}  // namespace coactive
