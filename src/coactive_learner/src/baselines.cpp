#include "coactive_learner/baselines.h"

#include "coactive_core/trajectory.h"

namespace coactive {
namespace {

void linearBreakdown(const CandidateSet& candidates, const Eigen::VectorXd& w, ScoreBreakdown* out) {
  out->resize(static_cast<Eigen::Index>(candidates.size()), kNumFeatureGroups);
  for (int g = 0; g < kNumFeatureGroups; ++g) {
    const FeatureRange range = featureRange(static_cast<FeatureGroup>(g));
    out->col(g).noalias() =
        candidates.features().middleCols(range.offset, range.size) * w.segment(range.offset, range.size);
  }
}

}  // namespace

void GeometricRanker::score(const CandidateSet& candidates, Eigen::VectorXd* scores) const {
  const std::size_t n = candidates.size();
  scores->resize(static_cast<Eigen::Index>(n));
  const bool by_length = order_ == Order::kShortestObjectPath && candidates.trajectories().size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    (*scores)[static_cast<Eigen::Index>(i)] =
        by_length ? -objectPathLength(candidates.trajectories()[i]) : -static_cast<double>(i);
  }
}

Status GeometricRanker::update(const CandidateSet& candidates, const Preference& preference) {
  return preference.validate(candidates);
}

Eigen::VectorXd ManualRanker::weightsFor(const AttributeSet& held) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(kFeatureDim);
  const bool spills = has(held, Attribute::kLiquid) || has(held, Attribute::kHot);
  const bool fragile = has(held, Attribute::kFragile);
  const bool hurts = has(held, Attribute::kSharp) || has(held, Attribute::kHot);
  const EdgeFeature edges[] = {EdgeFeature::kProximityX, EdgeFeature::kProximityY, EdgeFeature::kProximityZ,
                               EdgeFeature::kBelow};
  for (int t = 0; t < 3; ++t) {
    for (ObjectSignal s : {ObjectSignal::kX, ObjectSignal::kY, ObjectSignal::kZ}) w[objectPowerIndex(t, s, 1)] = -0.2;
    if (spills || fragile) {
      w[objectCosineIndex(t)] = 1.0;
      w[objectPowerIndex(t, ObjectSignal::kAngle, 0)] = -0.2;
      w[objectPowerIndex(t, ObjectSignal::kAngle, 1)] = -0.2;
    }
    if (fragile) w[objectEnvIndex(t, EnvDistance::kVertical)] = -0.5;
    if (hurts) w[objectEnvIndex(t, EnvDistance::kHorizontal)] = 0.5;
  }
  if (spills || fragile) w[kObjectCosineOverallIndex] = 1.0;
  if (fragile) w[kMeanVerticalIndex] = -0.5;
  for (Attribute q : {Attribute::kLiquid, Attribute::kHot}) {
    for (EdgeFeature e : edges) w[objectObjectIndex(Attribute::kElectronic, q, e)] = -1.0;
  }
  for (Attribute q : {Attribute::kSharp, Attribute::kHot}) {
    for (EdgeFeature e : edges) w[objectObjectIndex(Attribute::kHuman, q, e)] = -1.0;
  }
  return w;
}

void ManualRanker::score(const CandidateSet& candidates, Eigen::VectorXd* scores) const {
  scores->noalias() = candidates.features() * weightsFor(candidates.scene().held.attributes);
}

Status ManualRanker::update(const CandidateSet& candidates, const Preference& preference) {
  return preference.validate(candidates);
}

bool ManualRanker::breakdown(const CandidateSet& candidates, ScoreBreakdown* out) const {
  linearBreakdown(candidates, weightsFor(candidates.scene().held.attributes), out);
  return true;
}

}  // namespace coactive
