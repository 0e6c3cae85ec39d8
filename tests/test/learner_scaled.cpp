// learner_node with ~learner tpp_scaled (learner.launch learner:=tpp_scaled): a feedback moves the weights by
// (phi(better) - phi(shown)) / scale^2 with the shipped scales, the ranking follows, and the store's LEARNER record
// names the rule.
#include <coactive_msgs/GetWeights.h>
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "coactive_learner/learner_service.h"
#include "coactive_learner/names.h"
#include "coactive_ros/conversions.h"
#include "coactive_tests/support.h"

namespace coactive {
namespace {

namespace n = learner_names;
using test_support::learnerService;

TEST(LearnerScaled, FeedbackStepsInFixedFeatureUnitsAndTheStoreRecordsTheRule) {
  ros::NodeHandle pnh("~");
  std::string task_file, store_dir;
  ASSERT_TRUE(pnh.getParam("task_file", task_file));
  ASSERT_TRUE(test_support::waitForLearner(60.0));
  const std::string node = std::string("/") + n::kNodeName + "/";
  ASSERT_TRUE(ros::param::get(node + n::kStoreDirParam, store_dir));
  std::vector<double> scales;
  ASSERT_TRUE(ros::param::get(node + n::kFeatureScalesParam, scales)) << "learner.launch loads the shipped scales";
  ASSERT_EQ(static_cast<int>(scales.size()), kFeatureDim);

  const coactive_msgs::Scene scene = conversions::toMsg(test_support::loadTask(task_file));
  const Scene core_scene = conversions::sceneFromMsg(scene).value();
  coactive_msgs::RankTrajectories rank;
  rank.request.profile = "scaled_user";
  rank.request.scene = scene;
  for (const Trajectory& t : test_support::syntheticCandidates(core_scene, 8, 3)) {
    rank.request.trajectories.push_back(conversions::toMsg(t));
  }
  rank.request.return_features = true;
  ASSERT_TRUE(ros::service::call(learnerService(n::kRankService), rank));
  ASSERT_EQ(rank.response.status.code, coactive_msgs::Status::OK) << rank.response.status.message;
  ASSERT_EQ(rank.response.feature_dim, static_cast<std::uint32_t>(kFeatureDim));
  const int shown = static_cast<int>(rank.response.order[0]);
  const int better = static_cast<int>(rank.response.order.back());

  coactive_msgs::SubmitFeedback feedback;
  feedback.request.profile = "scaled_user";
  feedback.request.scene = scene;
  feedback.request.shown = rank.request.trajectories[shown];
  feedback.request.better = rank.request.trajectories[better];
  feedback.request.type = coactive_msgs::SubmitFeedback::Request::RERANK;
  ASSERT_TRUE(ros::service::call(learnerService(n::kFeedbackService), feedback));
  ASSERT_EQ(feedback.response.status.code, coactive_msgs::Status::OK) << feedback.response.status.message;

  coactive_msgs::GetWeights get;
  get.request.profile = "scaled_user";
  get.request.latest = true;
  ASSERT_TRUE(ros::service::call(learnerService(n::kGetWeightsService), get));
  ASSERT_EQ(get.response.status.code, coactive_msgs::Status::OK);
  std::vector<double> w = get.response.weights.object_object;
  w.insert(w.end(), get.response.weights.environment.begin(), get.response.weights.environment.end());
  ASSERT_EQ(static_cast<int>(w.size()), kFeatureDim);
  int learned = 0;
  for (int i = 0; i < kFeatureDim; ++i) {
    const double delta =
        rank.response.features[better * kFeatureDim + i] - rank.response.features[shown * kFeatureDim + i];
    const double expected = scales[i] > 0.0 ? delta / (scales[i] * scales[i]) : 0.0;
    EXPECT_NEAR(w[i], expected, 1e-9 * (1.0 + std::abs(expected))) << "feature " << i;
    learned += expected != 0.0 ? 1 : 0;
  }
  EXPECT_GT(learned, 10);

  // The ranking uses the stored weights: the clicked trajectory now scores above the one it replaced.
  rank.request.return_features = false;
  ASSERT_TRUE(ros::service::call(learnerService(n::kRankService), rank));
  EXPECT_GT(rank.response.scores[better], rank.response.scores[shown]);

  std::ifstream record(store_dir + "/" + kLearnerRecordFile);
  std::stringstream text;
  text << record.rdbuf();
  EXPECT_NE(text.str().find("learner tpp_scaled\n"), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("feature_scales -"), std::string::npos) << "the scales' digest is recorded";
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_learner_scaled");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
