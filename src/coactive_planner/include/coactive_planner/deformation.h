#pragma once
// Minimum-jerk deformation of a joint path through corrected waypoints (Losey & O'Malley, "Trajectory Deformations
// From Physical Human-Robot Interaction", IEEE T-RO 2018): a person moves a few waypoints and the rest of the motion
// follows smoothly, instead of a local bump around the moved waypoint. ROS-free, pure functions.
//
// On a span of waypoints [a, b] (both kept) the deformation h is zero outside the interior a+1 .. b-1 and minimises
// the jerk energy ||K h||^2, K the third-difference matrix over the whole (zero-padded) index range, subject to
// h_k = q_k - path_k at every target k. With A = K^T K restricted to the interior (positive definite thanks to the
// padding) and E the columns of the targets, h = A^-1 E (E^T A^-1 E)^-1 (q - path)_E, each joint alike. The padding
// makes the deformation's first and second differences vanish at the span ends, so the motion leaves and rejoins
// the shown path without a kink, and every target is hit exactly (to rounding). A target near an end of the span
// makes the free deformation overshoot far beyond it; boundedMinimumJerkDeformation, which the planner uses, keeps
// it between the shown path and the targets and within the joint limits.
//
// Smoothness is the jerk norm: the root of the sum over waypoints and joints of the squared third differences of
// the path (waypoint steps, unpadded). By the triangle inequality the deformed path's jerk norm is at most the shown
// path's plus the deformation's own, which is what the targets (and the joint limits) require; Planner::correct
// guarantees that bound for everything it returns.

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_planner/path_tools.h"

namespace coactive {

/// Root of the sum of squared third differences of the path (0 for fewer than four waypoints).
double jerkNorm(const JointPath& path);

/// One waypoint the deformation must pass: index into the path and the configuration it must reach.
struct DeformationTarget {
  std::size_t index = 0;
  Eigen::VectorXd positions;
};

/// The deformation h (one vector per waypoint, zero outside the span's interior) for `targets` on the span
/// [span_begin, span_end] of `path`. kInvalidArgument when a target lies outside the interior, two targets share an
/// index, a configuration has the wrong size, or the span is shorter than three waypoints.
Result<JointPath> minimumJerkDeformation(const JointPath& path, const std::vector<DeformationTarget>& targets,
                                         std::size_t span_begin, std::size_t span_end);

/// As minimumJerkDeformation, bounded the way a person expects: joint by joint, the deformation stays between zero
/// and the targets' displacements (give or take kOvershootTolerance of the largest), and path + deformation within
/// [lower + kLimitMargin, upper - kLimitMargin]. The free minimum-jerk deformation overshoots when a target lies
/// near an end of the span (a push one waypoint after the span's start swings the arm more than ten times as
/// far, beyond the target); here the waypoint that leaves those bounds by the most is pinned at the nearest allowed
/// value (an extra target of that joint alone) and the deformation re-solved, until none leaves: the motion is shifted
/// by the push, holds it and blends back. An active-set heuristic: exact at the targets and pins, within the
/// bounds, not necessarily the least jerk among all such deformations. Where no bound is touched it equals the free
/// one. The same refusals as minimumJerkDeformation, and kInvalidArgument when the limits have the wrong size.
Result<JointPath> boundedMinimumJerkDeformation(const JointPath& path, const std::vector<DeformationTarget>& targets,
                                                std::size_t span_begin, std::size_t span_end,
                                                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

/// How far inside the joint limits boundedMinimumJerkDeformation pins waypoints (rad or m).
constexpr double kLimitMargin = 1e-6;
/// How far beyond the targets' displacements (as a fraction of the largest, per joint) it lets the deformation go
/// before pinning.
constexpr double kOvershootTolerance = 0.02;

/// path + deformation.
JointPath addDeformation(const JointPath& path, const JointPath& deformation);

}  // namespace coactive
