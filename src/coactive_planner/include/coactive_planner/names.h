#pragma once
// Parameter names of the planner node (relative; private ones start with "~"). The node and service names are in
// coactive_ros/names.h.

#include "coactive_ros/names.h"

namespace coactive {
namespace planner_names {

constexpr char kRobotDescriptionParam[] = "robot_description";  ///< global, as robot_state_publisher reads it
constexpr char kBaseLinkParam[] = "base_link";                  ///< private, string, required: chain base
constexpr char kTipLinkParam[] = "tip_link";                    ///< private, string, required: chain tip (tool)

// Optional private parameters, checked at start (a wrong type or range stops the node naming the key).
constexpr char kMaxCountParam[] = "max_count";                     ///< int >= 1: trajectories per request (200)
constexpr char kMaxObjectsParam[] = "max_objects";                 ///< int >= 0: scene objects per request (100)
constexpr char kMaxWaypointsParam[] = "max_waypoints";             ///< int >= 2: waypoints per path (1000)
constexpr char kDefaultTimeBudgetParam[] = "default_time_budget";  ///< double > 0, s: budget when a request gives 0
constexpr char kMaxTimeBudgetParam[] = "max_time_budget";          ///< double > 0, s: larger budgets are clamped (120)
constexpr char kThreadsParam[] = "threads";                        ///< int 1..64: sampler worker threads (2)
constexpr char kServiceThreadsParam[] = "service_threads";  ///< int 1..64: threads serving calls concurrently (4)
constexpr char kCorrectTimeBudgetParam[] = "correct_time_budget";  ///< double > 0, s: deadline of a correction (5)
constexpr char kMaxRequestBytesParam[] = "max_request_bytes";      ///< int >= 1024: bytes of a request before decoding
constexpr char kNumWaypointsParam[] = "num_waypoints";             ///< int >= 2: default waypoints per trajectory (30)
/// dict {joint name: position}: joints outside the chain (e.g. Baxter's left arm), which fix the static obstacles.
constexpr char kOtherJointPositionsParam[] = "other_joint_positions";
/// string: a robot config file read with loadRobotConfig (e.g. urdf/baxter_config.yaml), on top of the robot_config
/// parameters; empty: none. Without either, every joint gets kDefaultAccelerationPerVelocity times its velocity.
constexpr char kLimitsFileParam[] = "limits_file";
/// Global namespace of the robot config (readRobotConfig): acceleration_limits, velocity_limits,
/// other_joint_positions, arm_links, rviz_fixed_frame.
constexpr char kRobotConfigNamespace[] = "robot_config";
/// bool (false): a collision mesh that cannot be loaded is left out with a warning instead of stopping the node.
constexpr char kDropUnloadableMeshesParam[] = "drop_unloadable_meshes";

}  // namespace planner_names
}  // namespace coactive
