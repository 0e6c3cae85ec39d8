#include "coactive_planner/path_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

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
    covariance = r_inverse;
    smoothing = r_inverse;
    for (int j = 0; j < m; ++j) smoothing.col(j) /= smoothing.col(j).sum();
  }
  /// One joint's noise over the interior waypoints, peak standard deviation `sd`: L^-T z with R = L L^T, into
  /// `noise` (resized; no allocation when it has the size already).
  void draw(double sd, std::mt19937& rng, Eigen::VectorXd* noise) const {
    std::normal_distribution<double> normal(0.0, 1.0);  // a fresh one per draw: no normal carried over
    Eigen::VectorXd& z = *noise;
    z.resize(llt.matrixL().rows());
    for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = normal(rng);
    llt.matrixU().solveInPlace(z);
    z *= sd / peak_sd;
  }

  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::MatrixXd covariance;  ///< R^-1
  Eigen::MatrixXd smoothing;   ///< R^-1, columns scaled to sum 1
  double peak_sd = 1.0;
};

/// The SmoothNoise of m interior waypoints, computed once per m for the process (every optimised candidate of a path
/// length needs the same factorisation). Thread-safe; the result lives as long as the process.
const SmoothNoise& smoothNoise(int m) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<const SmoothNoise>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<const SmoothNoise>& entry = cache[m];
  if (!entry) entry = std::make_unique<const SmoothNoise>(m);
  return *entry;
}

/// The interior rows (path index - 1) of `held` that lie inside the path of m interior waypoints, sorted, unique.
std::vector<int> heldRows(const std::vector<std::size_t>& held, int m) {
  std::vector<int> rows;
  for (std::size_t index : held) {
    if (index >= 1 && index <= static_cast<std::size_t>(m)) rows.push_back(static_cast<int>(index) - 1);
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  return rows;
}

/// Smooth noise and updates held at zero on some interior rows H: P = I - C_:H C_HH^-1 S_H for the noise
/// covariance C = R^-1, so P v is v conditioned on being 0 at H (the smooth noise given that the held waypoints do not
/// move); the rows H are then set to exactly 0 (P leaves rounding errors there). With no rows it changes nothing.
struct Hold {
  Hold(const SmoothNoise& smooth, std::vector<int> held_rows) : rows(std::move(held_rows)) {
    if (rows.empty()) return;
    const Eigen::Index m = smooth.covariance.rows();
    const Eigen::Index k = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd c_h(m, k), c_hh(k, k);
    for (Eigen::Index a = 0; a < k; ++a) {
      c_h.col(a) = smooth.covariance.col(rows[a]);
      for (Eigen::Index b = 0; b < k; ++b) c_hh(b, a) = smooth.covariance(rows[b], rows[a]);
    }
    const Eigen::MatrixXd gain = c_h * c_hh.ldlt().solve(Eigen::MatrixXd::Identity(k, k));
    projection = Eigen::MatrixXd::Identity(m, m);
    for (Eigen::Index a = 0; a < k; ++a) projection.col(rows[a]) -= gain.col(a);
  }
  /// `values` (interior rows x any columns) held.
  template <typename Matrix>
  void apply(Matrix* values) const {
    if (rows.empty()) return;
    *values = projection * *values;
    for (int row : rows) values->row(row).setZero();
  }

  std::vector<int> rows;
  Eigen::MatrixXd projection;
};

void clampToLimits(const RobotModel& model, JointPath* path) {
  const auto& limits = model.limits();
  for (std::size_t i = 1; i + 1 < path->size(); ++i) {
    Eigen::VectorXd& q = (*path)[i];
    for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = std::clamp(q[j], limits[j].lower, limits[j].upper);
  }
}

/// The STOMP update from the rollouts' noise and per-waypoint costs: per waypoint, the noise weighted by
/// exp(-h * normalised cost), then smoothed and kept at zero on the held waypoints.
JointPath stompUpdate(const JointPath& path, const std::vector<std::vector<Eigen::VectorXd>>& noise,
                      const std::vector<Eigen::VectorXd>& costs, const SmoothNoise& smooth, double sensitivity,
                      const Hold& hold) {
  const int m = static_cast<int>(path.size()) - 2;
  const int dof = static_cast<int>(path.front().size());
  const std::size_t k = noise.size();
  Eigen::MatrixXd raw = Eigen::MatrixXd::Zero(m, dof);  // interior waypoint x joint
  std::vector<double> weight(k);
  for (int i = 0; i < m; ++i) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t r = 0; r < k; ++r) {
      lo = std::min(lo, costs[r][i + 1]);
      hi = std::max(hi, costs[r][i + 1]);
    }
    std::fill(weight.begin(), weight.end(), 1.0);
    double total = 0.0;
    for (std::size_t r = 0; r < k; ++r) {
      if (hi > lo) weight[r] = std::exp(-sensitivity * (costs[r][i + 1] - lo) / (hi - lo));
      total += weight[r];
    }
    for (std::size_t r = 0; r < k; ++r) {
      for (int j = 0; j < dof; ++j) raw(i, j) += weight[r] / total * noise[r][j][i];
    }
  }
  Eigen::MatrixXd step = smooth.smoothing * raw;
  hold.apply(&step);
  JointPath next = path;
  for (int i = 0; i < m; ++i) next[i + 1] += step.row(i).transpose();
  return next;
}

