// Simulated expert s*: each penalty moves the right way on tiny synthetic scenes, bounds, labels and label noise.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "coactive_sim/expert.h"
#include "coactive_sim/expert_geometry.h"

namespace coactive {
namespace sim {
namespace {

constexpr int kWaypoints = 30;

AttributeSet attrs(std::initializer_list<Attribute> list) {
  AttributeSet set;
  for (Attribute a : list) set.set(static_cast<int>(a));
  return set;
}

SceneObject object(const std::string& id, Shape shape, const Eigen::Vector3d& centre,
                   std::initializer_list<Attribute> a = {}) {
  SceneObject o;
  o.id = id;
  o.type = id;
  o.shape = shape;
  o.pose = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  o.attributes = attrs(a);
  return o;
}

/// A counter whose top is at z = 0, plus whatever the test adds.
Scene scene(Shape held_shape, std::initializer_list<Attribute> held_attrs) {
  Scene s;
  s.id = "test/scene";
  s.frame_id = "base";
  s.joint_names = {"j0", "j1"};
  s.start = Eigen::VectorXd::Zero(2);
  s.held.name = "held";
  s.held.shape = held_shape;
  s.held.attributes = attrs(held_attrs);
  SceneObject table = object("counter", Shape::box(1.6, 1.6, 0.05), {0.6, 0.0, -0.025});
  table.is_table = true;
  s.objects.push_back(table);
  return s;
}

using PathFn = std::function<Eigen::Vector3d(double)>;    // u in [0, 1] -> object centre
using OrientFn = std::function<Eigen::Matrix3d(double)>;  // u in [0, 1] -> object rotation
using TimeFn = std::function<double(double)>;             // u in [0, 1] -> time

Eigen::Matrix3d upright(double) { return Eigen::Matrix3d::Identity(); }
double evenTime(double u) { return 3.0 * u; }

Trajectory trajectory(const PathFn& path, const OrientFn& orient = upright, const TimeFn& time = evenTime,
                      int n = kWaypoints) {
  Trajectory t;
  t.id = "t";
  t.scene_id = "test/scene";
  t.joint_names = {"j0", "j1"};
  for (int j = 0; j < n; ++j) {
    const double u = n > 1 ? static_cast<double>(j) / (n - 1) : 0.0;
    Waypoint w;
    w.time = time(u);
    w.positions = Eigen::Vector2d(0.0, 0.0);
    w.object.linear() = orient(u);
    w.object.translation() = path(u);
    w.tool = w.object;
    // A comfortable arm: upper arm pointing forward and slightly down, wrist in front of the shoulder.
    w.shoulder = Eigen::Vector3d(0.0, -0.3, 0.4);
    w.elbow = Eigen::Vector3d(0.3, -0.3, 0.3);
    w.wrist = Eigen::Vector3d(0.55, -0.3, 0.2);
    t.waypoints.push_back(w);
  }
  return t;
}

PathFn line(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return [a, b](double u) -> Eigen::Vector3d { return a + u * (b - a); };
}

double penalty(const PenaltyBreakdown& b, Penalty p) { return b.penalty[static_cast<int>(p)]; }

SimulatedExpert careful(JointLimitTable limits = {}) {
  return SimulatedExpert(userProfileByName("careful").value(), std::move(limits));
}

const Shape kCup = Shape::cylinder(0.04, 0.10);
const Eigen::Vector3d kA(0.6, -0.4, 0.10);
const Eigen::Vector3d kB(0.6, 0.4, 0.10);

TEST(Expert, TiltedLiquidScoresBelowUpright) {
  const Scene s = scene(kCup, {Attribute::kLiquid});
  const Trajectory up = trajectory(line(kA, kB));
  const Trajectory tilted = trajectory(line(kA, kB), [](double u) {
    return Eigen::AngleAxisd(std::sin(kPi * u) * 70.0 * kPi / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  });
  const SimulatedExpert e = careful();
  const PenaltyBreakdown bu = e.evaluate(s, up);
  const PenaltyBreakdown bt = e.evaluate(s, tilted);
  EXPECT_DOUBLE_EQ(penalty(bu, Penalty::kTilt), 0.0);
  // 70 deg peak, 10 deg tolerance, 45 deg saturation: saturated.
  EXPECT_DOUBLE_EQ(penalty(bt, Penalty::kTilt), 1.0);
  EXPECT_LT(bt.score, bu.score - 0.9);

  // A milder tilt of 25 deg: (25 - 10) / 45.
  const Trajectory mild = trajectory(line(kA, kB), [](double u) {
    return Eigen::AngleAxisd(std::sin(kPi * u) * 25.0 * kPi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  });
  EXPECT_NEAR(penalty(e.evaluate(s, mild), Penalty::kTilt), 15.0 / 45.0, 1e-2);

  // A cereal box (no liquid, hot or fragile attribute) may tilt freely.
  const Scene box = scene(Shape::box(0.2, 0.06, 0.3), {});
  EXPECT_DOUBLE_EQ(e.score(box, tilted), e.score(box, up));
}

TEST(Expert, PourTiltIsWantedNearTheGoalOnly) {
  Scene s = scene(kCup, {Attribute::kLiquid});
  s.activity = Activity::kPour;
  s.goal.translation() = kB;
  const SimulatedExpert e = careful();
  const auto tilt_late = [](double u) {
    return Eigen::AngleAxisd(u > 0.9 ? 1.5 : 0.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  };
  const auto tilt_early = [](double u) {
    return Eigen::AngleAxisd(u < 0.5 && u > 0.2 ? 1.5 : 0.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  };
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(s, trajectory(line(kA, kB), tilt_late)), Penalty::kTilt), 0.0);
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(s, trajectory(line(kA, kB), tilt_early)), Penalty::kTilt), 1.0);
  // The same late tilt in a pick-and-place task is a spill.
  s.activity = Activity::kPickPlace;
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(s, trajectory(line(kA, kB), tilt_late)), Penalty::kTilt), 1.0);
}

TEST(Expert, KnifeNearTheHumanScoresBelowKnifeFarAway) {
  Scene s = scene(Shape::box(0.25, 0.03, 0.02), {Attribute::kSharp});
  SceneObject torso = object("cashier", Shape::cylinder(0.2, 1.7), {1.2, 0.0, 0.4}, {Attribute::kHuman});
  torso.is_human = true;
  s.objects.push_back(torso);
  const SimulatedExpert e = careful();
  // Near: the path passes x = 0.85, so the knife's far end (0.125 m) is ~0.1 m from the torso surface at 1.0.
  const Trajectory near = trajectory(line({0.85, -0.4, 0.3}, {0.85, 0.4, 0.3}));
  const Trajectory far = trajectory(line({0.3, -0.4, 0.3}, {0.3, 0.4, 0.3}));
  const PenaltyBreakdown bn = e.evaluate(s, near);
  const PenaltyBreakdown bf = e.evaluate(s, far);
  EXPECT_DOUBLE_EQ(penalty(bf, Penalty::kHumanClearance), 0.0);
  EXPECT_GT(penalty(bn, Penalty::kHumanClearance), 0.5);
  EXPECT_LT(bn.score, bf.score - 0.5);
  // A knife touching the person saturates.
  const Trajectory touching = trajectory(line({1.0, -0.4, 0.3}, {1.0, 0.4, 0.3}));
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(s, touching), Penalty::kHumanClearance), 1.0);
  // Nobody cares how close an unremarkable box passes.
  const Scene box = [&] {
    Scene b = s;
    b.held.attributes.reset();
    return b;
  }();
  EXPECT_DOUBLE_EQ(e.score(box, near), e.score(box, far));
}

