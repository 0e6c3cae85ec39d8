// learner_node under 4 concurrent clients x 250 rank calls while a fifth client submits feedback: zero failed calls,
// every answer a valid ranking, and the weight version a client sees never goes backwards.
#include <coactive_msgs/GetWeights.h>
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "coactive_learner/names.h"
#include "coactive_ros/conversions.h"
#include "coactive_tests/support.h"

namespace coactive {
namespace {

using test_support::learnerService;

TEST(LearnerConcurrency, FourClientsRankWhileAFifthGivesFeedback) {
  ros::NodeHandle pnh("~");
  std::string task_file;
  ASSERT_TRUE(pnh.getParam("task_file", task_file));
  const int clients = pnh.param("clients", 4);
  const int calls = pnh.param("calls", 250);
  const int feedbacks = pnh.param("feedbacks", 50);
  const int candidates = pnh.param("candidates", 30);
  ASSERT_TRUE(test_support::waitForLearner(60.0));

  const Scene scene = test_support::loadTask(task_file);
  coactive_msgs::RankTrajectories rank;
  rank.request.profile = "concurrent";
  rank.request.scene = conversions::toMsg(scene);
  for (const Trajectory& t : test_support::syntheticCandidates(scene, candidates, 3)) {
    rank.request.trajectories.push_back(conversions::toMsg(t));
  }

  std::atomic<int> failures{0};
  std::atomic<int> answered{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      ros::NodeHandle nh;
      ros::ServiceClient client =
          nh.serviceClient<coactive_msgs::RankTrajectories>(learnerService(learner_names::kRankService), true);
      std::uint64_t last_version = 0;
      for (int i = 0; i < calls; ++i) {
        coactive_msgs::RankTrajectories srv = rank;
        srv.request.return_features = (i + c) % 5 == 0;
        if (!client.call(srv) || srv.response.status.code != coactive_msgs::Status::OK) {
          ++failures;
          ADD_FAILURE() << "client " << c << " call " << i << ": " << srv.response.status.message;
          continue;
        }
        std::vector<std::uint32_t> sorted = srv.response.order;
        std::sort(sorted.begin(), sorted.end());
        bool permutation = sorted.size() == static_cast<std::size_t>(candidates);
        for (std::size_t k = 0; permutation && k < sorted.size(); ++k) permutation = sorted[k] == k;
        if (!permutation || srv.response.scores.size() != static_cast<std::size_t>(candidates) ||
            srv.response.weight_version < last_version ||
            srv.response.features.size() != (srv.request.return_features ? candidates * 271u : 0u)) {
          ++failures;
          ADD_FAILURE() << "client " << c << " call " << i << ": malformed answer";
        }
        last_version = srv.response.weight_version;
        ++answered;
      }
    });
  }
  std::thread writer([&] {
    for (int i = 0; i < feedbacks; ++i) {
      coactive_msgs::SubmitFeedback fb;
      fb.request.profile = rank.request.profile;
      fb.request.scene = rank.request.scene;
      fb.request.shown = rank.request.trajectories[i % candidates];
      fb.request.better = rank.request.trajectories[(i + 7) % candidates];
      fb.request.type = coactive_msgs::SubmitFeedback::Request::RERANK;
      if (!ros::service::call(learnerService(learner_names::kFeedbackService), fb) ||
          fb.response.status.code != coactive_msgs::Status::OK) {
        ++failures;
        ADD_FAILURE() << "feedback " << i << ": " << fb.response.status.message;
      }
    }
  });
  for (auto& t : threads) t.join();
  writer.join();
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(answered, clients * calls);

  coactive_msgs::GetWeights get;
  get.request.profile = rank.request.profile;
  get.request.latest = true;
  ASSERT_TRUE(ros::service::call(learnerService(learner_names::kGetWeightsService), get));
  EXPECT_EQ(get.response.latest_version, static_cast<std::uint64_t>(feedbacks));
  if (!HasFailure()) test_support::removeLearnerStore();
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_learner_concurrency");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
