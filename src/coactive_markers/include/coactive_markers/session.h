#pragma once
// The interaction session behind the marker display: one task's candidate set, its current ranking, the pending
// waypoint correction, and the feedback the person gives. ROS-free; it talks to the planner and the learner only
// through the CoactiveServices interface (coactive_core/services.h; coactive_ros implements it with service clients,
// tests with fakes).
//
// Threading: not thread-safe. The marker server calls it from its single spinning thread only.
// Failure: every method returns a Status; on failure the session's visible state (ranking, correction) is what it
// was before the call, except that a feedback the learner accepted stays accepted even when the re-rank after it
// fails (the status then says so).

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/services.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_markers/display.h"

namespace coactive {
namespace markers {

/// Paths on show at a time (path_rank_1 .. path_rank_3).
constexpr std::size_t kShownPaths = 3;
/// A zero-G push's waypoints that a refinement of it holds: those it moved at least this share as far as the one it
/// moved farthest (a push held over a stretch moves the stretch about equally; its smooth tails move less).
constexpr double kHeldShareOfFarthest = 0.5;

struct SessionSettings {
  std::string profile = "default";
  SamplingSettings sampling;
  /// Planning for the learned preferences: after every feedback (and at the start of a task the profile has
  /// learned for) the best `propose_seeds` candidates that are neither proposals nor the person's corrections go to
  /// proposer_node; the improved ones replace the earlier proposals in the candidate set and everything is re-ranked.
  /// A seed whose proposal was the top when the person gave feedback (clicked past it or corrected it) is not sent
  /// again during the visit: optimised under the updated weights it would come back on top however often the
  /// person said it is worse. Right after a correction, the one seed is that correction instead, with the waypoints
  /// the person moved held (the dragged ones; for a zero-G push, those it moved at least kHeldShareOfFarthest as far
  /// as the waypoint it moved farthest): the learned score has then learned from one correction, and a proposal
  /// optimised from elsewhere can outscore the person's motion while being what they pushed the arm away from.
  /// After any other feedback the robot's own candidates seed again.
  /// 0: no proposals (and no proposer is needed).
  int propose_seeds = 0;
  /// false: the person's corrections never seed proposals, the robot's own candidates always do (the behaviour
  /// before corrections were refined; kept to reproduce earlier runs).
  bool refine_corrections = true;
};

class InteractionSession {
 public:
  /// `services` must outlive the session.
  InteractionSession(CoactiveServices& services, SessionSettings settings);

  /// Samples the candidates of a new task, adds the corrections the profile made on it before and the learner kept
  /// (GetKeptCorrections; those of another waypoint count are left out, and an unavailable list only notes so in
  /// the status), and ranks them all; clears any correction and the feedback count. On failure the previous task
  /// stays shown.
  Status startTask(const Scene& scene, std::uint32_t seed);
  /// Re-rank feedback: the trajectory at `rank` (1-based, one of shownRanks() other than the top) is better than the
  /// top one. Discards a pending correction, then re-ranks (which shows the first page again).
  Status prefer(int rank);
  /// "Show other paths": the two lower shown paths move on to the next ranks (4-5, then 6-7, ...) beside the top, so
  /// a person who finds nothing better among the shown ones can look further down the ranking. kIndexOutOfRange
  /// when every candidate was shown. A new ranking (any feedback, a new task) shows ranks 1-3 again.
  Status showOtherPaths();
  bool hasOtherPaths() const;
  /// The 1-based ranks on show (path_rank_1 .. path_rank_3): the top, then 2-3 or the page showOtherPaths() moved to.
  std::vector<std::size_t> shownRanks() const;
  /// The shown trajectories, in the order of shownRanks().
  std::vector<const Trajectory*> shown() const;
  /// Moves `waypoint` so that the held object's centre lands on `object_pose`, together with every waypoint moved
  /// before in the pending correction (drags accumulate; a waypoint dragged again gets its new pose): the planner
  /// deforms the top trajectory smoothly through all of them and validates it. The preview is dropped.
  /// kIndexOutOfRange for the first, the last or a missing waypoint.
  Status correctWaypoint(std::size_t waypoint, const Eigen::Isometry3d& object_pose);
  /// The same without committing: the deformed path while a marker is being dragged (shown live). On failure the
  /// previous preview stays.
  Status previewWaypoint(std::size_t waypoint, const Eigen::Isometry3d& object_pose);
  /// The live deformation of the drag in progress, if any.
  const std::optional<Correction>& preview() const { return preview_; }
  /// Interactive feedback: the pending correction is better than the top trajectory. The corrected trajectory
  /// joins the candidate set, then everything is re-ranked.
  Status submitCorrection();
  /// Drops the pending correction (no feedback). False when there was none.
  bool discardCorrection();
  /// A correction made elsewhere and already accepted by the learner (zero-G on the robot): `better` joins the
  /// candidate set (its id made unique), the feedback counts, a pending correction is dropped, and everything is
  /// re-ranked.
  Status addExternalCorrection(Trajectory better);

