#pragma once
// How far one linear score on the paper's features can serve one user at the start of a task, before any feedback
// on it: the robot that already knows the user as well as a single w can (what pre-training could reach at best),
// and planning for that score (issue 12's "what is reachable").
//
// SVM-rank (coactive_learner's OracleSvmRanker) is fitted to the user's own noise-free Likert labels of every
// candidate of every task of a suite at once (in sample, one w for all the tasks, as the study's learner profile has
// one w per user; C picked in hindsight from a grid: the value whose top candidates satisfy the user on the most
// tasks, ties by the higher mean s* of the tops). Then, per task:
// - whether some candidate reaches the user's satisfied score at all (what no ranking can exceed);
// - whether the top candidate under the fitted w does;
// - whether planning for the fitted w does: the caller's proposer (e.g. Planner::propose, as proposer_node runs it)
//   improves the top `seeds` candidates under w . phi, and the best true s* among the proposals is kept.
// It is not a bound on the online loop, whose w keeps learning within a task from its feedback and whose proposals,
// corrections and fresh samples offer more. The fit is one w that exists, not the best one: a "satisfies" is shown
// by construction, a "does not" is not a proof. It reads s* (labels), so it is a diagnosis only, never part of
// learning or sampling.
//
// Thread safety: a free function; the proposer and the extractor are called from the calling thread only.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_learner/features.h"
#include "coactive_planner/planner.h"
#include "coactive_sim/evaluation.h"

namespace coactive {
namespace sim {

/// Proposals for `task` from `seeds` under `score` (higher is better), valid trajectories only.
using CeilingProposer = std::function<std::vector<Trajectory>(
    const EvalTask& task, const std::vector<Trajectory>& seeds, const TrajectoryScore& score)>;

struct CeilingTask {
  std::string task;
  double best = 0.0;      ///< the user's best s* over the candidates
  double top = 0.0;       ///< the user's s* of the top candidate under the fitted w
  double proposed = 0.0;  ///< the best s* among the top and the proposals for the fitted w (= top without a proposer)
};

struct LinearCeilingResult {
  double c = 0.0;                  ///< the chosen SVM regularisation
  double satisfied_score = 0.0;    ///< the user's (UserProfile::satisfied_score)
  Eigen::VectorXd weights;         ///< the fitted w
  std::vector<CeilingTask> tasks;  ///< in the order of the suite
  int satisfiable() const;         ///< tasks whose best candidate reaches satisfied_score
  int topSatisfies() const;        ///< tasks whose top under w does
  int proposedSatisfies() const;   ///< tasks where the top or a proposal for w does
};

struct CeilingSettings {
  std::vector<double> c_grid = {0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0};
  int seeds = 3;  ///< candidates (the top ones under w) the proposer improves per task, >= 1
};

/// The ceiling for user `profile` (an index into userProfiles(), as EvalTask::scores) on `tasks`. `proposer` and
/// `extractor` may both be null (no planning step); otherwise both are needed. kInvalidArgument for an empty suite,
/// a profile out of range, an empty grid or seeds < 1, or when no C can be fitted (the status of the last fit).
Result<LinearCeilingResult> linearCeiling(const std::vector<EvalTask>& tasks, int profile,
                                          const CeilingSettings& settings, const CeilingProposer* proposer,
                                          FeatureExtractor* extractor);

}  // namespace sim
}  // namespace coactive
