#include "coactive_learner/candidate_set.h"

#include <numeric>
#include <random>

namespace coactive {

std::vector<std::uint32_t> seededTieRank(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> permutation(n);
  std::iota(permutation.begin(), permutation.end(), 0u);
  std::mt19937_64 rng(seed);
  for (std::size_t i = n; i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng() % i);
    std::swap(permutation[i - 1], permutation[j]);
  }
  std::vector<std::uint32_t> rank(n);
  for (std::size_t position = 0; position < n; ++position) rank[permutation[position]] = position;
  return rank;
}

Result<CandidateSet> CandidateSet::build(const Scene& scene, std::vector<Trajectory> trajectories,
                                         FeatureExtractor& extractor, std::uint64_t tie_seed) {
  Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(scene);
  if (!prepared.ok()) return prepared.status();
  FeatureMatrix features;
  const Status status = extractor.computeAll(*prepared.value(), trajectories, &features);
  if (!status.ok()) return status;
  return fromFeatures(scene, std::move(trajectories), std::move(features), tie_seed);
}

Result<CandidateSet> CandidateSet::fromFeatures(const Scene& scene, std::vector<Trajectory> trajectories,
                                                FeatureMatrix features, std::uint64_t tie_seed) {
  if (features.cols() != kFeatureDim) {
    return Status::error(StatusCode::kDimensionMismatch, "candidate features have " + std::to_string(features.cols()) +
                                                             " columns, expected " + std::to_string(kFeatureDim));
  }
  if (!trajectories.empty() && static_cast<Eigen::Index>(trajectories.size()) != features.rows()) {
    return Status::error(StatusCode::kDimensionMismatch, std::to_string(trajectories.size()) + " trajectories for " +
                                                             std::to_string(features.rows()) + " feature rows");
  }
  for (Eigen::Index i = 0; i < features.rows(); ++i) {
    if (!features.row(i).allFinite()) {
      return Status::error(StatusCode::kNonFinite, "candidate " + std::to_string(i) + " has non-finite features");
    }
  }
  auto data = std::make_shared<Data>();
  data->scene = scene;
  data->trajectories = std::move(trajectories);
  data->features = std::move(features);
  data->tie_rank = seededTieRank(static_cast<std::size_t>(data->features.rows()), tie_seed);
  data->tie_seed = tie_seed;
  return CandidateSet(std::move(data));
}

}  // namespace coactive
