// Zero-G / interactive correction simulator: it moves the worst waypoint to a better pose the corrector realises.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coactive_sim/correction.h"

namespace coactive {
namespace sim {
namespace {

AttributeSet attrs(std::initializer_list<Attribute> list) {
  AttributeSet set;
  for (Attribute a : list) set.set(static_cast<int>(a));
  return set;
}

const Eigen::Isometry3d kGrasp(Eigen::Translation3d(0.0, 0.0, -0.08));  // object centre 8 cm below the tool

Scene cupScene() {
  Scene s;
  s.id = "test/cup";
  s.frame_id = "base";
  s.held.shape = Shape::cylinder(0.04, 0.1);
  s.held.attributes = attrs({Attribute::kLiquid});
  s.held.grasp = kGrasp;
  SceneObject table;
  table.id = "counter";
  table.shape = Shape::box(1.6, 1.6, 0.05);
  table.pose.translation() = Eigen::Vector3d(0.6, 0.0, -0.025);
  table.is_table = true;
  s.objects.push_back(table);
  return s;
}

/// A straight carry with waypoint `tilted` turned 80 degrees over.
Trajectory carry(int tilted) {
  Trajectory t;
  t.id = "top";
  t.scene_id = "test/cup";
  for (int j = 0; j < 20; ++j) {
    Waypoint w;
    w.time = 0.1 * j;
    w.positions = Eigen::VectorXd::Zero(2);
    w.object.translation() = Eigen::Vector3d(0.6, -0.4 + 0.04 * j, 0.1);
    if (j == tilted) w.object.linear() = Eigen::AngleAxisd(80.0 * kPi / 180.0, Eigen::Vector3d::UnitX()).matrix();
    w.tool = w.object * kGrasp.inverse();
    w.shoulder = Eigen::Vector3d(0.0, -0.3, 0.4);
    w.elbow = Eigen::Vector3d(0.3, -0.3, 0.3);
    w.wrist = Eigen::Vector3d(0.55, -0.3, 0.2);
    t.waypoints.push_back(w);
  }
  return t;
}

/// A stand-in planner: puts the tool where asked and carries the object along (no deformation, no collisions).
Result<Trajectory> moveWaypoint(const Trajectory& t, const CorrectionRequest& request) {
  Trajectory out = t;
  out.id = t.id + "_corrected";
  for (const WaypointTarget& target : request.targets) {
    out.waypoints[target.waypoint].tool = target.tool_pose;
    out.waypoints[target.waypoint].object = target.tool_pose * kGrasp;
  }
  return out;
}

/// A straight carry whose waypoints `from`..`to` are turned 80 degrees over.
Trajectory tiltedStretch(int from, int to) {
  Trajectory t = carry(-1);
  for (int j = from; j <= to; ++j) {
    Waypoint& w = t.waypoints[j];
    w.object.linear() = Eigen::AngleAxisd(80.0 * kPi / 180.0, Eigen::Vector3d::UnitX()).matrix();
    w.tool = w.object * kGrasp.inverse();
  }
  return t;
}

SimulatedExpert careful() { return SimulatedExpert(userProfileByName("careful").value()); }

/// The careful user's response to `top` in the cup scene, with the moves applied as asked and a fresh rng (seed 4).
CorrectionResponse respondInCupScene(const CorrectionSettings& settings, const Trajectory& top) {
  std::mt19937 rng(4);
  return CorrectionSimulator(careful(), settings).respond(cupScene(), top, moveWaypoint, rng);
}

TEST(Correction, FixesTheTiltedWaypoint) {
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  const CorrectionSimulator sim(careful(), settings);
  const Scene scene = cupScene();
  const Trajectory top = carry(7);
  std::mt19937 rng(4);
  const CorrectionResponse r = sim.respond(scene, top, moveWaypoint, rng);
  ASSERT_EQ(r.outcome, FeedbackResponse::Outcome::kBetter);
  EXPECT_EQ(r.waypoint, 7);
  EXPECT_EQ(r.corrector_failures, 0);
  EXPECT_GE(r.targets, 4);
  EXPECT_LT(careful().score(scene, top), -0.9);
  EXPECT_GT(careful().score(scene, r.corrected), -0.1);
  EXPECT_LT(std::acos(r.corrected.waypoints[7].object.linear()(2, 2)), 10.0 * kPi / 180.0);
}

TEST(Correction, SegmentStyleFixesTheWholeTiltedStretchAtOnce) {
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  const Trajectory top = tiltedStretch(5, 10);
  const CorrectionResponse r = respondInCupScene(settings, top);
  ASSERT_EQ(r.outcome, FeedbackResponse::Outcome::kBetter);
  EXPECT_EQ(r.penalty, static_cast<int>(Penalty::kTilt));
  EXPECT_EQ(r.moved.size(), 6u) << "the whole stretch together";
  for (std::size_t j : r.moved) {
    EXPECT_GE(j, 5u);
    EXPECT_LE(j, 10u);
    EXPECT_LT(std::acos(r.corrected.waypoints[j].object.linear()(2, 2)), 1e-6) << "waypoint " << j << " upright";
  }
  // The first protocol moves one waypoint per attempt.
  settings.style = CorrectionStyle::kWorstWaypoint;
  const CorrectionResponse one = respondInCupScene(settings, top);
  EXPECT_EQ(one.penalty, -1);
  EXPECT_LE(one.moved.size(), 1u);
  EXPECT_STREQ(correctionStyleName(CorrectionStyle::kSegment), "segment");
}

TEST(Correction, AHeldPushMovesEveryWaypointOfALongStretchUnlessCapped) {
  // Waypoints 2-16 tilted: with max_segment_targets 0 the person turns all 15 upright; with the default cap (8)
  // only 8 of them move, and the tilt of the others stays.
  CorrectionSettings settings;
  EXPECT_EQ(settings.max_segment_targets, 8);
  settings.judgement_noise = 0.0;
  settings.random_targets = 0;
  settings.max_segment_targets = 0;
  const Scene scene = cupScene();
  const Trajectory top = tiltedStretch(2, 16);
  const CorrectionResponse all = respondInCupScene(settings, top);
  ASSERT_EQ(all.outcome, FeedbackResponse::Outcome::kBetter);
  EXPECT_EQ(all.moved.size(), 15u);
  EXPECT_GT(careful().score(scene, all.corrected), -0.1) << "upright all the way";

  settings.max_segment_targets = 8;
  const CorrectionResponse capped = respondInCupScene(settings, top);
  EXPECT_LE(capped.moved.size(), 8u);
  EXPECT_LT(careful().score(scene, capped.corrected), -0.5) << "the waypoints between stay tilted";
  settings.max_segment_targets = -1;
  EXPECT_FALSE(settings.validate().ok());
}

TEST(Correction, SegmentStyleMovesAwayFromTheHumanAndOffTheHazard) {
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  const Trajectory top = carry(-1);  // along y at x = 0.6, z = 0.1
  // A knife passing 10 cm from a cashier standing beside the path's middle.
  Scene knife = cupScene();
  knife.held.attributes = attrs({Attribute::kSharp});
  SceneObject cashier;
  cashier.id = "cashier";
  cashier.shape = Shape::cylinder(0.2, 1.7);
  cashier.pose.translation() = Eigen::Vector3d(0.9, 0.0, 0.85);
  cashier.attributes = attrs({Attribute::kHuman});
  cashier.is_human = true;
  knife.objects.push_back(cashier);
  std::mt19937 rng(4);
  CorrectionSimulator::Attempts tries =
      CorrectionSimulator(careful(), settings).attempts(knife, top, careful().evaluate(knife, top), rng);
  ASSERT_EQ(tries.penalty, static_cast<int>(Penalty::kHumanClearance));
  ASSERT_FALSE(tries.requests.empty());
  for (const WaypointTarget& t : tries.requests.front().targets) {
    const Eigen::Vector3d move = (t.tool_pose * kGrasp).translation() - top.waypoints[t.waypoint].object.translation();
    EXPECT_LT(move.x(), -0.05) << "away from the cashier (at larger x), waypoint " << t.waypoint;
    EXPECT_NEAR(move.z(), 0.0, 1e-9);
  }
  // A cup of water carried over a laptop: moved sideways until it is off the laptop's footprint.
  Scene cup = cupScene();
  SceneObject laptop;
  laptop.id = "laptop";
  laptop.shape = Shape::box(0.3, 0.3, 0.02);
  laptop.pose.translation() = Eigen::Vector3d(0.6, 0.0, 0.01);
  laptop.attributes = attrs({Attribute::kElectronic});
  cup.objects.push_back(laptop);
  std::mt19937 rng2(4);
  tries = CorrectionSimulator(careful(), settings).attempts(cup, top, careful().evaluate(cup, top), rng2);
  ASSERT_EQ(tries.penalty, static_cast<int>(Penalty::kAboveHazard));
  const CorrectionRequest& fix = tries.requests.front();
  ASSERT_GT(fix.targets.size(), 1u);
  const Trajectory fixed = moveWaypoint(top, fix).value();
  const std::array<std::vector<double>, kNumPenalties> before = careful().waypointCosts(cup, top);
  const std::array<std::vector<double>, kNumPenalties> after = careful().waypointCosts(cup, fixed);
  const int above = static_cast<int>(Penalty::kAboveHazard);
  for (const WaypointTarget& t : fix.targets) {
    EXPECT_GT(before[above][t.waypoint], 0.0);
    EXPECT_EQ(after[above][t.waypoint], 0.0) << "waypoint " << t.waypoint << " still over the laptop";
  }
}

// A person pushes a stretch off a hazard as a whole, to one side: every moved waypoint goes the same way, across
// the path, so the carry goes round the laptop instead of stopping at its near edge and leaping to its far edge
// between two waypoints (what each waypoint's own shortest move made, the rule kept as hazard_aside = false).
TEST(Correction, AStretchAboveAHazardIsPushedAsideAsAWhole) {
  Scene cup = cupScene();
  SceneObject laptop;
  laptop.id = "laptop";
  laptop.shape = Shape::box(0.3, 0.3, 0.02);
  laptop.pose.translation() = Eigen::Vector3d(0.62, 0.0, 0.01);  // a little off the path's line (x = 0.6)
  laptop.attributes = attrs({Attribute::kElectronic});
  cup.objects.push_back(laptop);
  const Trajectory top = carry(-1);  // along +y at x = 0.6
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  auto moves = [&](const CorrectionRequest& request) {
    std::vector<Eigen::Vector3d> out;
    for (const WaypointTarget& t : request.targets) {
      out.push_back((t.tool_pose * kGrasp).translation() - top.waypoints[t.waypoint].object.translation());
    }
    return out;
  };
  std::mt19937 rng(4);
  const CorrectionSimulator::Attempts aside =
      CorrectionSimulator(careful(), settings).attempts(cup, top, careful().evaluate(cup, top), rng);
  ASSERT_EQ(aside.penalty, static_cast<int>(Penalty::kAboveHazard));
  ASSERT_GE(aside.requests.size(), 2u);
  // The side that needs less: -x (the laptop's centre lies at larger x), the same for every waypoint.
  for (const Eigen::Vector3d& m : moves(aside.requests[0])) {
    EXPECT_LT(m.x(), -0.15);
    EXPECT_NEAR(m.y(), 0.0, 1e-12);
    EXPECT_NEAR(m.z(), 0.0, 1e-12);
  }
  // The other side is tried too.
  for (const Eigen::Vector3d& m : moves(aside.requests[1])) EXPECT_GT(m.x(), 0.15);
  const Trajectory pushed = moveWaypoint(top, aside.requests[0]).value();
  const int above = static_cast<int>(Penalty::kAboveHazard);
  for (const WaypointTarget& t : aside.requests[0].targets) {
    EXPECT_EQ(careful().waypointCosts(cup, pushed)[above][t.waypoint], 0.0) << "waypoint " << t.waypoint;
  }
  // The earlier rule: the near half goes back along the path and the far half on.
  settings.hazard_aside = false;
  std::mt19937 rng2(4);
  const CorrectionSimulator::Attempts edge =
      CorrectionSimulator(careful(), settings).attempts(cup, top, careful().evaluate(cup, top), rng2);
  bool back = false, on = false;
  for (const Eigen::Vector3d& m : moves(edge.requests.front())) {
    back = back || m.y() < -0.05;
    on = on || m.y() > 0.05;
  }
  EXPECT_TRUE(back && on);
}

// A person whose push off the hazard does not look better (here nothing sideways can move: a stand-in planner that
// refuses any horizontal move) goes on to what they dislike next, the tilt, instead of giving no feedback; the first
// stage is the same either way, and with next_penalty off (the protocol before) the round gives nothing.
TEST(Correction, WhenTheCostliestFixDoesNotHelpThePersonTriesTheNextPenalty) {
  Scene cup = cupScene();
  SceneObject laptop;
  laptop.id = "laptop";
  laptop.shape = Shape::box(0.3, 0.9, 0.02);  // under the whole carry
  laptop.pose.translation() = Eigen::Vector3d(0.6, 0.0, 0.01);
  laptop.attributes = attrs({Attribute::kElectronic});
  cup.objects.push_back(laptop);
  Trajectory top = carry(-1);
  for (int j = 6; j <= 9; ++j) {  // tilted 30 degrees: costs less than the hazard, which covers the whole carry
    Waypoint& w = top.waypoints[j];
    w.object.linear() = Eigen::AngleAxisd(30.0 * kPi / 180.0, Eigen::Vector3d::UnitX()).matrix();
    w.tool = w.object * kGrasp.inverse();
  }
  const PenaltyBreakdown before = careful().evaluate(cup, top);
  ASSERT_GT(before.cost(static_cast<int>(Penalty::kAboveHazard)), before.cost(static_cast<int>(Penalty::kTilt)));
  ASSERT_GT(before.cost(static_cast<int>(Penalty::kTilt)), 0.0);
  const WaypointCorrector no_sideways = [&](const Trajectory& t, const CorrectionRequest& request) {
    for (const WaypointTarget& target : request.targets) {
      Eigen::Vector3d move =
          (target.tool_pose * kGrasp).translation() - t.waypoints[target.waypoint].object.translation();
      move.z() = 0.0;
      if (move.norm() > 0.01) return Result<Trajectory>(Status::error(StatusCode::kInCollision, "blocked sideways"));
    }
    return moveWaypoint(t, request);
  };
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  ASSERT_TRUE(settings.next_penalty) << "the default";
  std::mt19937 rng(4);
  const CorrectionResponse next = CorrectionSimulator(careful(), settings).respond(cup, top, no_sideways, rng);
  ASSERT_EQ(next.outcome, FeedbackResponse::Outcome::kBetter);
  EXPECT_EQ(next.penalty, static_cast<int>(Penalty::kTilt));
  EXPECT_GT(next.corrector_failures, 0) << "the pushes aside were tried first";
  EXPECT_GT(careful().score(cup, next.corrected), before.score);
  for (int j = 6; j <= 9; ++j) {
    EXPECT_LT(std::acos(next.corrected.waypoints[j].object.linear()(2, 2)), 10.0 * kPi / 180.0) << "waypoint " << j;
  }

  CorrectionSettings one_stage = settings;
  one_stage.next_penalty = false;
  std::mt19937 rng2(4);
  const CorrectionResponse none = CorrectionSimulator(careful(), one_stage).respond(cup, top, no_sideways, rng2);
  EXPECT_EQ(none.outcome, FeedbackResponse::Outcome::kNoBetter);
  EXPECT_EQ(none.penalty, static_cast<int>(Penalty::kAboveHazard));
  EXPECT_EQ(none.corrector_failures, none.targets) << "only the pushes aside";

  // The first stage is the same request for request either way.
  std::mt19937 a(4), b(4);
  const CorrectionSimulator::Attempts first = CorrectionSimulator(careful(), settings).attempts(cup, top, before, a);
  const CorrectionSimulator::Attempts old = CorrectionSimulator(careful(), one_stage).attempts(cup, top, before, b);
  ASSERT_EQ(first.requests.size(), old.requests.size());
  for (std::size_t r = 0; r < first.requests.size(); ++r) {
    ASSERT_EQ(first.requests[r].targets.size(), old.requests[r].targets.size());
    for (std::size_t t = 0; t < first.requests[r].targets.size(); ++t) {
      EXPECT_TRUE(first.requests[r].targets[t].tool_pose.isApprox(old.requests[r].targets[t].tool_pose, 0.0));
    }
  }
  EXPECT_EQ(first.next_penalties, std::vector<int>{static_cast<int>(Penalty::kTilt)});
  EXPECT_TRUE(old.next_penalties.empty());
}

TEST(Correction, RequestsStopAtContactUnlessTheFirstProtocolIsAsked) {
  // Like a hand on the arm or a dragged marker, a correction goes as far as the arm can towards each target; the
  // first protocol (stop_at_contact false) refuses a request with any unreachable target whole. Both styles.
  const Scene scene = cupScene();
  const Trajectory top = tiltedStretch(5, 10);
  for (CorrectionStyle style : {CorrectionStyle::kSegment, CorrectionStyle::kWorstWaypoint}) {
    for (bool stop : {true, false}) {
      CorrectionSettings settings;
      settings.style = style;
      settings.stop_at_contact = stop;
      std::vector<bool> asked;
      const WaypointCorrector recording = [&](const Trajectory& t, const CorrectionRequest& request) {
        asked.push_back(request.stop_at_contact);
        return moveWaypoint(t, request);
      };
      std::mt19937 rng(4);
      CorrectionSimulator(careful(), settings).respond(scene, top, recording, rng);
      ASSERT_FALSE(asked.empty());
      EXPECT_EQ(asked, std::vector<bool>(asked.size(), stop)) << correctionStyleName(style);
    }
  }
  EXPECT_TRUE(CorrectionSettings{}.stop_at_contact) << "the default, as the demo and the marker server ask";
}

TEST(Correction, NothingWhenThePlannerCannotRealiseAnyTarget) {
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  const CorrectionSimulator sim(careful(), settings);
  std::mt19937 rng(4);
  const WaypointCorrector refuse = [](const Trajectory&, const CorrectionRequest&) -> Result<Trajectory> {
    return Status::error(StatusCode::kTargetUnreachable, "no IK");
  };
  const CorrectionResponse r = sim.respond(cupScene(), carry(7), refuse, rng);
  EXPECT_EQ(r.outcome, FeedbackResponse::Outcome::kNoBetter);
  EXPECT_EQ(r.corrector_failures, r.targets);
  EXPECT_GT(r.targets, 0);
}

TEST(Correction, SatisfiedWithAGoodTopAndNoWorseFeedbackFromAPerfectOne) {
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  settings.stop_when_satisfied = true;
  std::mt19937 rng(4);
  EXPECT_EQ(CorrectionSimulator(careful(), settings).respond(cupScene(), carry(-1), moveWaypoint, rng).outcome,
            FeedbackResponse::Outcome::kSatisfied);
  settings.stop_when_satisfied = false;
  const CorrectionResponse r =
      CorrectionSimulator(careful(), settings).respond(cupScene(), carry(-1), moveWaypoint, rng);
  // Every move of a waypoint on a perfect straight carry makes it worse, so a noise-free user gives nothing.
  EXPECT_EQ(r.outcome, FeedbackResponse::Outcome::kNoBetter);
}

TEST(Correction, NoisyUsersMostlyImproveAndAreReproducible) {
  CorrectionSettings settings;
  settings.judgement_noise = 0.05;
  const CorrectionSimulator sim(careful(), settings);
  const Scene scene = cupScene();
  int better = 0;
  int truly_better = 0;
  for (int round = 0; round < 100; ++round) {
    const Trajectory top = carry(1 + round % 18);
    std::mt19937 a(round), b(round);
    const CorrectionResponse r = sim.respond(scene, top, moveWaypoint, a);
    const CorrectionResponse again = sim.respond(scene, top, moveWaypoint, b);
    ASSERT_EQ(r.waypoint, again.waypoint);
    ASSERT_EQ(r.outcome, again.outcome);
    if (r.outcome != FeedbackResponse::Outcome::kBetter) continue;
    ++better;
    if (careful().score(scene, r.corrected) > careful().score(scene, top)) ++truly_better;
  }
  EXPECT_GT(better, 90);
  EXPECT_EQ(truly_better, better);
}

// A person who sees an object slide sideways into its slot lines it up above the slot and lowers it straight in:
// the sideways steps near the goal, and the waypoint where the first of them starts, go onto the vertical line through
// the goal, each at its distance from the goal. Without insert_approach (the protocol before) nothing is fixable.
TEST(Correction, ASidewaysInsertionIsLinedUpAboveTheSlot) {
  Scene slot = cupScene();
  slot.held.attributes = AttributeSet();  // only the always-on penalties and insert_approach count
  slot.activity = Activity::kInsert;
  const Trajectory top = carry(-1);  // along y at z = 0.1: every step into the slot is horizontal
  slot.goal = top.waypoints.back().object;
  const int approach = static_cast<int>(Penalty::kInsertApproach);
  const PenaltyBreakdown before = careful().evaluate(slot, top);
  ASSERT_GT(before.cost(approach), 0.5);
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  std::mt19937 rng(4);
  const CorrectionSimulator::Attempts tries = CorrectionSimulator(careful(), settings).attempts(slot, top, before, rng);
  ASSERT_EQ(tries.penalty, approach);
  ASSERT_FALSE(tries.requests.empty());
  const CorrectionRequest& fix = tries.requests.front();
  // Waypoints 16-18 end steps within 0.15 m of the goal (0.12, 0.08, 0.04 m); 15 (0.16 m) starts the first one.
  std::vector<std::size_t> moved;
  for (const WaypointTarget& t : fix.targets) moved.push_back(t.waypoint);
  EXPECT_EQ(moved, (std::vector<std::size_t>{15, 16, 17, 18}));
  const Eigen::Vector3d goal = slot.goal.translation();
  double previous = std::numeric_limits<double>::infinity();
  for (const WaypointTarget& t : fix.targets) {
    const Eigen::Vector3d p = (t.tool_pose * kGrasp).translation();
    EXPECT_NEAR((p - goal).head<2>().norm(), 0.0, 1e-9) << "waypoint " << t.waypoint << " above the slot";
    const double distance = (top.waypoints[t.waypoint].object.translation() - goal).norm();
    EXPECT_NEAR(p.z() - goal.z(), distance, 1e-9) << "at its distance from the goal";
    EXPECT_LE(p.z(), previous) << "coming down";
    previous = p.z();
  }
  const Trajectory fixed = moveWaypoint(top, fix).value();
  const PenaltyBreakdown after = careful().evaluate(slot, fixed);
  EXPECT_LT(after.cost(approach), 1e-9) << "straight down into the slot";
  EXPECT_GT(after.score, before.score);
  const CorrectionResponse r = CorrectionSimulator(careful(), settings).respond(slot, top, moveWaypoint, rng);
  ASSERT_EQ(r.outcome, FeedbackResponse::Outcome::kBetter);
  EXPECT_EQ(r.penalty, approach);

  settings.insert_approach = false;
  std::mt19937 rng2(4);
  EXPECT_EQ(CorrectionSimulator(careful(), settings).attempts(slot, top, before, rng2).penalty, -1)
      << "the protocol before: nothing a hand fixes, so the worst-waypoint moves";
}

}  // namespace
}  // namespace sim
}  // namespace coactive
