// Our URDF models (urdf/baxter.urdf, urdf/pr2.urdf): check_urdf accepts them, primitives only, and their joints
// carry the origins, axes and limits of the reference Baxter URDF and of the PR2 xacro macros.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kUrdfDir = COACTIVE_REPO_DIR "/urdf";
const std::string kReferenceDir = COACTIVE_REFERENCE_DIR;

std::string readFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

urdf::ModelInterfaceSharedPtr parseFile(const std::string& path) {
  const std::string xml = readFile(path);
  if (xml.empty()) return nullptr;
  return urdf::parseURDF(xml);
}

/// Runs check_urdf on a file; returns its exit status and puts its output in `output`.
int runCheckUrdf(const std::string& path, std::string* output) {
  const std::string command = "check_urdf '" + path + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 512> buffer{};
  output->clear();
  while (fgets(buffer.data(), buffer.size(), pipe)) *output += buffer.data();
  return pclose(pipe);
}

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return result;
}

void expectSameJoint(const urdf::Joint& ours, const urdf::Joint& reference) {
  SCOPED_TRACE("joint " + reference.name);
  EXPECT_EQ(ours.type, reference.type);
  EXPECT_EQ(ours.parent_link_name, reference.parent_link_name);
  EXPECT_EQ(ours.child_link_name, reference.child_link_name);
  const Eigen::Isometry3d a = toEigen(ours.parent_to_joint_origin_transform);
  const Eigen::Isometry3d b = toEigen(reference.parent_to_joint_origin_transform);
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-12);
  EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9);
  if (reference.type == urdf::Joint::FIXED) return;
  EXPECT_DOUBLE_EQ(ours.axis.x, reference.axis.x);
  EXPECT_DOUBLE_EQ(ours.axis.y, reference.axis.y);
  EXPECT_DOUBLE_EQ(ours.axis.z, reference.axis.z);
  ASSERT_TRUE(ours.limits && reference.limits);
  EXPECT_DOUBLE_EQ(ours.limits->lower, reference.limits->lower);
  EXPECT_DOUBLE_EQ(ours.limits->upper, reference.limits->upper);
  EXPECT_DOUBLE_EQ(ours.limits->velocity, reference.limits->velocity);
  EXPECT_DOUBLE_EQ(ours.limits->effort, reference.limits->effort);
}

/// Every geometry of the model is a primitive, and every link with a collision also has a coloured visual.
void expectPrimitivesOnly(const urdf::ModelInterface& model) {
  for (const auto& entry : model.links_) {
    const urdf::Link& link = *entry.second;
    SCOPED_TRACE("link " + link.name);
    for (const auto& collision : link.collision_array) {
      ASSERT_TRUE(collision && collision->geometry);
      EXPECT_NE(collision->geometry->type, urdf::Geometry::MESH);
    }
    for (const auto& visual : link.visual_array) {
      ASSERT_TRUE(visual && visual->geometry);
      EXPECT_NE(visual->geometry->type, urdf::Geometry::MESH);
      ASSERT_TRUE(visual->material) << "visuals are coloured";
      EXPECT_GT(visual->material->color.a, 0.0f);
    }
    if (!link.collision_array.empty()) {
      EXPECT_FALSE(link.visual_array.empty()) << "a collision without a visual";
    }
  }
}

TEST(UrdfModels, CheckUrdfAcceptsBoth) {
  for (const std::string name : {"baxter.urdf", "pr2.urdf"}) {
    std::string output;
    EXPECT_EQ(runCheckUrdf(kUrdfDir + "/" + name, &output), 0) << name << ":\n" << output;
    EXPECT_NE(output.find("Successfully Parsed XML"), std::string::npos) << output;
  }
}

TEST(UrdfModels, CheckUrdfRejectsABrokenFile) {
  // Guards the test above against a check_urdf that accepts anything (or is missing and "passes").
  const std::string path = testing::TempDir() + "coactive_broken.urdf";
  std::ofstream(path) << "<robot name=\"broken\"><link name=\"a\"/><joint name=\"j\" type=\"fixed\">"
                         "<parent link=\"a\"/><child link=\"missing\"/></joint></robot>";
  std::string output;
  EXPECT_NE(runCheckUrdf(path, &output), 0) << output;
  std::remove(path.c_str());
}

