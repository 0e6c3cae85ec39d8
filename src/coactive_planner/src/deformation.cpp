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

namespace {

Status validateDeformation(const JointPath& path, const std::vector<DeformationTarget>& targets, std::size_t span_begin,
                           std::size_t span_end) {
  auto invalid = [](const std::string& message) { return Status::error(StatusCode::kInvalidArgument, message); };
  if (path.empty()) return invalid("the path is empty");
  if (span_end >= path.size() || span_begin + 2 > span_end) {
    return invalid("span [" + std::to_string(span_begin) + ", " + std::to_string(span_end) + "] of a path of " +
                   std::to_string(path.size()) + " waypoints has no interior");
  }
  if (targets.empty()) return invalid("no target");
  std::set<std::size_t> seen;
  for (const DeformationTarget& target : targets) {
    if (target.index <= span_begin || target.index >= span_end) {
      return invalid("target waypoint " + std::to_string(target.index) + " is outside the span's interior " +
                     std::to_string(span_begin + 1) + ".." + std::to_string(span_end - 1));
    }
    if (!seen.insert(target.index).second) return invalid("waypoint " + std::to_string(target.index) + " twice");
    if (target.positions.size() != path.front().size()) return invalid("a target has the wrong number of joints");
  }
  return Status::success();
}

/// A = K^T K on an interior of m waypoints with zero padding (the Toeplitz band [20, -15, 6, -1] of the stencil
/// [-1, 3, -3, 1]), factored.
Eigen::LLT<Eigen::MatrixXd> jerkEnergy(Eigen::Index m) {
  constexpr double kBand[4] = {20.0, -15.0, 6.0, -1.0};
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index lag = 0; lag < 4 && i + lag < m; ++lag) a(i, i + lag) = a(i + lag, i) = kBand[lag];
  }
  return Eigen::LLT<Eigen::MatrixXd>(a);
}

/// The least-energy h on the interior with h[c_k] = values row k at the interior indices `constrained` (one column
/// of `values` per joint): h = A^-1 E (E^T A^-1 E)^-1 values.
Eigen::MatrixXd constrainedShape(const Eigen::LLT<Eigen::MatrixXd>& energy, Eigen::Index m,
                                 const std::vector<Eigen::Index>& constrained, const Eigen::MatrixXd& values) {
  const Eigen::Index t = static_cast<Eigen::Index>(constrained.size());
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(m, t);
  for (Eigen::Index k = 0; k < t; ++k) e(constrained[static_cast<std::size_t>(k)], k) = 1.0;
  const Eigen::MatrixXd g = energy.solve(e);  // m x t: the shape each unit push gives
  Eigen::MatrixXd g_constrained(t, t);
  for (Eigen::Index k = 0; k < t; ++k) g_constrained.row(k) = g.row(constrained[static_cast<std::size_t>(k)]);
  return g * g_constrained.ldlt().solve(values);
}

}  // namespace

Result<JointPath> minimumJerkDeformation(const JointPath& path, const std::vector<DeformationTarget>& targets,
                                         std::size_t span_begin, std::size_t span_end) {
  const Status valid = validateDeformation(path, targets, span_begin, span_end);
  if (!valid.ok()) return valid;
  const Eigen::Index dof = path.front().size();
  const std::size_t first = span_begin + 1;
  const Eigen::Index m = static_cast<Eigen::Index>(span_end - first);
  std::vector<Eigen::Index> constrained;
  Eigen::MatrixXd delta(static_cast<Eigen::Index>(targets.size()), dof);
  for (const DeformationTarget& target : targets) {
    delta.row(static_cast<Eigen::Index>(constrained.size())) = (target.positions - path[target.index]).transpose();
    constrained.push_back(static_cast<Eigen::Index>(target.index - first));
  }
  const Eigen::MatrixXd h = constrainedShape(jerkEnergy(m), m, constrained, delta);  // m x dof

  JointPath deformation(path.size(), Eigen::VectorXd::Zero(dof));
  for (Eigen::Index i = 0; i < m; ++i) deformation[first + static_cast<std::size_t>(i)] = h.row(i).transpose();
  for (const DeformationTarget& target : targets) deformation[target.index] = target.positions - path[target.index];
  return deformation;
}

