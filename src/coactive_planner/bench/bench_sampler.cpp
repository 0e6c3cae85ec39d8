// Sampling 100 trajectories in the grocery checkout (Baxter): our sampler beside a straightforward reference
// (OMPL SimpleSetup + RRTConnect, one plan per call, per-link FCL checks without a broad phase). And one waypoint
// correction of a 30-waypoint trajectory there: Planner::correct (minimum-jerk deformation of the whole path, dense
// validation, annotation) beside the blend it replaced (the joint delta spread by a raised cosine over +-5
// waypoints, then the same dense validation and annotation).
// Run from the repository root (make bench does). Counters: trajectories/s and collision checks/s.
#include <benchmark/benchmark.h>
#include <fcl/narrowphase/collision.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>

#include "coactive_core/fcl_shapes.h"
#include "coactive_core/scene_yaml.h"
#include "coactive_planner/ompl_logging.h"
#include "coactive_planner/path_tools.h"
#include "coactive_planner/planner.h"
#include "every_pair_checker.h"

namespace coactive {
namespace {

constexpr char kUrdf[] = "urdf/baxter.urdf";
constexpr char kLimits[] = "urdf/baxter_config.yaml";
constexpr char kScene[] = "tasks/grocery/fixture_checkout.yaml";
constexpr int kCount = 100;

struct Fixture {
  std::unique_ptr<RobotModel> model;
  Scene scene;
};

const Fixture& fixture() {
  static const Fixture loaded = [] {
    Fixture f;
    Result<RobotModel> model = loadRobotModel(kUrdf, kLimits, "base", "right_gripper");
    Result<Scene> scene = loadSceneFile(kScene);
    if (!model.ok() || !scene.ok()) {
      std::cerr << "bench_sampler must run from the repository root: "
                << (model.ok() ? scene.status() : model.status()).toString() << "\n";
      std::exit(2);
    }
    f.model = std::make_unique<RobotModel>(model.value());
    f.scene = scene.value();
    return f;
  }();
  return loaded;
}

void BM_Sampler(benchmark::State& state) {
  const Fixture& f = fixture();
  PlannerSettings settings;
  settings.sampler.threads = static_cast<int>(state.range(0));
  Result<Planner> planner = Planner::create(*f.model, settings);
  if (!planner.ok()) {
    state.SkipWithError(planner.status().toString().c_str());
    return;
  }
  SampleRequest request;
  request.count = kCount;
  request.seed = 1;
  request.time_budget = 60.0;
  std::uint64_t checks = 0;
  std::uint64_t trajectories = 0;
  for (auto _ : state) {
    const SampleResult result = planner->sample(f.scene, request);
    if (!result.status.ok()) state.SkipWithError(result.status.toString().c_str());
    checks += result.stats.collision_checks;
    trajectories += result.trajectories.size();
  }
  state.counters["trajectories_per_s"] =
      benchmark::Counter(static_cast<double>(trajectories), benchmark::Counter::kIsRate);
  state.counters["checks_per_s"] = benchmark::Counter(static_cast<double>(checks), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sampler)->ArgName("threads")->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

/// One plan per call, as a plain OMPL user would write it: IK for the goal, a fresh SimpleSetup, RRTConnect,
/// the path interpolated to 30 waypoints.
bool referencePlan(const RobotModel& model, const Scene& scene, EveryPairChecker& checker, double resolution,
                   std::mt19937& rng) {
  const Eigen::Isometry3d goal_tool = scene.goal * scene.held.grasp.inverse();
  std::optional<Eigen::VectorXd> goal;
  for (int attempt = 0; attempt < 10 && !goal; ++attempt) {
    Result<Eigen::VectorXd> q = model.inverseKinematics(
        goal_tool, attempt == 0 ? scene.start : model.randomConfiguration(rng), rng, IkSettings{});
    if (q.ok() && !checker.inCollision(q.value())) goal = q.value();
  }
  if (!goal) return false;
  const int dof = model.dof();
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(dof);
  ompl::base::RealVectorBounds bounds(dof);
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(i, model.limits()[i].lower);
    bounds.setHigh(i, model.limits()[i].upper);
  }
  space->setBounds(bounds);
  ompl::geometric::SimpleSetup setup(space);
  Eigen::VectorXd q(dof);
  setup.setStateValidityChecker([&](const ompl::base::State* state) {
    const double* values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < dof; ++i) q[i] = values[i];
    return !checker.inCollision(q);
  });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(resolution / space->getMaximumExtent());
  ompl::base::ScopedState<ompl::base::RealVectorStateSpace> start(space);
  ompl::base::ScopedState<ompl::base::RealVectorStateSpace> target(space);
  for (int i = 0; i < dof; ++i) {
    start[i] = scene.start[i];
    target[i] = (*goal)[i];
  }
  setup.setStartAndGoalStates(start, target);
  setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.getSpaceInformation()));
  if (setup.solve(5.0) != ompl::base::PlannerStatus::EXACT_SOLUTION) return false;
  setup.getSolutionPath().interpolate(30);
  return true;
}

