#include "coactive_learner/ranker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coactive {
namespace {

Status checkVector(const Eigen::VectorXd& v, const char* field) {
  if (v.size() != kFeatureDim) {
    return Status::error(StatusCode::kDimensionMismatch, std::string("preference.") + field + " has " +
                                                             std::to_string(v.size()) + " features, expected " +
                                                             std::to_string(kFeatureDim));
  }
  if (!v.allFinite()) {
    return Status::error(StatusCode::kNonFinite, std::string("preference.") + field + " has non-finite features");
  }
  return Status::success();
}

Status checkIndex(int index, std::size_t size, const char* field) {
  if (index < -1 || (index >= 0 && static_cast<std::size_t>(index) >= size)) {
    return Status::error(StatusCode::kIndexOutOfRange, std::string("preference.") + field + " " +
                                                           std::to_string(index) + " is not a candidate index (" +
                                                           std::to_string(size) + " candidates)");
  }
  return Status::success();
}

}  // namespace

Preference Preference::between(const CandidateSet& candidates, std::size_t shown, std::size_t better) {
  Preference preference;
  preference.shown = candidates.featureVector(shown);
  preference.better = candidates.featureVector(better);
  preference.shown_index = static_cast<int>(shown);
  preference.better_index = static_cast<int>(better);
  return preference;
}

Status Preference::validate(const CandidateSet& candidates) const {
  Status status = checkVector(shown, "shown");
  if (status.ok()) status = checkVector(better, "better");
  if (status.ok()) status = checkIndex(shown_index, candidates.size(), "shown_index");
  if (status.ok()) status = checkIndex(better_index, candidates.size(), "better_index");
  return status;
}

void orderByScore(const Eigen::VectorXd& scores, const std::vector<std::uint32_t>& tie_rank,
                  std::vector<std::uint32_t>* order) {
  struct Key {
    double score;
    std::uint32_t tie;
    std::uint32_t index;
  };
  const std::size_t n = static_cast<std::size_t>(scores.size());
  std::vector<Key> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = scores[static_cast<Eigen::Index>(i)];
    keys[i] = {std::isnan(s) ? -std::numeric_limits<double>::infinity() : s, tie_rank[i],
               static_cast<std::uint32_t>(i)};
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& a, const Key& b) { return a.score > b.score || (a.score == b.score && a.tie < b.tie); });
  order->resize(n);
  for (std::size_t i = 0; i < n; ++i) (*order)[i] = keys[i].index;
}

Ranking rank(const Ranker& ranker, const CandidateSet& candidates) {
  Ranking ranking;
  ranker.score(candidates, &ranking.scores);
  orderByScore(ranking.scores, candidates.tieRank(), &ranking.order);
  return ranking;
}

}  // namespace coactive
