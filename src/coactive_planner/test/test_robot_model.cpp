// RobotModel on our Baxter and PR2 and on the reference Baxter: FK against the reference and against KDL, Jacobian
// against finite differences, pose and Jacobian from FK frames, IK round trips within limits, unloadable meshes
// refused or dropped, bad inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <random>
#include <sstream>
#include <string>

#include "coactive_planner/robot_model.h"

namespace coactive {
namespace {

const std::string kBaxter = COACTIVE_REPO_DIR "/urdf/baxter.urdf";
const std::string kPr2 = COACTIVE_REPO_DIR "/urdf/pr2.urdf";
const std::string kReferenceBaxter = COACTIVE_REFERENCE_DIR "/baxter.urdf";

std::string readFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

/// The reference Baxter's torso and pedestal meshes are not in the repository: dropped, with a warning.
RobotModel load(const std::string& path, const std::string& base, const std::string& tip) {
  RobotModelOptions options;
  options.drop_unloadable_meshes = path == kReferenceBaxter;
  Result<RobotModel> model = RobotModel::fromUrdfFile(path, base, tip, options);
  if (!model.ok()) ADD_FAILURE() << path << ": " << model.status().toString();
  return model.value();
}

double rotationError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

struct ChainCase {
  std::string path;
  std::string base;
  std::string tip;
};

const ChainCase kBaxterRight{kBaxter, "base", "right_gripper"};
const ChainCase kPr2Right{kPr2, "base_link", "r_gripper_tool_frame"};

TEST(RobotModel, BaxterChainMatchesReferenceJointsAndLimits) {
  RobotModel ours = load(kBaxter, "base", "right_gripper");
  RobotModel reference = load(kReferenceBaxter, "base", "right_gripper");
  const std::vector<std::string> expected = {"right_s0", "right_s1", "right_e0", "right_e1",
                                             "right_w0", "right_w1", "right_w2"};
  EXPECT_EQ(ours.jointNames(), expected);
  EXPECT_EQ(reference.jointNames(), expected);
  ASSERT_EQ(ours.dof(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(ours.limits()[i].lower, reference.limits()[i].lower) << expected[i];
    EXPECT_DOUBLE_EQ(ours.limits()[i].upper, reference.limits()[i].upper) << expected[i];
    EXPECT_DOUBLE_EQ(ours.limits()[i].velocity, reference.limits()[i].velocity) << expected[i];
    EXPECT_FALSE(ours.limits()[i].continuous);
  }
}

TEST(RobotModel, BaxterForwardKinematicsEqualsReference) {
  RobotModel ours = load(kBaxter, "base", "right_gripper");
  RobotModel reference = load(kReferenceBaxter, "base", "right_gripper");
  std::mt19937 rng(20130401);
  double max_position = 0.0, max_rotation = 0.0;
  std::vector<Eigen::Isometry3d> frames_ours, frames_reference;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = ours.randomConfiguration(rng);
    const Eigen::Isometry3d a = ours.toolPose(q);
    const Eigen::Isometry3d b = reference.toolPose(q);
    max_position = std::max(max_position, (a.translation() - b.translation()).norm());
    max_rotation = std::max(max_rotation, rotationError(a.linear(), b.linear()));
    // The intermediate frames (shoulder, elbow, wrist points of the learner's features) agree too.
    ours.forwardKinematics(q, &frames_ours);
    reference.forwardKinematics(q, &frames_reference);
    for (std::size_t i = 0; i < frames_ours.size(); ++i) {
      max_position = std::max(max_position, (frames_ours[i].translation() - frames_reference[i].translation()).norm());
    }
  }
  std::ostringstream figures;
  figures << std::scientific << "max position error " << max_position << " m, max rotation error " << max_rotation
          << " rad";
  RecordProperty("fk_vs_reference", figures.str());
  EXPECT_LT(max_position, 1e-6);
  EXPECT_LT(max_rotation, 1e-6);
}

/// KDL chain of a URDF between two links, for an independent FK.
KDL::Chain kdlChain(const std::string& path, const std::string& base, const std::string& tip) {
  KDL::Tree tree;
  KDL::Chain chain;
  if (!kdl_parser::treeFromString(readFile(path), tree)) ADD_FAILURE() << "kdl_parser cannot read " << path;
  if (!tree.getChain(base, tip, chain)) ADD_FAILURE() << "KDL has no chain " << base << " -> " << tip;
  return chain;
}

Eigen::Isometry3d toEigen(const KDL::Frame& frame) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) result.linear()(r, c) = frame.M(r, c);
    result.translation()[r] = frame.p[r];
  }
  return result;
}

