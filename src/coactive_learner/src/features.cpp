#include "coactive_learner/features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "coactive_core/parallel.h"

namespace coactive {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "positions are read as a stride-3 array");

double capped(double distance, double cap) { return std::min(distance, cap) / cap; }

bool finite(const Waypoint& w) {
  return std::isfinite(w.time) && isFinite(w.object) && w.shoulder.allFinite() && w.elbow.allFinite() &&
         w.wrist.allFinite();
}

struct Cylindrical {
  double r, theta, z;
};

Cylindrical cylindrical(const Eigen::Vector3d& point, const Eigen::Vector3d& origin) {
  const Eigen::Vector3d d = point - origin;
  return {std::hypot(d.x(), d.y()), std::atan2(d.y(), d.x()), d.z()};
}

}  // namespace

Status FeatureSettings::validate() const {
  if (!std::isfinite(tau) || tau <= 0.0) {
    return Status::error(StatusCode::kInvalidArgument,
                         "features.tau must be finite and positive, got " + std::to_string(tau));
  }
  if (num_waypoints < 6 || num_waypoints % 3 != 0) {
    return Status::error(StatusCode::kInvalidArgument,
                         "features.num_waypoints must be a multiple of 3 and at least "
                         "6, got " +
                             std::to_string(num_waypoints));
  }
  return Status::success();
}

Result<std::shared_ptr<const PreparedScene>> PreparedScene::make(const Scene& scene) {
  auto prepared = std::make_shared<PreparedScene>();
  prepared->scene_id_ = scene.id;
  Status status = scene.held.shape.validate("held object '" + scene.held.name + "'");
  if (!status.ok()) return status;
  if (!isFinite(scene.held.grasp)) {
    return Status::error(StatusCode::kNonFinite, "held object grasp pose contains NaN or infinity");
  }
  if (!isFinite(scene.goal)) return Status::error(StatusCode::kNonFinite, "scene goal pose contains NaN or infinity");
  prepared->held_ = PlacedShape::place(scene.held.shape, Eigen::Isometry3d::Identity());
  prepared->held_.addGeometry();
  prepared->held_attributes_ = scene.held.attributes;
  prepared->goal_position_ = scene.goal.translation();
  prepared->goal_axis_ = scene.goal.linear().col(2).normalized();
  prepared->objects_.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const std::string where = "objects[" + std::to_string(i) + "] '" + object.id + "'";
    status = object.shape.validate(where);
    if (!status.ok()) return status;
    if (!isFinite(object.pose)) return Status::error(StatusCode::kNonFinite, where + ": pose contains NaN or infinity");
    Object entry;
    entry.placed = PlacedShape::place(object.shape, object.pose);
    entry.placed.addGeometry();
    entry.attributes = object.attributes;
    if (object.is_human) entry.attributes.set(static_cast<int>(Attribute::kHuman));
    entry.table = object.is_table;
    prepared->objects_.push_back(std::move(entry));
  }
  return std::shared_ptr<const PreparedScene>(std::move(prepared));
}

FeatureExtractor::FeatureExtractor(const FeatureSettings& settings)
    : settings_(settings), spectrum_(settings.reference) {
  const Status status = settings_.validate();
  if (!status.ok()) throw std::invalid_argument(status.toString());
  const std::size_t n = settings_.num_waypoints;
  position_.resize(n);
  rotation_.resize(n);
  shoulder_.resize(n);
  elbow_.resize(n);
  wrist_.resize(n);
  vertical_.resize(n);
  horizontal_.resize(n);
  table_.resize(n);
  cosine_.resize(n);
  angle_.resize(n);
}

Result<Eigen::VectorXd> FeatureExtractor::compute(const Scene& scene, const Trajectory& trajectory) {
  Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(scene);
  if (!prepared.ok()) return prepared.status();
  Eigen::VectorXd features(kFeatureDim);
  const Status status = compute(*prepared.value(), trajectory, features);
  if (!status.ok()) return status;
  return features;
}

Status FeatureExtractor::computeRange(const PreparedScene& scene, const std::vector<Trajectory>& trajectories,
                                      std::size_t begin, std::size_t end, FeatureMatrix* out) {
  for (std::size_t i = begin; i < end; ++i) {
    Status status = compute(scene, trajectories[i], out->row(static_cast<Eigen::Index>(i)).transpose());
    if (!status.ok()) {
      status.message = "trajectories[" + std::to_string(i) + "]: " + status.message;
      return status;
    }
  }
  return Status::success();
}

