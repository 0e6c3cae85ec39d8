// Run-time scenes, the pure steps: poses into the base link, the start from joint states, the 1e-9 grid that makes a
// scene sent in another frame arrive bit-identical to the same scene sent in the base link.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coactive_core/testing.h"
#include "coactive_markers/scene_input.h"
#include "coactive_ros/conversions.h"

namespace coactive {
namespace markers {
namespace {

coactive_msgs::Scene baseScene() { return conversions::toMsg(testing::makeScene()); }

/// A camera frame: rotated about a skew axis and moved, so that no coordinate maps onto itself exactly.
Eigen::Isometry3d baseFromCamera() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0.731, -0.2213, 1.0471));
  t.rotate(Eigen::AngleAxisd(0.83, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  return t;
}

/// `scene` with every pose expressed in the camera frame.
coactive_msgs::Scene inCamera(coactive_msgs::Scene scene) {
  EXPECT_TRUE(transformScenePoses(&scene, baseFromCamera().inverse(), "camera").ok());
  return scene;
}

bool samePoses(const coactive_msgs::Scene& a, const coactive_msgs::Scene& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    if (a.objects[i].pose != b.objects[i].pose) return false;
  }
  return a.goal_pose == b.goal_pose;
}

TEST(SceneInputTest, PosesComeBackIntoTheBaseLinkAndTheGraspStays) {
  const coactive_msgs::Scene base = baseScene();
  coactive_msgs::Scene scene = inCamera(base);
  EXPECT_EQ(scene.header.frame_id, "camera");
  ASSERT_FALSE(scene.objects.empty());
  EXPECT_GT(std::abs(scene.objects[0].pose.position.x - base.objects[0].pose.position.x), 1e-3);
  ASSERT_TRUE(transformScenePoses(&scene, baseFromCamera(), "base").ok());
  EXPECT_EQ(scene.header.frame_id, "base");
  for (std::size_t i = 0; i < base.objects.size(); ++i) {
    const Eigen::Isometry3d expected = conversions::fromMsg(base.objects[i].pose);
    const Eigen::Isometry3d got = conversions::fromMsg(scene.objects[i].pose);
    EXPECT_TRUE(got.isApprox(expected, 1e-12)) << base.objects[i].id;
  }
  EXPECT_TRUE(conversions::fromMsg(scene.goal_pose).isApprox(conversions::fromMsg(base.goal_pose), 1e-12));
  EXPECT_EQ(scene.held_object.grasp, base.held_object.grasp);
}

TEST(SceneInputTest, TheGridMakesTheRoundTripBitIdentical) {
  coactive_msgs::Scene direct = baseScene();
  coactive_msgs::Scene through_camera = inCamera(direct);
  ASSERT_TRUE(transformScenePoses(&through_camera, baseFromCamera(), "base").ok());
  EXPECT_FALSE(samePoses(direct, through_camera)) << "the fixture should show ulp differences before snapping";
  snapScenePoses(&direct);
  snapScenePoses(&through_camera);
  EXPECT_TRUE(samePoses(direct, through_camera));
  // Snapping moves a pose by at most half the grid and keeps the quaternion a unit one.
  const coactive_msgs::Scene original = baseScene();
  for (std::size_t i = 0; i < direct.objects.size(); ++i) {
    EXPECT_NEAR(direct.objects[i].pose.position.x, original.objects[i].pose.position.x, kPoseGrid);
    const auto& q = direct.objects[i].pose.orientation;
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-15);
  }
}