void expectMatchesKdl(const ChainCase& c, unsigned seed) {
  SCOPED_TRACE(c.path + " " + c.base + " -> " + c.tip);
  RobotModel model = load(c.path, c.base, c.tip);
  KDL::Chain chain = kdlChain(c.path, c.base, c.tip);
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model.dof());
  int j = 0;
  for (const KDL::Segment& segment : chain.segments) {
    if (segment.getJoint().getType() == KDL::Joint::None) continue;
    EXPECT_EQ(segment.getJoint().getName(), model.jointNames()[j++]);
  }
  KDL::ChainFkSolverPos_recursive solver(chain);
  std::mt19937 rng(seed);
  double max_position = 0.0, max_rotation = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Eigen::VectorXd q = model.randomConfiguration(rng);
    KDL::JntArray joints(chain.getNrOfJoints());
    for (int i = 0; i < model.dof(); ++i) joints(i) = q[i];
    KDL::Frame frame;
    ASSERT_GE(solver.JntToCart(joints, frame), 0);
    const Eigen::Isometry3d expected = toEigen(frame);
    const Eigen::Isometry3d actual = model.toolPose(q);
    max_position = std::max(max_position, (expected.translation() - actual.translation()).norm());
    max_rotation = std::max(max_rotation, rotationError(expected.linear(), actual.linear()));
  }
  EXPECT_LT(max_position, 1e-9);
  EXPECT_LT(max_rotation, 1e-9);
}

TEST(RobotModel, ForwardKinematicsMatchesKdl) {
  expectMatchesKdl(kBaxterRight, 1);
  expectMatchesKdl(kPr2Right, 2);
  expectMatchesKdl({kReferenceBaxter, "base", "right_gripper"}, 3);
  // A chain that does not start at the root.
  expectMatchesKdl({kBaxter, "right_upper_shoulder", "right_hand"}, 4);
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  for (const ChainCase& c : {kBaxterRight, kPr2Right}) {
    SCOPED_TRACE(c.path);
    RobotModel model = load(c.path, c.base, c.tip);
    std::mt19937 rng(7);
    const double h = 1e-6;
    double max_error = 0.0;
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = model.randomConfiguration(rng);
      const Eigen::MatrixXd jacobian = model.jacobian(q);
      ASSERT_EQ(jacobian.rows(), 6);
      ASSERT_EQ(jacobian.cols(), model.dof());
      for (int i = 0; i < model.dof(); ++i) {
        Eigen::VectorXd plus = q, minus = q;
        plus[i] += h;
        minus[i] -= h;
        const Eigen::Isometry3d a = model.toolPose(plus), b = model.toolPose(minus);
        const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
        const Eigen::AngleAxisd delta(a.linear() * b.linear().transpose());
        const Eigen::Vector3d angular = delta.angle() * delta.axis() / (2 * h);
        max_error = std::max(max_error, (jacobian.block<3, 1>(0, i) - linear).norm());
        max_error = std::max(max_error, (jacobian.block<3, 1>(3, i) - angular).norm());
      }
    }
    EXPECT_LT(max_error, 1e-6);
  }
}

TEST(RobotModel, ToolPoseAndJacobianFromFramesAreExactlyThoseFromTheConfiguration) {
  for (const ChainCase& c : {kBaxterRight, kPr2Right}) {
    SCOPED_TRACE(c.path);
    RobotModel model = load(c.path, c.base, c.tip);
    std::mt19937 rng(8);
    std::vector<Eigen::Isometry3d> frames;
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = model.randomConfiguration(rng);
      model.forwardKinematics(q, &frames);
      ASSERT_EQ(model.toolPose(frames).matrix(), model.toolPose(q).matrix());
      ASSERT_EQ(model.jacobian(frames), model.jacobian(q));
    }
  }
}

