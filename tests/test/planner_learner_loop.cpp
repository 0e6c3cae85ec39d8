// Planner and learner launched together: sample trajectories for a grocery task, rank them, prefer the rank-3
// trajectory to the top one (re-rank feedback), rank again - and repeat against the new top while it is not on top:
// every update puts it above the trajectory it was compared with, the weight version increments each time, and it
// reaches rank 1 within 10 feedbacks. (One TPP step guarantees better > shown only, not a better absolute rank.)
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>

#include "coactive_learner/names.h"
#include "coactive_planner/names.h"
#include "coactive_ros/conversions.h"
#include "coactive_tests/support.h"

namespace coactive {
namespace {

using test_support::learnerService;

std::size_t positionOf(const std::vector<std::uint32_t>& order, std::uint32_t index) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), index) - order.begin());
}

TEST(PlannerLearnerLoop, ReRankFeedbackOnTheRankThreeTrajectoryMovesItToTheTop) {
  ros::NodeHandle pnh("~");
  std::string task_file;
  ASSERT_TRUE(pnh.getParam("task_file", task_file));
  const int count = pnh.param("count", 30);
  const std::string sample_service =
      std::string("/") + planner_names::kNodeName + "/" + planner_names::kSampleTrajectoriesService;
  ASSERT_TRUE(test_support::waitForService(sample_service, 120.0));
  ASSERT_TRUE(test_support::waitForLearner(60.0));

  coactive_msgs::SampleTrajectories sample;
  sample.request.scene = conversions::toMsg(test_support::loadTask(task_file));
  sample.request.count = static_cast<std::uint32_t>(count);
  sample.request.seed = 3;
  ASSERT_TRUE(ros::service::call(sample_service, sample));
  ASSERT_EQ(sample.response.status.code, coactive_msgs::Status::OK) << sample.response.status.message;
  ASSERT_GE(sample.response.trajectories.size(), 4u);

  coactive_msgs::RankTrajectories rank;
  rank.request.profile = "loop@baxter";
  rank.request.scene = sample.request.scene;
  rank.request.trajectories = sample.response.trajectories;
  ASSERT_TRUE(ros::service::call(learnerService(learner_names::kRankService), rank));
  ASSERT_EQ(rank.response.status.code, coactive_msgs::Status::OK) << rank.response.status.message;
  const std::vector<std::uint32_t> before = rank.response.order;
  const std::uint64_t version_before = rank.response.weight_version;

  // The person prefers the rank-3 trajectory to the top one; if it is still not on top after the update, they
  // prefer it to the new top one, and so on (the coactive loop with re-rank clicks).
  const std::uint32_t chosen = before[2];
  std::vector<std::uint32_t> order = before;
  std::vector<std::size_t> positions = {2};
  std::uint64_t version = version_before;
  for (int round = 0; round < 10 && order[0] != chosen; ++round) {
    const std::uint32_t top = order[0];
    coactive_msgs::SubmitFeedback feedback;
    feedback.request.profile = rank.request.profile;
    feedback.request.scene = rank.request.scene;
    feedback.request.shown = rank.request.trajectories[top];
    feedback.request.better = rank.request.trajectories[chosen];
    feedback.request.type = coactive_msgs::SubmitFeedback::Request::RERANK;
    ASSERT_TRUE(ros::service::call(learnerService(learner_names::kFeedbackService), feedback));
    ASSERT_EQ(feedback.response.status.code, coactive_msgs::Status::OK) << feedback.response.status.message;
    EXPECT_EQ(feedback.response.version, ++version);

    rank.response = coactive_msgs::RankTrajectories::Response();
    ASSERT_TRUE(ros::service::call(learnerService(learner_names::kRankService), rank));
    ASSERT_EQ(rank.response.status.code, coactive_msgs::Status::OK);
    EXPECT_EQ(rank.response.weight_version, version);
    EXPECT_GT(rank.response.scores[chosen], rank.response.scores[top]) << "round " << round << ": better above shown";
    order = rank.response.order;
    positions.push_back(positionOf(order, chosen));
    ROS_INFO("round %d: %s is at rank %zu", round + 1, rank.request.trajectories[chosen].id.c_str(),
             positions.back() + 1);
  }
  EXPECT_EQ(order[0], chosen) << "the chosen trajectory reaches the top within 10 re-rank feedbacks";
  EXPECT_LT(positions.back(), positions.front()) << "it moved up";
  if (!HasFailure()) test_support::removeLearnerStore();
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_learner_loop");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
