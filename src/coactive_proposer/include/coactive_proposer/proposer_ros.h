#pragma once
// proposer_node: planning for the learned preferences (coactive_msgs/ProposeTrajectories on ~propose). A request
// names a profile, a scene and seed trajectories (the marker server sends the top of its ranking, or the person's
// correction with the waypoints they moved held: `held`, Planner::propose's held_waypoints); the node reads
// the profile's latest weights from learner_node (get_weights), scores motions by w . phi with the learner's own
// features (coactive_learner FeatureExtractor, default settings as learner_node uses them) and improves each seed
// under that score with the planner core's Planner::propose (STOMP, dense validation, the planner's timing). The
// layering stays clean: the planner core owns kinematics and collision and sees only a score callback; phi and w
// stay the learner's.
//
// The node reads the same parameters as planner_node (robot_description, ~base_link, ~tip_link, the robot config),
// so both plan for the same robot, plus ~max_seeds (10), ~default_time_budget (0.45 s; at most 5 s) and
// ~iterations_per_call (0: STOMP's 10 iterations per seed; N: N shared out over a call's seeds, ProposeSettings).
// A profile without learned weights (UNKNOWN_PROFILE at the learner, or version 0) gives OK and no proposals: an
// all-zero score prefers nothing.
// Threading: one call at a time (the global queue, ros::spin), scored on that thread with the node's one
// FeatureExtractor (kept between calls: it holds scratch buffers and FFT plans).

#include <coactive_msgs/ProposeTrajectories.h>
#include <ros/ros.h>

#include <memory>

#include "coactive_learner/features.h"
#include "coactive_planner/planner.h"

namespace coactive {

struct ProposerSettings {
  int max_seeds = 10;
  double default_time_budget = 0.45;  ///< s
  int iterations_per_call = ProposeSettings().iterations_per_call;
  double max_time_budget = 5.0;  ///< s
  double learner_timeout = 5.0;  ///< s to wait for learner_node's get_weights
  std::size_t max_request_bytes = 16u << 20;
};

class ProposerRos {
 public:
  /// Advertises ~propose on `private_nh`.
  ProposerRos(ros::NodeHandle nh, ros::NodeHandle private_nh, Planner planner, ProposerSettings settings);

  bool propose(coactive_msgs::ProposeTrajectories::Request& req, coactive_msgs::ProposeTrajectories::Response& res);

 private:
  /// The request's answer (the status says why not); no exception escapes.
  Status answer(const coactive_msgs::ProposeTrajectories::Request& req,
                coactive_msgs::ProposeTrajectories::Response* res);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  Planner planner_;
  ProposerSettings settings_;
  ros::ServiceServer server_;
  ros::ServiceClient weights_client_;
  FeatureExtractor extractor_;
};

}  // namespace coactive
