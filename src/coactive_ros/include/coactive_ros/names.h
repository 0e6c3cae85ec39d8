#pragma once
// The interface names of the coactive nodes: node names and the services and topics other nodes use (relative
// names; a node advertises its services and private topics on its private handle, so with the default node names
// they are /coactive_planner/sample_trajectories etc.). Each node package's names.h adds its private parameters.

namespace coactive {

namespace planner_names {
constexpr char kNodeName[] = "coactive_planner";
constexpr char kSampleTrajectoriesService[] = "sample_trajectories";  ///< coactive_msgs/SampleTrajectories
constexpr char kCompleteTrajectoryService[] = "complete_trajectory";  ///< coactive_msgs/CompleteTrajectory
constexpr char kCorrectWaypointService[] = "correct_waypoint";        ///< coactive_msgs/CorrectWaypoint
}  // namespace planner_names

namespace learner_names {
constexpr char kNodeName[] = "coactive_learner";
constexpr char kRankService[] = "rank";                                ///< coactive_msgs/RankTrajectories
constexpr char kFeedbackService[] = "feedback";                        ///< coactive_msgs/SubmitFeedback
constexpr char kGetWeightsService[] = "get_weights";                   ///< coactive_msgs/GetWeights
constexpr char kSetWeightsService[] = "set_weights";                   ///< coactive_msgs/SetWeights
constexpr char kResetWeightsService[] = "reset_weights";               ///< coactive_msgs/ResetWeights
constexpr char kRollbackWeightsService[] = "rollback_weights";         ///< coactive_msgs/RollbackWeights
constexpr char kGetKeptCorrectionsService[] = "get_kept_corrections";  ///< coactive_msgs/GetKeptCorrections
}  // namespace learner_names

namespace marker_names {
constexpr char kNodeName[] = "coactive_markers";
/// Namespace of the InteractiveMarkerServer: Rviz subscribes to <ns>/update and publishes on <ns>/feedback.
constexpr char kServerTopicNamespace[] = "coactive_markers";
constexpr char kFeedbackTopicSuffix[] = "/feedback";
constexpr char kSceneMarkersTopic[] = "scene_markers";  ///< private, latched visualization_msgs/MarkerArray
constexpr char kDisplayStateTopic[] = "display_state";  ///< private, latched coactive_msgs/DisplayState
constexpr char kHeldObjectTopic[] = "held_object";      ///< private, visualization_msgs/Marker moving with the robot
constexpr char kSetSceneService[] = "set_scene";        ///< private, coactive_msgs/SetScene: show a run-time scene
}  // namespace marker_names

namespace proposer_names {
constexpr char kNodeName[] = "coactive_proposer";
constexpr char kProposeService[] = "propose";  ///< coactive_msgs/ProposeTrajectories
}  // namespace proposer_names

/// A robot that executes trajectories for the stack (the simulated Baxter), below its namespace.
namespace robot_names {
constexpr char kExecuteService[] = "execute_trajectory";  ///< coactive_msgs/ExecuteTrajectory
constexpr char kStateTopic[] = "state";                   ///< latched coactive_msgs/ExecutionState
constexpr char kTrajectoryTopic[] = "trajectory";         ///< latched coactive_msgs/Trajectory being played (for Rviz)
}  // namespace robot_names

}  // namespace coactive
