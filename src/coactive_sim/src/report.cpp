#include "coactive_sim/report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace coactive {
namespace sim {
namespace {

/// Table 1's columns: the three task categories and their mean.
const std::vector<std::string> kTable1Columns = {"manipulation_centric", "environment_centric", "human_centric",
                                                 "mean"};
const std::vector<std::string> kTable1Order = {
    "random",     "sstar_oracle",  "tpp_ideal_feedback", "geometric",        "geometric_generation", "manual",
    "mmp_online", "tpp",           "tpp_scaled",         "tpp_standardised", "tpp_object_object",    "tpp_robot",
    "tpp_object", "tpp_object_env"};
/// TPP and its variants (tpp_variants.h): the learners whose gap closed the report states.
const std::vector<std::string> kTppVariants = {"tpp", "tpp_scaled", "tpp_standardised"};
const std::string kPaperProtocol = protocolName(UserProtocol::kPaper);

struct MeanSd {
  double mean = 0.0, sd = 0.0;
  int n = 0;
};

MeanSd meanSd(const std::vector<double>& v) {
  MeanSd m;
  m.n = static_cast<int>(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= v.size();
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / (v.size() - 1));
  }
  return m;
}

std::string fmt(double v, int digits = 2) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

std::string csvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The paper's Table 1 (untrained, nDCG@1 and @3 averaged over 20 feedbacks).
struct PaperCell {
  double at1, at3;
};
const std::map<std::string, std::map<std::string, std::map<std::string, PaperCell>>>& paperTable1() {
  static const std::map<std::string, std::map<std::string, std::map<std::string, PaperCell>>> table = {
      {"grocery",
       {{"geometric",
         {{"manipulation_centric", {.46, .48}},
          {"environment_centric", {.45, .39}},
          {"human_centric", {.31, .30}},
          {"mean", {.40, .39}}}},
        {"manual",
         {{"manipulation_centric", {.61, .62}},
          {"environment_centric", {.77, .77}},
          {"human_centric", {.33, .31}},
          {"mean", {.57, .57}}}},
        {"mmp_online",
         {{"manipulation_centric", {.47, .50}},
          {"environment_centric", {.54, .56}},
          {"human_centric", {.33, .30}},
          {"mean", {.45, .46}}}},
        {"tpp",
         {{"manipulation_centric", {.88, .84}},
          {"environment_centric", {.90, .85}},
          {"human_centric", {.90, .80}},
          {"mean", {.89, .83}}}}}},
      {"household",
       {{"geometric",
         {{"manipulation_centric", {.36, .54}},
          {"environment_centric", {.43, .38}},
          {"human_centric", {.36, .27}},
          {"mean", {.38, .40}}}},
        {"manual",
         {{"manipulation_centric", {.53, .55}},
          {"environment_centric", {.39, .53}},
          {"human_centric", {.40, .37}},
          {"mean", {.44, .48}}}},
        {"mmp_online",
         {{"manipulation_centric", {.83, .82}},
          {"environment_centric", {.42, .51}},
          {"human_centric", {.36, .33}},
          {"mean", {.54, .55}}}},
        {"tpp",
         {{"manipulation_centric", {.93, .92}},
          {"environment_centric", {.85, .75}},
          {"human_centric", {.78, .66}},
          {"mean", {.85, .78}}}}}}};
  return table;
}

/// The paper's Table 1 cells of (setting, ranker) by category, or nullptr when the paper has no such row.
const std::map<std::string, PaperCell>* paperCells(const std::string& setting, const std::string& ranker) {
  const auto& table = paperTable1();
  const auto in_setting = table.find(setting);
  if (in_setting == table.end()) return nullptr;
  const auto row = in_setting->second.find(ranker);
  return row == in_setting->second.end() ? nullptr : &row->second;
}

const Table1Row* findRow(const std::vector<Table1Row>& rows, const std::string& setting, const std::string& ranker,
                         const std::string& category) {
  for (const Table1Row& r : rows) {
    if (r.setting == setting && r.ranker == ranker && r.category == category) return &r;
  }
  return nullptr;
}

const CurvePoint* findPoint(const std::vector<CurvePoint>& points, const std::string& setting, const std::string& group,
                            const std::string& series, int round) {
  for (const CurvePoint& p : points) {
    if (p.setting == setting && p.group == group && p.series == series && p.round == round) return &p;
  }
  return nullptr;
}

int lastRound(const std::vector<CurvePoint>& points, const std::string& setting, const std::string& group,
              const std::string& series) {
  int last = -1;
  for (const CurvePoint& p : points) {
    if (p.setting == setting && p.group == group && p.series == series) last = std::max(last, p.round);
  }
  return last;
}

std::vector<CurvePoint> meanCurves(const std::vector<const CurveRow*>& rows,
                                   const std::function<std::string(const CurveRow&)>& group,
                                   const std::function<std::string(const CurveRow&)>& series) {
  struct Acc {
    double n1 = 0, n3 = 0, reg = 0;
    int n = 0;
  };
  std::map<std::tuple<std::string, std::string, std::string, int>, Acc> acc;
  for (const CurveRow* r : rows) {
    Acc& a = acc[{r->setting, group(*r), series(*r), r->round}];
    a.n1 += r->ndcg1;
    a.n3 += r->ndcg3;
    a.reg += r->regret;
    ++a.n;
  }
  std::vector<CurvePoint> out;
  for (const auto& [key, a] : acc) {
    CurvePoint p;
    std::tie(p.setting, p.group, p.series, p.round) = key;
    p.ndcg1 = a.n1 / a.n;
    p.ndcg3 = a.n3 / a.n;
    p.regret = a.reg / a.n;
    p.sessions = a.n;
    out.push_back(p);
  }
  return out;
}

}  // namespace

std::string feedbackSeries(const std::string& feedback, const std::string& protocol) {
  return protocol == kPaperProtocol ? feedback : feedback + "/" + protocol;
}
std::string feedbackSeries(const CurveRow& row) { return feedbackSeries(row.feedback, row.protocol); }

