// The demo's simulated person: judging a ranking with s*, and choosing satisfied / prefer / correct / give up.
#include <gtest/gtest.h>

#include "carry.h"
#include "coactive_core/testing.h"
#include "coactive_demo/demo_user.h"

namespace coactive {
namespace demo {
namespace {

DemoUser makeUser() {
  DemoUserSettings settings;
  settings.judgement_noise = 0.0;
  Result<DemoUser> user = DemoUser::create(settings, {});
  if (!user.ok()) throw std::runtime_error(user.status().toString());
  return user.value();
}

const sim::WaypointCorrector kUnreachable = [](const Trajectory&, const CorrectionRequest&) {
  return Result<Trajectory>(Status::error(StatusCode::kTargetUnreachable, "test"));
};

TEST(DemoUser, JudgesTheRankingWithTrueLabels) {
  const DemoUser user = makeUser();
  const Scene scene = testing::makeScene();
  const RankingQuality good = user.judge(scene, {carry("upright", 0.0), carry("tilted", 1.2)});
  EXPECT_EQ(good.top_label, 5);
  EXPECT_DOUBLE_EQ(good.ndcg_at_1, 1.0);
  const RankingQuality bad = user.judge(scene, {carry("tilted", 1.2), carry("upright", 0.0)});
  EXPECT_LT(bad.top_label, 5);
  EXPECT_LT(bad.ndcg_at_1, 0.5);
  EXPECT_GT(bad.best_score, bad.top_score);
  EXPECT_EQ(good.best_rank, 1);
  EXPECT_EQ(bad.best_rank, 2);
}

TEST(DemoUser, SatisfiedWithAGoodTop) {
  DemoUser user = makeUser();
  const Decision d = user.decide(testing::makeScene(), {carry("upright", 0.0), carry("tilted", 1.2)}, 0, kUnreachable);
  EXPECT_EQ(d.kind, Decision::Kind::kSatisfied) << d.reason;
}

TEST(DemoUser, PrefersTheFirstBetterShownRank) {
  DemoUser user = makeUser();
  const Decision d = user.decide(testing::makeScene(),
                                 {carry("tilted", 1.2), carry("worse", 1.5), carry("upright", 0.0), carry("u2", 0.0)},
                                 0, kUnreachable);
  ASSERT_EQ(d.kind, Decision::Kind::kPrefer) << d.reason;
  EXPECT_EQ(d.rank, 3);
}

TEST(DemoUser, NeverClicksAHiddenRank) {
  DemoUser user = makeUser();
  const Decision d = user.decide(
      testing::makeScene(), {carry("tilted", 1.2), carry("worse", 1.5), carry("worst", 1.5), carry("upright", 0.0)}, 0,
      kUnreachable);
  EXPECT_EQ(d.kind, Decision::Kind::kGiveUp) << d.reason;  // rank 4 is not shown; no correction reachable
}

TEST(DemoUser, CorrectsTheTopWhenNoShownPathIsBetter) {
  DemoUser user = makeUser();
  int calls = 0;
  const sim::WaypointCorrector straighten = [&](const Trajectory& t, const CorrectionRequest&) {
    ++calls;
    Trajectory fixed = carry(t.id + "_fixed", 0.0);
    return Result<Trajectory>(fixed);
  };
  const Decision d = user.decide(testing::makeScene(), {carry("tilted", 1.2), carry("worse", 1.5), carry("worst", 1.5)},
                                 0, straighten);
  ASSERT_EQ(d.kind, Decision::Kind::kCorrect) << d.reason;
  EXPECT_GT(calls, 0);
  EXPECT_GT(d.waypoint, 0u);
  EXPECT_LT(d.waypoint, 11u);
  EXPECT_EQ(d.corrected.id, "tilted_fixed");
}

TEST(DemoUser, AsksForOtherPathsWhenNeitherAShownPathNorACorrectionIsBetter) {
  DemoUser user = makeUser();
  const std::vector<Trajectory> shown = {carry("tilted", 1.2), carry("worse", 1.5), carry("worst", 1.5)};
  const Decision look = user.decide(testing::makeScene(), shown, 0, kUnreachable, nullptr, true);
  EXPECT_EQ(look.kind, Decision::Kind::kShowOthers) << look.reason;
  // Nothing further to show: the person gives up as before.
  EXPECT_EQ(user.decide(testing::makeScene(), shown, 0, kUnreachable, nullptr, false).kind, Decision::Kind::kGiveUp);
  // A better shown path is still clicked first.
  const Decision click =
      user.decide(testing::makeScene(), {carry("tilted", 1.2), carry("upright", 0.0)}, 0, kUnreachable, nullptr, true);
  EXPECT_EQ(click.kind, Decision::Kind::kPrefer);
}

TEST(DemoUser, CorrectsBeforeBrowsingUnlessToldToBrowseFirst) {
  const std::vector<Trajectory> shown = {carry("tilted", 1.2), carry("worse", 1.5), carry("worst", 1.5)};
  int calls = 0;
  const sim::WaypointCorrector straighten = [&](const Trajectory& t, const CorrectionRequest&) {
    ++calls;
    return Result<Trajectory>(carry(t.id + "_fixed", 0.0));
  };
  DemoUser fixer = makeUser();
  EXPECT_EQ(fixer.decide(testing::makeScene(), shown, 0, straighten, nullptr, true).kind, Decision::Kind::kCorrect);
  EXPECT_GT(calls, 0);
  DemoUserSettings settings;
  settings.judgement_noise = 0.0;
  settings.browse_before_correcting = true;
  Result<DemoUser> browser = DemoUser::create(settings, {});
  ASSERT_TRUE(browser.ok());
  calls = 0;
  EXPECT_EQ(browser->decide(testing::makeScene(), shown, 0, straighten, nullptr, true).kind,
            Decision::Kind::kShowOthers);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(browser->decide(testing::makeScene(), shown, 0, straighten, nullptr, false).kind, Decision::Kind::kCorrect);
}

TEST(DemoUser, AnInvisibleCorrectionIsNoCorrection) {
  DemoUser user = makeUser();
  int calls = 0;
  // The planner "corrects" by returning the top itself with a new id: nothing a person could show.
  const sim::WaypointCorrector same = [&](const Trajectory& t, const CorrectionRequest&) {
    ++calls;
    Trajectory copy = t;
    copy.id = t.id + "_same";
    return Result<Trajectory>(copy);
  };
  const Decision d =
      user.decide(testing::makeScene(), {carry("tilted", 1.2), carry("worse", 1.5), carry("worst", 1.5)}, 0, same);
  EXPECT_NE(d.kind, Decision::Kind::kCorrect) << d.reason;
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  b.translation().x() = 0.005;
  EXPECT_FALSE(visiblyMoved(a, b));
  b.translation().x() = 0.02;
  EXPECT_TRUE(visiblyMoved(a, b));
  b = a;
  b.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(visiblyMoved(a, b));
}

// A person who judges by the JND (protocol kJnd) pushes only where the pushed path looks better by 0.10 on s*; the
// paper's person pushes for any improvement. Noise-free, so the second look sees the same.
TEST(DemoUser, UnderTheJndProtocolAPushMustBeNoticeablyBetter) {
  const Scene scene = testing::makeScene();
  const std::vector<Trajectory> shown = {carry("tilted", 0.6), carry("worse", 1.5), carry("worst", 1.5)};
  const sim::WaypointCorrector upright = [](const Trajectory& t, const CorrectionRequest&) {
    return Result<Trajectory>(carry(t.id + "_fixed", 0.0));
  };
  const auto decideWith = [&](sim::UserProtocol protocol, double pushed_tilt) {
    DemoUserSettings settings;
    settings.judgement_noise = 0.0;
    settings.protocol = protocol;
    Result<DemoUser> user = DemoUser::create(settings, {});
    if (!user.ok()) throw std::runtime_error(user.status().toString());
    const PushPreview push = [&](const Trajectory& t, const std::vector<WaypointTarget>&) {
      return Result<Trajectory>(carry(t.id + "_pushed", pushed_tilt));
    };
    return user->decide(scene, shown, 0, upright, &push, false);
  };
  const DemoUser judge = makeUser();
  const double top = judge.expert().score(scene, shown.front());
  const double slight = judge.expert().score(scene, carry("slight", 0.55));
  ASSERT_GT(slight, top);
  ASSERT_LT(slight, top + sim::kJustNoticeableDifference);  // better, but by less than the JND
  ASSERT_GT(judge.expert().score(scene, carry("upright", 0.0)), top + sim::kJustNoticeableDifference);

  EXPECT_EQ(decideWith(sim::UserProtocol::kPaper, 0.55).kind, Decision::Kind::kCorrect);
  const Decision unsure = decideWith(sim::UserProtocol::kJnd, 0.55);
  EXPECT_NE(unsure.kind, Decision::Kind::kCorrect) << unsure.reason;
  const Decision sure = decideWith(sim::UserProtocol::kJnd, 0.0);
  ASSERT_EQ(sure.kind, Decision::Kind::kCorrect) << sure.reason;
  EXPECT_EQ(sure.corrected.id, "tilted_pushed");
}

// A push held over the stretch the correction moved: the wrist is guided through every moved waypoint in order.
// Here turning the cup upright over the whole tilted stretch (waypoints 4-7) is what fixes it; one place does not.
TEST(DemoUser, APushIsHeldOverTheStretchWhenThatLooksBest) {
  DemoUser user = makeUser();
  const std::vector<Trajectory> shown = {carry("tilted", 0.6), carry("worse", 1.5), carry("worst", 1.5)};
  const sim::WaypointCorrector upright = [](const Trajectory& t, const CorrectionRequest&) {
    return Result<Trajectory>(carry(t.id + "_fixed", 0.0));
  };
  std::vector<std::vector<std::size_t>> asked;
  const PushPreview push = [&](const Trajectory& t, const std::vector<WaypointTarget>& targets) {
    std::vector<std::size_t> waypoints;
    for (const WaypointTarget& target : targets) waypoints.push_back(target.waypoint);
    asked.push_back(waypoints);
    return Result<Trajectory>(carry(t.id + (targets.size() > 1 ? "_held" : "_once"), targets.size() > 1 ? 0.0 : 0.55));
  };
  const Decision d = user.decide(testing::makeScene(), shown, 0, upright, &push, false);
  ASSERT_EQ(d.kind, Decision::Kind::kCorrect) << d.reason;
  EXPECT_EQ(d.corrected.id, "tilted_held");
  EXPECT_EQ(d.push_waypoints, (std::vector<std::size_t>{4, 5, 6, 7}));
  EXPECT_EQ(d.waypoint, 4u);
  ASSERT_FALSE(asked.empty());
  EXPECT_EQ(asked.front(), d.push_waypoints);  // the held push first, then single places
  for (std::size_t i = 1; i < asked.size(); ++i) EXPECT_EQ(asked[i].size(), 1u);
}

// Under kJnd a shown path must look better by the JND too: a barely better rank 2 is not clicked.
TEST(DemoUser, UnderTheJndProtocolAClickMustBeNoticeablyBetter) {
  const Scene scene = testing::makeScene();
  DemoUserSettings settings;
  settings.judgement_noise = 0.0;
  settings.protocol = sim::UserProtocol::kJnd;
  Result<DemoUser> user = DemoUser::create(settings, {});
  ASSERT_TRUE(user.ok());
  const std::vector<Trajectory> barely = {carry("tilted", 0.6), carry("slight", 0.55), carry("worst", 1.5)};
  EXPECT_NE(user->decide(scene, barely, 0, kUnreachable).kind, Decision::Kind::kPrefer);
  EXPECT_EQ(makeUser().decide(scene, barely, 0, kUnreachable).kind, Decision::Kind::kPrefer);
  const Decision clear =
      user->decide(scene, {carry("tilted", 0.6), carry("upright", 0.0), carry("worst", 1.5)}, 0, kUnreachable);
  ASSERT_EQ(clear.kind, Decision::Kind::kPrefer) << clear.reason;
  EXPECT_EQ(clear.rank, 2);
}

TEST(DemoUser, GivesUpAfterTheFeedbackBudget) {
  DemoUser user = makeUser();
  const Decision d = user.decide(testing::makeScene(), {carry("tilted", 1.2), carry("upright", 0.0)},
                                 user.settings().max_feedbacks_per_task, kUnreachable);
  EXPECT_EQ(d.kind, Decision::Kind::kGiveUp);
}

TEST(DemoUser, UnknownProfileRefused) {
  DemoUserSettings settings;
  settings.profile = "nobody";
  EXPECT_EQ(DemoUser::create(settings, {}).status().code, StatusCode::kInvalidArgument);
}

TEST(DemoUser, NearestShownWaypoint) {
  EXPECT_EQ(nearestWaypoint({5, 10, 15}, 12), 10u);
  EXPECT_EQ(nearestWaypoint({5, 10, 15}, 13), 15u);
  EXPECT_EQ(nearestWaypoint({}, 7), 7u);
}

TEST(DemoUser, GuidingWrenchPullsTowardsTheTargetAndIsCapped) {
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.0, 0.02, 0.0);
  target.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto w = guidingWrench(wrist, target, 100.0, 5.0, 10.0, 1.0);
  EXPECT_NEAR(w[1], 2.0, 1e-12);
  EXPECT_NEAR(w[5], 0.5, 1e-12);
  target.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  target.linear() = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto capped = guidingWrench(wrist, target, 100.0, 5.0, 10.0, 1.0);
  EXPECT_NEAR(capped.head<3>().norm(), 10.0, 1e-9);
  EXPECT_NEAR(capped.tail<3>().norm(), 1.0, 1e-9);
}

}  // namespace
}  // namespace demo
}  // namespace coactive
