#pragma once
// The simulated user study online (issue 12): each of coactive_sim's user profiles teaches its own learner profile
// every task of a setting, through the services a person's interface uses (CoactiveServices: planner_node's
// sampling and corrections, learner_node's ranking, feedback and kept corrections, proposer_node's planning for the
// learned preferences). A task runs in the marker server's own InteractionSession, so the person sees what Rviz
// would show: the sampled candidates, the corrections kept from earlier and the proposals for the learned score,
// ranked by the learner. The person is the demo's DemoUser with that profile's s*: satisfied when the perceived top
// reaches the profile's satisfied score; else a click on a better one of the shown paths (re-rank); else a
// correction (a zero-G push that deforms the rest of the motion, or an interactive multi-waypoint correction);
// else "show other paths" (the next ranks beside the top, up to browse_pages times per ranking); gives up when
// nothing looks better or after max_feedbacks.
//
// Differences from the offline study (coactive_sim's runEvaluation): candidates are sampled through the planner per
// task (not the cache), the ranking includes proposals and kept corrections, a person sees three paths (the marker
// server's path_rank_1..3; the offline users click one from five), and labels of new trajectories come from s*.
// ROS-free. Threading: runUserStudy runs on the calling thread and calls `services` from it only.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/services.h"
#include "coactive_core/status.h"
#include "coactive_sim/expert.h"
#include "coactive_sim/feedback.h"

namespace coactive {
namespace demo {

struct UserStudySettings {
  std::vector<std::string> profiles;  ///< coactive_sim user profiles; empty: every profile
  /// The learner profile of user `p` is learner_prefix + p + learner_suffix (e.g. study_careful@baxter); each is
  /// reset before its user starts.
  std::string learner_prefix = "study_";
  std::string learner_suffix;
  int max_feedbacks = 20;  ///< per task, then the user gives up (the offline study's 20 rounds)
  /// "Show other paths" (InteractionSession::showOtherPaths) a user asks for, per ranking, when no shown path and no
  /// correction looks better: 3 lets them see ranks 1-9.
  int browse_pages = 3;
  bool browse_before_correcting = false;                   ///< DemoUserSettings::browse_before_correcting
  sim::UserProtocol protocol = sim::UserProtocol::kPaper;  ///< DemoUserSettings::protocol
  double judgement_noise = 0.05;
  std::uint32_t seed = 1;          ///< sampling seed of task k is seed + k; judgement and task order follow it too
  SamplingSettings sampling;       ///< count and time budget of each task's sample
  int propose_seeds = 1;           ///< InteractionSession's propose_seeds (0: no proposals)
  bool refine_corrections = true;  ///< InteractionSession's refine_corrections
  enum class Correction { kZeroG, kInteractive } correction = Correction::kZeroG;

  Status validate() const;
};

/// One user on one task.
struct StudyTaskRow {
  std::string profile;
  std::string task;  ///< scene id
  int order = 0;     ///< position in this user's (seeded) task order
  int rerank = 0, corrections = 0;
  int failed = 0;  ///< feedback the interface refused (not counted above)
  bool satisfied = false;
  int first_label = 0, last_label = 0;  ///< Likert (the user's own s*) of the top at the start and at the end
  /// Likert of the best trajectory the user was ever offered on the task (sampled, kept, proposed or corrected).
  int best_label = 0;
  bool satisfiable = false;  ///< some offered trajectory reached the user's satisfied score (true s*)
  int best_rank = 0;         ///< rank (1 = top) of the user's best candidate (true s*) in the last ranking
  int pages = 0;             ///< "show other paths" requests
  std::string final_top;     ///< id of the top at the end
  std::string final_origin;  ///< "sampled", "proposed" or "corrected" (this or an earlier visit)
  int proposals = 0;         ///< proposals that joined the set on this task
  /// Corrections after which the top's label (the user's true s*) was lower than before the correction, and higher:
  /// a correction that sticks shows what the person made, or something better, on top.
  int corrections_lowered = 0, corrections_raised = 0;
  std::string end_reason;
  double seconds = 0.0;
};

/// Runs the study: for each profile, resets its learner profile, then works through `tasks` in a seeded order.
/// `limits` lets s* judge joint limits (may be empty). `progress` (may be empty) is called after every task. Fails
/// only for bad settings or a profile that cannot be reset; a task the services refuse ends that task (the row says
/// why) and the study goes on.
Result<std::vector<StudyTaskRow>> runUserStudy(CoactiveServices& services, const std::vector<Scene>& tasks,
                                               const UserStudySettings& settings, const sim::JointLimitTable& limits,
                                               const std::function<void(const StudyTaskRow&)>& progress = {});

/// study.csv (one row per user and task) and summary.md (per profile: feedbacks per task beside the paper's,
/// satisfied share, first and last labels, where the satisfying top came from) in `dir` (must exist).
Status writeUserStudy(const std::string& dir, const std::string& title, const UserStudySettings& settings,
                      const std::vector<StudyTaskRow>& rows, double seconds);

}  // namespace demo
}  // namespace coactive
