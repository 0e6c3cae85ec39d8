// rostest: planner_node answers SampleTrajectories with valid trajectories, CompleteTrajectory flags a colliding path
// and a path outside the limits, CorrectWaypoint moves a waypoint to a reachable tool pose (any robot and fixture).
#include <coactive_msgs/CompleteTrajectory.h>
#include <coactive_msgs/CorrectWaypoint.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <set>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/names.h"
#include "coactive_planner/robot_model.h"
#include "coactive_ros/conversions.h"
#include "planner_ros_test_support.h"

namespace coactive {
namespace {

using planner_test::param;

template <typename Service>
bool call(const char* name, Service& service) {
  return planner_test::callService(name, service);
}

class PlannerServices : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Scene> scene = planner_test::sceneParam();
    ASSERT_TRUE(scene.ok());
    scene_ = scene.value();
    std::string urdf;
    ASSERT_TRUE(ros::param::get("/robot_description", urdf));
    RobotModelOptions options;  // the node's: meshes it cannot load are dropped only when it was told so
    ros::param::param("/coactive_planner/drop_unloadable_meshes", options.drop_unloadable_meshes, false);
    Result<RobotModel> model = RobotModel::fromUrdf(urdf, param("base_link"), param("tip_link"), options);
    ASSERT_TRUE(model.ok()) << model.status().toString();
    model_ = std::make_unique<RobotModel>(model.value());
    ros::param::param("~count", count_, 50);
  }

  coactive_msgs::SampleTrajectories sample(int count, std::uint32_t seed) {
    coactive_msgs::SampleTrajectories srv;
    srv.request.scene = conversions::toMsg(scene_);
    srv.request.count = count;
    srv.request.seed = seed;
    srv.request.time_budget = 60.0;
    EXPECT_TRUE(call(planner_names::kSampleTrajectoriesService, srv));
    return srv;
  }

  coactive_msgs::CompleteTrajectory complete(const std::vector<Eigen::VectorXd>& path) {
    coactive_msgs::CompleteTrajectory srv;
    srv.request.scene = conversions::toMsg(scene_);
    srv.request.path.joint_names = model_->jointNames();
    for (const Eigen::VectorXd& q : path) {
      trajectory_msgs::JointTrajectoryPoint point;
      point.positions.assign(q.data(), q.data() + q.size());
      srv.request.path.points.push_back(point);
    }
    EXPECT_TRUE(call(planner_names::kCompleteTrajectoryService, srv));
    return srv;
  }

  /// A CorrectWaypoint request that moves waypoint `j` of `original` to its own tool pose (edit the pose after).
  coactive_msgs::CorrectWaypoint toolPoseCorrection(const coactive_msgs::Trajectory& original, std::uint32_t j) const {
    coactive_msgs::CorrectWaypoint srv;
    srv.request.scene = conversions::toMsg(scene_);
    srv.request.trajectory = original;
    srv.request.waypoint_index = j;
    srv.request.mode = coactive_msgs::CorrectWaypoint::Request::TOOL_POSE;
    srv.request.tool_pose = original.tool_poses.at(j);
    return srv;
  }

  Scene scene_;
  std::unique_ptr<RobotModel> model_;
  int count_ = 50;
};

TEST_F(PlannerServices, SamplesValidTrajectories) {
  const coactive_msgs::SampleTrajectories srv = sample(count_, 3);
  ASSERT_EQ(srv.response.status.code, coactive_msgs::Status::OK) << srv.response.status.message;
  ASSERT_EQ(srv.response.trajectories.size(), static_cast<std::size_t>(count_));
  std::set<std::string> ids;
  for (const coactive_msgs::Trajectory& trajectory : srv.response.trajectories) {
    SCOPED_TRACE(trajectory.id);
    EXPECT_TRUE(ids.insert(trajectory.id).second);
    EXPECT_EQ(trajectory.scene_id, scene_.id);
    EXPECT_FALSE(trajectory.generator.empty());
    const std::size_t n = trajectory.joint_trajectory.points.size();
    EXPECT_EQ(n, 30u);
    EXPECT_EQ(trajectory.object_poses.size(), n);
    EXPECT_EQ(trajectory.wrist_positions.size(), n);
    EXPECT_EQ(trajectory.joint_trajectory.joint_names, model_->jointNames());
    // The planner's own validation agrees: the path is within limits and collision-free.
    coactive_msgs::CompleteTrajectory check;
    check.request.scene = conversions::toMsg(scene_);
    check.request.path = trajectory.joint_trajectory;
    ASSERT_TRUE(call(planner_names::kCompleteTrajectoryService, check));
    EXPECT_EQ(check.response.status.code, coactive_msgs::Status::OK) << check.response.status.message;
    EXPECT_EQ(check.response.first_invalid_waypoint, -1);
  }
}

