// Benchmark (make bench): one planning-for-preferences call (Planner::propose) on 10 seeds of the grocery fixture
// under a learned-looking score w . phi (w drawn once, seeded), target 0.5 s; beside it the same call with the
// straightforward scoring (FeatureExtractor's per-trajectory convenience, which prepares the scene for every
// evaluation). Run from the repository root.
#include <benchmark/benchmark.h>

#include <iostream>
#include <random>

#include "coactive_core/scene_yaml.h"
#include "coactive_learner/feature_layout.h"
#include "coactive_learner/features.h"
#include "coactive_planner/planner.h"

namespace coactive {
namespace {

struct Fixture {
  std::unique_ptr<RobotModel> model;
  std::unique_ptr<Planner> planner;
  Scene scene;
  std::vector<Trajectory> seeds;
  Eigen::VectorXd weight;
};

const Fixture& fixture() {
  static const Fixture loaded = [] {
    Fixture f;
    Result<RobotModel> model = loadRobotModel("urdf/baxter.urdf", "urdf/baxter_config.yaml", "base", "right_gripper");
    Result<Scene> scene = loadSceneFile("tasks/grocery/fixture_checkout.yaml");
    if (!model.ok() || !scene.ok()) {
      std::cerr << "bench_propose must run from the repository root: "
                << (model.ok() ? scene.status() : model.status()).toString() << "\n";
      std::exit(2);
    }
    f.model = std::make_unique<RobotModel>(model.value());
    f.planner = std::make_unique<Planner>(Planner::create(*f.model).value());
    f.scene = scene.value();
    SampleRequest request;
    request.count = 10;
    request.seed = 1;
    request.time_budget = 60.0;
    f.seeds = f.planner->sample(f.scene, request).trajectories;
    std::mt19937 rng(7);
    std::normal_distribution<double> normal(0.0, 1.0);
    f.weight.resize(kFeatureDim);
    for (int i = 0; i < kFeatureDim; ++i) f.weight[i] = normal(rng);
    return f;
  }();
  return loaded;
}

void BM_Propose(benchmark::State& state) {
  const Fixture& f = fixture();
  const bool reference = state.range(0) == 1;
  const std::shared_ptr<const PreparedScene> prepared = PreparedScene::make(f.scene).value();
  FeatureExtractor extractor;
  Eigen::VectorXd phi(kFeatureDim);
  const TrajectoryScore score = [&](const Trajectory& t) {
    if (reference) return f.weight.dot(extractor.compute(f.scene, t).value());
    extractor.compute(*prepared, t, phi);
    return f.weight.dot(phi);
  };
  ProposeSettings settings;
  settings.time_budget = 60.0;  // the whole optimisation, not the deadline, is measured
  std::size_t proposals = 0;
  for (auto _ : state) {
    const ProposeResult result = f.planner->propose(f.scene, f.seeds, score, 3, settings);
    proposals = result.proposals.size();
    benchmark::DoNotOptimize(proposals);
  }
  state.SetLabel(reference ? "reference: scene prepared for every score" : "ours: scene prepared once");
  state.counters["proposals"] = static_cast<double>(proposals);
  state.counters["seeds"] = static_cast<double>(f.seeds.size());
}
BENCHMARK(BM_Propose)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace
}  // namespace coactive

BENCHMARK_MAIN();
