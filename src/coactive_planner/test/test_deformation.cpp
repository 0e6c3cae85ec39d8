// The minimum-jerk deformation (deformation.h): fixed endpoints and span, exact targets, the smoothness bound,
// minimality against a one-waypoint bump, several targets at once, determinism, and its refusals; the bounded one
// (a push next to the span's start held and blended back, a joint limit respected, the free one where neither binds).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coactive_planner/deformation.h"

namespace coactive {
namespace {

/// A smooth 7-joint path of `n` waypoints with a little seeded noise (like a sampled candidate).
JointPath wavyPath(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  JointPath path;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j) q[j] = 0.3 * j * s + 0.2 * std::sin(3.0 * s + j) + noise(rng);
    path.push_back(q);
  }
  return path;
}

Eigen::VectorXd offset(double scale) {
  Eigen::VectorXd d(7);
  d << 0.2, -0.1, 0.15, 0.05, -0.2, 0.1, 0.3;
  return scale * d;
}

TEST(Deformation, KeepsEndpointsHitsTheTargetAndChangesTheWholeInterior) {
  const JointPath path = wavyPath(30, 1);
  const DeformationTarget target{12, path[12] + offset(1.0)};
  Result<JointPath> h = minimumJerkDeformation(path, {target}, 0, 29);
  ASSERT_TRUE(h.ok()) << h.status().toString();
  const JointPath deformed = addDeformation(path, h.value());
  EXPECT_EQ(deformed.front(), path.front());
  EXPECT_EQ(deformed.back(), path.back());
  EXPECT_LT((deformed[12] - target.positions).cwiseAbs().maxCoeff(), 1e-6);
  int changed = 0;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) changed += (deformed[i] - path[i]).norm() > 1e-4 ? 1 : 0;
  EXPECT_GT(changed, 20) << "the rest of the motion follows, not one bump around the waypoint";
  // The deformation leaves and rejoins the path without a kink: its first steps are tiny next to the push.
  EXPECT_LT(h.value()[1].norm(), 0.05 * offset(1.0).norm());
  EXPECT_LT(h.value()[28].norm(), 0.05 * offset(1.0).norm());
}

TEST(Deformation, StaysInsideItsSpan) {
  const JointPath path = wavyPath(30, 2);
  Result<JointPath> h = minimumJerkDeformation(path, {{15, path[15] + offset(0.5)}}, 10, 22);
  ASSERT_TRUE(h.ok());
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i <= 10 || i >= 22) {
      EXPECT_EQ(h.value()[i].norm(), 0.0) << "waypoint " << i;
    } else {
      EXPECT_GT(h.value()[i].norm(), 0.0) << "waypoint " << i;
    }
  }
}

TEST(Deformation, SmoothnessIsWithinTheShownPathPlusTheDeformationsOwn) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const JointPath path = wavyPath(30, seed);
    const std::size_t k = 3 + seed % 24;
    Result<JointPath> h = minimumJerkDeformation(path, {{k, path[k] + offset(0.3 + 0.1 * (seed % 5))}}, 0, 29);
    ASSERT_TRUE(h.ok());
    const double bound = jerkNorm(path) + jerkNorm(h.value());
    EXPECT_LE(jerkNorm(addDeformation(path, h.value())), bound * (1.0 + 1e-12)) << "seed " << seed;
  }
}

TEST(Deformation, NeedsLessJerkThanABump) {
  // The raised-cosine blend it replaces (radius 5 around the waypoint) reaches the same target with more jerk.
  const JointPath path = wavyPath(30, 3);
  const std::size_t k = 14;
  const Eigen::VectorXd delta = offset(1.0);
  Result<JointPath> h = minimumJerkDeformation(path, {{k, path[k] + delta}}, 0, 29);
  ASSERT_TRUE(h.ok());
  JointPath bump(path.size(), Eigen::VectorXd::Zero(7));
  for (int i = -5; i <= 5; ++i) bump[k + i] = 0.5 * (1.0 + std::cos(M_PI * i / 5.0)) * delta;
  EXPECT_LT(jerkNorm(h.value()), 0.5 * jerkNorm(bump));
}

