// learner_node on a damaged weight store, the node started, SIGKILLed and restarted by this test: (A) a feedback
// whose trajectory string holds a valid journal record, its append torn by the kill, restarts with every
// acknowledged version; (B) a journal truncated mid-file or deleted makes the node refuse to start naming
// coactive_store_tool repair, and after the repair it starts and never reuses a version number.
#include <coactive_msgs/GetWeights.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "coactive_learner/feature_layout.h"
#include "coactive_learner/names.h"
#include "coactive_learner/store_format.h"
#include "coactive_learner/store_io.h"
#include "coactive_ros/conversions.h"
#include "coactive_tests/support.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;
namespace n = learner_names;
using test_support::learnerService;

const std::string kBinDir = COACTIVE_LEARNER_BIN_DIR;

/// Runs a program with its stdout and stderr in `log`; returns the child's pid.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  pid_t pid = ::fork();
  if (pid != 0) return pid;
  int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
  }
  ::setenv("ROS_IP", "127.0.0.1", 0);  // as launch/learner.launch: loopback unless told otherwise
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  _exit(127);
}

/// Waits up to `seconds` for a child to exit; its exit code, or -1 if it still runs (-2 if killed by a signal).
int waitExit(pid_t pid, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// learner_node on one store directory, started and stopped by the test.
class Learner {
 public:
  explicit Learner(std::string store_dir) : dir_(std::move(store_dir)), log_(dir_ + ".log") {}
  ~Learner() { kill(SIGKILL); }

  /// Starts the node; with `expect_up`, waits until its feedback service answers.
  void start() {
    pid_ = spawn({kBinDir + "/learner_node", std::string("__name:=") + n::kNodeName, "_store_dir:=" + dir_,
                  "_snapshot_every:=0", "_threads:=2"},
                 log_);
    ASSERT_GT(pid_, 0);
  }
  /// Every service the test calls is advertised (the node advertises them one after another).
  bool waitUp() {
    return test_support::waitForService(learnerService(n::kFeedbackService), 60.0) &&
           test_support::waitForService(learnerService(n::kGetWeightsService), 60.0);
  }
  void kill(int signal) {
    if (pid_ <= 0) return;
    ::kill(pid_, signal);
    EXPECT_NE(waitExit(pid_, 30.0), -1) << "learner_node did not stop";
    pid_ = -1;
  }
  /// The exit code of a node that stops by itself within 60 s (-1: still running).
  int exitCode() {
    const int code = waitExit(pid_, 60.0);
    if (code != -1) pid_ = -1;
    return code;
  }
  const std::string& dir() const { return dir_; }
  std::string log() const { return readText(log_); }
  std::string journal() const {
    for (const auto& entry : fs::directory_iterator(dir_)) {
      std::uint64_t first = 0;
      if (store::parseJournalFileName(entry.path().filename().string(), &first)) return entry.path().string();
    }
    return "";
  }

 private:
  std::string dir_;
  std::string log_;
  pid_t pid_ = -1;
};

class LearnerStoreDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    std::string task_file;
    ASSERT_TRUE(pnh.getParam("task_file", task_file));
    scene_ = conversions::toMsg(test_support::loadTask(task_file));
    const Scene scene = conversions::sceneFromMsg(scene_).value();
    for (const Trajectory& t : test_support::syntheticCandidates(scene, 8, 5))
      candidates_.push_back(conversions::toMsg(t));
  }

  std::string storeDir(const std::string& name) const {
    return "/tmp/coactive_damage_store_" + name + "_" + std::to_string(::getpid());
  }

  coactive_msgs::SubmitFeedback feedback(int i) const {
    coactive_msgs::SubmitFeedback srv;
    srv.request.profile = profile_;
    srv.request.scene = scene_;
    srv.request.shown = candidates_[i % candidates_.size()];
    srv.request.better = candidates_[(i + 3) % candidates_.size()];
    srv.request.type = coactive_msgs::SubmitFeedback::Request::RERANK;
    return srv;
  }

  /// Submits a feedback; its version (0 after a failure, recorded).
  std::uint64_t submit(coactive_msgs::SubmitFeedback& srv) {
    if (!ros::service::call(learnerService(n::kFeedbackService), srv)) {
      ADD_FAILURE() << "feedback call failed";
      return 0;
    }
    EXPECT_EQ(srv.response.status.code, coactive_msgs::Status::OK) << srv.response.status.message;
    return srv.response.version;
  }

  coactive_msgs::GetWeights get(std::uint64_t version, bool latest) const {
    coactive_msgs::GetWeights srv;
    srv.request.profile = profile_;
    srv.request.version = version;
    srv.request.latest = latest;
    EXPECT_TRUE(ros::service::call(learnerService(n::kGetWeightsService), srv));
    return srv;
  }

  /// Valid encoded journal records that would continue the store as version `version`, seq `seq`: one frame in the
  /// current format and one in format 1 (what the store wrote before format 2).
  std::string forgedRecords(std::uint64_t seq, std::uint64_t version) const {
    store::Record record;
    record.seq = seq;
    record.profile = profile_;
    record.weights.version = version;
    record.weights.change = WeightChange::kSet;
    record.weights.object.assign(kObjectObjectDim, 1.0);
    record.weights.environment.assign(kEnvironmentDim, 1.0);
    return store::encodeRecord(record) + store::encodeRecord(record, store::kLegacyFormatVersion);
  }

  /// (B): damage makes the node refuse to start naming the tool; the tool repairs; no version is reused.
  void expectRefusalThenRepair(Learner& learner, std::uint64_t max_acked_version) {
    const std::size_t log_start = learner.log().size();
    learner.start();
    EXPECT_EQ(learner.exitCode(), 1) << "learner_node must refuse a damaged store";
    const std::string log = learner.log().substr(log_start);
    EXPECT_NE(log.find("is damaged"), std::string::npos) << log;
    const std::string repair = kBinDir + "/coactive_store_tool repair " + learner.dir();
    EXPECT_NE(log.find(repair), std::string::npos) << "names the exact repair command:\n" << log;
    EXPECT_NE(log.find("coactive_store_tool check " + learner.dir()), std::string::npos) << log;

    pid_t tool = spawn({kBinDir + "/coactive_store_tool", "repair", learner.dir()}, learner.dir() + ".tool.log");
    ASSERT_EQ(waitExit(tool, 120.0), 0) << readText(learner.dir() + ".tool.log");
    EXPECT_NE(readText(learner.dir() + ".tool.log").find("REPAIRED"), std::string::npos);

    learner.start();
    ASSERT_TRUE(learner.waitUp()) << learner.log();
    coactive_msgs::GetWeights latest = get(0, true);
    if (latest.response.status.code == coactive_msgs::Status::OK) {
      EXPECT_LT(latest.response.latest_version, max_acked_version) << "versions were lost";
      coactive_msgs::GetWeights lost = get(max_acked_version, false);
      EXPECT_EQ(lost.response.status.code, coactive_msgs::Status::UNKNOWN_VERSION);
      EXPECT_NE(lost.response.status.message.find("lost in recovery"), std::string::npos)
          << lost.response.status.message;
    } else {
      EXPECT_EQ(latest.response.status.code, coactive_msgs::Status::UNKNOWN_PROFILE) << "nothing of it survived";
    }
    coactive_msgs::SubmitFeedback next = feedback(7);
    EXPECT_GT(submit(next), max_acked_version) << "a version number was reused";
  }

  std::string profile_ = "damage@test";
  coactive_msgs::Scene scene_;
  std::vector<coactive_msgs::Trajectory> candidates_;
};