TEST(Expert, CupAboveTheLaptopScoresBelowCupBesideIt) {
  Scene s = scene(kCup, {Attribute::kLiquid});
  s.objects.push_back(object("laptop", Shape::box(0.3, 0.2, 0.02), {0.6, 0.0, 0.01}, {Attribute::kElectronic}));
  const SimulatedExpert e = careful();
  const Trajectory above = trajectory(line({0.6, -0.4, 0.15}, {0.6, 0.4, 0.15}));
  const Trajectory beside = trajectory(line({0.9, -0.4, 0.15}, {0.9, 0.4, 0.15}));
  const PenaltyBreakdown ba = e.evaluate(s, above);
  const PenaltyBreakdown bb = e.evaluate(s, beside);
  EXPECT_DOUBLE_EQ(penalty(bb, Penalty::kAboveHazard), 0.0);
  // Footprint overlap for |y| <= 0.1 + 0.04 + 0.05: about 48% of the duration, saturated at 15%.
  EXPECT_DOUBLE_EQ(penalty(ba, Penalty::kAboveHazard), 1.0);
  EXPECT_LT(ba.score, bb.score - 0.9);

  // Vice versa: a held laptop carried under a shelf holding a glass of water.
  Scene v = scene(Shape::box(0.3, 0.2, 0.02), {Attribute::kElectronic});
  v.objects.push_back(object("water_glass", Shape::cylinder(0.04, 0.1), {0.6, 0.0, 0.6}, {Attribute::kLiquid}));
  const Trajectory under = trajectory(line({0.6, -0.4, 0.2}, {0.6, 0.4, 0.2}));
  const Trajectory around = trajectory(line({0.2, -0.4, 0.2}, {0.2, 0.4, 0.2}));
  EXPECT_GT(penalty(e.evaluate(v, under), Penalty::kAboveHazard), 0.5);
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(v, around), Penalty::kAboveHazard), 0.0);

  // Heavy over fragile: a metal box over a glass table.
  Scene h = scene(Shape::box(0.2, 0.2, 0.15), {Attribute::kHeavy});
  h.objects.push_back(object("glass_table", Shape::box(0.4, 0.4, 0.02), {0.6, 0.0, 0.3}, {Attribute::kFragile}));
  EXPECT_GT(penalty(e.evaluate(h, trajectory(line({0.6, -0.5, 0.5}, {0.6, 0.5, 0.5}))), Penalty::kAboveHazard), 0.5);
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(h, trajectory(line({1.1, -0.5, 0.5}, {1.1, 0.5, 0.5}))), Penalty::kAboveHazard),
                   0.0);
}

