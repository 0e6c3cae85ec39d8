// coactive_markers node: the interactive-marker interface (see marker_server.h).
#include "coactive_markers/marker_server.h"
#include "coactive_markers/names.h"
#include "coactive_ros/service_client.h"

int main(int argc, char** argv) {
  using namespace coactive::markers;
  ros::init(argc, argv, coactive::marker_names::kNodeName);
  ros::NodeHandle nh, private_nh("~");
  auto settings = loadMarkerServerSettings(private_nh);
  coactive::RosServices services(nh);
  const coactive::Status ready =
      settings.ok() ? services.waitForServices(settings->service_timeout) : settings.status();
  if (!ready.ok()) {
    ROS_FATAL_NAMED("coactive.markers.server", "%s", ready.message.c_str());
    return 1;
  }
  MarkerServer server(nh, private_nh, settings.value(), services);
  if (!server.loadTaskFrom(0).ok()) return 1;
  ros::spin();
  return 0;
}
