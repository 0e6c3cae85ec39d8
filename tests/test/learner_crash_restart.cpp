// learner_node SIGKILLed at random points while a client streams 200 feedbacks (roslaunch respawns it): afterwards
// the weights equal, bit for bit, a replay of exactly the feedbacks the store accepted, no store file is torn, and
// the corrections the learner kept (the last ZERO_G / INTERACTIVE ones per task) survive one more kill.
#include <coactive_msgs/GetKeptCorrections.h>
#include <coactive_msgs/GetWeights.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>

#include "coactive_learner/features.h"
#include "coactive_learner/names.h"
#include "coactive_learner/store_io.h"
#include "coactive_ros/conversions.h"
#include "coactive_tests/support.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;
using test_support::learnerService;

pid_t lockHolder(const std::string& store_dir) {
  std::ifstream in(store_dir + "/LOCK");
  long pid = 0;
  in >> pid;
  return static_cast<pid_t>(pid);
}

bool alive(pid_t pid) { return pid > 0 && ::kill(pid, 0) == 0; }

/// Kills the node holding the store when the acknowledged count reaches each kill point, a random spin later.
class Killer {
 public:
  Killer(std::string store_dir, std::vector<int> kill_points, std::uint64_t seed)
      : store_dir_(std::move(store_dir)), points_(std::move(kill_points)), rng_(seed) {
    thread_ = std::thread([this] { run(); });
  }
  ~Killer() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void acknowledged(int count) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      acked_ = count;
    }
    cv_.notify_all();
  }
  std::vector<pid_t> killed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return killed_;
  }

 private:
  void run() {
    for (int point : points_) {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || acked_ >= point; });
      if (stop_) return;
      lock.unlock();
      volatile std::uint64_t spin = rng_() % 3000000;
      while (spin > 0) spin = spin - 1;
      const pid_t pid = lockHolder(store_dir_);
      if (alive(pid) && ::kill(pid, SIGKILL) == 0) {
        std::lock_guard<std::mutex> relock(mutex_);
        killed_.push_back(pid);
      }
    }
  }

  std::string store_dir_;
  std::vector<int> points_;
  std::mt19937_64 rng_;
  std::mutex mutex_;
  std::condition_variable cv_;
  int acked_ = 0;
  bool stop_ = false;
  std::vector<pid_t> killed_;
  std::thread thread_;
};

bool latestVersion(const std::string& profile, std::uint64_t* version, coactive_msgs::GetWeights* out = nullptr) {
  coactive_msgs::GetWeights get;
  get.request.profile = profile;
  get.request.latest = true;
  // Right after a respawn the node may not answer yet; a few attempts, each waiting for the service first.
  bool answered = false;
  for (int attempt = 0; attempt < 20 && !answered; ++attempt) {
    if (!test_support::waitForService(learnerService(learner_names::kGetWeightsService), 60.0)) return false;
    answered = ros::service::call(learnerService(learner_names::kGetWeightsService), get);
  }
  if (!answered) {
    ADD_FAILURE() << "get_weights does not answer";
    return false;
  }
  if (get.response.status.code == coactive_msgs::Status::UNKNOWN_PROFILE) {
    *version = 0;
  } else if (get.response.status.code == coactive_msgs::Status::OK) {
    *version = get.response.latest_version;
  } else {
    ADD_FAILURE() << "get_weights: " << get.response.status.message;
    return false;
  }
  if (out) *out = get;
  return true;
}

