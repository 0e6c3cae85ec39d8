#pragma once
// CoactiveServices over ROS: the planner's and the learner's services through ros::ServiceClient (ROS glue).
// Threading: each call blocks the calling thread until the service answers; not for concurrent use.

#include <ros/ros.h>

#include <string>

#include "coactive_markers/session.h"

namespace coactive {
namespace markers {

/// Service names (relative, resolved in the node's namespace); the defaults come from the planner's and the learner's
/// name headers.
struct ServiceNames {
  std::string sample_trajectories;
  std::string correct_waypoint;
  std::string rank;
  std::string feedback;
  static ServiceNames defaults();
};

class RosServices : public CoactiveServices {
 public:
  RosServices(ros::NodeHandle nh, ServiceNames names);

  /// Waits up to `timeout` seconds for every service; the Status names the first one missing.
  Status waitForServices(double timeout);

  Result<std::vector<Trajectory>> sampleTrajectories(const Scene& scene, const SamplingSettings& settings) override;
  Result<Ranking> rankTrajectories(const std::string& profile, const Scene& scene,
                                   const std::vector<Trajectory>& candidates) override;
  Result<std::uint64_t> submitFeedback(const std::string& profile, const Scene& scene, const Trajectory& shown,
                                       const Trajectory& better, FeedbackType type) override;
  Result<Trajectory> correctWaypointToolPose(const Scene& scene, const Trajectory& trajectory, std::size_t waypoint,
                                             const Eigen::Isometry3d& tool_pose) override;

 private:
  ros::NodeHandle nh_;
  ServiceNames names_;
};

}  // namespace markers
}  // namespace coactive
