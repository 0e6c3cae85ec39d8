#include "coactive_executor/correction_recorder.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace coactive {
namespace {

/// Cumulative length along `path`, from 0.
template <typename Point>
std::vector<double> cumulativeLength(const std::vector<Point>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + (path[i] - path[i - 1]).norm();
  return s;
}

/// How far along each demonstrated sample is, and where waypoints k .. k + m - 1 sit on that measure. Without
/// `wrist`: the joint-space length, waypoint k + i at (i + 1) / m of it. With it: the wrist's path length, waypoint
/// k + i at the share of the shown wrist path (from the first demonstrated wrist position through waypoints
/// k .. k + m - 1) that lies before it.
std::pair<std::vector<double>, std::vector<double>> stretchPlaces(const Trajectory& shown, std::size_t k, std::size_t m,
                                                                  const std::vector<Eigen::VectorXd>& demonstrated,
                                                                  const WristPosition& wrist) {
  std::vector<double> progress, places(m, 0.0), shown_length;
  if (wrist) {
    std::vector<Eigen::Vector3d> demo_wrist, shown_wrist = {wrist(demonstrated.front())};
    for (const Eigen::VectorXd& q : demonstrated) demo_wrist.push_back(wrist(q));
    for (std::size_t i = 0; i < m; ++i) shown_wrist.push_back(shown.waypoints[k + i].tool.translation());
    progress = cumulativeLength(demo_wrist);
    shown_length = cumulativeLength(shown_wrist);
  }
  // A wrist that did not travel, or a shown stretch of no length: by joint-space length.
  const bool by_wrist = wrist && shown_length.back() > 1e-9 && progress.back() > 1e-6;
  if (!by_wrist) progress = cumulativeLength(demonstrated);
  for (std::size_t i = 0; i < m; ++i) {
    const double share =
        by_wrist ? shown_length[i + 1] / shown_length.back() : static_cast<double>(i + 1) / static_cast<double>(m);
    places[i] = share * progress.back();
  }
  return {progress, places};
}

/// The configuration at length `at` along `path` (linear between samples).
Eigen::VectorXd atLength(const std::vector<Eigen::VectorXd>& path, const std::vector<double>& s, double at) {
  if (at <= 0.0) return path.front();
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (s[i] >= at) {
      const double span = s[i] - s[i - 1];
      const double f = span > 0.0 ? (at - s[i - 1]) / span : 1.0;
      return (1.0 - f) * path[i - 1] + f * path[i];
    }
  }
  return path.back();
}

}  // namespace

Result<DemonstratedCorrection> demonstratedCorrection(const Trajectory& shown, double taken_at,
                                                      const std::vector<Eigen::VectorXd>& demonstrated,
                                                      double min_motion, const WristPosition& wrist) {
  const std::size_t n = shown.size();
  if (n < 3) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the shown trajectory has " + std::to_string(n) + " waypoints; a correction needs 3");
  }
  if (demonstrated.size() < 2) {
    return Status::error(StatusCode::kInvalidArgument, "the demonstration has fewer than two joint states");
  }
  const Eigen::Index dof = shown.waypoints.front().positions.size();
  double moved = 0.0;
  for (const Eigen::VectorXd& q : demonstrated) {
    if (q.size() != dof || !q.allFinite()) {
      return Status::error(StatusCode::kInvalidArgument,
                           "a demonstrated configuration has " + std::to_string(q.size()) + " values or is not finite");
    }
    moved = std::max(moved, (q - demonstrated.front()).cwiseAbs().maxCoeff());
  }
  if (moved < min_motion) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the arm moved less than " + std::to_string(min_motion) + " rad while held: no correction");
  }
  // k: the waypoint the arm was moving towards (never the first, never the goal).
  std::size_t k = 1;
  while (k + 1 < n && shown.waypoints[k].time <= taken_at) ++k;
  k = std::min(k, n - 2);
  // The stretch ends at the waypoint (from k on, never the goal) nearest where the person let go: a push along the
  // path covers the waypoints it passes, a push aside the one or two it replaces.
  std::size_t end = k;
  for (std::size_t i = k + 1; i + 1 < n; ++i) {
    if ((shown.waypoints[i].positions - demonstrated.back()).norm() <
        (shown.waypoints[end].positions - demonstrated.back()).norm()) {
      end = i;
    }
  }
  const std::size_t m = end - k + 1;
  const auto [progress, places] = stretchPlaces(shown, k, m, demonstrated, wrist);
  DemonstratedCorrection out;
  out.request.span_begin = k - 1;
  out.request.span_end = n - 1;
  for (std::size_t i = 0; i < m; ++i) {
    out.request.targets.push_back(WaypointTarget::jointPositions(
        k + i, i + 1 == m ? demonstrated.back() : atLength(demonstrated, progress, places[i])));
  }
  out.continue_from = k + m - 1;
  return out;
}

void CorrectionRecorder::begin(const Trajectory& shown, double taken_at, const Eigen::VectorXd& at) {
  recording_ = true;
  shown_ = shown;
  taken_at_ = taken_at;
  path_ = {at};
}

void CorrectionRecorder::add(const Eigen::VectorXd& q) {
  if (!recording_) return;
  if (!path_.empty() && path_.back().size() == q.size() && (q - path_.back()).cwiseAbs().maxCoeff() < 1e-4) return;
  path_.push_back(q);
}

Result<DemonstratedCorrection> CorrectionRecorder::finish(double min_motion, const WristPosition& wrist) {
  recording_ = false;
  return demonstratedCorrection(shown_, taken_at_, path_, min_motion, wrist);
}

}  // namespace coactive