TEST_F(LearnerStoreDamage, TornAppendOfAFeedbackCarryingAnEncodedRecordRestartsWithAllAcknowledged) {
  Learner learner(storeDir("embedded"));
  learner.start();
  ASSERT_TRUE(learner.waitUp()) << learner.log();
  for (int i = 0; i < 3; ++i) {
    coactive_msgs::SubmitFeedback fb = feedback(i);
    ASSERT_EQ(submit(fb), static_cast<std::uint64_t>(i + 1));
  }
  // Feedback 4 (acknowledged, kept) and 5 (in flight when the node dies) carry a record continuing the store.
  coactive_msgs::SubmitFeedback fourth = feedback(3);
  fourth.request.better.generator = forgedRecords(5, 5);
  fourth.request.request_id = "fourth";
  ASSERT_EQ(submit(fourth), 4u);
  const coactive_msgs::GetWeights acknowledged = get(0, true);
  coactive_msgs::SubmitFeedback fifth = feedback(4);
  const std::string forged = forgedRecords(5, 5);
  fifth.request.better.generator = forged;
  ASSERT_EQ(submit(fifth), 5u);
  learner.kill(SIGKILL);

  // The append of feedback 5 torn after the embedded record: what a kill inside its pwrite leaves.
  const std::string journal = learner.journal();
  std::string bytes;
  ASSERT_TRUE(store::io::readFile(journal, &bytes).ok());
  Result<store::JournalScan> scan = store::scanJournal(bytes);
  ASSERT_TRUE(scan.ok());
  ASSERT_EQ(scan->records.size(), 5u);
  const std::size_t embedded = bytes.find(forged, scan->offsets.back());
  ASSERT_NE(embedded, std::string::npos);
  ASSERT_LT(embedded + forged.size() + 1, bytes.size());
  fs::resize_file(journal, embedded + forged.size() + 1);

  learner.start();
  ASSERT_TRUE(learner.waitUp()) << "the node restarts:\n" << learner.log();
  const coactive_msgs::GetWeights restored = get(0, true);
  ASSERT_EQ(restored.response.status.code, coactive_msgs::Status::OK) << restored.response.status.message;
  EXPECT_EQ(restored.response.latest_version, 4u) << "every acknowledged version, not the forged record";
  ASSERT_EQ(restored.response.weights.object_object.size(), acknowledged.response.weights.object_object.size());
  EXPECT_EQ(
      std::memcmp(restored.response.weights.object_object.data(), acknowledged.response.weights.object_object.data(),
                  acknowledged.response.weights.object_object.size() * sizeof(double)),
      0);
  EXPECT_NE(learner.log().find("torn journal tail"), std::string::npos) << learner.log();
  for (std::uint64_t v = 1; v <= 4; ++v) EXPECT_EQ(get(v, false).response.status.code, coactive_msgs::Status::OK);

  coactive_msgs::SubmitFeedback retry = fourth;
  EXPECT_EQ(submit(retry), 4u) << "a retried request id gets its first version, across the restart";
  coactive_msgs::SubmitFeedback again = feedback(4);
  EXPECT_EQ(submit(again), 5u);

  learner.kill(SIGKILL);
  learner.start();
  ASSERT_TRUE(learner.waitUp()) << "and again:\n" << learner.log();
  EXPECT_EQ(get(0, true).response.latest_version, 5u);
  learner.kill(SIGINT);
  if (!HasFailure()) {
    test_support::removeTemporaryStore(learner.dir());
    fs::remove(learner.dir() + ".log");
  }
}

