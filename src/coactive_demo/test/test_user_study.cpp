// The online user study's loop (coactive_demo/user_study.h) on fake services: what the users do, what reaches the
// learner, the proposals that satisfy them, the rows and files it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "carry.h"
#include "coactive_core/testing.h"
#include "coactive_demo/user_study.h"

namespace coactive {
namespace demo {
namespace {

double tiltOf(const Trajectory& t) {
  double most = 0.0;
  for (const Waypoint& w : t.waypoints) most = std::max(most, Eigen::AngleAxisd(w.object.rotation()).angle());
  return most;
}

/// A learner with one feature (tilt) and a proposer that straightens the seed once the learner dislikes tilt.
class TiltServices : public CoactiveServices {
 public:
  Result<std::vector<Trajectory>> sampleTrajectories(const Scene& scene, const SamplingSettings& settings) override {
    std::vector<Trajectory> set;
    for (std::uint32_t i = 0; i < settings.count; ++i) {
      set.push_back(carry("t" + std::to_string(i), 0.9 - 0.1 * i));
      set.back().scene_id = scene.id;
    }
    return set;
  }
  Result<TrajectoryRanking> rankTrajectories(const std::string& profile, const Scene&,
                                             const std::vector<Trajectory>& set) override {
    TrajectoryRanking r;
    for (const Trajectory& t : set) r.scores.push_back(-weight[profile] * tiltOf(t));
    r.order.resize(set.size());
    std::iota(r.order.begin(), r.order.end(), 0);
    std::stable_sort(r.order.begin(), r.order.end(),
                     [&](std::size_t a, std::size_t b) { return r.scores[a] > r.scores[b]; });
    r.weight_version = version;
    return r;
  }
  Result<std::uint64_t> submitFeedback(const std::string& profile, const Scene&, const Trajectory& shown,
                                       const Trajectory& better, FeedbackType type) override {
    types.push_back(type);
    feedback_profiles.push_back(profile);
    weight[profile] += tiltOf(shown) - tiltOf(better);
    return ++version;
  }
  Result<CorrectionResult> correctWaypoints(const Scene&, const Trajectory&, const CorrectionRequest&) override {
    ++corrections;
    return Status::error(StatusCode::kTargetUnreachable, "fake: out of reach");
  }
  Result<std::uint64_t> resetWeights(const std::string& profile) override {
    resets.push_back(profile);
    weight[profile] = 0.0;
    return Status::error(StatusCode::kUnknownProfile, "fake: never learned");  // as a fresh learner answers
  }
  Result<std::vector<Trajectory>> keptCorrections(const std::string&, const Scene&) override {
    return std::vector<Trajectory>{};
  }
  Result<std::vector<Trajectory>> proposeTrajectories(const std::string& profile, const Scene& scene,
                                                      const std::vector<Trajectory>& seeds,
                                                      const std::vector<std::vector<std::size_t>>&,
                                                      std::uint32_t) override {
    ++proposals;
    std::vector<Trajectory> out;
    if (weight[profile] <= 0.0) return out;
    for (const Trajectory& s : seeds) {
      out.push_back(carry(s.id + "_p", 0.0));
      out.back().scene_id = scene.id;
    }
    return out;
  }

