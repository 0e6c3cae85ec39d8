#include "coactive_learner/tpp.h"

namespace coactive {

LinearRanker::LinearRanker(const FeatureGroupMask& groups)
    : weights_(Eigen::VectorXd::Zero(kFeatureDim)), groups_(groups) {}

void LinearRanker::applyMask(Eigen::VectorXd* v) const {
  for (int g = 0; g < kNumFeatureGroups; ++g) {
    const FeatureGroup group = static_cast<FeatureGroup>(g);
    if (groups_.enabled(group)) continue;
    const FeatureRange range = featureRange(group);
    v->segment(range.offset, range.size).setZero();
  }
}

Status LinearRanker::setWeights(const Eigen::VectorXd& weights) {
  if (weights.size() != kFeatureDim) {
    return Status::error(StatusCode::kDimensionMismatch, "weights have " + std::to_string(weights.size()) +
                                                             " values, expected " + std::to_string(kFeatureDim));
  }
  if (!weights.allFinite()) return Status::error(StatusCode::kNonFinite, "weights contain NaN or infinity");
  weights_ = weights;
  applyMask(&weights_);
  return Status::success();
}

void LinearRanker::score(const CandidateSet& candidates, Eigen::VectorXd* scores) const {
  scores->noalias() = candidates.features() * weights_;
}

Status LinearRanker::update(const CandidateSet& candidates, const Preference& preference) {
  return preference.validate(candidates);
}

void linearBreakdown(const FeatureMatrix& features, const Eigen::VectorXd& weights, ScoreBreakdown* out) {
  out->resize(features.rows(), kNumFeatureGroups);
  for (int g = 0; g < kNumFeatureGroups; ++g) {
    const FeatureRange range = featureRange(static_cast<FeatureGroup>(g));
    out->col(g).noalias() = features.middleCols(range.offset, range.size) * weights.segment(range.offset, range.size);
  }
}

bool LinearRanker::breakdown(const CandidateSet& candidates, ScoreBreakdown* out) const {
  linearBreakdown(candidates.features(), weights_, out);
  return true;
}

Eigen::VectorXd TppRanker::step(const Preference& preference) const {
  Eigen::VectorXd delta = preference.better - preference.shown;
  applyMask(&delta);
  return delta;
}

Status TppRanker::update(const CandidateSet& candidates, const Preference& preference) {
  const Status status = preference.validate(candidates);
  if (!status.ok()) return status;
  weights_ += step(preference);
  return Status::success();
}

}  // namespace coactive
