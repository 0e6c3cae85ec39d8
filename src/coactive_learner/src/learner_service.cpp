#include "coactive_learner/learner_service.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "coactive_learner/store_io.h"
#include "coactive_learner/tpp.h"
#include "coactive_learner/tpp_variants.h"

namespace coactive {
namespace {

// Annotations farther than this from the scene origin are not an arm's poses: a unit mix-up (mm for m) or garbage.
constexpr double kMaxWorkspaceRadius = 20.0;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

bool sameTrajectory(const Trajectory& a, const Trajectory& b) {
  if (a.waypoints.size() != b.waypoints.size()) return false;
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    const Waypoint& p = a.waypoints[i];
    const Waypoint& q = b.waypoints[i];
    if (p.time != q.time || p.positions != q.positions || p.object.matrix() != q.object.matrix()) return false;
  }
  return true;
}

}  // namespace

class LearnerService::ExtractorLease {
 public:
  explicit ExtractorLease(LearnerService* service) : service_(service), extractor_(service->takeExtractor()) {}
  ~ExtractorLease() { service_->returnExtractor(std::move(extractor_)); }
  ExtractorLease(const ExtractorLease&) = delete;
  ExtractorLease& operator=(const ExtractorLease&) = delete;
  FeatureExtractor& operator*() { return *extractor_; }
  FeatureExtractor* operator->() { return extractor_.get(); }

 private:
  LearnerService* service_;
  std::unique_ptr<FeatureExtractor> extractor_;
};

Status LearnerServiceSettings::validate() const {
  auto invalid = [](const std::string& m) { return Status::error(StatusCode::kInvalidArgument, m); };
  if (max_trajectories == 0) return invalid("max_trajectories must be at least 1");
  if (max_waypoints < 2) return invalid("max_waypoints must be at least 2");
  if (max_joints == 0) return invalid("max_joints must be at least 1");
  if (!std::isfinite(start_tolerance) || start_tolerance <= 0.0) return invalid("start_tolerance must be positive");
  if (learner == "tpp_scaled") {
    const Status scales = validateFeatureScales(
        Eigen::Map<const Eigen::VectorXd>(feature_scales.data(), static_cast<Eigen::Index>(feature_scales.size())));
    if (!scales.ok()) return invalid("learner tpp_scaled: " + scales.message);
  } else if (learner != "tpp") {
    return invalid("learner must be tpp or tpp_scaled, not '" + learner + "'");
  }
  return features.validate();
}

