// Planning for a learned preference (Planner::propose) with a stand-in score (the learner's w . phi is not visible to
// the planner): proposals score higher than their seeds, keep the endpoints, are valid trajectories as the
// sampler makes them, repeat exactly per seed, keep held waypoints exactly, and bad seeds are refused by name.
#include <gtest/gtest.h>

#include <algorithm>

#include "coactive_planner/path_tools.h"
#include "coactive_planner/planner.h"
#include "planner_test_support.h"

namespace coactive {
namespace {

/// Prefers carrying the object low: minus its mean height.
double lowCarry(const Trajectory& t) {
  double z = 0.0;
  for (const Waypoint& w : t.waypoints) z += w.object.translation().z();
  return -z / static_cast<double>(t.waypoints.size());
}

class ProposeTest : public ::testing::Test {
 protected:
  ProposeTest() : model_(test::baxter()), planner_(test::makePlanner(model_)), scene_(test::checkoutScene()) {}

  std::vector<Trajectory> seeds(std::size_t count) {
    SampleRequest request;
    request.count = static_cast<std::uint32_t>(count);
    request.seed = 11;
    request.time_budget = 60.0;
    const SampleResult sampled = planner_.sample(scene_, request);
    EXPECT_EQ(sampled.trajectories.size(), count) << sampled.status.toString();
    return sampled.trajectories;
  }

  static ProposeSettings generous() {
    ProposeSettings settings;
    settings.time_budget = 60.0;  // no deadline effects in the tests
    return settings;
  }

