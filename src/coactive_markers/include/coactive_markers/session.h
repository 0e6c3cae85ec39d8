#pragma once
// The interaction session behind the marker display: one task's candidate set, its current ranking, the pending
// waypoint correction, and the feedback the person gives. ROS-free; it talks to the planner and the learner only
// through the CoactiveServices interface (the ROS glue implements it with service clients, tests with fakes).
//
// Threading: not thread-safe. The marker server calls it from its single spinning thread only.
// Failure: every method returns a Status; on failure the session's visible state (ranking, correction) is what it
// was before the call, except that a feedback the learner accepted stays accepted even when the re-rank after it
// fails (the status then says so).

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coactive_markers/display.h"
#include "coactive_planner/scene.h"
#include "coactive_planner/status.h"
#include "coactive_planner/trajectory.h"

namespace coactive {
namespace markers {

/// Mirrors coactive_msgs/SubmitFeedback's type constants.
enum class FeedbackType : std::uint8_t { kRerank = 0, kZeroG = 1, kInteractive = 2 };
const char* feedbackTypeName(FeedbackType type);

struct SamplingSettings {
  std::uint32_t count = 60;  ///< candidates per task
  std::uint32_t seed = 1;
  double time_budget = 0.0;         ///< s; 0 lets the planner choose
  std::uint32_t num_waypoints = 0;  ///< 0 lets the planner choose (30)
};

struct Ranking {
  std::vector<std::size_t> order;  ///< indices into the candidate set, best first
  std::vector<double> scores;      ///< per candidate, candidate order
  std::uint64_t weight_version = 0;
};

/// The planner and learner calls the session needs (SPEC 3.1). Implementations report failure in the Result.
class CoactiveServices {
 public:
  virtual ~CoactiveServices() = default;
  virtual Result<std::vector<Trajectory>> sampleTrajectories(const Scene& scene, const SamplingSettings& settings) = 0;
  virtual Result<Ranking> rankTrajectories(const std::string& profile, const Scene& scene,
                                           const std::vector<Trajectory>& candidates) = 0;
  /// Returns the profile's weight version after the update.
  virtual Result<std::uint64_t> submitFeedback(const std::string& profile, const Scene& scene, const Trajectory& shown,
                                               const Trajectory& better, FeedbackType type) = 0;
  /// CorrectWaypoint with a new tool (tip link) pose; the corrected trajectory has the same waypoint count.
  virtual Result<Trajectory> correctWaypointToolPose(const Scene& scene, const Trajectory& trajectory,
                                                     std::size_t waypoint, const Eigen::Isometry3d& tool_pose) = 0;
};

struct SessionSettings {
  std::string profile = "default";
  SamplingSettings sampling;
};

class InteractionSession {
 public:
  /// `services` must outlive the session.
  InteractionSession(CoactiveServices& services, SessionSettings settings);

  /// Samples and ranks the candidates of a new task; clears any correction and the feedback count. On failure
  /// the previous task stays shown.
  Status startTask(const Scene& scene, std::uint32_t seed);
  /// Re-rank feedback: the trajectory shown at `rank` (2 .. min(3, candidates)) is better than the top one.
  /// Discards a pending correction, then re-ranks.
  Status prefer(int rank);
  /// Moves `waypoint` of the top trajectory (or of the pending correction, so corrections accumulate) so that the
  /// held object's centre lands on `object_pose`; the planner validates the result. kIndexOutOfRange for the
  /// first, the last or a missing waypoint.
  Status correctWaypoint(std::size_t waypoint, const Eigen::Isometry3d& object_pose);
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
  const Ranking& ranking() const { return ranking_; }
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

  CoactiveServices& services_;
  SessionSettings settings_;
  std::optional<Scene> scene_;
  std::vector<Trajectory> candidates_;
  Ranking ranking_;
  std::optional<Correction> correction_;
  int feedback_count_ = 0;
  int correction_serial_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace markers
}  // namespace coactive