/// Random reachable pose -> IK from an unrelated seed -> FK reaches it, solution within limits.
double ikRoundTripSuccess(const ChainCase& c, unsigned seed, int trials) {
  RobotModel model = load(c.path, c.base, c.tip);
  std::mt19937 rng(seed);
  const IkSettings settings;
  int success = 0;
  for (int k = 0; k < trials; ++k) {
    const Eigen::VectorXd q_target = model.randomConfiguration(rng);
    const Eigen::VectorXd q_seed = model.randomConfiguration(rng);
    const Eigen::Isometry3d target = model.toolPose(q_target);
    Result<Eigen::VectorXd> solution = model.inverseKinematics(target, q_seed, rng, settings);
    if (!solution.ok()) {
      EXPECT_EQ(solution.status().code, StatusCode::kTargetUnreachable);
      continue;
    }
    EXPECT_TRUE(model.withinLimits(solution.value())) << "IK returned a configuration outside the limits";
    const Eigen::Isometry3d reached = model.toolPose(solution.value());
    EXPECT_LT((reached.translation() - target.translation()).norm(), settings.position_tolerance * 1.01);
    EXPECT_LT(rotationError(reached.linear(), target.linear()), settings.orientation_tolerance * 1.01);
    ++success;
  }
  return static_cast<double>(success) / trials;
}

// Every target is reachable by construction, so a failure is the solver's; with its default 20 restarts the
// damped least-squares IK must find at least 95% of them.
constexpr double kIkSuccessThreshold = 0.95;

TEST(RobotModel, IkRoundTripsBaxter) {
  const double rate = ikRoundTripSuccess(kBaxterRight, 11, 500);
  RecordProperty("ik_success_rate", std::to_string(rate));
  EXPECT_GE(rate, kIkSuccessThreshold);
}

TEST(RobotModel, IkRoundTripsPr2) {
  const double rate = ikRoundTripSuccess(kPr2Right, 12, 500);
  RecordProperty("ik_success_rate", std::to_string(rate));
  EXPECT_GE(rate, kIkSuccessThreshold);
}

TEST(RobotModel, IkFromNearbySeedStaysNear) {
  // A small tool displacement from a known configuration is solved from that configuration in the first attempt,
  // so the solution stays on the same branch (what waypoint correction relies on).
  RobotModel model = load(kBaxter, "base", "right_gripper");
  std::mt19937 rng(5);
  Eigen::VectorXd q(7);
  q << 0.3, -0.6, 0.2, 1.4, -0.1, 0.8, 0.1;
  Eigen::Isometry3d target = model.toolPose(q);
  target.translation() += Eigen::Vector3d(0.02, -0.01, 0.015);
  IkSettings single;
  single.max_attempts = 1;
  Result<Eigen::VectorXd> solution = model.inverseKinematics(target, q, rng, single);
  ASSERT_TRUE(solution.ok()) << solution.status().toString();
  EXPECT_LT((solution.value() - q).norm(), 0.2);
}

TEST(RobotModel, IkRejectsUnreachableAndBadSeeds) {
  RobotModel model = load(kBaxter, "base", "right_gripper");
  std::mt19937 rng(9);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 3.0, 0.0, 0.0;
  IkSettings quick;
  quick.max_attempts = 3;
  EXPECT_EQ(model.inverseKinematics(far, Eigen::VectorXd::Zero(7), rng, quick).status().code,
            StatusCode::kTargetUnreachable);
  EXPECT_EQ(
      model.inverseKinematics(model.toolPose(Eigen::VectorXd::Zero(7)), Eigen::VectorXd::Zero(6), rng).status().code,
      StatusCode::kWrongJointCount);
  Eigen::VectorXd nan_seed = Eigen::VectorXd::Zero(7);
  nan_seed[2] = std::nan("");
  EXPECT_EQ(model.inverseKinematics(far, nan_seed, rng).status().code, StatusCode::kNonFinite);
}

