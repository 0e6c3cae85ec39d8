// eval_online_node: the evaluation's online mode (a few tasks through planner_node and learner_node).
#include <ros/ros.h>

#include "coactive_sim/online_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "coactive_eval_online");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  return coactive::sim::runOnlineNode(nh, pnh);
}
