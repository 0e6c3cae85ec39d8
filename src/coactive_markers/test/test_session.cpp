// The interaction session against fake planner/learner services: what each command sends, and that failures change
// nothing.
#include <gtest/gtest.h>

#include <numeric>

#include "coactive_core/testing.h"
#include "coactive_markers/session.h"

namespace coactive {
namespace markers {
namespace {

/// A planner and a perceptron-style learner on one feature (mean object height), recording every call.
class FakeServices : public CoactiveServices {
 public:
  struct FeedbackCall {
    std::string shown, better;
    FeedbackType type;
  };

  Result<std::vector<Trajectory>> sampleTrajectories(const Scene&, const SamplingSettings& settings) override {
    ++sample_calls;
    last_seed = settings.seed;
    if (fail_sample) return Status::error(StatusCode::kPlanningFailed, "fake planner failure");
    std::vector<Trajectory> set;
    for (std::uint32_t i = 0; i < settings.count; ++i) {
      set.push_back(testing::makeTrajectory("t" + std::to_string(i), 12, 0.05 * i));
    }
    return set;
  }

  Result<TrajectoryRanking> rankTrajectories(const std::string&, const Scene&,
                                             const std::vector<Trajectory>& set) override {
    ++rank_calls;
    if (fail_rank) return Status::error(StatusCode::kInternalError, "fake learner failure");
    TrajectoryRanking r;
    for (const auto& t : set) r.scores.push_back(weight * height(t) - 1e-6 * static_cast<double>(r.scores.size()));
    r.order.resize(set.size());
    std::iota(r.order.begin(), r.order.end(), 0);
    std::stable_sort(r.order.begin(), r.order.end(),
                     [&](std::size_t a, std::size_t b) { return r.scores[a] > r.scores[b]; });
    if (broken_order) r.order.back() = r.order.front();
    r.weight_version = version;
    return r;
  }

  Result<std::uint64_t> submitFeedback(const std::string& profile, const Scene&, const Trajectory& shown,
                                       const Trajectory& better, FeedbackType type) override {
    if (fail_feedback) return Status::error(StatusCode::kSceneMismatch, "fake rejection");
    last_profile = profile;
    feedback.push_back({shown.id, better.id, type});
    if (type != FeedbackType::kRerank) kept.push_back(better);
    weight += height(better) - height(shown);
    return ++version;
  }

  Result<CorrectionResult> correctWaypoints(const Scene&, const Trajectory& trajectory,
                                            const CorrectionRequest& request) override {
    correction_bases.push_back(trajectory.id);
    correction_targets.push_back(request.targets.size());
    stop_at_contact.push_back(request.stop_at_contact);
    if (fail_correct) return Status::error(StatusCode::kTargetUnreachable, "fake IK failure");
    CorrectionResult result;
    result.trajectory = trajectory;
    for (const WaypointTarget& target : request.targets) {
      if (target.mode != WaypointTarget::Mode::kToolPose) return Status::error(StatusCode::kInvalidArgument, "mode");
      last_tool_pose = target.tool_pose;
      result.trajectory.waypoints[target.waypoint].tool = target.tool_pose;
      result.trajectory.waypoints[target.waypoint].object = target.tool_pose * Eigen::Translation3d(0.0, 0.0, 0.08);
    }
    return result;
  }

  Result<std::uint64_t> resetWeights(const std::string&) override {
    weight = 0.0;
    return ++version;
  }

  /// Keeps what a learner keeps: every accepted correction (not re-rank picks), per scene id.
  Result<std::vector<Trajectory>> keptCorrections(const std::string&, const Scene& scene) override {
    if (fail_kept) return Status::error(StatusCode::kStoreError, "fake damaged file");
    std::vector<Trajectory> result;
    for (auto it = kept.rbegin(); it != kept.rend(); ++it) {
      if (it->scene_id == scene.id) result.push_back(*it);
    }
    return result;
  }

