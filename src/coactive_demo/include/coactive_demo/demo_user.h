#pragma once
// The simulated person of the demo: looks at what the marker server shows (the ranked candidates) and decides what
// to do, with the judgement of coactive_sim's simulated expert (a user profile's hidden s*, perceived with noise):
// accept the top (satisfied), prefer a lower shown path (click-one-to-replace-top over ranks 2 and 3), or correct
// the top's worst waypoint (coactive_sim's CorrectionSimulator through the planner). The ROS node (demo_user_node)
// turns decisions into InteractiveMarkerFeedback and wrist wrenches. ROS-free; seeded.
// Threading: not thread-safe; one owner thread.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/services.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_sim/correction.h"
#include "coactive_sim/expert.h"
#include "coactive_sim/feedback.h"

namespace coactive {
namespace demo {

struct DemoUserSettings {
  std::string profile = sim::kExpertProfile;  ///< coactive_sim user profile whose s* judges
  double judgement_noise = 0.05;              ///< sd of the perceived s* (coactive_sim FeedbackSettings)
  int max_feedbacks_per_task = 8;             ///< then the person gives up and moves on
  int shown_paths = 3;                        ///< ranks the person can see (path_rank_1 .. 3)
  /// When no shown path looks better and other paths can be shown: look at them before trying a correction (true),
  /// or only when no correction looks better either (false: a person who sees what is wrong fixes it first).
  bool browse_before_correcting = false;
  /// How the person judges (coactive_sim's user protocols, feedback.h): kPaper clicks or pushes whatever looks
  /// better by any margin; kJnd only what looks better by the just-noticeable difference (0.10 on s*), confirmed by a
  /// second look beside the top, for re-rank clicks, pushes and corrections alike.
  sim::UserProtocol protocol = sim::UserProtocol::kPaper;
  std::uint32_t seed = 1;
};

/// How good the shown ranking is by the person's true (noise-free) s*.
struct RankingQuality {
  int top_label = 0;        ///< Likert 1..5 of the top trajectory
  double top_score = 0.0;   ///< s* of the top trajectory
  double best_score = 0.0;  ///< s* of the best candidate
  int best_rank = 0;        ///< 1-based rank of the best candidate (the first of equals)
  double ndcg_at_1 = 0.0;   ///< over the whole candidate set, labels from s*
  double ndcg_at_3 = 0.0;
};

struct Decision {
  enum class Kind { kSatisfied, kPrefer, kShowOthers, kCorrect, kGiveUp };
  Kind kind = Kind::kGiveUp;
  int rank = 0;              ///< kPrefer: the shown slot (2 or 3, path_rank_<rank>) that is better than the top
  std::size_t waypoint = 0;  ///< kCorrect: the waypoint the person moves (a push: the first one)
  /// kCorrect with a push: the waypoints the wrist is guided through, in order (waypoint first), to the poses they
  /// have in `corrected`; one waypoint for a push at one place.
  std::vector<std::size_t> push_waypoints;
  Trajectory corrected;  ///< kCorrect: the planner-validated trajectory the person aims for
  std::string reason;    ///< a short human-readable explanation
};
const char* decisionName(Decision::Kind kind);

/// What a zero-G push makes of `shown`: the wrist taken just before the first target's waypoint and guided through
/// every target's tool pose (scene frame) in order, the rest of the motion deformed with it (the simulated Baxter's
/// correction), or why it cannot be done. `targets` are tool-pose targets in increasing waypoint order, at least one.
using PushPreview =
    std::function<Result<Trajectory>(const Trajectory& shown, const std::vector<WaypointTarget>& targets)>;
/// A person's hand through the planner (`services`' CorrectWaypoint in `scene`): a target pushed into something or
/// out of reach moves its waypoint as far as it can go (stop_at_contact) instead of failing. `services` and `scene`
/// must outlive the returned function.
sim::WaypointCorrector handCorrector(CoactiveServices& services, const Scene& scene);
/// A zero-G push through `corrector`: the wrist taken just before the first target's waypoint, the rest of the motion
/// (to the goal) deformed through the targets. `corrector` must outlive the returned function.
PushPreview zeroGPush(const sim::WaypointCorrector& corrector);

/// Waypoints of a correction a person tries to show with one push before looking for another correction.
constexpr int kPushCandidates = 3;

class DemoUser {
 public:
  /// Fails (kInvalidArgument) for an unknown profile. `limits` lets s* judge joint limits (may be empty).
  static Result<DemoUser> create(const DemoUserSettings& settings, sim::JointLimitTable limits);

