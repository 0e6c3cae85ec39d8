#pragma once
// Linear rankers s(x, y) = w . phi(x, y) = w_O . phi_O + w_E . phi_E, and the Trajectory Preference Perceptron.

#include <Eigen/Core>

#include "coactive_learner/feature_layout.h"
#include "coactive_learner/ranker.h"

namespace coactive {

/// The score w . phi of every row of `features` split by feature group (ScoreBreakdown's columns); `out` is resized.
void linearBreakdown(const FeatureMatrix& features, const Eigen::VectorXd& weights, ScoreBreakdown* out);

/// A ranker whose score is w . phi with w = [w_O (196), w_E (75)]; the score breakdown is the dot product of each
/// group. Weights of groups switched off in the mask stay zero, so those groups never affect the score.
/// Used as is, it ranks with fixed weights (setWeights, e.g. a profile's stored weights) and does not learn;
/// TppRanker and the SVM baselines derive from it and learn.
class LinearRanker : public Ranker {
 public:
  explicit LinearRanker(const FeatureGroupMask& groups = FeatureGroupMask::all());

  /// kFeatureDim values: w_O = head(kObjectObjectDim), w_E = tail(kEnvironmentDim).
  const Eigen::VectorXd& weights() const { return weights_; }
  /// kDimensionMismatch / kNonFinite, leaving the weights unchanged; masked-off groups are set to zero.
  Status setWeights(const Eigen::VectorXd& weights);
  const FeatureGroupMask& groups() const { return groups_; }

  std::string name() const override { return "linear"; }
  void score(const CandidateSet& candidates, Eigen::VectorXd* scores) const override;
  /// Fixed weights: validates the preference and leaves the weights unchanged.
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  bool breakdown(const CandidateSet& candidates, ScoreBreakdown* out) const override;
  void reset() override { weights_.setZero(); }

 protected:
  /// Zeroes the groups the mask switches off.
  void applyMask(Eigen::VectorXd* v) const;

  Eigen::VectorXd weights_;
  FeatureGroupMask groups_;
};

/// Algorithm 1 of the paper: w starts at 0; each preference adds phi(better) - phi(shown), i.e.
/// w_O += phi_O(better) - phi_O(shown) and w_E += phi_E(better) - phi_E(shown). With a group mask (the
/// single-group ablations) only the enabled groups learn.
class TppRanker : public LinearRanker {
 public:
  using LinearRanker::LinearRanker;

  std::string name() const override { return "tpp"; }
  /// Validates the preference (dimensions, finiteness, indices) and applies the perceptron step.
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  /// The step the update adds for a preference: phi(better) - phi(shown), masked.
  Eigen::VectorXd step(const Preference& preference) const;
};

}  // namespace coactive
