#pragma once
// The paper's SVM baselines (section 6.1), solved with dlib: MMP-online (a structural SVM retrained on all feedback
// treated as optimal) and Oracle-SVM (SVM-rank on expert labels of other tasks).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "coactive_learner/candidate_set.h"
#include "coactive_learner/tpp.h"

namespace coactive {

struct SvmSettings {
  double c = 1.0;         ///< regularisation: minimise 0.5 |w|^2 + C * risk (the paper picks C in hindsight)
  double epsilon = 1e-3;  ///< dlib's stopping tolerance on the risk
  /// kInvalidArgument naming the field unless both are finite and positive.
  Status validate() const;
};

/// Maximum-margin planning, online: after every feedback it retrains, from w = 0, a structural SVM on all feedback
/// so far, each treated as an optimal demonstration: for task t with candidate set Y_t and the user's trajectory
/// y_t, minimise 0.5 |w|^2 + (C / T) sum_t max_{y in Y_t + {y_t}} [D(y_t, y) + w . phi(y) - w . phi(y_t)] with the
/// loss D = |phi(y_t) - phi(y)|_2 (dlib's structural_svm_problem and OCA solver). The shown trajectory is not used,
/// which is what makes it sensitive to sub-optimal feedback. Keeps every feedback's candidate set (shared, not
/// copied). Threading as Ranker.
class MmpOnlineRanker : public LinearRanker {
 public:
  /// Throws std::invalid_argument for invalid settings.
  explicit MmpOnlineRanker(const SvmSettings& settings = SvmSettings());

  std::string name() const override { return "mmp_online"; }
  /// Validates the preference, adds (candidates, better) as an example and retrains.
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  /// Forgets every example; w = 0.
  void reset() override;
  std::size_t examples() const { return examples_.size(); }

 private:
  struct Example {
    CandidateSet candidates;
    Eigen::VectorXd target;  // phi of the user's trajectory, treated as optimal
    Eigen::VectorXd loss;    // |phi(target) - phi(candidate i)| per candidate
  };
  SvmSettings settings_;
  std::vector<Example> examples_;
};

/// SVM-rank trained once on expert labels of other tasks (dlib's svm_rank_trainer, linear kernel): within each
/// training set every candidate should score above every candidate with a lower label. Predicts with the learned w;
/// update() leaves it unchanged (it would need labels of the test task), reset() keeps the trained weights.
class OracleSvmRanker : public LinearRanker {
 public:
  /// labels[i][j] is the label of candidate j of sets[i]. kInvalidArgument when the sizes disagree, a label is not
  /// finite, or no set has two different labels; settings as SvmSettings::validate().
  static Result<std::unique_ptr<OracleSvmRanker>> train(const std::vector<const CandidateSet*>& sets,
                                                        const std::vector<const std::vector<double>*>& labels,
                                                        const SvmSettings& settings = SvmSettings());

  std::string name() const override { return "oracle_svm"; }
  void reset() override { weights_ = trained_; }

 private:
  explicit OracleSvmRanker(Eigen::VectorXd trained);
  Eigen::VectorXd trained_;
};

}  // namespace coactive
