#pragma once
// The rankers the evaluation compares, by name, built from coactive_learner: TPP, its four single-feature-group
// ablations, and the paper's baselines (Geometric, Manual, MMP-online, Oracle-SVM).
// Thread safety: a registry is immutable; make() and trainOracle() may run concurrently.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coactive_learner/candidate_set.h"
#include "coactive_learner/ranker.h"

namespace coactive {
namespace sim {

/// Ranker names used in the results: "tpp", "tpp_object_object", "tpp_robot", "tpp_object", "tpp_object_env",
/// "geometric" (shortest held-object path first: task-independent geometric planning), "geometric_generation" (the
/// sampler's generation order, whose first slots are a carry around a scene object and an upright via-pose plan),
/// "manual", "mmp_online@<C>" (MMP-online with regularisation C, e.g. "mmp_online@0.1"; the evaluation picks C in
/// hindsight and reports the winner as "mmp_online"), and TPP's variants of tpp_variants.h: "tpp_standardised" and
/// "tpp_scaled" (only once feature scales are set). "oracle_svm" is trained, not made.
/// A reference row of Table 1, not a learner: it ranks by fixed scores per candidate and ignores feedback.
/// "random" (a seeded random score per candidate) and "sstar_oracle" (the expert's own s*: what a perfect learner
/// would rank from round 0; the ceiling of every ranker on the labels).
class FixedScoreRanker : public Ranker {
 public:
  FixedScoreRanker(std::string name, Eigen::VectorXd scores) : name_(std::move(name)), scores_(std::move(scores)) {}
  std::string name() const override { return name_; }
  /// The fixed scores; zeros when the set's size differs from theirs.
  void score(const CandidateSet& candidates, Eigen::VectorXd* scores) const override;
  Status update(const CandidateSet&, const Preference&) override { return Status::success("reference: ignored"); }
  void reset() override {}

 private:
  std::string name_;
  Eigen::VectorXd scores_;
};

/// The feature scales file learner_node loads as its ~feature_scales parameter (a YAML map with one key,
/// `feature_scales`, and a list of kFeatureDim numbers written with 17 significant digits): read and written here
/// so that the evaluation's "tpp_scaled" uses exactly what the node serves.
Result<Eigen::VectorXd> loadFeatureScales(const std::string& path);
Status writeFeatureScales(const std::string& path, const Eigen::VectorXd& scales, const std::string& provenance);

class RankerRegistry {
 public:
  /// Everything the linked coactive_learner offers.
  static RankerRegistry standard();
  /// The fixed scales of "tpp_scaled" (validateFeatureScales; the status says why they were refused).
  Status setFeatureScales(const Eigen::VectorXd& scales);
  const Eigen::VectorXd& featureScales() const { return feature_scales_; }

  /// nullptr for a name this build does not have (or an unparsable C).
  std::unique_ptr<Ranker> make(const std::string& name) const;
  bool has(const std::string& name) const;
  /// "mmp_online@<C>" for a C value.
  static std::string mmpName(double c);
  /// SVM-rank (C = 1) on expert labels of `training` (labels[i] per candidate of training[i]); nullptr when no
  /// training set has two different labels.
  std::unique_ptr<Ranker> trainOracle(const std::vector<const CandidateSet*>& training,
                                      const std::vector<const std::vector<double>*>& labels) const;
  bool hasOracle() const { return true; }
  /// The paper's rankers this build lacks, each with what is missing (none with the current learner).
  std::vector<std::string> missing() const { return {}; }

 private:
  Eigen::VectorXd feature_scales_;  ///< empty until set
};

}  // namespace sim
}  // namespace coactive
