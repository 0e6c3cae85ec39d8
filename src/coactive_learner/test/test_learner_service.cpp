// LearnerService (learner_node's core without ROS): ranking, TPP feedback into the store, and every bad request
// getting its own status while the weights stay exactly as they were.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "coactive_learner/learner_service.h"
#include "coactive_learner/store_io.h"
#include "synthetic.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;

class LearnerServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "coactive_service_test_XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
    WeightStoreSettings store_settings;
    store_settings.dim_object = kObjectObjectDim;
    store_settings.dim_environment = kEnvironmentDim;
    auto store = WeightStore::open(dir_, store_settings);
    ASSERT_TRUE(store.ok()) << store.status().toString();
    service_ = std::make_unique<LearnerService>(std::move(store).value(), LearnerServiceSettings());
    scene_ = synthetic::groceryScene(synthetic::Held::kCupOfWater);
    scene_.id = "test/cup";
    candidates_ = synthetic::candidates(scene_, 12, 5);
    for (Trajectory& t : candidates_) {
      t.scene_id = scene_.id;
      t.waypoints[0].positions = scene_.start;
    }
  }
  void TearDown() override {
    service_.reset();
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// The current weights of `profile` as one vector (zeros for an unknown profile) and the version.
  std::pair<Eigen::VectorXd, std::uint64_t> current(const std::string& profile) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(kFeatureDim);
    auto v = service_->weights(profile, 0, true);
    if (!v.ok()) return {w, 0};
    for (int i = 0; i < kObjectObjectDim; ++i) w[i] = v.value()->object[i];
    for (int i = 0; i < kEnvironmentDim; ++i) w[kObjectObjectDim + i] = v.value()->environment[i];
    return {w, v.value()->version};
  }

  std::string dir_;
  std::unique_ptr<LearnerService> service_;
  Scene scene_;
  std::vector<Trajectory> candidates_;
};

TEST_F(LearnerServiceTest, UnknownProfileRanksWithZeroWeightsInTheSeededTieOrder) {
  auto ranked = service_->rank("nobody", scene_, candidates_, true);
  ASSERT_TRUE(ranked.ok()) << ranked.status().toString();
  EXPECT_EQ(ranked->weight_version, 0u);
  EXPECT_EQ(ranked->scores.cwiseAbs().maxCoeff(), 0.0);
  std::vector<std::uint32_t> tie = seededTieRank(candidates_.size(), service_->settings().tie_seed);
  for (std::size_t k = 0; k < ranked->order.size(); ++k) EXPECT_EQ(tie[ranked->order[k]], k);
  EXPECT_EQ(ranked->features.rows(), static_cast<Eigen::Index>(candidates_.size()));
  EXPECT_EQ(ranked->features.cols(), kFeatureDim);
  EXPECT_FALSE(service_->store().latest("nobody").ok()) << "ranking does not create a profile";
}

TEST_F(LearnerServiceTest, FeedbackAddsTheFeatureDifferenceAndRanksBetterAboveShown) {
  auto before = service_->rank("alice@baxter", scene_, candidates_, true);
  ASSERT_TRUE(before.ok());
  const std::uint32_t shown = before->order[0];
  const std::uint32_t better = before->order[2];
  auto v = service_->feedback("alice@baxter", scene_, candidates_[shown], candidates_[better], 0, "payload-bytes");
  ASSERT_TRUE(v.ok()) << v.status().toString();
  EXPECT_EQ(v.value()->version, 1u);
  EXPECT_EQ(v.value()->change, WeightChange::kRerank);

  const Eigen::VectorXd expected = before->features.row(better) - before->features.row(shown);
  EXPECT_EQ(current("alice@baxter").first, expected) << "w = 0 + phi(better) - phi(shown), exactly";

  auto after = service_->rank("alice@baxter", scene_, candidates_, false);
  ASSERT_TRUE(after.ok());
  EXPECT_EQ(after->weight_version, 1u);
  EXPECT_GT(after->scores[better], after->scores[shown]);
  const double sum = after->breakdown.row(better).sum();
  EXPECT_NEAR(sum, after->scores[better], 1e-9 * (1 + std::abs(sum))) << "breakdown adds up to the score";
  EXPECT_EQ(after->features.size(), 0) << "features only on request";

  ASSERT_TRUE(service_->feedback("alice@baxter", scene_, candidates_[shown], candidates_[better], 1, "").ok());
  EXPECT_EQ(current("alice@baxter").first, expected + expected);
}

