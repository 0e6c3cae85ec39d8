// baxter_sim node: the simulated Baxter arm with zero-G wrist (see baxter_sim_ros.h).
#include "coactive_sim/baxter_sim_names.h"
#include "coactive_sim/baxter_sim_ros.h"

int main(int argc, char** argv) {
  using namespace coactive::sim;
  ros::init(argc, argv, coactive::baxter_sim_names::kNodeName);
  ros::NodeHandle nh, private_nh("~");
  auto settings = loadBaxterSimSettings(private_nh);
  auto node = settings.ok() ? BaxterSimRos::create(nh, private_nh, settings.value())
                            : coactive::Result<std::unique_ptr<BaxterSimRos>>(settings.status());
  if (!node.ok()) {
    ROS_FATAL_NAMED("coactive.sim.baxter", "%s", node.status().toString().c_str());
    return 1;
  }
  ros::spin();
  return 0;
}