  /// True labels and nDCG of `ranked` (candidates in rank order). Requires a non-empty list.
  RankingQuality judge(const Scene& scene, const std::vector<Trajectory>& ranked) const;

  /// What the person does next on this task after `feedbacks` feedbacks, looking at `shown` (the shown paths, the top
  /// first): satisfied (perceived top at or above the profile's satisfied score), prefer the first shown lower path
  /// that looks better, else a waypoint correction
  /// through `corrector` (the planner) that moves the wrist visibly (up to kCorrectionAttempts rounds); give up
  /// when nothing better is found or after max_feedbacks_per_task. "Nothing better" asks to see other paths (the
  /// next ranks) instead when `others_available`: before the correction with browse_before_correcting, else after
  /// it found nothing.
  ///
  /// With `push` (zero-G), a hand shows the correction by holding the wrist: either over the whole stretch the
  /// correction moved (guided through each of its visibly moved target waypoints' corrected poses in order) or at one
  /// place (each of the up to kPushCandidates waypoints it moved most). The person asks `push` what each makes of the
  /// rest of the motion and gives the one that looks best, if it looks better than the top (perceived s*, as the
  /// correction simulator judges; under kJnd by the JND, and again at a second look); Decision::corrected is then
  /// that push's result and Decision::push_waypoints its waypoints.
  Decision decide(const Scene& scene, const std::vector<Trajectory>& shown, int feedbacks,
                  const sim::WaypointCorrector& corrector, const PushPreview* push = nullptr,
                  bool others_available = false);

  const DemoUserSettings& settings() const { return settings_; }
  const sim::SimulatedExpert& expert() const { return expert_; }

 private:
  DemoUser(const DemoUserSettings& settings, sim::SimulatedExpert expert);

  DemoUserSettings settings_;
  sim::SimulatedExpert expert_;
  sim::RerankSimulator rerank_;
  sim::CorrectionSimulator correction_;
  std::mt19937 rng_;

  /// The push (waypoint and result) that shows `correction` best, if one looks better than the top.
  bool choosePush(const Scene& scene, const Trajectory& top, const sim::CorrectionResponse& correction,
                  const PushPreview& push, Decision* decision);
  /// s* as the person perceives it (judgement noise).
  double perceived(const Scene& scene, const Trajectory& trajectory);
};

/// A correction a person can show moves the wrist (tool) at least this far at the corrected waypoint.
constexpr double kVisibleTranslation = 0.01;  ///< m
constexpr double kVisibleRotation = 0.05;     ///< rad
/// Rounds of the correction simulator before the person concludes no visible correction is better.
constexpr int kCorrectionAttempts = 3;
/// True when `to` differs from `from` by kVisibleTranslation or kVisibleRotation.
bool visiblyMoved(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to);

/// Index of the waypoint in `candidates` (e.g. the shown 6-DoF markers) nearest to `waypoint`; `waypoint` itself
/// when `candidates` is empty.
std::size_t nearestWaypoint(const std::vector<std::size_t>& candidates, std::size_t waypoint);

/// The wrench a person applies to pull the wrist towards `target`: a spring (force_gain N/m, torque_gain N m/rad)
/// capped at max_force / max_torque. Base frame. Returns force (head) and torque (tail).
Eigen::Matrix<double, 6, 1> guidingWrench(const Eigen::Isometry3d& wrist, const Eigen::Isometry3d& target,
                                          double force_gain, double torque_gain, double max_force, double max_torque);

}  // namespace demo
}  // namespace coactive