LearnerRecord LearnerRecord::of(const LearnerServiceSettings& settings) {
  LearnerRecord record;
  record.learner = settings.learner;
  if (settings.learner == "tpp_scaled") {
    std::uint64_t h = 1469598103934665603ull;
    const auto* bytes = reinterpret_cast<const unsigned char*>(settings.feature_scales.data());
    for (std::size_t i = 0; i < settings.feature_scales.size() * sizeof(double); ++i) {
      h = (h ^ bytes[i]) * 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
    record.scales_digest = hex;
  }
  return record;
}

std::string LearnerRecord::text() const { return "learner " + learner + "\nfeature_scales " + scales_digest + "\n"; }

Result<LearnerRecord> readLearnerRecord(const std::string& store_dir) {
  const std::string path = store_dir + "/" + kLearnerRecordFile;
  std::string text;
  if (Status s = store::io::readFilePrefix(path, 4096, &text); !s.ok())
    return Status::error(StatusCode::kStoreError, s.message);
  LearnerRecord record;
  char learner[64] = {0}, digest[64] = {0};
  if (std::sscanf(text.c_str(), "learner %63s feature_scales %63s", learner, digest) != 2) {
    return Status::error(StatusCode::kStoreError, path +
                                                      " does not parse (expected 'learner <name>' and "
                                                      "'feature_scales <digest>')");
  }
  record.learner = learner;
  record.scales_digest = digest;
  return record;
}

Status reconcileLearnerRecord(const std::string& store_dir, const LearnerRecord& record, bool store_has_weights,
                              bool allow_change, std::string* previous) {
  const std::string path = store_dir + "/" + kLearnerRecordFile;
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  LearnerRecord old;
  if (exists) {
    Result<LearnerRecord> read = readLearnerRecord(store_dir);
    if (!read.ok()) return read.status();
    old = read.value();
  }
  if ((exists || store_has_weights) && old == record) {
    if (!exists) {
      const store::io::AtomicWrite w =
          store::io::writeFileAtomically(store_dir, kLearnerRecordFile, record.text(), nullptr);
      if (!w.status.ok()) return Status::error(StatusCode::kStoreError, w.status.message);
    }
    return Status::success();
  }
  if ((exists || store_has_weights) && !allow_change) {
    std::string was = old.text(), now = record.text();
    std::replace(was.begin(), was.end(), '\n', ' ');
    std::replace(now.begin(), now.end(), '\n', ' ');
    return Status::error(StatusCode::kInvalidArgument,
                         "the weights in " + store_dir + " were learned with [" + was + "], this node is set to [" +
                             now +
                             "]; use another store_dir, or set allow_learner_change to continue these "
                             "weights with the new rule (the record is then rewritten)");
  }
  if (previous != nullptr && (exists || store_has_weights)) *previous = old.text();
  const store::io::AtomicWrite w =
      store::io::writeFileAtomically(store_dir, kLearnerRecordFile, record.text(), nullptr);
  if (!w.status.ok()) return Status::error(StatusCode::kStoreError, w.status.message);
  return Status::success();
}

LearnerService::LearnerService(std::shared_ptr<WeightStore> store, LearnerServiceSettings settings,
                               std::unique_ptr<KeptCorrections> kept)
    : store_(std::move(store)), settings_(std::move(settings)), kept_(std::move(kept)) {
  if (!store_) throw std::invalid_argument("LearnerService needs a weight store");
  if (store_->settings().dim_object != static_cast<std::size_t>(kObjectObjectDim) ||
      store_->settings().dim_environment != static_cast<std::size_t>(kEnvironmentDim)) {
    throw std::invalid_argument("the weight store's dimensions are not " + std::to_string(kObjectObjectDim) + "/" +
                                std::to_string(kEnvironmentDim));
  }
  Status status = settings_.validate();
  if (!status.ok()) throw std::invalid_argument(status.toString());
  step_factor_ = Eigen::VectorXd::Ones(kFeatureDim);
  if (settings_.learner == "tpp_scaled") {
    step_factor_ =
        inverseScales(Eigen::Map<const Eigen::VectorXd>(settings_.feature_scales.data(), kFeatureDim)).cwiseAbs2();
  }
}

std::unique_ptr<FeatureExtractor> LearnerService::takeExtractor() {
  {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!pool_.empty()) {
      std::unique_ptr<FeatureExtractor> extractor = std::move(pool_.back());
      pool_.pop_back();
      return extractor;
    }
  }
  return std::make_unique<FeatureExtractor>(settings_.features);
}

void LearnerService::returnExtractor(std::unique_ptr<FeatureExtractor> extractor) {
  std::lock_guard<std::mutex> lock(pool_mutex_);
  pool_.push_back(std::move(extractor));
}

Status LearnerService::validateScene(const Scene& scene) const {
  if (scene.objects.size() > settings_.max_objects) {
    return Status::error(StatusCode::kRequestTooLarge, "scene.objects has " + std::to_string(scene.objects.size()) +
                                                           " entries, the cap is " +
                                                           std::to_string(settings_.max_objects));
  }
  if (scene.joint_names.size() > settings_.max_joints) {
    return Status::error(StatusCode::kRequestTooLarge,
                         "scene.joint_names has " + std::to_string(scene.joint_names.size()) + " entries, the cap is " +
                             std::to_string(settings_.max_joints));
  }
  return scene.validate();
}

