// Features pinned to hand-computed values on tiny scenes: phi_O blocks, uprightness, spectra, phi_robot, distances,
// group switches, resampling, degenerate input, and the fast path against the FCL / naive-DFT reference.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "coactive_learner/features.h"
#include "synthetic.h"

namespace coactive {
namespace {

using A = Attribute;

SceneObject box(const std::string& id, Eigen::Vector3d size, Eigen::Vector3d center, std::initializer_list<A> attrs) {
  SceneObject o;
  o.id = id;
  o.shape = Shape::box(size.x(), size.y(), size.z());
  o.pose = Eigen::Translation3d(center) * Eigen::Quaterniond::Identity();
  for (A a : attrs) o.attributes.set(static_cast<int>(a));
  return o;
}

Scene cupScene() {
  Scene scene;
  scene.id = "test/cup";
  scene.frame_id = "base";
  scene.held.name = "cup_of_water";
  scene.held.shape = Shape::cylinder(0.04, 0.1);
  scene.held.attributes.set(static_cast<int>(A::kLiquid));
  scene.goal = Eigen::Translation3d(0.1, 0, 0.3) * Eigen::Quaterniond::Identity();
  return scene;
}

// A trajectory through the given object poses at uniform times with a fixed arm.
Trajectory through(const std::vector<Eigen::Isometry3d>& poses) {
  Trajectory t;
  t.id = "test";
  for (std::size_t j = 0; j < poses.size(); ++j) {
    Waypoint w;
    w.time = 0.1 * j;
    w.object = poses[j];
    w.shoulder = Eigen::Vector3d(0, 0, 0.5);
    w.elbow = Eigen::Vector3d(0.2, 0, 0.4);
    w.wrist = Eigen::Vector3d(0.4, 0, 0.4);
    t.waypoints.push_back(w);
  }
  return t;
}

Trajectory line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int n,
                const std::function<Eigen::Matrix3d(double)>& rotation = nullptr,
                const std::function<double(double)>& dz = nullptr) {
  std::vector<Eigen::Isometry3d> poses;
  for (int j = 0; j < n; ++j) {
    const double u = n > 1 ? static_cast<double>(j) / (n - 1) : 0.0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1 - u) * from + u * to;
    if (dz) pose.translation().z() += dz(u);
    if (rotation) pose.linear() = rotation(u);
    poses.push_back(pose);
  }
  return through(poses);
}

Eigen::VectorXd features(const Scene& scene, const Trajectory& t, const FeatureSettings& settings = {}) {
  FeatureExtractor extractor(settings);
  Result<Eigen::VectorXd> phi = extractor.compute(scene, t);
  EXPECT_TRUE(phi.ok()) << phi.status().toString();
  return phi.ok() ? phi.value() : Eigen::VectorXd::Zero(kFeatureDim);
}

TEST(FeatureLayout, DimensionsAndIndexMap) {
  EXPECT_EQ(kFeatureDim, 271);
  EXPECT_EQ(kObjectObjectDim, 196);
  EXPECT_EQ(kEnvironmentDim, 75);
  EXPECT_EQ(objectObjectIndex(A::kElectronic, A::kLiquid, EdgeFeature::kBelow), 159);
  EXPECT_EQ(objectObjectIndex(A::kHuman, A::kHuman, EdgeFeature::kBelow), 195);
  EXPECT_EQ(robotIndex(2, RobotFeature::kElbowZAtWristMaxZ), 222);
  EXPECT_EQ(kObjectCosineOverallIndex, 250);
  EXPECT_EQ(spectrogramIndex(2, 1), 270);
  int covered = 0;
  for (int g = 0; g < kNumFeatureGroups; ++g) covered += featureRange(static_cast<FeatureGroup>(g)).size;
  EXPECT_EQ(covered, kFeatureDim);
  FeatureExtractor extractor;
  const Result<Eigen::VectorXd> phi = extractor.compute(cupScene(), line({0, 0, 0.3}, {0.1, 0, 0.3}, 30));
  ASSERT_TRUE(phi.ok());
  EXPECT_EQ(phi->size(), 271);
}

