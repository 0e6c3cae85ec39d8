// Kept corrections: exact round trips, newest first with a per-task cap, scene identity by content, survival of a
// reopen, forgetting after a reset or rollback, and damage that is set aside loudly without touching other tasks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "coactive_learner/kept_corrections.h"
#include "synthetic.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;

class KeptCorrectionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "coactive_kept_test_XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
    scene_ = synthetic::groceryScene(synthetic::Held::kCupOfWater);
    scene_.id = "test/cup";
    candidates_ = synthetic::candidates(scene_, 6, 3);
    for (Trajectory& t : candidates_) t.scene_id = scene_.id;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::unique_ptr<KeptCorrections> open(std::size_t max_per_task = 3) {
    KeptCorrectionSettings settings;
    settings.max_per_task = max_per_task;
    auto kept = KeptCorrections::open(dir_ + "/kept", settings);
    EXPECT_TRUE(kept.ok()) << kept.status().toString();
    return kept.ok() ? std::move(kept).value() : nullptr;
  }
  std::vector<std::string> ids(const std::vector<KeptCorrection>& entries) {
    std::vector<std::string> out;
    for (const KeptCorrection& e : entries) out.push_back(e.trajectory.id);
    return out;
  }
  std::vector<std::string> listedIds(const KeptCorrections& kept, const std::string& profile, const Scene& scene) {
    auto listed = kept.list(profile, scene);
    EXPECT_TRUE(listed.ok()) << listed.status().toString();
    return listed.ok() ? ids(listed.value()) : std::vector<std::string>{"<error>"};
  }
  std::vector<fs::path> keptFiles(const std::string& profile) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir_ + "/kept/" + profile)) files.push_back(entry.path());
    return files;
  }

  std::string dir_;
  Scene scene_;
  std::vector<Trajectory> candidates_;
};

void expectSameTrajectory(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.scene_id, b.scene_id);
  EXPECT_EQ(a.generator, b.generator);
  EXPECT_EQ(a.joint_names, b.joint_names);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Waypoint& p = a.waypoints[i];
    const Waypoint& q = b.waypoints[i];
    EXPECT_EQ(p.time, q.time);
    EXPECT_EQ(p.positions, q.positions);
    EXPECT_EQ(p.velocities, q.velocities);
    EXPECT_EQ(p.accelerations, q.accelerations);
    EXPECT_EQ(p.tool.matrix(), q.tool.matrix());
    EXPECT_EQ(p.object.matrix(), q.object.matrix());
    EXPECT_EQ(p.shoulder, q.shoulder);
    EXPECT_EQ(p.elbow, q.elbow);
    EXPECT_EQ(p.wrist, q.wrist);
  }
}

TEST_F(KeptCorrectionsTest, TrajectoryEncodingRoundTripsExactlyAndRejectsEveryTruncation) {
  Trajectory timed = candidates_[2];
  for (Waypoint& w : timed.waypoints) {
    w.velocities = 0.5 * w.positions;
    w.accelerations = -0.25 * w.positions;
  }
  for (const Trajectory& t : {candidates_[2], timed}) {
    auto decoded = decodeKeptTrajectory(encodeKeptTrajectory(t));
    ASSERT_TRUE(decoded.ok()) << decoded.status().toString();
    expectSameTrajectory(decoded.value(), t);
  }
  const std::string bytes = encodeKeptTrajectory(timed);
  for (std::size_t cut = 0; cut < bytes.size(); cut += 7) {
    EXPECT_FALSE(decodeKeptTrajectory(bytes.substr(0, cut)).ok()) << "cut at " << cut;
  }
  std::string lying = bytes;
  lying[0] = '\xff';  // the id's length field claims far more than the bytes hold
  lying[3] = '\x7f';
  EXPECT_EQ(decodeKeptTrajectory(lying).status().code, StatusCode::kStoreError);
}

TEST_F(KeptCorrectionsTest, KeepsNewestFirstUpToTheCapAndSurvivesAReopen) {
  {
    auto kept = open(3);
    for (std::size_t i = 0; i < 4; ++i) ASSERT_TRUE(kept->keep("alice", scene_, candidates_[i], i + 1).ok());
    EXPECT_EQ(listedIds(*kept, "alice", scene_),
              (std::vector<std::string>{candidates_[3].id, candidates_[2].id, candidates_[1].id}));
    // The same id again replaces the earlier copy (a retried feedback) and moves it to the front.
    ASSERT_TRUE(kept->keep("alice", scene_, candidates_[1], 5).ok());
    EXPECT_EQ(listedIds(*kept, "alice", scene_),
              (std::vector<std::string>{candidates_[1].id, candidates_[3].id, candidates_[2].id}));
  }
  auto reopened = open(3);
  auto listed = reopened->list("alice", scene_);
  ASSERT_TRUE(listed.ok());
  ASSERT_EQ(listed->size(), 3u);
  EXPECT_EQ(listed->front().weight_version, 5u);
  expectSameTrajectory(listed->front().trajectory, candidates_[1]);
  EXPECT_TRUE(listedIds(*reopened, "bob", scene_).empty()) << "profiles are apart";
}

