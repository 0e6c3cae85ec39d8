#include "coactive_demo/user_study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "coactive_demo/demo_user.h"
#include "coactive_markers/session.h"

namespace coactive {
namespace demo {
namespace {

/// Re-rank or correction, as the interface takes it; an error leaves the session as it was.
Status actOn(CoactiveServices& services, markers::InteractionSession& session, const std::string& learner_profile,
             const UserStudySettings& settings, const Decision& decision, std::set<std::string>* corrected_ids) {
  if (decision.kind == Decision::Kind::kPrefer) {
    return session.prefer(static_cast<int>(session.shownRanks().at(static_cast<std::size_t>(decision.rank - 1))));
  }
  if (decision.kind == Decision::Kind::kShowOthers) return session.showOtherPaths();
  const Trajectory& top = *session.topTrajectory();
  const FeedbackType type =
      settings.correction == UserStudySettings::Correction::kZeroG ? FeedbackType::kZeroG : FeedbackType::kInteractive;
  Result<std::uint64_t> accepted =
      services.submitFeedback(learner_profile, session.scene(), top, decision.corrected, type);
  if (!accepted.ok()) return accepted.status();
  Trajectory better = decision.corrected;
  better.id = top.id + "_corrected";
  const std::size_t before = session.candidates().size();
  const Status added = session.addExternalCorrection(std::move(better));
  if (session.candidates().size() > before) corrected_ids->insert(session.candidates()[before].id);
  return added;
}

std::vector<Trajectory> copies(const std::vector<const Trajectory*>& trajectories) {
  std::vector<Trajectory> out;
  for (const Trajectory* t : trajectories) out.push_back(*t);
  return out;
}

struct TaskRun {
  CoactiveServices& services;
  const UserStudySettings& settings;
  const std::string& learner_profile;
  DemoUser& user;
  markers::InteractionSession& session;
};

/// What the user's true s* makes of the current ranking (every candidate), folded into `row`.
void noteRanking(const RankingQuality& quality, double satisfied_score, StudyTaskRow* row) {
  row->last_label = quality.top_label;
  row->best_rank = quality.best_rank;
  row->best_label = std::max(row->best_label, sim::likertLabel(quality.best_score));
  if (quality.best_score >= satisfied_score) row->satisfiable = true;
}

StudyTaskRow runTask(TaskRun run, const Scene& scene, std::uint32_t sampling_seed) {
  StudyTaskRow row;
  row.task = scene.id;
  const auto start = std::chrono::steady_clock::now();
  const Status started = run.session.startTask(scene, sampling_seed);
  if (!started.ok()) {
    row.end_reason = "the task did not start: " + started.toString();
    return row;
  }
  std::set<std::string> corrected_ids(run.session.keptIds().begin(), run.session.keptIds().end());
  std::set<std::string> proposed_ids;
  const auto noteProposals = [&] {
    for (const std::string& id : run.session.proposedIds()) proposed_ids.insert(id);
  };
  noteProposals();
  const sim::WaypointCorrector corrector = handCorrector(run.services, scene);
  const PushPreview push = zeroGPush(corrector);
  const bool zero_g = run.settings.correction == UserStudySettings::Correction::kZeroG;
  int failures_in_a_row = 0, pages = 0;
  int label_before_correction = 0;  // the top's label before the last accepted correction; 0: none pending
  bool first = true;
  while (true) {
    const std::vector<Trajectory> ranked = copies(run.session.top(run.session.candidates().size()));
    const RankingQuality quality = run.user.judge(scene, ranked);
    if (first) row.first_label = quality.top_label;
    first = false;
    if (label_before_correction > 0) {
      row.corrections_lowered += quality.top_label < label_before_correction ? 1 : 0;
      row.corrections_raised += quality.top_label > label_before_correction ? 1 : 0;
      label_before_correction = 0;
    }
    noteRanking(quality, run.user.expert().profile().satisfied_score, &row);
    row.final_top = ranked.front().id;
    const bool others = pages < run.settings.browse_pages && run.session.hasOtherPaths();
    Decision decision = run.user.decide(scene, copies(run.session.shown()), row.rerank + row.corrections + row.failed,
                                        corrector, zero_g ? &push : nullptr, others);
    if (failures_in_a_row >= 2 && decision.kind != Decision::Kind::kSatisfied) {
      decision.kind = Decision::Kind::kGiveUp;
      decision.reason = "the interface did not take two feedbacks in a row";
    }
    if (decision.kind == Decision::Kind::kSatisfied || decision.kind == Decision::Kind::kGiveUp) {
      row.satisfied = decision.kind == Decision::Kind::kSatisfied;
      row.end_reason = decision.reason;
      break;
    }
    const Status done = actOn(run.services, run.session, run.learner_profile, run.settings, decision, &corrected_ids);
    if (!done.ok()) {
      ++row.failed;
      ++failures_in_a_row;
      continue;
    }
    failures_in_a_row = 0;
    if (decision.kind == Decision::Kind::kShowOthers) {
      ++pages;
      ++row.pages;
      continue;
    }
    pages = 0;  // a new ranking shows ranks 1-3 again
    ++(decision.kind == Decision::Kind::kPrefer ? row.rerank : row.corrections);
    if (decision.kind == Decision::Kind::kCorrect) label_before_correction = quality.top_label;
    noteProposals();
  }
  const std::vector<std::string>& latest = run.session.proposedIds();
  if (std::find(latest.begin(), latest.end(), row.final_top) != latest.end()) {
    row.final_origin = "proposed";
  } else {
    row.final_origin = corrected_ids.count(row.final_top) ? "corrected" : "sampled";
  }
  row.proposals = static_cast<int>(proposed_ids.size());
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

std::vector<std::string> studyProfiles(const UserStudySettings& settings) {
  if (!settings.profiles.empty()) return settings.profiles;
  std::vector<std::string> all;
  for (const sim::UserProfile& p : sim::userProfiles()) all.push_back(p.name);
  return all;
}

/// The tasks in the user's seeded order (a Fisher-Yates shuffle, as the offline study).
std::vector<int> taskOrder(std::size_t n, std::uint32_t seed, const std::string& profile) {
  std::seed_seq seq(profile.begin(), profile.end());
  std::vector<std::uint32_t> words(1);
  seq.generate(words.begin(), words.end());
  std::mt19937 rng(seed ^ words.front());
  std::vector<int> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  for (std::size_t i = n; i > 1; --i) {
    std::uniform_int_distribution<std::size_t> pick(0, i - 1);
    std::swap(order[i - 1], order[pick(rng)]);
  }
  return order;
}

}  // namespace

Status UserStudySettings::validate() const {
  for (const std::string& p : profiles) {
    Result<sim::UserProfile> known = sim::userProfileByName(p);
    if (!known.ok()) return known.status();
  }
  if (max_feedbacks < 1 || browse_pages < 0 || !(judgement_noise >= 0.0) || propose_seeds < 0 || sampling.count < 2) {
    return Status::error(StatusCode::kInvalidArgument,
                         "user study settings: max_feedbacks >= 1, browse_pages >= 0, judgement_noise >= 0, "
                         "propose_seeds >= 0, at least 2 candidates per task");
  }
  return Status::success();
}

Result<std::vector<StudyTaskRow>> runUserStudy(CoactiveServices& services, const std::vector<Scene>& tasks,
                                               const UserStudySettings& settings, const sim::JointLimitTable& limits,
                                               const std::function<void(const StudyTaskRow&)>& progress) {
  if (Status s = settings.validate(); !s.ok()) return s;
  std::vector<StudyTaskRow> rows;
  for (const std::string& profile : studyProfiles(settings)) {
    const std::string learner_profile = settings.learner_prefix + profile + settings.learner_suffix;
    const Result<std::uint64_t> reset = services.resetWeights(learner_profile);
    if (!reset.ok() && reset.status().code != StatusCode::kUnknownProfile) return reset.status();
    DemoUserSettings user_settings;
    user_settings.profile = profile;
    user_settings.judgement_noise = settings.judgement_noise;
    user_settings.max_feedbacks_per_task = settings.max_feedbacks;
    user_settings.shown_paths = static_cast<int>(markers::kShownPaths);
    user_settings.browse_before_correcting = settings.browse_before_correcting;
    user_settings.protocol = settings.protocol;
    user_settings.seed = settings.seed;
    Result<DemoUser> user = DemoUser::create(user_settings, limits);
    if (!user.ok()) return user.status();
    markers::SessionSettings session_settings;
    session_settings.profile = learner_profile;
    session_settings.sampling = settings.sampling;
    session_settings.propose_seeds = settings.propose_seeds;
    session_settings.refine_corrections = settings.refine_corrections;
    markers::InteractionSession session(services, session_settings);
    const std::vector<int> order = taskOrder(tasks.size(), settings.seed, profile);
    for (std::size_t k = 0; k < order.size(); ++k) {
      TaskRun run{services, settings, learner_profile, user.value(), session};
      StudyTaskRow row = runTask(run, tasks[order[k]], settings.seed + static_cast<std::uint32_t>(order[k]));
      row.profile = profile;
      row.order = static_cast<int>(k);
      if (progress) progress(row);
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

namespace {

struct ProfileSummary {
  int tasks = 0, satisfied = 0, satisfiable = 0, rerank = 0, corrections = 0, failed = 0, lowered = 0, raised = 0;
  double first_label = 0.0, last_label = 0.0, seconds = 0.0;
  std::map<std::string, int> origin_when_satisfied;
};

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string fixed(double v, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

}  // namespace

Status writeUserStudy(const std::string& dir, const std::string& title, const UserStudySettings& settings,
                      const std::vector<StudyTaskRow>& rows, double seconds) {
  std::ofstream csv(dir + "/study.csv");
  if (!csv) return Status::error(StatusCode::kInternalError, "cannot write " + dir + "/study.csv");
  csv << "profile,task,order,rerank,corrections,failed,satisfied,first_label,last_label,best_label,satisfiable,"
         "best_rank,pages,final_top,final_origin,proposals,corrections_lowered,corrections_raised,seconds,end_reason\n";
  std::vector<std::string> profiles;
  std::map<std::string, ProfileSummary> by_profile;
  for (const StudyTaskRow& r : rows) {
    csv << r.profile << ',' << r.task << ',' << r.order << ',' << r.rerank << ',' << r.corrections << ',' << r.failed
        << ',' << (r.satisfied ? 1 : 0) << ',' << r.first_label << ',' << r.last_label << ',' << r.best_label << ','
        << (r.satisfiable ? 1 : 0) << ',' << r.best_rank << ',' << r.pages << ',' << csvField(r.final_top) << ','
        << r.final_origin << ',' << r.proposals << ',' << r.corrections_lowered << ',' << r.corrections_raised << ','
        << fixed(r.seconds, 2) << ',' << csvField(r.end_reason) << '\n';
    if (!by_profile.count(r.profile)) profiles.push_back(r.profile);
    ProfileSummary& p = by_profile[r.profile];
    ++p.tasks;
    p.satisfied += r.satisfied ? 1 : 0;
    p.satisfiable += r.satisfiable ? 1 : 0;
    p.rerank += r.rerank;
    p.corrections += r.corrections;
    p.failed += r.failed;
    p.lowered += r.corrections_lowered;
    p.raised += r.corrections_raised;
    p.first_label += r.first_label;
    p.last_label += r.last_label;
    p.seconds += r.seconds;
    if (r.satisfied) ++p.origin_when_satisfied[r.final_origin];
  }
  if (!csv) return Status::error(StatusCode::kInternalError, "writing " + dir + "/study.csv failed");

  std::ofstream md(dir + "/summary.md");
  if (!md) return Status::error(StatusCode::kInternalError, "cannot write " + dir + "/summary.md");
  const char* correction =
      settings.correction == UserStudySettings::Correction::kZeroG ? "zero-G pushes" : "interactive corrections";
  md << "# " << title << "\n\n"
     << "Each simulated user (coactive_sim profile) teaches its own learner profile every task once, through the "
        "services (planner_node, learner_node, proposer_node) in the marker server's InteractionSession: "
     << settings.sampling.count << " sampled candidates per task, kept corrections, "
     << (settings.propose_seeds > 0 ? std::to_string(settings.propose_seeds) + " proposal seed(s) per step"
                                    : std::string("no proposals"))
     << "; the user sees " << markers::kShownPaths << " paths and clicks a better one; else gives " << correction
     << " and asks to see other paths (up to " << settings.browse_pages << " times per ranking; "
     << (settings.browse_before_correcting ? "before" : "after") << " trying a correction)"
     << "; gives up when nothing looks better or after " << settings.max_feedbacks << " feedbacks; user protocol "
     << sim::protocolName(settings.protocol) << ". Seed " << settings.seed << ", judgement noise "
     << fixed(settings.judgement_noise, 2) << "; " << fixed(seconds, 0) << " s in all.\n\n"
     << "| user | tasks | re-rank / task | corrections / task | refused | satisfied | satisfiable | top label first "
        "-> last | satisfied on a proposal / correction / sample | corrections that lowered / raised the top |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const std::string& name : profiles) {
    const ProfileSummary& p = by_profile[name];
    const double n = std::max(1, p.tasks);
    const auto origin = [&](const char* key) {
      const auto it = p.origin_when_satisfied.find(key);
      return std::to_string(it == p.origin_when_satisfied.end() ? 0 : it->second);
    };
    md << "| " << name << " | " << p.tasks << " | " << fixed(p.rerank / n, 1) << " | " << fixed(p.corrections / n, 1)
       << " | " << p.failed << " | " << fixed(p.satisfied / n, 2) << " | " << fixed(p.satisfiable / n, 2) << " | "
       << fixed(p.first_label / n, 1) << " -> " << fixed(p.last_label / n, 1) << " | " << origin("proposed") << " / "
       << origin("corrected") << " / " << origin("sampled") << " | " << p.lowered << " / " << p.raised << " |\n";
  }
  md << "\nThe paper's users took about 3 re-rank and 2 zero-G feedbacks per task (Jain et al. 2013, Table 2). "
        "`satisfiable`: the share of tasks on which some trajectory the user was offered (sampled, kept, proposed or "
        "corrected) reached the user's satisfied score by the true s*; no ranking can satisfy the user on the "
        "others. Labels are the user's own Likert labels of s*. `corrections that lowered / raised the top`: accepted "
        "corrections after which the top's label was lower / higher than before (the rest left it the same). Per "
        "task: study.csv.\n";
  if (!md) return Status::error(StatusCode::kInternalError, "writing " + dir + "/summary.md failed");
  return Status::success();
}

}  // namespace demo
}  // namespace coactive