  /// A proposer that lifts each seed by 1 cm per call (improving under the fake score once the weight is positive).
  Result<std::vector<Trajectory>> proposeTrajectories(const std::string&, const Scene&,
                                                      const std::vector<Trajectory>& seeds,
                                                      const std::vector<std::vector<std::size_t>>& held,
                                                      std::uint32_t) override {
    propose_held.push_back(held);
    propose_seeds.push_back({});
    for (const Trajectory& t : seeds) propose_seeds.back().push_back(t.id);
    if (fail_propose) return Status::error(StatusCode::kInternalError, "fake proposer failure");
    std::vector<Trajectory> out;
    for (const Trajectory& t : seeds) {
      Trajectory lifted = t;
      for (Waypoint& w : lifted.waypoints) w.object.translation().z() += 0.01;
      lifted.id = t.id + "_p";
      out.push_back(lifted);
    }
    return out;
  }

  static double height(const Trajectory& t) {
    double sum = 0.0;
    for (const auto& w : t.waypoints) sum += w.object.translation().z();
    return sum / static_cast<double>(t.size());
  }

  double weight = -0.01;  // starts preferring low carries
  std::uint64_t version = 0;
  int sample_calls = 0, rank_calls = 0;
  std::uint32_t last_seed = 0;
  std::string last_profile;
  std::vector<FeedbackCall> feedback;
  std::vector<std::string> correction_bases;
  std::vector<std::size_t> correction_targets;  ///< targets per correction request
  std::vector<bool> stop_at_contact;            ///< ... and whether it asked to stop at contact
  Eigen::Isometry3d last_tool_pose = Eigen::Isometry3d::Identity();
  std::vector<Trajectory> kept;
  bool fail_sample = false, fail_rank = false, fail_feedback = false, fail_correct = false, broken_order = false;
  bool fail_kept = false, fail_propose = false;
  std::vector<std::vector<std::string>> propose_seeds;              ///< the seed ids of every propose call
  std::vector<std::vector<std::vector<std::size_t>>> propose_held;  ///< the held waypoints of every propose call
};

class SessionTest : public ::testing::Test {
 protected:
  SessionTest() : session_(services_, settings()) {}
  static SessionSettings settings() {
    SessionSettings s;
    s.profile = "alice@pr2";
    s.sampling.count = 6;
    return s;
  }
  std::vector<std::string> topIds() const {
    std::vector<std::string> ids;
    for (const Trajectory* t : session_.top(3)) ids.push_back(t->id);
    return ids;
  }