Status LearnerService::validateTrajectory(const Scene& scene, const Trajectory& trajectory,
                                          const std::string& field) const {
  const std::size_t n = trajectory.waypoints.size();
  if (n < 2) {
    return Status::error(StatusCode::kInvalidArgument,
                         field + " has " + std::to_string(n) + " waypoints, at least 2 are needed");
  }
  if (n > settings_.max_waypoints) {
    return Status::error(StatusCode::kRequestTooLarge, field + " has " + std::to_string(n) + " waypoints, the cap is " +
                                                           std::to_string(settings_.max_waypoints));
  }
  if (trajectory.scene_id != scene.id) {
    return Status::error(StatusCode::kSceneMismatch, field + ".scene_id " + quoted(trajectory.scene_id) +
                                                         " is not the scene's id " + quoted(scene.id));
  }
  if (trajectory.joint_names.size() != scene.joint_names.size()) {
    return Status::error(StatusCode::kWrongJointCount, field + " has " + std::to_string(trajectory.joint_names.size()) +
                                                           " joint names, the scene " +
                                                           std::to_string(scene.joint_names.size()));
  }
  for (std::size_t j = 0; j < scene.joint_names.size(); ++j) {
    if (trajectory.joint_names[j] != scene.joint_names[j]) {
      return Status::error(StatusCode::kUnknownJoint, field + ".joint_names[" + std::to_string(j) + "] " +
                                                          quoted(trajectory.joint_names[j]) +
                                                          " is not the scene's joint " + quoted(scene.joint_names[j]));
    }
  }
  const std::size_t dof = scene.joint_names.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Waypoint& w = trajectory.waypoints[i];
    const std::string where = field + " waypoint " + std::to_string(i);
    if (static_cast<std::size_t>(w.positions.size()) != dof) {
      return Status::error(StatusCode::kWrongJointCount, where + " has " + std::to_string(w.positions.size()) +
                                                             " positions for " + std::to_string(dof) + " joints");
    }
    if (!std::isfinite(w.time) || !w.positions.allFinite()) {
      return Status::error(StatusCode::kNonFinite, where + ": time or positions contain NaN or infinity");
    }
    if (!isFinite(w.object) || !isFinite(w.tool) || !w.shoulder.allFinite() || !w.elbow.allFinite() ||
        !w.wrist.allFinite()) {
      return Status::error(StatusCode::kNonFinite, where + ": an annotation contains NaN or infinity");
    }
    const double reach = std::max({w.object.translation().norm(), w.tool.translation().norm(), w.shoulder.norm(),
                                   w.elbow.norm(), w.wrist.norm()});
    if (reach > kMaxWorkspaceRadius) {
      return Status::error(StatusCode::kInvalidArgument, where + ": an annotated position is " + std::to_string(reach) +
                                                             " m from the scene origin (no arm reaches beyond " +
                                                             std::to_string(kMaxWorkspaceRadius) + " m)");
    }
  }
  const Eigen::VectorXd offset = (trajectory.waypoints[0].positions - scene.start).cwiseAbs();
  Eigen::Index worst = 0;
  if (offset.maxCoeff(&worst) > settings_.start_tolerance) {
    return Status::error(StatusCode::kSceneMismatch,
                         field + " does not start at the scene's start configuration: joint " +
                             quoted(scene.joint_names[static_cast<std::size_t>(worst)]) + " differs by " +
                             std::to_string(offset[worst]) + " rad (tolerance " +
                             std::to_string(settings_.start_tolerance) + ")");
  }
  return Status::success();
}

