#pragma once
// Topic, service and parameter names of the simulated Baxter node (relative; private ones start with "~").

#include "coactive_ros/names.h"

namespace coactive {
namespace baxter_sim_names {

constexpr char kNodeName[] = "baxter_sim";
// Its ~state and ~trajectory topics are named as coactive_ros/names.h's robot_names (the stack's robot interface,
// execute_trajectory, is executor_node's).
constexpr char kGraspTopic[] = "grasp";               ///< private, std_msgs/Bool: true while the wrist is held
constexpr char kWrenchTopic[] = "wrist_wrench";       ///< private, geometry_msgs/WrenchStamped at the wrist
constexpr char kWristTargetTopic[] = "wrist_target";  ///< private, geometry_msgs/PoseStamped wrist target
constexpr char kCuffServerNamespace[] = "cuff";       ///< private InteractiveMarkerServer namespace (~cuff/update)
constexpr char kJointStatesTopic[] = "joint_states";  ///< global, sensor_msgs/JointState (every movable joint)
constexpr char kCuffHeldTopic[] = "cuff_held";        ///< private, latched std_msgs/Bool: the wrist is held

constexpr char kRobotDescriptionParam[] = "robot_description";  ///< global URDF
constexpr char kBaseLinkParam[] = "base_link";                  ///< private, required
constexpr char kTipLinkParam[] = "tip_link";                    ///< private, required
constexpr char kRateParam[] = "rate";                           ///< private, Hz of simulation and joint_states
constexpr char kWrenchTimeoutParam[] = "wrench_timeout";        ///< private, s a wrench acts after its message
constexpr char kInitialPositionsParam[] = "initial_positions";  ///< private, chain configuration before any request
constexpr char kHeldJointsParam[] = "held_joint_positions";     ///< private, {joint: position} outside the chain
constexpr char kForceAdmittanceParam[] = "force_admittance";    ///< private, m/s per N
constexpr char kTorqueAdmittanceParam[] = "torque_admittance";  ///< private, rad/s per N m
constexpr char kDampingParam[] = "damping";                     ///< private, pseudo-inverse damping
/// private, the FollowJointTrajectory action to serve (empty: none); robot.launch sets the robot config's
/// executor/action, the real Baxter's /robot/limb/right/follow_joint_trajectory
constexpr char kActionParam[] = "action";

}  // namespace baxter_sim_names
}  // namespace coactive