std::vector<Table1Row> computeTable1(const EvalResults& results, int rounds, const std::set<std::string>* only,
                                     int at_round, const std::string& protocol) {
  // session (setting, ranker, category, seed, task) -> mean over rounds
  std::map<std::tuple<std::string, std::string, std::string, std::uint32_t, std::string>, std::pair<MeanSd, MeanSd>>
      sessions;
  std::map<std::tuple<std::string, std::string, std::string, std::uint32_t, std::string>,
           std::pair<std::vector<double>, std::vector<double>>>
      values;
  for (const CurveRow& r : results.curves) {
    if (r.experiment != "table1" || (at_round >= 0 ? r.round != at_round : r.round >= rounds)) continue;
    if (r.protocol != protocol || (only && !only->count(r.setting + "/" + r.task))) continue;
    auto& v = values[{r.setting, r.ranker, r.category, r.seed, r.task}];
    v.first.push_back(r.ndcg1);
    v.second.push_back(r.ndcg3);
  }
  // (setting, ranker, category, seed) -> per-task session means
  std::map<std::tuple<std::string, std::string, std::string, std::uint32_t>,
           std::pair<std::vector<double>, std::vector<double>>>
      per_seed;
  for (const auto& [key, v] : values) {
    auto& s = per_seed[{std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key)}];
    s.first.push_back(meanSd(v.first).mean);
    s.second.push_back(meanSd(v.second).mean);
  }
  // (setting, ranker, category) -> per-seed category means; category "mean" from the per-seed category means.
  std::map<std::tuple<std::string, std::string, std::string>, std::pair<std::vector<double>, std::vector<double>>>
      per_cell;
  std::map<std::tuple<std::string, std::string>, int> session_count;
  std::map<std::tuple<std::string, std::string, std::uint32_t>, std::pair<std::vector<double>, std::vector<double>>>
      category_means;
  std::map<std::tuple<std::string, std::string, std::string>, int> cell_sessions;
  for (const auto& [key, v] : per_seed) {
    const auto& [setting, ranker, category, seed] = key;
    const double m1 = meanSd(v.first).mean, m3 = meanSd(v.second).mean;
    auto& cell = per_cell[{setting, ranker, category}];
    cell.first.push_back(m1);
    cell.second.push_back(m3);
    cell_sessions[{setting, ranker, category}] += static_cast<int>(v.first.size());
    auto& cm = category_means[{setting, ranker, seed}];
    cm.first.push_back(m1);
    cm.second.push_back(m3);
    session_count[{setting, ranker}] += static_cast<int>(v.first.size());
  }
  for (const auto& [key, v] : category_means) {
    auto& cell = per_cell[{std::get<0>(key), std::get<1>(key), "mean"}];
    cell.first.push_back(meanSd(v.first).mean);
    cell.second.push_back(meanSd(v.second).mean);
  }
  std::set<std::string> settings;
  for (const auto& [key, v] : per_cell) settings.insert(std::get<0>(key));
  std::vector<Table1Row> rows;
  for (const std::string& setting : settings) {
    for (const std::string& ranker : kTable1Order) {
      for (const std::string& category : kTable1Columns) {
        const auto it = per_cell.find({setting, ranker, category});
        if (it == per_cell.end()) continue;
        Table1Row row;
        row.setting = setting;
        row.ranker = ranker;
        row.category = category;
        const MeanSd a = meanSd(it->second.first), b = meanSd(it->second.second);
        row.ndcg1 = a.mean;
        row.sd1 = a.sd;
        row.ndcg3 = b.mean;
        row.sd3 = b.sd;
        row.sessions =
            category == "mean" ? session_count[{setting, ranker}] : cell_sessions[{setting, ranker, category}];
        rows.push_back(row);
      }
    }
  }
  return rows;
}

std::vector<CurvePoint> computeGeneralisation(const EvalResults& results) {
  std::map<std::pair<std::string, std::string>, std::set<std::string>> split_tasks;  // (setting, split) -> tasks
  for (const CurveRow& r : results.curves) {
    if (r.experiment == "generalisation") split_tasks[{r.setting, r.split}].insert(r.task);
  }
  std::vector<const CurveRow*> rows;
  std::vector<CurveRow> copies;
  copies.reserve(results.curves.size());
  for (const CurveRow& r : results.curves) {
    if (r.protocol != kPaperProtocol) continue;
    if (r.experiment == "generalisation") {
      rows.push_back(&r);
    } else if (r.experiment == "table1" && (r.ranker == "tpp" || r.ranker == "mmp_online" || r.ranker == "manual")) {
      for (const auto& [key, tasks] : split_tasks) {
        if (key.first != r.setting || !tasks.count(r.task)) continue;
        CurveRow c = r;
        c.split = key.second;
        copies.push_back(c);
      }
    }
  }
  for (const CurveRow& c : copies) rows.push_back(&c);
  return meanCurves(
      rows, [](const CurveRow& r) { return r.split; }, [](const CurveRow& r) { return r.ranker; });
}

std::vector<CurvePoint> computeFeedbackTypes(const EvalResults& results) {
  std::vector<const CurveRow*> rows;
  for (const CurveRow& r : results.curves) {
    if (r.experiment == "feedback_types") rows.push_back(&r);
  }
  return meanCurves(
      rows, [](const CurveRow&) { return std::string(); }, [](const CurveRow& r) { return feedbackSeries(r); });
}

