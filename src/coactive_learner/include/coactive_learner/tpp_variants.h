#pragma once
// Named variants of the Trajectory Preference Perceptron (issue 13, item 3). TppRanker (tpp.h) stays exactly the
// paper's Algorithm 1 and is the reference row; these change only the units the perceptron works in. Both were
// decided before they were run (results/eval/analysis.md, "Decided before running"):
//
// - "tpp_scaled": fixed feature scales from a pool of candidate sets (features only: no labels, s* or weights). The
//   perceptron runs on phi / scale, so the step is (phi(better) - phi(shown)) / scale^2 when the weights are kept
//   in raw units: the ranker still scores w . phi, the weight store keeps w as for TPP, and learner_node can serve
//   it (~learner: tpp_scaled, ~feature_scales). Without it, the features with the largest numeric range (the object
//   band powers and the distance histograms) dominate every step whatever matters to the person.
// - "tpp_standardised": the scales are the feature standard deviations of the candidate set being ranked, computed
//   afresh for every set (so features that do not vary within the task's candidates learn nothing from it). Needs
//   the candidate set at feedback time, which the SubmitFeedback service does not carry, so it is an evaluation
//   variant only.
//
// A feature whose spread is at most kMinScaleRatio times its magnitude (or exactly 0) gets scale 0 and is never
// learned: it is constant up to round-off.
// Thread safety: as Ranker (score const and concurrent; update exclusive).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "coactive_learner/tpp.h"

namespace coactive {

constexpr double kMinScaleRatio = 1e-9;

/// Per feature (column), the population standard deviation over the rows of every matrix in `pool`; 0 for a column
/// constant up to kMinScaleRatio. Matrices must have kFeatureDim columns (others are skipped); an empty pool gives
/// zeros.
Eigen::VectorXd featureScales(const std::vector<const FeatureMatrix*>& pool);
/// 1 / scale where scale > 0, else 0.
Eigen::VectorXd inverseScales(const Eigen::VectorXd& scales);
/// kDimensionMismatch unless kFeatureDim values; kNonFinite / kInvalidArgument for a NaN, infinite or negative
/// value, or when every scale is 0.
Status validateFeatureScales(const Eigen::VectorXd& scales);

/// TPP on phi / scale with fixed scales, weights in raw units (see the header comment).
class ScaledTppRanker : public LinearRanker {
 public:
  /// `scales` must validate (validateFeatureScales); throws std::invalid_argument otherwise.
  explicit ScaledTppRanker(const Eigen::VectorXd& scales);

  std::string name() const override { return "tpp_scaled"; }
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  /// (phi(better) - phi(shown)) / scale^2.
  Eigen::VectorXd step(const Preference& preference) const;
  const Eigen::VectorXd& scales() const { return scales_; }

 private:
  Eigen::VectorXd scales_;
  Eigen::VectorXd inverse_squared_;
};

/// TPP on features standardised per candidate set (see the header comment); weights in standardised units.
class StandardisedTppRanker : public Ranker {
 public:
  std::string name() const override { return "tpp_standardised"; }
  void score(const CandidateSet& candidates, Eigen::VectorXd* scores) const override;
  /// w += (phi(better) - phi(shown)) / sd, sd the candidate set's (a correction that is not a candidate is scaled
  /// with the set it corrects).
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  bool breakdown(const CandidateSet& candidates, ScoreBreakdown* out) const override;
  void reset() override { weights_.setZero(); }
  const Eigen::VectorXd& weights() const { return weights_; }

 private:
  Eigen::VectorXd weights_ = Eigen::VectorXd::Zero(kFeatureDim);
};

}  // namespace coactive