TEST(RobotModel, Pr2ContinuousJointsAreContinuous) {
  RobotModel model = load(kPr2, "base_link", "r_gripper_tool_frame");
  ASSERT_EQ(model.dof(), 7);
  const std::vector<std::string> expected = {"r_shoulder_pan_joint", "r_shoulder_lift_joint", "r_upper_arm_roll_joint",
                                             "r_elbow_flex_joint",   "r_forearm_roll_joint",  "r_wrist_flex_joint",
                                             "r_wrist_roll_joint"};
  EXPECT_EQ(model.jointNames(), expected);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(model.limits()[i].continuous, i == 4 || i == 6) << expected[i];
  // The tool frame is 0.18 m beyond the wrist along the gripper: at zero the arm points straight forward.
  const Eigen::Isometry3d tool = model.toolPose(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(tool.translation().x(), -0.05 + 0.1 + 0.4 + 0.321 + 0.18, 1e-9);
  EXPECT_NEAR(tool.translation().y(), -0.188, 1e-9);
  EXPECT_TRUE(tool.linear().isIdentity(1e-9));
}

TEST(RobotModel, JointLimitMarginIsTheNearerLimitAsAFractionOfTheRange) {
  JointLimits limits;
  limits.lower = -1.0;
  limits.upper = 3.0;
  EXPECT_TRUE(isBounded(limits));
  EXPECT_DOUBLE_EQ(jointLimitMargin(1.0, limits), 0.5);
  EXPECT_DOUBLE_EQ(jointLimitMargin(-0.6, limits), 0.1);
  EXPECT_DOUBLE_EQ(jointLimitMargin(2.6, limits), 0.1);
  EXPECT_DOUBLE_EQ(jointLimitMargin(3.0, limits), 0.0);
  JointLimits continuous = limits;
  continuous.continuous = true;
  EXPECT_FALSE(isBounded(continuous));
  JointLimits fixed = limits;
  fixed.upper = fixed.lower;
  EXPECT_FALSE(isBounded(fixed));
}

TEST(RobotModel, LimitMarginIsTheNearestLimitAsAFractionOfItsRangeIgnoringContinuousJoints) {
  RobotModel model = load(kPr2, "base_link", "r_gripper_tool_frame");
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i) q[i] = 0.5 * (model.limits()[i].lower + model.limits()[i].upper);
  q[4] = q[6] = 100.0;  // continuous joints never count
  EXPECT_NEAR(model.limitMargin(q), 0.5, 1e-12);
  const JointLimits& lift = model.limits()[1];
  q[1] = lift.lower + 0.1 * (lift.upper - lift.lower);
  EXPECT_NEAR(model.limitMargin(q), 0.1, 1e-12);
  q[1] = lift.upper;
  EXPECT_NEAR(model.limitMargin(q), 0.0, 1e-12);
}

TEST(RobotModel, OurModelsHaveNoLoadWarningsAndPrimitiveGeometry) {
  for (const ChainCase& c : {kBaxterRight, kPr2Right}) {
    RobotModel model = load(c.path, c.base, c.tip);
    EXPECT_TRUE(model.warnings().empty()) << c.path << ": " << model.warnings().front();
    EXPECT_FALSE(model.movingGeometry().empty());
    EXPECT_FALSE(model.staticGeometry().empty());
    EXPECT_EQ(model.movingGeometry().size(), model.movingGeometryJoint().size());
  }
  RobotModel baxter = load(kBaxter, "base", "right_gripper");
  auto has_link = [](const std::vector<RobotCollisionGeometry>& geometry, const std::string& link) {
    return std::any_of(geometry.begin(), geometry.end(),
                       [&](const RobotCollisionGeometry& g) { return g.link == link; });
  };
  for (const std::string link : {"torso", "pedestal", "collision_head_link_1", "left_upper_elbow", "left_wrist"}) {
    EXPECT_TRUE(has_link(baxter.staticGeometry(), link)) << link << " is a static obstacle";
  }
  for (const std::string link : {"right_upper_shoulder", "right_upper_elbow", "right_wrist", "right_gripper_base"}) {
    EXPECT_TRUE(has_link(baxter.movingGeometry(), link)) << link << " moves with the chain";
  }
}

