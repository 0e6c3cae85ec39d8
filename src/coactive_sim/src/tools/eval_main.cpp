// coactive_eval: the offline evaluation (`make eval`): cached candidate sets, simulated users, every ranker, the
// paper's experiments; writes CSV and the markdown report under results/eval/ with a progress bar on stderr.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli_args.h"
#include "coactive_learner/tpp_variants.h"
#include "coactive_sim/linear_ceiling.h"
#include "coactive_sim/planner_backend.h"
#include "coactive_sim/report.h"

using namespace coactive;
using namespace coactive::sim;

namespace {

void progressBar(int done, int total, std::chrono::steady_clock::time_point start) {
  constexpr int kWidth = 40;
  const int filled = total > 0 ? kWidth * done / total : kWidth;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "\r[%s%s] %d/%d jobs %.1f s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done, total, seconds);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

/// tpp_scaled uses the scales learner_node serves; --write-feature-scales recomputes them from the loaded suites
/// (features only) first. Without a readable file tpp_scaled is left out, with a message.
void setUpFeatureScales(const CliArgs& args, const std::string& repo,
                        const std::map<std::string, std::vector<EvalTask>>& suites, const std::string& candidates,
                        RankerRegistry* rankers) {
  const std::string scales_file =
      args.get("--feature-scales", repo + "/src/coactive_learner/config/feature_scales.yaml");
  if (args.has("--write-feature-scales")) {
    std::vector<const FeatureMatrix*> pool;
    for (const auto& [setting, tasks] : suites) {
      for (const EvalTask& t : tasks) pool.push_back(&t.candidates.features());
    }
    const Status written = writeFeatureScales(
        scales_file, featureScales(pool),
        "Written by coactive_eval --write-feature-scales from the cached candidate sets of: " + candidates + ".");
    if (!written.ok()) throw std::runtime_error(written.toString());
    std::fprintf(stderr, "wrote %s\n", scales_file.c_str());
  }
  if (Result<Eigen::VectorXd> scales = loadFeatureScales(scales_file); scales.ok()) {
    if (Status s = rankers->setFeatureScales(scales.value()); !s.ok()) throw std::runtime_error(s.toString());
  } else {
    std::fprintf(stderr, "tpp_scaled not run: %s\n", scales.status().toString().c_str());
  }
}

/// A flag that takes one of two words: true for `on`, false for `off`, `current` when absent (std::runtime_error
/// naming the flag for any other word).
bool twoWayFlag(const CliArgs& args, const std::string& flag, const std::string& on, const std::string& off,
                bool current) {
  const std::string value = args.get(flag, current ? on : off);
  if (value != on && value != off) {
    throw std::runtime_error(flag + " must be " + on + " or " + off + ", not '" + value + "'");
  }
  return value == on;
}

/// The zero-G / interactive correction protocol from --correction-style, --correction-contact,
/// --correction-hazard, --correction-targets, --correction-fallback and --correction-approach (std::runtime_error
/// naming the flag for an unknown value).
void readCorrectionProtocol(const CliArgs& args, CorrectionSettings* correction) {
  const std::string style = args.get("--correction-style", correctionStyleName(CorrectionStyle::kSegment));
  if (style == correctionStyleName(CorrectionStyle::kSegment)) {
    correction->style = CorrectionStyle::kSegment;
  } else if (style == correctionStyleName(CorrectionStyle::kWorstWaypoint)) {
    correction->style = CorrectionStyle::kWorstWaypoint;
  } else {
    throw std::runtime_error("--correction-style must be segment or worst_waypoint, not '" + style + "'");
  }
  // Whether a correction that cannot reach a target stops at contact (default since issue 11's second round, as
  // the demo and the marker server ask) or is refused whole (the protocol before it).
  correction->stop_at_contact = twoWayFlag(args, "--correction-contact", "stop", "refuse", correction->stop_at_contact);
  // How the person pushes a stretch off a hazard: the whole stretch one way (default since 2026-12-21), or each
  // waypoint by its own shortest move (the protocol before it).
  correction->hazard_aside = twoWayFlag(args, "--correction-hazard", "aside", "edge", correction->hazard_aside);
  // How many waypoints of the stretch the person moves: at most N evenly spread (CorrectionSettings' default unless
  // given), or 0: every one.
  correction->max_segment_targets = args.getInt("--correction-targets", correction->max_segment_targets);
  if (correction->max_segment_targets < 0) throw std::runtime_error("--correction-targets must be >= 0");
  // When no variant of the costliest penalty's fix looks better: the next penalty, then the worst-waypoint moves
  // (default since 2026-12-21's fifth session), or no feedback (the protocol before it).
  correction->next_penalty = twoWayFlag(args, "--correction-fallback", "next", "none", correction->next_penalty);
  // Whether the person lines an insertion up above its slot (default since 2026-12-21's eighth session), or leaves
  // a sideways approach alone (the protocol before it).
  correction->insert_approach =
      twoWayFlag(args, "--correction-approach", "vertical", "none", correction->insert_approach);
}

/// --linear-ceiling: per setting and user, what one linear score on the paper's features fitted to the user's own
/// labels gives at the start of every task, and planning for it (coactive_sim/linear_ceiling.h); one line per task,
/// then the totals.
void printLinearCeilings(const std::map<std::string, std::vector<EvalTask>>& suites, const PlannerPool& pool,
                         const CorrectionBackend& backend) {
  const std::unique_ptr<FeatureExtractor> extractor = backend.make_extractor();
  const CeilingProposer proposer = [&](const EvalTask& task, const std::vector<Trajectory>& seeds,
                                       const TrajectoryScore& score) {
    std::vector<Trajectory> out;
    const Planner* planner = pool.planner(task.info.scene.robot);
    if (planner == nullptr) return out;
    const ProposeResult proposed =
        planner->propose(task.info.scene, seeds, score, static_cast<std::uint32_t>(fnv1a(task.info.name)));
    for (const Proposal& p : proposed.proposals) out.push_back(p.trajectory);
    return out;
  };
  for (const auto& [setting, tasks] : suites) {
    for (int p = 0; p < static_cast<int>(userProfiles().size()); ++p) {
      const Result<LinearCeilingResult> r = linearCeiling(tasks, p, CeilingSettings{}, &proposer, extractor.get());
      if (!r.ok()) throw std::runtime_error(r.status().toString());
      const std::string& user = userProfiles()[p].name;
      for (const CeilingTask& t : r->tasks) {
        std::printf("%s %s: best %.2f, top under the fitted w %.2f, with planning for it %.2f\n", user.c_str(),
                    t.task.c_str(), t.best, t.top, t.proposed);
      }
      std::printf(
          "linear ceiling, %s, %s (satisfied at s* >= %.2f; C %g): a candidate satisfies on %d of %zu tasks; "
          "the top under the fitted w on %d; the top or planning for it on %d\n",
          setting.c_str(), user.c_str(), r->satisfied_score, r->c, r->satisfiable(), r->tasks.size(), r->topSatisfies(),
          r->proposedSatisfies());
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const CliArgs args(argc, argv, {"--no-corrections", "--write-feature-scales", "--linear-ceiling", "--help"},
                       {"--repo", "--cache", "--out", "--raw", "--settings", "--seeds", "--threads", "--only",
                        "--rounds", "--correction-seeds", "--correction-style", "--correction-contact",
                        "--correction-hazard", "--correction-targets", "--correction-fallback", "--correction-approach",
                        "--correction-ranker", "--feature-scales", "--protocols"});
    if (args.has("--help")) {
      std::cout
          << "usage: coactive_eval [--repo DIR] [--cache DIR] [--out DIR] [--raw DIR] [--settings LIST]\n"
             "                     [--seeds N] [--threads N] [--rounds N] [--correction-seeds N] [--no-corrections]\n"
             "                     [--correction-style segment|worst_waypoint] [--correction-contact stop|refuse]\n"
             "                     [--correction-hazard aside|edge] [--correction-targets N]\n"
             "                     [--correction-fallback next|none] [--correction-approach vertical|none]\n"
             "                     [--correction-ranker tpp|tpp_scaled|...]\n"
             "                     [--protocols paper,jnd] [--feature-scales FILE] [--write-feature-scales]\n"
             "                     [--only table1,generalisation,feedback_types,user_study] [--linear-ceiling]\n"
             "  --linear-ceiling: per user, what one linear score fitted to their own labels gives at the start of\n"
             "    every task, and planning for it; prints and exits without the evaluation (linear_ceiling.h)\n";
      return 0;
    }
    const std::string repo = args.get("--repo", std::filesystem::current_path().string());
    const std::string cache = args.get("--cache", repo + "/results/cache");
    const std::string out = args.get("--out", repo + "/results/eval");
    const std::string raw = args.get("--raw", cache + "/eval");

    EvalSettings settings;
    settings.threads = args.getInt("--threads", 2);
    settings.rounds = args.getInt("--rounds", settings.rounds);
    // Fig. 8's zero-G / interactive curve uses the first N seeds (1 by default: each round calls the planner).
    settings.correction_seeds = args.getInt("--correction-seeds", settings.correction_seeds);
    // ... teaching TPP (the protocol's) or a variant of it (a comparison; its series is "zero_g@<ranker>").
    settings.correction_ranker = args.get("--correction-ranker", settings.correction_ranker);
    const int seeds = args.getInt("--seeds", static_cast<int>(settings.seeds.size()));
    settings.seeds.clear();
    for (int s = 1; s <= seeds; ++s) settings.seeds.push_back(static_cast<std::uint32_t>(s));
    if (args.has("--only")) {
      const std::vector<std::string> only = CliArgs::list(args.get("--only", ""));
      auto on = [&](const char* name) { return std::find(only.begin(), only.end(), name) != only.end(); };
      settings.table1 = on("table1");
      settings.generalisation = on("generalisation");
      settings.feedback_types = on("feedback_types");
      settings.user_study = on("user_study");
    }
    // How the simulated users correct (coactive_sim/correction.h): segment (default since issue 11), or the first
    // protocol's worst_waypoint, kept reproducible.
    if (args.has("--protocols")) {
      settings.protocols.clear();
      for (const std::string& name : CliArgs::list(args.get("--protocols", ""))) {
        const std::optional<UserProtocol> protocol = protocolFromName(name);
        if (!protocol) throw std::runtime_error("--protocols: unknown protocol '" + name + "' (paper, jnd)");
        settings.protocols.push_back(*protocol);
      }
    }
    readCorrectionProtocol(args, &settings.correction);
    if (Status s = settings.validate(); !s.ok()) throw std::runtime_error(s.toString());

    Result<std::map<std::string, RobotSpec>> specs =
        loadRobotSpecs(repo + "/src/coactive_sim/config/robots.yaml", repo);
    if (!specs.ok()) throw std::runtime_error(specs.status().toString());
    const std::vector<std::string> setting_names = CliArgs::list(args.get("--settings", "grocery,household"));
    std::map<std::string, RobotSpec> used;
    for (const std::string& setting : setting_names) {
      Result<std::vector<TaskInfo>> infos = loadTaskSuite(repo + "/tasks/" + setting);
      if (!infos.ok()) throw std::runtime_error(infos.status().toString());
      for (const TaskInfo& t : infos.value()) {
        if (!specs->count(t.scene.robot)) throw std::runtime_error(t.path + ": robot '" + t.scene.robot + "' unknown");
        used[t.scene.robot] = specs->at(t.scene.robot);
      }
    }
    Result<std::shared_ptr<const PlannerPool>> pool = PlannerPool::load(used);
    if (!pool.ok()) throw std::runtime_error(pool.status().toString());

    std::map<std::string, std::vector<EvalTask>> suites;
    std::ostringstream candidates;
    for (const std::string& setting : setting_names) {
      Result<std::vector<EvalTask>> tasks = loadEvalSuite(repo + "/tasks/" + setting, cache, *pool.value(), settings);
      if (!tasks.ok()) throw std::runtime_error(tasks.status().toString());
      std::size_t total = 0;
      for (const EvalTask& t : tasks.value()) total += t.candidates.size();
      candidates << (candidates.tellp() > 0 ? "; " : "") << setting << " " << total << " in " << tasks->size()
                 << " tasks";
      suites[setting] = std::move(tasks).value();
    }
    std::fprintf(stderr, "loaded %s(%.1f s)\n", candidates.str().c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

    const CorrectionBackend backend = plannerBackend(*pool.value());
    RankerRegistry rankers = RankerRegistry::standard();
    setUpFeatureScales(args, repo, suites, candidates.str(), &rankers);
    if (!rankers.has(settings.correction_ranker)) {
      throw std::runtime_error("--correction-ranker: no ranker named '" + settings.correction_ranker + "'");
    }
    if (args.has("--linear-ceiling")) {
      printLinearCeilings(suites, *pool.value(), backend);
      return 0;
    }
    const auto run_start = std::chrono::steady_clock::now();
    EvalResults results = runEvaluation(suites, rankers, settings, args.has("--no-corrections") ? nullptr : &backend,
                                        [&](int done, int total) { progressBar(done, total, run_start); });

    ReportContext context;
    std::ostringstream command;
    for (int i = 0; i < argc; ++i) command << (i ? " " : "") << std::filesystem::path(argv[i]).filename().string();
    context.command = command.str();
    context.candidates = candidates.str();
    context.threads = settings.threads;
    context.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Status written = writeEvaluation(results, settings, context, out, raw);
    if (!written.ok()) throw std::runtime_error(written.toString());
    std::printf("evaluation: %.1f s (experiments %.1f s); report %s/report.md\n", context.wall_seconds, results.seconds,
                out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coactive_eval: %s\n", e.what());
    return 2;
  }
}