TEST(ObjectObjectFeatures, CupOfWaterAboveLaptopSetsElectronicLiquidBelow) {
  Scene scene = cupScene();
  // Laptop top at z = 0.02; the cup's bottom is at 0.25 along the whole carry, 0.23 above it.
  scene.objects.push_back(box("laptop", {0.3, 0.2, 0.02}, {0, 0, 0.01}, {A::kElectronic}));
  // A fragile box beside the path: footprint gap 0.25 - 0.05 - 0.04 = 0.16, same height band, never below.
  scene.objects.push_back(box("vase", {0.6, 0.1, 0.3}, {0, 0.25, 0.15}, {A::kFragile}));
  // A sharp object 2 m away: no edge at all.
  scene.objects.push_back(box("knife", {0.2, 0.03, 0.02}, {2, 0, 0.01}, {A::kSharp}));
  const Eigen::VectorXd phi = features(scene, line({-0.1, 0, 0.3}, {0.1, 0, 0.3}, 30));

  EXPECT_NEAR(phi[objectObjectIndex(A::kElectronic, A::kLiquid, EdgeFeature::kBelow)], 1.0, 1e-12);
  EXPECT_NEAR(phi[objectObjectIndex(A::kElectronic, A::kLiquid, EdgeFeature::kProximityX)], 1.0, 1e-12);
  EXPECT_NEAR(phi[objectObjectIndex(A::kElectronic, A::kLiquid, EdgeFeature::kProximityY)], 1.0, 1e-12);
  EXPECT_NEAR(phi[objectObjectIndex(A::kElectronic, A::kLiquid, EdgeFeature::kProximityZ)], (0.3 - 0.23) / 0.3, 1e-9);
  EXPECT_NEAR(phi[objectObjectIndex(A::kFragile, A::kLiquid, EdgeFeature::kProximityX)], 1.0, 1e-12);
  EXPECT_NEAR(phi[objectObjectIndex(A::kFragile, A::kLiquid, EdgeFeature::kProximityY)], (0.3 - 0.16) / 0.3, 1e-9);
  EXPECT_NEAR(phi[objectObjectIndex(A::kFragile, A::kLiquid, EdgeFeature::kProximityZ)], 1.0, 1e-12);
  EXPECT_EQ(phi[objectObjectIndex(A::kFragile, A::kLiquid, EdgeFeature::kBelow)], 0.0);
  // Nothing else in phi_O: only the (electronic, liquid) and (fragile, liquid) blocks are set.
  int nonzero = 0;
  for (int i = 0; i < kObjectObjectDim; ++i) nonzero += phi[i] != 0.0;
  EXPECT_EQ(nonzero, 7);

  // phi_obj_env: 0.23 m above the laptop, 0.16 m beside the vase, no table, goal 0.1 m along x from the end.
  for (int t = 0; t < 3; ++t) {
    EXPECT_NEAR(phi[objectEnvIndex(t, EnvDistance::kVertical)], 0.23 / kVerticalDistanceCap, 1e-9);
    EXPECT_NEAR(phi[objectEnvIndex(t, EnvDistance::kHorizontal)], 0.16 / kHorizontalDistanceCap, 1e-9);
    EXPECT_EQ(phi[objectEnvIndex(t, EnvDistance::kTable)], 1.0) << "no table: the cap";
  }
  EXPECT_NEAR(phi[objectEnvIndex(2, EnvDistance::kGoal)], 0.0, 1e-12);
  EXPECT_NEAR(phi[objectEnvIndex(0, EnvDistance::kGoal)], (0.2 - 0.2 * 9 / 29) / kGoalDistanceCap, 1e-9);
  EXPECT_NEAR(phi[kMeanVerticalIndex], 0.23, 1e-9);
  EXPECT_NEAR(phi[kMeanHorizontalIndex], 0.16 / kHorizontalDistanceCap, 1e-9);
  for (int t = 0; t < 3; ++t) EXPECT_NEAR(phi[spectrogramIndex(t, 1)], 0.0, 1e-12) << "constant height above";
}