TEST_F(LearnerServiceTest, FeedbackPayloadIsJournaled) {
  ASSERT_TRUE(service_->feedback("alice", scene_, candidates_[0], candidates_[1], 2, std::string("\0scene\1", 7)).ok());
  std::string journal;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    std::uint64_t first = 0;
    if (store::parseJournalFileName(entry.path().filename().string(), &first)) journal = entry.path().string();
  }
  std::string bytes;
  ASSERT_TRUE(store::io::readFile(journal, &bytes).ok());
  auto scan = store::scanJournal(bytes);
  ASSERT_TRUE(scan.ok());
  ASSERT_EQ(scan->records.size(), 1u);
  EXPECT_EQ(scan->records[0].payload, std::string("\0scene\1", 7));
  EXPECT_EQ(scan->records[0].weights.change, WeightChange::kInteractive);
}

TEST_F(LearnerServiceTest, RetriedFeedbackWithItsRequestIdLearnsOnce) {
  auto first = service_->feedback("alice", scene_, candidates_[0], candidates_[1], 0, "payload", "client-42");
  ASSERT_TRUE(first.ok()) << first.status().toString();
  const auto after_first = current("alice");
  auto retry = service_->feedback("alice", scene_, candidates_[0], candidates_[1], 0, "payload", "client-42");
  ASSERT_TRUE(retry.ok()) << retry.status().toString();
  EXPECT_EQ(retry.value()->version, first.value()->version);
  EXPECT_EQ(current("alice"), after_first) << "the retry learned nothing";
  auto other = service_->feedback("alice", scene_, candidates_[0], candidates_[1], 0, "payload", "client-43");
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other.value()->version, first.value()->version + 1);
}

TEST_F(LearnerServiceTest, AcceptedCorrectionsAreKeptForTheTaskAndForgottenWithTheWeightsTheyTaught) {
  WeightStoreSettings store_settings;
  store_settings.dim_object = kObjectObjectDim;
  store_settings.dim_environment = kEnvironmentDim;
  service_.reset();
  auto store = WeightStore::open(dir_, store_settings);
  ASSERT_TRUE(store.ok()) << store.status().toString();
  auto kept = KeptCorrections::open(dir_ + "/kept_corrections", KeptCorrectionSettings());
  ASSERT_TRUE(kept.ok()) << kept.status().toString();
  service_ =
      std::make_unique<LearnerService>(std::move(store).value(), LearnerServiceSettings(), std::move(kept).value());
  auto keptIds = [&](const Scene& scene) {
    auto listed = service_->keptCorrections("alice", scene);
    EXPECT_TRUE(listed.ok()) << listed.status().toString();
    std::vector<std::string> ids;
    for (const KeptCorrection& e : listed.value()) ids.push_back(e.trajectory.id);
    return ids;
  };
  ASSERT_TRUE(service_->feedback("alice", scene_, candidates_[0], candidates_[1], 0, "").ok());
  EXPECT_TRUE(keptIds(scene_).empty()) << "a re-rank pick is a candidate already";
  auto zero_g = service_->feedback("alice", scene_, candidates_[0], candidates_[2], 1, "");
  ASSERT_TRUE(zero_g.ok());
  auto interactive = service_->feedback("alice", scene_, candidates_[2], candidates_[3], 2, "");
  ASSERT_TRUE(interactive.ok());
  EXPECT_EQ(keptIds(scene_), (std::vector<std::string>{candidates_[3].id, candidates_[2].id}));
  auto listed = service_->keptCorrections("alice", scene_);
  EXPECT_EQ(listed->front().weight_version, interactive.value()->version);
  EXPECT_EQ(service_->keptCorrections("al/ice", scene_).status().code, StatusCode::kInvalidArgument);

  ASSERT_TRUE(service_->rollbackWeights("alice", zero_g.value()->version).ok());
  EXPECT_EQ(keptIds(scene_), (std::vector<std::string>{candidates_[2].id})) << "the rollback took back the drag";
  ASSERT_TRUE(service_->resetWeights("alice").ok());
  EXPECT_TRUE(keptIds(scene_).empty());
  EXPECT_EQ(service_->keptFailures(), 0u);
}

