#include "coactive_sim/linear_ceiling.h"

#include <algorithm>
#include <limits>

#include "coactive_learner/ranker.h"
#include "coactive_learner/svm_rankers.h"
#include "coactive_learner/tpp.h"
#include "coactive_sim/expert.h"

namespace coactive {
namespace sim {
namespace {

/// The top candidate of every task under `ranker` (coactive_learner's rank(), ties as the learner breaks them) and
/// the user's s* of it.
std::vector<CeilingTask> topsUnder(const std::vector<EvalTask>& tasks, int profile, const Ranker& ranker) {
  std::vector<CeilingTask> out;
  for (const EvalTask& task : tasks) {
    const std::vector<double>& scores = task.scores[profile];
    CeilingTask line;
    line.task = task.info.setting + "/" + task.info.name;
    line.best = *std::max_element(scores.begin(), scores.end());
    line.top = scores[rank(ranker, task.candidates).order.front()];
    line.proposed = line.top;
    out.push_back(std::move(line));
  }
  return out;
}

/// (tasks whose top satisfies, mean s* of the tops): the order in which C values compete.
std::pair<int, double> quality(const std::vector<CeilingTask>& lines, double satisfied) {
  int count = 0;
  double sum = 0.0;
  for (const CeilingTask& line : lines) {
    count += line.top >= satisfied ? 1 : 0;
    sum += line.top;
  }
  return {count, lines.empty() ? 0.0 : sum / static_cast<double>(lines.size())};
}

/// Planning for `weights` on every task: the proposer improves the top settings.seeds candidates under w . phi.
void proposeForWeights(const std::vector<EvalTask>& tasks, int profile, const CeilingSettings& settings,
                       const CeilingProposer& proposer, FeatureExtractor& extractor, LinearCeilingResult* result) {
  const UserProfile& user = userProfiles()[profile];
  LinearRanker ranker;
  if (!ranker.setWeights(result->weights).ok()) return;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const EvalTask& task = tasks[t];
    if (task.candidates.trajectories().size() != task.candidates.size()) continue;  // features without trajectories
    const std::vector<std::uint32_t> order = rank(ranker, task.candidates).order;
    std::vector<Trajectory> seeds;
    for (std::size_t k = 0; k < order.size() && static_cast<int>(k) < settings.seeds; ++k) {
      seeds.push_back(task.candidates.trajectories()[order[k]]);
    }
    const TrajectoryScore score = [&](const Trajectory& trajectory) {
      const Result<Eigen::VectorXd> phi = extractor.compute(task.info.scene, trajectory);
      return phi.ok() ? result->weights.dot(phi.value()) : -std::numeric_limits<double>::infinity();
    };
    const SimulatedExpert expert(user, task.limits);
    for (const Trajectory& proposal : proposer(task, seeds, score)) {
      result->tasks[t].proposed = std::max(result->tasks[t].proposed, expert.score(task.info.scene, proposal));
    }
  }
}

}  // namespace

int LinearCeilingResult::satisfiable() const {
  return static_cast<int>(
      std::count_if(tasks.begin(), tasks.end(), [&](const CeilingTask& t) { return t.best >= satisfied_score; }));
}

int LinearCeilingResult::topSatisfies() const {
  return static_cast<int>(
      std::count_if(tasks.begin(), tasks.end(), [&](const CeilingTask& t) { return t.top >= satisfied_score; }));
}

int LinearCeilingResult::proposedSatisfies() const {
  return static_cast<int>(
      std::count_if(tasks.begin(), tasks.end(), [&](const CeilingTask& t) { return t.proposed >= satisfied_score; }));
}

Result<LinearCeilingResult> linearCeiling(const std::vector<EvalTask>& tasks, int profile,
                                          const CeilingSettings& settings, const CeilingProposer* proposer,
                                          FeatureExtractor* extractor) {
  if (tasks.empty()) return Status::error(StatusCode::kInvalidArgument, "linear ceiling: no tasks");
  if (profile < 0 || profile >= static_cast<int>(userProfiles().size())) {
    return Status::error(StatusCode::kInvalidArgument,
                         "linear ceiling: profile " + std::to_string(profile) + " out of range");
  }
  if (settings.c_grid.empty() || settings.seeds < 1) {
    return Status::error(StatusCode::kInvalidArgument, "linear ceiling: an empty C grid or seeds < 1");
  }
  if ((proposer == nullptr) != (extractor == nullptr)) {
    return Status::error(StatusCode::kInvalidArgument, "linear ceiling: a proposer needs an extractor and vice versa");
  }
  std::vector<const CandidateSet*> sets;
  std::vector<std::vector<double>> labels;
  for (const EvalTask& task : tasks) {
    if (profile >= static_cast<int>(task.profile_labels.size()) || profile >= static_cast<int>(task.scores.size())) {
      return Status::error(StatusCode::kInvalidArgument, "linear ceiling: task " + task.info.name +
                                                             " has no labels of profile " + std::to_string(profile));
    }
    sets.push_back(&task.candidates);
    labels.emplace_back(task.profile_labels[profile].begin(), task.profile_labels[profile].end());
  }
  std::vector<const std::vector<double>*> label_ptrs;
  for (const std::vector<double>& l : labels) label_ptrs.push_back(&l);

  LinearCeilingResult result;
  result.satisfied_score = userProfiles()[profile].satisfied_score;
  Status last = Status::error(StatusCode::kInvalidArgument, "linear ceiling: no fit");
  std::pair<int, double> best{-1, -std::numeric_limits<double>::infinity()};
  for (double c : settings.c_grid) {
    SvmSettings svm;
    svm.c = c;
    Result<std::unique_ptr<OracleSvmRanker>> fitted = OracleSvmRanker::train(sets, label_ptrs, svm);
    if (!fitted.ok()) {
      last = fitted.status();
      continue;
    }
    std::vector<CeilingTask> lines = topsUnder(tasks, profile, *fitted.value());
    const std::pair<int, double> q = quality(lines, result.satisfied_score);
    if (q > best) {
      best = q;
      result.c = c;
      result.weights = fitted.value()->weights();
      result.tasks = std::move(lines);
    }
  }
  if (best.first < 0) return last;
  if (proposer != nullptr) proposeForWeights(tasks, profile, settings, *proposer, *extractor, &result);
  return result;
}

}  // namespace sim
}  // namespace coactive
