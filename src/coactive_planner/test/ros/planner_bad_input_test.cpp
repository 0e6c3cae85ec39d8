// rostest: planner_node refuses every kind of bad request with its own status and a message naming the fault,
// stays up, and answers a good request afterwards.
#include <coactive_msgs/CompleteTrajectory.h>
#include <coactive_msgs/CorrectWaypoint.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <functional>
#include <limits>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/names.h"
#include "coactive_planner/robot_model.h"
#include "coactive_ros/conversions.h"
#include "planner_ros_test_support.h"

namespace coactive {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <typename Service>
void call(const char* name, Service& service) {
  ASSERT_TRUE(planner_test::callService(name, service)) << "the node must answer, not fail the call";
}

class PlannerBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Scene> scene = planner_test::sceneParam();
    ASSERT_TRUE(scene.ok());
    scene_ = conversions::toMsg(scene.value());
    std::string urdf;
    ASSERT_TRUE(ros::param::get("/robot_description", urdf));
    Result<RobotModel> model = RobotModel::fromUrdf(urdf, scene_.header.frame_id, "right_gripper");
    ASSERT_TRUE(model.ok()) << model.status().toString();
    start_tool_ = model->toolPose(scene.value().start);
  }

  /// Sends a SampleTrajectories request with `edit` applied and returns its status.
  coactive_msgs::Status sample(const std::function<void(coactive_msgs::SampleTrajectories::Request&)>& edit) {
    coactive_msgs::SampleTrajectories srv;
    srv.request.scene = scene_;
    srv.request.count = 3;
    srv.request.seed = 1;
    edit(srv.request);
    call(planner_names::kSampleTrajectoriesService, srv);
    if (srv.response.status.code != coactive_msgs::Status::OK) EXPECT_TRUE(srv.response.trajectories.empty());
    return srv.response.status;
  }

  coactive_msgs::Trajectory goodTrajectory() {
    coactive_msgs::SampleTrajectories srv;
    srv.request.scene = scene_;
    srv.request.count = 1;
    srv.request.seed = 4;
    call(planner_names::kSampleTrajectoriesService, srv);
    EXPECT_EQ(srv.response.status.code, coactive_msgs::Status::OK) << srv.response.status.message;
    return srv.response.trajectories.empty() ? coactive_msgs::Trajectory() : srv.response.trajectories.front();
  }

  coactive_msgs::Scene scene_;
  Eigen::Isometry3d start_tool_ = Eigen::Isometry3d::Identity();
};

struct Case {
  const char* name;
  std::uint8_t code;
  const char* mentions;  ///< a word the message must contain
  std::function<void(coactive_msgs::SampleTrajectories::Request&)> edit;
};

