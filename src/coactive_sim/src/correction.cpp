#include "coactive_sim/correction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coactive {
namespace sim {
namespace {

Eigen::Isometry3d uprightPose(const Eigen::Isometry3d& object) {
  Eigen::Isometry3d out = object;
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(object.linear().col(2), Eigen::Vector3d::UnitZ());
  out.linear() = (turn * Eigen::Quaterniond(object.linear())).normalized().toRotationMatrix();
  return out;
}

Eigen::Isometry3d moved(const Eigen::Isometry3d& object, const Eigen::Vector3d& offset) {
  Eigen::Isometry3d out = object;
  out.translation() += offset;
  return out;
}

}  // namespace

Status CorrectionSettings::validate() const {
  auto error = [](const std::string& field, const std::string& why) {
    return Status::error(StatusCode::kInvalidArgument, "correction settings: " + field + " " + why);
  };
  if (!std::isfinite(judgement_noise) || judgement_noise < 0.0) return error("judgement_noise", "must be >= 0");
  if (!std::isfinite(max_translation) || max_translation <= 0.0) return error("max_translation", "must be > 0");
  if (random_targets < 0) return error("random_targets", "must be >= 0");
  if (!std::isfinite(min_improvement) || min_improvement < 0.0) return error("min_improvement", "must be >= 0");
  if (!std::isfinite(satisfied_score)) return error("satisfied_score", "must be finite");
  return Status::success();
}

CorrectionSimulator::CorrectionSimulator(SimulatedExpert expert, CorrectionSettings settings)
    : expert_(std::move(expert)), settings_(settings) {}

CorrectionResponse CorrectionSimulator::respond(const Scene& scene, const Trajectory& top,
                                                const WaypointCorrector& corrector, std::mt19937& rng) const {
  CorrectionResponse response;
  const UserJudgement judgement(settings_.judgement_noise);
  const PenaltyBreakdown breakdown = expert_.evaluate(scene, top);
  const double top_score = judgement.perceive(breakdown.score, rng);
  if (settings_.stop_when_satisfied && top_score >= settings_.satisfied_score) {
    response.outcome = FeedbackResponse::Outcome::kSatisfied;
    return response;
  }
  const int n = static_cast<int>(top.size());
  if (n < 3) return response;

  const Eigen::Vector3d first = top.waypoints.front().object.translation();
  const Eigen::Vector3d last = top.waypoints.back().object.translation();
  auto lineOffset = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    const Eigen::Vector3d d = last - first;
    const double len2 = d.squaredNorm();
    const double u = len2 > 1e-12 ? std::clamp((p - first).dot(d) / len2, 0.0, 1.0) : 0.0;
    return first + u * d - p;
  };

  int worst = -1;
  double worst_cost = 0.0;
  for (int j = 1; j + 1 < n; ++j) {
    const double cost = breakdown.waypoint_cost[j] > 0.0 ? judgement.perceive(breakdown.waypoint_cost[j], rng) : 0.0;
    if (cost > worst_cost) {
      worst_cost = cost;
      worst = j;
    }
  }
  if (worst < 0) {
    double farthest = -1.0;
    for (int j = 1; j + 1 < n; ++j) {
      const double d = lineOffset(top.waypoints[j].object.translation()).norm();
      if (d > farthest) {
        farthest = d;
        worst = j;
      }
    }
  }
  response.waypoint = worst;

  const Waypoint& wp = top.waypoints[worst];
  const Eigen::Isometry3d grasp_inverse = (wp.tool.inverse() * wp.object).inverse();
  const double step = settings_.max_translation;
  std::vector<Eigen::Isometry3d> objects;
  objects.push_back(uprightPose(wp.object));
  objects.push_back(moved(wp.object, Eigen::Vector3d(0.0, 0.0, step)));
  objects.push_back(moved(wp.object, Eigen::Vector3d(0.0, 0.0, -step)));
  const Eigen::Vector3d to_line = lineOffset(wp.object.translation());
  if (to_line.norm() > 1e-6) {
    objects.push_back(moved(wp.object, to_line.normalized() * std::min(step, to_line.norm())));
  }
  const SceneObject* nearest_human = nullptr;
  double human_distance = std::numeric_limits<double>::infinity();
  for (const SceneObject& o : scene.objects) {
    if (!(o.is_human || has(o.attributes, Attribute::kHuman)) || !isFinite(o.pose)) continue;
    const double d = (o.pose.translation() - wp.object.translation()).head<2>().norm();
    if (d < human_distance) {
      human_distance = d;
      nearest_human = &o;
    }
  }
  if (nearest_human != nullptr && human_distance > 1e-6) {
    Eigen::Vector3d away = wp.object.translation() - nearest_human->pose.translation();
    away.z() = 0.0;
    objects.push_back(moved(wp.object, away.normalized() * step));
  }
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < settings_.random_targets; ++k) {
    Eigen::Vector3d direction(gauss(rng), gauss(rng), gauss(rng));
    if (direction.norm() < 1e-9) direction = Eigen::Vector3d::UnitZ();
    const double radius = step * std::cbrt(unit(rng));
    Eigen::Isometry3d target = moved(wp.object, direction.normalized() * radius);
    if (unit(rng) < 0.5) target = uprightPose(target);
    objects.push_back(target);
  }

  double best_score = top_score + settings_.min_improvement;
  for (const Eigen::Isometry3d& object : objects) {
    ++response.targets;
    Result<Trajectory> corrected = corrector(top, worst, object * grasp_inverse);
    if (!corrected.ok()) {
      ++response.corrector_failures;
      continue;
    }
    const double s = judgement.perceive(expert_.score(scene, corrected.value()), rng);
    if (s > best_score) {
      best_score = s;
      response.outcome = FeedbackResponse::Outcome::kBetter;
      response.corrected = std::move(corrected).value();
    }
  }
  return response;
}

}  // namespace sim
}  // namespace coactive
