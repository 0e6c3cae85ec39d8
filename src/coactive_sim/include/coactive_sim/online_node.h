#pragma once
// Parameters and body of eval_online_node (ROS glue): which tasks, seeds and rounds, where the results go.
//
// Private parameters (all optional; a wrong type or range stops the node naming the key):
//   ~repo      string  repository root (task files, config/robots.yaml); default: two levels above the package
//   ~tasks     string  comma-separated task ids, e.g. "grocery/g04_cup_checkout_a" (default: that one)
//   ~seeds     int     1..100 run seeds 1..N (default 2)
//   ~rounds    int     1..100 feedback rounds per session (default 20)
//   ~count     int     1..1000 candidates per task (default: the offline default of the task's setting)
//   ~profile   string  learner profile to train (default "eval_online"; reset before every session)
//   ~out       string  CSV of every evaluated ranking (default "" = none)
// Thread safety: runs on the calling thread.

#include <ros/ros.h>

namespace coactive {
namespace sim {

/// Reads the parameters, runs runOnline() and writes ~out; returns the process exit code (0 on success).
int runOnlineNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

}  // namespace sim
}  // namespace coactive