TEST_F(KeptCorrectionsTest, OnlyTheSameTaskInTheSameSceneIsOffered) {
  auto kept = open();
  ASSERT_TRUE(kept->keep("alice", scene_, candidates_[0], 1).ok());
  Scene other_task = scene_;
  other_task.id = "test/other";
  EXPECT_TRUE(listedIds(*kept, "alice", other_task).empty());
  Scene moved = scene_;
  moved.objects[1].pose.translation().x() += 0.05;  // the same task with an object elsewhere
  EXPECT_TRUE(listedIds(*kept, "alice", moved).empty());
  Scene noisy = scene_;
  noisy.objects[1].pose.translation().x() += 1e-7;  // conversion noise is the same scene
  EXPECT_EQ(listedIds(*kept, "alice", noisy), (std::vector<std::string>{candidates_[0].id}));
  EXPECT_NE(sceneFingerprint(scene_), sceneFingerprint(moved));
  Scene renamed = scene_;
  renamed.held.name = "another cup";  // free text is not part of the scene's content
  EXPECT_EQ(sceneFingerprint(scene_), sceneFingerprint(renamed));
}

TEST_F(KeptCorrectionsTest, ForgetAfterTakesBackWhatLaterVersionsKept) {
  auto kept = open(4);
  Scene second = scene_;
  second.id = "test/second";
  ASSERT_TRUE(kept->keep("alice", scene_, candidates_[0], 2).ok());
  ASSERT_TRUE(kept->keep("alice", scene_, candidates_[1], 5).ok());
  ASSERT_TRUE(kept->keep("alice", second, candidates_[2], 7).ok());
  ASSERT_TRUE(kept->keep("bob", scene_, candidates_[3], 9).ok());
  auto forgotten = kept->forgetAfter("alice", 4);  // a rollback to version 4
  ASSERT_TRUE(forgotten.ok());
  EXPECT_EQ(forgotten.value(), 2u);
  EXPECT_EQ(listedIds(*kept, "alice", scene_), (std::vector<std::string>{candidates_[0].id}));
  EXPECT_TRUE(listedIds(*kept, "alice", second).empty());
  forgotten = kept->forgetAfter("alice", 0);  // a reset
  ASSERT_TRUE(forgotten.ok());
  EXPECT_EQ(forgotten.value(), 1u);
  EXPECT_TRUE(listedIds(*kept, "alice", scene_).empty());
  EXPECT_EQ(listedIds(*kept, "bob", scene_), (std::vector<std::string>{candidates_[3].id}));
  EXPECT_EQ(kept->forgetAfter("nobody", 0).value(), 0u);
}

TEST_F(KeptCorrectionsTest, ADamagedFileIsSetAsideLoudlyAndTheTaskStartsAfresh) {
  auto kept = open();
  Scene second = scene_;
  second.id = "test/second";
  ASSERT_TRUE(kept->keep("alice", scene_, candidates_[0], 1).ok());
  ASSERT_TRUE(kept->keep("alice", second, candidates_[1], 2).ok());
  // Flip one byte of the first task's file.
  fs::path damaged;
  for (const fs::path& file : keptFiles("alice")) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.find(scene_.id) != std::string::npos && bytes.find(second.id) == std::string::npos) damaged = file;
  }
  ASSERT_FALSE(damaged.empty());
  {
    std::fstream f(damaged, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x5a');
  }
  auto listed = kept->list("alice", scene_);
  ASSERT_EQ(listed.status().code, StatusCode::kStoreError);
  EXPECT_NE(listed.status().message.find("fails its CRC"), std::string::npos) << listed.status().message;
  EXPECT_NE(listed.status().message.find(".corrupt-1"), std::string::npos) << listed.status().message;
  EXPECT_TRUE(fs::exists(damaged.string() + ".corrupt-1"));
  EXPECT_TRUE(listedIds(*kept, "alice", scene_).empty()) << "set aside, not read again";
  EXPECT_EQ(listedIds(*kept, "alice", second), (std::vector<std::string>{candidates_[1].id})) << "other tasks kept";
  ASSERT_TRUE(kept->keep("alice", scene_, candidates_[2], 3).ok());
  EXPECT_EQ(listedIds(*kept, "alice", scene_), (std::vector<std::string>{candidates_[2].id}));
}

TEST_F(KeptCorrectionsTest, ACapOfZeroKeepsNothing) {
  auto kept = open(0);
  ASSERT_TRUE(kept->keep("alice", scene_, candidates_[0], 1).ok());
  EXPECT_TRUE(listedIds(*kept, "alice", scene_).empty());
}

}  // namespace
}  // namespace coactive