TEST(Expert, JerkyEggCartonScoresBelowSmoothOne) {
  const Scene s = scene(Shape::box(0.3, 0.1, 0.07), {Attribute::kFragile});
  const SimulatedExpert e = careful();
  const Eigen::Vector3d a(0.6, -0.4, 0.05), b(0.6, 0.4, 0.05);
  // Smooth: constant speed along a straight line.
  const Trajectory smooth = trajectory(line(a, b), upright, [](double u) { return 3.0 * u; });
  // Jerky: the same line with a 3 cm zig-zag every waypoint.
  const Trajectory jerky = trajectory(
      [a, b](double u) -> Eigen::Vector3d {
        const int j = static_cast<int>(std::lround(u * (kWaypoints - 1)));
        return a + u * (b - a) + Eigen::Vector3d(j % 2 == 0 ? 0.0 : 0.03, 0.0, 0.0);
      },
      upright, [](double u) { return 3.0 * u; });
  const PenaltyBreakdown bs = e.evaluate(s, smooth);
  const PenaltyBreakdown bj = e.evaluate(s, jerky);
  EXPECT_DOUBLE_EQ(penalty(bs, Penalty::kJerk), 0.0);
  EXPECT_GT(penalty(bj, Penalty::kJerk), 0.5);
  EXPECT_LT(bj.score, bs.score - 0.3);
  // The same zig-zag done ten times slower is gentler.
  const Trajectory slow = trajectory(
      [a, b](double u) -> Eigen::Vector3d {
        const int j = static_cast<int>(std::lround(u * (kWaypoints - 1)));
        return a + u * (b - a) + Eigen::Vector3d(j % 2 == 0 ? 0.0 : 0.03, 0.0, 0.0);
      },
      upright, [](double u) { return 30.0 * u; });
  EXPECT_LT(penalty(e.evaluate(s, slow), Penalty::kJerk), penalty(bj, Penalty::kJerk));
}

TEST(Expert, EggCartonLiftedHighScoresBelowOneKeptLow) {
  const Scene s = scene(Shape::box(0.3, 0.1, 0.07), {Attribute::kFragile});
  const SimulatedExpert e = careful();
  const Eigen::Vector3d a(0.6, -0.4, 0.05), b(0.6, 0.4, 0.05);
  const Trajectory low = trajectory(line(a, b));
  const Trajectory high = trajectory(
      [a, b](double u) -> Eigen::Vector3d { return a + u * (b - a) + Eigen::Vector3d(0, 0, 0.4 * std::sin(kPi * u)); });
  const PenaltyBreakdown bl = e.evaluate(s, low);
  const PenaltyBreakdown bh = e.evaluate(s, high);
  // Low: bottom 1.5 cm above the counter, inside the 10 cm tolerance.
  EXPECT_DOUBLE_EQ(penalty(bl, Penalty::kLiftHeight), 0.0);
  // High: bottom 0.415 m above the counter at the peak: (0.415 - 0.10) / 0.30, saturated.
  EXPECT_DOUBLE_EQ(penalty(bh, Penalty::kLiftHeight), 1.0);
  EXPECT_LT(bh.score, bl.score);
  // Over a box that stands on the counter the supporting surface is the box top.
  Scene stacked = s;
  stacked.objects.push_back(object("crate", Shape::box(0.6, 1.0, 0.3), {0.6, 0.0, 0.15}));
  const Trajectory over_crate = trajectory(line({0.6, -0.4, 0.40}, {0.6, 0.4, 0.40}));
  const Trajectory over_counter = trajectory(line({1.0, -0.4, 0.40}, {1.0, 0.4, 0.40}));
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(stacked, over_crate), Penalty::kLiftHeight), 0.0);
  EXPECT_NEAR(penalty(e.evaluate(stacked, over_counter), Penalty::kLiftHeight), (0.365 - 0.10) / 0.30, 1e-9);
}

