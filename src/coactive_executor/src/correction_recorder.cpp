#include "coactive_executor/correction_recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coactive {
namespace {

/// Cumulative joint-space length along `path`, from 0.
std::vector<double> cumulativeLength(const std::vector<Eigen::VectorXd>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + (path[i] - path[i - 1]).norm();
  return s;
}

/// The demonstrated samples that stand for waypoints k .. k + m - 2, read along the wrist (the last waypoint is
/// where the arm was let go). A push is read as the shown stretch carried by an offset that changes as little as
/// possible from waypoint to waypoint: the samples t_0 <= .. <= t_{m-1} = last minimise
/// sum_i |(p(t_i) - s_i) - (p(t_{i-1}) - s_{i-1})|^2, p the demonstrated wrist positions and s the shown ones, by
/// dynamic programming over at most kAlignSamples evenly spaced samples. The first offset is free, so the lift or
/// the step aside the person made on taking the arm costs nothing; the rest says which moment of the demonstration
/// reproduces which step of the shown path.
constexpr std::size_t kAlignSamples = 400;

std::vector<std::size_t> alignedSamples(const Trajectory& shown, std::size_t k, std::size_t m,
                                        const std::vector<Eigen::VectorXd>& demonstrated, const WristPosition& wrist) {
  const std::size_t n = demonstrated.size();
  const std::size_t stride = (n + kAlignSamples - 1) / kAlignSamples;
  std::vector<std::size_t> candidates;
  for (std::size_t t = 0; t < n; t += stride) candidates.push_back(t);
  if (candidates.back() != n - 1) candidates.push_back(n - 1);
  const std::size_t c = candidates.size();
  std::vector<Eigen::Vector3d> p;
  for (std::size_t t : candidates) p.push_back(wrist(demonstrated[t]));
  // cost[i * c + j]: the best alignment of waypoints k .. k + i with waypoint k + i at candidate j; from[]: its
  // predecessor's candidate.
  std::vector<double> cost(m * c, 0.0);
  std::vector<std::size_t> from(m * c, 0);
  for (std::size_t i = 1; i < m; ++i) {
    const Eigen::Vector3d step =
        shown.waypoints[k + i].tool.translation() - shown.waypoints[k + i - 1].tool.translation();
    for (std::size_t j = 0; j < c; ++j) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t before = 0; before <= j; ++before) {
        const double change = (p[j] - p[before] - step).squaredNorm() + cost[(i - 1) * c + before];
        if (change < best) {
          best = change;
          from[i * c + j] = before;
        }
      }
      cost[i * c + j] = best;
    }
  }
  std::vector<std::size_t> samples(m, n - 1);
  std::size_t j = c - 1;
  for (std::size_t i = m - 1; i > 0; --i) {
    j = from[i * c + j];
    samples[i - 1] = candidates[j];
  }
  return samples;
}

/// Whether the wrist moved at all (more than 0.1 mm from where the arm was taken) during the demonstration.
bool wristTravelled(const std::vector<Eigen::VectorXd>& demonstrated, const WristPosition& wrist) {
  const Eigen::Vector3d first = wrist(demonstrated.front());
  return std::any_of(demonstrated.begin(), demonstrated.end(),
                     [&](const Eigen::VectorXd& q) { return (wrist(q) - first).norm() > 1e-4; });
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
  // path covers the waypoints it passes, a push aside the one or two it replaces. Nearest by the wrist when its
  // position is known (a wrist led round an obstacle is let go beside its waypoint, while the joints may be
  // nearer another one), else in joint space.
  const Eigen::Vector3d released = wrist ? wrist(demonstrated.back()) : Eigen::Vector3d::Zero();
  auto distance = [&](std::size_t i) {
    return wrist ? (shown.waypoints[i].tool.translation() - released).norm()
                 : (shown.waypoints[i].positions - demonstrated.back()).norm();
  };
  std::size_t end = k;
  for (std::size_t i = k + 1; i + 1 < n; ++i) {
    if (distance(i) < distance(end)) end = i;
  }
  const std::size_t m = end - k + 1;
  DemonstratedCorrection out;
  out.request.span_begin = k - 1;
  out.request.span_end = n - 1;
  // A demonstrated configuration can collide where a real arm would have touched: a simulated arm passes through
  // objects, and a real arm's collision model is padded. Such a waypoint moves as far as stays valid.
  out.request.stop_at_contact = true;
  if (wrist && wristTravelled(demonstrated, wrist)) {
    const std::vector<std::size_t> samples = alignedSamples(shown, k, m, demonstrated, wrist);
    for (std::size_t i = 0; i < m; ++i) {
      out.request.targets.push_back(WaypointTarget::jointPositions(k + i, demonstrated[samples[i]]));
    }
  } else {
    const std::vector<double> length = cumulativeLength(demonstrated);
    for (std::size_t i = 0; i < m; ++i) {
      const double at = static_cast<double>(i + 1) / static_cast<double>(m) * length.back();
      out.request.targets.push_back(
          WaypointTarget::jointPositions(k + i, i + 1 == m ? demonstrated.back() : atLength(demonstrated, length, at)));
    }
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
