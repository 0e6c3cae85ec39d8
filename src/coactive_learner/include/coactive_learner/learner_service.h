#pragma once
// What learner_node serves, without ROS: ranking candidate trajectories with a profile's current weights, learning
// from one correction with the Trajectory Preference Perceptron, and reading / setting / resetting / rolling back
// weights, every request validated at this boundary (sizes, finite numbers, scene identity) with a status naming
// the field at fault. Weights live in a WeightStore, so an accepted feedback is durable before it is answered.
// With KeptCorrections attached, an accepted ZERO_G or INTERACTIVE correction is also kept for its task and offered
// again by keptCorrections(); a reset or rollback of the weights forgets the corrections it takes back.
//
// Threading: every method may be called from several threads at once. Ranking reads the store's in-memory state
// only; feature extraction uses one FeatureExtractor per concurrent call (a pool); writes are serialised by the
// store.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_learner/features.h"
#include "coactive_learner/kept_corrections.h"
#include "coactive_learner/ranker.h"
#include "coactive_learner/weight_store.h"

namespace coactive {

/// Request caps and feature settings of the service.
struct LearnerServiceSettings {
  std::size_t max_trajectories = 1000;  ///< candidates per rank request
  std::size_t max_waypoints = 1000;     ///< waypoints per trajectory
  std::size_t max_objects = 200;        ///< scene objects
  std::size_t max_joints = 32;          ///< joints of the chain
  /// rad: a trajectory's first configuration must match the scene's start within this (same task).
  double start_tolerance = 1e-3;
  std::uint64_t tie_seed = 0;  ///< seeds the fixed order that breaks ties between equal scores
  FeatureSettings features;
  /// The update rule (tpp_variants.h): "tpp" (the paper's Algorithm 1) or "tpp_scaled" (the step divided by the
  /// squared fixed feature_scales). Either way the stored weights score w . phi, so ranking is the same code.
  std::string learner = "tpp";
  std::vector<double> feature_scales;  ///< kFeatureDim values for "tpp_scaled"; ignored by "tpp"

  /// kInvalidArgument naming the field.
  Status validate() const;
};

/// Which learner a store's weights were learned with, kept beside them in <store>/LEARNER, two lines:
/// "learner <name>" and "feature_scales <16 hex digits: FNV-1a of the scales' IEEE-754 bytes, or ->". A store
/// without the file was written by the paper's TPP (the only learner before the file existed).
struct LearnerRecord {
  std::string learner = "tpp";
  std::string scales_digest = "-";

  static LearnerRecord of(const LearnerServiceSettings& settings);
  std::string text() const;
  bool operator==(const LearnerRecord& other) const {
    return learner == other.learner && scales_digest == other.scales_digest;
  }
};
/// Name of the record file in the store directory.
constexpr char kLearnerRecordFile[] = "LEARNER";

/// Makes the store's record say `record`. No record yet: it is written (durably). The same record: nothing to do.
/// A different one (weights learned with another rule or other scales): kInvalidArgument naming both, unless
/// `allow_change`, when the record is rewritten and `*previous` (if not null) gets the old one's text. A store
/// without a record but with weights counts as recorded with "tpp". kStoreError when the file cannot be read,
/// parsed or written.
Status reconcileLearnerRecord(const std::string& store_dir, const LearnerRecord& record, bool store_has_weights,
                              bool allow_change, std::string* previous = nullptr);
/// The record in `store_dir`; kStoreError when there is none or it does not parse.
Result<LearnerRecord> readLearnerRecord(const std::string& store_dir);

/// One ranked request.
struct RankResult {
  std::vector<std::uint32_t> order;  ///< indices into the request's trajectories, best first
  Eigen::VectorXd scores;            ///< per trajectory, request order
  ScoreBreakdown breakdown;          ///< per trajectory, columns in FeatureGroup order
  std::uint64_t weight_version = 0;  ///< 0 for a profile without weights (all zero)
  FeatureMatrix features;            ///< filled only when asked for
};

class LearnerService {
 public:
  /// `store` must have been opened with dim_object = kObjectObjectDim and dim_environment = kEnvironmentDim.
  /// Throws std::invalid_argument if it was not or the settings are invalid (a programming error).
  LearnerService(std::shared_ptr<WeightStore> store, LearnerServiceSettings settings,
                 std::unique_ptr<KeptCorrections> kept = nullptr);

