// coactive_candidates: samples the evaluation's candidate sets once per task with the planner library and caches
// them (results/cache/<setting>/<task>.cand). `make candidates` runs it; `--missing-only` keeps up-to-date files.
// `--explain` prints, per task, the expert's labels of the set and what costs its best candidate the most: a
// diagnosis of why a task has no acceptable candidate (it reads s*, so it is never part of sampling); then how many
// tasks have a candidate labelled 4 or more. With `--seed S --cache DIR` that count is taken at another sampling
// seed without touching the evaluation's cache (it varies with the seed: results/eval/analysis.md).
// `--diagnose` goes further: it optimises the five candidates s* likes best with s* itself as the cost (the
// planner's STOMP, every accepted path densely valid) and prints the best label that reaches: when even that stays
// below 4, no motion near the candidates is acceptable and the task's layout is what is wrong. It also prints what
// every motion must pay at its fixed start and goal (sstar_diagnosis.h, endpointBound): when that alone is below the
// profile's satisfied score, the task is proved unsatisfiable for that profile. `--diagnose-seeds`,
// `--diagnose-iterations` and `--diagnose-rollouts` set how hard it searches (default 5, 40, 10): the default's
// "does not satisfy" is not a proof, a longer search finds more. A diagnosis tool only; its paths are never cached or
// used as candidates.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <string>

#include "cli_args.h"
#include "coactive_sim/candidate_cache.h"
#include "coactive_sim/expert.h"
#include "coactive_sim/planner_backend.h"
#include "coactive_sim/sstar_diagnosis.h"
#include "coactive_sim/task_suite.h"

using namespace coactive;
using namespace coactive::sim;

namespace {

/// A weighted penalty above this counts as paid in --explain's "candidates paying" (below it is rounding noise).
constexpr double kPaysAtAll = 0.005;

/// " @ waypoints a-b of N": the first and last waypoint where a penalty's per-waypoint cost is positive.
std::string stretch(const std::vector<double>& cost) {
  int first = -1, last = -1;
  for (std::size_t j = 0; j < cost.size(); ++j) {
    if (cost[j] <= 0.0) continue;
    if (first < 0) first = static_cast<int>(j);
    last = static_cast<int>(j);
  }
  if (first < 0) return "";
  char text[64];
  std::snprintf(text, sizeof text, " @ waypoints %d-%d of %zu", first, last, cost.size());
  return text;
}

/// " (<joint> at <value>, <margin> of its range from a limit, waypoint j)": the joint that comes nearest a limit.
std::string nearestLimit(const Trajectory& t, const Scene& scene, const JointLimitTable& limits) {
  const std::vector<std::string>& names = t.joint_names.empty() ? scene.joint_names : t.joint_names;
  double nearest = std::numeric_limits<double>::infinity();
  std::string text;
  for (std::size_t j = 0; j < t.size(); ++j) {
    for (std::size_t k = 0; k < names.size() && k < static_cast<std::size_t>(t.waypoints[j].positions.size()); ++k) {
      const auto it = limits.find(names[k]);
      if (it == limits.end() || !isBounded(it->second)) continue;
      const double q = t.waypoints[j].positions[static_cast<Eigen::Index>(k)];
      const double m = jointLimitMargin(q, it->second);
      if (m >= nearest) continue;
      nearest = m;
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, " (%s at %.3f, %.3f of its range from a limit, waypoint %zu)",
                    names[k].c_str(), q, m, j);
      text = buffer;
    }
  }
  return text;
}

/// (weighted penalty, Penalty index) of every penalty of `b`, the largest first.
std::vector<std::pair<double, int>> largestFirst(const PenaltyBreakdown& b) {
  std::vector<std::pair<double, int>> terms;
  for (int i = 0; i < kNumPenalties; ++i) terms.emplace_back(b.cost(i), i);
  std::sort(terms.rbegin(), terms.rend());
  return terms;
}

/// One line per task: label counts, the best candidate's s*, generator and its three largest weighted penalties,
/// each with the stretch of waypoints where it occurs (joint_limits: the joint nearest a limit); then the best s* each
/// generator reached, and how many candidates pay each penalty at all (whether it tells the candidates apart).
/// --explain's totals over the tasks: those with a candidate labelled 4 or more, and those whose candidates are all
/// label 1 (issue 12's counts; the evaluation report gives them for the expert at the committed sampling seed).
struct ExplainCount {
  int explained = 0, all_label_1 = 0;
  std::vector<std::string> without_label_4;
};