  FakeServices services_;
  InteractionSession session_;
  Scene scene_ = testing::makeScene();
};

TEST_F(SessionTest, StartTaskSamplesAndRanks) {
  ASSERT_TRUE(session_.startTask(scene_, 7).ok());
  EXPECT_EQ(services_.last_seed, 7u);
  EXPECT_EQ(session_.candidates().size(), 6u);
  EXPECT_EQ(topIds(), (std::vector<std::string>{"t0", "t1", "t2"}));
  EXPECT_EQ(session_.feedbackCount(), 0);
}

TEST_F(SessionTest, PreferSendsRerankWithTopAsShownAndMovesTheClickedUp) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  const std::uint64_t before = session_.revision();
  const Status status = session_.prefer(3);
  ASSERT_TRUE(status.ok()) << status.toString();
  ASSERT_EQ(services_.feedback.size(), 1u);
  EXPECT_EQ(services_.feedback[0].shown, "t0");
  EXPECT_EQ(services_.feedback[0].better, "t2");
  EXPECT_EQ(services_.feedback[0].type, FeedbackType::kRerank);
  EXPECT_EQ(services_.last_profile, "alice@pr2");
  EXPECT_EQ(session_.ranking().weight_version, 1u);
  EXPECT_GT(session_.revision(), before);
  EXPECT_EQ(session_.feedbackCount(), 1);
  // The fake learner's weight turned positive: higher carries now lead, t2 is above t0.
  const auto ids = topIds();
  EXPECT_EQ(std::find(ids.begin(), ids.end(), "t0"), ids.end());
}

TEST_F(SessionTest, ProposalsForTheLearnedPreferencesJoinAfterFeedbackAndReplaceTheEarlierOnes) {
  SessionSettings s = settings();
  s.propose_seeds = 2;
  InteractionSession session(services_, s);
  ASSERT_TRUE(session.startTask(scene_, 1).ok());
  EXPECT_TRUE(services_.propose_seeds.empty()) << "nothing learned yet: no proposals at the start";
  ASSERT_TRUE(session.prefer(3).ok());  // the fake weight turns positive: higher carries lead
  ASSERT_EQ(services_.propose_seeds.size(), 1u);
  EXPECT_EQ(services_.propose_seeds[0].size(), 2u);
  ASSERT_EQ(session.proposedIds().size(), 2u);
  EXPECT_EQ(session.candidates().size(), 8u);
  // The lifted proposals now lead the ranking.
  EXPECT_NE(std::find(session.proposedIds().begin(), session.proposedIds().end(), session.topTrajectory()->id),
            session.proposedIds().end());
  // The next feedback proposes from candidates that are not proposals, and the new proposals replace the old.
  ASSERT_TRUE(session.prefer(2).ok());
  ASSERT_EQ(services_.propose_seeds.size(), 2u);
  for (const std::string& id : services_.propose_seeds[1]) EXPECT_EQ(id.find("_p"), std::string::npos) << id;
  EXPECT_EQ(session.proposedIds().size(), 2u);
  EXPECT_EQ(session.candidates().size(), 8u);
  // A proposer failure keeps the ranking and says so.
  services_.fail_propose = true;
  const Status failed = session.prefer(2);
  ASSERT_TRUE(failed.ok()) << failed.toString();
  EXPECT_NE(failed.message.find("no proposals"), std::string::npos) << failed.message;
  EXPECT_EQ(session.ranking().order.size(), session.candidates().size());
  // At the start of a task the profile has learned for, the robot proposes at once.
  services_.fail_propose = false;
  ASSERT_TRUE(session.startTask(scene_, 2).ok());
  EXPECT_EQ(services_.propose_seeds.size(), 4u);
  EXPECT_EQ(session.proposedIds().size(), 2u);
}

// A proposal the person clicked past or corrected is not made again from its seed during the visit: optimised
// under the updated weights it would come back on top however often the person said it is worse.
TEST_F(SessionTest, ASeedWhoseProposalThePersonPassedOverSeedsNoFurtherProposalThisVisit) {
  SessionSettings s = settings();
  s.propose_seeds = 1;
  InteractionSession session(services_, s);
  ASSERT_TRUE(session.startTask(scene_, 1).ok());
  ASSERT_TRUE(session.prefer(3).ok());  // the fake weight turns positive: the highest carry leads, and is proposed
  ASSERT_EQ(services_.propose_seeds.size(), 1u);
  const std::string first_seed = services_.propose_seeds[0].at(0);
  ASSERT_EQ(session.topTrajectory()->id, first_seed + "_p") << "its lifted proposal leads";
  ASSERT_TRUE(session.prefer(2).ok());  // the person clicks past that proposal
  ASSERT_EQ(services_.propose_seeds.size(), 2u);
  const std::string second_seed = services_.propose_seeds[1].at(0);
  EXPECT_NE(second_seed, first_seed);
  EXPECT_NE(session.topTrajectory()->id, first_seed + "_p");
  // The seed itself is still a candidate, ranked like any other (here above the second seed's proposal).
  EXPECT_EQ(session.topTrajectory()->id, first_seed);
  // A new visit starts afresh: the same seed is proposed at once, and its proposal leads.
  ASSERT_TRUE(session.startTask(scene_, 1).ok());
  ASSERT_EQ(services_.propose_seeds.size(), 3u);
  EXPECT_EQ(services_.propose_seeds[2].at(0), first_seed);
  ASSERT_EQ(session.topTrajectory()->id, first_seed + "_p");
  // A correction of the proposal on top passes its seed over too.
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() = Eigen::Vector3d(0.5, 0.0, 0.1);
  ASSERT_TRUE(session.correctWaypoint(6, object).ok());
  ASSERT_TRUE(session.submitCorrection().ok());
  ASSERT_EQ(services_.propose_seeds.size(), 4u);
  EXPECT_NE(services_.propose_seeds[3].at(0), first_seed);
}

// Right after a correction the robot refines that correction, with the waypoints the person moved held (the dragged
// ones; for a zero-G push those it moved at least half as far as the farthest), and nothing else; after other
// feedback its own candidates seed again. Corrections kept from earlier visits are shown as made and seed nothing.
TEST_F(SessionTest, AfterACorrectionTheRobotRefinesItWithWhatThePersonMovedHeld) {
  SessionSettings s = settings();
  s.propose_seeds = 2;
  InteractionSession session(services_, s);
  ASSERT_TRUE(session.startTask(scene_, 1).ok());
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() = Eigen::Vector3d(0.5, 0.0, 3.0);  // far higher than every sampled carry
  ASSERT_TRUE(session.correctWaypoint(6, object).ok());
  const std::string corrected = session.correction()->corrected.id;
  ASSERT_TRUE(session.submitCorrection().ok());
  ASSERT_FALSE(services_.propose_seeds.empty());
  EXPECT_EQ(services_.propose_seeds.back(), (std::vector<std::string>{corrected}));
  EXPECT_EQ(services_.propose_held.back(), (std::vector<std::vector<std::size_t>>{{6}}));
  ASSERT_EQ(session.topTrajectory()->id, corrected + "_p") << "the lifted refinement of the correction leads";
  // A zero-G push on that refinement: the push alone is refined, with the waypoints it moved most held.
  Trajectory zero_g = *session.topTrajectory();
  zero_g.id = "pushed";
  zero_g.waypoints[4].object.translation().z() += 0.3;
  zero_g.waypoints[5].object.translation().z() += 0.1;  // less than half as far: free
  zero_g.waypoints[6].object.translation().z() += 0.2;
  ASSERT_TRUE(session.addExternalCorrection(zero_g).ok());
  EXPECT_EQ(services_.propose_seeds.back(), (std::vector<std::string>{"pushed"}));
  EXPECT_EQ(services_.propose_held.back(), (std::vector<std::vector<std::size_t>>{{4, 6}}));
  // A re-rank after it: the robot's own candidates seed again, with nothing held, never the person's corrections.
  ASSERT_EQ(session.topTrajectory()->id, "pushed_p");
  ASSERT_TRUE(session.prefer(2).ok());
  const std::vector<std::string> own = services_.propose_seeds.back();
  EXPECT_EQ(own.size(), 2u);
  for (const std::string& id : own) {
    EXPECT_TRUE(id != "pushed" && id != corrected && id.find("_p") == std::string::npos) << id;
  }
  EXPECT_TRUE(services_.propose_held.back().empty());
  // Next visit: the submitted correction is kept (the fake learner never saw the robot's), and is no seed; the
  // robot's own candidates are, with nothing held.
  ASSERT_TRUE(session.startTask(scene_, 2).ok());
  ASSERT_EQ(session.keptIds(), (std::vector<std::string>{corrected}));
  EXPECT_EQ(services_.propose_seeds.back().size(), 2u);
  for (const std::string& id : services_.propose_seeds.back()) {
    EXPECT_EQ(std::find(session.keptIds().begin(), session.keptIds().end(), id), session.keptIds().end()) << id;
  }
  EXPECT_TRUE(services_.propose_held.back().empty());
}

// A correction whose re-rank fails gets no refinement round; the next feedback is not "right after" it, so the
// robot's own candidates seed that round, not the stale correction.
TEST_F(SessionTest, ACorrectionWhoseRerankFailedIsNotRefinedLater) {
  SessionSettings s = settings();
  s.propose_seeds = 2;
  InteractionSession session(services_, s);
  ASSERT_TRUE(session.startTask(scene_, 1).ok());
  Trajectory zero_g = *session.topTrajectory();
  zero_g.id = "pushed";
  zero_g.waypoints[4].object.translation().z() += 0.3;
  const std::size_t rounds_before = services_.propose_seeds.size();
  services_.fail_rank = true;
  EXPECT_EQ(session.addExternalCorrection(zero_g).code, StatusCode::kInternalError);
  EXPECT_EQ(services_.propose_seeds.size(), rounds_before) << "no proposal round without a ranking";
  services_.fail_rank = false;
  ASSERT_TRUE(session.showOtherPaths().ok());
  ASSERT_TRUE(session.prefer(4).ok());
  ASSERT_GT(services_.propose_seeds.size(), rounds_before);
  for (const std::string& id : services_.propose_seeds.back()) EXPECT_NE(id, "pushed");
  EXPECT_TRUE(services_.propose_held.back().empty());
}

TEST_F(SessionTest, PreferOnTopOrHiddenRankSendsNothing) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  EXPECT_EQ(session_.prefer(1).code, StatusCode::kIndexOutOfRange);
  EXPECT_EQ(session_.prefer(4).code, StatusCode::kIndexOutOfRange);
  EXPECT_TRUE(services_.feedback.empty());
}

TEST_F(SessionTest, ShowOtherPathsPagesDownTheRankingBesideTheTop) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());  // 6 candidates, the fake ranks them t0 .. t5
  EXPECT_EQ(session_.shownRanks(), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_TRUE(session_.hasOtherPaths());
  const std::uint64_t before = session_.revision();
  ASSERT_TRUE(session_.showOtherPaths().ok());
  EXPECT_GT(session_.revision(), before);
  EXPECT_EQ(session_.shownRanks(), (std::vector<std::size_t>{1, 4, 5}));
  std::vector<std::string> ids;
  for (const Trajectory* t : session_.shown()) ids.push_back(t->id);
  EXPECT_EQ(ids, (std::vector<std::string>{"t0", "t3", "t4"}));
  // Ranks 2-3 are no longer shown, 4 is.
  EXPECT_EQ(session_.prefer(2).code, StatusCode::kIndexOutOfRange);
  EXPECT_TRUE(services_.feedback.empty());
  ASSERT_TRUE(session_.showOtherPaths().ok());
  EXPECT_EQ(session_.shownRanks(), (std::vector<std::size_t>{1, 6}));  // the last page holds one path
  EXPECT_FALSE(session_.hasOtherPaths());
  EXPECT_EQ(session_.showOtherPaths().code, StatusCode::kIndexOutOfRange);
  EXPECT_EQ(session_.shownRanks(), (std::vector<std::size_t>{1, 6}));
  // A click on a shown lower rank is re-rank feedback against the top; the new ranking shows ranks 1-3 again.
  ASSERT_TRUE(session_.prefer(6).ok());
  ASSERT_EQ(services_.feedback.size(), 1u);
  EXPECT_EQ(services_.feedback[0].shown, "t0");
  EXPECT_EQ(services_.feedback[0].better, "t5");
  EXPECT_EQ(session_.shownRanks(), (std::vector<std::size_t>{1, 2, 3}));
}