TEST(ObjectObjectFeatures, PartlyOverTheLaptopCountsOnlyThoseWaypoints) {
  Scene scene = cupScene();
  scene.objects.push_back(box("laptop", {0.3, 0.2, 0.02}, {0, 0, 0.01}, {A::kElectronic}));
  scene.held.attributes.set(static_cast<int>(A::kHot));
  // x from -0.45 to 0.45 in steps of 0.9/29: the centre is over the laptop (|x| <= 0.15) at j = 10..19.
  const Eigen::VectorXd phi = features(scene, line({-0.45, 0, 1.0}, {0.45, 0, 1.0}, 30));
  EXPECT_NEAR(phi[objectObjectIndex(A::kElectronic, A::kLiquid, EdgeFeature::kBelow)], 10.0 / 30, 1e-12);
  EXPECT_NEAR(phi[objectObjectIndex(A::kElectronic, A::kHot, EdgeFeature::kBelow)], 10.0 / 30, 1e-12)
      << "every held attribute gets the edge";
  EXPECT_EQ(phi[objectObjectIndex(A::kElectronic, A::kLiquid, EdgeFeature::kProximityZ)], 0.0)
      << "0.93 m above: no z proximity";
}

TEST(ObjectFeatures, UprightCarryHasCosineOneEverywhere) {
  const Eigen::VectorXd phi = features(
      cupScene(), line({0, 0, 0.3}, {0.1, 0, 0.3}, 30, nullptr, [](double u) { return 0.2 * std::sin(M_PI * u); }));
  for (int t = 0; t < 3; ++t) {
    EXPECT_DOUBLE_EQ(phi[objectCosineIndex(t)], 1.0);
    EXPECT_EQ(phi[objectPowerIndex(t, ObjectSignal::kAngle, 0)], 0.0);
    EXPECT_EQ(phi[objectPowerIndex(t, ObjectSignal::kAngle, 1)], 0.0);
  }
  EXPECT_DOUBLE_EQ(phi[kObjectCosineOverallIndex], 1.0);
}

TEST(ObjectFeatures, TiltInTheMiddleLowersTheMiddleCosine) {
  const double peak = 0.6;
  auto tilt = [&](double u) {
    return Eigen::AngleAxisd(peak * std::pow(std::sin(M_PI * u), 8), Eigen::Vector3d::UnitX()).toRotationMatrix();
  };
  const Eigen::VectorXd phi = features(cupScene(), line({0, 0, 0.3}, {0.1, 0, 0.3}, 30, tilt));
  const double largest = peak * std::pow(std::sin(M_PI * 14 / 29), 8);  // waypoints 14 and 15 tie
  EXPECT_NEAR(phi[objectCosineIndex(1)], std::cos(largest), 1e-9);
  EXPECT_NEAR(phi[kObjectCosineOverallIndex], std::cos(largest), 1e-9);
  EXPECT_NEAR(phi[objectCosineIndex(0)], std::cos(peak * std::pow(std::sin(M_PI * 9 / 29), 8)), 1e-9);
  EXPECT_GT(phi[objectPowerIndex(1, ObjectSignal::kAngle, 0)], 0.0);
}

TEST(ObjectFeatures, BobbingPathHasMoreHighBandPowerInZ) {
  auto arc = [](double u) { return 0.2 * std::sin(M_PI * u); };
  // 12 cycles over 30 waypoints: 4 cycles per third of 10 samples, bin 4 of the high band {3, 4, 5}.
  auto bobbing = [](double u) { return 0.2 * std::sin(M_PI * u) + 0.02 * std::sin(2 * M_PI * 12 * u * 29 / 30); };
  const Eigen::VectorXd smooth = features(cupScene(), line({0, 0, 0.3}, {0.4, 0, 0.3}, 30, nullptr, arc));
  const Eigen::VectorXd bobs = features(cupScene(), line({0, 0, 0.3}, {0.4, 0, 0.3}, 30, nullptr, bobbing));
  for (int t = 0; t < 3; ++t) {
    const double high_smooth = smooth[objectPowerIndex(t, ObjectSignal::kZ, 1)];
    const double high_bobs = bobs[objectPowerIndex(t, ObjectSignal::kZ, 1)];
    EXPECT_GT(high_bobs, 10.0 * high_smooth + 0.01) << "third " << t;
    // About the sinusoid's 0.02^2 / 2 in one of the three high bins.
    EXPECT_NEAR(high_bobs * kPositionPowerScaleHigh, 0.02 * 0.02 / 2 / 3, 0.5 * 0.02 * 0.02 / 2 / 3) << "third " << t;
    EXPECT_NEAR(bobs[objectPowerIndex(t, ObjectSignal::kX, 1)], smooth[objectPowerIndex(t, ObjectSignal::kX, 1)], 1e-12)
        << "x is the same straight line";
    EXPECT_LT(smooth[objectPowerIndex(t, ObjectSignal::kX, 0)], 1e-20) << "a straight line in x has no power";
  }
  EXPECT_GT(smooth[objectPowerIndex(1, ObjectSignal::kZ, 0)], 0.0) << "the arc itself is low-band power";
}