TEST(UrdfModels, BaxterJointsEqualTheReference) {
  urdf::ModelInterfaceSharedPtr ours = parseFile(kUrdfDir + "/baxter.urdf");
  urdf::ModelInterfaceSharedPtr reference = parseFile(kReferenceDir + "/baxter.urdf");
  ASSERT_TRUE(ours);
  ASSERT_TRUE(reference) << "reference Baxter URDF expected at " << kReferenceDir;
  EXPECT_EQ(ours->getRoot()->name, "base");

  std::vector<std::string> names = {"torso_t0", "head_pan"};
  for (const std::string side : {"right", "left"}) {
    for (const std::string joint :
         {"torso_arm_mount", "s0", "s1", "e0", "e1", "w0", "w1", "w2", "hand", "gripper_base", "endpoint"}) {
      names.push_back(side + "_" + joint);
    }
  }
  for (const std::string& name : names) {
    urdf::JointConstSharedPtr a = ours->getJoint(name);
    urdf::JointConstSharedPtr b = reference->getJoint(name);
    ASSERT_TRUE(a) << "our Baxter lacks joint " << name;
    ASSERT_TRUE(b) << "reference lacks joint " << name;
    expectSameJoint(*a, *b);
  }
  // Every movable joint of ours is one of the reference's (no invented degrees of freedom).
  for (const auto& entry : ours->joints_) {
    if (entry.second->type == urdf::Joint::FIXED) continue;
    urdf::JointConstSharedPtr b = reference->getJoint(entry.first);
    ASSERT_TRUE(b) << "movable joint " << entry.first << " is not in the reference";
    expectSameJoint(*entry.second, *b);
  }
}

TEST(UrdfModels, BaxterHasPrimitiveObstaclesAndArmLinks) {
  urdf::ModelInterfaceSharedPtr ours = parseFile(kUrdfDir + "/baxter.urdf");
  ASSERT_TRUE(ours);
  expectPrimitivesOnly(*ours);
  for (const std::string link : {"torso", "pedestal", "head", "collision_head_link_1", "collision_head_link_2"}) {
    ASSERT_TRUE(ours->getLink(link)) << link;
    EXPECT_FALSE(ours->getLink(link)->collision_array.empty()) << link << " is an obstacle";
  }
  for (const std::string side : {"right", "left"}) {
    for (const std::string link : {"upper_shoulder", "lower_shoulder", "upper_elbow", "lower_elbow", "upper_forearm",
                                   "lower_forearm", "wrist", "hand", "gripper_base"}) {
      ASSERT_TRUE(ours->getLink(side + "_" + link)) << side << "_" << link;
      EXPECT_FALSE(ours->getLink(side + "_" + link)->collision_array.empty()) << side << "_" << link;
    }
  }
}

struct ExpectedJoint {
  std::string name;
  int type;
  std::string parent;
  std::string child;
  Eigen::Vector3d xyz;
  Eigen::Vector3d axis;
  double lower;
  double upper;
  double velocity;
  double effort;
};

