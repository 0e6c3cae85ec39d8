#include "coactive_planner/path_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coactive_planner/detour.h"

namespace coactive {
namespace {

/// The smoothing of STOMP for m interior waypoints: R = A^T A with A the second-difference matrix (zero boundary).
struct SmoothNoise {
  explicit SmoothNoise(int m) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
    for (int i = 0; i < m; ++i) {
      a(i, i) = -2.0;
      if (i > 0) a(i, i - 1) = 1.0;
      if (i + 1 < m) a(i, i + 1) = 1.0;
    }
    const Eigen::MatrixXd r = a.transpose() * a;
    llt.compute(r);
    const Eigen::MatrixXd r_inverse = llt.solve(Eigen::MatrixXd::Identity(m, m));
    peak_sd = std::sqrt(r_inverse.diagonal().maxCoeff());
    smoothing = r_inverse;
    for (int j = 0; j < m; ++j) smoothing.col(j) /= smoothing.col(j).sum();
  }
  /// One joint's noise over the interior waypoints, peak standard deviation `sd`: L^-T z with R = L L^T.
  Eigen::VectorXd draw(double sd, std::mt19937& rng) const {
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::VectorXd z(llt.matrixL().rows());
    for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = normal(rng);
    return (sd / peak_sd) * llt.matrixU().solve(z);
  }

  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::MatrixXd smoothing;  ///< R^-1, columns scaled to sum 1
  double peak_sd = 1.0;
};

void clampToLimits(const RobotModel& model, JointPath* path) {
  const auto& limits = model.limits();
  for (std::size_t i = 1; i + 1 < path->size(); ++i) {
    Eigen::VectorXd& q = (*path)[i];
    for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = std::clamp(q[j], limits[j].lower, limits[j].upper);
  }
}

/// The STOMP update from the rollouts' noise and per-waypoint costs: per waypoint, the noise weighted by
/// exp(-h * normalised cost), then smoothed.
JointPath stompUpdate(const JointPath& path, const std::vector<std::vector<Eigen::VectorXd>>& noise,
                      const std::vector<Eigen::VectorXd>& costs, const SmoothNoise& smooth, double sensitivity) {
  const int m = static_cast<int>(path.size()) - 2;
  const int dof = static_cast<int>(path.front().size());
  const std::size_t k = noise.size();
  Eigen::MatrixXd raw = Eigen::MatrixXd::Zero(m, dof);  // interior waypoint x joint
  for (int i = 0; i < m; ++i) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t r = 0; r < k; ++r) {
      lo = std::min(lo, costs[r][i + 1]);
      hi = std::max(hi, costs[r][i + 1]);
    }
    std::vector<double> weight(k, 1.0);
    double total = 0.0;
    for (std::size_t r = 0; r < k; ++r) {
      if (hi > lo) weight[r] = std::exp(-sensitivity * (costs[r][i + 1] - lo) / (hi - lo));
      total += weight[r];
    }
    for (std::size_t r = 0; r < k; ++r) {
      for (int j = 0; j < dof; ++j) raw(i, j) += weight[r] / total * noise[r][j][i];
    }
  }
  const Eigen::MatrixXd step = smooth.smoothing * raw;
  JointPath next = path;
  for (int i = 0; i < m; ++i) next[i + 1] += step.row(i).transpose();
  return next;
}

/// sum over joints of max(0, 0.1 - distance to the nearer limit / range)^2 (continuous joints do not count).
double jointMarginCost(const RobotModel& model, const Eigen::VectorXd& q) {
  double c = 0.0;
  const auto& limits = model.limits();
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const JointLimits& l = limits[j];
    if (l.continuous) continue;
    const double margin = std::min(q[j] - l.lower, l.upper - q[j]) / (l.upper - l.lower);
    c += std::pow(std::max(0.0, 0.1 - margin), 2);
  }
  return c;
}

}  // namespace

StompResult stompOptimize(const JointPath& seed, const RobotModel& model, const WaypointCosts& costs,
                          const PathAcceptance& accept, std::mt19937& rng, const StompSettings& settings) {
  StompResult result;
  result.path = seed;
  if (seed.size() < 3) return result;
  result.seed_cost = result.cost = costs(seed).sum();
  const int m = static_cast<int>(seed.size()) - 2;
  const int dof = static_cast<int>(seed.front().size());
  const SmoothNoise smooth(m);
  double sd = settings.noise;
  for (int iteration = 0; iteration < settings.iterations; ++iteration, sd *= settings.noise_decay) {
    std::vector<std::vector<Eigen::VectorXd>> noise(settings.rollouts);
    std::vector<Eigen::VectorXd> rollout_costs(settings.rollouts);
    JointPath best_rollout;
    double best_rollout_cost = std::numeric_limits<double>::infinity();
    for (int r = 0; r < settings.rollouts; ++r) {
      JointPath rollout = result.path;
      for (int j = 0; j < dof; ++j) {
        noise[r].push_back(smooth.draw(sd, rng));
        for (int i = 0; i < m; ++i) rollout[i + 1][j] += noise[r][j][i];
      }
      clampToLimits(model, &rollout);
      for (int j = 0; j < dof; ++j) {  // the noise that the clamped rollout really has
        for (int i = 0; i < m; ++i) noise[r][j][i] = rollout[i + 1][j] - result.path[i + 1][j];
      }
      rollout_costs[r] = costs(rollout);
      const double total = rollout_costs[r].sum();
      if (total < best_rollout_cost) {
        best_rollout_cost = total;
        best_rollout = std::move(rollout);
      }
    }
    JointPath update = stompUpdate(result.path, noise, rollout_costs, smooth, settings.sensitivity);
    clampToLimits(model, &update);
    const double update_cost = costs(update).sum();
    // The better of the update and the best rollout, if it improves on the path and may replace it.
    const bool update_first = update_cost <= best_rollout_cost;
    bool improved = false;
    for (int pick = 0; pick < 2 && !improved; ++pick) {
      const bool use_update = (pick == 0) == update_first;
      const double candidate_cost = use_update ? update_cost : best_rollout_cost;
      JointPath& candidate = use_update ? update : best_rollout;
      if (candidate_cost < result.cost && accept(candidate)) {
        result.path = std::move(candidate);
        result.cost = candidate_cost;
        ++result.accepted_updates;
        improved = true;
      }
    }
    if (!improved) sd *= 0.7;
  }
  return result;
}