void BM_ReferenceSimpleSetup(benchmark::State& state) {
  const Fixture& f = fixture();
  Result<Planner> planner = Planner::create(*f.model);  // for the disabled pairs and settings only
  if (!planner.ok()) {
    state.SkipWithError(planner.status().toString().c_str());
    return;
  }
  ompl::RNG::setSeed(1);
  EveryPairChecker checker(*f.model, planner->disabledPairs(), f.scene,
                           planner->settings().collision.held_object_margin);
  std::mt19937 rng(1);
  std::uint64_t trajectories = 0;
  for (auto _ : state) {
    for (int i = 0; i < kCount; ++i) {
      trajectories += referencePlan(*f.model, f.scene, checker, planner->settings().sampler.resolution, rng) ? 1 : 0;
    }
  }
  state.counters["trajectories_per_s"] =
      benchmark::Counter(static_cast<double>(trajectories), benchmark::Counter::kIsRate);
  state.counters["checks_per_s"] = benchmark::Counter(static_cast<double>(checker.checks), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceSimpleSetup)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

/// Collision checks alone on `model` in the fixture's scene, ours (broad phase + cheap bounds) or (range(0) == 1)
/// the per-pair reference, on 2000 seeded random configurations; `what` starts the label.
void runCollisionChecks(benchmark::State& state, const RobotModel& model, const std::string& what) {
  const Fixture& f = fixture();
  Result<Planner> planner = Planner::create(model);
  if (!planner.ok()) {
    state.SkipWithError(planner.status().toString().c_str());
    return;
  }
  CollisionWorld world(model, planner->sharedDisabledPairs(), f.scene, planner->settings().collision);
  EveryPairChecker naive(model, planner->disabledPairs(), f.scene, planner->settings().collision.held_object_margin);
  std::mt19937 rng(2);
  std::vector<Eigen::VectorXd> samples;
  for (int i = 0; i < 2000; ++i) samples.push_back(model.randomConfiguration(rng));
  const bool reference = state.range(0) == 1;
  std::size_t i = 0;
  int colliding = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = samples[i++ % samples.size()];
    colliding += reference ? naive.inCollision(q) : world.inCollision(q);
  }
  benchmark::DoNotOptimize(colliding);
  state.SetLabel(what + (reference ? "reference: every pair through fcl::collide" : "ours: broad phase + bounds"));
  state.counters["checks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// Collision checks on the fixture's Baxter (primitive links).
void BM_CollisionCheck(benchmark::State& state) { runCollisionChecks(state, *fixture().model, ""); }
BENCHMARK(BM_CollisionCheck)->ArgName("reference")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// Writes an ASCII STL of triangles `t` over vertices `v`.
void writeStl(const std::string& path, const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& t) {
  std::ofstream out(path);
  out << "solid m\n";
  for (const Eigen::Vector3i& f : t) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) out << "vertex " << v[f[k]].x() << " " << v[f[k]].y() << " " << v[f[k]].z() << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid m\n";
}

/// A closed cylinder along z (radius r, length l) of `n` sides, or a box when n == 0 (sizes r x l x h).
void tessellate(double a, double b, double c, int n, std::vector<Eigen::Vector3d>* v, std::vector<Eigen::Vector3i>* t) {
  if (n == 0) {
    for (int i = 0; i < 8; ++i)
      v->emplace_back((i & 1 ? 0.5 : -0.5) * a, (i & 2 ? 0.5 : -0.5) * b, (i & 4 ? 0.5 : -0.5) * c);
    const int faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                              {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
    for (const auto& f : faces) t->emplace_back(f[0], f[1], f[2]);
    return;
  }
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * M_PI * i / n;
    v->emplace_back(a * std::cos(angle), a * std::sin(angle), -0.5 * b);
    v->emplace_back(a * std::cos(angle), a * std::sin(angle), 0.5 * b);
  }
  v->emplace_back(0, 0, -0.5 * b);
  v->emplace_back(0, 0, 0.5 * b);
  const int bottom = 2 * n, top = 2 * n + 1;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t->emplace_back(2 * i, 2 * j, 2 * i + 1);
    t->emplace_back(2 * j, 2 * j + 1, 2 * i + 1);
    t->emplace_back(bottom, 2 * j, 2 * i);
    t->emplace_back(top, 2 * i + 1, 2 * j + 1);
  }
}