TEST_F(PlannerServices, CompleteFlagsACollidingPathAndOneOutsideTheLimits) {
  const SceneObject* table = nullptr;
  for (const SceneObject& object : scene_.objects) {
    if (object.is_table) table = &object;
  }
  ASSERT_NE(table, nullptr) << "the fixture needs a table";
  // A point inside the table just below its top, under the table's centre.
  const double half_height = table->shape.verticalHalfExtent(table->pose.linear());
  Eigen::Isometry3d inside = Eigen::Isometry3d::Identity();
  inside.translation() = table->pose.translation();
  inside.translation().z() += half_height - std::min(0.05, half_height);
  std::mt19937 rng(1);
  IkSettings ik;
  ik.position_only = true;
  ik.max_attempts = 50;
  const Result<Eigen::VectorXd> sunk = model_->inverseKinematics(inside, scene_.start, rng, ik);
  ASSERT_TRUE(sunk.ok()) << "the table centre must be reachable: " << sunk.status().toString();
  const coactive_msgs::CompleteTrajectory colliding = complete({scene_.start, sunk.value()});
  EXPECT_EQ(colliding.response.status.code, coactive_msgs::Status::IN_COLLISION) << colliding.response.status.message;
  EXPECT_EQ(colliding.response.first_invalid_waypoint, 0);
  ASSERT_EQ(colliding.response.colliding_pair.size(), 2u);
  EXPECT_EQ(colliding.response.trajectory.joint_trajectory.points.size(), 2u);

  Eigen::VectorXd beyond = scene_.start;
  int joint = 0;
  while (model_->limits()[joint].continuous) ++joint;
  beyond[joint] = model_->limits()[joint].upper + 0.3;
  const coactive_msgs::CompleteTrajectory outside = complete({scene_.start, scene_.start, beyond, scene_.start});
  EXPECT_EQ(outside.response.status.code, coactive_msgs::Status::LIMITS_VIOLATED) << outside.response.status.message;
  EXPECT_EQ(outside.response.first_invalid_waypoint, 2);
  EXPECT_TRUE(outside.response.colliding_pair.empty());
  EXPECT_NE(outside.response.status.message.find(model_->jointNames()[joint]), std::string::npos);
}

TEST_F(PlannerServices, CorrectWaypointMovesItToAReachableToolPose) {
  const coactive_msgs::SampleTrajectories sampled = sample(3, 11);
  ASSERT_EQ(sampled.response.status.code, coactive_msgs::Status::OK) << sampled.response.status.message;
  const coactive_msgs::Trajectory& original = sampled.response.trajectories.at(0);
  const std::uint32_t j = 12;
  coactive_msgs::CorrectWaypoint srv = toolPoseCorrection(original, j);
  srv.request.tool_pose.position.z += 0.05;
  ASSERT_TRUE(call(planner_names::kCorrectWaypointService, srv));
  ASSERT_EQ(srv.response.status.code, coactive_msgs::Status::OK) << srv.response.status.message;
  const coactive_msgs::Trajectory& corrected = srv.response.trajectory;
  ASSERT_EQ(corrected.joint_trajectory.points.size(), original.joint_trajectory.points.size());
  const auto& reached = corrected.tool_poses.at(j).position;
  EXPECT_NEAR(reached.x, srv.request.tool_pose.position.x, 1e-3);
  EXPECT_NEAR(reached.y, srv.request.tool_pose.position.y, 1e-3);
  EXPECT_NEAR(reached.z, srv.request.tool_pose.position.z, 1e-3);
  EXPECT_EQ(corrected.joint_trajectory.points.at(j).positions, srv.response.waypoint_positions);
  EXPECT_EQ(corrected.joint_trajectory.points.front().positions, original.joint_trajectory.points.front().positions);

  coactive_msgs::CompleteTrajectory check;
  check.request.scene = conversions::toMsg(scene_);
  check.request.path = corrected.joint_trajectory;
  ASSERT_TRUE(call(planner_names::kCompleteTrajectoryService, check));
  EXPECT_EQ(check.response.status.code, coactive_msgs::Status::OK) << check.response.status.message;
}

TEST_F(PlannerServices, CorrectWaypointStopsAtContactWhenAsked) {
  // Waypoint 12 pulled 1.5 m straight up, out of the arm's reach: refused as it is; with stop_at_contact the
  // waypoint goes up as far as stays valid and the message says how far. A waypoint at the edge of the reach cannot
  // rise even a tenth of the way (then stop_at_contact refuses too), so the first of the sampled trajectories whose
  // waypoint 12 can is used; one of three must.
  const coactive_msgs::SampleTrajectories sampled = sample(3, 11);
  ASSERT_EQ(sampled.response.status.code, coactive_msgs::Status::OK) << sampled.response.status.message;
  const std::uint32_t j = 12;
  const coactive_msgs::Trajectory* found = nullptr;
  coactive_msgs::CorrectWaypoint srv;
  std::string refusals;
  for (const coactive_msgs::Trajectory& candidate : sampled.response.trajectories) {
    srv = toolPoseCorrection(candidate, j);
    srv.request.tool_pose.position.z += 1.5;
    ASSERT_TRUE(call(planner_names::kCorrectWaypointService, srv));
    ASSERT_NE(srv.response.status.code, coactive_msgs::Status::OK) << "the test needs a target that is not valid";
    srv.request.stop_at_contact = true;
    ASSERT_TRUE(call(planner_names::kCorrectWaypointService, srv));
    if (srv.response.status.code == coactive_msgs::Status::OK) {
      found = &candidate;
      break;
    }
    refusals += candidate.id + ": " + srv.response.status.message + "; ";
  }
  ASSERT_NE(found, nullptr) << "no sampled trajectory's waypoint 12 rose at all: " << refusals;
  const coactive_msgs::Trajectory& original = *found;
  EXPECT_EQ(srv.response.status.message.rfind("stopped at contact: waypoint 12 moved ", 0), 0u)
      << srv.response.status.message;
  const double raised = srv.response.trajectory.tool_poses.at(j).position.z - original.tool_poses.at(j).position.z;
  EXPECT_GT(raised, 0.1) << "up, towards the target";
  EXPECT_LT(raised, 1.5 - 0.1) << "but only as far as the arm reaches";
  coactive_msgs::CompleteTrajectory check;
  check.request.scene = conversions::toMsg(scene_);
  check.request.path = srv.response.trajectory.joint_trajectory;
  ASSERT_TRUE(call(planner_names::kCompleteTrajectoryService, check));
  EXPECT_EQ(check.response.status.code, coactive_msgs::Status::OK) << check.response.status.message;
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_services_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