TEST(RobotModel, AnUnloadableMeshStopsLoadingNamingTheLinkAndUri) {
  // The reference Baxter's torso mesh is a package://baxter_description URI that this machine cannot resolve.
  const Result<RobotModel> refused = RobotModel::fromUrdfFile(kReferenceBaxter, "base", "right_gripper");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code, StatusCode::kInvalidArgument);
  const std::string& message = refused.status().message;
  EXPECT_NE(message.find("link '"), std::string::npos) << message;
  EXPECT_NE(message.find("package://baxter_description/"), std::string::npos) << message;
  EXPECT_NE(message.find("drop_unloadable_meshes"), std::string::npos) << message;
}

TEST(RobotModel, ReferenceMeshLinksAreDroppedWithAWarningWhenAllowed) {
  RobotModelOptions drop;
  drop.drop_unloadable_meshes = true;
  Result<RobotModel> model = RobotModel::fromUrdfFile(kReferenceBaxter, "base", "right_gripper", drop);

  ASSERT_TRUE(model.ok()) << model.status().toString();
  bool torso_warned = false, pedestal_warned = false;
  for (const std::string& warning : model->warnings()) {
    torso_warned |= warning.find("'torso'") != std::string::npos;
    pedestal_warned |= warning.find("'pedestal'") != std::string::npos;
  }
  EXPECT_TRUE(torso_warned);
  EXPECT_TRUE(pedestal_warned);
  for (const auto* geometry : {&model->movingGeometry(), &model->staticGeometry()}) {
    for (const RobotCollisionGeometry& g : *geometry) {
      EXPECT_NE(g.link, "torso");
      EXPECT_NE(g.link, "pedestal");
    }
  }
  // The primitives it does have are kept: the arm cylinders and the head spheres.
  EXPECT_FALSE(model->movingGeometry().empty());
  EXPECT_FALSE(model->staticGeometry().empty());
}

TEST(RobotModel, BadInputsGetTheRightStatus) {
  const std::string xml = readFile(kBaxter);
  ASSERT_FALSE(xml.empty());
  EXPECT_EQ(RobotModel::fromUrdf(xml, "no_such_base", "right_gripper").status().code, StatusCode::kUnknownLink);
  EXPECT_EQ(RobotModel::fromUrdf(xml, "base", "no_such_tip").status().code, StatusCode::kUnknownLink);
  // Tip above the base, and tip on another branch.
  EXPECT_EQ(RobotModel::fromUrdf(xml, "right_gripper", "base").status().code, StatusCode::kUnknownLink);
  EXPECT_EQ(RobotModel::fromUrdf(xml, "left_upper_shoulder", "right_gripper").status().code, StatusCode::kUnknownLink);
  // A chain with no movable joint.
  EXPECT_EQ(RobotModel::fromUrdf(xml, "base", "torso").status().code, StatusCode::kInvalidArgument);
  // Malformed XML, a truncated file, an empty description, a missing file.
  EXPECT_EQ(RobotModel::fromUrdf("<robot name=\"x\"><link name=", "base", "tip").status().code,
            StatusCode::kInvalidArgument);
  EXPECT_EQ(RobotModel::fromUrdf(xml.substr(0, xml.size() / 2), "base", "right_gripper").status().code,
            StatusCode::kInvalidArgument);
  EXPECT_EQ(RobotModel::fromUrdf("", "base", "right_gripper").status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(RobotModel::fromUrdfFile("/nonexistent/robot.urdf", "base", "right_gripper").status().code,
            StatusCode::kInvalidArgument);
  // Messages name what is wrong.
  const Status unknown = RobotModel::fromUrdf(xml, "base", "no_such_tip").status();
  EXPECT_NE(unknown.message.find("no_such_tip"), std::string::npos) << unknown.message;
}

TEST(RobotModel, HeldJointsMoveTheStaticObstacles) {
  // Baxter's left arm is outside the right-arm chain: its geometry sits where the given positions put it.
  RobotModelOptions tucked;
  tucked.other_joint_positions = {{"left_s1", -1.0}};
  Result<RobotModel> a = RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper");
  Result<RobotModel> b = RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", tucked);
  ASSERT_TRUE(a.ok() && b.ok());
  auto wrist_z = [](const RobotModel& model) {
    for (const RobotCollisionGeometry& g : model.staticGeometry()) {
      if (g.link == "left_wrist") return g.origin.translation().z();
    }
    return std::nan("");
  };
  EXPECT_GT(wrist_z(b.value()), wrist_z(a.value()) + 0.3) << "left_s1 = -1 lifts the left wrist";
  RobotModelOptions bad;
  bad.other_joint_positions = {{"right_s0", 0.5}};
  EXPECT_EQ(RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", bad).status().code,
            StatusCode::kInvalidArgument);
  bad.other_joint_positions = {{"no_such_joint", 0.5}};
  EXPECT_EQ(RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", bad).status().code, StatusCode::kUnknownJoint);
}

}  // namespace
}  // namespace coactive

