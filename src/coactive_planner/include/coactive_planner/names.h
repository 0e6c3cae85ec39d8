#pragma once
// Topic, service and parameter names of the planner node (relative; private ones start with "~").

namespace coactive {
namespace planner_names {

constexpr char kNodeName[] = "coactive_planner";
constexpr char kSampleTrajectoriesService[] = "sample_trajectories";  ///< advertised on the private handle
constexpr char kCompleteTrajectoryService[] = "complete_trajectory";
constexpr char kCorrectWaypointService[] = "correct_waypoint";

constexpr char kRobotDescriptionParam[] = "robot_description";  ///< global, as robot_state_publisher reads it
constexpr char kBaseLinkParam[] = "base_link";                  ///< private
constexpr char kTipLinkParam[] = "tip_link";                    ///< private

}  // namespace planner_names
}  // namespace coactive
