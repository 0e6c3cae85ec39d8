#pragma once
// Topic and parameter names of the interactive-marker server (relative; private ones start with "~").

namespace coactive {
namespace marker_names {

constexpr char kNodeName[] = "coactive_markers";
/// Namespace of the InteractiveMarkerServer: Rviz subscribes to <ns>/update and publishes on <ns>/feedback.
constexpr char kServerTopicNamespace[] = "coactive_markers";
constexpr char kFeedbackTopicSuffix[] = "/feedback";
constexpr char kSceneMarkersTopic[] = "scene_markers";  ///< private, latched visualization_msgs/MarkerArray
constexpr char kDisplayStateTopic[] = "display_state";  ///< private, latched coactive_msgs/DisplayState
constexpr char kHeldObjectTopic[] = "held_object";      ///< private, visualization_msgs/Marker moving with the robot
constexpr char kJointStatesTopic[] = "joint_states";    ///< global, sensor_msgs/JointState for robot_state_publisher

constexpr char kTaskFilesParam[] = "task_files";             ///< private: list of task file paths ("next task" cycles)
constexpr char kTaskFileParam[] = "task_file";               ///< private: one task file (when task_files is unset)
constexpr char kProfileParam[] = "profile";                  ///< private: learner profile, e.g. "alice@pr2"
constexpr char kNumCandidatesParam[] = "num_candidates";     ///< private: trajectories sampled per task
constexpr char kSeedParam[] = "seed";                        ///< private: sampling seed (task k uses seed + k)
constexpr char kTimeBudgetParam[] = "time_budget";           ///< private: sampling budget in seconds (0: planner's)
constexpr char kNumWaypointsParam[] = "num_waypoints";       ///< private: waypoints per trajectory (0: planner's)
constexpr char kWaypointStrideParam[] = "waypoint_stride";   ///< private: a 6-DoF marker on every n-th waypoint
constexpr char kAnimationRateParam[] = "animation_rate";     ///< private: joint_states rate in Hz (0: no animation)
constexpr char kAnimateParam[] = "animate";                  ///< private: publish joint_states (false when a robot
                                                             ///< simulator owns joint_states)
constexpr char kHeldJointsParam[] = "held_joint_positions";  ///< private: {joint: position} outside the trajectory
constexpr char kServiceTimeoutParam[] = "service_timeout";   ///< private: seconds to wait for the services at start
constexpr char kRobotDescriptionParam[] = "robot_description";  ///< global URDF, as robot_state_publisher reads it
constexpr char kRobotNamespaceParam[] = "robot_namespace";      ///< private: robot node namespace (empty: no robot)
constexpr char kRobotSpeedParam[] = "robot_speed";              ///< private: playback speed factor on the robot
/// Below the robot namespace (coactive_sim's baxter_sim_names.h names them for the simulated Baxter).
constexpr char kRobotExecuteService[] = "execute_trajectory";
constexpr char kRobotStateTopic[] = "state";
constexpr char kRobotTrajectoryTopic[] = "trajectory";

}  // namespace marker_names
}  // namespace coactive