TEST(Expert, DetourScoresBelowDirectPath) {
  const Scene s = scene(Shape::box(0.2, 0.06, 0.3), {});
  const SimulatedExpert e = careful();
  const Trajectory direct = trajectory(line(kA, kB));
  const Trajectory detour = trajectory([](double u) -> Eigen::Vector3d {
    const Eigen::Vector3d via(0.6, 0.0, 0.9);
    return u < 0.5 ? Eigen::Vector3d(kA + 2 * u * (via - kA)) : Eigen::Vector3d(via + (2 * u - 1) * (kB - via));
  });
  const PenaltyBreakdown bd = e.evaluate(s, direct);
  const PenaltyBreakdown bx = e.evaluate(s, detour);
  EXPECT_DOUBLE_EQ(penalty(bd, Penalty::kDetour), 0.0);
  // Ratio of the sampled path length (about 1.78 m) to the 0.8 m straight line, less the 1.3 tolerance, over 1.5.
  EXPECT_NEAR(penalty(bx, Penalty::kDetour), (objectPathLength(detour) / 0.8 - 1.3) / 1.5, 1e-9);
  EXPECT_GT(penalty(bx, Penalty::kDetour), 0.5);
  EXPECT_LT(bx.score, bd.score);
}

TEST(Expert, ContortedArmAndJointLimitsCost) {
  const Scene s = scene(Shape::box(0.2, 0.06, 0.3), {});
  JointLimitTable limits;
  limits["j0"] = JointLimits{-1.0, 1.0, 1.0, false};
  limits["j1"] = JointLimits{-2.0, 2.0, 1.0, true};  // continuous: never near a limit
  const SimulatedExpert e = careful(limits);
  const Trajectory relaxed = trajectory(line(kA, kB));
  Trajectory raised = relaxed;
  for (Waypoint& w : raised.waypoints) w.elbow = w.shoulder + Eigen::Vector3d(0.02, 0.0, 0.35);  // elbow up, ~87 deg
  Trajectory behind = relaxed;
  for (Waypoint& w : behind.waypoints) w.wrist = w.shoulder + Eigen::Vector3d(-0.45, 0.1, 0.0);
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(s, relaxed), Penalty::kArmPosture), 0.0);
  EXPECT_GT(penalty(e.evaluate(s, raised), Penalty::kArmPosture), 0.4);  // 0.5 * (87 - 45) / 45
  EXPECT_GT(penalty(e.evaluate(s, behind), Penalty::kArmPosture), 0.3);  // 0.5 * 0.42 reaches behind / 0.5
  EXPECT_LT(e.score(s, raised), e.score(s, relaxed));

  Trajectory edge = relaxed;
  edge.waypoints[10].positions = Eigen::Vector2d(0.96, 1.99);  // j0 2% of its range from the limit
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(s, relaxed), Penalty::kJointLimits), 0.0);
  EXPECT_NEAR(penalty(e.evaluate(s, edge), Penalty::kJointLimits), (0.05 - 0.02) / 0.05, 1e-9);
  // Without a limit table the expert cannot judge limits.
  EXPECT_DOUBLE_EQ(penalty(careful().evaluate(s, edge), Penalty::kJointLimits), 0.0);
}

