#include "coactive_planner/path_tools.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace coactive {
namespace {

JointPath distinctVertices(const JointPath& path) {
  JointPath vertices;
  for (const Eigen::VectorXd& q : path) {
    if (vertices.empty() || (q - vertices.back()).norm() > 1e-9) vertices.push_back(q);
  }
  if (vertices.size() == 1 && path.size() > 1) vertices.push_back(path.back());
  return vertices;
}

}  // namespace

JointPath resamplePath(const JointPath& path, int count) {
  count = std::max(count, 2);
  if (path.empty()) return {};
  JointPath vertices = distinctVertices(path);
  if (vertices.size() == 1) return JointPath(count, vertices.front());
  const int segments = static_cast<int>(vertices.size()) - 1;
  std::vector<double> lengths(segments);
  for (int i = 0; i < segments; ++i) lengths[i] = (vertices[i + 1] - vertices[i]).norm();
  const double total = std::accumulate(lengths.begin(), lengths.end(), 0.0);

  JointPath result;
  result.reserve(count);
  if (static_cast<int>(vertices.size()) <= count) {
    // Keep every vertex; give each segment at least one interval and share the rest by largest remainder.
    const int extra = count - 1 - segments;
    std::vector<int> intervals(segments, 1);
    std::vector<std::pair<double, int>> remainders;
    int assigned = 0;
    for (int i = 0; i < segments; ++i) {
      const double share = total > 0.0 ? extra * lengths[i] / total : static_cast<double>(extra) / segments;
      const int whole = static_cast<int>(std::floor(share));
      intervals[i] += whole;
      assigned += whole;
      remainders.push_back({share - whole, i});
    }
    std::stable_sort(remainders.begin(), remainders.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (int k = 0; k < extra - assigned; ++k) ++intervals[remainders[k % segments].second];
    for (int i = 0; i < segments; ++i) {
      for (int j = 0; j < intervals[i]; ++j) {
        result.push_back(vertices[i] + (vertices[i + 1] - vertices[i]) * (static_cast<double>(j) / intervals[i]));
      }
    }
    result.push_back(vertices.back());
    return result;
  }

  int segment = 0;
  double covered = 0.0;
  result.push_back(vertices.front());
  for (int k = 1; k < count - 1; ++k) {
    const double target = total * k / (count - 1);
    while (segment < segments - 1 && covered + lengths[segment] < target) covered += lengths[segment++];
    const double t = lengths[segment] > 0.0 ? std::clamp((target - covered) / lengths[segment], 0.0, 1.0) : 0.0;
    result.push_back(vertices[segment] + (vertices[segment + 1] - vertices[segment]) * t);
  }
  result.push_back(vertices.back());
  return result;
}

JointPath densifyPath(const JointPath& path, double max_step) {
  if (path.size() < 2) return path;
  JointPath result{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd delta = path[i] - path[i - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / max_step)));
    for (int k = 1; k <= steps; ++k) result.push_back(path[i - 1] + delta * (static_cast<double>(k) / steps));
  }
  return result;
}

double meanJointDistance(const JointPath& a, const JointPath& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += (a[i] - b[i]).norm();
  return sum / static_cast<double>(n);
}

namespace {

/// Joint velocities of each segment and accelerations at each waypoint of a timed joint path (timeParameterize).
class SegmentTiming {
 public:
  SegmentTiming(const std::vector<Waypoint>& waypoints, std::vector<double> durations)
      : waypoints_(waypoints), durations_(std::move(durations)) {}

  std::size_t segments() const { return durations_.size(); }
  std::vector<double>& durations() { return durations_; }
  /// Velocity of `joint` on segment k.
  double velocity(std::size_t k, int joint) const {
    return (waypoints_[k + 1].positions[joint] - waypoints_[k].positions[joint]) / durations_[k];
  }
  /// Acceleration of `joint` at waypoint i (from and to rest at the ends).
  double acceleration(std::size_t i, int joint) const {
    const double before = i == 0 ? 0.0 : velocity(i - 1, joint);
    const double after = i == segments() ? 0.0 : velocity(i, joint);
    const double span = (i == 0 ? 0.0 : durations_[i - 1]) + (i == segments() ? 0.0 : durations_[i]);
    return 2.0 * (after - before) / span;
  }
  /// max over joints of |acceleration| / limit at waypoint i.
  double excess(std::size_t i, const std::vector<double>& limits) const {
    double worst = 0.0;
    for (std::size_t j = 0; j < limits.size(); ++j) {
      worst = std::max(worst, std::abs(acceleration(i, static_cast<int>(j))) / limits[j]);
    }
    return worst;
  }

 private:
  const std::vector<Waypoint>& waypoints_;
  std::vector<double> durations_;
};

}  // namespace