TEST_F(SessionTest, RejectedFeedbackChangesNothing) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  const auto ids = topIds();
  const std::uint64_t revision = session_.revision();
  services_.fail_feedback = true;
  EXPECT_EQ(session_.prefer(2).code, StatusCode::kSceneMismatch);
  EXPECT_EQ(topIds(), ids);
  EXPECT_EQ(session_.revision(), revision);
  EXPECT_EQ(session_.feedbackCount(), 0);
}

TEST_F(SessionTest, FailedTaskLoadKeepsThePreviousTask) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  Scene other = scene_;
  other.id = "test/other";
  services_.fail_sample = true;
  EXPECT_FALSE(session_.startTask(other, 2).ok());
  EXPECT_EQ(session_.scene().id, scene_.id);
  services_.fail_sample = false;
  services_.broken_order = true;
  EXPECT_EQ(session_.startTask(other, 2).code, StatusCode::kInternalError);
  EXPECT_EQ(session_.scene().id, scene_.id);
}

TEST_F(SessionTest, CorrectionConvertsObjectPoseToToolPoseAndAccumulates) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() = Eigen::Vector3d(0.5, 0.1, 0.4);
  ASSERT_TRUE(session_.correctWaypoint(5, object).ok());
  EXPECT_TRUE(services_.last_tool_pose.translation().isApprox(Eigen::Vector3d(0.5, 0.1, 0.32)));
  ASSERT_TRUE(session_.correction().has_value());
  const std::string first_id = session_.correction()->corrected.id;
  EXPECT_NE(first_id, "t0");
  EXPECT_EQ(session_.correction()->moved, (std::vector<std::size_t>{5}));
  ASSERT_TRUE(session_.correctWaypoint(7, object).ok());
  // Drags accumulate as targets of one deformation of the top trajectory, not as corrections of corrections.
  EXPECT_EQ(services_.correction_bases.back(), "t0");
  EXPECT_EQ(services_.correction_targets.back(), 2u);
  EXPECT_EQ(session_.correction()->moved, (std::vector<std::size_t>{5, 7}));
  EXPECT_NE(session_.correction()->corrected.id, first_id);
  // Dragging waypoint 5 again replaces its target.
  ASSERT_TRUE(session_.correctWaypoint(5, object).ok());
  EXPECT_EQ(services_.correction_targets.back(), 2u);
  EXPECT_EQ(session_.correction()->moved, (std::vector<std::size_t>{5, 7}));
  // A drag is a hand: every request asks the planner to stop a target at contact instead of refusing it.
  EXPECT_EQ(services_.stop_at_contact, std::vector<bool>(services_.stop_at_contact.size(), true));
  EXPECT_FALSE(services_.stop_at_contact.empty());
}

