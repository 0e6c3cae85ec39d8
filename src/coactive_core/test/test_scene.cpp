// Scene model and task-file loader: good files load, bad files name the file and key at fault.
#include <gtest/gtest.h>

#include <cmath>

#include "coactive_core/scene_yaml.h"
#include "coactive_core/trajectory.h"

namespace coactive {
namespace {

TEST(SceneYaml, LoadsGoodFixture) {
  Result<Scene> scene = loadSceneFile("fixtures/good_scene.yaml");
  ASSERT_TRUE(scene.ok()) << scene.status().toString();
  EXPECT_EQ(scene->id, "test/cup_over_laptop");
  EXPECT_EQ(scene->category, TaskCategory::kEnvironmentCentric);
  ASSERT_EQ(scene->objects.size(), 3u);
  EXPECT_TRUE(scene->objects[0].is_table);
  EXPECT_TRUE(has(scene->objects[1].attributes, Attribute::kElectronic));
  EXPECT_TRUE(has(scene->objects[2].attributes, Attribute::kHuman)) << "human: true implies the attribute";
  EXPECT_TRUE(has(scene->held.attributes, Attribute::kLiquid));
  EXPECT_EQ(scene->held.shape.type, Shape::Type::kCylinder);
  EXPECT_DOUBLE_EQ(scene->held.shape.dimensions.x(), 0.04);
  EXPECT_NEAR(scene->goal.linear()(1, 0), 1.0, 1e-6) << "rpy yaw of pi/2 maps x onto y";
  EXPECT_EQ(scene->start.size(), 3);
}

TEST(SceneYaml, RoundTripsThroughWriter) {
  Result<Scene> scene = loadSceneFile("fixtures/good_scene.yaml");
  ASSERT_TRUE(scene.ok());
  Result<Scene> again = parseSceneYaml(sceneToYaml(scene.value()), "roundtrip");
  ASSERT_TRUE(again.ok()) << again.status().toString();
  EXPECT_EQ(again->objects.size(), scene->objects.size());
  EXPECT_TRUE(again->goal.isApprox(scene->goal, 1e-9));
  EXPECT_EQ(again->objects[1].attributes, scene->objects[1].attributes);
  EXPECT_EQ(again->held.attributes, scene->held.attributes);
  EXPECT_TRUE(again->start.isApprox(scene->start));
}

TEST(SceneYaml, DuplicateIdNamesFileAndKey) {
  Result<Scene> scene = loadSceneFile("fixtures/bad_duplicate_id.yaml");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.status().code, StatusCode::kDuplicateId);
  EXPECT_NE(scene.status().message.find("bad_duplicate_id.yaml"), std::string::npos) << scene.status().message;
  EXPECT_NE(scene.status().message.find("objects[1].id"), std::string::npos) << scene.status().message;
}

TEST(SceneYaml, NegativeSizeNamesKey) {
  Result<Scene> scene = loadSceneFile("fixtures/bad_negative_size.yaml");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.status().code, StatusCode::kInvalidShape);
  EXPECT_NE(scene.status().message.find("objects[0].shape.dimensions[1]"), std::string::npos) << scene.status().message;
}