  const LearnerServiceSettings& settings() const { return settings_; }
  WeightStore& store() { return *store_; }

  /// Scores and orders `trajectories` (1..max_trajectories, all for `scene`, one waypoint count) with the profile's
  /// latest weights; an unknown profile ranks with zero weights, so the order is the seeded tie order.
  Result<RankResult> rank(const std::string& profile, const Scene& scene, const std::vector<Trajectory>& trajectories,
                          bool with_features);

  /// TPP step w += phi(better) - phi(shown), journaled durably with `payload` before it returns. `type` is the
  /// SubmitFeedback constant (0 RERANK, 1 ZERO_G, 2 INTERACTIVE). Both trajectories must be for `scene` (scene id,
  /// joint names and start configuration), have the same waypoint count, and differ. A non-empty `request_id`
  /// already applied for `profile` returns the version it created then, learning nothing
  /// (WeightStore::applyFeedback).
  Result<WeightStore::VersionPtr> feedback(const std::string& profile, const Scene& scene, const Trajectory& shown,
                                           const Trajectory& better, std::uint8_t type, const std::string& payload,
                                           const std::string& request_id = "");

  /// The corrections `profile` made in this scene (same id and content) that the learner accepted, newest first,
  /// each checked against the scene as rank() checks candidates (one that no longer fits is left out). None
  /// without KeptCorrections. kStoreError when the task's file was damaged (it is set aside; the next call has none).
  Result<std::vector<KeptCorrection>> keptCorrections(const std::string& profile, const Scene& scene) const;
  /// Corrections that were learned but could not be kept, or forgotten after a reset / rollback (each is also
  /// the feedback's or the call's success: the weights are what counts), and the last such failure.
  std::uint64_t keptFailures() const { return kept_failures_.load(); }
  Status lastKeptFailure() const;

  /// A version of a profile's weights (`latest` ignores `version`); kUnknownProfile / kUnknownVersion.
  Result<WeightStore::VersionPtr> weights(const std::string& profile, std::uint64_t version, bool latest) const;
  Result<WeightStore::VersionPtr> setWeights(const std::string& profile, const std::vector<double>& object_object,
                                             const std::vector<double>& environment);
  Result<WeightStore::VersionPtr> resetWeights(const std::string& profile);
  Result<WeightStore::VersionPtr> rollbackWeights(const std::string& profile, std::uint64_t version);

  /// The checks rank() and feedback() apply, public for the glue and tests.
  Status validateScene(const Scene& scene) const;
  /// `field` names the trajectory in messages, e.g. "trajectories[3]" or "better".
  Status validateTrajectory(const Scene& scene, const Trajectory& trajectory, const std::string& field) const;

 private:
  /// Borrows a FeatureExtractor from the pool for one call.
  class ExtractorLease;

  std::unique_ptr<FeatureExtractor> takeExtractor();
  void returnExtractor(std::unique_ptr<FeatureExtractor> extractor);

  void noteKeptFailure(const Status& status);

  std::shared_ptr<WeightStore> store_;
  const LearnerServiceSettings settings_;
  /// Per feature, what the learner rule multiplies phi(better) - phi(shown) by: 1 for "tpp", 1 / scale^2 for
  /// "tpp_scaled" (ScaledTppRanker's step), computed once.
  Eigen::VectorXd step_factor_;
  const std::unique_ptr<KeptCorrections> kept_;
  std::atomic<std::uint64_t> kept_failures_{0};
  mutable std::mutex kept_failure_mutex_;
  Status last_kept_failure_;
  std::mutex pool_mutex_;
  std::vector<std::unique_ptr<FeatureExtractor>> pool_;
};

}  // namespace coactive