TEST(Deformation, SatisfiesSeveralTargetsTogether) {
  const JointPath path = wavyPath(30, 4);
  const std::vector<DeformationTarget> targets = {
      {6, path[6] + offset(0.4)}, {14, path[14] - offset(0.3)}, {21, path[21] + offset(0.2)}};
  Result<JointPath> h = minimumJerkDeformation(path, targets, 0, 29);
  ASSERT_TRUE(h.ok());
  const JointPath deformed = addDeformation(path, h.value());
  for (const DeformationTarget& t : targets) {
    EXPECT_LT((deformed[t.index] - t.positions).cwiseAbs().maxCoeff(), 1e-6) << "waypoint " << t.index;
  }
  EXPECT_EQ(deformed.front(), path.front());
  EXPECT_EQ(deformed.back(), path.back());
}

TEST(Deformation, IsDeterministic) {
  const JointPath path = wavyPath(40, 5);
  const std::vector<DeformationTarget> targets = {{9, path[9] + offset(0.5)}, {30, path[30] + offset(-0.2)}};
  const Result<JointPath> a = minimumJerkDeformation(path, targets, 0, 39);
  const Result<JointPath> b = minimumJerkDeformation(path, targets, 0, 39);
  ASSERT_TRUE(a.ok() && b.ok());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_EQ(a.value()[i], b.value()[i]);
}

