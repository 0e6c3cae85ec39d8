#pragma once
// The planner's and the learner's services as the rest of the stack sees them, ROS-free: the request and result
// types and one small interface. coactive_ros's RosServices implements it with ROS service clients; tests implement
// it with fakes; the marker session, the demo person, the simulated robot and the online evaluation call it.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"

namespace coactive {

/// The kinds of feedback a person gives; the values are coactive_msgs/SubmitFeedback's RERANK, ZERO_G, INTERACTIVE.
enum class FeedbackType : std::uint8_t { kRerank = 0, kZeroG = 1, kInteractive = 2 };
/// "RERANK", "ZERO_G" or "INTERACTIVE".
const char* feedbackTypeName(FeedbackType type);
/// The type of a SubmitFeedback type code; nullopt for any other value.
std::optional<FeedbackType> feedbackTypeFromCode(std::uint8_t code);

/// A SampleTrajectories request.
struct SamplingSettings {
  std::uint32_t count = 60;  ///< candidates per task
  std::uint32_t seed = 1;
  double time_budget = 0.0;         ///< s; 0 lets the planner choose
  std::uint32_t num_waypoints = 0;  ///< 0 lets the planner choose (30)
  /// Accept a PLANNING_FAILED answer that still carries trajectories (fewer than asked); else it is an error.
  bool accept_partial = true;
};

/// A RankTrajectories answer.
struct TrajectoryRanking {
  std::vector<std::size_t> order;  ///< indices into the candidate set, best first
  std::vector<double> scores;      ///< per candidate, candidate order
  std::uint64_t weight_version = 0;
};

/// A corrected waypoint: waypoint `waypoint` moves to a configuration from IK of a tool pose or given directly
/// (CorrectWaypoint's TOOL_POSE and JOINT_POSITIONS modes).
struct WaypointTarget {
  enum class Mode { kToolPose, kJointPositions };
  std::size_t waypoint = 0;
  Mode mode = Mode::kToolPose;
  Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();  ///< tip link pose in the scene frame
  Eigen::VectorXd joint_positions;                              ///< chain order

  static WaypointTarget toolPose(std::size_t waypoint, const Eigen::Isometry3d& pose);
  static WaypointTarget jointPositions(std::size_t waypoint, const Eigen::VectorXd& positions);
};

/// A CorrectWaypoint request: one or more waypoint targets satisfied together by one smooth deformation of the
/// trajectory between span_begin and span_end (both kept; 0 and 0 mean the whole trajectory, first and last
/// waypoint fixed).
struct CorrectionRequest {
  std::vector<WaypointTarget> targets;
  std::size_t span_begin = 0;
  std::size_t span_end = 0;
  double time_budget = 0.0;  ///< s for the planner's fallbacks; 0 lets the planner choose
  /// A hand stops where the arm meets something: a target whose configuration collides, is out of reach or out of
  /// the joint limits moves its waypoint as far towards it, from the shown waypoint, as stays valid and gives a valid
  /// correction (in tenths of the way; the result's message says how far). false: such a target fails the request.
  bool stop_at_contact = false;
};

/// How a correction was made: the minimum-jerk deformation over the requested span, the same over a narrower
/// span (the wide one collided), or replanned segments through the targets (every deformation collided).
enum class CorrectionMethod : std::uint8_t { kDeformed = 0, kNarrowed = 1, kReplanned = 2 };
const char* correctionMethodName(CorrectionMethod method);

/// A CorrectWaypoint answer.
struct CorrectionResult {
  Trajectory trajectory;                   ///< the corrected trajectory, same waypoint count
  std::vector<Eigen::VectorXd> positions;  ///< the configuration now at each target, request order
  CorrectionMethod method = CorrectionMethod::kDeformed;
  std::string message;                ///< what was done; says so when it had to fall back
  double smoothness_shown = 0.0;      ///< jerk norm of the shown trajectory's joint path
  double smoothness_corrected = 0.0;  ///< ... of the corrected one; at most shown + required
  double smoothness_required = 0.0;   ///< ... of the minimum-jerk deformation reaching the targets within the limits
};

/// The planner and learner calls (SPEC 3.1). Implementations report every failure in the Result; none throws.
class CoactiveServices {
 public:
  virtual ~CoactiveServices() = default;
  virtual Result<std::vector<Trajectory>> sampleTrajectories(const Scene& scene, const SamplingSettings& settings) = 0;
  virtual Result<TrajectoryRanking> rankTrajectories(const std::string& profile, const Scene& scene,
                                                     const std::vector<Trajectory>& candidates) = 0;
  /// Returns the profile's weight version after the update.
  virtual Result<std::uint64_t> submitFeedback(const std::string& profile, const Scene& scene, const Trajectory& shown,
                                               const Trajectory& better, FeedbackType type) = 0;
  /// CorrectWaypoint: `trajectory` smoothly deformed through the request's targets, validated.
  virtual Result<CorrectionResult> correctWaypoints(const Scene& scene, const Trajectory& trajectory,
                                                    const CorrectionRequest& request) = 0;
  /// ResetWeights; returns the new version (kUnknownProfile for a profile that never learned).
  virtual Result<std::uint64_t> resetWeights(const std::string& profile) = 0;
  /// GetKeptCorrections: the corrections the profile made in this scene that the learner accepted, newest first.
  virtual Result<std::vector<Trajectory>> keptCorrections(const std::string& profile, const Scene& scene) = 0;
  /// ProposeTrajectories (proposer_node; optional): `seeds` improved under the profile's learned score, those that
  /// improved only (possibly none). `held` is empty or has one list per seed: waypoints of that seed that stay as
  /// they are. A stack without a proposer answers kInvalidArgument, as this default does.
  virtual Result<std::vector<Trajectory>> proposeTrajectories(const std::string& profile, const Scene& scene,
                                                              const std::vector<Trajectory>& seeds,
                                                              const std::vector<std::vector<std::size_t>>& held,
                                                              std::uint32_t seed) {
    (void)profile, (void)scene, (void)seeds, (void)held, (void)seed;
    return Status::error(StatusCode::kInvalidArgument, "no proposer is configured");
  }
};

}  // namespace coactive