Status FeatureExtractor::computeAll(const PreparedScene& scene, const std::vector<Trajectory>& trajectories,
                                    FeatureMatrix* out, int threads) {
  const std::size_t n = trajectories.size();
  out->resize(static_cast<Eigen::Index>(n), kFeatureDim);
  const std::size_t wanted = threads < 1 ? 1 : static_cast<std::size_t>(threads);
  const std::size_t chunks = std::min(wanted, std::max<std::size_t>(n, 1));
  if (chunks == 1) return computeRange(scene, trajectories, 0, n, out);
  std::vector<Status> results(chunks);
  std::vector<std::unique_ptr<FeatureExtractor>> helpers(chunks);
  parallelFor(chunks, static_cast<int>(chunks), [&](std::size_t c, int worker) {
    if (worker > 0 && !helpers[worker]) helpers[worker] = std::make_unique<FeatureExtractor>(settings_);
    FeatureExtractor& extractor = worker == 0 ? *this : *helpers[worker];
    results[c] = extractor.computeRange(scene, trajectories, c * n / chunks, (c + 1) * n / chunks, out);
  });
  for (const Status& status : results) {
    if (!status.ok()) return status;
  }
  return Status::success();
}

Status FeatureExtractor::compute(const PreparedScene& scene, const Trajectory& trajectory,
                                 Eigen::Ref<Eigen::VectorXd> out) {
  if (out.size() != kFeatureDim) {
    return Status::error(StatusCode::kDimensionMismatch, "feature output has " + std::to_string(out.size()) +
                                                             " entries, expected " + std::to_string(kFeatureDim));
  }
  if (trajectory.waypoints.empty()) {
    return Status::error(StatusCode::kInvalidArgument, "trajectory '" + trajectory.id + "' has no waypoints");
  }
  for (std::size_t i = 0; i < trajectory.waypoints.size(); ++i) {
    if (!finite(trajectory.waypoints[i])) {
      return Status::error(StatusCode::kNonFinite, "trajectory '" + trajectory.id + "' waypoint " + std::to_string(i) +
                                                       ": time, object pose, shoulder, elbow or wrist is not finite");
    }
  }
  out.setZero();
  resample(trajectory);
  const FeatureGroupMask& groups = settings_.groups;
  if (groups.object_object || groups.object_env) objectFeatures(scene, out);
  if (groups.robot) robotFeatures(out);
  if (groups.object) heldObjectFeatures(scene, out);
  return Status::success();
}

void FeatureExtractor::resample(const Trajectory& trajectory) {
  const std::vector<Waypoint>& in = trajectory.waypoints;
  const int n = static_cast<int>(in.size());
  const int count = settings_.num_waypoints;
  bool timed = n >= 2;
  for (int i = 1; i < n && timed; ++i) timed = in[i].time > in[i - 1].time;
  auto parameter = [&](int i) { return timed ? in[i].time : static_cast<double>(i); };
  const double start = parameter(0);
  const double span = parameter(n - 1) - start;

  bool already_uniform = n == count;
  for (int i = 0; i < n && already_uniform; ++i) {
    already_uniform = std::abs(parameter(i) - (start + span * i / (count - 1))) <= 1e-9 * std::max(span, 1.0);
  }
  if (already_uniform || n == 1) {
    for (int m = 0; m < count; ++m) {
      const Waypoint& w = in[n == 1 ? 0 : m];
      position_[m] = w.object.translation();
      rotation_[m] = w.object.linear();
      shoulder_[m] = w.shoulder;
      elbow_[m] = w.elbow;
      wrist_[m] = w.wrist;
    }
    return;
  }
  int segment = 0;
  for (int m = 0; m < count; ++m) {
    const double s = start + span * m / (count - 1);
    while (segment < n - 2 && parameter(segment + 1) < s) ++segment;
    const Waypoint& a = in[segment];
    const Waypoint& b = in[segment + 1];
    const double width = parameter(segment + 1) - parameter(segment);
    const double f = width > 0.0 ? std::clamp((s - parameter(segment)) / width, 0.0, 1.0) : 0.0;
    position_[m] = (1.0 - f) * a.object.translation() + f * b.object.translation();
    const Eigen::Quaterniond qa(a.object.linear());
    const Eigen::Quaterniond qb(b.object.linear());
    rotation_[m] = qa.slerp(f, qb).toRotationMatrix();
    shoulder_[m] = (1.0 - f) * a.shoulder + f * b.shoulder;
    elbow_[m] = (1.0 - f) * a.elbow + f * b.elbow;
    wrist_[m] = (1.0 - f) * a.wrist + f * b.wrist;
  }
}