TEST(LearnerCrashRestart, WeightsEqualTheReplayOfAcceptedFeedbackAfterKills) {
  ros::NodeHandle pnh("~");
  std::string task_file;
  ASSERT_TRUE(pnh.getParam("task_file", task_file));
  const int feedbacks = pnh.param("feedbacks", 200);
  const int kills = pnh.param("kills", 3);
  const int seed = pnh.param("seed", 7);
  ASSERT_TRUE(test_support::waitForService(learnerService(learner_names::kFeedbackService), 60.0));
  std::string store_dir;
  ASSERT_TRUE(
      ros::param::get(std::string("/") + learner_names::kNodeName + "/" + learner_names::kStoreDirParam, store_dir));

  // Exactly what the node sees: the scene and trajectories after a round trip through the messages.
  const coactive_msgs::Scene scene_msg = conversions::toMsg(test_support::loadTask(task_file));
  const Scene scene = conversions::sceneFromMsg(scene_msg).value();
  std::vector<coactive_msgs::Trajectory> candidate_msgs;
  std::vector<Trajectory> candidates;
  for (const Trajectory& t : test_support::syntheticCandidates(scene, 16, static_cast<std::uint64_t>(seed))) {
    candidate_msgs.push_back(conversions::toMsg(t));
    candidates.push_back(conversions::trajectoryFromMsg(candidate_msgs.back()).value());
  }
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::vector<std::pair<int, int>> plan;
  for (int i = 0; i < feedbacks; ++i) {
    int shown = static_cast<int>(rng() % candidates.size());
    int better = static_cast<int>((shown + 1 + rng() % (candidates.size() - 1)) % candidates.size());
    plan.emplace_back(shown, better);
  }
  std::vector<int> kill_points;
  for (int k = 0; k < kills; ++k)
    kill_points.push_back((k + 1) * feedbacks / (kills + 1) + static_cast<int>(rng() % 10));

  const std::string profile = "crash_test_" + std::to_string(seed);
  std::uint64_t version = 0;
  ASSERT_TRUE(latestVersion(profile, &version));
  ASSERT_EQ(version, 0u) << "the store directory must be fresh";

  std::vector<int> applied;  // plan indices in the order the store applied them
  int unacknowledged_but_applied = 0;
  int transport_failures = 0;
  {
    Killer killer(store_dir, kill_points, static_cast<std::uint64_t>(seed) * 31);
    int i = 0;
    while (i < feedbacks) {
      coactive_msgs::SubmitFeedback fb;
      fb.request.profile = profile;
      fb.request.scene = scene_msg;
      fb.request.shown = candidate_msgs[plan[i].first];
      fb.request.better = candidate_msgs[plan[i].second];
      fb.request.type = static_cast<std::uint8_t>(i % 3);
      if (ros::service::call(learnerService(learner_names::kFeedbackService), fb)) {
        ASSERT_EQ(fb.response.status.code, coactive_msgs::Status::OK) << fb.response.status.message;
        ASSERT_EQ(fb.response.version, version + 1);
        version = fb.response.version;
        applied.push_back(i++);
        killer.acknowledged(static_cast<int>(applied.size()));
        continue;
      }
      // The node died during the call: after the restart, the version tells whether the record was durable.
      ++transport_failures;
      std::uint64_t now = 0;
      ASSERT_TRUE(test_support::waitForService(learnerService(learner_names::kFeedbackService), 60.0));
      ASSERT_TRUE(latestVersion(profile, &now));
      ASSERT_GE(now, version) << "an acknowledged feedback was lost";
      ASSERT_LE(now, version + 1);
      if (now == version + 1) {
        ++unacknowledged_but_applied;
        version = now;
        applied.push_back(i++);
        killer.acknowledged(static_cast<int>(applied.size()));
      }
    }
    std::vector<pid_t> killed = killer.killed();
    EXPECT_EQ(static_cast<int>(killed.size()), kills) << "every kill point was reached and a node was killed";
    for (std::size_t k = 1; k < killed.size(); ++k) EXPECT_NE(killed[k], killed[k - 1]) << "a respawned node";
  }
  ROS_INFO("%zu feedbacks applied, %d calls cut by a kill, %d of them durable before the kill", applied.size(),
           transport_failures, unacknowledged_but_applied);

  // Replay: w = sum over the applied feedbacks, in order, of phi(better) - phi(shown).
  FeatureExtractor extractor;
  auto prepared = PreparedScene::make(scene).value();
  std::vector<Eigen::VectorXd> phi(candidates.size(), Eigen::VectorXd(kFeatureDim));
  for (std::size_t c = 0; c < candidates.size(); ++c)
    ASSERT_TRUE(extractor.compute(*prepared, candidates[c], phi[c]).ok());
  std::vector<double> object(kObjectObjectDim, 0.0);
  std::vector<double> environment(kEnvironmentDim, 0.0);
  for (int i : applied) {
    const Eigen::VectorXd delta = phi[plan[i].second] - phi[plan[i].first];
    for (int k = 0; k < kObjectObjectDim; ++k) object[k] += delta[k];
    for (int k = 0; k < kEnvironmentDim; ++k) environment[k] += delta[kObjectObjectDim + k];
  }
  coactive_msgs::GetWeights get;
  ASSERT_TRUE(latestVersion(profile, &version, &get));
  EXPECT_EQ(version, static_cast<std::uint64_t>(feedbacks));
  ASSERT_EQ(get.response.weights.object_object.size(), object.size());
  ASSERT_EQ(get.response.weights.environment.size(), environment.size());
  EXPECT_EQ(std::memcmp(get.response.weights.object_object.data(), object.data(), object.size() * sizeof(double)), 0);
  EXPECT_EQ(
      std::memcmp(get.response.weights.environment.data(), environment.data(), environment.size() * sizeof(double)), 0);

  // The kept corrections survive a kill: the newest ones are the last four distinct corrected trajectories.
  const pid_t holder = lockHolder(store_dir);
  ASSERT_TRUE(alive(holder));
  ASSERT_EQ(::kill(holder, SIGKILL), 0);
  for (int i = 0; i < 600 && alive(holder); ++i) ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(latestVersion(profile, &version));  // waits for the respawned node
  EXPECT_NE(lockHolder(store_dir), holder);
  std::vector<std::string> expected;
  for (auto it = applied.rbegin(); it != applied.rend() && expected.size() < 4; ++it) {
    if (*it % 3 == 0) continue;  // re-rank picks are not kept
    const std::string& id = candidate_msgs[plan[*it].second].id;
    if (std::find(expected.begin(), expected.end(), id) == expected.end()) expected.push_back(id);
  }
  coactive_msgs::GetKeptCorrections kept;
  kept.request.profile = profile;
  kept.request.scene = scene_msg;
  ASSERT_TRUE(test_support::waitForService(learnerService(learner_names::kGetKeptCorrectionsService), 60.0));
  ASSERT_TRUE(ros::service::call(learnerService(learner_names::kGetKeptCorrectionsService), kept));
  ASSERT_EQ(kept.response.status.code, coactive_msgs::Status::OK) << kept.response.status.message;
  std::vector<std::string> kept_ids;
  for (const coactive_msgs::Trajectory& t : kept.response.trajectories) {
    kept_ids.push_back(t.id);
    const auto same = std::find_if(candidate_msgs.begin(), candidate_msgs.end(),
                                   [&](const coactive_msgs::Trajectory& c) { return c.id == t.id; });
    ASSERT_NE(same, candidate_msgs.end());
    EXPECT_EQ(same->joint_trajectory.points.size(), t.joint_trajectory.points.size());
    for (std::size_t i = 0; i < t.joint_trajectory.points.size(); ++i) {
      EXPECT_EQ(same->joint_trajectory.points[i].positions, t.joint_trajectory.points[i].positions) << t.id;
    }
  }
  EXPECT_EQ(kept_ids, expected);

  // No file is torn: every journal (live and archived) decodes to its end, every snapshot decodes, no temp file.
  int journals = 0;
  int snapshots = 0;
  int side_files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(store_dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    std::uint64_t number = 0;
    std::string bytes;
    ASSERT_TRUE(store::io::readFile(entry.path().string(), &bytes).ok());
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    if (store::parseJournalFileName(name, &number)) {
      ++journals;
      auto scan = store::scanJournal(bytes);
      ASSERT_TRUE(scan.ok()) << name << ": " << scan.status().toString();
      EXPECT_FALSE(scan->damaged) << name << " is torn at offset " << scan->damage.offset;
    } else if (store::parseSnapshotFileName(name, &number)) {
      ++snapshots;
      EXPECT_TRUE(store::decodeSnapshot(bytes).ok()) << name;
    } else if (name.find(".corrupt-") != std::string::npos) {
      ++side_files;
    }
  }
  EXPECT_GE(journals, 1);
  EXPECT_GE(snapshots, 1);
  ROS_INFO("store: %d journals, %d snapshots, %d torn tails kept aside by recovery", journals, snapshots, side_files);
  if (!HasFailure()) test_support::removeTemporaryStore(store_dir);
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_learner_crash_restart");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
