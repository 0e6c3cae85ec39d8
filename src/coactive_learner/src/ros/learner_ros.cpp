#include "coactive_learner/learner_ros.h"

#include <ros/serialization.h>

#include <cmath>
#include <cstdlib>
#include <exception>

#include "coactive_learner/names.h"
#include "coactive_ros/bounded_service.h"
#include "coactive_ros/conversions.h"
#include "coactive_ros/ros_params.h"

namespace coactive {
namespace {

constexpr char kLogger[] = "coactive.learner.service";

static_assert(coactive_msgs::SubmitFeedback::Request::RERANK == static_cast<int>(WeightChange::kRerank), "");
static_assert(coactive_msgs::SubmitFeedback::Request::ZERO_G == static_cast<int>(WeightChange::kZeroG), "");
static_assert(coactive_msgs::SubmitFeedback::Request::INTERACTIVE == static_cast<int>(WeightChange::kInteractive), "");

template <typename Response>
bool reply(Response& res, const Status& status) {
  res.status = conversions::toMsg(status);
  return true;
}

Status sizeError(const std::string& field, std::size_t size, std::size_t cap) {
  return Status::error(StatusCode::kRequestTooLarge,
                       field + " has " + std::to_string(size) + " entries, the cap is " + std::to_string(cap));
}

coactive_msgs::Weights weightsMsg(const std::string& profile, const WeightVersion& v) {
  coactive_msgs::Weights msg;
  msg.profile = profile;
  msg.version = v.version;
  msg.object_object = v.object;
  msg.environment = v.environment;
  return msg;
}

}  // namespace

template <typename Response, typename Call>
bool LearnerRos::replyVersion(Response& res, const Call& call) {
  try {
    Result<WeightStore::VersionPtr> v = call();
    logNewKeptFailures();  // a reset or rollback forgets kept corrections
    if (!v.ok()) return reply(res, v.status());
    res.version = v.value()->version;
    return reply(res, Status::success());
  } catch (const std::exception& e) {
    return reply(res, Status::error(StatusCode::kInternalError, std::string("unexpected exception: ") + e.what()));
  }
}

std::string defaultStoreDirectory() {
  const char* ros_home = std::getenv("ROS_HOME");
  if (ros_home && *ros_home) return std::string(ros_home) + "/coactive_learner";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.ros/coactive_learner";
}

Result<LearnerNodeSettings> loadLearnerNodeSettings(const ros::NodeHandle& nh) {
  namespace n = learner_names;
  LearnerNodeSettings s;
  LearnerServiceSettings& service = s.service;
  using namespace ros_params;
  int threads = s.threads;
  int snapshot_every = static_cast<int>(s.snapshot_every);
  int max_trajectories = static_cast<int>(service.max_trajectories);
  int max_waypoints = static_cast<int>(service.max_waypoints);
  int max_objects = static_cast<int>(service.max_objects);
  int max_joints = static_cast<int>(service.max_joints);
  int tie_seed = static_cast<int>(service.tie_seed);
  int feature_waypoints = service.features.num_waypoints;
  int max_feedback_bytes = static_cast<int>(s.max_feedback_bytes);
  int archive_max_journals = static_cast<int>(s.archive_max_journals);
  int archive_max_megabytes = static_cast<int>(s.archive_max_bytes >> 20);
  int request_id_window = static_cast<int>(s.request_id_window);
  int max_request_bytes = static_cast<int>(s.max_request_bytes);
  int max_kept_per_task = static_cast<int>(s.max_kept_per_task);
  Status status = readString(nh, n::kStoreDirParam, &s.store_dir);
  if (status.ok()) status = readInt(nh, n::kThreadsParam, 1, 64, &threads);
  if (status.ok()) status = readInt(nh, n::kSnapshotEveryParam, 0, 1000000, &snapshot_every);
  if (status.ok()) status = readInt(nh, n::kMaxFeedbackBytesParam, 1024, 1 << 30, &max_feedback_bytes);
  if (status.ok()) status = readInt(nh, n::kArchiveMaxJournalsParam, 0, 1000000, &archive_max_journals);
  if (status.ok()) status = readInt(nh, n::kArchiveMaxMegabytesParam, 0, 1 << 24, &archive_max_megabytes);
  if (status.ok()) status = readInt(nh, n::kRequestIdWindowParam, 0, 1000000, &request_id_window);
  if (status.ok()) status = readInt(nh, n::kMaxRequestBytesParam, 1024, 1 << 30, &max_request_bytes);
  if (status.ok()) status = readInt(nh, n::kMaxKeptPerTaskParam, 0, 1000, &max_kept_per_task);
  if (status.ok()) status = readInt(nh, n::kMaxTrajectoriesParam, 1, 100000, &max_trajectories);
  if (status.ok()) status = readInt(nh, n::kMaxWaypointsParam, 2, 100000, &max_waypoints);
  if (status.ok()) status = readInt(nh, n::kMaxObjectsParam, 0, 100000, &max_objects);
  if (status.ok()) status = readInt(nh, n::kMaxJointsParam, 1, 1000, &max_joints);
  if (status.ok()) status = readInt(nh, n::kTieSeedParam, 0, 2147483647, &tie_seed);
  if (status.ok()) status = readInt(nh, n::kFeatureWaypointsParam, 6, 3000, &feature_waypoints);
  if (status.ok()) status = readPositiveDouble(nh, n::kStartToleranceParam, &service.start_tolerance);
  if (status.ok()) status = readPositiveDouble(nh, n::kTauParam, &service.features.tau);
  if (status.ok()) status = readBool(nh, n::kReferenceFeaturesParam, &service.features.reference);
  if (status.ok()) status = readString(nh, n::kLearnerParam, &service.learner);
  if (status.ok() && service.learner == "tpp_scaled") {
    status = readNumberList(nh, n::kFeatureScalesParam, &service.feature_scales);
  }
  if (status.ok()) status = readBool(nh, n::kAllowLearnerChangeParam, &s.allow_learner_change);
  if (!status.ok()) return status;
  s.threads = threads;
  s.snapshot_every = static_cast<std::size_t>(snapshot_every);
  s.max_feedback_bytes = static_cast<std::size_t>(max_feedback_bytes);
  s.archive_max_journals = static_cast<std::size_t>(archive_max_journals);
  s.archive_max_bytes = static_cast<std::uint64_t>(archive_max_megabytes) << 20;
  s.request_id_window = static_cast<std::size_t>(request_id_window);
  s.max_request_bytes = static_cast<std::size_t>(max_request_bytes);
  s.max_kept_per_task = static_cast<std::size_t>(max_kept_per_task);
  service.max_trajectories = static_cast<std::size_t>(max_trajectories);
  service.max_waypoints = static_cast<std::size_t>(max_waypoints);
  service.max_objects = static_cast<std::size_t>(max_objects);
  service.max_joints = static_cast<std::size_t>(max_joints);
  service.tie_seed = static_cast<std::uint64_t>(tie_seed);
  service.features.num_waypoints = feature_waypoints;
  if (feature_waypoints % 3 != 0) return badParam(nh, n::kFeatureWaypointsParam, "must be a multiple of 3");
  if (s.store_dir.empty()) s.store_dir = defaultStoreDirectory();
  status = service.validate();
  if (!status.ok() && status.message.rfind("learner", 0) == 0) {
    return Status::error(status.code, nh.resolveName(n::kFeatureScalesParam) + " / " +
                                          nh.resolveName(n::kLearnerParam) + ": " + status.message);
  }
  if (!status.ok()) return status;
  return s;
}

LearnerRos::LearnerRos(ros::NodeHandle private_nh, std::shared_ptr<LearnerService> service,
                       std::size_t max_request_bytes)
    : nh_(std::move(private_nh)), service_(std::move(service)) {
  namespace n = learner_names;
  // Every request is checked against its bytes before it is decoded (bounded_service.h).
  const std::size_t cap = max_request_bytes;
  servers_.push_back(
      advertiseBoundedService<coactive_msgs::RankTrajectories>(nh_, n::kRankService, cap, &LearnerRos::rank, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::SubmitFeedback>(nh_, n::kFeedbackService, cap,
                                                                            &LearnerRos::feedback, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::GetWeights>(nh_, n::kGetWeightsService, cap,
                                                                        &LearnerRos::getWeights, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::SetWeights>(nh_, n::kSetWeightsService, cap,
                                                                        &LearnerRos::setWeights, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::ResetWeights>(nh_, n::kResetWeightsService, cap,
                                                                          &LearnerRos::resetWeights, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::RollbackWeights>(nh_, n::kRollbackWeightsService, cap,
                                                                             &LearnerRos::rollbackWeights, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::GetKeptCorrections>(nh_, n::kGetKeptCorrectionsService, cap,
                                                                                &LearnerRos::getKeptCorrections, this));
}

Status LearnerRos::checkSceneSize(const coactive_msgs::Scene& scene) const {
  const LearnerServiceSettings& s = service_->settings();
  if (scene.objects.size() > s.max_objects) return sizeError("scene.objects", scene.objects.size(), s.max_objects);
  if (scene.joint_names.size() > s.max_joints) {
    return sizeError("scene.joint_names", scene.joint_names.size(), s.max_joints);
  }
  if (scene.start_positions.size() > s.max_joints) {
    return sizeError("scene.start_positions", scene.start_positions.size(), s.max_joints);
  }
  return Status::success();
}

Status LearnerRos::checkTrajectorySize(const coactive_msgs::Trajectory& t, const std::string& field) const {
  const LearnerServiceSettings& s = service_->settings();
  const std::size_t points = t.joint_trajectory.points.size();
  if (points > s.max_waypoints) return sizeError(field + ".joint_trajectory.points", points, s.max_waypoints);
  if (t.joint_trajectory.joint_names.size() > s.max_joints) {
    return sizeError(field + ".joint_trajectory.joint_names", t.joint_trajectory.joint_names.size(), s.max_joints);
  }
  for (std::size_t i = 0; i < points; ++i) {
    if (t.joint_trajectory.points[i].positions.size() > s.max_joints) {
      return sizeError(field + ".joint_trajectory.points[" + std::to_string(i) + "].positions",
                       t.joint_trajectory.points[i].positions.size(), s.max_joints);
    }
  }
  return Status::success();
}

bool LearnerRos::rank(coactive_msgs::RankTrajectories::Request& req, coactive_msgs::RankTrajectories::Response& res) {
  try {
    const LearnerServiceSettings& s = service_->settings();
    if (req.trajectories.size() > s.max_trajectories) {
      return reply(res, sizeError("trajectories", req.trajectories.size(), s.max_trajectories));
    }
    Status status = checkSceneSize(req.scene);
    for (std::size_t i = 0; status.ok() && i < req.trajectories.size(); ++i) {
      status = checkTrajectorySize(req.trajectories[i], "trajectories[" + std::to_string(i) + "]");
    }
    if (!status.ok()) return reply(res, status);
    Result<Scene> scene = conversions::sceneFromMsg(req.scene);
    if (!scene.ok()) return reply(res, scene.status());
    std::vector<Trajectory> trajectories;
    trajectories.reserve(req.trajectories.size());
    for (std::size_t i = 0; i < req.trajectories.size(); ++i) {
      Result<Trajectory> t = conversions::trajectoryFromMsg(req.trajectories[i]);
      if (!t.ok()) {
        Status bad = t.status();
        bad.message = "trajectories[" + std::to_string(i) + "]: " + bad.message;
        return reply(res, bad);
      }
      trajectories.push_back(std::move(t).value());
    }
    Result<RankResult> ranked = service_->rank(req.profile, scene.value(), trajectories, req.return_features);
    if (!ranked.ok()) return reply(res, ranked.status());
    const RankResult& r = ranked.value();
    res.order = r.order;
    res.scores.assign(r.scores.data(), r.scores.data() + r.scores.size());
    res.breakdown.resize(static_cast<std::size_t>(r.breakdown.rows()));
    for (Eigen::Index i = 0; i < r.breakdown.rows(); ++i) {
      coactive_msgs::FeatureBreakdown& b = res.breakdown[static_cast<std::size_t>(i)];
      b.object_object = r.breakdown(i, static_cast<int>(FeatureGroup::kObjectObject));
      b.robot = r.breakdown(i, static_cast<int>(FeatureGroup::kRobot));
      b.object = r.breakdown(i, static_cast<int>(FeatureGroup::kObject));
      b.object_env = r.breakdown(i, static_cast<int>(FeatureGroup::kObjectEnv));
    }
    res.weight_version = r.weight_version;
    if (req.return_features) {
      res.feature_dim = kFeatureDim;
      res.features.assign(r.features.data(), r.features.data() + r.features.size());
    }
    return reply(res, Status::success());
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED(kLogger, "rank: unexpected exception: %s", e.what());
    return reply(res, Status::error(StatusCode::kInternalError, std::string("unexpected exception: ") + e.what()));
  }
}

bool LearnerRos::feedback(coactive_msgs::SubmitFeedback::Request& req, coactive_msgs::SubmitFeedback::Response& res) {
  try {
    Status status = checkSceneSize(req.scene);
    if (status.ok()) status = checkTrajectorySize(req.shown, "shown");
    if (status.ok()) status = checkTrajectorySize(req.better, "better");
    if (!status.ok()) return reply(res, status);
    Result<Scene> scene = conversions::sceneFromMsg(req.scene);
    if (!scene.ok()) return reply(res, scene.status());
    Result<Trajectory> shown = conversions::trajectoryFromMsg(req.shown);
    if (!shown.ok()) return reply(res, Status::error(shown.status().code, "shown: " + shown.status().message));
    Result<Trajectory> better = conversions::trajectoryFromMsg(req.better);
    if (!better.ok()) return reply(res, Status::error(better.status().code, "better: " + better.status().message));

    // The journal keeps the whole request (profile, scene, shown, better, type, request id) as its serialized
    // message, so the store's payload cap is the cap on feedback requests.
    const std::uint32_t length = ros::serialization::serializationLength(req);
    const std::size_t cap = service_->store().settings().max_payload_bytes;
    if (length > cap) {
      return reply(res, Status::error(StatusCode::kRequestTooLarge,
                                      "the feedback request is " + std::to_string(length) +
                                          " bytes serialized, the journal takes at most " + std::to_string(cap) +
                                          " (parameter " + learner_names::kMaxFeedbackBytesParam + ")"));
    }
    std::string payload(length, '\0');
    ros::serialization::OStream stream(reinterpret_cast<std::uint8_t*>(&payload[0]), length);
    ros::serialization::serialize(stream, req);

    Result<WeightStore::VersionPtr> version = service_->feedback(req.profile, scene.value(), shown.value(),
                                                                 better.value(), req.type, payload, req.request_id);
    const std::uint64_t failures = service_->store().maintenanceFailures();
    std::uint64_t logged = logged_maintenance_failures_.load();
    if (failures > logged && logged_maintenance_failures_.compare_exchange_strong(logged, failures)) {
      ROS_WARN_NAMED(kLogger,
                     "weight store %s: journal rotation / snapshot failed (%lu so far): %s; acknowledged feedback "
                     "stays durable in the journal, the rotation is retried after the next write",
                     service_->store().directory().c_str(), static_cast<unsigned long>(failures),
                     service_->store().lastMaintenanceStatus().toString().c_str());
    }
    if (!version.ok()) {
      if (version.status().code == StatusCode::kStoreError) {
        ROS_ERROR_NAMED(kLogger, "feedback for %s not stored: %s", req.profile.c_str(),
                        version.status().message.c_str());
      }
      return reply(res, version.status());
    }
    logNewKeptFailures();
    res.version = version.value()->version;
    ROS_DEBUG_NAMED(kLogger, "feedback %s for %s: version %lu", weightChangeName(static_cast<WeightChange>(req.type)),
                    req.profile.c_str(), static_cast<unsigned long>(res.version));
    return reply(res, Status::success());
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED(kLogger, "feedback: unexpected exception: %s", e.what());
    return reply(res, Status::error(StatusCode::kInternalError, std::string("unexpected exception: ") + e.what()));
  }
}

bool LearnerRos::getWeights(coactive_msgs::GetWeights::Request& req, coactive_msgs::GetWeights::Response& res) {
  try {
    Result<WeightStore::VersionPtr> latest = service_->weights(req.profile, 0, true);
    if (!latest.ok()) return reply(res, latest.status());
    res.latest_version = latest.value()->version;
    Result<WeightStore::VersionPtr> v = service_->weights(req.profile, req.version, req.latest || req.version == 0);
    if (!v.ok()) return reply(res, v.status());
    res.weights = weightsMsg(req.profile, *v.value());
    return reply(res, Status::success());
  } catch (const std::exception& e) {
    return reply(res, Status::error(StatusCode::kInternalError, std::string("unexpected exception: ") + e.what()));
  }
}

bool LearnerRos::setWeights(coactive_msgs::SetWeights::Request& req, coactive_msgs::SetWeights::Response& res) {
  return replyVersion(res, [&] { return service_->setWeights(req.profile, req.object_object, req.environment); });
}

bool LearnerRos::resetWeights(coactive_msgs::ResetWeights::Request& req, coactive_msgs::ResetWeights::Response& res) {
  return replyVersion(res, [&] { return service_->resetWeights(req.profile); });
}

bool LearnerRos::rollbackWeights(coactive_msgs::RollbackWeights::Request& req,
                                 coactive_msgs::RollbackWeights::Response& res) {
  return replyVersion(res, [&] { return service_->rollbackWeights(req.profile, req.version); });
}

bool LearnerRos::getKeptCorrections(coactive_msgs::GetKeptCorrections::Request& req,
                                    coactive_msgs::GetKeptCorrections::Response& res) {
  try {
    const Status size = checkSceneSize(req.scene);
    if (!size.ok()) return reply(res, size);
    Result<Scene> scene = conversions::sceneFromMsg(req.scene);
    if (!scene.ok()) return reply(res, scene.status());
    Result<std::vector<KeptCorrection>> kept = service_->keptCorrections(req.profile, scene.value());
    if (!kept.ok()) {
      if (kept.status().code == StatusCode::kStoreError) {
        ROS_ERROR_NAMED(kLogger, "kept corrections of %s: %s", req.profile.c_str(), kept.status().message.c_str());
      }
      return reply(res, kept.status());
    }
    for (const KeptCorrection& entry : kept.value()) {
      res.trajectories.push_back(conversions::toMsg(entry.trajectory));
      res.weight_versions.push_back(entry.weight_version);
    }
    return reply(res, Status::success());
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED(kLogger, "get_kept_corrections: unexpected exception: %s", e.what());
    return reply(res, Status::error(StatusCode::kInternalError, std::string("unexpected exception: ") + e.what()));
  }
}

void LearnerRos::logNewKeptFailures() {
  const std::uint64_t failures = service_->keptFailures();
  std::uint64_t logged = logged_kept_failures_.load();
  if (failures > logged && logged_kept_failures_.compare_exchange_strong(logged, failures)) {
    ROS_WARN_NAMED(kLogger,
                   "kept corrections: %lu failure(s) so far, the last: %s; the weights are stored, only the offer of "
                   "the corrected trajectory again is affected",
                   static_cast<unsigned long>(failures), service_->lastKeptFailure().toString().c_str());
  }
}

}  // namespace coactive
