#include "coactive_planner/deformation.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace coactive {

double jerkNorm(const JointPath& path) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 3 < path.size(); ++i) {
    sum += (path[i + 3] - 3.0 * path[i + 2] + 3.0 * path[i + 1] - path[i]).squaredNorm();
  }
  return std::sqrt(sum);
}

Result<JointPath> minimumJerkDeformation(const JointPath& path, const std::vector<DeformationTarget>& targets,
                                         std::size_t span_begin, std::size_t span_end) {
  auto invalid = [](const std::string& message) { return Status::error(StatusCode::kInvalidArgument, message); };
  if (path.empty()) return invalid("the path is empty");
  if (span_end >= path.size() || span_begin + 2 > span_end) {
    return invalid("span [" + std::to_string(span_begin) + ", " + std::to_string(span_end) + "] of a path of " +
                   std::to_string(path.size()) + " waypoints has no interior");
  }
  if (targets.empty()) return invalid("no target");
  const Eigen::Index dof = path.front().size();
  std::set<std::size_t> seen;
  for (const DeformationTarget& target : targets) {
    if (target.index <= span_begin || target.index >= span_end) {
      return invalid("target waypoint " + std::to_string(target.index) + " is outside the span's interior " +
                     std::to_string(span_begin + 1) + ".." + std::to_string(span_end - 1));
    }
    if (!seen.insert(target.index).second) return invalid("waypoint " + std::to_string(target.index) + " twice");
    if (target.positions.size() != dof) return invalid("a target has the wrong number of joints");
  }

  // A = K^T K on the interior with zero padding: the Toeplitz band [20, -15, 6, -1] of the stencil [-1, 3, -3, 1].
  const std::size_t first = span_begin + 1;
  const Eigen::Index m = static_cast<Eigen::Index>(span_end - first);
  constexpr double kBand[4] = {20.0, -15.0, 6.0, -1.0};
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index lag = 0; lag < 4 && i + lag < m; ++lag) a(i, i + lag) = a(i + lag, i) = kBand[lag];
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(a);
  const Eigen::Index t = static_cast<Eigen::Index>(targets.size());
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(m, t);
  Eigen::MatrixXd delta(t, dof);
  for (Eigen::Index k = 0; k < t; ++k) {
    const DeformationTarget& target = targets[static_cast<std::size_t>(k)];
    e(static_cast<Eigen::Index>(target.index - first), k) = 1.0;
    delta.row(k) = (target.positions - path[target.index]).transpose();
  }
  const Eigen::MatrixXd g = llt.solve(e);  // m x t: the shape each target's unit push gives
  Eigen::MatrixXd g_targets(t, t);
  for (Eigen::Index k = 0; k < t; ++k) {
    g_targets.row(k) = g.row(static_cast<Eigen::Index>(targets[static_cast<std::size_t>(k)].index - first));
  }
  const Eigen::MatrixXd coefficients = g_targets.ldlt().solve(delta);  // t x dof
  const Eigen::MatrixXd h = g * coefficients;                          // m x dof

  JointPath deformation(path.size(), Eigen::VectorXd::Zero(dof));
  for (Eigen::Index i = 0; i < m; ++i) deformation[first + static_cast<std::size_t>(i)] = h.row(i).transpose();
  for (const DeformationTarget& target : targets) deformation[target.index] = target.positions - path[target.index];
  return deformation;
}

JointPath addDeformation(const JointPath& path, const JointPath& deformation) {
  JointPath result = path;
  for (std::size_t i = 0; i < result.size() && i < deformation.size(); ++i) result[i] += deformation[i];
  return result;
}

}  // namespace coactive