void FeatureExtractor::objectFeatures(const PreparedScene& scene, Eigen::Ref<Eigen::VectorXd> out) {
  const int count = settings_.num_waypoints;
  const double tau = settings_.tau;
  const bool reference = settings_.reference;
  const bool want_edges = settings_.groups.object_object && scene.held_attributes_.any();
  const bool want_env = settings_.groups.object_env;
  const std::size_t objects = scene.objects_.size();
  edge_sums_.assign(objects, Eigen::Vector4d::Zero());
  guesses_.assign(objects, Eigen::Vector3d::UnitX());
  PlacedShape held = scene.held_;

  for (int j = 0; j < count; ++j) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation_[j];
    pose.translation() = position_[j];
    held.setPose(pose);
    const double cx = position_[j].x();
    const double cy = position_[j].y();
    double vertical = kInf, horizontal = kInf, table = kInf;
    for (std::size_t k = 0; k < objects; ++k) {
      const PreparedScene::Object& object = scene.objects_[k];
      const PlacedShape& other = object.placed;
      bool below = false;
      const double dx = cx - other.pose.translation().x();
      const double dy = cy - other.pose.translation().y();
      if ((want_env || (want_edges && object.attributes.any())) &&
          (reference || dx * dx + dy * dy <= other.bounding_radius * other.bounding_radius)) {
        const std::optional<double> top = other.topAlongVertical(cx, cy);
        if (top && *top <= held.z_min + kBelowTolerance) {
          below = true;
          vertical = std::min(vertical, std::max(0.0, held.z_min - *top));
        }
      }
      const bool edges = want_edges && object.attributes.any();
      const bool beside = want_env && !object.table && held.z_max >= other.z_min && other.z_max >= held.z_min;
      const bool table_distance = want_env && object.table;
      if (!reference && !(edges && below)) {
        // Only distances below these thresholds can change a feature; skip the pair when a bound says it is not.
        double needed = 0.0;
        if (edges) needed = tau;
        if (beside) needed = std::max(needed, std::min(horizontal, kHorizontalDistanceCap));
        if (table_distance) needed = std::max(needed, std::min(table, kTableDistanceCap));
        if (needed <= 0.0 || boundingSphereLowerBound(held, other) >= needed ||
            enclosingPrismLowerBound(held, other) >= needed) {
          continue;
        }
      }
      const ShapeDistance d = reference ? fclDistance(held, other) : shapeDistance(held, other, &guesses_[k]);
      if (edges && (below || d.distance < tau)) {
        Eigen::Vector4d& sum = edge_sums_[k];
        for (int a = 0; a < 3; ++a) sum[a] += std::max(0.0, tau - std::abs(d.vector[a])) / tau;
        if (below) sum[3] += 1.0;
      }
      if (beside) horizontal = std::min(horizontal, d.distance);
      if (table_distance) table = std::min(table, d.distance);
    }
    vertical_[j] = std::min(vertical, kVerticalDistanceCap);
    horizontal_[j] = std::min(horizontal, kHorizontalDistanceCap);
    table_[j] = std::min(table, kTableDistanceCap);
  }

  if (want_edges) {
    for (std::size_t k = 0; k < objects; ++k) {
      const AttributeSet& attributes = scene.objects_[k].attributes;
      if (attributes.none() || edge_sums_[k].isZero()) continue;
      const Eigen::Vector4d block = edge_sums_[k] / count;
      for (int p = 0; p < kNumAttributes; ++p) {
        if (!attributes.test(p)) continue;
        for (int q = 0; q < kNumAttributes; ++q) {
          if (!scene.held_attributes_.test(q)) continue;
          out.segment<kEdgeFeatures>((p * kNumAttributes + q) * kEdgeFeatures) += block;
        }
      }
    }
  }

  if (!settings_.groups.object_env) return;
  const int third = count / 3;
  double sum_h = 0.0, sum_v = 0.0;
  for (int j = 0; j < count; ++j) {
    sum_h += horizontal_[j];
    sum_v += vertical_[j];
  }
  for (int t = 0; t < 3; ++t) {
    double min_v = kInf, min_h = kInf, min_table = kInf, min_goal = kInf;
    for (int j = t * third; j < (t + 1) * third; ++j) {
      min_v = std::min(min_v, vertical_[j]);
      min_h = std::min(min_h, horizontal_[j]);
      min_table = std::min(min_table, table_[j]);
      min_goal = std::min(min_goal, (position_[j] - scene.goal_position_).norm());
    }
    out[objectEnvIndex(t, EnvDistance::kVertical)] = capped(min_v, kVerticalDistanceCap);
    out[objectEnvIndex(t, EnvDistance::kHorizontal)] = capped(min_h, kHorizontalDistanceCap);
    out[objectEnvIndex(t, EnvDistance::kTable)] = capped(min_table, kTableDistanceCap);
    out[objectEnvIndex(t, EnvDistance::kGoal)] = capped(min_goal, kGoalDistanceCap);
    const BandPower power = spectrum_.bandPower(vertical_.data() + t * third, third);
    out[spectrogramIndex(t, 0)] = power.low / kVerticalPowerScaleLow;
    out[spectrogramIndex(t, 1)] = power.high / kVerticalPowerScaleHigh;
  }
  out[kMeanHorizontalIndex] = sum_h / count / kHorizontalDistanceCap;
  out[kMeanVerticalIndex] = sum_v / count / kVerticalDistanceCap;
}

