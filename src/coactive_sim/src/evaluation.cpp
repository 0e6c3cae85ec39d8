#include "coactive_sim/evaluation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numeric>

#include "coactive_core/parallel.h"
#include "coactive_learner/feature_layout.h"
#include "coactive_learner/metrics.h"

namespace coactive {
namespace sim {
namespace {

/// |delta phi_obj|^2 / |delta phi|^2 of one feedback's feature difference; NaN for a zero difference.
double objectShare(const Eigen::VectorXd& delta) {
  const FeatureRange object = featureRange(FeatureGroup::kObject);
  const double total = delta.squaredNorm();
  if (!(total > 0.0) || delta.size() < object.offset + object.size) return std::nan("");
  return delta.segment(object.offset, object.size).squaredNorm() / total;
}

constexpr const char* kTable1Rankers[] = {
    "random",           "sstar_oracle",      "geometric", "geometric_generation", "manual",        "tpp", "tpp_scaled",
    "tpp_standardised", "tpp_object_object", "tpp_robot", "tpp_object",           "tpp_object_env"};
constexpr RerankStrategy kStrategies[] = {RerankStrategy::kClickOneToReplaceTop, RerankStrategy::kClickOneFromFive,
                                          RerankStrategy::kApproximateArgmax};
constexpr const char* kZeroG = "zero_g";

std::mt19937 seeded(const std::string& key) {
  const std::uint64_t h = fnv1a(key);
  std::seed_seq seq{static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32)};
  return std::mt19937(seq);
}

int profileIndex(const std::string& name) {
  const auto& profiles = userProfiles();
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    if (profiles[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const char* categoryLabel(TaskCategory c) { return categoryName(c); }

void appendCurve(std::vector<CurveRow>* out, const CurveRow& base, const SessionResult& session) {
  for (const RoundRecord& r : session.rounds) {
    CurveRow row = base;
    row.round = r.round;
    row.ndcg1 = r.ndcg1;
    row.ndcg3 = r.ndcg3;
    row.regret = r.regret;
    out->push_back(row);
  }
}

}  // namespace

bool TaskSummary::discriminative() const {
  int values = 0;
  for (int count : histogram) values += count > 0 ? 1 : 0;
  return values >= 2;
}

Status EvalSettings::validate() const {
  auto error = [](const std::string& field, const std::string& why) {
    return Status::error(StatusCode::kInvalidArgument, "evaluation settings: " + field + " " + why);
  };
  if (!(label_noise >= 0.0 && label_noise <= 1.0)) return error("label_noise", "must be in [0, 1]");
  if (rounds < 1 || feedback_type_rounds < 1 || study_max_rounds < 1) return error("rounds", "must be >= 1");
  if (pretrain_rounds < 0) return error("pretrain_rounds", "must be >= 0");
  if (seeds.empty()) return error("seeds", "must not be empty");
  if (threads < 1) return error("threads", "must be >= 1");
  if (study_seeds < 1 || correction_seeds < 0) return error("study_seeds / correction_seeds", "out of range");
  if (correction_ranker.empty()) return error("correction_ranker", "must name a ranker");
  if (mmp_grid_seeds < 1 || mmp_pretrained_seeds < 0)
    return error("mmp_grid_seeds / mmp_pretrained_seeds", "out of range");
  for (double c : mmp_c) {
    if (!std::isfinite(c) || c <= 0.0) return error("mmp_c", "values must be finite and > 0");
  }
  if (protocols.empty() || protocols.front() != UserProtocol::kPaper) {
    return error("protocols", "must start with the paper protocol (generalisation, regret and zero-G use it)");
  }
  if (Status s = feedback.validate(); !s.ok()) return s;
  return correction.validate();
}

Result<EvalTask> makeEvalTask(TaskInfo info, std::vector<Trajectory> trajectories, const JointLimitTable& limits,
                              const EvalSettings& settings, FeatureExtractor& extractor) {
  if (trajectories.empty()) {
    return Status::error(StatusCode::kInvalidArgument, info.setting + "/" + info.name + ": no candidate trajectories");
  }
  Result<CandidateSet> built = CandidateSet::build(info.scene, std::move(trajectories), extractor, settings.tie_seed);
  if (!built.ok()) {
    return Status::error(built.status().code, info.setting + "/" + info.name + ": " + built.status().message);
  }
  EvalTask task{std::move(info), built.value(), {}, {}, {}, limits};
  const auto& profiles = userProfiles();
  task.expert = profileIndex(kExpertProfile);
  const std::vector<Trajectory>& candidates = task.candidates.trajectories();
  for (const UserProfile& p : profiles) {
    const SimulatedExpert expert(p, limits);
    std::vector<double> s(candidates.size());
    std::vector<int> labels(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      s[i] = expert.score(task.info.scene, candidates[i]);
      labels[i] = likertLabel(s[i]);
    }
    task.scores.push_back(std::move(s));
    task.profile_labels.push_back(std::move(labels));
  }
  std::mt19937 noise =
      seeded("labels/" + std::to_string(settings.label_seed) + "/" + task.info.setting + "/" + task.info.name);
  int low = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const int truth = task.profile_labels[task.expert][i];
    task.labels.push_back(noisyLabel(truth, settings.label_noise, noise));
    if (truth < 4) ++low;
  }
  task.best = *std::max_element(task.scores[task.expert].begin(), task.scores[task.expert].end());
  task.difficulty = static_cast<double>(low) / static_cast<double>(candidates.size());
  return task;
}

SessionResult runSession(Ranker& ranker, const EvalTask& task, const SessionSpec& spec, const EvalSettings& settings,
                         std::mt19937& rng, const WaypointCorrector* corrector, FeatureExtractor* extractor) {
  SessionResult out;
  const CandidateSet& cs = task.candidates;
  const std::vector<double>& judge = task.scores.at(spec.profile);
  const std::vector<double>& expert_scores = task.scores.at(task.expert);
  const double judge_best = *std::max_element(judge.begin(), judge.end());
  const UserProfile& profile = userProfiles().at(spec.profile);

  // Step 2 of the paper's interaction model: a user who is satisfied with the top lets the robot execute it and
  // gives no feedback (in the user study that ends the task).
  FeedbackSettings fs = protocolSettings(spec.protocol, settings.feedback);
  fs.stop_when_satisfied = true;
  fs.satisfied_score = profile.satisfied_score;
  const RerankSimulator rerank(spec.strategy, fs);
  const bool can_correct = corrector != nullptr && extractor != nullptr;
  CorrectionSettings cs_settings = settings.correction;
  cs_settings.stop_when_satisfied = spec.correction;  // in the study the re-rank step has checked already
  cs_settings.satisfied_score = profile.satisfied_score;
  const SimulatedExpert judge_expert(profile, task.limits);
  const CorrectionSimulator correction(judge_expert, cs_settings);

  for (int r = 0; r <= spec.rounds; ++r) {
    const Ranking ranking = rank(ranker, cs);
    const int top = static_cast<int>(ranking.order.front());
    RoundRecord record;
    record.round = r;
    record.ndcg1 = ndcgAtK(ranking.order, task.labels, 1);
    record.ndcg3 = ndcgAtK(ranking.order, task.labels, 3);
    record.regret = task.best - expert_scores[top];
    record.top = top;
    out.rounds.push_back(record);
    out.final_top = top;
    if (r == spec.rounds) break;

    bool improved = false;
    bool gave_feedback_round = false;
    if (!spec.correction) {
      const std::vector<int> order(ranking.order.begin(), ranking.order.end());
      const FeedbackResponse response = rerank.respond(judge, order, rng);
      if (response.outcome == FeedbackResponse::Outcome::kSatisfied) {
        out.satisfied = true;
        if (spec.study) break;
        out.meter.add(judge[top], judge[top], judge_best, false);
        continue;
      }
      out.satisfied = false;
      if (response.outcome == FeedbackResponse::Outcome::kBetter) {
        const Status s = ranker.update(cs, Preference::between(cs, top, response.better));
        if (s.ok()) {
          ++out.rerank_feedbacks;
          out.meter.add(judge[top], judge[response.better], judge_best, true);
          out.meter.addObjectShare(objectShare(cs.featureVector(response.better) - cs.featureVector(top)));
          improved = true;
          gave_feedback_round = true;
        }
      }
    }
    if (!improved && (spec.correction || spec.study) && can_correct) {
      const CorrectionResponse response = correction.respond(task.info.scene, cs.trajectories()[top], *corrector, rng);
      if (response.outcome == FeedbackResponse::Outcome::kSatisfied) {
        out.satisfied = true;
        out.meter.add(judge[top], judge[top], judge_best, false);
        continue;
      }
      if (response.outcome == FeedbackResponse::Outcome::kBetter) {
        Result<Eigen::VectorXd> phi = extractor->compute(task.info.scene, response.corrected);
        if (phi.ok()) {
          Preference preference;
          preference.shown = cs.featureVector(top);
          preference.better = phi.value();
          preference.shown_index = top;
          if (ranker.update(cs, preference).ok()) {
            ++out.correction_feedbacks;
            out.meter.add(judge[top], judge_expert.score(task.info.scene, response.corrected), judge_best, true);
            out.meter.addObjectShare(objectShare(preference.better - preference.shown));
            improved = true;
            gave_feedback_round = true;
          }
        }
      }
    }
    if (!gave_feedback_round && !spec.study) out.meter.add(judge[top], judge[top], judge_best, false);
    if (spec.study && !improved) break;
  }
  return out;
}

SessionResult protocolSession(Ranker& ranker, const EvalTask& task, const EvalSettings& settings, std::uint32_t seed,
                              const std::string& ranker_name, UserProtocol protocol) {
  const std::string suffix = protocol == UserProtocol::kPaper ? "" : std::string("/") + protocolName(protocol);
  std::mt19937 rng = seeded("table1/" + task.info.setting + "/" + task.info.name + "/" + std::to_string(seed) + "/" +
                            ranker_name + suffix);
  SessionSpec spec;
  spec.rounds = settings.rounds;
  spec.strategy = settings.strategy;
  spec.protocol = protocol;
  spec.profile = task.expert;
  return runSession(ranker, task, spec, settings, rng);
}

void pretrain(Ranker& ranker, const std::vector<const EvalTask*>& training, const EvalSettings& settings,
              std::mt19937& rng) {
  std::vector<const EvalTask*> order = training;
  for (std::size_t i = order.size(); i > 1; --i) {
    std::uniform_int_distribution<std::size_t> pick(0, i - 1);
    std::swap(order[i - 1], order[pick(rng)]);
  }
  for (const EvalTask* task : order) {
    SessionSpec spec;
    spec.rounds = settings.pretrain_rounds;
    spec.strategy = settings.strategy;
    spec.profile = task->expert;
    runSession(ranker, *task, spec, settings, rng);
  }
}

MmpChoice chooseMmpC(const std::vector<const CurveRow*>& rows, const std::string& setting,
                     const EvalSettings& settings) {
  std::map<std::string, std::pair<double, int>> sums;  // grid ranker -> sum of 0.5 (nDCG@1 + nDCG@3), rankings
  for (const CurveRow* r : rows) {
    if (r->experiment != "table1" || r->setting != setting || r->round >= settings.rounds) continue;
    if (r->protocol != protocolName(UserProtocol::kPaper) || r->ranker.rfind("mmp_online@", 0) != 0) continue;
    sums[r->ranker].first += 0.5 * (r->ndcg1 + r->ndcg3);
    ++sums[r->ranker].second;
  }
  MmpChoice choice;
  double best = -1.0;
  for (double c : settings.mmp_c) {
    const std::string name = RankerRegistry::mmpName(c);
    const auto it = sums.find(name);
    if (it == sums.end()) continue;
    const double q = it->second.first / it->second.second;
    choice.quality.emplace_back(name, q);
    if (q > best) {
      best = q;
      choice.chosen = name;
    }
  }
  return choice;
}

namespace {

// Each job fills its own slot; slots are concatenated in job order, so the output does not depend on timing.
struct Slot {
  std::vector<CurveRow> curves;
  std::vector<std::pair<std::string, InformativenessMeter>> meters;  // key "setting|feedback"
  std::vector<StudyRow> study;
};

class JobList {
 public:
  /// `cost`: rough relative run time, so that the long jobs start first. `phase` 1 runs before MMP-online's C is
  /// chosen in hindsight, phase 2 after, with that C.
  void add(int cost, std::function<void(Slot&)> job, int phase = 2) {
    cost_.push_back(cost);
    phase_.push_back(phase);
    jobs_.push_back(std::move(job));
  }
  std::size_t size() const { return jobs_.size(); }

  void run(int phase, int threads, const ProgressFn& progress, std::vector<Slot>* slots) {
    std::vector<int> schedule;
    for (int j = 0; j < static_cast<int>(jobs_.size()); ++j) {
      if (phase_[j] == phase) schedule.push_back(j);
    }
    std::stable_sort(schedule.begin(), schedule.end(), [&](int a, int b) { return cost_[a] > cost_[b]; });
    parallelFor(schedule.size(), threads, [&](std::size_t k, int) {
      const int j = schedule[k];
      jobs_[j]((*slots)[j]);
      const int finished = ++done_;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex_);
        progress(finished, static_cast<int>(jobs_.size()));
      }
    });
  }

 private:
  std::vector<std::function<void(Slot&)>> jobs_;
  std::vector<int> cost_;
  std::vector<int> phase_;
  std::atomic<int> done_{0};
  std::mutex progress_mutex_;
};

/// What the job builders of one setting share; everything it points to outlives the jobs.
struct SuiteJobs {
  std::string setting;
  const std::vector<EvalTask>* suite;
  const RankerRegistry* rankers;
  const EvalSettings* settings;
  const CorrectionBackend* backend;               // nullptr when corrections do not run
  const std::map<std::string, std::string>* mmp;  // setting -> MMP-online with the hindsight C, set before phase 2
  JobList* jobs;
};

CurveRow sessionRow(const char* experiment, const std::string& setting, const std::string& split,
                    const std::string& ranker, const std::string& feedback, const EvalTask& task, std::uint32_t seed,
                    UserProtocol protocol = UserProtocol::kPaper) {
  return {experiment,
          setting,
          split,
          ranker,
          feedback,
          protocolName(protocol),
          task.info.name,
          categoryLabel(task.info.scene.category),
          seed};
}

/// The reference rows' rankers (FixedScoreRanker): "random" (uniform scores seeded per task) and "sstar_oracle"
/// (the expert's s*); nullptr for any other name.
std::unique_ptr<Ranker> referenceRanker(const std::string& name, const EvalTask& task) {
  if (name == "sstar_oracle") {
    const std::vector<double>& s = task.scores[task.expert];
    return std::make_unique<FixedScoreRanker>(name, Eigen::Map<const Eigen::VectorXd>(s.data(), s.size()));
  }
  if (name == "random") {
    std::mt19937 rng = seeded("random/" + task.info.setting + "/" + task.info.name);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::VectorXd scores(static_cast<Eigen::Index>(task.labels.size()));
    for (Eigen::Index i = 0; i < scores.size(); ++i) scores[i] = unit(rng);
    return std::make_unique<FixedScoreRanker>(name, scores);
  }
  return nullptr;
}

/// One Table 1 session of ranker `name`, reported as `reported_as`; `ideal` gives it alpha = 1 feedback
/// (RerankStrategy::kIdealArgmax) instead of the protocol's users.
void table1Session(const SuiteJobs& c, const EvalTask& task, std::uint32_t seed, const std::string& name,
                   const std::string& reported_as, UserProtocol protocol, Slot& slot, bool ideal = false) {
  std::unique_ptr<Ranker> ranker = referenceRanker(name, task);
  if (!ranker) ranker = c.rankers->make(name);
  if (!ranker) return;
  EvalSettings settings = *c.settings;
  if (ideal) settings.strategy = RerankStrategy::kIdealArgmax;
  const SessionResult session = protocolSession(*ranker, task, settings, seed, ideal ? reported_as : name, protocol);
  appendCurve(&slot.curves,
              sessionRow("table1", c.setting, "", reported_as, strategyName(settings.strategy), task, seed, protocol),
              session);
}

/// On the first grid_seeds seeds every C of MMP-online's grid runs (phase 1); the other seeds run the chosen one.
/// Every protocol runs every ranker; MMP-online's grid runs under the paper protocol only, and the other
/// protocols run the C chosen there on every seed.
void addTable1Jobs(const SuiteJobs& c) {
  const EvalSettings& settings = *c.settings;
  const int grid_seeds = std::min<int>(settings.mmp_grid_seeds, static_cast<int>(settings.seeds.size()));
  for (int ti = 0; ti < static_cast<int>(c.suite->size()); ++ti) {
    for (UserProtocol protocol : settings.protocols) {
      for (std::uint32_t seed : settings.seeds) {
        c.jobs->add(
            3,
            [c, ti, seed, protocol](Slot& slot) {
              for (const char* name : kTable1Rankers) {
                table1Session(c, (*c.suite)[ti], seed, name, name, protocol, slot);
              }
              table1Session(c, (*c.suite)[ti], seed, "tpp", "tpp_ideal_feedback", protocol, slot, true);
            },
            1);
      }
      for (std::size_t si = 0; si < settings.seeds.size(); ++si) {
        const std::uint32_t seed = settings.seeds[si];
        const bool grid = protocol == UserProtocol::kPaper && static_cast<int>(si) < grid_seeds;
        c.jobs->add(
            grid ? 6 : 3,
            [c, ti, seed, grid, protocol](Slot& slot) {
              if (!grid) {
                table1Session(c, (*c.suite)[ti], seed, c.mmp->at(c.setting), "mmp_online", protocol, slot);
                return;
              }
              for (double value : c.settings->mmp_c) {
                const std::string name = RankerRegistry::mmpName(value);
                table1Session(c, (*c.suite)[ti], seed, name, name, protocol, slot);
              }
            },
            grid ? 1 : 2);
      }
    }
  }
}

void oracleSession(const SuiteJobs& c, Split split, const EvalTask& task, std::uint32_t seed, const std::string& key,
                   const SessionSpec& spec, const std::vector<const EvalTask*>& training, Slot& slot) {
  std::vector<const CandidateSet*> sets;
  std::vector<const std::vector<double>*> labels;
  for (const EvalTask* t : training) {
    sets.push_back(&t->candidates);
    labels.push_back(&t->labels);
  }
  std::unique_ptr<Ranker> oracle = c.rankers->trainOracle(sets, labels);
  if (!oracle) return;
  std::mt19937 rng = seeded(key + "/oracle_svm");
  const SessionResult session = runSession(*oracle, task, spec, *c.settings, rng);
  appendCurve(&slot.curves, sessionRow("generalisation", c.setting, splitName(split), "oracle_svm", "none", task, seed),
              session);
}

void generalisationJob(const SuiteJobs& c, Split split, int ti, std::size_t si,
                       const std::vector<const EvalTask*>& training, Slot& slot) {
  const EvalSettings& settings = *c.settings;
  const EvalTask& task = (*c.suite)[ti];
  const std::uint32_t seed = settings.seeds[si];
  const std::string key =
      "generalisation/" + c.setting + "/" + splitName(split) + "/" + task.info.name + "/" + std::to_string(seed);
  SessionSpec spec;
  spec.rounds = settings.rounds;
  spec.strategy = settings.strategy;
  spec.profile = task.expert;
  for (const std::string& ranker_name : {std::string("tpp"), std::string("mmp_online")}) {
    const bool is_mmp = ranker_name == "mmp_online";
    if (is_mmp && (static_cast<int>(si) >= settings.mmp_pretrained_seeds || !c.mmp->count(c.setting))) continue;
    std::unique_ptr<Ranker> ranker = c.rankers->make(is_mmp ? c.mmp->at(c.setting) : ranker_name);
    if (!ranker) continue;
    std::mt19937 rng = seeded(key + "/" + ranker_name);
    pretrain(*ranker, training, settings, rng);
    const SessionResult session = runSession(*ranker, task, spec, settings, rng);
    appendCurve(&slot.curves,
                sessionRow("generalisation", c.setting, splitName(split), ranker_name + "_pretrained",
                           strategyName(settings.strategy), task, seed),
                session);
  }
  if (si == 0 && c.rankers->hasOracle()) oracleSession(c, split, task, seed, key, spec, training, slot);
}

/// Per split, each task with training tasks in it; `training_tasks`: split -> how many tasks that is.
void addGeneralisationJobs(const SuiteJobs& c, std::map<std::string, int>* training_tasks) {
  const std::vector<EvalTask>& tasks = *c.suite;
  std::vector<TaskInfo> infos;
  for (const EvalTask& t : tasks) infos.push_back(t.info);
  for (int s = 0; s < kNumSplits; ++s) {
    const Split split = static_cast<Split>(s);
    int with_training = 0;
    for (int ti = 0; ti < static_cast<int>(tasks.size()); ++ti) {
      const std::vector<int> train = trainingTasks(infos, ti, split);
      if (train.empty()) continue;
      ++with_training;
      std::vector<const EvalTask*> training;
      for (int i : train) training.push_back(&tasks[i]);
      for (std::size_t si = 0; si < c.settings->seeds.size(); ++si) {
        c.jobs->add(static_cast<int>(si) < c.settings->mmp_pretrained_seeds ? 30 : 10,
                    [c, split, ti, si, training](Slot& slot) { generalisationJob(c, split, ti, si, training, slot); });
      }
    }
    (*training_tasks)[splitName(split)] = with_training;
  }
}

void feedbackSession(const SuiteJobs& c, const EvalTask& task, std::uint32_t seed, const SessionSpec& spec,
                     const std::string& feedback, Ranker& ranker, const WaypointCorrector* corrector,
                     FeatureExtractor* extractor, Slot& slot) {
  const std::string protocol = protocolName(spec.protocol);
  const std::string suffix = spec.protocol == UserProtocol::kPaper ? "" : "/" + protocol;
  std::mt19937 rng = seeded("feedback_types/" + c.setting + "/" + task.info.name + "/" + std::to_string(seed) + "/" +
                            feedback + suffix);
  const SessionResult session = runSession(ranker, task, spec, *c.settings, rng, corrector, extractor);
  // A variant ranker's curve is its own series (same random stream as TPP's): "zero_g@tpp_scaled".
  const std::string series = ranker.name() == "tpp" ? feedback : feedback + "@" + ranker.name();
  appendCurve(&slot.curves, sessionRow("feedback_types", c.setting, "", "tpp", series, task, seed, spec.protocol),
              session);
  slot.meters.emplace_back(c.setting + "|" + series + "|" + protocol, session.meter);
}

void feedbackTypesJob(const SuiteJobs& c, int ti, std::size_t si, Slot& slot) {
  const EvalTask& task = (*c.suite)[ti];
  const std::uint32_t seed = c.settings->seeds[si];
  SessionSpec spec;
  spec.rounds = c.settings->feedback_type_rounds;
  spec.profile = task.expert;
  for (UserProtocol protocol : c.settings->protocols) {
    for (RerankStrategy strategy : kStrategies) {
      std::unique_ptr<Ranker> ranker = c.rankers->make("tpp");
      if (!ranker) return;
      spec.strategy = strategy;
      spec.protocol = protocol;
      feedbackSession(c, task, seed, spec, strategyName(strategy), *ranker, nullptr, nullptr, slot);
    }
  }
  spec.protocol = c.settings->protocols.front();
  if (c.backend == nullptr || static_cast<int>(si) >= c.settings->correction_seeds) return;
  const WaypointCorrector corrector = c.backend->corrector_for(task);
  std::unique_ptr<FeatureExtractor> extractor = c.backend->make_extractor();
  std::unique_ptr<Ranker> ranker = c.rankers->make(c.settings->correction_ranker);
  if (!corrector || !extractor || !ranker) return;
  spec.correction = true;
  feedbackSession(c, task, seed, spec, kZeroG, *ranker, &corrector, extractor.get(), slot);
}

void addFeedbackTypeJobs(const SuiteJobs& c) {
  for (int ti = 0; ti < static_cast<int>(c.suite->size()); ++ti) {
    for (std::size_t si = 0; si < c.settings->seeds.size(); ++si) {
      const bool corrects = c.backend != nullptr && static_cast<int>(si) < c.settings->correction_seeds;
      c.jobs->add(corrects ? 50 : 5, [c, ti, si](Slot& slot) { feedbackTypesJob(c, ti, si, slot); });
    }
  }
}

/// Per task, 1 (easiest) .. 5 (hardest): its quintile of difficulty within the suite.
std::vector<int> difficultyLevels(const std::vector<EvalTask>& tasks) {
  const int n = static_cast<int>(tasks.size());
  std::vector<int> levels(n, 1);
  std::vector<int> by_difficulty(n);
  std::iota(by_difficulty.begin(), by_difficulty.end(), 0);
  std::stable_sort(by_difficulty.begin(), by_difficulty.end(),
                   [&](int a, int b) { return tasks[a].difficulty < tasks[b].difficulty; });
  for (int rank = 0; rank < n; ++rank) levels[by_difficulty[rank]] = 1 + (5 * rank) / std::max(1, n);
  return levels;
}

/// One simulated user (profile p) teaches one TPP every task of the suite, in a seeded order.
void studyJob(const SuiteJobs& c, std::uint32_t seed, int p, UserProtocol protocol, const std::vector<int>& levels,
              Slot& slot) {
  const std::vector<EvalTask>& tasks = *c.suite;
  const int n = static_cast<int>(tasks.size());
  const UserProfile& profile = userProfiles()[p];
  const std::string suffix = protocol == UserProtocol::kPaper ? "" : std::string("/") + protocolName(protocol);
  std::mt19937 rng = seeded("study/" + c.setting + "/" + std::to_string(seed) + "/" + profile.name + suffix);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  for (int i = n; i > 1; --i) {
    std::uniform_int_distribution<int> pick(0, i - 1);
    std::swap(order[i - 1], order[pick(rng)]);
  }
  std::unique_ptr<Ranker> ranker = c.rankers->make("tpp");
  if (!ranker) return;
  std::unique_ptr<FeatureExtractor> extractor = c.backend ? c.backend->make_extractor() : nullptr;
  for (int k = 0; k < n; ++k) {
    const EvalTask& task = tasks[order[k]];
    SessionSpec spec;
    spec.rounds = c.settings->study_max_rounds;
    spec.strategy = RerankStrategy::kClickOneFromFive;
    spec.protocol = protocol;
    spec.profile = p;
    spec.study = true;
    WaypointCorrector corrector;
    if (c.backend) corrector = c.backend->corrector_for(task);
    const bool correct = c.backend && corrector && extractor;
    const SessionResult session = runSession(*ranker, task, spec, *c.settings, rng, correct ? &corrector : nullptr,
                                             correct ? extractor.get() : nullptr);
    StudyRow row;
    row.setting = c.setting;
    row.protocol = protocolName(protocol);
    row.profile = profile.name;
    row.task = task.info.name;
    row.seed = seed;
    row.order = k;
    row.difficulty = task.difficulty;
    row.difficulty_level = levels[order[k]];
    row.rerank = session.rerank_feedbacks;
    row.correction = session.correction_feedbacks;
    row.satisfied = session.satisfied;
    row.final_top = session.final_top;
    slot.study.push_back(row);
  }
}

void addStudyJobs(const SuiteJobs& c) {
  const std::vector<int> levels = difficultyLevels(*c.suite);
  const int study_seeds = std::min<int>(c.settings->study_seeds, static_cast<int>(c.settings->seeds.size()));
  for (int si = 0; si < study_seeds; ++si) {
    const std::uint32_t seed = c.settings->seeds[si];
    for (UserProtocol protocol : c.settings->protocols) {
      for (int p = 0; p < static_cast<int>(userProfiles().size()); ++p) {
        c.jobs->add(c.backend ? 100 : 20,
                    [c, seed, p, protocol, levels](Slot& slot) { studyJob(c, seed, p, protocol, levels, slot); });
      }
    }
  }
}

std::vector<TaskSummary> summarise(const std::string& setting, const std::vector<EvalTask>& tasks) {
  std::vector<TaskSummary> out;
  for (const EvalTask& t : tasks) {
    TaskSummary summary;
    summary.setting = setting;
    summary.task = t.info.name;
    summary.category = categoryLabel(t.info.scene.category);
    for (int label : t.profile_labels[t.expert]) ++summary.histogram[std::clamp(label, 1, 5) - 1];
    summary.best = t.best;
    summary.difficulty = t.difficulty;
    const std::vector<double>& sstar = t.scores[t.expert];
    std::vector<std::uint32_t> by_sstar(sstar.size());
    std::iota(by_sstar.begin(), by_sstar.end(), 0u);
    std::stable_sort(by_sstar.begin(), by_sstar.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return sstar[a] > sstar[b]; });
    summary.sstar_ndcg1 = ndcgAtK(by_sstar, t.labels, 1);
    summary.sstar_ndcg3 = ndcgAtK(by_sstar, t.labels, 3);
    const std::vector<double> clean(t.profile_labels[t.expert].begin(), t.profile_labels[t.expert].end());
    summary.sstar_clean_ndcg1 = ndcgAtK(by_sstar, clean, 1);
    summary.sstar_clean_ndcg3 = ndcgAtK(by_sstar, clean, 3);
    out.push_back(summary);
  }
  return out;
}

/// MMP-online's C in hindsight from the phase-1 Table 1 rows (chooseMmpC); the chosen value's rows are also
/// reported as "mmp_online". A setting without grid rows falls back to the grid's first value.
void chooseMmpPerSetting(const std::map<std::string, std::vector<EvalTask>>& suites, const EvalSettings& settings,
                         std::vector<Slot>* slots, std::map<std::string, std::string>* mmp,
                         std::map<std::string, std::string>* chosen_c) {
  std::vector<const CurveRow*> rows;
  for (const Slot& slot : *slots) {
    for (const CurveRow& r : slot.curves) rows.push_back(&r);
  }
  std::map<std::string, std::string> chosen;  // all first: the copies below may reallocate what `rows` points into
  for (const auto& entry : suites) chosen[entry.first] = chooseMmpC(rows, entry.first, settings).chosen;
  for (const auto& [setting, name] : chosen) {
    if (name.empty()) {
      if (!settings.mmp_c.empty()) (*mmp)[setting] = RankerRegistry::mmpName(settings.mmp_c.front());
      continue;
    }
    (*mmp)[setting] = name;
    (*chosen_c)[setting] = name.substr(std::string("mmp_online@").size());
    for (Slot& slot : *slots) {
      std::vector<CurveRow> copies;
      for (const CurveRow& r : slot.curves) {
        if (r.experiment == "table1" && r.setting == setting && r.ranker == name) {
          copies.push_back(r);
          copies.back().ranker = "mmp_online";
        }
      }
      slot.curves.insert(slot.curves.end(), copies.begin(), copies.end());
    }
  }
}

void mergeSlots(std::vector<Slot>* slots, EvalResults* results) {
  std::map<std::string, InformativenessMeter> meters;
  for (Slot& slot : *slots) {
    results->curves.insert(results->curves.end(), slot.curves.begin(), slot.curves.end());
    for (auto& [key, meter] : slot.meters) meters[key].merge(meter);
    results->study.insert(results->study.end(), slot.study.begin(), slot.study.end());
  }
  for (const auto& [key, meter] : meters) {
    const auto bar = key.find('|');
    const auto second = key.find('|', bar + 1);
    results->informativeness.push_back(
        {key.substr(0, bar), key.substr(bar + 1, second - bar - 1), key.substr(second + 1), meter.summary()});
  }
}

/// Self and cross scores: each user's Likert label of their own final top and of the other users' final tops.
void addStudyScores(const std::map<std::string, std::vector<EvalTask>>& suites, std::vector<StudyRow>* study) {
  std::map<std::string, const EvalTask*> task_by_key;
  for (const auto& [setting, tasks] : suites) {
    for (const EvalTask& t : tasks) task_by_key[setting + "/" + t.info.name] = &t;
  }
  std::map<std::string, std::vector<StudyRow*>> same_task;  // setting/task/seed -> rows of every profile
  for (StudyRow& row : *study) {
    same_task[row.setting + "/" + row.protocol + "/" + row.task + "/" + std::to_string(row.seed)].push_back(&row);
  }
  for (auto& [key, rows] : same_task) {
    for (StudyRow* row : rows) {
      const EvalTask& task = *task_by_key.at(row->setting + "/" + row->task);
      const int p = profileIndex(row->profile);
      row->self_score = task.profile_labels[p][row->final_top];
      double cross = 0.0;
      int others = 0;
      for (const StudyRow* other : rows) {
        if (other == row) continue;
        cross += task.profile_labels[p][other->final_top];
        ++others;
      }
      row->cross_score = others > 0 ? cross / others : 0.0;
    }
  }
}

}  // namespace