Result<RankResult> LearnerService::rank(const std::string& profile, const Scene& scene,
                                        const std::vector<Trajectory>& trajectories, bool with_features) {
  Status status = WeightStore::validateProfile(profile, store_->settings().max_profile_length);
  if (status.ok()) status = validateScene(scene);
  if (!status.ok()) return status;
  if (trajectories.empty()) return Status::error(StatusCode::kCountOutOfRange, "trajectories is empty");
  if (trajectories.size() > settings_.max_trajectories) {
    return Status::error(StatusCode::kRequestTooLarge, "trajectories has " + std::to_string(trajectories.size()) +
                                                           " entries, the cap is " +
                                                           std::to_string(settings_.max_trajectories));
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const std::string field = "trajectories[" + std::to_string(i) + "] " + quoted(trajectories[i].id);
    status = validateTrajectory(scene, trajectories[i], field);
    if (!status.ok()) return status;
    if (trajectories[i].size() != trajectories[0].size()) {
      return Status::error(StatusCode::kWaypointCountMismatch,
                           field + " has " + std::to_string(trajectories[i].size()) +
                               " waypoints, trajectories[0] has " + std::to_string(trajectories[0].size()));
    }
    if (!trajectories[i].id.empty() && !ids.insert(trajectories[i].id).second) {
      return Status::error(StatusCode::kDuplicateId, field + ": id is used twice");
    }
  }

  Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(scene);
  if (!prepared.ok()) return prepared.status();
  FeatureMatrix features(static_cast<Eigen::Index>(trajectories.size()), kFeatureDim);
  {
    ExtractorLease extractor(this);
    status = extractor->computeAll(*prepared.value(), trajectories, &features);
  }
  if (!status.ok()) return status;
  Result<CandidateSet> candidates = CandidateSet::fromFeatures(scene, {}, std::move(features), settings_.tie_seed);
  if (!candidates.ok()) return candidates.status();

  Eigen::VectorXd w = Eigen::VectorXd::Zero(kFeatureDim);
  RankResult result;
  Result<WeightStore::VersionPtr> latest = store_->latest(profile);
  if (latest.ok()) {
    const WeightVersion& v = *latest.value();
    w.head(kObjectObjectDim) = Eigen::Map<const Eigen::VectorXd>(v.object.data(), kObjectObjectDim);
    w.tail(kEnvironmentDim) = Eigen::Map<const Eigen::VectorXd>(v.environment.data(), kEnvironmentDim);
    result.weight_version = v.version;
  } else if (latest.status().code != StatusCode::kUnknownProfile) {
    return latest.status();
  }
  TppRanker ranker;
  status = ranker.setWeights(w);
  if (!status.ok()) return status;
  Ranking ranking = coactive::rank(ranker, candidates.value());
  result.order = std::move(ranking.order);
  result.scores = std::move(ranking.scores);
  ranker.breakdown(candidates.value(), &result.breakdown);
  if (with_features) result.features = candidates->features();
  return result;
}

