// rostest: planner_node started with a bad configuration (unknown tip link, robot_description that is not URDF,
// missing or mistyped parameters) exits non-zero with a fatal message that says what is wrong.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace {

struct Outcome {
  int exit_code = -1;
  std::string output;
};

/// Runs planner_node with `arguments` (ROS remappings), waits for it to exit, returns its code and output.
Outcome runNode(const std::string& arguments) {
  const std::string command = std::string("timeout 60 ") + PLANNER_NODE_BINARY + " " + arguments + " 2>&1";
  Outcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return outcome;
  std::array<char, 512> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) outcome.output += buffer.data();
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

void expectFatal(const Outcome& outcome, const std::string& mentions) {
  EXPECT_NE(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.exit_code, 124) << "the node did not exit on its own: " << outcome.output;
  EXPECT_NE(outcome.output.find("FATAL"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find(mentions), std::string::npos) << outcome.output;
}

TEST(PlannerStartup, UnknownTipLinkStopsTheNodeNamingTheLink) {
  expectFatal(runNode("__name:=bad_tip _base_link:=base _tip_link:=no_such_link"), "tip link 'no_such_link'");
}

TEST(PlannerStartup, UnknownBaseLinkStopsTheNode) {
  expectFatal(runNode("__name:=bad_base _base_link:=pedestal_top _tip_link:=right_gripper"), "pedestal_top");
}

TEST(PlannerStartup, RobotDescriptionThatIsNotUrdfStopsTheNode) {
  ros::param::set("/not_a_urdf", std::string("<robot name='broken'><link name='a'></robot>"));
  expectFatal(runNode("__name:=bad_urdf robot_description:=/not_a_urdf _base_link:=base _tip_link:=right_gripper"),
              "not a valid URDF");
  expectFatal(runNode("__name:=no_urdf robot_description:=/nothing_here _base_link:=base _tip_link:=right_gripper"),
              "nothing_here: is required");
}

TEST(PlannerStartup, MissingOrMistypedParametersStopTheNode) {
  expectFatal(runNode("__name:=no_base _tip_link:=right_gripper"), "base_link: is required");
  expectFatal(runNode("__name:=bad_threads _base_link:=base _tip_link:=right_gripper _threads:=many"),
              "threads: must be an integer");
  expectFatal(runNode("__name:=zero_count _base_link:=base _tip_link:=right_gripper _max_count:=0"), "max_count");
  XmlRpc::XmlRpcValue others;
  others["left_s0"] = 0.2;
  others["no_such_joint"] = 0.5;
  ros::param::set("/bad_others/other_joint_positions", others);
  expectFatal(runNode("__name:=bad_others _base_link:=base _tip_link:=right_gripper"), "no_such_joint");
  expectFatal(runNode("__name:=list_others _base_link:=base _tip_link:=right_gripper _other_joint_positions:=left_s0"),
              "other_joint_positions: must be a dictionary");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_startup_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