  std::map<std::string, double> weight;
  std::vector<FeedbackType> types;
  std::vector<std::string> feedback_profiles, resets;
  int corrections = 0, proposals = 0;
  std::uint64_t version = 0;
};

std::vector<Scene> twoTasks() {
  Scene a = testing::makeScene();
  a.id = "test/a";
  Scene b = testing::makeScene();
  b.id = "test/b";
  return {a, b};
}

UserStudySettings careful() {
  UserStudySettings s;
  s.profiles = {"careful"};
  s.judgement_noise = 0.0;
  s.sampling.count = 4;
  s.learner_suffix = "@test";
  return s;
}

TEST(UserStudy, AProposalForTheLearnedScoreSatisfiesTheUser) {
  TiltServices services;
  Result<std::vector<StudyTaskRow>> rows = runUserStudy(services, twoTasks(), careful(), {});
  ASSERT_TRUE(rows.ok()) << rows.status().toString();
  ASSERT_EQ(rows->size(), 2u);
  const StudyTaskRow& first = rows->front();
  // Nothing learned: the sampled order; rank 2 (less tilted) is better, the click teaches "less tilt", and the
  // proposal (straightened) then ranks first and satisfies.
  EXPECT_EQ(first.profile, "careful");
  EXPECT_EQ(first.rerank, 1);
  EXPECT_EQ(first.corrections, 0);
  EXPECT_TRUE(first.satisfied) << first.end_reason;
  EXPECT_TRUE(first.satisfiable);
  EXPECT_EQ(first.final_origin, "proposed");
  EXPECT_EQ(first.last_label, 5);
  EXPECT_LT(first.first_label, 5);
  EXPECT_GE(first.proposals, 1);
  // The second task starts from the learned weights: its first ranking already has the proposal on top.
  const StudyTaskRow& second = rows->back();
  EXPECT_TRUE(second.satisfied);
  EXPECT_EQ(second.rerank + second.corrections, 0);
  EXPECT_EQ(second.first_label, 5);
  ASSERT_EQ(services.resets, std::vector<std::string>{"study_careful@test"});
  EXPECT_EQ(services.feedback_profiles, std::vector<std::string>{"study_careful@test"});
  EXPECT_EQ(services.types, std::vector<FeedbackType>{FeedbackType::kRerank});
}

TEST(UserStudy, WithoutProposalsAndAnUnreachableCorrectionTheUserGivesUp) {
  TiltServices services;
  UserStudySettings settings = careful();
  settings.propose_seeds = 0;
  Result<std::vector<StudyTaskRow>> rows = runUserStudy(services, twoTasks(), settings, {});
  ASSERT_TRUE(rows.ok()) << rows.status().toString();
  const StudyTaskRow& first = rows->front();
  EXPECT_FALSE(first.satisfied);
  EXPECT_FALSE(first.satisfiable);  // no sampled carry is upright enough
  EXPECT_EQ(first.final_origin, "sampled");
  EXPECT_EQ(first.proposals, 0);
  EXPECT_GT(services.corrections, 0);  // the user tried to correct before giving up
  EXPECT_EQ(services.proposals, 0);
  EXPECT_NE(first.end_reason.find("no waypoint correction"), std::string::npos) << first.end_reason;
}

TEST(UserStudy, EveryProfileTeachesItsOwnLearnerProfileInASeededOrder) {
  UserStudySettings settings = careful();
  settings.profiles = {};  // all five
  std::vector<Scene> tasks = twoTasks();
  Scene c = testing::makeScene();
  c.id = "test/c";
  tasks.push_back(c);
  TiltServices a, b;
  Result<std::vector<StudyTaskRow>> first = runUserStudy(a, tasks, settings, {});
  Result<std::vector<StudyTaskRow>> again = runUserStudy(b, tasks, settings, {});
  ASSERT_TRUE(first.ok() && again.ok());
  ASSERT_EQ(first->size(), 15u);
  EXPECT_EQ(a.resets.size(), 5u);
  std::map<std::string, std::vector<std::string>> seen;
  for (std::size_t i = 0; i < first->size(); ++i) {
    const StudyTaskRow& r = first.value()[i];
    EXPECT_EQ(r.order, static_cast<int>(i % 3));
    seen[r.profile].push_back(r.task);
    EXPECT_EQ(r.task, again.value()[i].task);  // deterministic
    EXPECT_EQ(r.satisfied, again.value()[i].satisfied);
    EXPECT_EQ(r.rerank, again.value()[i].rerank);
  }
  ASSERT_EQ(seen.size(), 5u);
  for (auto& [profile, order] : seen) {
    std::sort(order.begin(), order.end());
    EXPECT_EQ(order, (std::vector<std::string>{"test/a", "test/b", "test/c"})) << profile;
    EXPECT_EQ(std::count(a.resets.begin(), a.resets.end(), "study_" + profile + "@test"), 1);
  }
}

TEST(UserStudy, BadSettingsAreRefusedBeforeAnythingIsReset) {
  TiltServices services;
  UserStudySettings settings = careful();
  settings.profiles = {"nobody"};
  EXPECT_EQ(runUserStudy(services, twoTasks(), settings, {}).status().code, StatusCode::kInvalidArgument);
  settings = careful();
  settings.browse_pages = -1;
  EXPECT_EQ(runUserStudy(services, twoTasks(), settings, {}).status().code, StatusCode::kInvalidArgument);
  EXPECT_TRUE(services.resets.empty());
}

TEST(UserStudy, WritesOneCsvRowPerUserAndTaskAndASummary) {
  TiltServices services;
  Result<std::vector<StudyTaskRow>> rows = runUserStudy(services, twoTasks(), careful(), {});
  ASSERT_TRUE(rows.ok());
  const std::string dir = ::testing::TempDir() + "/user_study_test";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(writeUserStudy(dir, "test study", careful(), rows.value(), 1.0).ok());
  std::ifstream csv(dir + "/study.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("profile,task,order,rerank,corrections,failed,satisfied", 0), 0u);
  EXPECT_EQ(lines[1].rfind("careful,test/", 0), 0u);
  std::ifstream md(dir + "/summary.md");
  const std::string summary((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("# test study"), std::string::npos);
  EXPECT_NE(summary.find("| careful | 2 | 0.5 | 0.0 | 0 | 1.00 | 1.00 | "), std::string::npos) << summary;
  EXPECT_FALSE(writeUserStudy(dir + "/missing/dir", "x", careful(), rows.value(), 1.0).ok());
}

}  // namespace
}  // namespace demo
}  // namespace coactive