TEST(Expert, InsertFromAboveScoresAboveSidewaysInsert) {
  Scene s = scene(Shape::cylinder(0.006, 0.14), {});
  s.activity = Activity::kInsert;
  const Eigen::Vector3d goal(0.6, 0.2, 0.12);
  s.goal.translation() = goal;
  const SimulatedExpert e = careful();
  const Trajectory from_above = trajectory([goal](double u) -> Eigen::Vector3d {
    const Eigen::Vector3d start(0.6, -0.4, 0.4), over(0.6, 0.2, 0.4);
    return u < 0.7 ? Eigen::Vector3d(start + u / 0.7 * (over - start))
                   : Eigen::Vector3d(over + (u - 0.7) / 0.3 * (goal - over));
  });
  const Trajectory sideways = trajectory(line({0.6, -0.4, 0.12}, goal));
  EXPECT_DOUBLE_EQ(penalty(e.evaluate(s, from_above), Penalty::kInsertApproach), 0.0);
  EXPECT_GT(penalty(e.evaluate(s, sideways), Penalty::kInsertApproach), 0.9);
}

TEST(Expert, ScoreIsBoundedAndFiniteOnAnyInput) {
  Scene s = scene(kCup, {Attribute::kLiquid, Attribute::kHot, Attribute::kFragile});
  SceneObject torso = object("cashier", Shape::cylinder(0.2, 1.7), {1.2, 0.0, 0.4}, {Attribute::kHuman});
  torso.is_human = true;
  s.objects.push_back(torso);
  s.objects.push_back(object("laptop", Shape::box(0.3, 0.2, 0.02), {0.6, 0.0, 0.01}, {Attribute::kElectronic}));
  s.activity = Activity::kInsert;
  JointLimitTable limits{{"j0", JointLimits{-1.0, 1.0, 1.0, false}}, {"j1", JointLimits{-1.0, 1.0, 1.0, false}}};
  for (const UserProfile& p : userProfiles()) {
    const SimulatedExpert e(p, limits);
    double lowest = 0.0;
    for (double w : p.weights) lowest -= w;
    std::mt19937 rng(7);
    std::normal_distribution<double> big(0.0, 5.0);
    auto check = [&](const Trajectory& t) {
      const double v = e.score(s, t);
      ASSERT_TRUE(std::isfinite(v));
      EXPECT_LE(v, 0.0);
      EXPECT_GE(v, lowest - 1e-9);
    };
    check(Trajectory{});
    check(trajectory(line(kA, kB), upright, evenTime, 1));
    check(trajectory(line(kA, kA), upright, [](double) { return 0.0; }));  // no motion, no time
    Trajectory nan = trajectory(line(kA, kB));
    nan.waypoints[3].object.translation().x() = std::nan("");
    check(nan);
    EXPECT_DOUBLE_EQ(e.score(s, nan), lowest);  // every penalty applies here, and each is at its worst
    for (int k = 0; k < 200; ++k) {
      Trajectory t = trajectory(line(kA, kB));
      for (Waypoint& w : t.waypoints) {
        w.time = big(rng);
        w.positions = Eigen::Vector2d(big(rng), big(rng));
        w.object.translation() = Eigen::Vector3d(big(rng), big(rng), big(rng));
        w.object.linear() = Eigen::Quaterniond(big(rng), big(rng), big(rng), big(rng)).normalized().toRotationMatrix();
        w.elbow = Eigen::Vector3d(big(rng), big(rng), big(rng));
        w.wrist = Eigen::Vector3d(big(rng), big(rng), big(rng));
      }
      check(t);
    }
  }
}

TEST(Expert, ProfilesDisagreeOnTradeOffs) {
  ASSERT_EQ(userProfiles().size(), 5u);
  for (const UserProfile& p : userProfiles()) EXPECT_TRUE(p.validate().ok()) << p.validate().message;
  const Result<UserProfile> unknown = userProfileByName("nobody");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message.find("safety_first"), std::string::npos);
  UserProfile bad = userProfiles()[0];
  bad.weights[2] = -1.0;
  EXPECT_NE(bad.validate().message.find("weights.above_hazard"), std::string::npos);

  // A hot coffee: straight past the customer (about 0.2 m clearance), or a long loop away from them.
  Scene s = scene(kCup, {Attribute::kHot});
  SceneObject torso = object("customer", Shape::cylinder(0.2, 1.7), {1.05, 0.0, 0.4}, {Attribute::kHuman});
  torso.is_human = true;
  s.objects.push_back(torso);
  const Trajectory direct = trajectory(line(kA, kB));
  const Trajectory loop = trajectory([](double u) -> Eigen::Vector3d {
    return kA + u * (kB - kA) + Eigen::Vector3d(-0.5 * std::sin(kPi * u), 0.0, 0.0);
  });
  const SimulatedExpert safety(userProfileByName("safety_first").value());
  const SimulatedExpert hurried(userProfileByName("hurried").value());
  EXPECT_GT(safety.score(s, loop), safety.score(s, direct));
  EXPECT_GT(hurried.score(s, direct), hurried.score(s, loop));
}