  bool hasTask() const { return scene_.has_value(); }
  const Scene& scene() const { return *scene_; }
  const std::vector<Trajectory>& candidates() const { return candidates_; }
  /// Ids of the candidates that are corrections kept from earlier visits of the task.
  const std::vector<std::string>& keptIds() const { return kept_ids_; }
  /// Ids of the candidates proposer_node made for the learned preferences (the latest proposals only).
  const std::vector<std::string>& proposedIds() const { return proposed_ids_; }
  const TrajectoryRanking& ranking() const { return ranking_; }
  /// The k best candidates in rank order (fewer when the set is smaller).
  std::vector<const Trajectory*> top(std::size_t k) const;
  const Trajectory* topTrajectory() const;
  const std::optional<Correction>& correction() const { return correction_; }
  /// Feedbacks the learner accepted for the current task.
  int feedbackCount() const { return feedback_count_; }
  /// Increments whenever anything visible changes (for redraws).
  std::uint64_t revision() const { return revision_; }
  const SessionSettings& settings() const { return settings_; }

 private:
  Status rerank();
  /// With propose_seeds: proposals for the seeds (SessionSettings::propose_seeds) join the set and it is re-ranked;
  /// returns a note for the status message (what was proposed, or why nothing). A failure leaves the ranking as it
  /// was.
  std::string proposeAndRerank();
  /// The seeds of the next proposals and, for each, the waypoints that stay (SessionSettings::propose_seeds).
  void proposalSeeds(std::vector<Trajectory>* seeds, std::vector<std::vector<std::size_t>>* held) const;
  /// The interior waypoints of `better` whose held object moved from the top's at least kHeldShareOfFarthest as far
  /// as at the waypoint it moved farthest (none when none moved): where a zero-G push held the wrist.
  std::vector<std::size_t> movedMost(const Trajectory& better) const;
  /// When the top shown is a proposal, its seed seeds no further proposal this visit (the person passed it over).
  void passOverShownProposal();
  /// The id among `seeds` that `proposal_id` was proposed from ("" when none).
  static std::string proposalSeed(const std::vector<Trajectory>& seeds, const std::string& proposal_id);
  /// After a feedback the learner accepted as `version`: counts it, drops any correction, re-ranks.
  Status afterFeedback(std::uint64_t version, const std::string& kind);
  /// Appends the kept corrections of `scene` to `candidates`; returns a note for the status message.
  std::string addKeptCorrections(const Scene& scene, std::vector<Trajectory>* candidates);
  /// `base`, or base_2, base_3, ... : an id no candidate has.
  static std::string uniqueId(const std::vector<Trajectory>& candidates, const std::string& base);

  CoactiveServices& services_;
  SessionSettings settings_;
  std::optional<Scene> scene_;
  std::vector<Trajectory> candidates_;
  std::vector<std::string> kept_ids_;
  std::vector<std::string> proposed_ids_;
  std::map<std::string, std::string> proposal_seeds_;  ///< proposal id -> the id of the seed it was proposed from
  std::vector<std::string> passed_over_seeds_;         ///< seeds whose proposal was on top when feedback came
  std::vector<std::string> corrected_ids_;             ///< the corrections made during this visit of the task
  /// The last feedback's correction, not yet refined: its id and the waypoints its refinement keeps.
  struct Refinement {
    std::string id;
    std::vector<std::size_t> held;
  };
  std::optional<Refinement> to_refine_;
  TrajectoryRanking ranking_;
  /// The correction of the top trajectory through `targets` (kIndexOutOfRange, planner errors).
  Result<Correction> deform(std::vector<WaypointTarget> targets, std::vector<std::size_t> moved) const;
  /// The pending targets with `waypoint` moved to `object_pose` (added, or replacing its earlier target).
  Result<Correction> withTarget(std::size_t waypoint, const Eigen::Isometry3d& object_pose);

  std::optional<Correction> correction_;
  std::optional<Correction> preview_;
  int feedback_count_ = 0;
  std::size_t page_ = 0;  ///< showOtherPaths() pages of the current ranking
  /// The first lower rank shown on `page` (2 on page 0, then kShownPaths - 1 further per page).
  static std::size_t pageStart(std::size_t page) { return 2 + (kShownPaths - 1) * page; }
  int correction_serial_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace markers
}  // namespace coactive