TEST_F(PlannerBadInput, EveryFaultGetsItsOwnStatusAndMessage) {
  using S = coactive_msgs::Status;
  const Eigen::Vector3d gripper = start_tool_.translation();
  const std::vector<Case> cases = {
      {"NaN in the start", S::NON_FINITE, "start", [](auto& r) { r.scene.start_positions[2] = kNaN; }},
      {"wrong joint count", S::WRONG_JOINT_COUNT, "joint",
       [](auto& r) {
         r.scene.joint_names.pop_back();
         r.scene.start_positions.pop_back();
       }},
      {"start shorter than joint_names", S::WRONG_JOINT_COUNT, "start",
       [](auto& r) { r.scene.start_positions.pop_back(); }},
      {"unknown frame", S::UNKNOWN_FRAME, "odom", [](auto& r) { r.scene.header.frame_id = "odom"; }},
      {"unknown joint", S::UNKNOWN_JOINT, "head_pan", [](auto& r) { r.scene.joint_names[0] = "head_pan"; }},
      {"start in collision", S::START_IN_COLLISION, "crate",
       [gripper](auto& r) {
         coactive_msgs::SceneObject crate;
         crate.id = "crate";
         crate.shape.type = shape_msgs::SolidPrimitive::BOX;
         crate.shape.dimensions = {0.3, 0.3, 0.3};
         crate.pose.position = conversions::toPointMsg(gripper);
         crate.pose.orientation.w = 1.0;
         r.scene.objects.push_back(crate);
       }},
      {"start outside the limits", S::START_OUT_OF_LIMITS, "right_e1",
       [](auto& r) { r.scene.start_positions[3] = -1.0; }},
      {"unreachable goal", S::GOAL_UNREACHABLE, "goal", [](auto& r) { r.scene.goal_pose.position.x = 3.0; }},
      {"count zero", S::COUNT_OUT_OF_RANGE, "count", [](auto& r) { r.count = 0; }},
      {"count above the cap", S::COUNT_OUT_OF_RANGE, "60", [](auto& r) { r.count = 61; }},
      {"duplicate object ids", S::DUPLICATE_ID, "laptop", [](auto& r) { r.scene.objects[3].id = "laptop"; }},
      {"negative size", S::INVALID_SHAPE, "objects[2]", [](auto& r) { r.scene.objects[2].shape.dimensions[1] = -0.2; }},
      {"negative held-object size", S::INVALID_SHAPE, "held_object",
       [](auto& r) { r.scene.held_object.shape.dimensions[0] = -0.04; }},
      {"wrong number of dimensions", S::INVALID_SHAPE, "dimensions",
       [](auto& r) { r.scene.objects[1].shape.dimensions.push_back(1.0); }},
      {"too many objects", S::REQUEST_TOO_LARGE, "30",
       [](auto& r) {
         while (r.scene.objects.size() <= 30) {
           r.scene.objects.push_back(r.scene.objects.back());
           r.scene.objects.back().id = "copy_" + std::to_string(r.scene.objects.size());
         }
       }},
      {"non-unit quaternion", S::INVALID_ARGUMENT, "goal_pose", [](auto& r) { r.scene.goal_pose.orientation.w = 3.0; }},
      {"unknown category", S::INVALID_ARGUMENT, "category", [](auto& r) { r.scene.category = 9; }},
      {"NaN time budget", S::NON_FINITE, "time_budget", [](auto& r) { r.time_budget = kNaN; }},
      {"too many waypoints", S::REQUEST_TOO_LARGE, "num_waypoints", [](auto& r) { r.num_waypoints = 101; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const coactive_msgs::Status status = sample(c.edit);
    EXPECT_EQ(static_cast<int>(status.code), static_cast<int>(c.code)) << status.message;
    EXPECT_NE(status.message.find(c.mentions), std::string::npos) << status.message;
  }
  // The node is still up and plans.
  const coactive_msgs::Status good = sample([](auto&) {});
  EXPECT_EQ(good.code, coactive_msgs::Status::OK) << good.message;
}

TEST_F(PlannerBadInput, CompleteAndCorrectRefuseBadPathsAndTargets) {
  using S = coactive_msgs::Status;
  const coactive_msgs::Trajectory trajectory = goodTrajectory();
  ASSERT_EQ(trajectory.joint_trajectory.points.size(), 30u);

  auto complete = [&](const std::function<void(coactive_msgs::CompleteTrajectory::Request&)>& edit) {
    coactive_msgs::CompleteTrajectory srv;
    srv.request.scene = scene_;
    srv.request.path = trajectory.joint_trajectory;
    edit(srv.request);
    call(planner_names::kCompleteTrajectoryService, srv);
    return srv.response.status;
  };
  EXPECT_EQ(complete([](auto& r) { r.path.joint_names[1] = "left_s1"; }).code, S::UNKNOWN_JOINT);
  EXPECT_EQ(complete([](auto& r) { r.path.points[4].positions.pop_back(); }).code, S::WRONG_JOINT_COUNT);
  EXPECT_EQ(complete([](auto& r) { r.path.points[4].positions[0] = kNaN; }).code, S::NON_FINITE);
  EXPECT_EQ(complete([](auto& r) { r.path.points.resize(101, r.path.points.back()); }).code, S::REQUEST_TOO_LARGE);
  EXPECT_EQ(complete([](auto& r) { r.path.points.clear(); }).code, S::INVALID_ARGUMENT);
  EXPECT_EQ(complete([](auto& r) { r.scene.header.frame_id = "map"; }).code, S::UNKNOWN_FRAME);
  EXPECT_EQ(complete([](auto&) {}).code, S::OK);

  auto correct = [&](const std::function<void(coactive_msgs::CorrectWaypoint::Request&)>& edit) {
    coactive_msgs::CorrectWaypoint srv;
    srv.request.scene = scene_;
    srv.request.trajectory = trajectory;
    srv.request.waypoint_index = 10;
    srv.request.mode = coactive_msgs::CorrectWaypoint::Request::TOOL_POSE;
    srv.request.tool_pose = trajectory.tool_poses[10];
    srv.request.tool_pose.position.z += 0.03;
    edit(srv.request);
    call(planner_names::kCorrectWaypointService, srv);
    if (srv.response.status.code != S::OK) EXPECT_TRUE(srv.response.trajectory.joint_trajectory.points.empty());
    return srv.response.status;
  };
  EXPECT_EQ(correct([](auto& r) { r.waypoint_index = 29; }).code, S::INDEX_OUT_OF_RANGE);
  EXPECT_EQ(correct([](auto& r) { r.waypoint_index = 0; }).code, S::INDEX_OUT_OF_RANGE);
  EXPECT_EQ(correct([](auto& r) { r.mode = 7; }).code, S::INVALID_ARGUMENT);
  EXPECT_EQ(correct([](auto& r) { r.tool_pose.position.y = kNaN; }).code, S::NON_FINITE);
  EXPECT_EQ(correct([](auto& r) { r.tool_pose.position.x = 4.0; }).code, S::TARGET_UNREACHABLE);
  EXPECT_EQ(correct([](auto& r) { r.trajectory.object_poses.pop_back(); }).code, S::WAYPOINT_COUNT_MISMATCH);
  EXPECT_EQ(correct([](auto& r) { r.trajectory.scene_id = "grocery/other"; }).code, S::SCENE_MISMATCH);
  EXPECT_EQ(correct([](auto& r) {
              r.mode = coactive_msgs::CorrectWaypoint::Request::JOINT_POSITIONS;
              r.joint_positions = {0.1, 0.2};
            }).code,
            S::WRONG_JOINT_COUNT);
  EXPECT_EQ(correct([](auto&) {}).code, S::OK);
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_bad_input_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
