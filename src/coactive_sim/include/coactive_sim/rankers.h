#pragma once
// The rankers the evaluation compares, by name, built from coactive_learner: TPP, its four single-feature-group
// ablations, and the paper's baselines where this build of the learner provides them.
// Thread safety: a registry is immutable; make() and trainOracle() may run concurrently.

#include <memory>
#include <string>
#include <vector>

#include "coactive_learner/candidate_set.h"
#include "coactive_learner/ranker.h"

namespace coactive {
namespace sim {

/// Ranker names used in the results: "tpp", "tpp_object_object", "tpp_robot", "tpp_object", "tpp_object_env",
/// "geometric", "manual", "mmp_online"; "oracle_svm" is trained, not made.
class RankerRegistry {
 public:
  /// Everything the linked coactive_learner offers.
  static RankerRegistry standard();

  /// nullptr for a name this build does not have.
  std::unique_ptr<Ranker> make(const std::string& name) const;
  bool has(const std::string& name) const;
  /// SVM-rank on expert labels of `training` (labels[i] per candidate of training[i]); nullptr if unavailable.
  std::unique_ptr<Ranker> trainOracle(const std::vector<const CandidateSet*>& training,
                                      const std::vector<const std::vector<double>*>& labels) const;
  bool hasOracle() const;
  /// The paper's rankers this build lacks, each with what is missing.
  std::vector<std::string> missing() const;

 private:
  std::vector<std::string> names_;
};

}  // namespace sim
}  // namespace coactive