/// The fixture's Baxter with every box and cylinder collision primitive replaced by the same solid as a triangle
/// mesh (cylinders with 32 sides), written to a temporary directory: the same robot, meshes instead of primitives.
const RobotModel& meshBaxter() {
  static const RobotModel model = [] {
    std::ifstream in(kUrdf);
    std::stringstream text;
    text << in.rdbuf();
    std::string urdf = text.str();
    const std::string dir = std::filesystem::temp_directory_path() / "coactive_bench_meshes";
    std::filesystem::create_directories(dir);
    const std::regex primitive(
        R"re(<(cylinder radius="([0-9.eE+-]+)" length="([0-9.eE+-]+)"|box size="([0-9.eE+-]+) ([0-9.eE+-]+) ([0-9.eE+-]+)")\s*/>)re");
    std::string out;
    auto begin = std::sregex_iterator(urdf.begin(), urdf.end(), primitive);
    std::size_t last = 0;
    int index = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it, ++index) {
      const std::smatch& m = *it;
      std::vector<Eigen::Vector3d> v;
      std::vector<Eigen::Vector3i> t;
      if (m[2].matched) {
        tessellate(std::stod(m[2]), std::stod(m[3]), 0.0, 32, &v, &t);
      } else {
        tessellate(std::stod(m[4]), std::stod(m[5]), std::stod(m[6]), 0, &v, &t);
      }
      const std::string path = dir + "/element_" + std::to_string(index) + ".stl";
      writeStl(path, v, t);
      out += urdf.substr(last, m.position(0) - last) + "<mesh filename=\"file://" + path + "\"/>";
      last = m.position(0) + m.length(0);
    }
    out += urdf.substr(last);
    RobotModelOptions options;
    const Status limits = loadRobotConfig(kLimits, &options);
    Result<RobotModel> loaded =
        limits.ok() ? RobotModel::fromUrdf(out, "base", "right_gripper", options) : Result<RobotModel>(limits);
    if (!loaded.ok()) {
      std::cerr << "mesh Baxter: " << loaded.status().toString() << "\n";
      std::exit(2);
    }
    return loaded.value();
  }();
  return model;
}