TEST(Deformation, RefusesTargetsOutsideTheInteriorAndRepeatedOnes) {
  const JointPath path = wavyPath(30, 6);
  EXPECT_EQ(minimumJerkDeformation(path, {{0, path[0]}}, 0, 29).status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(minimumJerkDeformation(path, {{29, path[29]}}, 0, 29).status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(minimumJerkDeformation(path, {{5, path[5]}}, 10, 20).status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(minimumJerkDeformation(path, {{5, path[5]}, {5, path[5]}}, 0, 29).status().code,
            StatusCode::kInvalidArgument);
  EXPECT_EQ(minimumJerkDeformation(path, {{5, Eigen::VectorXd::Zero(3)}}, 0, 29).status().code,
            StatusCode::kInvalidArgument);
  EXPECT_EQ(minimumJerkDeformation(path, {{5, path[5]}}, 4, 5).status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(minimumJerkDeformation(path, {}, 0, 29).status().code, StatusCode::kInvalidArgument);
}

TEST(Deformation, JerkNormOfStraightAndKinkedPaths) {
  JointPath line;
  for (int i = 0; i < 10; ++i) line.push_back(Eigen::VectorXd::Constant(2, 0.1 * i));
  EXPECT_NEAR(jerkNorm(line), 0.0, 1e-12);
  JointPath kink = line;
  kink[5] += Eigen::VectorXd::Constant(2, 0.1);
  EXPECT_GT(jerkNorm(kink), 0.1);
  EXPECT_EQ(jerkNorm(JointPath(3, Eigen::VectorXd::Ones(2))), 0.0);
}

TEST(BoundedDeformation, APushNextToTheSpanStartShiftsTheMotionAndBlendsBack) {
  // The zero-G case: the target is the first waypoint after the span's start. The free deformation swings the arm
  // many times as far as the push; the bounded one holds the push and blends back to the goal.
  const JointPath path = wavyPath(30, 7);
  const Eigen::VectorXd push = offset(0.3);
  const DeformationTarget target{7, path[7] + push};
  Result<JointPath> free = minimumJerkDeformation(path, {target}, 6, 29);
  ASSERT_TRUE(free.ok());
  double swing = 0.0;
  for (const Eigen::VectorXd& h : free.value()) swing = std::max(swing, h.norm());
  EXPECT_GT(swing, 5.0 * push.norm()) << "the free deformation's overshoot this bound exists for";

  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(7, 10.0);
  Result<JointPath> bounded = boundedMinimumJerkDeformation(path, {target}, 6, 29, -wide, wide);
  ASSERT_TRUE(bounded.ok()) << bounded.status().toString();
  const JointPath& h = bounded.value();
  for (std::size_t i = 0; i < path.size(); ++i) {
    for (int j = 0; j < 7; ++j) {
      const double slack = kOvershootTolerance * std::abs(push[j]) + 1e-12;
      EXPECT_LE(h[i][j], std::max(0.0, push[j]) + slack) << "waypoint " << i << " joint " << j;
      EXPECT_GE(h[i][j], std::min(0.0, push[j]) - slack) << "waypoint " << i << " joint " << j;
    }
  }
  EXPECT_LT((path[7] + h[7] - target.positions).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(h[6].norm(), 0.0);
  EXPECT_EQ(h[29].norm(), 0.0);
  EXPECT_GT(h[10].dot(push), 0.8 * push.squaredNorm()) << "the motion keeps the push for a while";
  EXPECT_LT(h[27].norm(), 0.1 * push.norm()) << "and blends back to the goal";
  EXPECT_LE(jerkNorm(addDeformation(path, h)), (jerkNorm(path) + jerkNorm(h)) * (1.0 + 1e-12));
}

TEST(BoundedDeformation, StopsAtTheJointLimit) {
  // The arm at rest, pushed so that joint 6 reaches its upper limit exactly: no other waypoint may pass it.
  const JointPath path(30, Eigen::VectorXd::Zero(7));
  const DeformationTarget target{8, offset(1.0)};
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(7, -10.0);
  Eigen::VectorXd upper = Eigen::VectorXd::Constant(7, 10.0);
  upper[6] = target.positions[6];
  Result<JointPath> free = minimumJerkDeformation(path, {target}, 0, 29);
  ASSERT_TRUE(free.ok());
  double highest = -1e9;
  for (const Eigen::VectorXd& h : free.value()) highest = std::max(highest, h[6]);
  ASSERT_GT(highest, upper[6]) << "the free deformation must cross the limit for this test to mean anything";
  Result<JointPath> bounded = boundedMinimumJerkDeformation(path, {target}, 0, 29, lower, upper);
  ASSERT_TRUE(bounded.ok()) << bounded.status().toString();
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i != target.index) EXPECT_LE(bounded.value()[i][6], upper[6] - kLimitMargin + 1e-12) << "waypoint " << i;
  }
  EXPECT_LT((bounded.value()[8] - target.positions).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BoundedDeformation, EqualsTheFreeOneWhenNoBoundIsTouched) {
  // A push in the middle of the span does not overshoot: the bounded deformation is the free one.
  const JointPath path = wavyPath(31, 9);
  const DeformationTarget target{15, path[15] + offset(0.5)};
  const Result<JointPath> free = minimumJerkDeformation(path, {target}, 0, 30);
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(7, 10.0);
  const Result<JointPath> bounded = boundedMinimumJerkDeformation(path, {target}, 0, 30, -wide, wide);
  ASSERT_TRUE(free.ok() && bounded.ok());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_EQ(free.value()[i], bounded.value()[i]) << "waypoint " << i;
}

TEST(BoundedDeformation, RefusesLimitsOfTheWrongSize) {
  const JointPath path = wavyPath(30, 10);
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(7, 10.0);
  EXPECT_EQ(
      boundedMinimumJerkDeformation(path, {{5, path[5]}}, 0, 29, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3))
          .status()
          .code,
      StatusCode::kInvalidArgument);
  EXPECT_EQ(boundedMinimumJerkDeformation(path, {{0, path[0]}}, 0, 29, -wide, wide).status().code,
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace coactive