TEST(SceneInputTest, OneRotationHasOneQuaternion) {
  coactive_msgs::Scene a = baseScene();
  a.objects[0].pose.orientation.x = 0.0;
  a.objects[0].pose.orientation.y = 0.6;
  a.objects[0].pose.orientation.z = 0.0;
  a.objects[0].pose.orientation.w = -0.8;
  a.objects[1].pose.orientation.x = -1.0;  // a half turn: w = 0
  a.objects[1].pose.orientation.w = 0.0;
  coactive_msgs::Scene b = a;
  for (std::size_t i : {0u, 1u}) {
    auto& q = b.objects[i].pose.orientation;
    q.x = -q.x;
    q.y = -q.y;
    q.z = -q.z;
    q.w = -q.w;
  }
  snapScenePoses(&a);
  snapScenePoses(&b);
  EXPECT_TRUE(samePoses(a, b));
  EXPECT_GT(a.objects[0].pose.orientation.w, 0.0);
  EXPECT_GT(a.objects[1].pose.orientation.x, 0.0);
}

TEST(SceneInputTest, ABadPoseIsNamedAndNothingChanges) {
  coactive_msgs::Scene scene = baseScene();
  scene.objects[1].pose.orientation = geometry_msgs::Quaternion();
  const coactive_msgs::Scene before = scene;
  const Status status = transformScenePoses(&scene, baseFromCamera(), "base");
  EXPECT_EQ(status.code, StatusCode::kInvalidArgument);
  EXPECT_NE(status.message.find("scene.objects[1] '" + scene.objects[1].id + "'.pose"), std::string::npos)
      << status.message;
  EXPECT_EQ(scene, before);
  scene.objects[1].pose.orientation.w = 1.0;
  scene.goal_pose.position.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(transformScenePoses(&scene, baseFromCamera(), "base").code, StatusCode::kNonFinite);
}

TEST(SceneInputTest, TheStartComesFromTheJointStatesInChainOrder) {
  coactive_msgs::Scene scene = baseScene();
  scene.start_positions.clear();
  std::map<std::string, double> positions;
  sensor_msgs::JointState state;
  for (std::size_t i = scene.joint_names.size(); i-- > 0;) {  // the robot's order, not the chain's
    state.name.push_back(scene.joint_names[i]);
    state.position.push_back(0.1 * static_cast<double>(i));
  }
  state.name.push_back("head_pan");
  state.position.push_back(2.0);
  ASSERT_TRUE(foldJointState(state, &positions).ok());
  ASSERT_TRUE(fillStart(&scene, positions).ok());
  ASSERT_EQ(scene.start_positions.size(), scene.joint_names.size());
  for (std::size_t i = 0; i < scene.joint_names.size(); ++i) {
    EXPECT_DOUBLE_EQ(scene.start_positions[i], 0.1 * static_cast<double>(i));
  }
}

TEST(SceneInputTest, MissingJointsAreNamedAndBrokenJointStatesAreNotFolded) {
  coactive_msgs::Scene scene = baseScene();
  scene.start_positions.clear();
  std::map<std::string, double> positions{{scene.joint_names[0], 0.2}};
  const Status missing = fillStart(&scene, positions);
  EXPECT_EQ(missing.code, StatusCode::kUnknownJoint);
  EXPECT_NE(missing.message.find(scene.joint_names[1]), std::string::npos) << missing.message;
  EXPECT_EQ(missing.message.find(scene.joint_names[0]), std::string::npos) << missing.message;
  EXPECT_TRUE(scene.start_positions.empty());

  sensor_msgs::JointState state;
  state.name = {"a", "b"};
  state.position = {1.0};
  EXPECT_EQ(foldJointState(state, &positions).code, StatusCode::kInvalidArgument);
  state.name = {""};
  EXPECT_EQ(foldJointState(state, &positions).code, StatusCode::kInvalidArgument);
  EXPECT_EQ(positions.size(), 1u);

  positions[scene.joint_names[1]] = std::numeric_limits<double>::infinity();
  for (std::size_t i = 2; i < scene.joint_names.size(); ++i) positions[scene.joint_names[i]] = 0.0;
  EXPECT_EQ(fillStart(&scene, positions).code, StatusCode::kNonFinite);
}

}  // namespace
}  // namespace markers
}  // namespace coactive