TEST_F(SessionTest, PreviewShowsTheDeformationWithoutCommittingIt) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() = Eigen::Vector3d(0.5, 0.1, 0.4);
  ASSERT_TRUE(session_.previewWaypoint(5, object).ok());
  ASSERT_TRUE(session_.preview().has_value());
  EXPECT_FALSE(session_.correction().has_value());
  EXPECT_EQ(session_.preview()->moved, (std::vector<std::size_t>{5}));
  ASSERT_TRUE(session_.correctWaypoint(5, object).ok());
  EXPECT_FALSE(session_.preview().has_value());
  ASSERT_TRUE(session_.previewWaypoint(8, object).ok());
  EXPECT_EQ(session_.preview()->moved, (std::vector<std::size_t>{5, 8}));
  EXPECT_EQ(session_.correction()->moved, (std::vector<std::size_t>{5}));
  services_.fail_correct = true;
  EXPECT_FALSE(session_.previewWaypoint(9, object).ok());
  EXPECT_EQ(session_.preview()->moved, (std::vector<std::size_t>{5, 8})) << "a failed preview keeps the last one";
}

TEST_F(SessionTest, CorrectionOfStartGoalOrMissingWaypointRefused) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  EXPECT_EQ(session_.correctWaypoint(0, pose).code, StatusCode::kIndexOutOfRange);
  EXPECT_EQ(session_.correctWaypoint(11, pose).code, StatusCode::kIndexOutOfRange);
  EXPECT_EQ(session_.correctWaypoint(40, pose).code, StatusCode::kIndexOutOfRange);
  EXPECT_TRUE(services_.correction_bases.empty());
  services_.fail_correct = true;
  EXPECT_EQ(session_.correctWaypoint(3, pose).code, StatusCode::kTargetUnreachable);
  EXPECT_FALSE(session_.correction().has_value());
}