TEST(RobotFeatures, KnownArmPoseInCylindricalCoordinates) {
  Trajectory t = line({0, 0, 0.3}, {0.1, 0, 0.3}, 30);
  const Eigen::Vector3d shoulder(0.1, -0.2, 0.3);
  for (Waypoint& w : t.waypoints) {
    w.shoulder = shoulder;
    w.wrist = shoulder + Eigen::Vector3d(0.3, 0, 0);
    w.elbow = shoulder + Eigen::Vector3d(0.2, 0, 0.1);
  }
  t.waypoints[3].wrist = shoulder + Eigen::Vector3d(0.5, 0, 0);  // largest r
  t.waypoints[3].elbow = shoulder + Eigen::Vector3d(0.2, 0, 0.11);
  t.waypoints[5].wrist = shoulder + Eigen::Vector3d(0, 0.35, 0);  // largest theta (pi/2)
  t.waypoints[5].elbow = shoulder + Eigen::Vector3d(0.2, 0, 0.22);
  t.waypoints[7].wrist = shoulder + Eigen::Vector3d(0.2, 0.2, 0.3);  // largest z
  t.waypoints[7].elbow = shoulder + Eigen::Vector3d(0.2, 0, 0.33);
  t.waypoints[4].elbow = shoulder + Eigen::Vector3d(0.05, -0.05, -0.1);  // smallest r, theta and z of the elbow
  const Eigen::VectorXd phi = features(cupScene(), t);
  using R = RobotFeature;
  EXPECT_NEAR(phi[robotIndex(0, R::kWristMaxR)], 0.5 / kArmLengthScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kWristMaxTheta)], (M_PI / 2) / kAngleScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kWristMaxZ)], 0.3 / kArmLengthScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kElbowMinR)], std::hypot(0.05, 0.05) / kArmLengthScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kElbowMinTheta)], (-M_PI / 4) / kAngleScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kElbowMinZ)], -0.1 / kArmLengthScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kElbowZAtWristMaxR)], 0.11 / kArmLengthScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kElbowZAtWristMaxTheta)], 0.22 / kArmLengthScale, 1e-12);
  EXPECT_NEAR(phi[robotIndex(0, R::kElbowZAtWristMaxZ)], 0.33 / kArmLengthScale, 1e-12);
  for (int third = 1; third < 3; ++third) {
    EXPECT_NEAR(phi[robotIndex(third, R::kWristMaxR)], 0.3, 1e-12);
    EXPECT_NEAR(phi[robotIndex(third, R::kWristMaxTheta)], 0.0, 1e-12);
    EXPECT_NEAR(phi[robotIndex(third, R::kElbowMinR)], 0.2, 1e-12);
    EXPECT_NEAR(phi[robotIndex(third, R::kElbowMinZ)], 0.1, 1e-12);
    EXPECT_NEAR(phi[robotIndex(third, R::kElbowZAtWristMaxR)], 0.1, 1e-12) << "first waypoint of the tie";
  }
}

TEST(EnvironmentFeatures, TableDistanceAndSurfaceBelow) {
  Scene scene = cupScene();
  SceneObject table = box("counter", {2, 2, 0.1}, {0, 0, -0.05}, {});
  table.is_table = true;
  scene.objects.push_back(table);
  // Cup bottom at 0.25 over the table top (0): table and vertical distance 0.25 everywhere.
  const Eigen::VectorXd phi = features(scene, line({-0.1, 0, 0.3}, {0.1, 0, 0.3}, 30));
  for (int t = 0; t < 3; ++t) {
    EXPECT_NEAR(phi[objectEnvIndex(t, EnvDistance::kTable)], 0.25 / kTableDistanceCap, 1e-9);
    EXPECT_NEAR(phi[objectEnvIndex(t, EnvDistance::kVertical)], 0.25 / kVerticalDistanceCap, 1e-9);
    EXPECT_EQ(phi[objectEnvIndex(t, EnvDistance::kHorizontal)], 1.0) << "the table is not a surrounding object";
  }
  for (int i = 0; i < kObjectObjectDim; ++i) EXPECT_EQ(phi[i], 0.0) << "a table without attributes adds no edge";
}