void explain(const std::string& setting, const TaskInfo& task, const std::vector<Trajectory>& trajectories,
             const UserProfile& profile, const JointLimitTable& limits, ExplainCount* count) {
  const SimulatedExpert expert(profile, limits);
  std::array<int, 5> labels{};
  PenaltyBreakdown best;
  best.score = -std::numeric_limits<double>::infinity();
  const Trajectory* best_trajectory = nullptr;
  std::map<std::string, double> best_by_generator;
  std::array<int, kNumPenalties> paying{};
  for (const Trajectory& t : trajectories) {
    PenaltyBreakdown b = expert.evaluate(task.scene, t);
    ++labels[likertLabel(b.score) - 1];
    for (int i = 0; i < kNumPenalties; ++i) paying[i] += b.cost(i) > kPaysAtAll ? 1 : 0;
    auto [entry, fresh] = best_by_generator.emplace(t.generator, b.score);
    if (!fresh) entry->second = std::max(entry->second, b.score);
    if (b.score > best.score) {
      best = b;
      best_trajectory = &t;
    }
  }
  if (best_trajectory == nullptr) return;
  ++count->explained;
  if (labels[3] + labels[4] == 0) count->without_label_4.push_back(setting + "/" + task.name);
  if (labels[0] == static_cast<int>(trajectories.size())) ++count->all_label_1;
  const std::vector<std::pair<double, int>> terms = largestFirst(best);
  std::printf("%s/%s: labels %d/%d/%d/%d/%d, best s* %.2f (%s):", setting.c_str(), task.name.c_str(), labels[0],
              labels[1], labels[2], labels[3], labels[4], best.score, best_trajectory->generator.c_str());
  const std::array<std::vector<double>, kNumPenalties> where = expert.waypointCosts(task.scene, *best_trajectory);
  for (int k = 0; k < 3 && terms[k].first > 0.0; ++k) {
    const int term = terms[k].second;
    std::printf(" %s %.2f%s", penaltyName(static_cast<Penalty>(term)), terms[k].first, stretch(where[term]).c_str());
    if (static_cast<Penalty>(term) == Penalty::kJointLimits) {
      std::printf("%s", nearestLimit(*best_trajectory, task.scene, limits).c_str());
    }
  }
  std::printf("; best s* by generator:");
  for (const auto& [generator, score] : best_by_generator) std::printf(" %s %.2f", generator.c_str(), score);
  std::printf("; candidates paying:");
  for (int i = 0; i < kNumPenalties; ++i) {
    if (paying[i] > 0) std::printf(" %s %d", penaltyName(static_cast<Penalty>(i)), paying[i]);
  }
  std::printf(" of %zu\n", trajectories.size());
}

struct DiagnosisCount {
  int diagnosed = 0, acceptable = 0, satisfied = 0, proved_unsatisfiable = 0;
};

/// How hard --diagnose searches: from the `seeds` candidates s* likes best, STOMP with these iterations and rollouts.
struct DiagnosisEffort {
  int seeds = 5;
  StompSettings stomp{40, 10};
};

/// The largest weighted penalties of `t` under `expert` (at most three, each above kPaysAtAll), e.g. "arm_posture
/// 0.05, detour 0.04"; empty when it pays none.
std::string largestPenalties(const SimulatedExpert& expert, const Scene& scene, const Trajectory& t) {
  const std::vector<std::pair<double, int>> terms = largestFirst(expert.evaluate(scene, t));
  std::string text;
  char number[32];
  for (int k = 0; k < 3 && terms[k].first > kPaysAtAll; ++k) {
    std::snprintf(number, sizeof number, " %.2f", terms[k].first);
    text += (text.empty() ? "" : ", ") + std::string(penaltyName(static_cast<Penalty>(terms[k].second))) + number;
  }
  return text;
}

