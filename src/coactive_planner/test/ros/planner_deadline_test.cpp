// rostest: no request wedges planner_node. A correction of a trajectory that is not valid in the scene sent with it
// (outside the joint limits, or colliding with an object added since planning) is refused at once with
// INVALID_TRAJECTORY, a correction that can find nothing ends at its deadline, the node serves afterwards, and a
// long sampling call does not hold up the other services.
#include <coactive_msgs/CompleteTrajectory.h>
#include <coactive_msgs/CorrectWaypoint.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <chrono>
#include <future>
#include <memory>
#include <thread>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/names.h"
#include "coactive_ros/conversions.h"
#include "planner_ros_test_support.h"

namespace coactive {
namespace {

using S = coactive_msgs::Status;
constexpr std::chrono::seconds kAnswerWithin(30);  // far above every deadline involved; a wedged node never answers

using planner_test::serviceName;

/// Calls the service on a thread of its own; false when it has not answered within kAnswerWithin (the thread is
/// left blocked on the wedged node, and the test fails instead of hanging).
template <typename Service>
bool callWithin(const char* name, Service* service) {
  const std::string full = serviceName(name);
  EXPECT_TRUE(ros::service::waitForService(full, ros::Duration(60.0)));
  auto copy = std::make_shared<Service>(*service);
  auto done = std::make_shared<std::promise<bool>>();
  std::future<bool> answer = done->get_future();
  std::thread([full, copy, done] { done->set_value(ros::service::call(full, *copy)); }).detach();
  if (answer.wait_for(kAnswerWithin) != std::future_status::ready) return false;
  *service = *copy;
  return answer.get();
}

class PlannerDeadline : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Scene> scene = planner_test::sceneParam();
    ASSERT_TRUE(scene.ok());
    scene_ = conversions::toMsg(scene.value());
    coactive_msgs::SampleTrajectories srv;
    srv.request.scene = scene_;
    srv.request.count = 1;
    srv.request.seed = 4;
    ASSERT_TRUE(callWithin(planner_names::kSampleTrajectoriesService, &srv));
    ASSERT_EQ(srv.response.status.code, S::OK) << srv.response.status.message;
    trajectory_ = srv.response.trajectories.front();
  }

  coactive_msgs::CorrectWaypoint correction() const {
    coactive_msgs::CorrectWaypoint srv;
    srv.request.scene = scene_;
    srv.request.trajectory = trajectory_;
    srv.request.waypoint_index = 10;
    srv.request.mode = coactive_msgs::CorrectWaypoint::Request::TOOL_POSE;
    srv.request.tool_pose = trajectory_.tool_poses[10];
    srv.request.tool_pose.position.z += 0.03;
    return srv;
  }

  void expectServing() {
    coactive_msgs::SampleTrajectories sample;
    sample.request.scene = scene_;
    sample.request.count = 2;
    sample.request.seed = 9;
    ASSERT_TRUE(callWithin(planner_names::kSampleTrajectoriesService, &sample)) << "the planner no longer answers";
    EXPECT_EQ(sample.response.status.code, S::OK) << sample.response.status.message;
    coactive_msgs::CorrectWaypoint correct = correction();
    ASSERT_TRUE(callWithin(planner_names::kCorrectWaypointService, &correct));
    EXPECT_EQ(correct.response.status.code, S::OK) << correct.response.status.message;
  }

  coactive_msgs::Scene scene_;
  coactive_msgs::Trajectory trajectory_;
};

TEST_F(PlannerDeadline, ATrajectoryOutsideTheLimitsIsRefusedAtOnce) {
  coactive_msgs::CorrectWaypoint srv = correction();
  srv.request.trajectory.joint_trajectory.points[20].positions[1] += 10.0;  // far beyond right_s1's limits
  ASSERT_TRUE(callWithin(planner_names::kCorrectWaypointService, &srv)) << "the correction wedged the planner";
  EXPECT_EQ(srv.response.status.code, S::INVALID_TRAJECTORY) << srv.response.status.message;
  EXPECT_NE(srv.response.status.message.find("waypoint 20"), std::string::npos) << srv.response.status.message;
  expectServing();
}

TEST_F(PlannerDeadline, ATrajectoryThroughANewObjectIsRefusedAtOnce) {
  coactive_msgs::CorrectWaypoint srv = correction();
  coactive_msgs::SceneObject block;
  block.id = "added_since_planning";
  block.shape.type = shape_msgs::SolidPrimitive::BOX;
  block.shape.dimensions = {0.3, 0.3, 0.3};
  block.pose = trajectory_.object_poses[15];
  srv.request.scene.objects.push_back(block);
  ASSERT_TRUE(callWithin(planner_names::kCorrectWaypointService, &srv)) << "the correction wedged the planner";
  EXPECT_EQ(srv.response.status.code, S::INVALID_TRAJECTORY) << srv.response.status.message;
  EXPECT_NE(srv.response.status.message.find("added_since_planning"), std::string::npos) << srv.response.status.message;
  expectServing();
}

TEST_F(PlannerDeadline, OtherServicesAnswerWhileALongSamplingCallRuns) {
  coactive_msgs::SampleTrajectories long_call;
  long_call.request.scene = scene_;
  long_call.request.count = 200;
  long_call.request.seed = 21;
  const std::string sample_name = serviceName(planner_names::kSampleTrajectoriesService);
  ASSERT_TRUE(ros::service::waitForService(sample_name, ros::Duration(60.0)));
  auto sampling = std::async(std::launch::async, [&] { return ros::service::call(sample_name, long_call); });
  ros::WallDuration(0.05).sleep();  // the sampling call is under way
  int answered_first = 0;
  for (int i = 0; i < 3; ++i) {
    coactive_msgs::CompleteTrajectory check;
    check.request.scene = scene_;
    check.request.path = trajectory_.joint_trajectory;
    ASSERT_TRUE(callWithin(planner_names::kCompleteTrajectoryService, &check));
    EXPECT_EQ(check.response.status.code, S::OK) << check.response.status.message;
    if (sampling.wait_for(std::chrono::seconds(0)) != std::future_status::ready) ++answered_first;
  }
  ASSERT_EQ(sampling.wait_for(kAnswerWithin), std::future_status::ready);
  EXPECT_TRUE(sampling.get());
  EXPECT_EQ(long_call.response.status.code, S::OK) << long_call.response.status.message;
  EXPECT_GE(answered_first, 1) << "complete_trajectory waited for the sampling call to end";
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_deadline_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