TEST_F(LearnerStoreDamage, TruncatedOrDeletedJournalRefusesToStartUntilRepairedWithoutReuse) {
  for (bool deleted : {false, true}) {
    SCOPED_TRACE(deleted ? "journal deleted" : "journal truncated mid-file");
    Learner learner(storeDir(deleted ? "deleted" : "truncated"));
    learner.start();
    ASSERT_TRUE(learner.waitUp()) << learner.log();
    for (int i = 0; i < 5; ++i) {
      coactive_msgs::SubmitFeedback fb = feedback(i);
      ASSERT_EQ(submit(fb), static_cast<std::uint64_t>(i + 1));
    }
    learner.kill(SIGKILL);
    const std::string journal = learner.journal();
    ASSERT_FALSE(journal.empty());
    if (deleted) {
      ASSERT_TRUE(fs::remove(journal));
    } else {
      std::string bytes;
      ASSERT_TRUE(store::io::readFile(journal, &bytes).ok());
      Result<store::JournalScan> scan = store::scanJournal(bytes);
      ASSERT_TRUE(scan.ok());
      ASSERT_EQ(scan->records.size(), 5u);
      fs::resize_file(journal, scan->offsets[1] + 100);
    }
    expectRefusalThenRepair(learner, 5);
    learner.kill(SIGINT);
    if (!HasFailure()) {
      test_support::removeTemporaryStore(learner.dir());
      fs::remove(learner.dir() + ".log");
      fs::remove(learner.dir() + ".tool.log");
    }
  }
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_learner_store_damage");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