void FeatureExtractor::robotFeatures(Eigen::Ref<Eigen::VectorXd> out) const {
  const int third = settings_.num_waypoints / 3;
  for (int t = 0; t < 3; ++t) {
    Cylindrical wrist_max{-kInf, -kInf, -kInf};
    Cylindrical elbow_min{kInf, kInf, kInf};
    Cylindrical elbow_z_at{0.0, 0.0, 0.0};  // elbow z where the wrist r, theta, z peak
    for (int j = t * third; j < (t + 1) * third; ++j) {
      const Cylindrical wrist = cylindrical(wrist_[j], shoulder_[j]);
      const Cylindrical elbow = cylindrical(elbow_[j], shoulder_[j]);
      if (wrist.r > wrist_max.r) {
        wrist_max.r = wrist.r;
        elbow_z_at.r = elbow.z;
      }
      if (wrist.theta > wrist_max.theta) {
        wrist_max.theta = wrist.theta;
        elbow_z_at.theta = elbow.z;
      }
      if (wrist.z > wrist_max.z) {
        wrist_max.z = wrist.z;
        elbow_z_at.z = elbow.z;
      }
      elbow_min.r = std::min(elbow_min.r, elbow.r);
      elbow_min.theta = std::min(elbow_min.theta, elbow.theta);
      elbow_min.z = std::min(elbow_min.z, elbow.z);
    }
    out[robotIndex(t, RobotFeature::kWristMaxR)] = wrist_max.r / kArmLengthScale;
    out[robotIndex(t, RobotFeature::kWristMaxTheta)] = wrist_max.theta / kAngleScale;
    out[robotIndex(t, RobotFeature::kWristMaxZ)] = wrist_max.z / kArmLengthScale;
    out[robotIndex(t, RobotFeature::kElbowMinR)] = elbow_min.r / kArmLengthScale;
    out[robotIndex(t, RobotFeature::kElbowMinTheta)] = elbow_min.theta / kAngleScale;
    out[robotIndex(t, RobotFeature::kElbowMinZ)] = elbow_min.z / kArmLengthScale;
    out[robotIndex(t, RobotFeature::kElbowZAtWristMaxR)] = elbow_z_at.r / kArmLengthScale;
    out[robotIndex(t, RobotFeature::kElbowZAtWristMaxTheta)] = elbow_z_at.theta / kArmLengthScale;
    out[robotIndex(t, RobotFeature::kElbowZAtWristMaxZ)] = elbow_z_at.z / kArmLengthScale;
  }
}

void FeatureExtractor::heldObjectFeatures(const PreparedScene& scene, Eigen::Ref<Eigen::VectorXd> out) {
  const int count = settings_.num_waypoints;
  const int third = count / 3;
  double overall = 1.0;
  for (int j = 0; j < count; ++j) {
    cosine_[j] = std::clamp(rotation_[j].col(2).normalized().dot(scene.goal_axis_), -1.0, 1.0);
    angle_[j] = std::acos(cosine_[j]);
    overall = std::min(overall, cosine_[j]);
  }
  for (int t = 0; t < 3; ++t) {
    const int begin = t * third;
    double cosine = 1.0;
    for (int j = begin; j < begin + third; ++j) cosine = std::min(cosine, cosine_[j]);
    out[objectCosineIndex(t)] = cosine;
    for (int axis = 0; axis < 3; ++axis) {
      const BandPower power = spectrum_.bandPower(position_[begin].data() + axis, third, 3);
      const ObjectSignal signal = static_cast<ObjectSignal>(axis);
      out[objectPowerIndex(t, signal, 0)] = power.low / kPositionPowerScaleLow;
      out[objectPowerIndex(t, signal, 1)] = power.high / kPositionPowerScaleHigh;
    }
    const BandPower angle = spectrum_.bandPower(angle_.data() + begin, third);
    out[objectPowerIndex(t, ObjectSignal::kAngle, 0)] = angle.low / kAnglePowerScaleLow;
    out[objectPowerIndex(t, ObjectSignal::kAngle, 1)] = angle.high / kAnglePowerScaleHigh;
  }
  out[kObjectCosineOverallIndex] = overall;
}

}  // namespace coactive
