// learner_node bad input: each malformed request gets its specific status and a message naming the field; the node
// stays up, and the weights and every store file are byte-for-byte what they were.
#include <coactive_msgs/GetWeights.h>
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/ResetWeights.h>
#include <coactive_msgs/RollbackWeights.h>
#include <coactive_msgs/SetWeights.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ros/serialization.h>

#include <cmath>

#include "coactive_learner/names.h"
#include "coactive_ros/conversions.h"
#include "coactive_tests/support.h"

namespace coactive {
namespace {

namespace n = learner_names;
using test_support::learnerService;

template <typename Message>
std::string bytesOf(const Message& message) {
  std::string bytes(ros::serialization::serializationLength(message), '\0');
  ros::serialization::OStream stream(reinterpret_cast<std::uint8_t*>(&bytes[0]),
                                     static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(stream, message);
  return bytes;
}

template <typename Srv>
void expectRejected(const char* service, Srv srv, std::uint8_t code, const std::string& message_part,
                    const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(ros::service::call(learnerService(service), srv)) << "the node answers (callbacks return true)";
  EXPECT_EQ(srv.response.status.code, code) << srv.response.status.message;
  EXPECT_NE(srv.response.status.message.find(message_part), std::string::npos)
      << "message '" << srv.response.status.message << "' lacks '" << message_part << "'";
}

class LearnerBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    std::string task_file;
    ASSERT_TRUE(pnh.getParam("task_file", task_file));
    ASSERT_TRUE(test_support::waitForLearner(60.0));
    ASSERT_TRUE(ros::param::get(std::string("/") + n::kNodeName + "/" + n::kStoreDirParam, store_dir_));
    scene_ = conversions::toMsg(test_support::loadTask(task_file));
    Scene scene = conversions::sceneFromMsg(scene_).value();
    for (const Trajectory& t : test_support::syntheticCandidates(scene, 8, 11)) {
      trajectories_.push_back(conversions::toMsg(t));
    }
  }

  coactive_msgs::RankTrajectories rankRequest() const {
    coactive_msgs::RankTrajectories srv;
    srv.request.profile = profile_;
    srv.request.scene = scene_;
    srv.request.trajectories = trajectories_;
    return srv;
  }
  coactive_msgs::SubmitFeedback feedbackRequest() const {
    coactive_msgs::SubmitFeedback srv;
    srv.request.profile = profile_;
    srv.request.scene = scene_;
    srv.request.shown = trajectories_[0];
    srv.request.better = trajectories_[1];
    srv.request.type = coactive_msgs::SubmitFeedback::Request::RERANK;
    return srv;
  }
  std::string weightsBytes() const {
    coactive_msgs::GetWeights get;
    get.request.profile = profile_;
    get.request.latest = true;
    EXPECT_TRUE(ros::service::call(learnerService(n::kGetWeightsService), get));
    EXPECT_EQ(get.response.status.code, coactive_msgs::Status::OK) << get.response.status.message;
    return bytesOf(get.response);
  }