  RobotModel model_;
  Planner planner_;
  Scene scene_;
};

TEST_F(ProposeTest, ProposalsScoreHigherKeepTheEndpointsAndAreValid) {
  const std::vector<Trajectory> given = seeds(5);
  const ProposeResult result = planner_.propose(scene_, given, lowCarry, 3, generous());
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  ASSERT_GE(result.proposals.size(), 3u) << result.status.message;
  for (const Proposal& p : result.proposals) {
    const Trajectory& seed = given[p.seed];
    EXPECT_GT(p.score, p.seed_score);
    EXPECT_DOUBLE_EQ(p.score, lowCarry(p.trajectory));
    EXPECT_DOUBLE_EQ(p.seed_score, lowCarry(seed));
    EXPECT_EQ(p.trajectory.waypoints.front().positions, seed.waypoints.front().positions);
    EXPECT_EQ(p.trajectory.waypoints.back().positions, seed.waypoints.back().positions);
    EXPECT_EQ(p.trajectory.size(), seed.size());
    EXPECT_EQ(p.trajectory.id, seed.id + "_p");
    EXPECT_EQ(p.trajectory.generator, "proposed");
    // Valid as the planner validates any trajectory: dense collision check and the limits.
    const CompleteResult check = planner_.complete(scene_, p.trajectory, 0);
    EXPECT_TRUE(check.status.ok()) << p.trajectory.id << ": " << check.status.toString();
    EXPECT_FALSE(p.trajectory.waypoints[1].velocities.size() == 0) << "timed like a sampled trajectory";
  }
}

TEST_F(ProposeTest, RepeatsExactlyPerSeed) {
  const std::vector<Trajectory> given = seeds(3);
  const ProposeResult a = planner_.propose(scene_, given, lowCarry, 9, generous());
  const ProposeResult b = planner_.propose(scene_, given, lowCarry, 9, generous());
  ASSERT_EQ(a.proposals.size(), b.proposals.size());
  for (std::size_t i = 0; i < a.proposals.size(); ++i) {
    ASSERT_EQ(a.proposals[i].trajectory.size(), b.proposals[i].trajectory.size());
    for (std::size_t j = 0; j < a.proposals[i].trajectory.size(); ++j) {
      EXPECT_EQ(a.proposals[i].trajectory.waypoints[j].positions, b.proposals[i].trajectory.waypoints[j].positions);
    }
  }
}

TEST_F(ProposeTest, BadSeedsAreRefusedByName) {
  std::vector<Trajectory> given = seeds(2);
  given[1].waypoints[5].positions[1] = 50.0;  // far outside the limits
  const ProposeResult bad = planner_.propose(scene_, given, lowCarry, 1, generous());
  EXPECT_EQ(bad.status.code, StatusCode::kInvalidTrajectory);
  EXPECT_NE(bad.status.message.find("seed 1"), std::string::npos) << bad.status.message;
  EXPECT_TRUE(bad.proposals.empty());
  EXPECT_EQ(planner_.propose(scene_, {}, lowCarry, 1).status.code, StatusCode::kInvalidArgument);
  given.resize(1);
  given[0].waypoints.resize(2);
  EXPECT_FALSE(planner_.propose(scene_, given, lowCarry, 1).status.ok());
}

// A refinement of a person's correction keeps what they moved: the held waypoints stay exactly where they were, the
// rest still improves, and the path stays smooth around them (no kink where the noise is held at zero).
TEST_F(ProposeTest, HeldWaypointsStayExactlyAndTheRestImproves) {
  const std::vector<Trajectory> given = seeds(2);
  ProposeSettings settings = generous();
  settings.held_waypoints = {{10, 11}, {}};
  const ProposeResult result = planner_.propose(scene_, given, lowCarry, 4, settings);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  bool held_seed_improved = false;
  for (const Proposal& p : result.proposals) {
    EXPECT_GT(p.score, p.seed_score);
    if (p.seed != 0) continue;
    held_seed_improved = true;
    const Trajectory& seed = given[0];
    EXPECT_EQ(p.trajectory.waypoints[10].positions, seed.waypoints[10].positions);
    EXPECT_EQ(p.trajectory.waypoints[11].positions, seed.waypoints[11].positions);
    double moved = 0.0, largest_step = 0.0, seed_largest_step = 0.0;
    for (std::size_t i = 1; i + 1 < seed.size(); ++i) {
      moved = std::max(moved, (p.trajectory.waypoints[i].positions - seed.waypoints[i].positions).norm());
      largest_step = std::max(largest_step,
                              (p.trajectory.waypoints[i + 1].positions - p.trajectory.waypoints[i].positions).norm());
      seed_largest_step =
          std::max(seed_largest_step, (seed.waypoints[i + 1].positions - seed.waypoints[i].positions).norm());
    }
    EXPECT_GT(moved, 0.01) << "the other waypoints moved";
    EXPECT_LT(largest_step, 2.0 * seed_largest_step + 0.05) << "no jump next to the held waypoints";
  }
  EXPECT_TRUE(held_seed_improved) << result.status.message;
  std::vector<Trajectory> one = {given[0]};
  ProposeSettings bad = generous();
  bad.held_waypoints = {{0}};
  EXPECT_EQ(planner_.propose(scene_, one, lowCarry, 4, bad).status.code, StatusCode::kInvalidArgument);
  bad.held_waypoints = {{given[0].size() - 1}};
  EXPECT_EQ(planner_.propose(scene_, one, lowCarry, 4, bad).status.code, StatusCode::kInvalidArgument);
  bad.held_waypoints = {{5}, {6}};
  const ProposeResult mismatched = planner_.propose(scene_, one, lowCarry, 4, bad);
  EXPECT_EQ(mismatched.status.code, StatusCode::kInvalidArgument);
  EXPECT_NE(mismatched.status.message.find("held_waypoints"), std::string::npos) << mismatched.status.message;
}

// With iterations_per_call 60 the call's iterations are shared out over its seeds: one seed is searched six times as
// long and ends better over the fixture's six seeds (the low carry saturates on this scene, so by little: 0.61
// against 0.54 of gain in all); six or more seeds keep STOMP's own ten iterations each, exactly as without it.
TEST_F(ProposeTest, OneSeedGetsTheIterationsOfTheWholeCall) {
  const std::vector<Trajectory> given = seeds(6);
  ProposeSettings shared = generous();
  shared.iterations_per_call = 60;
  const ProposeSettings per_seed = generous();
  int better = 0;
  double gain_shared = 0.0, gain_per_seed = 0.0;
  for (const Trajectory& seed : given) {
    const ProposeResult a = planner_.propose(scene_, {seed}, lowCarry, 5, shared);
    const ProposeResult b = planner_.propose(scene_, {seed}, lowCarry, 5, per_seed);
    ASSERT_TRUE(a.status.ok() && b.status.ok()) << a.status.toString() << " / " << b.status.toString();
    const double score_a = a.proposals.empty() ? lowCarry(seed) : a.proposals[0].score;
    const double score_b = b.proposals.empty() ? lowCarry(seed) : b.proposals[0].score;
    better += score_a > score_b ? 1 : 0;
    gain_shared += score_a - lowCarry(seed);
    gain_per_seed += score_b - lowCarry(seed);
  }
  EXPECT_GE(better, 3) << "of 6 seeds";
  EXPECT_GT(gain_shared, gain_per_seed);

  const ProposeResult all_a = planner_.propose(scene_, given, lowCarry, 5, shared);
  const ProposeResult all_b = planner_.propose(scene_, given, lowCarry, 5, per_seed);
  ASSERT_EQ(all_a.proposals.size(), all_b.proposals.size());
  for (std::size_t i = 0; i < all_a.proposals.size(); ++i) {
    for (std::size_t j = 0; j < all_a.proposals[i].trajectory.size(); ++j) {
      EXPECT_EQ(all_a.proposals[i].trajectory.waypoints[j].positions,
                all_b.proposals[i].trajectory.waypoints[j].positions);
    }
  }
  ProposeSettings bad = generous();
  bad.iterations_per_call = -1;
  EXPECT_EQ(planner_.propose(scene_, {given[0]}, lowCarry, 5, bad).status.code, StatusCode::kInvalidArgument);
}

TEST_F(ProposeTest, AScoreThatCannotImproveGivesNoProposal) {
  const ProposeResult flat = planner_.propose(
      scene_, seeds(2), [](const Trajectory&) { return 1.0; }, 1, generous());
  EXPECT_TRUE(flat.status.ok());
  EXPECT_TRUE(flat.proposals.empty());
}

}  // namespace
}  // namespace coactive
