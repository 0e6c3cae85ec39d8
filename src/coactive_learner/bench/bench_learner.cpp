// Learner benchmarks, each beside a straightforward reference in the same run (SPEC section 7):
//  - features for 100 trajectories (target <= 10 ms, far 3 ms), on one thread and split over two, vs FCL for every
//    pair without culling + naive DFT;
//  - ranking 1000 featurised trajectories (target <= 0.2 ms) vs per-trajectory dot products into a vector of pairs
//    and std::sort with a comparator that looks the tie rank up in a std::map.
// Scene: tasks/grocery/fixture_checkout.yaml when run from the repository root and the file exists, else the
// synthetic ten-object grocery counter; trajectories are synthetic 30-waypoint carries.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <utility>

#include "coactive_core/scene_yaml.h"
#include "coactive_learner/candidate_set.h"
#include "coactive_learner/features.h"
#include "coactive_learner/tpp.h"
#include "synthetic.h"

namespace coactive {
namespace {

const char* kFixture = "tasks/grocery/fixture_checkout.yaml";

const Scene& benchScene() {
  static const Scene scene = [] {
    if (std::ifstream(kFixture).good()) {
      Result<Scene> loaded = loadSceneFile(kFixture);
      if (loaded.ok()) return loaded.value();
    }
    return synthetic::groceryScene(synthetic::Held::kCupOfWater);
  }();
  return scene;
}

const std::vector<Trajectory>& trajectories(int count) {
  static std::map<int, std::vector<Trajectory>> cache;
  auto it = cache.find(count);
  if (it == cache.end()) it = cache.emplace(count, synthetic::candidates(benchScene(), count, 2024)).first;
  return it->second;
}

void features(benchmark::State& state, bool reference, int threads) {
  FeatureSettings settings;
  settings.reference = reference;
  FeatureExtractor extractor(settings);
  const std::vector<Trajectory>& candidates = trajectories(100);
  FeatureMatrix out;
  for (auto _ : state) {
    Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(benchScene());
    const Status status = extractor.computeAll(*prepared.value(), candidates, &out, threads);
    if (!status.ok()) state.SkipWithError(status.message.c_str());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * 100);
  state.SetLabel(benchScene().id + ", " + std::to_string(benchScene().objects.size()) + " objects");
}

void BM_Features100(benchmark::State& state) { features(state, false, 1); }
void BM_Features100_TwoThreads(benchmark::State& state) { features(state, false, 2); }
void BM_Features100_Reference(benchmark::State& state) { features(state, true, 1); }
BENCHMARK(BM_Features100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Features100_TwoThreads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Features100_Reference)->Unit(benchmark::kMillisecond);

struct RankFixture {
  CandidateSet set;
  TppRanker tpp;
};

const RankFixture& rankFixture() {
  static const RankFixture fixture = [] {
    FeatureExtractor extractor;
    Result<CandidateSet> set = CandidateSet::build(benchScene(), trajectories(1000), extractor, 7);
    RankFixture f{set.value(), TppRanker()};
    for (std::size_t i = 0; i < 10; ++i) f.tpp.update(f.set, Preference::between(f.set, i, 999 - 37 * i));
    return f;
  }();
  return fixture;
}

void BM_Rank1000(benchmark::State& state) {
  const RankFixture& f = rankFixture();
  for (auto _ : state) {
    Ranking ranking = rank(f.tpp, f.set);
    benchmark::DoNotOptimize(ranking.order.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_Rank1000)->Unit(benchmark::kMicrosecond);

std::vector<std::uint32_t> referenceRank(const std::vector<std::vector<double>>& features,
                                         const std::vector<double>& weights,
                                         const std::map<std::uint32_t, std::uint32_t>& tie_rank) {
  std::vector<std::pair<double, std::uint32_t>> scored;
  for (std::uint32_t i = 0; i < features.size(); ++i) {
    double s = 0.0;
    for (std::size_t k = 0; k < weights.size(); ++k) s += weights[k] * features[i][k];
    scored.emplace_back(s, i);
  }
  std::sort(scored.begin(), scored.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    return tie_rank.at(a.second) < tie_rank.at(b.second);
  });
  std::vector<std::uint32_t> order;
  for (const auto& entry : scored) order.push_back(entry.second);
  return order;
}

void BM_Rank1000_Reference(benchmark::State& state) {
  const RankFixture& f = rankFixture();
  std::vector<std::vector<double>> features(f.set.size());
  for (std::size_t i = 0; i < f.set.size(); ++i) {
    const Eigen::VectorXd row = f.set.featureVector(i);
    features[i].assign(row.data(), row.data() + row.size());
  }
  const std::vector<double> weights(f.tpp.weights().data(), f.tpp.weights().data() + kFeatureDim);
  std::map<std::uint32_t, std::uint32_t> tie_rank;
  for (std::uint32_t i = 0; i < f.set.size(); ++i) tie_rank[i] = f.set.tieRank()[i];
  if (referenceRank(features, weights, tie_rank) != rank(f.tpp, f.set).order) {
    state.SkipWithError("reference and fast rankings differ");
  }
  for (auto _ : state) {
    std::vector<std::uint32_t> order = referenceRank(features, weights, tie_rank);
    benchmark::DoNotOptimize(order.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_Rank1000_Reference)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace coactive

BENCHMARK_MAIN();