TEST(FeatureSettings, SwitchedOffGroupsAreZeroAndTheRestUnchanged) {
  const Scene scene = synthetic::groceryScene(synthetic::Held::kCupOfWater);
  const Trajectory t = synthetic::candidates(scene, 5, 3)[4];
  const Eigen::VectorXd all = features(scene, t);
  for (int g = 0; g < kNumFeatureGroups; ++g) {
    const FeatureGroup group = static_cast<FeatureGroup>(g);
    FeatureSettings settings;
    settings.groups = FeatureGroupMask::only(group);
    const Eigen::VectorXd only = features(scene, t, settings);
    ASSERT_EQ(only.size(), kFeatureDim);
    const FeatureRange range = featureRange(group);
    for (int i = 0; i < kFeatureDim; ++i) {
      const bool inside = i >= range.offset && i < range.offset + range.size;
      EXPECT_EQ(only[i], inside ? all[i] : 0.0) << featureGroupName(group) << " index " << i;
    }
    EXPECT_GT(only.segment(range.offset, range.size).cwiseAbs().sum(), 0.0) << featureGroupName(group);
  }
}

TEST(FeatureSettings, RejectsBadValues) {
  FeatureSettings settings;
  settings.num_waypoints = 20;
  EXPECT_EQ(settings.validate().code, StatusCode::kInvalidArgument);
  EXPECT_THROW(FeatureExtractor{settings}, std::invalid_argument);
  settings = FeatureSettings();
  settings.tau = std::nan("");
  EXPECT_NE(settings.validate().message.find("tau"), std::string::npos);
}