GeometricCostWeights GeometricCostWeights::sample(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto logUniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  auto maybe = [&](double lo, double hi) { return unit(rng) < 0.7 ? logUniform(lo, hi) : 0.0; };
  GeometricCostWeights w;
  w.clearance = maybe(20.0, 200.0);
  w.clearance_margin = 0.05 + 0.20 * unit(rng);
  w.height = maybe(5.0, 50.0);
  w.height_target = 0.03 + 0.12 * unit(rng);
  w.tilt = maybe(1.0, 10.0);
  w.overhang = maybe(20.0, 200.0);
  w.approach = maybe(20.0, 200.0);
  w.approach_radius = 0.1 + 0.15 * unit(rng);
  w.joint_margin = logUniform(1.0, 10.0);
  w.length = logUniform(0.05, 0.5);
  w.smoothness = logUniform(0.5, 5.0);
  return w;
}

double pointToShapeDistance(const SceneObject& object, const Eigen::Vector3d& point) {
  const Eigen::Vector3d p = object.pose.inverse() * point;
  const Eigen::Vector3d& d = object.shape.dimensions;
  switch (object.shape.type) {
    case Shape::Type::kBox:
      return (p.cwiseAbs() - 0.5 * d).cwiseMax(0.0).norm();
    case Shape::Type::kSphere:
      return std::max(0.0, p.norm() - d.x());
    case Shape::Type::kCylinder: {
      const double radial = std::max(0.0, p.head<2>().norm() - d.x());
      const double axial = std::max(0.0, std::abs(p.z()) - 0.5 * d.y());
      return std::hypot(radial, axial);
    }
  }
  return 0.0;
}

WaypointCosts geometricCosts(const RobotModel& model, const Scene& scene, const GeometricCostWeights& weights,
                             std::function<bool(const Eigen::VectorXd&)> in_collision) {
  std::vector<const SceneObject*> obstacles;
  for (const SceneObject& o : scene.objects) {
    if (!o.is_table) obstacles.push_back(&o);
  }
  const double held_radius = scene.held.shape.boundingRadius();
  const Eigen::Isometry3d grasp = scene.held.grasp;
  const Eigen::Vector3d goal = scene.goal.translation();
  return [&model, &scene, weights, obstacles, held_radius, grasp, goal,
          in_collision = std::move(in_collision)](const JointPath& path) {
    Eigen::VectorXd costs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(path.size()));
    if (path.empty()) return costs;
    std::vector<Eigen::Isometry3d> objects;
    for (const Eigen::VectorXd& q : path) objects.push_back(model.toolPose(q) * grasp);
    const Eigen::Vector3d start_axis = objects.front().rotation().col(2);
    for (std::size_t i = 0; i < path.size(); ++i) {
      double c = jointMarginCost(model, path[i]) * weights.joint_margin;
      const Eigen::Isometry3d& object = objects[i];
      const Eigen::Vector3d centre = object.translation();
      const bool near_goal = (centre - goal).norm() < weights.approach_radius;
      if (near_goal && weights.approach > 0.0 && i + 1 < path.size()) {
        c += weights.approach * (objects[i + 1].translation() - centre).head<2>().squaredNorm();
      }
      const Eigen::Vector2d xy = centre.head<2>();
      for (const SceneObject* o : obstacles) {
        if (weights.clearance > 0.0) {
          const double gap = pointToShapeDistance(*o, centre) - held_radius;
          c += weights.clearance * std::pow(std::max(0.0, weights.clearance_margin - gap), 2);
        }
        if (weights.overhang > 0.0 && shapeTop(*o) < centre.z()) {
          const double reach = held_radius + weights.clearance_margin - footprintDistance(*o, xy);
          c += weights.overhang * std::pow(std::max(0.0, reach), 2);
        }
      }
      if (weights.height > 0.0) {
        const double below = surfaceHeight(scene, xy, held_radius);
        const double bottom = centre.z() - scene.held.shape.verticalHalfExtent(object.rotation());
        if (std::isfinite(below))
          c += weights.height * std::pow(std::max(0.0, bottom - below - weights.height_target), 2);
      }
      if (weights.tilt > 0.0 && !near_goal) {
        c += weights.tilt * std::pow(1.0 - object.rotation().col(2).dot(start_axis), 2);
      }
      if (i + 1 < path.size()) c += weights.length * (path[i + 1] - path[i]).squaredNorm();
      if (i > 0 && i + 1 < path.size()) {
        c += weights.smoothness * (path[i - 1] - 2.0 * path[i] + path[i + 1]).squaredNorm() * path.size();
      }
      if (in_collision && in_collision(path[i])) c += weights.collision;
      costs[static_cast<Eigen::Index>(i)] = c;
    }
    return costs;
  };
}

}  // namespace coactive
