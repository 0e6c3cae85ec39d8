#pragma once
// The offline evaluation harness (SPEC section 5, issue 4): the paper's protocol run from the C++ libraries on
// cached candidate sets, with simulated users standing in for the paper's experts. ROS-free.
//
// Protocol. Per task: a fixed candidate set (cached), its features (coactive_learner), the hidden scores s* of all
// five profiles, and the expert's Likert labels (profile kExpertProfile, label noise at EvalSettings::label_noise
// drawn once from label_seed, so every run ranks against the same labels). A session runs `rounds` feedback
// rounds; before each feedback and after the last the ranking is evaluated (nDCG@1, nDCG@3 against the labels;
// regret = max s* - s*(top) under the expert profile), so round r is the ranking after r feedbacks. Untrained
// rankers start at w = 0, ties broken by the candidate set's fixed seeded permutation (EvalSettings::tie_seed, as
// the learner node's); pre-trained ones first get pretrain_rounds feedback rounds on every training task of the
// split, in a seeded order. In every round the user first looks at the top: when its perceived s* reaches the
// profile's satisfied_score they let the robot execute it and give no feedback that round (the paper's
// interaction model, step 2); otherwise they give the session's kind of feedback. Table 1 averages rounds
// 0..rounds-1 (the rankings the 20 feedbacks were given on). Run seeds change the users' judgement noise and random
// draws, not the candidates or labels.
//
// Thread safety: runEvaluation() uses EvalSettings::threads worker threads internally; everything else is
// single-threaded. EvalTask is immutable after makeEvalTask.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "coactive_learner/candidate_set.h"
#include "coactive_learner/features.h"
#include "coactive_learner/ranker.h"
#include "coactive_sim/correction.h"
#include "coactive_sim/expert.h"
#include "coactive_sim/feedback.h"
#include "coactive_sim/rankers.h"
#include "coactive_sim/task_suite.h"

namespace coactive {
namespace sim {

struct EvalSettings {
  double label_noise = 0.05;        ///< rate of the expert's label noise
  std::uint64_t label_seed = 2013;  ///< seeds the label noise (fixed: one labelling of the data set)
  /// Seeds the fixed tie-break permutation of every candidate set (CandidateSet::tieRank): the learner node's
  /// ~tie_seed parameter (default 0), so that the online mode ranks exactly as the offline one.
  std::uint64_t tie_seed = 0;
  int rounds = 20;                ///< feedback rounds per session (Table 1, Fig. 7)
  int feedback_type_rounds = 30;  ///< rounds of the feedback-type study (Fig. 8)
  int pretrain_rounds = 5;        ///< feedback rounds per training task when pre-training
  std::vector<std::uint32_t> seeds = {1, 2, 3, 4, 5};
  FeedbackSettings feedback;  ///< the simulated users' judgement (noise, shown = 5, ...)
  /// The user protocols the re-rank experiments run under (feedback.h): Table 1, the re-rank curves of Fig. 8 and
  /// the user study run once per protocol; generalisation, regret and the zero-G curve use the first (the paper's).
  std::vector<UserProtocol> protocols = {UserProtocol::kPaper, UserProtocol::kJnd};
  RerankStrategy strategy = RerankStrategy::kClickOneToReplaceTop;  ///< feedback of Table 1 / Fig. 7 / regret
  CorrectionSettings correction;                                    ///< zero-G / interactive corrections
  int study_max_rounds = 20;  ///< user study: feedback rounds before a user gives up on a task
  int study_seeds = 2;        ///< user study: how many of `seeds` it uses
  int correction_seeds = 1;   ///< Fig. 8 zero-G curve: how many of `seeds` it uses (planner calls are slow)
  /// The ranker the Fig. 8 zero-G curve teaches (a RankerRegistry name; `coactive_eval --correction-ranker`):
  /// "tpp", the paper's perceptron and the protocol's, or a variant to compare with.
  std::string correction_ranker = "tpp";
  /// MMP-online's regularisation grid; C is chosen in hindsight (the paper's unfair advantage for MMP-online): the
  /// value with the best Table 1 mean nDCG on the first mmp_grid_seeds seeds, per setting.
  std::vector<double> mmp_c = {0.01, 0.1, 1.0, 10.0, 100.0};
  int mmp_grid_seeds = 1;
  int mmp_pretrained_seeds = 1;  ///< Fig. 7: seeds of pre-trained MMP-online (it retrains after every feedback)
  int threads = 2;
  bool table1 = true, generalisation = true, feedback_types = true, user_study = true;