TEST_F(SessionTest, SubmitSendsInteractiveAndAddsTheCorrectedCandidate) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  EXPECT_EQ(session_.submitCorrection().code, StatusCode::kInvalidArgument);
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() = Eigen::Vector3d(0.5, 0.0, 0.9);
  ASSERT_TRUE(session_.correctWaypoint(6, object).ok());
  const std::string corrected_id = session_.correction()->corrected.id;
  const Status status = session_.submitCorrection();
  ASSERT_TRUE(status.ok()) << status.toString();
  ASSERT_EQ(services_.feedback.size(), 1u);
  EXPECT_EQ(services_.feedback[0].type, FeedbackType::kInteractive);
  EXPECT_EQ(services_.feedback[0].shown, "t0");
  EXPECT_EQ(services_.feedback[0].better, corrected_id);
  EXPECT_EQ(session_.candidates().size(), 7u);
  EXPECT_EQ(session_.candidates().back().id, corrected_id);
  EXPECT_FALSE(session_.correction().has_value());
}

TEST_F(SessionTest, ExternalCorrectionJoinsWithAUniqueIdAndReranks) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  const int ranks = services_.rank_calls;
  Trajectory zero_g = testing::makeTrajectory("t3", 12, 0.9);
  ASSERT_TRUE(session_.addExternalCorrection(zero_g).ok());
  EXPECT_EQ(session_.candidates().size(), 7u);
  EXPECT_EQ(session_.candidates().back().id, "t3_2");
  EXPECT_EQ(session_.feedbackCount(), 1);
  EXPECT_EQ(services_.rank_calls, ranks + 1);
  EXPECT_TRUE(services_.feedback.empty());  // the robot already sent it
  zero_g.scene_id = "elsewhere";
  EXPECT_EQ(session_.addExternalCorrection(zero_g).code, StatusCode::kSceneMismatch);
  EXPECT_EQ(session_.addExternalCorrection(testing::makeTrajectory("short", 5, 0.1)).code,
            StatusCode::kWaypointCountMismatch);
  EXPECT_EQ(session_.candidates().size(), 7u);
}