TEST_F(LearnerServiceTest, BadFeedbackGetsItsOwnStatusAndChangesNothing) {
  ASSERT_TRUE(service_->feedback("alice", scene_, candidates_[0], candidates_[1], 0, "").ok());
  const auto before = current("alice");

  Trajectory other_scene = candidates_[1];
  other_scene.scene_id = "test/other";
  Trajectory other_start = candidates_[1];
  other_start.waypoints[0].positions[3] += 0.5;
  Trajectory shorter = candidates_[1];
  shorter.waypoints.pop_back();
  Trajectory nan = candidates_[1];
  nan.waypoints[4].object.translation().x() = std::nan("");
  Trajectory far = candidates_[1];
  far.waypoints[7].tool.translation().z() = 850.0;  // millimetres where metres belong
  Trajectory renamed = candidates_[1];
  renamed.joint_names[2] = "elbow";
  Scene broken = scene_;
  broken.objects[1].id = broken.objects[2].id;
  Scene crowded = scene_;
  crowded.objects.resize(service_->settings().max_objects + 1, scene_.objects[1]);

  struct Case {
    const char* what;
    Result<WeightStore::VersionPtr> result;
    StatusCode code;
    const char* message_part;
  };
  const std::vector<Case> cases = {
      {"type 3", service_->feedback("alice", scene_, candidates_[0], candidates_[1], 3, ""),
       StatusCode::kInvalidFeedbackType, "type 3"},
      {"other scene", service_->feedback("alice", scene_, candidates_[0], other_scene, 0, ""),
       StatusCode::kSceneMismatch, "better 'candidate_1'.scene_id 'test/other'"},
      {"other start", service_->feedback("alice", scene_, candidates_[0], other_start, 0, ""),
       StatusCode::kSceneMismatch, "joint 'j3' differs by 0.5"},
      {"waypoint count", service_->feedback("alice", scene_, candidates_[0], shorter, 0, ""),
       StatusCode::kWaypointCountMismatch, "better has 29 waypoints, shown has 30"},
      {"same", service_->feedback("alice", scene_, candidates_[0], candidates_[0], 0, ""), StatusCode::kSameTrajectory,
       "identical"},
      {"NaN", service_->feedback("alice", scene_, candidates_[0], nan, 0, ""), StatusCode::kNonFinite, "waypoint 4"},
      {"far away", service_->feedback("alice", scene_, candidates_[0], far, 0, ""), StatusCode::kInvalidArgument,
       "waypoint 7: an annotated position is 850"},
      {"joint names", service_->feedback("alice", scene_, candidates_[0], renamed, 0, ""), StatusCode::kUnknownJoint,
       "joint_names[2] 'elbow'"},
      {"profile", service_->feedback("al/ice", scene_, candidates_[0], candidates_[1], 0, ""),
       StatusCode::kInvalidArgument, "'/'"},
      {"scene", service_->feedback("alice", broken, candidates_[0], candidates_[1], 0, ""), StatusCode::kDuplicateId,
       "used twice"},
      {"oversize", service_->feedback("alice", crowded, candidates_[0], candidates_[1], 0, ""),
       StatusCode::kRequestTooLarge, "scene.objects"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(c.result.status().code, c.code) << c.what << ": " << c.result.status().toString();
    EXPECT_NE(c.result.status().message.find(c.message_part), std::string::npos)
        << c.what << ": " << c.result.status().message;
  }
  EXPECT_EQ(current("alice"), before);
  EXPECT_EQ(service_->store().lastSeq(), 1u);
}

TEST_F(LearnerServiceTest, BadRankRequestsGetTheirOwnStatus) {
  std::vector<Trajectory> mixed = candidates_;
  mixed[3].waypoints.pop_back();
  std::vector<Trajectory> duplicate = candidates_;
  duplicate[4].id = duplicate[2].id;
  std::vector<Trajectory> foreign = candidates_;
  foreign[5].scene_id = "test/other";
  std::vector<Trajectory> too_many(service_->settings().max_trajectories + 1, candidates_[0]);
  EXPECT_EQ(service_->rank("alice", scene_, {}, false).status().code, StatusCode::kCountOutOfRange);
  EXPECT_EQ(service_->rank("alice", scene_, too_many, false).status().code, StatusCode::kRequestTooLarge);
  auto r = service_->rank("alice", scene_, mixed, false);
  EXPECT_EQ(r.status().code, StatusCode::kWaypointCountMismatch);
  EXPECT_NE(r.status().message.find("trajectories[3]"), std::string::npos) << r.status().message;
  EXPECT_EQ(service_->rank("alice", scene_, duplicate, false).status().code, StatusCode::kDuplicateId);
  EXPECT_EQ(service_->rank("alice", scene_, foreign, false).status().code, StatusCode::kSceneMismatch);
  EXPECT_EQ(service_->rank("", scene_, candidates_, false).status().code, StatusCode::kInvalidArgument);
}

TEST_F(LearnerServiceTest, WeightServicesCheckTheirArguments) {
  EXPECT_EQ(service_->weights("alice", 0, true).status().code, StatusCode::kUnknownProfile);
  EXPECT_EQ(service_->rollbackWeights("alice", 0).status().code, StatusCode::kUnknownProfile);
  std::vector<double> object(kObjectObjectDim, 0.5);
  std::vector<double> environment(kEnvironmentDim, -0.5);
  EXPECT_EQ(service_->setWeights("alice", object, std::vector<double>(74)).status().code,
            StatusCode::kDimensionMismatch);
  ASSERT_TRUE(service_->setWeights("alice", object, environment).ok());
  EXPECT_EQ(service_->rollbackWeights("alice", 2).status().code, StatusCode::kUnknownVersion);
  ASSERT_TRUE(service_->resetWeights("alice").ok());
  auto back = service_->rollbackWeights("alice", 1);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.value()->version, 3u);
  EXPECT_EQ(service_->weights("alice", 3, false).value()->object, object);
  EXPECT_EQ(service_->weights("alice", 2, false).value()->object, std::vector<double>(kObjectObjectDim, 0.0));
}

