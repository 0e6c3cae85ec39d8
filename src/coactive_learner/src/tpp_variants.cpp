#include "coactive_learner/tpp_variants.h"

#include <cmath>
#include <stdexcept>

namespace coactive {

Eigen::VectorXd featureScales(const std::vector<const FeatureMatrix*>& pool) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(kFeatureDim);
  Eigen::VectorXd magnitude = Eigen::VectorXd::Zero(kFeatureDim);
  double rows = 0.0;
  for (const FeatureMatrix* m : pool) {
    if (m == nullptr || m->cols() != kFeatureDim) continue;
    sum += m->colwise().sum().transpose();
    magnitude = magnitude.cwiseMax(m->cwiseAbs().colwise().maxCoeff().transpose());
    rows += static_cast<double>(m->rows());
  }
  Eigen::VectorXd scales = Eigen::VectorXd::Zero(kFeatureDim);
  if (rows < 1.0) return scales;
  const Eigen::VectorXd mean = sum / rows;
  Eigen::VectorXd squares = Eigen::VectorXd::Zero(kFeatureDim);
  for (const FeatureMatrix* m : pool) {
    if (m == nullptr || m->cols() != kFeatureDim) continue;
    squares += (m->rowwise() - mean.transpose()).cwiseAbs2().colwise().sum().transpose();
  }
  for (Eigen::Index j = 0; j < kFeatureDim; ++j) {
    const double sd = std::sqrt(squares[j] / rows);
    scales[j] = sd > kMinScaleRatio * std::max(1.0, magnitude[j]) ? sd : 0.0;
  }
  return scales;
}

Eigen::VectorXd inverseScales(const Eigen::VectorXd& scales) {
  Eigen::VectorXd inverse(scales.size());
  for (Eigen::Index j = 0; j < scales.size(); ++j) inverse[j] = scales[j] > 0.0 ? 1.0 / scales[j] : 0.0;
  return inverse;
}

Status validateFeatureScales(const Eigen::VectorXd& scales) {
  if (scales.size() != kFeatureDim) {
    return Status::error(StatusCode::kDimensionMismatch, "feature scales have " + std::to_string(scales.size()) +
                                                             " values, expected " + std::to_string(kFeatureDim));
  }
  if (!scales.allFinite()) return Status::error(StatusCode::kNonFinite, "feature scales contain NaN or infinity");
  if ((scales.array() < 0.0).any()) {
    return Status::error(StatusCode::kInvalidArgument, "feature scales must be >= 0 (0: the feature is not learned)");
  }
  if (!(scales.array() > 0.0).any()) {
    return Status::error(StatusCode::kInvalidArgument, "feature scales are all 0: nothing could be learned");
  }
  return Status::success();
}

ScaledTppRanker::ScaledTppRanker(const Eigen::VectorXd& scales) {
  const Status valid = validateFeatureScales(scales);
  if (!valid.ok()) throw std::invalid_argument(valid.message);
  scales_ = scales;
  inverse_squared_ = inverseScales(scales).cwiseAbs2();
}

Eigen::VectorXd ScaledTppRanker::step(const Preference& preference) const {
  Eigen::VectorXd delta = (preference.better - preference.shown).cwiseProduct(inverse_squared_);
  applyMask(&delta);
  return delta;
}

Status ScaledTppRanker::update(const CandidateSet& candidates, const Preference& preference) {
  const Status status = preference.validate(candidates);
  if (!status.ok()) return status;
  weights_ += step(preference);
  return Status::success();
}

namespace {

Eigen::VectorXd setInverseScales(const CandidateSet& candidates) {
  const FeatureMatrix& features = candidates.features();
  return inverseScales(featureScales({&features}));
}

}  // namespace

void StandardisedTppRanker::score(const CandidateSet& candidates, Eigen::VectorXd* scores) const {
  scores->noalias() = candidates.features() * weights_.cwiseProduct(setInverseScales(candidates));
}

Status StandardisedTppRanker::update(const CandidateSet& candidates, const Preference& preference) {
  const Status status = preference.validate(candidates);
  if (!status.ok()) return status;
  weights_ += (preference.better - preference.shown).cwiseProduct(setInverseScales(candidates));
  return Status::success();
}

bool StandardisedTppRanker::breakdown(const CandidateSet& candidates, ScoreBreakdown* out) const {
  linearBreakdown(candidates.features(), weights_.cwiseProduct(setInverseScales(candidates)), out);
  return true;
}

}  // namespace coactive
