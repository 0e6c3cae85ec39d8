// Collision meshes (collision_mesh.h): URI resolution, loading an STL written by the test, and what it changes for
// the planner: a link whose collision geometry is a mesh is seen by the collision world (the same robot with the
// mesh dropped drives that link through an obstacle unseen), a missing mesh stops loading naming the link and URI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "coactive_planner/collision_mesh.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/robot_model.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;

/// An ASCII STL of the box [x0, x1] x [-h, h] x [-h, h] (12 triangles).
void writeBoxStl(const fs::path& path, double x0, double x1, double h) {
  const Eigen::Vector3d c[8] = {{x0, -h, -h}, {x1, -h, -h}, {x1, h, -h}, {x0, h, -h},
                                {x0, -h, h},  {x1, -h, h},  {x1, h, h},  {x0, h, h}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  std::ofstream out(path);
  out << "solid box\n";
  for (const auto& f : faces) {
    const Eigen::Vector3d n = (c[f[1]] - c[f[0]]).cross(c[f[2]] - c[f[0]]).normalized();
    out << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
    for (int k = 0; k < 3; ++k) out << "   vertex " << c[f[k]].x() << " " << c[f[k]].y() << " " << c[f[k]].z() << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid box\n";
}

class CollisionMeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "coactive_mesh_test_XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
    fs::create_directories(dir_ / "my_arm_description" / "meshes");
    forearm_ = dir_ / "my_arm_description" / "meshes" / "forearm.stl";
    writeBoxStl(forearm_, 0.05, 0.55, 0.03);  // a 0.5 m forearm along x from the joint
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// One revolute joint about z; its link's collision geometry is `mesh_uri`. A post (a box primitive on its own
  /// joint outside the chain, so it is not adjacent to the forearm) stands 0.35 m along +y: the forearm is clear of
  /// it at q = 0 and sweeps through it at q = pi/2.
  std::string urdf(const std::string& mesh_uri) const {
    std::ostringstream u;
    u << "<robot name='mesh_arm'>"
      << "<link name='base_link'/>"
      << "<link name='forearm'><collision><geometry><mesh filename='" << mesh_uri << "'/></geometry></collision></link>"
      << "<link name='tool'/>"
      << "<link name='post'><collision><geometry><box size='0.1 0.1 0.3'/></geometry></collision></link>"
      << "<joint name='shoulder' type='revolute'><parent link='base_link'/><child link='forearm'/>"
      << "<axis xyz='0 0 1'/><limit lower='-3.1' upper='3.1' velocity='1' effort='1'/></joint>"
      << "<joint name='tool_joint' type='fixed'><parent link='forearm'/><child link='tool'/>"
      << "<origin xyz='0.55 0 0'/></joint>"
      << "<joint name='post_joint' type='prismatic'><parent link='base_link'/><child link='post'/>"
      << "<origin xyz='0 0.35 0'/><axis xyz='0 0 1'/><limit lower='-0.1' upper='0.1' velocity='1' effort='1'/>"
      << "</joint></robot>";
    return u.str();
  }

  static bool collides(const RobotModel& model, double q) {
    auto disabled = std::make_shared<const DisabledPairs>(DisabledPairs::compute(model, CollisionSettings{}));
    CollisionWorld world(model, disabled);
    Eigen::VectorXd config(1);
    config << q;
    return world.inCollision(config);
  }

  fs::path dir_;
  fs::path forearm_;
};

TEST_F(CollisionMeshTest, UrisResolveToFilesAndNothingElseIsFetched) {
  EXPECT_EQ(resolveMeshUri("file:///opt/arm/m.stl").value(), "/opt/arm/m.stl");
  EXPECT_EQ(resolveMeshUri("/opt/arm/m.stl").value(), "/opt/arm/m.stl");
  const PackagePathFn packages = [this](const std::string& p) {
    return p == "my_arm_description" ? (dir_ / p).string() : std::string();
  };
  EXPECT_EQ(resolveMeshUri("package://my_arm_description/meshes/forearm.stl", packages).value(), forearm_.string());
  EXPECT_NE(resolveMeshUri("package://other/m.stl", packages).status().message.find("package 'other'"),
            std::string::npos);
  EXPECT_NE(resolveMeshUri("http://example.com/m.stl").status().message.find("network"), std::string::npos);
  EXPECT_FALSE(resolveMeshUri("meshes/m.stl").ok());
  EXPECT_FALSE(resolveMeshUri("file://relative/m.stl").ok());
}

TEST_F(CollisionMeshTest, AnStlLoadsScaledWithItsBound) {
  Result<std::shared_ptr<const CollisionMesh>> mesh =
      loadCollisionMesh("file://" + forearm_.string(), Eigen::Vector3d(1.0, 2.0, 1.0));
  ASSERT_TRUE(mesh.ok()) << mesh.status().toString();
  EXPECT_EQ(mesh.value()->triangles.size(), 12u);
  Eigen::Vector3d low = mesh.value()->vertices.front(), high = low;
  for (const Eigen::Vector3d& v : mesh.value()->vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  EXPECT_TRUE(low.isApprox(Eigen::Vector3d(0.05, -0.06, -0.03), 1e-6)) << low.transpose();
  EXPECT_TRUE(high.isApprox(Eigen::Vector3d(0.55, 0.06, 0.03), 1e-6)) << high.transpose();
  for (const Eigen::Vector3d& v : mesh.value()->vertices) {
    EXPECT_LE((v - mesh.value()->centre).norm(), mesh.value()->radius + 1e-12);
  }
  ASSERT_NE(mesh.value()->geometry, nullptr);

  const fs::path garbage = dir_ / "garbage.stl";
  std::ofstream(garbage) << "this is not a mesh";
  EXPECT_FALSE(loadCollisionMesh(garbage.string(), Eigen::Vector3d::Ones()).ok());
  EXPECT_NE(loadCollisionMesh("/no/such.stl", Eigen::Vector3d::Ones()).status().message.find("does not exist"),
            std::string::npos);
  EXPECT_FALSE(loadCollisionMesh(forearm_.string(), Eigen::Vector3d(1.0, 0.0, 1.0)).ok()) << "zero scale";
}

TEST_F(CollisionMeshTest, AMeshLinkIsSeenByTheCollisionWorldAndDroppingItHidesTheObstacle) {
  Result<RobotModel> model = RobotModel::fromUrdf(urdf("file://" + forearm_.string()), "base_link", "tool");
  ASSERT_TRUE(model.ok()) << model.status().toString();
  ASSERT_EQ(model->movingGeometry().size(), 1u);
  EXPECT_NE(model->movingGeometry()[0].mesh, nullptr);
  EXPECT_FALSE(collides(model.value(), 0.0)) << "the forearm points along +x, away from the post";
  EXPECT_TRUE(collides(model.value(), 1.5708)) << "at q = pi/2 the forearm mesh passes through the post";
  EXPECT_FALSE(collides(model.value(), -1.5708)) << "the other way is free";

  // The same arm with its mesh missing and drop_unloadable_meshes set: the planner sees no forearm, so the motion
  // through the post is "free". That is why dropping is an explicit choice.
  RobotModelOptions drop;
  drop.drop_unloadable_meshes = true;
  Result<RobotModel> dropped =
      RobotModel::fromUrdf(urdf("file://" + (dir_ / "missing.stl").string()), "base_link", "tool", drop);
  ASSERT_TRUE(dropped.ok()) << dropped.status().toString();
  EXPECT_TRUE(dropped->movingGeometry().empty());
  EXPECT_FALSE(collides(dropped.value(), 1.5708));
  ASSERT_EQ(dropped->warnings().size(), 1u);
  EXPECT_NE(dropped->warnings()[0].find("link 'forearm'"), std::string::npos) << dropped->warnings()[0];
}

TEST_F(CollisionMeshTest, AMissingMeshStopsLoadingNamingTheLinkAndUri) {
  const std::string uri = "package://my_arm_description/meshes/wrist.stl";
  const PackagePathFn packages = [this](const std::string& p) { return (dir_ / p).string(); };
  RobotModelOptions options;
  options.package_path = packages;
  const Result<RobotModel> missing = RobotModel::fromUrdf(urdf(uri), "base_link", "tool", options);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code, StatusCode::kInvalidArgument);
  EXPECT_NE(missing.status().message.find("link 'forearm'"), std::string::npos) << missing.status().message;
  EXPECT_NE(missing.status().message.find(uri), std::string::npos) << missing.status().message;
  // Through package:// the existing mesh loads.
  EXPECT_TRUE(
      RobotModel::fromUrdf(urdf("package://my_arm_description/meshes/forearm.stl"), "base_link", "tool", options).ok());
}

}  // namespace
}  // namespace coactive
