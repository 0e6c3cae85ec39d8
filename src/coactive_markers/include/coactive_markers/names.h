#pragma once
// Topic and parameter names of the interactive-marker server (relative; private ones start with "~"). The node name,
// the marker server namespace and the topics other nodes read are in coactive_ros/names.h.

#include "coactive_ros/names.h"

namespace coactive {
namespace marker_names {

constexpr char kJointStatesTopic[] = "joint_states";  ///< global, sensor_msgs/JointState for robot_state_publisher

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
constexpr char kPreviewIntervalParam[] = "preview_interval";    ///< private: s between live previews of a drag
constexpr char kProposeSeedsParam[] = "propose_seeds";  ///< private: top candidates sent to proposer_node (0: none)
/// private bool (true): after a correction, propose refinements of the person's corrections (SessionSettings)
constexpr char kRefineCorrectionsParam[] = "refine_corrections";
constexpr char kBaseLinkParam[] = "base_link";  ///< private: planning chain base, the frame ~set_scene resolves into
                                                ///< (empty: the frame of the task shown)

}  // namespace marker_names
}  // namespace coactive
