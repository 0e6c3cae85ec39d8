#pragma once
// Baselines of the paper (section 6.1) that need no learning from feedback: Geometric and Manual.

#include <Eigen/Core>

#include "coactive_core/scene.h"
#include "coactive_learner/ranker.h"

namespace coactive {

/// Task-independent geometric planning: candidates in the planner's generation order (the sampler emits its plain
/// BiRRT plans first), or shortest held-object path first. Never learns. Needs no features.
class GeometricRanker : public Ranker {
 public:
  enum class Order {
    kGeneration,          ///< score = -candidate index
    kShortestObjectPath,  ///< score = -(path length of the held object's centre); generation order without
                          ///< trajectories (a set made from features alone)
  };
  explicit GeometricRanker(Order order = Order::kGeneration) : order_(order) {}

  std::string name() const override { return "geometric"; }
  void score(const CandidateSet& candidates, Eigen::VectorXd* scores) const override;
  /// Validates the preference; the ranking never changes.
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  void reset() override {}

 private:
  Order order_;
};

/// Hand-coded preferences written from common sense (not from any simulated user): a linear score w(x) . phi whose
/// weights depend on what the arm carries. The rules, each a few weights of the feature layout:
///  - always: move smoothly (negative weight on the high-band power of x, y, z);
///  - liquid or hot: keep it upright (positive weight on the deviation cosines, negative on the deviation-angle
///    power) and away from electronics (negative weight on every (electronic, liquid|hot) edge feature);
///  - fragile: keep it upright and low (negative weight on the vertical distance to the surface below);
///  - sharp or hot: keep away from people (negative weight on the (human, sharp|hot) edge features, positive on the
///    horizontal clearance to surrounding objects).
/// Like the paper's Manual baseline it leaves out preferences that are hard to state by hand, such as not moving
/// heavy objects over fragile ones. Never learns.
class ManualRanker : public Ranker {
 public:
  std::string name() const override { return "manual"; }
  void score(const CandidateSet& candidates, Eigen::VectorXd* scores) const override;
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  void reset() override {}
  bool breakdown(const CandidateSet& candidates, ScoreBreakdown* out) const override;

  /// The weight vector (kFeatureDim) the rules give for a held object with these attributes.
  static Eigen::VectorXd weightsFor(const AttributeSet& held);
};

}  // namespace coactive