void timeParameterize(const RobotModel& model, double velocity_scaling, Trajectory* trajectory,
                      double min_segment_time) {
  auto& waypoints = trajectory->waypoints;
  if (waypoints.empty()) return;
  const auto& limits = model.limits();
  const int dof = static_cast<int>(waypoints.front().positions.size());
  std::vector<double> max_acceleration;
  for (int j = 0; j < dof; ++j) max_acceleration.push_back(velocity_scaling * limits[j].acceleration);

  std::vector<double> durations;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    double duration = min_segment_time;
    const Eigen::VectorXd delta = waypoints[i].positions - waypoints[i - 1].positions;
    for (int j = 0; j < delta.size(); ++j) {
      duration = std::max(duration, std::abs(delta[j]) / (velocity_scaling * limits[j].velocity));
    }
    durations.push_back(duration);
  }
  SegmentTiming timing(waypoints, std::move(durations));
  constexpr double kSlack = 1.0 + 1e-9;
  bool within = timing.segments() == 0;
  for (int sweep = 0; sweep < 100 && !within; ++sweep) {
    within = true;
    for (std::size_t i = 0; i <= timing.segments(); ++i) {
      const double excess = timing.excess(i, max_acceleration);
      if (excess <= kSlack) continue;
      within = false;
      const double stretch = std::sqrt(excess) * (1.0 + 1e-12);
      if (i > 0) timing.durations()[i - 1] *= stretch;
      if (i < timing.segments()) timing.durations()[i] *= stretch;
    }
  }
  if (!within) {  // stretching every segment by s divides every acceleration by s^2
    double worst = 0.0;
    for (std::size_t i = 0; i <= timing.segments(); ++i) worst = std::max(worst, timing.excess(i, max_acceleration));
    if (worst > kSlack) {
      const double stretch = std::sqrt(worst) * (1.0 + 1e-12);
      for (double& d : timing.durations()) d *= stretch;
    }
  }

  waypoints.front().time = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    Waypoint& w = waypoints[i];
    if (i > 0) w.time = waypoints[i - 1].time + timing.durations()[i - 1];
    w.velocities = Eigen::VectorXd::Zero(dof);
    w.accelerations = Eigen::VectorXd::Zero(dof);
    for (int j = 0; j < dof && timing.segments() > 0; ++j) {
      const double before = i == 0 ? 0.0 : timing.velocity(i - 1, j);
      const double after = i == timing.segments() ? 0.0 : timing.velocity(i, j);
      w.velocities[j] = i == 0 || i == timing.segments() ? 0.0 : 0.5 * (before + after);
      w.accelerations[j] = timing.acceleration(i, j);
    }
  }
}

void annotate(const RobotModel& model, const HeldObject& held, Trajectory* trajectory) {
  for (Waypoint& waypoint : trajectory->waypoints) {
    waypoint.tool = model.toolPose(waypoint.positions);
    waypoint.object = waypoint.tool * held.grasp;
    const ArmPoints points = model.armPoints(waypoint.positions);
    waypoint.shoulder = points.shoulder;
    waypoint.elbow = points.elbow;
    waypoint.wrist = points.wrist;
  }
}

Trajectory makeTrajectory(const RobotModel& model, const Scene& scene, const JointPath& path, double velocity_scaling) {
  Trajectory trajectory;
  trajectory.scene_id = scene.id;
  trajectory.joint_names = model.jointNames();
  trajectory.waypoints.resize(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) trajectory.waypoints[i].positions = path[i];
  timeParameterize(model, velocity_scaling, &trajectory);
  annotate(model, scene.held, &trajectory);
  return trajectory;
}

JointPath jointPath(const Trajectory& trajectory) {
  JointPath path;
  path.reserve(trajectory.waypoints.size());
  for (const Waypoint& waypoint : trajectory.waypoints) path.push_back(waypoint.positions);
  return path;
}

Trajectory untimedTrajectory(const std::vector<std::string>& joint_names, const JointPath& path) {
  Trajectory trajectory;
  trajectory.joint_names = joint_names;
  trajectory.waypoints.resize(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) trajectory.waypoints[i].positions = path[i];
  return trajectory;
}

PathCheck checkPath(CollisionWorld& world, const JointPath& path, double resolution) {
  const RobotModel& model = world.model();
  PathCheck check;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (model.withinLimits(path[i], 1e-6)) continue;
    check.code = StatusCode::kLimitsViolated;
    check.first_invalid = static_cast<int>(i);
    for (int j = 0; j < model.dof(); ++j) {
      const JointLimits& limits = model.limits()[j];
      if (!(path[i][j] >= limits.lower - 1e-6 && path[i][j] <= limits.upper + 1e-6)) {
        check.message = "waypoint " + std::to_string(i) + ": joint '" + model.jointNames()[j] + "' at " +
                        std::to_string(path[i][j]) + " is outside [" + std::to_string(limits.lower) + ", " +
                        std::to_string(limits.upper) + "]";
        break;
      }
    }
    return check;
  }
  if (!path.empty() && world.inCollision(path.front(), &check.contact)) {
    check.code = StatusCode::kInCollision;
    check.first_invalid = 0;
    check.message = "waypoint 0: " + check.contact.body_a + " collides with " + check.contact.body_b;
    return check;
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (world.segmentInCollision(path[i], path[i + 1], resolution, &check.contact)) {
      check.code = StatusCode::kInCollision;
      check.first_invalid = static_cast<int>(i);
      check.message = "segment from waypoint " + std::to_string(i) + " to " + std::to_string(i + 1) + ": " +
                      check.contact.body_a + " collides with " + check.contact.body_b;
      return check;
    }
  }
  return check;
}

PathCheck checkTrajectory(CollisionWorld& world, const Trajectory& trajectory, double resolution) {
  PathCheck check = checkPath(world, jointPath(trajectory), resolution);
  if (!check.ok()) return check;
  const auto& limits = world.model().limits();
  const auto& waypoints = trajectory.waypoints;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double dt = waypoints[i].time - waypoints[i - 1].time;
    for (int j = 0; j < world.model().dof(); ++j) {
      const double dq = std::abs(waypoints[i].positions[j] - waypoints[i - 1].positions[j]);
      if (dq > 1e-12 && (dt <= 0.0 || dq / dt > limits[j].velocity * (1.0 + 1e-6))) {
        check.code = StatusCode::kLimitsViolated;
        check.first_invalid = static_cast<int>(i - 1);
        check.message = "segment from waypoint " + std::to_string(i - 1) + ": joint '" + world.model().jointNames()[j] +
                        "' exceeds its velocity limit " + std::to_string(limits[j].velocity);
        return check;
      }
    }
  }
  return check;
}

}  // namespace coactive