/// BM_CollisionCheck on the same Baxter with its links as triangle meshes (FCL BVH models): what loading real
/// meshes costs per check, ours and the per-pair reference, beside the primitive rows above.
void BM_CollisionCheckMeshes(benchmark::State& state) { runCollisionChecks(state, meshBaxter(), "mesh links, "); }
BENCHMARK(BM_CollisionCheckMeshes)->ArgName("reference")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// A sampled 30-waypoint trajectory of the fixture and a joint-space target for its waypoint 15 (a visible move of
/// the shoulder and elbow that stays collision-free), found once.
struct CorrectionCase {
  Trajectory trajectory;
  std::size_t waypoint = 15;
  Eigen::VectorXd target;
};

const CorrectionCase& correctionCase(const Planner& planner) {
  static const CorrectionCase found = [&] {
    const Fixture& f = fixture();
    CorrectionCase c;
    CollisionWorld world(*f.model, planner.sharedDisabledPairs(), f.scene, planner.settings().collision);
    for (std::uint32_t seed = 1; seed < 50; ++seed) {
      SampleRequest request;
      request.count = 1;
      request.seed = seed;
      request.time_budget = 10.0;
      request.num_waypoints = 30;
      SampleResult sampled = planner.sample(f.scene, request);
      if (sampled.trajectories.empty()) continue;
      const Trajectory& t = sampled.trajectories.front();
      for (double step : {0.15, -0.15, 0.08, -0.08}) {
        Eigen::VectorXd q = t.waypoints[c.waypoint].positions;
        q[1] += step;
        q[3] -= step;
        if (world.inCollision(q)) continue;
        CorrectionRequest probe;
        probe.targets = {WaypointTarget::jointPositions(c.waypoint, q)};
        if (!planner.correct(f.scene, t, probe).status.ok()) continue;
        c.trajectory = t;
        c.target = q;
        return c;
      }
    }
    std::cerr << "bench_sampler: no correctable trajectory found in the fixture\n";
    std::exit(2);
  }();
  return found;
}

/// The pre-issue-11 correction: the joint delta at the waypoint spread over +-5 waypoints by a raised cosine.
JointPath blendCorrection(const JointPath& path, std::size_t index, const Eigen::VectorXd& target) {
  constexpr int kHalfWidth = 5;
  JointPath out = path;
  const Eigen::VectorXd delta = target - path[index];
  for (int k = -kHalfWidth; k <= kHalfWidth; ++k) {
    const long i = static_cast<long>(index) + k;
    if (i <= 0 || i + 1 >= static_cast<long>(path.size())) continue;
    const double weight = 0.5 * (1.0 + std::cos(M_PI * k / (kHalfWidth + 1)));
    out[static_cast<std::size_t>(i)] += weight * delta;
  }
  return out;
}

void BM_Correction(benchmark::State& state) {
  const Fixture& f = fixture();
  Result<Planner> planner = Planner::create(*f.model);
  const CorrectionCase& c = correctionCase(planner.value());
  const bool reference = state.range(0) == 1;
  CollisionWorld world(*f.model, planner->sharedDisabledPairs(), f.scene, planner->settings().collision);
  const double resolution = planner->settings().sampler.resolution;
  const double scaling = planner->settings().sampler.velocity_scaling;
  int valid = 0;
  for (auto _ : state) {
    if (reference) {
      Trajectory blended =
          makeTrajectory(*f.model, f.scene, blendCorrection(jointPath(c.trajectory), c.waypoint, c.target), scaling);
      valid += checkTrajectory(world, blended, resolution).ok();
      benchmark::DoNotOptimize(blended);
    } else {
      CorrectionRequest request;
      request.targets = {WaypointTarget::jointPositions(c.waypoint, c.target)};
      CorrectResult corrected = planner->correct(f.scene, c.trajectory, request);
      valid += corrected.status.ok();
      benchmark::DoNotOptimize(corrected);
    }
  }
  state.SetLabel(reference ? "reference: raised-cosine blend +-5 waypoints + dense check"
                           : "ours: minimum-jerk deformation of the whole path + dense check");
  state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Correction)->ArgName("reference")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  coactive::routeOmplLogging([](coactive::OmplLogLevel, const std::string&) {}, coactive::OmplLogLevel::kError);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