Result<JointPath> boundedMinimumJerkDeformation(const JointPath& path, const std::vector<DeformationTarget>& targets,
                                                std::size_t span_begin, std::size_t span_end,
                                                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  Result<JointPath> result = minimumJerkDeformation(path, targets, span_begin, span_end);
  if (!result.ok()) return result;
  const Eigen::Index dof = path.front().size();
  if (lower.size() != dof || upper.size() != dof) {
    return Status::error(StatusCode::kInvalidArgument, "the joint limits have the wrong number of joints");
  }
  JointPath& deformation = result.value();
  const std::size_t first = span_begin + 1;
  const Eigen::Index m = static_cast<Eigen::Index>(span_end - first);
  const Eigen::LLT<Eigen::MatrixXd> energy = jerkEnergy(m);
  for (Eigen::Index j = 0; j < dof; ++j) {
    std::vector<Eigen::Index> constrained;
    std::vector<double> values;
    std::set<std::size_t> fixed;
    double reach_low = 0.0;
    double reach_high = 0.0;
    for (const DeformationTarget& target : targets) {
      const double displacement = target.positions[j] - path[target.index][j];
      constrained.push_back(static_cast<Eigen::Index>(target.index - first));
      values.push_back(displacement);
      fixed.insert(target.index);
      reach_low = std::min(reach_low, displacement);
      reach_high = std::max(reach_high, displacement);
    }
    const double tolerance = kOvershootTolerance * std::max(-reach_low, reach_high);
    const double hard_low = lower[j] + kLimitMargin;
    const double hard_high = upper[j] - kLimitMargin;
    // Each round pins one more waypoint of this joint, so at most m rounds.
    for (Eigen::Index round = 0; round < m; ++round) {
      std::size_t worst = 0;
      double worst_excess = 0.0;
      for (std::size_t i = first; i < span_end; ++i) {
        if (fixed.count(i)) continue;
        const double q = path[i][j] + deformation[i][j];
        const double excess = std::max({hard_low - q, q - hard_high, path[i][j] + reach_low - tolerance - q,
                                        q - (path[i][j] + reach_high + tolerance)});
        if (excess > worst_excess) {
          worst = i;
          worst_excess = excess;
        }
      }
      if (worst_excess <= 0.0) break;
      // Pinned at the nearest allowed value: within the reach and the limits (the limits win where they disagree).
      const double q = path[worst][j] + deformation[worst][j];
      const double allowed_low = std::max(hard_low, path[worst][j] + reach_low);
      const double allowed_high = std::min(hard_high, path[worst][j] + reach_high);
      const double pinned =
          allowed_low <= allowed_high ? std::clamp(q, allowed_low, allowed_high) : std::clamp(q, hard_low, hard_high);
      constrained.push_back(static_cast<Eigen::Index>(worst - first));
      values.push_back(pinned - path[worst][j]);
      fixed.insert(worst);
      const Eigen::MatrixXd h =
          constrainedShape(energy, m, constrained,
                           Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())));
      for (Eigen::Index i = 0; i < m; ++i) deformation[first + static_cast<std::size_t>(i)][j] = h(i, 0);
      for (std::size_t k = 0; k < constrained.size(); ++k) {
        deformation[first + static_cast<std::size_t>(constrained[k])][j] = values[k];
      }
    }
  }
  return result;
}

JointPath addDeformation(const JointPath& path, const JointPath& deformation) {
  JointPath result = path;
  for (std::size_t i = 0; i < result.size() && i < deformation.size(); ++i) result[i] += deformation[i];
  return result;
}

}  // namespace coactive