/// sum over joints of max(0, 0.1 - jointLimitMargin)^2 (unbounded joints do not count).
double jointMarginCost(const RobotModel& model, const Eigen::VectorXd& q) {
  double c = 0.0;
  const auto& limits = model.limits();
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    if (isBounded(limits[j])) c += std::pow(std::max(0.0, 0.1 - jointLimitMargin(q[j], limits[j])), 2);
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
  const SmoothNoise& smooth = smoothNoise(m);
  const Hold hold(smooth, heldRows(settings.held_waypoints, m));
  // Buffers of every iteration, refilled in place.
  std::vector<std::vector<Eigen::VectorXd>> noise(settings.rollouts, std::vector<Eigen::VectorXd>(dof));
  std::vector<Eigen::VectorXd> rollout_costs(settings.rollouts);
  std::vector<JointPath> rollouts(settings.rollouts, seed);
  double sd = settings.noise;
  for (int iteration = 0; iteration < settings.iterations; ++iteration, sd *= settings.noise_decay) {
    int best = -1;
    double best_rollout_cost = std::numeric_limits<double>::infinity();
    for (int r = 0; r < settings.rollouts; ++r) {
      JointPath& rollout = rollouts[r];
      for (std::size_t i = 0; i < rollout.size(); ++i) rollout[i] = result.path[i];
      for (int j = 0; j < dof; ++j) {
        smooth.draw(sd, rng, &noise[r][j]);
        hold.apply(&noise[r][j]);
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
        best = r;
      }
    }
    JointPath best_rollout;
    if (best >= 0) best_rollout = rollouts[best];
    JointPath update = stompUpdate(result.path, noise, rollout_costs, smooth, settings.sensitivity, hold);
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
  w.tilt = logUniform(1.0, 30.0);
  w.overhang = maybe(20.0, 200.0);
  w.approach = maybe(20.0, 200.0);
  w.approach_radius = 0.1 + 0.15 * unit(rng);
  w.joint_margin = logUniform(30.0, 300.0);
  w.length = logUniform(0.05, 0.5);
  w.smoothness = logUniform(0.5, 5.0);
  return w;
}

double pointToShapeDistance(const SceneObject& object, const Eigen::Vector3d& point) {
  return localShapeDistance(object.shape, object.pose.inverse() * point);
}

double localShapeDistance(const Shape& shape, const Eigen::Vector3d& p) {
  const Eigen::Vector3d& d = shape.dimensions;
  switch (shape.type) {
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

namespace {

/// The scene data of the geometric costs, computed once per cost function: footprints (convex hulls) and inverse
/// poses of the objects, so that a waypoint's cost needs no per-query geometry beyond distances.
class GeometricCostModel {
 public:
  GeometricCostModel(const RobotModel& model, const Scene& scene, const GeometricCostWeights& weights)
      : model_(&model),
        held_(&scene.held),
        weights_(weights),
        footprints_(objectFootprints(scene)),
        held_radius_(scene.held.shape.boundingRadius()),
        goal_(scene.goal.translation()) {
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const SceneObject& o = scene.objects[k];
      if (!o.is_table) {
        obstacles_.push_back({&o, o.pose.inverse(), o.pose.translation(), o.shape.boundingRadius(), &footprints_[k]});
      }
    }
  }

  const Eigen::Isometry3d& grasp() const { return held_->grasp; }
  /// Whether the costs need the arm points of every waypoint.
  bool needsArms() const { return weights_.posture > 0.0; }

  /// Costs of `path` from the held object's pose (`objects`) and the collision judgement (`colliding`) at every
  /// waypoint.
  Eigen::VectorXd costs(const JointPath& path, const std::vector<Eigen::Isometry3d>& objects,
                        const std::vector<ArmPoints>& arms, const std::vector<char>& colliding) const {
    Eigen::VectorXd costs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(path.size()));
    if (path.empty()) return costs;
    const Eigen::Vector3d start_axis = objects.front().rotation().col(2);
    for (std::size_t i = 0; i < path.size(); ++i) {
      double c = waypointCost(path, objects, i, start_axis);
      if (!arms.empty()) c += weights_.posture * postureCost(arms[i]);
      if (colliding[i]) c += weights_.collision;
      costs[static_cast<Eigen::Index>(i)] = c;
    }
    return costs;
  }

 private:
  struct Obstacle {
    const SceneObject* object;
    Eigen::Isometry3d inverse_pose;
    Eigen::Vector3d centre;  ///< of a sphere around the shape
    double radius;
    const ObjectFootprint* footprint;
  };

  /// True only when the obstacle's shape is farther than `limit` from `point` for certain (a bounding sphere test
  /// whose slack covers rounding); false: unknown.
  static bool fartherThan(const Obstacle& obstacle, const Eigen::Vector3d& point, double limit) {
    constexpr double kSlack = 1e-9;
    const double reach = obstacle.radius + limit + kSlack;
    return limit >= 0.0 && (point - obstacle.centre).squaredNorm() > reach * reach;
  }

  /// Distance from a point (scene frame) to the obstacle's shape: pointToShapeDistance with the inverse pose kept.
  static double shapeDistance(const Obstacle& obstacle, const Eigen::Vector3d& point) {
    return localShapeDistance(obstacle.object->shape, obstacle.inverse_pose * point);
  }

  /// The posture term (GeometricCostWeights::posture) of one waypoint's arm points, unweighted.
  double postureCost(const ArmPoints& arm) const {
    const Eigen::Vector3d upper = arm.elbow - arm.shoulder;
    const double length = upper.norm();
    const double elevation = length > 1e-9 ? std::asin(std::clamp(upper.z() / length, -1.0, 1.0)) : 0.0;
    const double reach = length + (arm.wrist - arm.elbow).norm();
    const double behind = reach > 1e-9 ? (arm.shoulder.x() - arm.wrist.x()) / reach : 0.0;
    return std::pow(std::max(0.0, elevation - weights_.posture_elevation), 2) + std::pow(std::max(0.0, behind), 2);
  }

  /// Every cost of waypoint i but the collision and posture costs.
  double waypointCost(const JointPath& path, const std::vector<Eigen::Isometry3d>& objects, std::size_t i,
                      const Eigen::Vector3d& start_axis) const {
    const GeometricCostWeights& w = weights_;
    double c = jointMarginCost(*model_, path[i]) * w.joint_margin;
    const Eigen::Isometry3d& object = objects[i];
    const Eigen::Vector3d centre = object.translation();
    const bool near_goal = (centre - goal_).norm() < w.approach_radius;
    if (near_goal && w.approach > 0.0 && i + 1 < path.size()) {
      c += w.approach * (objects[i + 1].translation() - centre).head<2>().squaredNorm();
    }
    const Eigen::Vector2d xy = centre.head<2>();
    // Beyond `limit` an obstacle's clearance and overhang terms are exactly +0 (c stays as it is), so the bound tests
    // skip only additions that change nothing.
    const double limit = held_radius_ + w.clearance_margin;
    for (const Obstacle& o : obstacles_) {
      if (w.clearance > 0.0 && !fartherThan(o, centre, limit)) {
        const double gap = shapeDistance(o, centre) - held_radius_;
        c += w.clearance * std::pow(std::max(0.0, w.clearance_margin - gap), 2);
      }
      if (w.overhang > 0.0 && o.footprint->top() < centre.z() && !o.footprint->fartherThan(xy, limit)) {
        const double reach = held_radius_ + w.clearance_margin - o.footprint->distance(xy);
        c += w.overhang * std::pow(std::max(0.0, reach), 2);
      }
    }
    if (w.height > 0.0) {
      const double below = surfaceHeight(footprints_, xy, held_radius_);
      const double bottom = centre.z() - held_->shape.verticalHalfExtent(object.rotation());
      if (std::isfinite(below)) c += w.height * std::pow(std::max(0.0, bottom - below - w.height_target), 2);
    }
    if (w.tilt > 0.0 && !near_goal) c += w.tilt * (1.0 - object.rotation().col(2).dot(start_axis));
    if (i + 1 < path.size()) c += w.length * (path[i + 1] - path[i]).squaredNorm();
    if (i > 0 && i + 1 < path.size()) {
      c += w.smoothness * (path[i - 1] - 2.0 * path[i] + path[i + 1]).squaredNorm() * path.size();
    }
    return c;
  }

  const RobotModel* model_;
  const HeldObject* held_;
  GeometricCostWeights weights_;
  std::vector<ObjectFootprint> footprints_;  ///< of every scene object, tables included
  std::vector<Obstacle> obstacles_;          ///< the non-table objects
  double held_radius_;
  Eigen::Vector3d goal_;
};

}  // namespace

WaypointCosts geometricCosts(const RobotModel& model, const Scene& scene, const GeometricCostWeights& weights,
                             std::function<bool(const Eigen::VectorXd&)> in_collision) {
  auto cost_model = std::make_shared<const GeometricCostModel>(model, scene, weights);
  return [&model, cost_model, in_collision = std::move(in_collision)](const JointPath& path) {
    std::vector<Eigen::Isometry3d> objects, frames;
    std::vector<ArmPoints> arms;
    objects.reserve(path.size());
    for (const Eigen::VectorXd& q : path) {
      model.forwardKinematics(q, &frames);
      objects.push_back(model.toolPose(frames) * cost_model->grasp());
      if (cost_model->needsArms()) arms.push_back(model.armPoints(frames));
    }
    std::vector<char> colliding(path.size(), 0);
    if (in_collision) {
      for (std::size_t i = 0; i < path.size(); ++i) colliding[i] = in_collision(path[i]) ? 1 : 0;
    }
    return cost_model->costs(path, objects, arms, colliding);
  };
}

WaypointCosts geometricCosts(const Scene& scene, const GeometricCostWeights& weights, CollisionWorld& world) {
  const RobotModel& model = world.model();
  auto cost_model = std::make_shared<const GeometricCostModel>(model, scene, weights);
  return [&model, &world, cost_model](const JointPath& path) {
    std::vector<Eigen::Isometry3d> objects;
    std::vector<ArmPoints> arms;
    objects.reserve(path.size());
    std::vector<char> colliding(path.size(), 0);
    for (std::size_t i = 0; i < path.size(); ++i) {
      colliding[i] = world.inCollision(path[i]) ? 1 : 0;
      objects.push_back(model.toolPose(world.lastFrames()) * cost_model->grasp());
      if (cost_model->needsArms()) arms.push_back(model.armPoints(world.lastFrames()));
    }
    return cost_model->costs(path, objects, arms, colliding);
  };
}

}  // namespace coactive
