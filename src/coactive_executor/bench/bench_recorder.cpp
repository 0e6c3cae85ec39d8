// Reading a held push (correction_recorder.h) as executor_node does on release, and five times a second while the
// arm is held (the live preview): the alignment by the smoothest offset with the real Baxter's forward kinematics,
// beside the straightforward reading by joint-space length (the one used without a robot model).
//
// Fixture: a 30-waypoint shown trajectory of Baxter's right arm (0.5 s apart), and a push held for 10 s at the
// joint-state rate of 100 Hz (1000 samples) that carries waypoints 5-20 aside (joint 0 turned up to 0.3 rad).
// Run from the repository root (make bench).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "coactive_executor/correction_recorder.h"
#include "coactive_planner/robot_model.h"

namespace coactive {
namespace {

constexpr char kUrdf[] = "urdf/baxter.urdf";
constexpr char kConfig[] = "urdf/baxter_config.yaml";
constexpr int kWaypoints = 30;
constexpr int kSamples = 1000;
constexpr double kTakenAt = 2.2;  // s: between waypoints 4 and 5

struct Fixture {
  std::unique_ptr<RobotModel> model;
  Trajectory shown;
  std::vector<Eigen::VectorXd> demonstration;
};

const Fixture& fixture() {
  static const Fixture loaded = [] {
    Fixture f;
    Result<RobotModel> model = loadRobotModel(kUrdf, kConfig, "base", "right_gripper");
    if (!model.ok()) {
      std::cerr << "bench_recorder must run from the repository root: " << model.status().toString() << "\n";
      std::exit(2);
    }
    f.model = std::make_unique<RobotModel>(model.value());
    const Eigen::VectorXd lower = f.model->lowerLimits(), upper = f.model->upperLimits();
    const Eigen::VectorXd from = lower + 0.35 * (upper - lower), to = lower + 0.65 * (upper - lower);
    auto along = [&](double s) { return Eigen::VectorXd(from + s * (to - from)); };
    for (int i = 0; i < kWaypoints; ++i) {
      Waypoint w;
      w.time = 0.5 * i;
      w.positions = along(static_cast<double>(i) / (kWaypoints - 1));
      w.tool = f.model->toolPose(w.positions);
      f.shown.waypoints.push_back(w);
    }
    // Taken near waypoint 5, let go at waypoint 20: the stretch carried aside by a smooth bump on joint 0.
    for (int i = 0; i < kSamples; ++i) {
      const double u = static_cast<double>(i) / (kSamples - 1);
      Eigen::VectorXd q = along((4.4 + 15.6 * u) / (kWaypoints - 1));
      q[0] += 0.3 * std::sin(M_PI * std::min(1.0, 1.5 * u));
      f.demonstration.push_back(q);
    }
    return f;
  }();
  return loaded;
}

void checked(const Result<DemonstratedCorrection>& c, benchmark::State& state) {
  if (!c.ok()) state.SkipWithError(c.status().toString().c_str());
}

// Ours: the alignment by the smoothest offset, the wrist from the robot's forward kinematics.
void BM_ReadHeldPushAligned(benchmark::State& state) {
  const Fixture& f = fixture();
  const RobotModel* model = f.model.get();
  const WristPosition wrist = [model](const Eigen::VectorXd& q) -> Eigen::Vector3d {
    return model->toolPose(q).translation();
  };
  for (auto _ : state) {
    Result<DemonstratedCorrection> c = demonstratedCorrection(f.shown, kTakenAt, f.demonstration, 1e-3, wrist);
    checked(c, state);
    benchmark::DoNotOptimize(c);
  }
  state.SetLabel("30 waypoints, 1000 samples, Baxter FK");
}
BENCHMARK(BM_ReadHeldPushAligned)->Unit(benchmark::kMillisecond);

// Reference: the straightforward reading, the stretch laid evenly along the demonstration's joint-space length.
void BM_ReadHeldPushByJointLength(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    Result<DemonstratedCorrection> c = demonstratedCorrection(f.shown, kTakenAt, f.demonstration, 1e-3);
    checked(c, state);
    benchmark::DoNotOptimize(c);
  }
  state.SetLabel("reference: joint-space length, no FK");
}
BENCHMARK(BM_ReadHeldPushByJointLength)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coactive

BENCHMARK_MAIN();