TEST_F(LearnerServiceTest, ConcurrentRanksDuringFeedbackNeverFail) {
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 20; ++i) {
        if (!service_->rank("alice", scene_, candidates_, false).ok()) ++failures;
      }
    });
  }
  for (int i = 0; i < 10; ++i) {
    if (!service_->feedback("alice", scene_, candidates_[i % 12], candidates_[(i + 5) % 12], 0, "").ok()) ++failures;
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(current("alice").second, 10u);
}

}  // namespace
}  // namespace coactive

namespace coactive {
namespace {

TEST_F(LearnerServiceTest, ScaledLearnerStepsByTheDifferenceOverTheSquaredScales) {
  WeightStoreSettings store_settings;
  store_settings.dim_object = kObjectObjectDim;
  store_settings.dim_environment = kEnvironmentDim;
  const std::string dir = dir_ + "/scaled";
  fs::create_directories(dir);
  auto store = WeightStore::open(dir, store_settings);
  ASSERT_TRUE(store.ok());
  LearnerServiceSettings settings;
  settings.learner = "tpp_scaled";
  settings.feature_scales.assign(kFeatureDim, 0.5);
  settings.feature_scales[3] = 0.0;
  LearnerService scaled(std::move(store).value(), settings);
  auto ranked = service_->rank("alice", scene_, candidates_, true);
  ASSERT_TRUE(ranked.ok());
  auto v = scaled.feedback("alice", scene_, candidates_[1], candidates_[4], 0, "");
  ASSERT_TRUE(v.ok()) << v.status().toString();
  const Eigen::VectorXd delta = ranked->features.row(4) - ranked->features.row(1);
  for (int i = 0; i < kFeatureDim; ++i) {
    const double w = i < kObjectObjectDim ? v.value()->object[i] : v.value()->environment[i - kObjectObjectDim];
    ASSERT_NEAR(w, i == 3 ? 0.0 : delta[i] * 4.0, 1e-9 * (1.0 + std::abs(delta[i] * 4.0))) << "feature " << i;
  }
  // It ranks with the stored weights as TPP does: the better trajectory now scores above the shown one.
  auto after = scaled.rank("alice", scene_, candidates_, false);
  ASSERT_TRUE(after.ok());
  EXPECT_GT(after->scores[4], after->scores[1]);
}

TEST(LearnerServiceSettingsTest, LearnerAndScalesAreValidated) {
  LearnerServiceSettings s;
  EXPECT_TRUE(s.validate().ok());
  s.learner = "svm";
  EXPECT_NE(s.validate().message.find("tpp or tpp_scaled"), std::string::npos);
  s.learner = "tpp_scaled";
  EXPECT_NE(s.validate().message.find("0 values, expected"), std::string::npos) << s.validate().message;
  s.feature_scales.assign(kFeatureDim, 1.0);
  EXPECT_TRUE(s.validate().ok());
  s.feature_scales[0] = -1.0;
  EXPECT_FALSE(s.validate().ok());
}

TEST(LearnerRecordTest, TheStoreRecordsItsLearnerAndRefusesASilentChange) {
  std::string pattern = (fs::temp_directory_path() / "coactive_learner_record_XXXXXX").string();
  const std::string dir = ::mkdtemp(pattern.data());
  LearnerServiceSettings paper;
  LearnerServiceSettings scaled;
  scaled.learner = "tpp_scaled";
  scaled.feature_scales.assign(kFeatureDim, 2.0);
  const LearnerRecord tpp_record = LearnerRecord::of(paper), scaled_record = LearnerRecord::of(scaled);
  EXPECT_EQ(tpp_record.scales_digest, "-");
  EXPECT_EQ(scaled_record.scales_digest.size(), 16u);
  scaled.feature_scales[7] = 2.5;
  EXPECT_NE(LearnerRecord::of(scaled).scales_digest, scaled_record.scales_digest) << "other scales, other record";

  // A store with weights but no record was written by TPP: continuing with TPP writes the record.
  ASSERT_TRUE(reconcileLearnerRecord(dir, tpp_record, true, false).ok());
  Result<LearnerRecord> read = readLearnerRecord(dir);
  ASSERT_TRUE(read.ok()) << read.status().toString();
  EXPECT_EQ(read->learner, "tpp");
  // Another learner on these weights is refused, naming both, and the record stays.
  const Status refused = reconcileLearnerRecord(dir, scaled_record, true, false);
  EXPECT_EQ(refused.code, StatusCode::kInvalidArgument);
  EXPECT_NE(refused.message.find("learner tpp "), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("learner tpp_scaled"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("allow_learner_change"), std::string::npos);
  EXPECT_EQ(readLearnerRecord(dir)->learner, "tpp");
  // Allowed explicitly: rewritten, and the old record is reported.
  std::string previous;
  ASSERT_TRUE(reconcileLearnerRecord(dir, scaled_record, true, true, &previous).ok());
  EXPECT_NE(previous.find("learner tpp\n"), std::string::npos);
  EXPECT_TRUE(readLearnerRecord(dir).value() == scaled_record);
  // A damaged record is an error, not a silent default.
  { std::ofstream(dir + "/" + kLearnerRecordFile) << "garbage"; }
  EXPECT_EQ(reconcileLearnerRecord(dir, scaled_record, true, false).code, StatusCode::kStoreError);
  // A fresh empty store takes any learner.
  const std::string fresh = dir + "/fresh";
  fs::create_directories(fresh);
  ASSERT_TRUE(reconcileLearnerRecord(fresh, scaled_record, false, false).ok());
  EXPECT_EQ(readLearnerRecord(fresh)->learner, "tpp_scaled");
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace coactive
