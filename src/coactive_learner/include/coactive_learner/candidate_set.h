#pragma once
// The candidate trajectories of one task with their features computed once, so that rankers can score the same
// set many times (the evaluation ranks each cached set before every feedback, for every ranker).

#include <cstdint>
#include <memory>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_learner/features.h"

namespace coactive {

/// Scene, trajectories (in generation order), their feature matrix and a seeded tie-break order.
/// Immutable; copies share the data; safe to read from several threads.
class CandidateSet {
 public:
  /// Featurises `trajectories` with `extractor`. The status names the first unusable trajectory.
  static Result<CandidateSet> build(const Scene& scene, std::vector<Trajectory> trajectories,
                                    FeatureExtractor& extractor, std::uint64_t tie_seed);
  /// Wraps features computed elsewhere (a cache, or synthetic features in tests). `trajectories` is either empty
  /// or has one entry per feature row. kDimensionMismatch unless features has kFeatureDim columns, kNonFinite for
  /// NaN or infinite features.
  static Result<CandidateSet> fromFeatures(const Scene& scene, std::vector<Trajectory> trajectories,
                                           FeatureMatrix features, std::uint64_t tie_seed);

  std::size_t size() const { return static_cast<std::size_t>(data_->features.rows()); }
  const Scene& scene() const { return data_->scene; }
  /// Empty when the set was made from features alone.
  const std::vector<Trajectory>& trajectories() const { return data_->trajectories; }
  /// One row of kFeatureDim features per candidate.
  const FeatureMatrix& features() const { return data_->features; }
  /// Candidate i's feature vector (a copy).
  Eigen::VectorXd featureVector(std::size_t i) const { return data_->features.row(static_cast<Eigen::Index>(i)); }
  /// tieRank()[i] is candidate i's position in a permutation drawn from the tie seed: of two candidates with equal
  /// scores, the one with the lower tie rank is ranked first. The same seed gives the same order on every platform.
  const std::vector<std::uint32_t>& tieRank() const { return data_->tie_rank; }
  std::uint64_t tieSeed() const { return data_->tie_seed; }

 private:
  struct Data {
    Scene scene;
    std::vector<Trajectory> trajectories;
    FeatureMatrix features;
    std::vector<std::uint32_t> tie_rank;
    std::uint64_t tie_seed = 0;
  };
  explicit CandidateSet(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  std::shared_ptr<const Data> data_;
};

/// A permutation of 0..n-1 from `seed` (Fisher-Yates over std::mt19937_64; implementation-independent, unlike
/// std::shuffle). Returns rank[i] = position of i.
std::vector<std::uint32_t> seededTieRank(std::size_t n, std::uint64_t seed);

}  // namespace coactive
