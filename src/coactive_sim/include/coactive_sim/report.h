#pragma once
// Aggregates of an evaluation run and the files `make eval` writes: CSV tables, the markdown report that puts our
// figures beside the paper's and checks each of its claims, and the raw per-round CSV. ROS-free.
// Thread safety: pure functions.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_sim/evaluation.h"

namespace coactive {
namespace sim {

/// One cell group of Table 1: mean over (task, seed) of the average nDCG over rounds 0..rounds-1, per category;
/// category "mean" is the mean of the three category means (as the paper's Mean column). sd is across seeds.
struct Table1Row {
  std::string setting, ranker, category;
  double ndcg1 = 0.0, ndcg3 = 0.0;
  double sd1 = 0.0, sd3 = 0.0;
  int sessions = 0;
};
/// `only` (optional): keys "setting/task" of the tasks to include. `at_round` >= 0: the rankings of that round only
/// (e.g. `rounds`, after the last feedback) instead of the mean over rounds 0..rounds-1. `protocol`: the users'
/// protocol whose sessions count (protocolName).
std::vector<Table1Row> computeTable1(const EvalResults& results, int rounds,
                                     const std::set<std::string>* only = nullptr, int at_round = -1,
                                     const std::string& protocol = "paper");
/// Fig. 8's series name of a feedback under a protocol: the feedback name for the paper protocol, else
/// "<feedback>/<protocol>".
std::string feedbackSeries(const std::string& feedback, const std::string& protocol);
std::string feedbackSeries(const CurveRow& row);

/// A mean curve over tasks and seeds: value per round.
struct CurvePoint {
  std::string setting, group, series;  ///< group: split (Fig. 7) or ""; series: ranker / feedback
  int round = 0;
  double ndcg1 = 0.0, ndcg3 = 0.0, regret = 0.0;
  int sessions = 0;
};
/// Fig. 7 (paper protocol): per setting and split, tpp / mmp_online (untrained, from Table 1 sessions on the tasks that
/// have training tasks in the split), their pre-trained runs, manual and oracle_svm.
std::vector<CurvePoint> computeGeneralisation(const EvalResults& results);
/// Fig. 8: TPP per feedback type.
std::vector<CurvePoint> computeFeedbackTypes(const EvalResults& results);

/// Average regret REG_T = (1/T) sum_{t<T} regret_t of untrained TPP (Table 1 sessions), T = 1..rounds, with the
/// least-squares fit c / sqrt(T) and the log-log slope of REG_T against T.
struct RegretCurve {
  std::string setting;
  std::vector<double> average;  ///< index T-1
  double c = 0.0;               ///< fit of average[T-1] ~ c / sqrt(T)
  double slope = 0.0;           ///< d log REG_T / d log T (the O(1/sqrt T) shape has -0.5)
};
std::vector<RegretCurve> computeRegret(const EvalResults& results, int rounds);

/// What the run was, for the report's header.
struct ReportContext {
  std::string command;
  std::string candidates;     ///< e.g. "80 per task, sampler seed 1"
  double wall_seconds = 0.0;  ///< whole command, loading included
  int threads = 1;
};

/// Writes table1.csv, fig7.csv, fig8.csv, regret.csv, informativeness.csv, user_study.csv and report.md into
/// `out_dir`, and rounds.csv (every evaluated ranking) into `raw_dir`. Creates the directories.
Status writeEvaluation(const EvalResults& results, const EvalSettings& settings, const ReportContext& context,
                       const std::string& out_dir, const std::string& raw_dir);

/// The markdown report alone.
std::string renderReport(const EvalResults& results, const EvalSettings& settings, const ReportContext& context);

}  // namespace sim
}  // namespace coactive