std::vector<RegretCurve> computeRegret(const EvalResults& results, int rounds) {
  std::map<std::string, std::map<std::string, std::vector<double>>> sessions;  // setting -> session -> regret
  for (const CurveRow& r : results.curves) {
    if (r.experiment != "table1" || r.ranker != "tpp" || r.round >= rounds || r.protocol != kPaperProtocol) continue;
    auto& v = sessions[r.setting][r.task + "/" + std::to_string(r.seed)];
    if (static_cast<int>(v.size()) <= r.round) v.resize(r.round + 1, 0.0);
    v[r.round] = r.regret;
  }
  std::vector<RegretCurve> out;
  for (const auto& [setting, by_session] : sessions) {
    RegretCurve curve;
    curve.setting = setting;
    curve.average.assign(rounds, 0.0);
    for (const auto& [key, v] : by_session) {
      double sum = 0.0;
      for (int t = 0; t < rounds && t < static_cast<int>(v.size()); ++t) {
        sum += v[t];
        curve.average[t] += sum / (t + 1);
      }
    }
    for (double& a : curve.average) a /= std::max<std::size_t>(1, by_session.size());
    double num = 0.0, den = 0.0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (int t = 1; t <= rounds; ++t) {
      num += curve.average[t - 1] / std::sqrt(t);
      den += 1.0 / t;
      if (curve.average[t - 1] > 1e-12) {
        const double x = std::log(t), y = std::log(curve.average[t - 1]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        ++m;
      }
    }
    curve.c = den > 0 ? num / den : 0.0;
    curve.slope = m > 1 ? (m * sxy - sx * sy) / (m * sxx - sx * sx) : 0.0;
    out.push_back(curve);
  }
  return out;
}

namespace {

using StudyByProfile = std::map<std::string, std::map<std::string, std::vector<const StudyRow*>>>;

/// "a (b)": a value with its partner (nDCG@1 with @3, a mean with its sd).
std::string fmtPair(double a, double b, int digits = 2) { return fmt(a, digits) + " (" + fmt(b, digits) + ")"; }

std::string fmtNdcg(const Table1Row& r) { return fmtPair(r.ndcg1, r.ndcg3); }

std::string meanSdText(const std::vector<double>& v) {
  const MeanSd m = meanSd(v);
  return fmtPair(m.mean, m.sd, 1);
}

/// `value` of `p`, or "-" when there is no such point.
std::string pointText(const CurvePoint* p, double CurvePoint::*value) { return p ? fmt(p->*value) : "-"; }

void tableRow(std::ostream& md, const std::vector<std::string>& cells) {
  md << "|";
  for (const std::string& cell : cells) md << " " << cell << " |";
  md << "\n";
}

void tableHeader(std::ostream& md, const std::vector<std::string>& columns) {
  tableRow(md, columns);
  tableRow(md, std::vector<std::string>(columns.size(), "---"));
}

void claimRow(std::ostream& md, const std::string& claim, const std::string& where, const std::string& ours,
              bool holds) {
  tableRow(md, {claim, where, ours, holds ? "holds" : "does not hold"});
}

void renderHeader(std::ostream& md, const EvalResults& results, const EvalSettings& settings,
                  const ReportContext& context) {
  md << "# Reproducing the paper's evaluation on simulated users\n\n"
     << "Generated by `make eval` (" << context.command << "); do not edit by hand. The analysis of the claims "
     << "that do not hold is in [analysis.md](analysis.md).\n\n";
  md << "- Tasks: ";
  for (const auto& [setting, n] : results.tasks_per_setting) md << setting << " " << n << "; ";
  md << "candidates: " << context.candidates << " (sampled once by the planner library, cached; `make candidates`).\n"
     << "- Seeds: " << settings.seeds.size() << " (judgement noise and random draws; candidates and labels are "
     << "fixed). Feedback for Table 1, Fig. 7 and regret: " << strategyName(settings.strategy) << ", "
     << settings.rounds << " rounds; judgement noise sd " << fmt(settings.feedback.judgement_noise, 3)
     << "; expert label noise rate " << fmt(settings.label_noise, 3) << ".\n"
     << "- Zero-G / interactive corrections (Fig. 8, user study): the `"
     << correctionStyleName(settings.correction.style)
     << "` style of coactive_sim/correction.h, through the planner's minimum-jerk deformation; "
     << (settings.correction.stop_at_contact ? "a target out of reach or in collision stops at contact"
                                             : "a request with a target out of reach or in collision is refused")
     << " (`--correction-contact " << (settings.correction.stop_at_contact ? "stop" : "refuse") << "`); "
     << (settings.correction.hazard_aside ? "a stretch above a hazard is pushed aside as a whole"
                                          : "each waypoint above a hazard moves by its own shortest move")
     << " (`--correction-hazard " << (settings.correction.hazard_aside ? "aside" : "edge") << "`); "
     << (settings.correction.max_segment_targets == 0
             ? std::string("every waypoint of the stretch moves")
             : "at most " + std::to_string(settings.correction.max_segment_targets) + " waypoints of the stretch move")
     << " (`--correction-targets " << settings.correction.max_segment_targets << "`); "
     << (settings.correction.next_penalty
             ? "when no variant of the costliest penalty's fix looks better, the next penalty's, then the worst "
               "waypoint's moves are tried"
             : "when no variant of the costliest penalty's fix looks better, there is no feedback")
     << " (`--correction-fallback " << (settings.correction.next_penalty ? "next" : "none") << "`); "
     << (settings.correction.insert_approach ? "a sideways approach into a slot is lined up above it"
                                             : "a sideways approach into a slot is left alone")
     << " (`--correction-approach " << (settings.correction.insert_approach ? "vertical" : "none") << "`)"
     << (settings.correction_ranker == "tpp" ? std::string()
                                             : "; the zero-G curve teaches `" + settings.correction_ranker + "`")
     << ".\n"
     << "- Wall time: " << fmt(context.wall_seconds, 1) << " s for the whole command (" << fmt(results.seconds, 1)
     << " s in the experiments) on " << context.threads << " threads.\n"
     << "- The expert is the simulated user profile `" << kExpertProfile
     << "` (s* defined in src/coactive_sim/include/coactive_sim/expert.h, fixed before any result existed); "
     << "labels are Likert 1-5 from fixed thresholds on s*.\n\n";
  if (!results.notes.empty()) {
    md << "## Not run\n\n";
    for (const std::string& n : results.notes) md << "- " << n << "\n";
    md << "\n";
  }
}

/// One setting's Table 1: ours per category, the paper's in brackets, then the across-seed sd of the mean column.
/// "62% by nDCG@1, 50% by nDCG@3": the share of the gap between the random and s*-oracle rows that TPP closes.
std::string gapClosed(const std::vector<Table1Row>& rows, const std::string& setting,
                      const std::string& learner = "tpp") {
  const Table1Row* random = findRow(rows, setting, "random", "mean");
  const Table1Row* oracle = findRow(rows, setting, "sstar_oracle", "mean");
  const Table1Row* tpp = findRow(rows, setting, learner, "mean");
  if (!random || !oracle || !tpp || !(oracle->ndcg1 > random->ndcg1) || !(oracle->ndcg3 > random->ndcg3)) {
    return "- (no gap)";
  }
  return fmt(100.0 * (tpp->ndcg1 - random->ndcg1) / (oracle->ndcg1 - random->ndcg1), 0) + "% by nDCG@1, " +
         fmt(100.0 * (tpp->ndcg3 - random->ndcg3) / (oracle->ndcg3 - random->ndcg3), 0) + "% by nDCG@3";
}

void renderTable1(std::ostream& md, const std::vector<Table1Row>& rows, const std::string& setting) {
  tableHeader(md, {"ranker", "manipulation", "environment", "human", "mean", "paper mean"});
  for (const std::string& ranker : kTable1Order) {
    if (!findRow(rows, setting, ranker, "mean")) continue;
    const std::map<std::string, PaperCell>* paper = paperCells(setting, ranker);
    md << "| " << ranker;
    for (const std::string& c : kTable1Columns) {
      const Table1Row* r = findRow(rows, setting, ranker, c);
      md << " | " << (r ? fmtNdcg(*r) : "-");
      if (paper && r) md << " [" << fmtPair(paper->at(c).at1, paper->at(c).at3) << "]";
    }
    md << " | " << (paper ? fmtPair(paper->at("mean").at1, paper->at("mean").at3) : "-") << " |\n";
  }
  md << "\nGap closed, (learner - random) / (s*-oracle - random):";
  for (const std::string& learner : kTppVariants) {
    if (findRow(rows, setting, learner, "mean"))
      md << " " << learner << " " << gapClosed(rows, setting, learner) << ";";
  }
  md << "\n";
  md << "\nOurs first, the paper's in brackets. Across-seed sd of the mean column (nDCG@1/@3): ";
  for (const std::string& ranker : kTable1Order) {
    if (const Table1Row* r = findRow(rows, setting, ranker, "mean")) {
      md << ranker << " " << fmt(r->sd1, 3) << "/" << fmt(r->sd3, 3) << "; ";
    }
  }
  md << "\n\n";
}

/// "After N feedbacks" line of one setting: the reference rows, the baselines and every TPP variant.
void renderAfterLine(std::ostream& md, const std::vector<Table1Row>& after, const std::string& setting, int rounds) {
  md << "After " << rounds << " feedbacks (the ranking of round " << rounds
     << "), mean of categories, nDCG@1 (nDCG@3):";
  for (const char* ranker : {"random", "sstar_oracle", "tpp_ideal_feedback", "geometric", "manual", "mmp_online", "tpp",
                             "tpp_scaled", "tpp_standardised"}) {
    if (const Table1Row* r = findRow(after, setting, ranker, "mean")) md << " " << ranker << " " << fmtNdcg(*r) << ";";
  }
  md << " gap closed";
  for (const std::string& learner : kTppVariants) {
    if (findRow(after, setting, learner, "mean"))
      md << " " << learner << " " << gapClosed(after, setting, learner) << ";";
  }
  md << "\n\n";
}

void renderTable1Section(std::ostream& md, const EvalResults& results, const EvalSettings& settings,
                         const std::vector<Table1Row>& table) {
  md << "## Table 1: untrained, nDCG@1 (nDCG@3) averaged over " << settings.rounds << " feedbacks\n\n"
     << "The paper's users (protocol `paper`, coactive_sim/feedback.h): they click the first trajectory that looks "
     << "better by any margin; Table 1 with users who judge like people follows below. "
     << "Reference rows, not learners: `random` ranks by a seeded random score per candidate; `sstar_oracle` ranks by "
     << "the expert's own s* (a perfect learner from round 0: the ceiling on these noisy labels; against the "
     << "noise-free labels it scores 1 by construction, see the diagnostics); "
     << "`tpp_ideal_feedback` is TPP learning from alpha = 1 feedback (the candidate with the highest true s* "
     << "whenever it beats the top). "
     << "Rankers: `geometric` ranks the shortest held-object path first (task-independent geometric planning); "
     << "`geometric_generation` keeps the sampler's generation order, whose first slots are a carry around a "
     << "scene object and a via-pose plan that keeps the object upright (so it is not purely geometric); `manual` "
     << "is coactive_learner's hand-coded "
     << "preferences; `mmp_online` is MMP-online with C chosen in hindsight (below); `tpp` is the paper's TPP, "
     << "`tpp_scaled` and `tpp_standardised` its variants of coactive_learner/tpp_variants.h (fixed feature scales "
     << "from the pooled candidates; per-candidate-set standardisation); `tpp_<group>` is TPP with one "
     << "feature group only.\n\n";
  const std::vector<Table1Row> after = computeTable1(results, settings.rounds, nullptr, settings.rounds);
  for (const auto& [setting, n] : results.tasks_per_setting) {
    md << "### " << setting << " (all " << n << " tasks)\n\n";
    renderTable1(md, table, setting);
    renderAfterLine(md, after, setting, settings.rounds);
  }
}

/// Table 1 again for each protocol after the paper's: all tasks, after the last feedback, the discriminative tasks,
/// and the share of re-rank feedbacks that were truly worse than the top (Fig. 8's re-rank sessions).
void renderProtocolTables(std::ostream& md, const EvalResults& results, const EvalSettings& settings) {
  std::set<std::string> discriminative;
  for (const TaskSummary& t : results.tasks) {
    if (t.discriminative()) discriminative.insert(t.setting + "/" + t.task);
  }
  for (std::size_t p = 1; p < settings.protocols.size(); ++p) {
    const std::string protocol = protocolName(settings.protocols[p]);
    const std::vector<Table1Row> table = computeTable1(results, settings.rounds, nullptr, -1, protocol);
    const std::vector<Table1Row> after = computeTable1(results, settings.rounds, nullptr, settings.rounds, protocol);
    const std::vector<Table1Row> on_discriminative =
        computeTable1(results, settings.rounds, &discriminative, -1, protocol);
    const std::vector<Table1Row> after_discriminative =
        computeTable1(results, settings.rounds, &discriminative, settings.rounds, protocol);
    md << "## Table 1 with users who judge like people (protocol `" << protocol << "`)\n\n"
       << "The same candidates, labels, expert and " << strategyName(settings.strategy) << " feedback; the users "
       << "judge with a just-noticeable difference of " << fmt(kJustNoticeableDifference, 2) << " on s*, look again "
       << "before they click, abstain when nothing looks better by that margin, and are satisfied only when nothing "
       << "shown looks better and the top is acceptable to them (coactive_sim/feedback.h; decided before it was run, "
       << "analysis.md). The paper's numbers in brackets belong to the paper's protocol.\n\n";
    for (const auto& [setting, n] : results.tasks_per_setting) {
      md << "### " << setting << ", `" << protocol << "` users (all " << n << " tasks)\n\n";
      renderTable1(md, table, setting);
      renderAfterLine(md, after, setting, settings.rounds);
      md << "On the discriminative tasks only: mean over rounds 0-" << settings.rounds - 1 << ":";
      for (const char* ranker : {"random", "sstar_oracle", "tpp", "tpp_scaled", "tpp_standardised"}) {
        if (const Table1Row* r = findRow(on_discriminative, setting, ranker, "mean"))
          md << " " << ranker << " " << fmtNdcg(*r) << ";";
      }
      md << " after " << settings.rounds << ":";
      for (const char* ranker : {"random", "sstar_oracle", "tpp", "tpp_scaled", "tpp_standardised"}) {
        if (const Table1Row* r = findRow(after_discriminative, setting, ranker, "mean"))
          md << " " << ranker << " " << fmtNdcg(*r) << ";";
      }
      md << " gap closed after " << settings.rounds << ":";
      for (const std::string& learner : kTppVariants) {
        if (findRow(after_discriminative, setting, learner, "mean"))
          md << " " << learner << " " << gapClosed(after_discriminative, setting, learner) << ";";
      }
      md << "\n\n";
    }
    md << "Re-rank feedback truly worse than the top (share of the feedbacks given; Fig. 8's untrained TPP "
       << "sessions, " << settings.feedback_type_rounds << " rounds), `paper` users vs `" << protocol << "` users:";
    for (const InformativenessRow& info : results.informativeness) {
      if (info.protocol != protocol) continue;
      for (const InformativenessRow& old : results.informativeness) {
        if (old.protocol != kPaperProtocol || old.setting != info.setting || old.feedback != info.feedback) continue;
        md << " " << info.setting << " " << info.feedback << " " << fmt(100.0 * old.summary.worse_feedback_share, 1)
           << "% of " << old.summary.feedbacks << " vs " << fmt(100.0 * info.summary.worse_feedback_share, 1) << "% of "
           << info.summary.feedbacks << ";";
      }
    }
    md << "\n\n";
  }
}

void renderMmpChoice(std::ostream& md, const EvalResults& results, const EvalSettings& settings) {
  if (results.mmp_c.empty()) return;
  md << "MMP-online's C in hindsight (mean of nDCG@1 and @3 over the Table 1 rankings of the first "
     << settings.mmp_grid_seeds << " seeds):\n\n";
  tableHeader(md, {"setting", "C", "mean nDCG", "chosen"});
  std::vector<const CurveRow*> rows;
  for (const CurveRow& r : results.curves) rows.push_back(&r);
  for (const auto& [setting, chosen] : results.mmp_c) {
    for (const auto& [name, quality] : chooseMmpC(rows, setting, settings).quality) {
      const std::string c = name.substr(name.find('@') + 1);
      tableRow(md, {setting, c, fmt(quality, 3), c == chosen ? "yes" : ""});
    }
  }
  md << "\n";
}

/// How the expert labels each candidate set, and Table 1 again on the tasks that can tell rankers apart.
void renderDiagnostics(std::ostream& md, const EvalResults& results, const EvalSettings& settings) {
  std::set<std::string> discriminative;
  for (const TaskSummary& t : results.tasks) {
    if (t.discriminative()) discriminative.insert(t.setting + "/" + t.task);
  }
  const std::vector<Table1Row> table = computeTable1(results, settings.rounds, &discriminative);
  md << "## Benchmark diagnostics: the expert's labels of each candidate set\n\n"
     << "Noise-free Likert labels of the expert (`" << kExpertProfile << "`) over each task's candidates. On a task "
     << "whose candidates all get the same label every ranking has the same nDCG, apart from the label noise, so "
     << "such a task cannot tell rankers apart; the tables below repeat Table 1 on the discriminative tasks "
     << "(at least two distinct labels).\n\n";
  for (const auto& [setting, n] : results.tasks_per_setting) {
    int count = 0;
    tableHeader(md, {setting + " task", "category", "labels 1 / 2 / 3 / 4 / 5", "best s*", "difficulty",
                     "s*-ranked nDCG@1 (@3)"});
    int acceptable = 0, all_low = 0;
    double clean_min = 1.0;  // the s* ranking against the noise-free labels, worst task
    // The ceiling, averaged like Table 1's mean column: per category, then over the categories.
    std::map<std::string, std::array<double, 3>> ceiling;  // category -> sum nDCG@1, sum nDCG@3, tasks
    for (const TaskSummary& t : results.tasks) {
      if (t.setting != setting) continue;
      count += t.discriminative() ? 1 : 0;
      acceptable += t.histogram[3] + t.histogram[4] > 0 ? 1 : 0;
      all_low += t.histogram[0] == std::accumulate(t.histogram.begin(), t.histogram.end(), 0) ? 1 : 0;
      std::array<double, 3>& c = ceiling[t.category];
      c[0] += t.sstar_ndcg1;
      c[1] += t.sstar_ndcg3;
      c[2] += 1.0;
      clean_min = std::min({clean_min, t.sstar_clean_ndcg1, t.sstar_clean_ndcg3});
      std::string labels;
      for (int h : t.histogram) labels += (labels.empty() ? "" : " / ") + std::to_string(h);
      tableRow(md, {t.task + (t.discriminative() ? "" : " (not discriminative)"), t.category, labels, fmt(t.best),
                    fmt(t.difficulty), fmtPair(t.sstar_ndcg1, t.sstar_ndcg3)});
    }
    double ceiling1 = 0.0, ceiling3 = 0.0;
    for (const auto& [category, c] : ceiling) {
      ceiling1 += c[0] / c[2] / static_cast<double>(ceiling.size());
      ceiling3 += c[1] / c[2] / static_cast<double>(ceiling.size());
    }
    md << "\n"
       << acceptable << " of " << n << " " << setting << " tasks have a candidate the expert labels 4 or 5; " << all_low
       << " have every candidate at label 1. Ranked by the expert's own s* with ties in candidate order, the sets "
       << "score " << fmtPair(ceiling1, ceiling3) << " nDCG@1 (nDCG@3), mean of categories as in Table 1; the "
       << "`sstar_oracle` row of Table 1 is the same ranking with the evaluation's tie-break (a seeded permutation), "
       << "so the two differ where candidates tie in s*. Against the noise-free labels the s* ranking scores "
       << fmt(clean_min, 3) << " or more on every task (nDCG@1 and @3): the ceiling's distance from 1 is the label "
       << "noise alone.\n\n"
       << count << " of " << n << " " << setting << " tasks are discriminative. Table 1 on them:\n\n";
    renderTable1(md, table, setting);
  }
}

void renderGeneralisation(std::ostream& md, const EvalResults& results, const EvalSettings& settings,
                          const std::vector<CurvePoint>& general) {
  md << "## Fig. 7: generalisation (nDCG@3)\n\n";
  for (const auto& [setting, n] : results.tasks_per_setting) {
    md << "![fig7 " << setting << "](fig7_" << setting << ".png)\n\n";
    tableHeader(
        md, {setting + " split", "tasks", "series", "round 0", "round 5", "round " + std::to_string(settings.rounds)});
    const auto training = results.training_tasks.find(setting);
    for (int s = 0; s < kNumSplits; ++s) {
      const std::string split = splitName(static_cast<Split>(s));
      int tasks = 0;
      if (training != results.training_tasks.end() && training->second.count(split)) {
        tasks = training->second.at(split);
      }
      for (const char* series :
           {"tpp_pretrained", "tpp", "mmp_online_pretrained", "mmp_online", "manual", "oracle_svm"}) {
        const CurvePoint* p0 = findPoint(general, setting, split, series, 0);
        if (!p0) continue;
        tableRow(md, {split, std::to_string(tasks), series, fmt(p0->ndcg3),
                      pointText(findPoint(general, setting, split, series, 5), &CurvePoint::ndcg3),
                      pointText(findPoint(general, setting, split, series, settings.rounds), &CurvePoint::ndcg3)});
      }
    }
    md << "\n";
  }
}

void renderFeedbackTypes(std::ostream& md, const EvalResults& results, const EvalSettings& settings,
                         const std::vector<CurvePoint>& types) {
  md << "## Fig. 8: feedback types (TPP untrained, nDCG@1, " << settings.feedback_type_rounds << " rounds)\n\n"
     << "![fig8](fig8.png)\n\n";
  tableHeader(md, {"setting", "feedback", "round 0", "round 5", "round 10",
                   "round " + std::to_string(settings.feedback_type_rounds), "alpha", "mean slack", "max slack",
                   "min ratio", "worse share", "rounds", "feedbacks", "worse feedbacks", "phi_obj share"});
  for (const InformativenessRow& info : results.informativeness) {
    const std::string series = feedbackSeries(info.feedback, info.protocol);
    auto at = [&](int r) { return pointText(findPoint(types, info.setting, "", series, r), &CurvePoint::ndcg1); };
    const Informativeness& s = info.summary;
    tableRow(md, {info.setting, series, at(0), at(5), at(10), at(lastRound(types, info.setting, "", series)),
                  fmt(s.alpha, 3), fmt(s.mean_slack, 3), fmt(s.max_slack, 3), fmt(s.min_ratio, 3),
                  fmt(s.worse_share, 3), std::to_string(s.rounds), std::to_string(s.feedbacks),
                  fmt(s.worse_feedback_share, 3), s.measured_feedbacks > 0 ? fmt(s.object_share, 3) : "-"});
  }
  md << "\nalpha = sum_t gain_t / sum_t gap_t over rounds with gap_t > 0, where gain_t = s*(feedback) - s*(top) "
     << "and gap_t = max s* over the candidates - s*(top) under the judging user's own s*; slack_t = max(0, alpha "
     << "gap_t - gain_t); a round without feedback has gain 0. A zero-G correction is a new trajectory and may beat "
     << "every candidate, so its gain can exceed the gap. phi_obj share: the mean over the feedbacks of "
     << "|phi_obj(feedback) - phi_obj(top)|^2 / |phi(feedback) - phi(top)|^2, phi_obj the object's band-power block "
     << "(a bump-shaped correction puts most of what TPP learns there). worse share: of all rounds, those whose "
     << "feedback was truly worse than the top; worse feedbacks: the same share of the feedbacks given. A series "
     << "`<feedback>/jnd` has the users who judge like people (feedback.h).\n\n";
}

void renderRegret(std::ostream& md, const EvalSettings& settings, const std::vector<RegretCurve>& regret) {
  md << "## Regret (TPP untrained, expert s*)\n\n![regret](regret.png)\n\n";
  tableHeader(
      md, {"setting", "REG_1", "REG_5", "REG_" + std::to_string(settings.rounds), "c in c/sqrt(T)", "log-log slope"});
  for (const RegretCurve& c : regret) {
    tableRow(md,
             {c.setting, fmt(c.average.front(), 3), fmt(c.average[std::min<std::size_t>(4, c.average.size() - 1)], 3),
              fmt(c.average.back(), 3), fmt(c.c, 3), fmt(c.slope, 2)});
  }
  md << "\n";
}

void renderStudy(std::ostream& md, const EvalSettings& settings,
                 const std::map<std::string, StudyByProfile>& by_protocol) {
  md << "## Simulated user study (TPP, re-rank click-one-from-5, then a zero-G / interactive correction when no "
        "shown trajectory is better; stop when satisfied, give up when neither helps or after "
     << settings.study_max_rounds << " rounds)\n\n![user study](user_study.png) (the `paper` users)\n\n";
  for (UserProtocol user_protocol : settings.protocols) {
    const std::string protocol = protocolName(user_protocol);
    if (!by_protocol.count(protocol)) continue;
    for (const auto& [setting, profiles] : by_protocol.at(protocol)) {
      tableHeader(md, {setting + " user (`" + protocol + "`)", "re-rank", "zero-G / interactive", "satisfied", "self",
                       "cross"});
      for (const UserProfile& p : userProfiles()) {
        if (!profiles.count(p.name)) continue;
        std::vector<double> rr, zg, sat, self, cross;
        for (const StudyRow* r : profiles.at(p.name)) {
          rr.push_back(r->rerank);
          zg.push_back(r->correction);
          sat.push_back(r->satisfied ? 1.0 : 0.0);
          self.push_back(r->self_score);
          cross.push_back(r->cross_score);
        }
        tableRow(md, {p.name, meanSdText(rr), meanSdText(zg), fmt(meanSd(sat).mean, 2), meanSdText(self),
                      meanSdText(cross)});
      }
      md << "\n";
    }
  }
  md << "Paper (Table 2, means over users): grocery 3.4 re-rank and 2.1 zero-G per task, self 3.8, cross 3.6 "
     << "(mean |self - cross| 0.6); household 2.7 re-rank and 2.1 interactive, self 3.8, cross 3.9.\n\n";
}

void table1Claims(std::ostream& md, const std::vector<Table1Row>& table, const std::string& setting,
                  const std::string& where) {
  const Table1Row* tpp = findRow(table, setting, "tpp", "mean");
  const Table1Row* manual = findRow(table, setting, "manual", "mean");
  const Table1Row* geometric = findRow(table, setting, "geometric", "mean");
  const Table1Row* mmp = findRow(table, setting, "mmp_online", "mean");
  if (tpp && manual && geometric) {
    const bool ok = tpp->ndcg1 > manual->ndcg1 && manual->ndcg1 > geometric->ndcg1 && tpp->ndcg3 > manual->ndcg3 &&
                    manual->ndcg3 > geometric->ndcg3;
    claimRow(md, "TPP > Manual > Geometric (Table 1 mean)", where,
             fmtNdcg(*tpp) + " / " + fmtNdcg(*manual) + " / " + fmtNdcg(*geometric), ok);
  } else {
    tableRow(md, {"TPP > Manual > Geometric", where, "Manual or Geometric missing", "not measured"});
  }
  for (const char* variant : {"tpp_scaled", "tpp_standardised"}) {
    const Table1Row* v = findRow(table, setting, variant, "mean");
    if (!v || !mmp) continue;
    claimRow(md, std::string("(variant) ") + variant + " > MMP-online (Table 1 mean)", where,
             fmtNdcg(*v) + " vs " + fmtNdcg(*mmp), v->ndcg1 > mmp->ndcg1 && v->ndcg3 > mmp->ndcg3);
  }
  if (tpp && mmp) {
    claimRow(md, "TPP > MMP-online (Table 1 mean)", where, fmtNdcg(*tpp) + " vs " + fmtNdcg(*mmp),
             tpp->ndcg1 > mmp->ndcg1 && tpp->ndcg3 > mmp->ndcg3);
  } else {
    tableRow(md, {"TPP > MMP-online", where, "MMP-online missing", "not measured"});
  }
  if (!tpp) return;
  std::string ablations;
  bool ok = true;
  for (const char* ablation : {"tpp_object_object", "tpp_robot", "tpp_object", "tpp_object_env"}) {
    const Table1Row* a = findRow(table, setting, ablation, "mean");
    if (!a) continue;
    ablations += std::string(ablation) + " " + fmtNdcg(*a) + "; ";
    ok = ok && tpp->ndcg1 > a->ndcg1 && tpp->ndcg3 > a->ndcg3;
  }
  claimRow(md, "all features beat each group alone", where, "tpp " + fmtNdcg(*tpp) + "; " + ablations, ok);
}

/// The first round at which `series` has a higher nDCG@3 than `bar`, or -1.
int roundPassing(const std::vector<CurvePoint>& general, const std::string& setting, const std::string& split,
                 const std::string& series, double bar, int rounds) {
  for (int r = 0; r <= rounds; ++r) {
    const CurvePoint* p = findPoint(general, setting, split, series, r);
    if (p && p->ndcg3 > bar) return r;
  }
  return -1;
}

void splitClaims(std::ostream& md, const std::vector<CurvePoint>& general, const std::string& setting, Split split,
                 int rounds) {
  const std::string name = splitName(split);
  const std::string where = setting + " " + name;
  const CurvePoint* pre0 = findPoint(general, setting, name, "tpp_pretrained", 0);
  const CurvePoint* un0 = findPoint(general, setting, name, "tpp", 0);
  const CurvePoint* pre_end = findPoint(general, setting, name, "tpp_pretrained", rounds);
  const CurvePoint* un_end = findPoint(general, setting, name, "tpp", rounds);
  if (pre0 && un0) {
    claimRow(md, "pre-trained TPP starts higher (round 0 nDCG@3)", where, fmt(pre0->ndcg3) + " vs " + fmt(un0->ndcg3),
             pre0->ndcg3 > un0->ndcg3);
  }
  if (pre_end && un_end) {
    claimRow(md, "pre-trained and untrained TPP meet (|diff| <= 0.05 at round " + std::to_string(rounds) + ")", where,
             fmt(pre_end->ndcg3) + " vs " + fmt(un_end->ndcg3), std::abs(pre_end->ndcg3 - un_end->ndcg3) <= 0.05);
  }
  const char* oracle_claim = "TPP passes Oracle-SVM within 5 feedbacks";
  if (const CurvePoint* oracle = findPoint(general, setting, name, "oracle_svm", 0)) {
    const int passed_pre = roundPassing(general, setting, name, "tpp_pretrained", oracle->ndcg3, rounds);
    const int passed_un = roundPassing(general, setting, name, "tpp", oracle->ndcg3, rounds);
    claimRow(md, oracle_claim, where,
             "oracle " + fmt(oracle->ndcg3) + "; pre-trained passes at round " + std::to_string(passed_pre) +
                 ", untrained at " + std::to_string(passed_un),
             passed_pre >= 0 && passed_pre <= 5);
  } else if (static_cast<int>(split) == 0) {
    tableRow(md, {oracle_claim, setting, "Oracle-SVM missing", "not measured"});
  }
}

void generalisationClaims(std::ostream& md, const std::vector<CurvePoint>& general, const std::string& setting,
                          int rounds) {
  for (int s = 0; s < kNumSplits; ++s) splitClaims(md, general, setting, static_cast<Split>(s), rounds);
  const CurvePoint* a = findPoint(general, setting, "new_env_new_object", "tpp_pretrained", 0);
  const CurvePoint* b = findPoint(general, setting, "same_env_new_object", "tpp_pretrained", 0);
  const CurvePoint* c = findPoint(general, setting, "new_env_same_object", "tpp_pretrained", 0);
  if (a && b && c) {
    claimRow(md, "new env + new object is harder than one change (pre-trained round 0)", setting,
             fmt(a->ndcg3) + " vs " + fmt(b->ndcg3) + " / " + fmt(c->ndcg3),
             a->ndcg3 < b->ndcg3 && a->ndcg3 < c->ndcg3);
  }
}

/// Area under `feedback`'s nDCG@1 curve over rounds 0-10 (their mean), or -1 without points.
double earlyArea(const std::vector<CurvePoint>& types, const std::string& setting, const std::string& feedback) {
  double sum = 0.0;
  int k = 0;
  for (int r = 0; r <= 10; ++r) {
    if (const CurvePoint* p = findPoint(types, setting, "", feedback, r)) {
      sum += p->ndcg1;
      ++k;
    }
  }
  return k > 0 ? sum / k : -1.0;
}

/// More informative feedback learns faster.
void feedbackTypeClaim(std::ostream& md, const std::vector<CurvePoint>& types, const std::string& setting,
                       const std::string& protocol) {
  const double top = earlyArea(types, setting, feedbackSeries("click_one_to_replace_top", protocol));
  const double five = earlyArea(types, setting, feedbackSeries("click_one_from_5", protocol));
  const double approx = earlyArea(types, setting, feedbackSeries("approximate_argmax", protocol));
  if (top < 0 || five < 0 || approx < 0) return;
  const std::string where = protocol == kPaperProtocol ? setting : setting + " (" + protocol + " users)";
  claimRow(md, "more informative feedback learns faster (mean nDCG@1, rounds 0-10)", where,
           "replace-top " + fmt(top) + ", from-5 " + fmt(five) + ", approx-argmax " + fmt(approx),
           top > approx && five > approx);
}

void studyClaims(std::ostream& md, const std::string& where,
                 const std::map<std::string, std::vector<const StudyRow*>>& profiles) {
  double diff = 0.0;
  int users = 0;
  double rr = 0, zg = 0;
  int rows = 0;
  for (const auto& [name, list] : profiles) {
    std::vector<double> self, cross;
    for (const StudyRow* r : list) {
      self.push_back(r->self_score);
      cross.push_back(r->cross_score);
      rr += r->rerank;
      zg += r->correction;
      ++rows;
    }
    diff += std::abs(meanSd(self).mean - meanSd(cross).mean);
    ++users;
  }
  claimRow(md, "users' preferences differ, but only marginally (mean |self - cross|, paper 0.6)", where,
           fmt(users ? diff / users : 0.0), users && diff / users > 0.1 && diff / users < 1.5);
  claimRow(md, "a few re-rank and zero-G feedbacks per task (paper ~3 and ~2)", where,
           fmt(rows ? rr / rows : 0.0, 1) + " and " + fmt(rows ? zg / rows : 0.0, 1),
           rows && rr / rows <= 6.0 && zg / rows <= 4.0);
}

void renderClaims(std::ostream& md, const EvalResults& results, const EvalSettings& settings,
                  const std::vector<Table1Row>& table, const std::vector<CurvePoint>& general,
                  const std::vector<CurvePoint>& types, const std::vector<RegretCurve>& regret,
                  const std::map<std::string, StudyByProfile>& by_protocol) {
  md << "## The paper's claims on our benchmark\n\n"
     << "Each claim judged with the paper's users and again with the users who judge like people (`jnd`) where "
     << "that protocol ran it (generalisation and regret run with the paper's users only).\n\n";
  tableHeader(md, {"claim", "setting", "ours", "verdict"});
  for (const auto& [setting, n] : results.tasks_per_setting) {
    table1Claims(md, table, setting, setting);
    for (std::size_t p = 1; p < settings.protocols.size(); ++p) {
      const std::string protocol = protocolName(settings.protocols[p]);
      table1Claims(md, computeTable1(results, settings.rounds, nullptr, -1, protocol), setting,
                   setting + " (" + protocol + " users)");
    }
    generalisationClaims(md, general, setting, settings.rounds);
    for (UserProtocol protocol : settings.protocols) feedbackTypeClaim(md, types, setting, protocolName(protocol));
  }
  for (const RegretCurve& c : regret) {
    claimRow(md, "regret falls like O(1/sqrt(T)) (log-log slope <= -0.4)", c.setting,
             "slope " + fmt(c.slope, 2) + ", REG_1 " + fmt(c.average.front(), 3) + " -> REG_" +
                 std::to_string(c.average.size()) + " " + fmt(c.average.back(), 3),
             c.slope <= -0.4);
  }
  for (UserProtocol p : settings.protocols) {
    const std::string protocol = protocolName(p);
    if (!by_protocol.count(protocol)) continue;
    for (const auto& [setting, profiles] : by_protocol.at(protocol)) {
      studyClaims(md, protocol == kPaperProtocol ? setting : setting + " (" + protocol + " users)", profiles);
    }
  }
  md << "\n";
}

}  // namespace

std::string renderReport(const EvalResults& results, const EvalSettings& settings, const ReportContext& context) {
  const std::vector<Table1Row> table = computeTable1(results, settings.rounds);
  const std::vector<CurvePoint> general = computeGeneralisation(results);
  const std::vector<CurvePoint> types = computeFeedbackTypes(results);
  const std::vector<RegretCurve> regret = computeRegret(results, settings.rounds);
  std::map<std::string, StudyByProfile> by_protocol;
  for (const StudyRow& row : results.study) by_protocol[row.protocol][row.setting][row.profile].push_back(&row);
  std::ostringstream md;
  renderHeader(md, results, settings, context);
  renderTable1Section(md, results, settings, table);
  renderProtocolTables(md, results, settings);
  renderMmpChoice(md, results, settings);
  renderDiagnostics(md, results, settings);
  renderGeneralisation(md, results, settings, general);
  renderFeedbackTypes(md, results, settings, types);
  renderRegret(md, settings, regret);
  renderStudy(md, settings, by_protocol);
  renderClaims(md, results, settings, table, general, types, regret, by_protocol);
  return md.str();
}

Status writeEvaluation(const EvalResults& results, const EvalSettings& settings, const ReportContext& context,
                       const std::string& out_dir, const std::string& raw_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  std::filesystem::create_directories(raw_dir, ec);
  auto open = [](const std::string& path, std::ofstream* out) {
    out->open(path, std::ios::trunc);
    return out->good() ? Status::success() : Status::error(StatusCode::kStoreError, "cannot write " + path);
  };
  const std::string out = out_dir + "/";
  std::ofstream f;
  if (Status s = open(raw_dir + "/rounds.csv", &f); !s.ok()) return s;
  f << "experiment,setting,split,ranker,feedback,task,category,seed,round,ndcg1,ndcg3,regret,protocol\n";
  for (const CurveRow& r : results.curves) {
    f << r.experiment << "," << r.setting << "," << r.split << "," << r.ranker << "," << r.feedback << ","
      << csvEscape(r.task) << "," << r.category << "," << r.seed << "," << r.round << "," << r.ndcg1 << "," << r.ndcg3
      << "," << r.regret << "," << r.protocol << "\n";
  }
  f.close();

  if (Status s = open(out + "table1.csv", &f); !s.ok()) return s;
  f << "setting,ranker,category,ndcg1,ndcg3,sd1,sd3,sessions,paper_ndcg1,paper_ndcg3,protocol\n";
  for (UserProtocol protocol : settings.protocols) {
    for (const Table1Row& r : computeTable1(results, settings.rounds, nullptr, -1, protocolName(protocol))) {
      f << r.setting << "," << r.ranker << "," << r.category << "," << fmt(r.ndcg1, 4) << "," << fmt(r.ndcg3, 4) << ","
        << fmt(r.sd1, 4) << "," << fmt(r.sd3, 4) << "," << r.sessions << ",";
      if (const std::map<std::string, PaperCell>* paper = paperCells(r.setting, r.ranker)) {
        const PaperCell p = paper->at(r.category);
        f << p.at1 << "," << p.at3;
      } else {
        f << ",";
      }
      f << "," << protocolName(protocol) << "\n";
    }
  }
  f.close();

  auto writeCurves = [&](const std::string& name, const std::vector<CurvePoint>& points) {
    std::ofstream c;
    if (Status s = open(out + name, &c); !s.ok()) return s;
    c << "setting,group,series,round,ndcg1,ndcg3,regret,sessions\n";
    for (const CurvePoint& p : points) {
      c << p.setting << "," << p.group << "," << p.series << "," << p.round << "," << fmt(p.ndcg1, 4) << ","
        << fmt(p.ndcg3, 4) << "," << fmt(p.regret, 4) << "," << p.sessions << "\n";
    }
    return Status::success();
  };
  if (Status s = writeCurves("fig7.csv", computeGeneralisation(results)); !s.ok()) return s;
  if (Status s = writeCurves("fig8.csv", computeFeedbackTypes(results)); !s.ok()) return s;

  if (Status s = open(out + "regret.csv", &f); !s.ok()) return s;
  f << "setting,T,average_regret,fit_c_over_sqrt_t\n";
  for (const RegretCurve& c : computeRegret(results, settings.rounds)) {
    for (std::size_t t = 1; t <= c.average.size(); ++t) {
      f << c.setting << "," << t << "," << fmt(c.average[t - 1], 5) << "," << fmt(c.c / std::sqrt(t), 5) << "\n";
    }
  }
  f.close();

  if (Status s = open(out + "informativeness.csv", &f); !s.ok()) return s;
  f << "setting,feedback,rounds,informative_rounds,alpha,mean_slack,max_slack,min_ratio,worse_share,mean_gap,"
       "mean_gain,object_share,protocol,feedbacks,worse_feedback_share\n";
  for (const InformativenessRow& r : results.informativeness) {
    const Informativeness& s = r.summary;
    f << r.setting << "," << r.feedback << "," << s.rounds << "," << s.informative_rounds << "," << fmt(s.alpha, 4)
      << "," << fmt(s.mean_slack, 4) << "," << fmt(s.max_slack, 4) << "," << fmt(s.min_ratio, 4) << ","
      << fmt(s.worse_share, 4) << "," << fmt(s.mean_gap, 4) << "," << fmt(s.mean_gain, 4) << ","
      << (s.measured_feedbacks > 0 ? fmt(s.object_share, 4) : std::string()) << "," << r.protocol << "," << s.feedbacks
      << "," << fmt(s.worse_feedback_share, 4) << "\n";
  }
  f.close();

  if (Status s = open(out + "user_study.csv", &f); !s.ok()) return s;
  f << "setting,profile,seed,order,task,difficulty,difficulty_level,rerank,correction,satisfied,final_top,self,cross,"
       "protocol\n";
  for (const StudyRow& r : results.study) {
    f << r.setting << "," << r.profile << "," << r.seed << "," << r.order << "," << csvEscape(r.task) << ","
      << fmt(r.difficulty, 3) << "," << r.difficulty_level << "," << r.rerank << "," << r.correction << ","
      << (r.satisfied ? 1 : 0) << "," << r.final_top << "," << r.self_score << "," << fmt(r.cross_score, 3) << ","
      << r.protocol << "\n";
  }
  f.close();

  if (Status s = open(out + "report.md", &f); !s.ok()) return s;
  f << renderReport(results, settings, context);
  return f.good() ? Status::success() : Status::error(StatusCode::kStoreError, "cannot write " + out + "report.md");
}

}  // namespace sim
}  // namespace coactive