TEST(Labels, FixedThresholds) {
  EXPECT_EQ(likertLabel(0.0), 5);
  EXPECT_EQ(likertLabel(-0.10), 5);
  EXPECT_EQ(likertLabel(-0.1001), 4);
  EXPECT_EQ(likertLabel(-0.30), 4);
  EXPECT_EQ(likertLabel(-0.45), 3);
  EXPECT_EQ(likertLabel(-0.60), 3);
  EXPECT_EQ(likertLabel(-0.99), 2);
  EXPECT_EQ(likertLabel(-1.00), 2);
  EXPECT_EQ(likertLabel(-1.01), 1);
  EXPECT_EQ(likertLabel(-7.0), 1);
  EXPECT_EQ(likertLabel(std::nan("")), 1);
}

TEST(Labels, NoiseRateComesOutAsConfigured) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> label(1, 5);
  for (double rate : {0.0, 0.1, 0.3}) {
    int changed = 0;
    constexpr int kLabels = 20000;
    for (int k = 0; k < kLabels; ++k) {
      const int truth = label(rng);
      const int noisy = noisyLabel(truth, rate, rng);
      ASSERT_GE(noisy, 1);
      ASSERT_LE(noisy, 5);
      if (noisy != truth) {
        ++changed;
        ASSERT_EQ(std::abs(noisy - truth), 1);
      }
    }
    EXPECT_NEAR(static_cast<double>(changed) / kLabels, rate, 0.01) << "rate " << rate;
  }
  // At the ends the neighbour is reflected inwards: a noisy 1 is always 2 and a noisy 5 always 4.
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(noisyLabel(1, 1.0, rng), 2);
    EXPECT_EQ(noisyLabel(5, 1.0, rng), 4);
  }
}

TEST(Geometry, ClosedFormsOnKnownCases) {
  const Eigen::Isometry3d at_origin = Eigen::Isometry3d::Identity();
  EXPECT_NEAR(pointShapeDistance({1.0, 0.0, 0.0}, Shape::box(1.0, 1.0, 1.0), at_origin), 0.5, 1e-12);
  EXPECT_NEAR(pointShapeDistance({1.0, 1.0, 0.0}, Shape::box(1.0, 1.0, 1.0), at_origin), std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(pointShapeDistance({0.1, 0.1, 0.1}, Shape::box(1.0, 1.0, 1.0), at_origin), 0.0);
  EXPECT_NEAR(pointShapeDistance({0.0, 0.5, 0.0}, Shape::cylinder(0.2, 1.0), at_origin), 0.3, 1e-12);
  EXPECT_NEAR(pointShapeDistance({0.0, 0.0, 0.8}, Shape::cylinder(0.2, 1.0), at_origin), 0.3, 1e-12);
  EXPECT_NEAR(pointShapeDistance({0.0, 0.0, 2.0}, Shape::sphere(0.5), at_origin), 1.5, 1e-12);
  // A cylinder lying along x has an x half extent of half its length.
  Eigen::Isometry3d lying = Eigen::Isometry3d::Identity();
  lying.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Aabb box = worldAabb(Shape::cylinder(0.1, 1.0), lying);
  EXPECT_NEAR(box.max.x(), 0.5, 1e-12);
  EXPECT_NEAR(box.max.z(), 0.1, 1e-12);
  // The sphere cover contains every corner of a long box.
  const Shape knife = Shape::box(0.25, 0.03, 0.02);
  const std::vector<Sphere> cover = sphereCover(knife, at_origin);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(c & 1 ? 0.125 : -0.125, c & 2 ? 0.015 : -0.015, c & 4 ? 0.01 : -0.01);
    bool inside = false;
    for (const Sphere& s : cover) inside = inside || (corner - s.centre).norm() <= s.radius + 1e-12;
    EXPECT_TRUE(inside) << "corner " << c;
  }
  EXPECT_GT(cover.size(), 3u);
}

}  // namespace
}  // namespace sim
}  // namespace coactive