  Status validate() const;
};

/// One task's candidates with everything the protocol needs.
struct EvalTask {
  TaskInfo info;
  CandidateSet candidates;
  std::vector<std::vector<double>> scores;       ///< [profile][candidate]: s* of userProfiles()[profile]
  std::vector<double> labels;                    ///< the expert's noisy Likert labels, per candidate
  std::vector<std::vector<int>> profile_labels;  ///< [profile][candidate]: noise-free Likert of each profile
  JointLimitTable limits;                        ///< of the task's robot, for the users judging corrections
  int expert = 0;                                ///< index of the expert profile in userProfiles()
  double best = 0.0;                             ///< max expert s* over the candidates
  double difficulty = 0.0;                       ///< share of candidates the expert labels below 4 (higher is harder)
};

/// Featurises `trajectories` and scores them with every profile (`limits`: the robot's joint limits).
Result<EvalTask> makeEvalTask(TaskInfo info, std::vector<Trajectory> trajectories, const JointLimitTable& limits,
                              const EvalSettings& settings, FeatureExtractor& extractor);

/// How zero-G / interactive feedback reaches the planner: a corrector per task (nullptr when the robot has no
/// planner) and a feature extractor for the corrected trajectories (one per thread, so a factory).
struct CorrectionBackend {
  std::function<WaypointCorrector(const EvalTask& task)> corrector_for;
  std::function<std::unique_ptr<FeatureExtractor>()> make_extractor;
};

/// What a session gives feedback with.
struct SessionSpec {
  int rounds = 20;
  bool correction = false;  ///< zero-G / interactive instead of re-rank
  RerankStrategy strategy = RerankStrategy::kClickOneToReplaceTop;
  UserProtocol protocol = UserProtocol::kPaper;  ///< how the user judges re-rank candidates
  int profile = 0;                               ///< whose judgement (index in userProfiles())
  /// User study: stop when satisfied; re-rank with `strategy` first and correct a waypoint when it finds nothing;
  /// give up when neither improves.
  bool study = false;
};

struct RoundRecord {
  int round = 0;  ///< feedbacks given before this ranking
  double ndcg1 = 0.0, ndcg3 = 0.0;
  double regret = 0.0;  ///< expert s*(best) - s*(top)
  int top = -1;
};

struct SessionResult {
  std::vector<RoundRecord> rounds;  ///< rounds + 1 entries (fewer when a study session stops early)
  InformativenessMeter meter;       ///< under the judging profile's s*
  int rerank_feedbacks = 0;
  int correction_feedbacks = 0;
  bool satisfied = false;
  int final_top = -1;
};

/// Runs one session of `ranker` on `task`. `corrector`/`extractor` are needed for correction feedback.
SessionResult runSession(Ranker& ranker, const EvalTask& task, const SessionSpec& spec, const EvalSettings& settings,
                         std::mt19937& rng, const WaypointCorrector* corrector = nullptr,
                         FeatureExtractor* extractor = nullptr);

/// One Table 1 session: settings.rounds rounds of settings.strategy feedback from the expert profile on `task`, with
/// the generator Table 1 seeds for (task, seed, ranker_name, protocol; the paper protocol's key is the one it always
/// had). The online mode runs the same call with the learner node behind the Ranker, so its numbers equal the
/// offline Table 1 rows of that ranker.
SessionResult protocolSession(Ranker& ranker, const EvalTask& task, const EvalSettings& settings, std::uint32_t seed,
                              const std::string& ranker_name = "tpp", UserProtocol protocol = UserProtocol::kPaper);

/// Gives `ranker` pretrain_rounds re-rank feedback rounds (settings.strategy, expert profile) on each of
/// `training`, in a seeded order.
void pretrain(Ranker& ranker, const std::vector<const EvalTask*>& training, const EvalSettings& settings,
              std::mt19937& rng);

/// One evaluated ranking in an experiment.
struct CurveRow {
  std::string experiment;          ///< "table1", "generalisation", "feedback_types"
  std::string setting;             ///< "grocery", "household"
  std::string split;               ///< generalisation split, else ""
  std::string ranker;              ///< e.g. "tpp", "tpp_pretrained", "oracle_svm"
  std::string feedback;            ///< strategy name or "zero_g"
  std::string protocol = "paper";  ///< the users' protocol (protocolName)
  std::string task;
  std::string category;
  std::uint32_t seed = 0;
  int round = 0;
  double ndcg1 = 0.0, ndcg3 = 0.0, regret = 0.0;
};

/// MMP-online's C chosen in hindsight for one setting (EvalSettings::mmp_c); the evaluation and the report share it.
struct MmpChoice {
  /// Per grid value that has Table 1 rankings in the setting, in grid order: its ranker name ("mmp_online@<C>") and
  /// the mean of (nDCG@1 + nDCG@3) / 2 over those rankings of rounds before EvalSettings::rounds.
  std::vector<std::pair<std::string, double>> quality;
  std::string chosen;  ///< ranker name of the best mean (the first on ties); empty when no grid value has rankings
};
/// Chooses from `rows` (any experiments; only the setting's Table 1 grid rows count).
MmpChoice chooseMmpC(const std::vector<const CurveRow*>& rows, const std::string& setting,
                     const EvalSettings& settings);

struct InformativenessRow {
  std::string setting;
  std::string feedback;
  std::string protocol;
  Informativeness summary;
};

/// One user-study session: a profile teaching one task (weights carried over from its previous tasks).
struct StudyRow {
  std::string setting;
  std::string protocol;  ///< the users' protocol (protocolName)
  std::string profile;
  std::string task;
  std::uint32_t seed = 0;
  int order = 0;  ///< position of the task in this user's sequence
  double difficulty = 0.0;
  int difficulty_level = 0;  ///< 1 (easiest) .. 5 (hardest): quintile of difficulty within the setting
  int rerank = 0, correction = 0;
  bool satisfied = false;
  int final_top = -1;
  double self_score = 0.0;   ///< this user's Likert label of their own final top
  double cross_score = 0.0;  ///< this user's mean Likert label of the other users' final tops on the task
};

/// The expert's view of one task's candidate set (noise-free labels).
struct TaskSummary {
  std::string setting, task, category;
  std::array<int, 5> histogram{};  ///< candidates with label 1..5
  double best = 0.0;               ///< max expert s*
  double difficulty = 0.0;
  /// nDCG@1 and @3 of the ranking by the expert's own s* (ties in candidate order) against the (noisy) labels.
  double sstar_ndcg1 = 0.0, sstar_ndcg3 = 0.0;
  /// The same ranking against the noise-free labels (1 whenever the labels are a monotone function of s*).
  double sstar_clean_ndcg1 = 0.0, sstar_clean_ndcg3 = 0.0;
  /// At least two distinct noise-free labels: otherwise every order has the same nDCG without label noise.
  bool discriminative() const;
};

struct EvalResults {
  std::vector<TaskSummary> tasks;
  std::vector<CurveRow> curves;
  std::vector<InformativenessRow> informativeness;
  std::vector<StudyRow> study;
  std::vector<std::string> notes;  ///< what could not be run and why (missing baselines, no planner, ...)
  std::map<std::string, int> tasks_per_setting;
  std::map<std::string, std::string> mmp_c;                          ///< setting -> MMP-online's C chosen in hindsight
  std::map<std::string, std::map<std::string, int>> training_tasks;  ///< setting -> split -> tasks with training
  double seconds = 0.0;
};

/// Called from worker threads after each job; `done` of `total` jobs.
using ProgressFn = std::function<void(int done, int total)>;

/// Runs the enabled experiments on the suites (setting -> tasks).
EvalResults runEvaluation(const std::map<std::string, std::vector<EvalTask>>& suites, const RankerRegistry& rankers,
                          const EvalSettings& settings, const CorrectionBackend* backend, const ProgressFn& progress);

}  // namespace sim
}  // namespace coactive
