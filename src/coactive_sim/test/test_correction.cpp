// Zero-G / interactive correction simulator: it moves the worst waypoint to a better pose the corrector realises.
#include <gtest/gtest.h>

#include <cmath>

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

/// A stand-in planner: puts the tool where asked and carries the object along (no blending, no collisions).
Result<Trajectory> moveWaypoint(const Trajectory& t, int index, const Eigen::Isometry3d& tool) {
  Trajectory out = t;
  out.id = t.id + "_corrected";
  out.waypoints[index].tool = tool;
  out.waypoints[index].object = tool * kGrasp;
  return out;
}

SimulatedExpert careful() { return SimulatedExpert(userProfileByName("careful").value()); }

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

TEST(Correction, NothingWhenThePlannerCannotRealiseAnyTarget) {
  CorrectionSettings settings;
  settings.judgement_noise = 0.0;
  const CorrectionSimulator sim(careful(), settings);
  std::mt19937 rng(4);
  const WaypointCorrector refuse = [](const Trajectory&, int, const Eigen::Isometry3d&) -> Result<Trajectory> {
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

}  // namespace
}  // namespace sim
}  // namespace coactive