TEST(SceneYaml, ReportsEachKindOfMistake) {
  const std::string base =
      "id: t\nframe_id: base\nrobot: r\nenvironment: e\ncategory: human_centric\nactivity: pour\n"
      "joint_names: [a, b]\ngoal: {position: [0, 0, 0]}\nheld_object: {name: h, shape: {type: sphere, dimensions: "
      "[0.1]}}\n";
  struct Case {
    std::string text;
    StatusCode code;
    std::string key;
  };
  const std::vector<Case> cases = {
      {base + "start: [0, 1, 2]\n", StatusCode::kWrongJointCount, "start"},
      {base + "start: [0, .nan]\n", StatusCode::kNonFinite, "start[1]"},
      {base + "start: [0, x]\n", StatusCode::kInvalidArgument, "start[1]"},
      {base + "start: [0, 1]\nobjects: [{id: o, shape: {type: cone, dimensions: [1]}, pose: {position: [0, 0, 0]}}]\n",
       StatusCode::kInvalidShape, "objects[0].shape.type"},
      {base + "start: [0, 1]\nobjects: [{id: o, shape: {type: box, dimensions: [1]}, pose: {position: [0, 0, 0]}}]\n",
       StatusCode::kInvalidShape, "objects[0].shape.dimensions"},
      {base + "start: [0, 1]\nobjects: [{id: o, attributes: [squishy], shape: {type: sphere, dimensions: [1]}, "
              "pose: {position: [0, 0, 0]}}]\n",
       StatusCode::kInvalidArgument, "objects[0].attributes[0]"},
      {base + "start: [0, 1]\nobjects: [{id: o, shape: {type: sphere, dimensions: [1]}}]\n",
       StatusCode::kInvalidArgument, "objects[0].pose"},
      {base + "start: [0, 1]\ncolour: red\n", StatusCode::kInvalidArgument, "colour"},
      {"id: [unclosed\n", StatusCode::kInvalidArgument, "YAML syntax error"},
      {base + "start: [0, 1]\nstart: [1, 0]\n", StatusCode::kInvalidArgument, "start: duplicate key"},
      {base + "start: [0, 1]\nobjects: [{id: o, id: p, shape: {type: sphere, dimensions: [1]}, "
              "pose: {position: [0, 0, 0]}}]\n",
       StatusCode::kInvalidArgument, "objects[0].id: duplicate key"},
      {base + "start: [0, 1]\nobjects: [{id: o, shape: {type: sphere, dimensions: [1]}, "
              "pose: {position: [0, 0, 0], position: [1, 0, 0]}}]\n",
       StatusCode::kInvalidArgument, "objects[0].pose.position: duplicate key"},
      {base + "start: [0, 1]\nobjects: [{id: " + std::string(300, 'x') +
           ", shape: {type: sphere, "
           "dimensions: [1]}, pose: {position: [0, 0, 0]}}]\n",
       StatusCode::kInvalidArgument, "objects[0].id is 300 characters long"},
  };
  for (const Case& c : cases) {
    Result<Scene> scene = parseSceneYaml(c.text, "case.yaml");
    ASSERT_FALSE(scene.ok()) << c.text;
    EXPECT_EQ(scene.status().code, c.code) << scene.status().toString();
    EXPECT_NE(scene.status().message.find(c.key), std::string::npos) << scene.status().message;
    EXPECT_EQ(scene.status().message.rfind("case.yaml", 0), 0u) << scene.status().message;
  }
}

TEST(Shape, VerticalHalfExtentFollowsRotation) {
  const Shape box = Shape::box(0.2, 0.4, 0.1);
  EXPECT_NEAR(box.verticalHalfExtent(Eigen::Matrix3d::Identity()), 0.05, 1e-12);
  const Eigen::Matrix3d roll90 = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(box.verticalHalfExtent(roll90), 0.2, 1e-12);
  const Shape cylinder = Shape::cylinder(0.05, 0.3);
  EXPECT_NEAR(cylinder.verticalHalfExtent(Eigen::Matrix3d::Identity()), 0.15, 1e-12);
  EXPECT_NEAR(cylinder.verticalHalfExtent(roll90), 0.05, 1e-12);
}

TEST(Trajectory, PathLengths) {
  Trajectory t;
  for (int i = 0; i < 3; ++i) {
    Waypoint w;
    w.positions = Eigen::VectorXd::Constant(2, i);
    w.object.translation() = Eigen::Vector3d(0.0, 0.0, 0.5 * i);
    t.waypoints.push_back(w);
  }
  EXPECT_NEAR(jointPathLength(t), 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(objectPathLength(t), 1.0, 1e-12);
}

}  // namespace
}  // namespace coactive