/// --diagnose: the best label STOMP under the profile's s* reaches from the candidates s* likes best (one line per
/// task; "satisfied" when it reaches the profile's satisfied score, the user study's stopping point; what the best
/// path found still pays the most).
void diagnose(const std::string& setting, const TaskInfo& task, const std::vector<Trajectory>& trajectories,
              const Planner& planner, const UserProfile& profile, const JointLimitTable& limits,
              const DiagnosisEffort& effort, DiagnosisCount* count) {
  const SimulatedExpert expert(profile, limits);
  const SstarDiagnosis d = optimiseForExpert(task.scene, trajectories, planner, expert,
                                             static_cast<std::uint32_t>(fnv1a(task.name)), effort.seeds, effort.stomp);
  const bool satisfied = d.optimised >= profile.satisfied_score;
  const std::string verdict = profile.name == kExpertProfile
                                  ? std::string()
                                  : (satisfied ? " (satisfies " : " (does not satisfy ") + profile.name + ")";
  // What the layout forces on every motion (a proof, unlike the local search above).
  const EndpointBound bound =
      trajectories.empty() ? EndpointBound{} : endpointBound(task.scene, trajectories.front(), expert);
  const bool proved = -bound.total < profile.satisfied_score;
  std::string forced;
  char number[32];
  for (int i = 0; i < kNumPenalties; ++i) {
    if (bound.cost[i] <= 1e-9) continue;
    std::snprintf(number, sizeof number, " %.2f", bound.cost[i]);
    forced += (forced.empty() ? "" : ", ") + std::string(penaltyName(static_cast<Penalty>(i))) + number;
  }
  if (!forced.empty()) {
    std::snprintf(number, sizeof number, "%.2f", bound.total);
    forced = "; every motion pays at least " + std::string(number) + " at its ends (" + forced + ")" +
             (proved ? ": proved unsatisfiable for " + profile.name : "");
  }
  const std::string left = d.best.waypoints.empty() ? "" : largestPenalties(expert, task.scene, d.best);
  std::printf("%s/%s: best label %d (s* %.2f); s*-optimised %d (s* %.2f)%s%s%s%s\n", setting.c_str(), task.name.c_str(),
              likertLabel(d.best_candidate), d.best_candidate, likertLabel(d.optimised), d.optimised,
              likertLabel(d.optimised) >= 4 ? "" : ": no acceptable motion near the candidates", verdict.c_str(),
              left.empty() ? "" : ("; it pays " + left).c_str(), forced.c_str());
  ++count->diagnosed;
  if (likertLabel(d.optimised) >= 4) ++count->acceptable;
  if (satisfied) ++count->satisfied;
  if (proved) ++count->proved_unsatisfiable;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const CliArgs args(argc, argv, {"--missing-only", "--explain", "--diagnose", "--help"},
                       {"--repo", "--cache", "--settings", "--count", "--seed", "--budget", "--task", "--profile",
                        "--diagnose-seeds", "--diagnose-iterations", "--diagnose-rollouts"});
    if (args.has("--help")) {
      std::cout
          << "usage: coactive_candidates [--repo DIR] [--cache DIR] [--settings grocery,household] [--count N]\n"
             "                           [--seed S] [--budget SECONDS] [--task NAME] [--missing-only] [--explain]\n"
             "                           [--diagnose] [--profile NAME] [--diagnose-seeds N]\n"
             "                           [--diagnose-iterations N] [--diagnose-rollouts N]\n"
             "  --profile NAME: whose s* --explain and --diagnose use (default: the expert, careful)\n"
             "  --diagnose-seeds/-iterations/-rollouts: how hard --diagnose searches (default 5, 40, 10; e.g.\n"
             "    20, 150, 16 for a thorough search, about 15 s per task)\n";
      return 0;
    }
    const std::string repo = args.get("--repo", std::filesystem::current_path().string());
    const std::string cache = args.get("--cache", repo + "/results/cache");
    Result<std::map<std::string, RobotSpec>> specs =
        loadRobotSpecs(repo + "/src/coactive_sim/config/robots.yaml", repo);
    if (!specs.ok()) throw std::runtime_error(specs.status().toString());

    Result<UserProfile> profile = userProfileByName(args.get("--profile", kExpertProfile));
    if (!profile.ok()) throw std::runtime_error(profile.status().toString());
    DiagnosisEffort effort;
    effort.seeds = args.getInt("--diagnose-seeds", effort.seeds);
    effort.stomp.iterations = args.getInt("--diagnose-iterations", effort.stomp.iterations);
    effort.stomp.rollouts = args.getInt("--diagnose-rollouts", effort.stomp.rollouts);
    if (effort.seeds < 1 || effort.stomp.iterations < 1 || effort.stomp.rollouts < 1) {
      throw std::invalid_argument("--diagnose-seeds, --diagnose-iterations and --diagnose-rollouts must be >= 1");
    }
    int failures = 0;
    DiagnosisCount count;
    ExplainCount explained;
    for (const std::string& setting : CliArgs::list(args.get("--settings", "grocery,household"))) {
      Result<std::vector<TaskInfo>> tasks = loadTaskSuite(repo + "/tasks/" + setting);
      if (!tasks.ok()) throw std::runtime_error(tasks.status().toString());
      std::map<std::string, RobotSpec> used;
      for (const TaskInfo& t : tasks.value()) {
        if (!specs->count(t.scene.robot)) throw std::runtime_error(t.path + ": robot '" + t.scene.robot + "' unknown");
        used[t.scene.robot] = specs->at(t.scene.robot);
      }
      Result<std::shared_ptr<const PlannerPool>> pool = PlannerPool::load(used);
      if (!pool.ok()) throw std::runtime_error(pool.status().toString());
      CandidateSpec spec = defaultCandidateSpec(setting);
      spec.count = args.getInt("--count", spec.count);
      spec.seed = static_cast<std::uint32_t>(args.getInt("--seed", static_cast<int>(spec.seed)));
      spec.time_budget = args.getInt("--budget", static_cast<int>(spec.time_budget));
      // --explain and --diagnose of one task's candidate set.
      const auto inspect = [&](const TaskInfo& task, const std::vector<Trajectory>& trajectories) {
        const JointLimitTable& limits = pool.value()->limits(task.scene.robot);
        if (args.has("--explain")) explain(setting, task, trajectories, profile.value(), limits, &explained);
        if (args.has("--diagnose")) {
          diagnose(setting, task, trajectories, *pool.value()->planner(task.scene.robot), profile.value(), limits,
                   effort, &count);
        }
        std::fflush(stdout);
      };
      for (const TaskInfo& task : tasks.value()) {
        if (args.has("--task") && args.get("--task", "") != task.name) continue;
        const std::string path = cachePath(cache, task);
        const std::uint64_t urdf_hash = pool.value()->urdfHash(task.scene.robot);
        const std::string key = cacheKey(task, spec, urdf_hash);
        if (args.has("--missing-only")) {
          Result<CachedCandidates> cached = readCandidates(path);
          if (cached.ok() && cached->key == key) {
            inspect(task, cached->trajectories);
            continue;
          }
        }
        const auto start = std::chrono::steady_clock::now();
        SampleRequest request;
        request.count = spec.count;
        request.seed = spec.seed;
        request.time_budget = spec.time_budget;
        request.num_waypoints = spec.num_waypoints;
        const SampleResult result = pool.value()->planner(task.scene.robot)->sample(task.scene, request);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (result.trajectories.empty()) {
          std::fprintf(stderr, "%s/%s: no trajectories: %s\n", setting.c_str(), task.name.c_str(),
                       result.status.toString().c_str());
          ++failures;
          continue;
        }
        if (!result.status.ok()) {
          std::fprintf(stderr, "%s/%s: only %zu of %d trajectories: %s\n", setting.c_str(), task.name.c_str(),
                       result.trajectories.size(), spec.count, result.status.toString().c_str());
        }
        std::vector<Trajectory> trajectories = result.trajectories;
        roundTimesToNanoseconds(&trajectories);
        const Status written = writeCandidates(path, key, trajectories);
        if (!written.ok()) throw std::runtime_error(written.toString());
        std::printf("%s/%s: %zu trajectories in %.2f s\n", setting.c_str(), task.name.c_str(),
                    result.trajectories.size(), seconds);
        inspect(task, trajectories);
      }
    }
    if (args.has("--explain")) {
      std::printf("candidates: %d of %d tasks have one labelled 4 or more by %s; %d are all label 1",
                  explained.explained - static_cast<int>(explained.without_label_4.size()), explained.explained,
                  profile->name.c_str(), explained.all_label_1);
      for (std::size_t i = 0; i < explained.without_label_4.size(); ++i) {
        std::printf("%s%s", i == 0 ? "; without: " : ", ", explained.without_label_4[i].c_str());
      }
      std::printf("\n");
    }
    if (args.has("--diagnose")) {
      std::printf("s*-optimised: %d of %d tasks reach label 4 or more\n", count.acceptable, count.diagnosed);
      std::printf("s*-optimised: %d of %d tasks reach the satisfied score of %s (s* >= %.2f)\n", count.satisfied,
                  count.diagnosed, profile->name.c_str(), profile->satisfied_score);
      std::printf("endpoint bound: %d of %d tasks proved unsatisfiable for %s (the start and goal alone cost more)\n",
                  count.proved_unsatisfiable, count.diagnosed, profile->name.c_str());
    }
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coactive_candidates: %s\n", e.what());
    return 2;
  }
}