EvalResults runEvaluation(const std::map<std::string, std::vector<EvalTask>>& suites, const RankerRegistry& rankers,
                          const EvalSettings& settings, const CorrectionBackend* backend, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  EvalResults results;
  for (const std::string& note : rankers.missing()) results.notes.push_back("missing ranker " + note);
  const bool corrections = backend != nullptr && backend->corrector_for && backend->make_extractor;
  if (!corrections) results.notes.push_back("no planner backend: zero-G / interactive corrections not run");

  JobList jobs;
  std::map<std::string, std::string> mmp;  // setting -> the MMP-online ranker name with the C chosen in hindsight
  for (const auto& [setting, tasks] : suites) {
    results.tasks_per_setting[setting] = static_cast<int>(tasks.size());
    const std::vector<TaskSummary> summaries = summarise(setting, tasks);
    results.tasks.insert(results.tasks.end(), summaries.begin(), summaries.end());
    const SuiteJobs c{setting, &tasks, &rankers, &settings, corrections ? backend : nullptr, &mmp, &jobs};
    if (settings.table1) addTable1Jobs(c);
    if (settings.generalisation) addGeneralisationJobs(c, &results.training_tasks[setting]);
    if (settings.feedback_types) addFeedbackTypeJobs(c);
    if (settings.user_study) addStudyJobs(c);
  }

  std::vector<Slot> slots(jobs.size());
  jobs.run(1, settings.threads, progress, &slots);
  chooseMmpPerSetting(suites, settings, &slots, &mmp, &results.mmp_c);
  jobs.run(2, settings.threads, progress, &slots);
  mergeSlots(&slots, &results);
  addStudyScores(suites, &results.study);
  results.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return results;
}

}  // namespace sim
}  // namespace coactive