TEST(Resampling, FewerWaypointsOnALineGiveTheSameFeatures) {
  Scene scene = cupScene();
  scene.objects.push_back(box("laptop", {0.3, 0.2, 0.02}, {0, 0, 0.01}, {A::kElectronic}));
  const Eigen::VectorXd coarse = features(scene, line({-0.3, 0.05, 0.3}, {0.3, 0, 0.2}, 4));
  const Eigen::VectorXd fine = features(scene, line({-0.3, 0.05, 0.3}, {0.3, 0, 0.2}, 30));
  EXPECT_LT((coarse - fine).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Resampling, UsesTimeNotIndex) {
  // The same 30 positions, but the first 15 take most of the time: uniform-in-time samples differ.
  Trajectory t = line({-0.3, 0, 0.3}, {0.3, 0, 0.3}, 30, nullptr, [](double u) { return 0.2 * u * u; });
  const Eigen::VectorXd uniform = features(cupScene(), t);
  for (std::size_t j = 0; j < t.waypoints.size(); ++j) t.waypoints[j].time = j < 15 ? 1.0 * j : 14.0 + 0.1 * (j - 14);
  const Eigen::VectorXd skewed = features(cupScene(), t);
  EXPECT_GT((uniform - skewed).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(DegenerateInput, FiniteFeatures) {
  Scene empty = cupScene();
  Scene grocery = synthetic::groceryScene(synthetic::Held::kMetalBox);
  Trajectory two = line({0, 0, 0.3}, {0.2, 0, 0.3}, 2);
  Trajectory still = line({0, 0, 0.3}, {0, 0, 0.3}, 30);
  Trajectory single = line({0, 0, 0.3}, {0, 0, 0.3}, 1);
  Trajectory zero_time = two;
  for (Waypoint& w : zero_time.waypoints) w.time = 0.0;
  Trajectory collapsed_arm = still;
  for (Waypoint& w : collapsed_arm.waypoints) w.shoulder = w.elbow = w.wrist = Eigen::Vector3d::Zero();
  Trajectory upside_down = line({0, 0, 0.3}, {0.2, 0, 0.3}, 30, [](double u) {
    return Eigen::AngleAxisd(M_PI * u, Eigen::Vector3d::UnitY()).toRotationMatrix();
  });
  for (const Scene* scene : {&empty, &grocery}) {
    for (const Trajectory* t : {&two, &still, &single, &zero_time, &collapsed_arm, &upside_down}) {
      for (bool reference : {false, true}) {
        FeatureSettings settings;
        settings.reference = reference;
        const Eigen::VectorXd phi = features(*scene, *t, settings);
        ASSERT_EQ(phi.size(), kFeatureDim);
        EXPECT_TRUE(phi.allFinite()) << scene->id << " / " << t->waypoints.size() << " waypoints";
      }
    }
  }
  const Eigen::VectorXd flipped = features(empty, upside_down);
  EXPECT_NEAR(flipped[kObjectCosineOverallIndex], -1.0, 1e-9);
}

TEST(DegenerateInput, UnusableTrajectoriesAreRejectedWithTheirWaypoint) {
  FeatureExtractor extractor;
  Trajectory none;
  none.id = "empty";
  Result<Eigen::VectorXd> phi = extractor.compute(cupScene(), none);
  ASSERT_FALSE(phi.ok());
  EXPECT_EQ(phi.status().code, StatusCode::kInvalidArgument);
  Trajectory nan = line({0, 0, 0.3}, {0.2, 0, 0.3}, 30);
  nan.waypoints[17].elbow.y() = std::nan("");
  phi = extractor.compute(cupScene(), nan);
  ASSERT_FALSE(phi.ok());
  EXPECT_EQ(phi.status().code, StatusCode::kNonFinite);
  EXPECT_NE(phi.status().message.find("waypoint 17"), std::string::npos) << phi.status().message;
  Scene bad = cupScene();
  bad.objects.push_back(box("laptop", {0.3, -0.2, 0.02}, {0, 0, 0.01}, {}));
  phi = extractor.compute(bad, nan);
  ASSERT_FALSE(phi.ok());
  EXPECT_EQ(phi.status().code, StatusCode::kInvalidShape);
}

TEST(ComputeAll, TwoThreadsGiveTheSameRowsAndNameTheFailingTrajectory) {
  const Scene scene = synthetic::groceryScene(synthetic::Held::kCupOfWater, 2);
  std::vector<Trajectory> trajectories = synthetic::candidates(scene, 25, 4);
  Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(scene);
  ASSERT_TRUE(prepared.ok());
  FeatureExtractor extractor;
  FeatureMatrix one, two;
  ASSERT_TRUE(extractor.computeAll(*prepared.value(), trajectories, &one).ok());
  ASSERT_TRUE(extractor.computeAll(*prepared.value(), trajectories, &two, 2).ok());
  EXPECT_EQ(one, two);
  trajectories[20].waypoints[3].object.translation().x() = std::nan("");
  const Status status = extractor.computeAll(*prepared.value(), trajectories, &two, 2);
  EXPECT_EQ(status.code, StatusCode::kNonFinite);
  EXPECT_NE(status.message.find("trajectories[20]"), std::string::npos) << status.message;
}

TEST(Reference, FastFeaturesMatchTheFclAndNaiveDftReference) {
  FeatureSettings reference_settings;
  reference_settings.reference = true;
  FeatureExtractor fast;
  FeatureExtractor reference(reference_settings);
  for (synthetic::Held held : {synthetic::Held::kCupOfWater, synthetic::Held::kKnife, synthetic::Held::kMetalBox}) {
    const Scene scene = synthetic::groceryScene(held, 1);
    Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(scene);
    ASSERT_TRUE(prepared.ok());
    for (const Trajectory& t : synthetic::candidates(scene, 40, 11)) {
      Eigen::VectorXd a(kFeatureDim), b(kFeatureDim);
      ASSERT_TRUE(fast.compute(*prepared.value(), t, a).ok());
      ASSERT_TRUE(reference.compute(*prepared.value(), t, b).ok());
      Eigen::Index worst = 0;
      const double diff = (a - b).cwiseAbs().maxCoeff(&worst);
      EXPECT_LT(diff, 2e-3) << scene.id << " " << t.id << " index " << worst << ": " << a[worst] << " vs " << b[worst];
    }
  }
}

}  // namespace
}  // namespace coactive
