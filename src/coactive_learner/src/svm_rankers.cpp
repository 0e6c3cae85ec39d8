#include "coactive_learner/svm_rankers.h"

#include <dlib/optimization/optimization_oca.h>
#include <dlib/svm/structural_svm_problem.h>
#include <dlib/svm/svm_rank_trainer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace coactive {
namespace {

using DlibVector = dlib::matrix<double, 0, 1>;

DlibVector toDlib(const Eigen::Ref<const Eigen::VectorXd>& v) {
  DlibVector out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out(i) = v[i];
  return out;
}

Eigen::VectorXd toEigen(const DlibVector& v) {
  Eigen::VectorXd out(v.size());
  for (long i = 0; i < v.size(); ++i) out[i] = v(i);
  return out;
}

// One structural example per feedback: the candidates plus the user's trajectory, the latter the "truth".
template <typename Example>
class MmpProblem : public dlib::structural_svm_problem<DlibVector> {
 public:
  explicit MmpProblem(const std::vector<Example>& examples) : examples_(examples) {}

  long get_num_dimensions() const override { return kFeatureDim; }
  long get_num_samples() const override { return static_cast<long>(examples_.size()); }

  void get_truth_joint_feature_vector(long idx, DlibVector& psi) const override { psi = toDlib(examples_[idx].target); }

  // Loss-augmented inference over the candidates and the truth itself (loss 0).
  void separation_oracle(const long idx, const DlibVector& current, double& loss, DlibVector& psi) const override {
    const Example& example = examples_[idx];
    const Eigen::VectorXd w = toEigen(current);
    const Eigen::VectorXd values = example.candidates.features() * w + example.loss;
    Eigen::Index best = 0;
    const double best_value = values.size() > 0 ? values.maxCoeff(&best) : -std::numeric_limits<double>::infinity();
    if (best_value > example.target.dot(w)) {
      loss = example.loss[best];
      psi = toDlib(example.candidates.features().row(best).transpose());
    } else {
      loss = 0.0;
      psi = toDlib(example.target);
    }
  }

 private:
  const std::vector<Example>& examples_;
};

}  // namespace

Status SvmSettings::validate() const {
  if (!std::isfinite(c) || c <= 0.0) {
    return Status::error(StatusCode::kInvalidArgument, "svm.c must be finite and positive, got " + std::to_string(c));
  }
  if (!std::isfinite(epsilon) || epsilon <= 0.0) {
    return Status::error(StatusCode::kInvalidArgument,
                         "svm.epsilon must be finite and positive, got " + std::to_string(epsilon));
  }
  return Status::success();
}

MmpOnlineRanker::MmpOnlineRanker(const SvmSettings& settings) : settings_(settings) {
  const Status status = settings_.validate();
  if (!status.ok()) throw std::invalid_argument(status.toString());
}

void MmpOnlineRanker::reset() {
  examples_.clear();
  weights_.setZero();
}

Status MmpOnlineRanker::update(const CandidateSet& candidates, const Preference& preference) {
  const Status status = preference.validate(candidates);
  if (!status.ok()) return status;
  Example example{candidates, preference.better, Eigen::VectorXd()};
  example.loss = (candidates.features().rowwise() - preference.better.transpose()).rowwise().norm();
  examples_.push_back(std::move(example));

  MmpProblem<Example> problem(examples_);
  problem.set_c(settings_.c);
  problem.set_epsilon(settings_.epsilon);
  DlibVector w;
  dlib::oca solver;
  solver(problem, w);
  weights_ = toEigen(w);
  applyMask(&weights_);
  return Status::success();
}

OracleSvmRanker::OracleSvmRanker(Eigen::VectorXd trained) : trained_(std::move(trained)) { weights_ = trained_; }

Result<std::unique_ptr<OracleSvmRanker>> OracleSvmRanker::train(const std::vector<const CandidateSet*>& sets,
                                                                const std::vector<const std::vector<double>*>& labels,
                                                                const SvmSettings& settings) {
  Status status = settings.validate();
  if (!status.ok()) return status;
  if (sets.size() != labels.size()) {
    return Status::error(StatusCode::kInvalidArgument, std::to_string(sets.size()) + " candidate sets for " +
                                                           std::to_string(labels.size()) + " label lists");
  }
  std::vector<dlib::ranking_pair<DlibVector>> pairs;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const CandidateSet& set = *sets[s];
    const std::vector<double>& label = *labels[s];
    if (label.size() != set.size()) {
      return Status::error(StatusCode::kInvalidArgument, "labels[" + std::to_string(s) + "] has " +
                                                             std::to_string(label.size()) + " labels for " +
                                                             std::to_string(set.size()) + " candidates");
    }
    for (std::size_t i = 0; i < label.size(); ++i) {
      if (!std::isfinite(label[i])) {
        return Status::error(StatusCode::kNonFinite,
                             "labels[" + std::to_string(s) + "][" + std::to_string(i) + "] is not finite");
      }
    }
    // One ranking pair per label level: that level above every lower one, so each ordered pair counts once.
    const std::set<double> levels(label.begin(), label.end());
    for (double level : levels) {
      dlib::ranking_pair<DlibVector> pair;
      for (std::size_t i = 0; i < label.size(); ++i) {
        const DlibVector phi = toDlib(set.features().row(static_cast<Eigen::Index>(i)).transpose());
        if (label[i] == level) pair.relevant.push_back(phi);
        if (label[i] < level) pair.nonrelevant.push_back(phi);
      }
      if (!pair.relevant.empty() && !pair.nonrelevant.empty()) pairs.push_back(std::move(pair));
    }
  }
  if (pairs.empty()) {
    return Status::error(StatusCode::kInvalidArgument, "no training set has two different labels");
  }
  dlib::svm_rank_trainer<dlib::linear_kernel<DlibVector>> trainer;
  trainer.set_c(settings.c);
  trainer.set_epsilon(settings.epsilon);
  const auto function = trainer.train(pairs);
  return std::unique_ptr<OracleSvmRanker>(new OracleSvmRanker(toEigen(function.basis_vectors(0))));
}

}  // namespace coactive