namespace coactive {
namespace {

TEST(RobotConfig, BaxterConfigGivesTheSameArmPointsAsTheDefaultIndicesAndItsLimits) {
  RobotModelOptions options;
  ASSERT_TRUE(loadRobotConfig(COACTIVE_REPO_DIR "/urdf/baxter_config.yaml", &options).ok());
  EXPECT_EQ(options.arm_points.shoulder_link, "right_lower_shoulder");
  EXPECT_DOUBLE_EQ(options.acceleration_limits.at("right_w0"), 2.0);
  Result<RobotModel> configured = RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", options);
  ASSERT_TRUE(configured.ok()) << configured.status().toString();
  const RobotModel by_index = load(kBaxter, "base", "right_gripper");
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd q = by_index.randomConfiguration(rng);
    const ArmPoints a = configured->armPoints(q), b = by_index.armPoints(q);
    EXPECT_EQ(a.shoulder, b.shoulder);
    EXPECT_EQ(a.elbow, b.elbow);
    EXPECT_EQ(a.wrist, b.wrist);
  }
}

TEST(RobotConfig, ArmLinksWithAFixedOffsetAndVelocityOverrides) {
  // right_gripper hangs off the last chain frame through fixed joints: its origin, not the frame's, is the wrist.
  RobotModelOptions options;
  options.arm_points.wrist_link = "right_gripper";
  options.velocity_limits = {{"right_w2", 0.5}};
  options.acceleration_limits = {{"right_w1", 3.0}};
  Result<RobotModel> model = RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", options);
  ASSERT_TRUE(model.ok()) << model.status().toString();
  std::mt19937 rng(4);
  const Eigen::VectorXd q = model->randomConfiguration(rng);
  EXPECT_TRUE(model->armPoints(q).wrist.isApprox(model->toolPose(q).translation(), 1e-12));
  EXPECT_DOUBLE_EQ(model->limits()[6].velocity, 0.5);
  EXPECT_DOUBLE_EQ(model->limits()[6].acceleration, kDefaultAccelerationPerVelocity * 0.5);
  EXPECT_DOUBLE_EQ(model->limits()[5].acceleration, 3.0);

  RobotModelOptions bad;
  bad.arm_points.elbow_link = "left_lower_elbow";  // the other arm: not moved by this chain
  EXPECT_NE(RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", bad).status().message.find("does not move"),
            std::string::npos);
  bad.arm_points.elbow_link = "no_such_link";
  EXPECT_EQ(RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", bad).status().code, StatusCode::kUnknownLink);
  RobotModelOptions slow;
  slow.velocity_limits = {{"right_w2", -1.0}};
  EXPECT_FALSE(RobotModel::fromUrdfFile(kBaxter, "base", "right_gripper", slow).ok());
}

TEST(RobotConfig, ConfigFileErrorsNameTheFileAndKey) {
  const std::string path = (std::filesystem::temp_directory_path() / "coactive_bad_config.yaml").string();
  RobotModelOptions options;
  std::ofstream(path) << "acceleration_limits: {right_s0: 1.0}\nlimits: {}\n";
  Status s = loadRobotConfig(path, &options);
  EXPECT_NE(s.message.find("limits: unknown key"), std::string::npos) << s.message;
  std::ofstream(path) << "arm_links: {hand: right_hand}\n";
  s = loadRobotConfig(path, &options);
  EXPECT_NE(s.message.find("arm_links.hand"), std::string::npos) << s.message;
  std::ofstream(path) << "velocity_limits: {right_s0: fast}\n";
  EXPECT_FALSE(loadRobotConfig(path, &options).ok());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace coactive
