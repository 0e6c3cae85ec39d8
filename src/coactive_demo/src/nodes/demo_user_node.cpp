// demo_user node: a simulated person driving the marker server (and the simulated Baxter) until satisfied.
#include "coactive_demo/demo_user_ros.h"
#include "coactive_planner/robot_model.h"

int main(int argc, char** argv) {
  using namespace coactive::demo;
  ros::init(argc, argv, "demo_user");
  ros::NodeHandle nh, private_nh("~");
  auto settings = loadDemoUserSettings(private_nh);
  auto user = settings.ok() ? DemoUser::create(settings->user, jointLimitsFromParams(nh, private_nh))
                            : coactive::Result<DemoUser>(settings.status());
  const coactive::Status status = user.ok() ? DemoUserRos(nh, settings.value(), user.value()).run() : user.status();
  if (!status.ok()) ROS_FATAL_NAMED("coactive.demo.user", "%s", status.toString().c_str());
  return status.ok() ? 0 : 1;
}
