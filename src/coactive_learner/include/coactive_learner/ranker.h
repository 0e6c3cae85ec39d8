#pragma once
// The extension point for TPP and the baselines: a Ranker scores a candidate set and may learn from preferences.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_learner/candidate_set.h"
#include "coactive_learner/feature_layout.h"

namespace coactive {

/// Score per candidate split by feature group: one row per candidate, columns in FeatureGroup order
/// (object_object, robot, object, object_env), as coactive_msgs/FeatureBreakdown.
using ScoreBreakdown = Eigen::Matrix<double, Eigen::Dynamic, kNumFeatureGroups, Eigen::RowMajor>;

/// One piece of feedback: in the context of a candidate set, the user found `better` better than `shown`.
/// `better` need not be a candidate (a zero-G or interactive correction is a new trajectory).
struct Preference {
  Eigen::VectorXd shown;   ///< phi(x, y_shown), kFeatureDim values
  Eigen::VectorXd better;  ///< phi(x, y_better), kFeatureDim values
  int shown_index = -1;    ///< index of `shown` in the candidate set, -1 if it is not a candidate
  int better_index = -1;   ///< index of `better` in the candidate set, -1 if it is not a candidate

  /// A re-rank preference between two candidates (indices must be in range).
  static Preference between(const CandidateSet& candidates, std::size_t shown, std::size_t better);
  /// kDimensionMismatch / kNonFinite / kIndexOutOfRange naming the field at fault.
  Status validate(const CandidateSet& candidates) const;
};

/// Scores candidates (higher is better) and optionally learns from preferences.
/// Threading: score() and breakdown() are const and may run concurrently; update() and reset() need exclusive
/// access (the caller serialises them against everything else).
class Ranker {
 public:
  virtual ~Ranker() = default;

  /// Short identifier, e.g. "tpp", "geometric".
  virtual std::string name() const = 0;
  /// One finite score per candidate, in candidate order; `scores` is resized.
  virtual void score(const CandidateSet& candidates, Eigen::VectorXd* scores) const = 0;
  /// Learns from one preference. Rankers that do not learn validate it and return OK unchanged.
  virtual Status update(const CandidateSet& candidates, const Preference& preference) = 0;
  /// Back to the untrained state.
  virtual void reset() = 0;
  /// The score split by feature group, for rankers linear in the features; others return false.
  virtual bool breakdown(const CandidateSet& /*candidates*/, ScoreBreakdown* /*out*/) const { return false; }
};

/// A ranked candidate set.
struct Ranking {
  std::vector<std::uint32_t> order;  ///< candidate indices, best first
  Eigen::VectorXd scores;            ///< per candidate, in candidate order
};

/// Scores with `ranker` and orders best first; equal scores follow candidates.tieRank().
Ranking rank(const Ranker& ranker, const CandidateSet& candidates);

/// The ordering step alone: indices by descending score, equal scores by ascending tie_rank, NaN last.
/// `order` is resized to scores.size(); tie_rank must have as many entries.
void orderByScore(const Eigen::VectorXd& scores, const std::vector<std::uint32_t>& tie_rank,
                  std::vector<std::uint32_t>* order);

}  // namespace coactive