Result<WeightStore::VersionPtr> LearnerService::feedback(const std::string& profile, const Scene& scene,
                                                         const Trajectory& shown, const Trajectory& better,
                                                         std::uint8_t type, const std::string& payload,
                                                         const std::string& request_id) {
  const std::optional<FeedbackType> kind = feedbackTypeFromCode(type);
  if (!kind) {
    return Status::error(StatusCode::kInvalidFeedbackType,
                         "type " + std::to_string(type) + " is not RERANK (0), ZERO_G (1) or INTERACTIVE (2)");
  }
  const WeightChange change = weightChange(*kind);
  Status status = WeightStore::validateProfile(profile, store_->settings().max_profile_length);
  if (status.ok()) status = validateScene(scene);
  if (status.ok()) status = validateTrajectory(scene, shown, "shown " + quoted(shown.id));
  if (status.ok()) status = validateTrajectory(scene, better, "better " + quoted(better.id));
  if (!status.ok()) return status;
  if (shown.size() != better.size()) {
    return Status::error(
        StatusCode::kWaypointCountMismatch,
        "better has " + std::to_string(better.size()) + " waypoints, shown has " + std::to_string(shown.size()));
  }
  if (sameTrajectory(shown, better)) {
    return Status::error(StatusCode::kSameTrajectory,
                         "better " + quoted(better.id) + " is identical to shown " + quoted(shown.id));
  }

  Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(scene);
  if (!prepared.ok()) return prepared.status();
  Preference preference;
  preference.shown.resize(kFeatureDim);
  preference.better.resize(kFeatureDim);
  {
    ExtractorLease extractor(this);
    status = extractor->compute(*prepared.value(), shown, preference.shown);
    if (status.ok()) status = extractor->compute(*prepared.value(), better, preference.better);
  }
  if (!status.ok()) return status;
  const Eigen::VectorXd delta = TppRanker().step(preference).cwiseProduct(step_factor_);
  const std::vector<double> delta_object(delta.data(), delta.data() + kObjectObjectDim);
  const std::vector<double> delta_environment(delta.data() + kObjectObjectDim, delta.data() + kFeatureDim);
  Result<WeightStore::VersionPtr> version =
      store_->applyFeedback(profile, change, delta_object, delta_environment, payload, request_id);
  if (version.ok() && kept_ && *kind != FeedbackType::kRerank) {
    // A re-rank picks a candidate the task has anyway; a correction is new, and sticks. A retried request (same
    // request_id) keeps it again, replacing the first copy.
    const Status kept = kept_->keep(profile, scene, better, version.value()->version);
    if (!kept.ok()) noteKeptFailure(kept);
  }
  return version;
}

Result<std::vector<KeptCorrection>> LearnerService::keptCorrections(const std::string& profile,
                                                                    const Scene& scene) const {
  Status status = WeightStore::validateProfile(profile, store_->settings().max_profile_length);
  if (status.ok()) status = validateScene(scene);
  if (!status.ok()) return status;
  if (!kept_) return std::vector<KeptCorrection>();
  Result<std::vector<KeptCorrection>> listed = kept_->list(profile, scene);
  if (!listed.ok()) return listed.status();
  std::vector<KeptCorrection> fitting;
  for (KeptCorrection& entry : listed.value()) {
    if (validateTrajectory(scene, entry.trajectory, "kept").ok()) fitting.push_back(std::move(entry));
  }
  return fitting;
}

void LearnerService::noteKeptFailure(const Status& status) {
  std::lock_guard<std::mutex> lock(kept_failure_mutex_);
  last_kept_failure_ = status;
  ++kept_failures_;
}

Status LearnerService::lastKeptFailure() const {
  std::lock_guard<std::mutex> lock(kept_failure_mutex_);
  return last_kept_failure_;
}

Result<WeightStore::VersionPtr> LearnerService::weights(const std::string& profile, std::uint64_t version,
                                                        bool latest) const {
  return latest ? store_->latest(profile) : store_->version(profile, version);
}

Result<WeightStore::VersionPtr> LearnerService::setWeights(const std::string& profile,
                                                           const std::vector<double>& object_object,
                                                           const std::vector<double>& environment) {
  return store_->setWeights(profile, object_object, environment);
}

Result<WeightStore::VersionPtr> LearnerService::resetWeights(const std::string& profile) {
  Result<WeightStore::VersionPtr> reset = store_->resetWeights(profile);
  if (reset.ok() && kept_) {
    Result<std::size_t> forgotten = kept_->forgetAfter(profile, 0);
    if (!forgotten.ok()) noteKeptFailure(forgotten.status());
  }
  return reset;
}

Result<WeightStore::VersionPtr> LearnerService::rollbackWeights(const std::string& profile, std::uint64_t version) {
  Result<WeightStore::VersionPtr> rolled = store_->rollback(profile, version);
  if (rolled.ok() && kept_) {
    Result<std::size_t> forgotten = kept_->forgetAfter(profile, version);
    if (!forgotten.ok()) noteKeptFailure(forgotten.status());
  }
  return rolled;
}

}  // namespace coactive