TEST_F(SessionTest, ASubmittedCorrectionIsOfferedAgainOnTheNextVisitAndLeads) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() = Eigen::Vector3d(0.5, 0.0, 3.0);  // far higher than every sampled carry
  ASSERT_TRUE(session_.correctWaypoint(6, object).ok());
  const std::string corrected_id = session_.correction()->corrected.id;
  ASSERT_TRUE(session_.submitCorrection().ok());

  // Another visit of the task: a fresh sample (other seed) plus the kept correction, which the learned (positive)
  // height weight puts on top.
  const Status again = session_.startTask(scene_, 2);
  ASSERT_TRUE(again.ok()) << again.toString();
  EXPECT_NE(again.message.find("1 correction kept"), std::string::npos) << again.message;
  EXPECT_EQ(session_.candidates().size(), 7u);
  EXPECT_EQ(session_.keptIds(), (std::vector<std::string>{corrected_id}));
  ASSERT_NE(session_.topTrajectory(), nullptr);
  EXPECT_EQ(session_.topTrajectory()->id, corrected_id);

  // A correction of the kept one gets an id of its own (the learner keeps corrections by id).
  ASSERT_TRUE(session_.correctWaypoint(5, object).ok());
  ASSERT_TRUE(session_.submitCorrection().ok());
  EXPECT_NE(services_.feedback.back().better, corrected_id);
  EXPECT_EQ(session_.feedbackCount(), 1);

  // Another task sees none of them; an unavailable list is noted, and the task still loads.
  Scene other = scene_;
  other.id = "test/other_task";
  ASSERT_TRUE(session_.startTask(other, 3).ok());
  EXPECT_TRUE(session_.keptIds().empty());
  services_.fail_kept = true;
  const Status noted = session_.startTask(scene_, 4);
  ASSERT_TRUE(noted.ok()) << noted.toString();
  EXPECT_NE(noted.message.find("kept corrections unavailable: fake damaged file"), std::string::npos);
  EXPECT_EQ(session_.candidates().size(), 6u);
}

TEST_F(SessionTest, PreferDiscardsAPendingCorrection) {
  ASSERT_TRUE(session_.startTask(scene_, 1).ok());
  ASSERT_TRUE(session_.correctWaypoint(4, Eigen::Isometry3d::Identity()).ok());
  ASSERT_TRUE(session_.prefer(2).ok());
  EXPECT_FALSE(session_.correction().has_value());
  EXPECT_FALSE(session_.discardCorrection());
}

}  // namespace
}  // namespace markers
}  // namespace coactive
