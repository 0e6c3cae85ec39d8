// Online mode vs offline harness: same task, seeds and protocol through planner_node/learner_node and the libraries.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "coactive_core/scene_yaml.h"
#include "coactive_learner/tpp.h"
#include "coactive_planner/planner.h"
#include "coactive_ros/conversions.h"
#include "coactive_sim/online.h"

namespace coactive {
namespace sim {
namespace {

std::string param(const std::string& key) {
  std::string value;
  ros::NodeHandle("~").getParam(key, value);
  return value;
}

TEST(Online, MatchesOfflineOnOneTask) {
  ros::NodeHandle nh;
  Result<Scene> scene = loadSceneFile(param("task_file"));
  ASSERT_TRUE(scene.ok()) << scene.status().toString();
  RobotModelOptions options;
  ASSERT_TRUE(loadRobotConfig(param("limits_file"), &options).ok());  // as planner_node's ~limits_file
  Result<RobotModel> model = RobotModel::fromUrdfFile(param("urdf"), param("base_link"), param("tip_link"), options);
  ASSERT_TRUE(model.ok()) << model.status().toString();
  Result<Planner> planner = Planner::create(model.value());
  ASSERT_TRUE(planner.ok()) << planner.status().toString();

  CandidateSpec spec;
  spec.count = 20;
  spec.seed = 7;
  EvalSettings settings;
  settings.rounds = 8;
  settings.seeds = {1, 2};
  TaskInfo info;
  info.setting = "grocery";
  info.name = "g04_cup_checkout_a";
  info.scene = scene.value();
  const JointLimitTable limits = jointLimitTable(model.value());

  // Offline: the planner library and TPP in process.
  SampleRequest request;
  request.count = spec.count;
  request.seed = spec.seed;
  request.time_budget = spec.time_budget;
  request.num_waypoints = spec.num_waypoints;
  // The node plans in the scene as the message carried it (poses through quaternions, so the last bits differ from
  // the file's); the optimized generator's iterations can turn last-bit differences into different paths, so the
  // library plans in that same scene here.
  Result<Scene> carried = conversions::sceneFromMsg(conversions::toMsg(scene.value()));
  ASSERT_TRUE(carried.ok()) << carried.status().toString();
  const SampleResult sampled = planner->sample(carried.value(), request);
  ASSERT_TRUE(sampled.status.ok()) << sampled.status.toString();
  std::vector<Trajectory> candidates = sampled.trajectories;
  roundTimesToNanoseconds(&candidates);  // as coactive_candidates caches them
  FeatureExtractor extractor;
  Result<EvalTask> offline = makeEvalTask(info, candidates, limits, settings, extractor);
  ASSERT_TRUE(offline.ok()) << offline.status().toString();

  // Online: the same request through the nodes.
  RosServices services(nh);
  Result<std::vector<Trajectory>> through = sampleThroughPlanner(services, scene.value(), spec);
  ASSERT_TRUE(through.ok()) << through.status().toString();
  ASSERT_EQ(through->size(), sampled.trajectories.size());
  // Every position is compared before any time: a time depends on the whole path.
  for (std::size_t i = 0; i < through->size(); ++i) {
    ASSERT_EQ(through->at(i).size(), sampled.trajectories[i].size());
    for (std::size_t j = 0; j < through->at(i).size(); ++j) {
      ASSERT_LT((through->at(i).waypoints[j].positions - candidates[i].waypoints[j].positions).norm(), 1e-12)
          << "trajectory " << i << " waypoint " << j;
    }
  }
  // Times are rounded to nanoseconds on both sides.
  for (std::size_t i = 0; i < through->size(); ++i) {
    for (std::size_t j = 0; j < through->at(i).size(); ++j) {
      ASSERT_NEAR(through->at(i).waypoints[j].time, candidates[i].waypoints[j].time, 1e-12)
          << "trajectory " << i << " waypoint " << j;
    }
  }
  Result<EvalTask> online = makeEvalTask(info, through.value(), limits, settings, extractor);
  ASSERT_TRUE(online.ok()) << online.status().toString();

  int feedbacks = 0;
  for (std::uint32_t seed : settings.seeds) {
    TppRanker tpp;
    const SessionResult a = protocolSession(tpp, offline.value(), settings, seed);
    ServiceRanker remote(nh, ServiceNames{}, "online_test_" + std::to_string(seed));
    remote.reset();
    const SessionResult b = protocolSession(remote, online.value(), settings, seed);
    ASSERT_EQ(a.rounds.size(), b.rounds.size());
    for (std::size_t r = 0; r < a.rounds.size(); ++r) {
      EXPECT_EQ(a.rounds[r].top, b.rounds[r].top) << "seed " << seed << " round " << r;
      EXPECT_NEAR(a.rounds[r].ndcg1, b.rounds[r].ndcg1, 1e-9) << "seed " << seed << " round " << r;
      EXPECT_NEAR(a.rounds[r].ndcg3, b.rounds[r].ndcg3, 1e-9) << "seed " << seed << " round " << r;
      EXPECT_NEAR(a.rounds[r].regret, b.rounds[r].regret, 1e-9) << "seed " << seed << " round " << r;
    }
    EXPECT_EQ(a.rerank_feedbacks, b.rerank_feedbacks);
    EXPECT_EQ(remote.lastNodeOrder().front(), static_cast<std::uint32_t>(b.final_top));
    feedbacks += b.rerank_feedbacks;
  }
  EXPECT_GT(feedbacks, 0) << "no feedback was given: the comparison would say nothing about learning";
}

}  // namespace
}  // namespace sim
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_online_offline");
  return RUN_ALL_TESTS();
}