  const std::string profile_ = "bad_input@test";
  std::string store_dir_;
  coactive_msgs::Scene scene_;
  std::vector<coactive_msgs::Trajectory> trajectories_;
};

/// A consistent trajectory one waypoint shorter (every per-waypoint array shortened together).
void dropLastWaypoint(coactive_msgs::Trajectory* t) {
  t->joint_trajectory.points.pop_back();
  t->object_poses.pop_back();
  t->tool_poses.pop_back();
  t->shoulder_positions.pop_back();
  t->elbow_positions.pop_back();
  t->wrist_positions.pop_back();
}

TEST_F(LearnerBadInput, EachBadRequestHasItsOwnStatusAndChangesNothing) {
  coactive_msgs::SubmitFeedback good = feedbackRequest();
  ASSERT_TRUE(ros::service::call(learnerService(n::kFeedbackService), good));
  ASSERT_EQ(good.response.status.code, coactive_msgs::Status::OK) << good.response.status.message;
  const std::string weights_before = weightsBytes();
  const auto files_before = test_support::readTree(store_dir_);
  const double nan = std::nan("");
  using S = coactive_msgs::Status;

  // SetWeights / RollbackWeights / ResetWeights / GetWeights.
  coactive_msgs::SetWeights set;
  set.request.profile = profile_;
  set.request.object_object.assign(195, 0.1);
  set.request.environment.assign(75, 0.1);
  expectRejected(n::kSetWeightsService, set, S::DIMENSION_MISMATCH, "object_object has 195 values, expected 196",
                 "w_O too short");
  set.request.object_object.assign(196, 0.1);
  set.request.environment.assign(76, 0.1);
  expectRejected(n::kSetWeightsService, set, S::DIMENSION_MISMATCH, "environment has 76 values, expected 75",
                 "w_E too long");
  set.request.environment.assign(75, 0.1);
  set.request.environment[3] = nan;
  expectRejected(n::kSetWeightsService, set, S::NON_FINITE, "environment[3] is not finite", "NaN weight");
  set.request.environment[3] = 0.1;
  set.request.profile = "a/b";
  expectRejected(n::kSetWeightsService, set, S::INVALID_ARGUMENT, "'/'", "profile with a path separator");
  coactive_msgs::RollbackWeights rollback;
  rollback.request.profile = profile_;
  rollback.request.version = 99;
  expectRejected(n::kRollbackWeightsService, rollback, S::UNKNOWN_VERSION, "has no version 99", "unknown version");
  rollback.request.profile = "nobody@test";
  rollback.request.version = 0;
  expectRejected(n::kRollbackWeightsService, rollback, S::UNKNOWN_PROFILE, "'nobody@test'", "unknown profile");
  coactive_msgs::ResetWeights reset;
  reset.request.profile = "nobody@test";
  expectRejected(n::kResetWeightsService, reset, S::UNKNOWN_PROFILE, "'nobody@test'", "reset unknown profile");
  coactive_msgs::GetWeights get;
  get.request.profile = profile_;
  get.request.version = 5;
  expectRejected(n::kGetWeightsService, get, S::UNKNOWN_VERSION, "has no version 5", "get unknown version");

  // RankTrajectories.
  auto rank = rankRequest();
  rank.request.trajectories.clear();
  expectRejected(n::kRankService, rank, S::COUNT_OUT_OF_RANGE, "trajectories is empty", "empty candidate list");
  rank = rankRequest();
  rank.request.trajectories.assign(41, trajectories_[0]);
  expectRejected(n::kRankService, rank, S::REQUEST_TOO_LARGE, "trajectories has 41 entries, the cap is 40",
                 "too many trajectories");
  rank = rankRequest();
  rank.request.trajectories[2].joint_trajectory.points.resize(61,
                                                              rank.request.trajectories[2].joint_trajectory.points[0]);
  expectRejected(n::kRankService, rank, S::REQUEST_TOO_LARGE, "trajectories[2].joint_trajectory.points has 61",
                 "too many waypoints");
  rank = rankRequest();
  rank.request.scene.objects.resize(31, rank.request.scene.objects[0]);
  expectRejected(n::kRankService, rank, S::REQUEST_TOO_LARGE, "scene.objects has 31 entries", "too many objects");
  rank = rankRequest();
  rank.request.trajectories[2].object_poses[5].position.x = nan;
  expectRejected(n::kRankService, rank, S::NON_FINITE, "trajectories[2]: trajectory 'synthetic_11_2' waypoint 5",
                 "NaN object pose");
  rank = rankRequest();
  rank.request.trajectories[1].joint_trajectory.points[3].positions[2] = nan;
  expectRejected(n::kRankService, rank, S::NON_FINITE, "points[3].positions contains NaN", "NaN joint position");
  rank = rankRequest();
  rank.request.trajectories[4].object_poses.pop_back();
  expectRejected(n::kRankService, rank, S::WAYPOINT_COUNT_MISMATCH, "object_poses has 29 entries for 30 waypoints",
                 "annotation count mismatch");
  rank = rankRequest();
  dropLastWaypoint(&rank.request.trajectories[3]);
  expectRejected(n::kRankService, rank, S::WAYPOINT_COUNT_MISMATCH, "has 29 waypoints, trajectories[0] has 30",
                 "trajectories of different lengths");
  rank = rankRequest();
  rank.request.trajectories[5].scene_id = "grocery/another_task";
  expectRejected(n::kRankService, rank, S::SCENE_MISMATCH, "scene_id 'grocery/another_task'", "foreign candidate");
  rank = rankRequest();
  rank.request.trajectories[6].id = rank.request.trajectories[1].id;
  expectRejected(n::kRankService, rank, S::DUPLICATE_ID, "is used twice", "duplicate ids");
  rank = rankRequest();
  rank.request.trajectories[0].joint_trajectory.points[7].positions.pop_back();
  expectRejected(n::kRankService, rank, S::WRONG_JOINT_COUNT, "points[7] has 6 positions for 7", "short joint vector");

  // SubmitFeedback.
  auto fb = feedbackRequest();
  fb.request.better.scene_id = "grocery/another_task";
  expectRejected(n::kFeedbackService, fb, S::SCENE_MISMATCH, "better 'synthetic_11_1'.scene_id",
                 "better from another scene");
  fb = feedbackRequest();
  fb.request.better.joint_trajectory.points[0].positions[1] += 0.3;
  expectRejected(n::kFeedbackService, fb, S::SCENE_MISMATCH, "does not start at the scene's start configuration",
                 "better from another start");
  fb = feedbackRequest();
  fb.request.better = fb.request.shown;
  expectRejected(n::kFeedbackService, fb, S::SAME_TRAJECTORY, "identical", "better equals shown");
  fb = feedbackRequest();
  fb.request.better = trajectories_[2];
  dropLastWaypoint(&fb.request.better);
  expectRejected(n::kFeedbackService, fb, S::WAYPOINT_COUNT_MISMATCH, "better has 29 waypoints, shown has 30",
                 "waypoint count mismatch");
  fb = feedbackRequest();
  fb.request.type = 7;
  expectRejected(n::kFeedbackService, fb, S::INVALID_FEEDBACK_TYPE, "type 7", "unknown feedback type");
  fb = feedbackRequest();
  fb.request.better.wrist_positions[9].z = nan;
  expectRejected(n::kFeedbackService, fb, S::NON_FINITE, "better: trajectory 'synthetic_11_1' waypoint 9",
                 "NaN in better");
  fb = feedbackRequest();
  fb.request.better.tool_poses[4].orientation.w = 3.0;
  expectRejected(n::kFeedbackService, fb, S::INVALID_ARGUMENT, "waypoint 4: tool pose orientation has norm",
                 "non-unit quaternion");
  fb = feedbackRequest();
  fb.request.better.joint_trajectory.points[6].time_from_start =
      fb.request.better.joint_trajectory.points[4].time_from_start;
  expectRejected(n::kFeedbackService, fb, S::INVALID_ARGUMENT, "time_from_start goes back", "time running backwards");
  fb = feedbackRequest();
  fb.request.better.object_poses[8].position.y = -1500.0;
  expectRejected(n::kFeedbackService, fb, S::INVALID_ARGUMENT, "waypoint 8: an annotated position is 1500",
                 "object pose in millimetres");
  fb = feedbackRequest();
  fb.request.profile = "";
  expectRejected(n::kFeedbackService, fb, S::INVALID_ARGUMENT, "profile is empty", "empty profile");
  fb = feedbackRequest();
  fb.request.better.joint_trajectory.points.resize(61, fb.request.better.joint_trajectory.points[0]);
  expectRejected(n::kFeedbackService, fb, S::REQUEST_TOO_LARGE, "better.joint_trajectory.points has 61",
                 "oversize better");

  EXPECT_EQ(weightsBytes(), weights_before) << "GetWeights answers byte-for-byte as before";
  EXPECT_EQ(test_support::readTree(store_dir_), files_before) << "no store file changed";

  auto fine = rankRequest();
  ASSERT_TRUE(ros::service::call(learnerService(n::kRankService), fine));
  EXPECT_EQ(fine.response.status.code, S::OK) << "the node still answers good requests";
  EXPECT_EQ(fine.response.weight_version, 1u);
  if (!HasFailure()) test_support::removeTemporaryStore(store_dir_);
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_learner_bad_input");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