TEST(UrdfModels, Pr2ArmJointsEqualTheMacros) {
  urdf::ModelInterfaceSharedPtr ours = parseFile(kUrdfDir + "/pr2.urdf");
  ASSERT_TRUE(ours);
  EXPECT_EQ(ours->getRoot()->name, "base_link");
  expectPrimitivesOnly(*ours);

  // The macros of shoulder/upper_arm/forearm/gripper.urdf.xacro expanded for side r, reflect -1,
  // VELOCITY_LIMIT_SCALE 0.6 (common.xacro); the mount from pr2.urdf.xacro.
  const double reflect = -1.0;
  const double scale = 0.6;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const int rev = urdf::Joint::REVOLUTE, cont = urdf::Joint::CONTINUOUS;
  const std::vector<ExpectedJoint> expected = {
      {"r_shoulder_pan_joint",
       rev,
       "torso_lift_link",
       "r_shoulder_pan_link",
       {0, -0.188, 0},
       z,
       reflect * M_PI / 4 - 1.5,
       reflect * M_PI / 4 + 1.5,
       scale * 3.48,
       30},
      {"r_shoulder_lift_joint",
       rev,
       "r_shoulder_pan_link",
       "r_shoulder_lift_link",
       {0.1, 0, 0},
       y,
       -0.5236,
       1.3963,
       scale * 3.47,
       30},
      {"r_upper_arm_roll_joint", rev, "r_shoulder_lift_link", "r_upper_arm_roll_link", o, x, reflect * 1.55 - 2.35,
       reflect * 1.55 + 2.35, scale * 5.45, 30},
      {"r_elbow_flex_joint",
       rev,
       "r_upper_arm_link",
       "r_elbow_flex_link",
       {0.4, 0, 0},
       y,
       -2.3213,
       0.0,
       scale * 5.5,
       30},
      {"r_forearm_roll_joint", cont, "r_elbow_flex_link", "r_forearm_roll_link", o, x, 0, 0, scale * 6, 30},
      {"r_wrist_flex_joint",
       rev,
       "r_forearm_link",
       "r_wrist_flex_link",
       {0.321, 0, 0},
       y,
       -2.18,
       0.0,
       scale * 5.13,
       10},
      {"r_wrist_roll_joint", cont, "r_wrist_flex_link", "r_wrist_roll_link", o, x, 0, 0, scale * 6, 10},
  };
  for (const ExpectedJoint& e : expected) {
    SCOPED_TRACE(e.name);
    urdf::JointConstSharedPtr joint = ours->getJoint(e.name);
    ASSERT_TRUE(joint);
    EXPECT_EQ(joint->type, e.type);
    EXPECT_EQ(joint->parent_link_name, e.parent);
    EXPECT_EQ(joint->child_link_name, e.child);
    const Eigen::Isometry3d origin = toEigen(joint->parent_to_joint_origin_transform);
    EXPECT_LT((origin.translation() - e.xyz).norm(), 1e-12);
    EXPECT_TRUE(origin.linear().isIdentity(1e-12));
    EXPECT_EQ(Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z), e.axis);
    ASSERT_TRUE(joint->limits);
    if (e.type == rev) {
      EXPECT_NEAR(joint->limits->lower, e.lower, 1e-9);
      EXPECT_NEAR(joint->limits->upper, e.upper, 1e-9);
    }
    EXPECT_NEAR(joint->limits->velocity, e.velocity, 1e-9);
    EXPECT_DOUBLE_EQ(joint->limits->effort, e.effort);
  }
  // The fixed joints between: upper arm and forearm links at the roll joints, palm at the wrist roll, tool frame
  // 0.18 m along the palm.
  const std::map<std::string, std::pair<std::string, Eigen::Vector3d>> fixed = {
      {"r_upper_arm_joint", {"r_upper_arm_link", o}},
      {"r_forearm_joint", {"r_forearm_link", o}},
      {"r_gripper_palm_joint", {"r_gripper_palm_link", o}},
      {"r_gripper_tool_joint", {"r_gripper_tool_frame", {0.18, 0, 0}}},
  };
  for (const auto& entry : fixed) {
    SCOPED_TRACE(entry.first);
    urdf::JointConstSharedPtr joint = ours->getJoint(entry.first);
    ASSERT_TRUE(joint);
    EXPECT_EQ(joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(joint->child_link_name, entry.second.first);
    EXPECT_LT((toEigen(joint->parent_to_joint_origin_transform).translation() - entry.second.second).norm(), 1e-12);
  }
}

TEST(UrdfModels, Pr2TorsoIsFixedWithinTheLiftTravel) {
  urdf::ModelInterfaceSharedPtr ours = parseFile(kUrdfDir + "/pr2.urdf");
  ASSERT_TRUE(ours);
  urdf::JointConstSharedPtr torso = ours->getJoint("torso_lift_joint");
  ASSERT_TRUE(torso);
  EXPECT_EQ(torso->type, urdf::Joint::FIXED);
  EXPECT_EQ(torso->parent_link_name, "base_link");
  const Eigen::Vector3d offset = toEigen(torso->parent_to_joint_origin_transform).translation();
  EXPECT_DOUBLE_EQ(offset.x(), -0.05);
  EXPECT_DOUBLE_EQ(offset.y(), 0.0);
  const double lift = offset.z() - 0.739675;  // pr2.urdf.xacro mounts the torso at z 0.739675, travel 0..0.33
  EXPECT_GE(lift, 0.0);
  EXPECT_LE(lift, 0.33);
  int movable = 0;
  for (const auto& entry : ours->joints_) movable += entry.second->type != urdf::Joint::FIXED;
  EXPECT_EQ(movable, 7) << "only the seven arm joints move";
  for (const std::string link : {"base_link", "torso_lift_link", "head_tilt_link"}) {
    ASSERT_TRUE(ours->getLink(link)) << link;
    EXPECT_FALSE(ours->getLink(link)->collision_array.empty()) << link << " is an obstacle";
  }
}

}  // namespace
