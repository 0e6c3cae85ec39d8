#include "coactive_planner/sampler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "coactive_core/parallel.h"

namespace coactive {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint32_t derivedSeed(std::uint32_t seed, std::int64_t slot, std::int64_t attempt) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ static_cast<std::uint64_t>(slot + 1));
  h = splitmix64(h ^ static_cast<std::uint64_t>(attempt + 1));
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

/// Smooth weighted round robin: a fixed interleaving in which each generator gets its share of any prefix.
std::vector<int> scheduleSlots(const std::vector<double>& weights, int count) {
  std::vector<double> current(weights.size(), 0.0);
  double total = 0.0;
  for (double w : weights) total += w;
  std::vector<int> slots(count);
  for (int i = 0; i < count; ++i) {
    int best = 0;
    for (std::size_t g = 0; g < weights.size(); ++g) {
      current[g] += weights[g];
      if (current[g] > current[best]) best = static_cast<int>(g);
    }
    current[best] -= total;
    slots[i] = best;
  }
  return slots;
}

struct Candidate {
  JointPath path;
  const TrajectoryGenerator* generator = nullptr;
  int attempt = 0;
};

struct SlotOutcome {
  std::optional<Candidate> candidate;
  int attempts = 0;
  int generator_failures = 0;
  int invalid = 0;
  int next_attempt = 0;
};

bool reachesPose(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& target) {
  const Eigen::Isometry3d tool = model.toolPose(q);
  const double position = (tool.translation() - target.translation()).norm();
  const double angle = Eigen::AngleAxisd(tool.linear() * target.linear().transpose()).angle();
  return position < 2e-3 && angle < 2e-2;
}

std::string formatId(const std::string& generator, std::uint32_t seed, std::size_t index) {
  char digits[16];
  std::snprintf(digits, sizeof(digits), "%04zu", index);
  return generator + "_s" + std::to_string(seed) + "_" + digits;
}

}  // namespace

TrajectorySampler::TrajectorySampler(const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled,
                                     SamplerSettings settings, CollisionSettings collision)
    : model_(&model), disabled_(std::move(disabled)), settings_(std::move(settings)), collision_(collision) {}

Result<std::shared_ptr<const TrajectorySampler>> TrajectorySampler::create(
    const RobotModel& model, std::shared_ptr<const DisabledPairs> disabled, const SamplerSettings& settings,
    const CollisionSettings& collision) {
  auto bad = [](const std::string& message) { return Status::error(StatusCode::kInvalidArgument, message); };
  if (settings.threads < 1) return bad("sampler threads must be at least 1");
  if (settings.num_waypoints < 2) return bad("sampler num_waypoints must be at least 2");
  if (!(settings.resolution > 0.0)) return bad("sampler resolution must be positive");
  if (!(settings.velocity_scaling > 0.0 && settings.velocity_scaling <= 1.0)) {
    return bad("sampler velocity_scaling must be in (0, 1]");
  }
  if (settings.goal_solutions < 1 || settings.goal_ik_attempts < 1) {
    return bad("sampler goal_solutions and goal_ik_attempts must be at least 1");
  }
  if (settings.attempts_per_slot < 1 || settings.fallback_attempts < 0) {
    return bad("sampler attempts_per_slot must be at least 1 and fallback_attempts not negative");
  }
  if (settings.generators.empty()) return bad("sampler needs at least one generator");
  std::shared_ptr<TrajectorySampler> sampler(new TrajectorySampler(model, std::move(disabled), settings, collision));
  auto add = [&](const std::string& name) -> bool {
    if (sampler->generators_.count(name)) return true;
    std::unique_ptr<TrajectoryGenerator> generator = makeGenerator(name);
    if (!generator) return false;
    sampler->generators_[name] = std::move(generator);
    return true;
  };
  for (const GeneratorShare& share : settings.generators) {
    if (!add(share.name)) return bad("unknown generator '" + share.name + "'");
    if (!(share.weight > 0.0) || !std::isfinite(share.weight)) {
      return bad("generator '" + share.name + "' needs a positive weight");
    }
    sampler->weighted_names_.push_back(share.name);
    sampler->weights_.push_back(share.weight);
  }
  if (!add(settings.fallback_generator)) return bad("unknown fallback generator '" + settings.fallback_generator + "'");
  return std::shared_ptr<const TrajectorySampler>(sampler);
}

Result<std::vector<Eigen::VectorXd>> TrajectorySampler::goalConfigurations(CollisionWorld& world,
                                                                           const Eigen::Isometry3d& goal_tool,
                                                                           const Eigen::VectorXd& start,
                                                                           std::uint32_t seed) const {
  std::mt19937 rng(seed);
  IkSettings ik = settings_.goal_ik;
  ik.max_attempts = 1;
  std::vector<Eigen::VectorXd> solutions;
  int reached = 0;
  Contact contact;
  for (int attempt = 0; attempt < settings_.goal_ik_attempts; ++attempt) {
    if (static_cast<int>(solutions.size()) >= settings_.goal_solutions) break;
    const Eigen::VectorXd seed_q = attempt == 0 ? start : model_->randomConfiguration(rng);
    const Result<Eigen::VectorXd> solution = model_->inverseKinematics(goal_tool, seed_q, rng, ik);
    if (!solution.ok()) continue;
    ++reached;
    if (world.inCollision(solution.value(), &contact)) continue;
    const bool distinct = std::all_of(solutions.begin(), solutions.end(), [&](const Eigen::VectorXd& other) {
      return (other - solution.value()).cwiseAbs().maxCoeff() > settings_.goal_solution_separation;
    });
    if (distinct) solutions.push_back(solution.value());
  }
  if (!solutions.empty()) return solutions;
  const Eigen::Vector3d p = goal_tool.translation();
  const std::string where = "goal tool pose (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                            std::to_string(p.z()) + ") = scene goal * held_object.grasp^-1";
  if (reached == 0) {
    return Status::error(StatusCode::kGoalUnreachable, "no IK solution within the joint limits for the " + where +
                                                           " after " + std::to_string(settings_.goal_ik_attempts) +
                                                           " attempts");
  }
  return Status::error(StatusCode::kGoalUnreachable, "all " + std::to_string(reached) + " IK solutions for the " +
                                                         where + " collide (e.g. " + contact.body_a + " with " +
                                                         contact.body_b + ")");
}

SampleResult TrajectorySampler::sample(const Scene& scene, const SampleRequest& request) const {
  SampleResult result;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(request.time_budget));
  const int waypoints = request.num_waypoints > 0 ? request.num_waypoints : settings_.num_waypoints;
  const int count = std::max(0, request.count);

  CollisionWorld base(*model_, disabled_, scene, collision_);
  PlanningTask task;
  task.model = model_;
  task.scene = &scene;
  task.start = scene.start;
  task.start_object = model_->toolPose(scene.start) * scene.held.grasp;
  task.goal_tool = scene.goal * scene.held.grasp.inverse();
  task.resolution = settings_.resolution;
  task.path_ik = settings_.path_ik;
  task.goal_ik = settings_.goal_ik;
  task.max_checks_per_plan = settings_.max_checks_per_plan;
  task.deadline = deadline;

  Result<std::vector<Eigen::VectorXd>> goals =
      goalConfigurations(base, task.goal_tool, task.start, derivedSeed(request.seed, -1, 0));
  if (!goals.ok()) {
    result.status = goals.status();
    result.stats.collision_checks = base.checkCount();
    return result;
  }
  task.goals = goals.value();
  result.stats.goal_solutions = static_cast<int>(task.goals.size());

  const std::vector<int> schedule = scheduleSlots(weights_, count);
  const TrajectoryGenerator* fallback = generators_.at(settings_.fallback_generator).get();
  const int total_attempts = settings_.attempts_per_slot + settings_.fallback_attempts;

  auto runSlot = [&](int slot, int first_attempt, GeneratorWorkspace& workspace) {
    SlotOutcome outcome;
    const TrajectoryGenerator* own = generators_.at(weighted_names_[schedule[slot]]).get();
    int attempt = first_attempt;
    for (; attempt < total_attempts; ++attempt) {
      if (std::chrono::steady_clock::now() > deadline) break;
      const TrajectoryGenerator* generator = attempt < settings_.attempts_per_slot ? own : fallback;
      std::mt19937 rng(derivedSeed(request.seed, slot, attempt));
      ++outcome.attempts;
      std::optional<JointPath> path = generator->generate(task, workspace, rng);
      if (!path || path->empty() || !reachesPose(*model_, path->back(), task.goal_tool)) {
        ++outcome.generator_failures;
        continue;
      }
      JointPath resampled = resamplePath(*path, waypoints);
      resampled.front() = task.start;
      if (!checkPath(workspace.world, resampled, settings_.resolution).ok()) {
        ++outcome.invalid;
        continue;
      }
      outcome.candidate = Candidate{std::move(resampled), generator, attempt};
      break;
    }
    outcome.next_attempt = attempt + 1;
    return outcome;
  };

  const int threads = std::max(1, settings_.threads);
  std::vector<std::unique_ptr<GeneratorWorkspace>> workspaces(threads);
  std::vector<std::optional<Candidate>> accepted(count);
  std::vector<int> next_attempt(count, 0);
  std::vector<int> pending(count);
  for (int i = 0; i < count; ++i) pending[i] = i;

  while (!pending.empty()) {
    std::vector<SlotOutcome> outcomes(pending.size());
    parallelFor(pending.size(), threads, [&](std::size_t t, int w) {
      if (!workspaces[w]) workspaces[w] = std::make_unique<GeneratorWorkspace>(base, settings_.resolution);
      outcomes[t] = runSlot(pending[t], next_attempt[pending[t]], *workspaces[w]);
    });

    std::vector<int> retry;
    for (std::size_t t = 0; t < pending.size(); ++t) {
      const int slot = pending[t];
      SlotOutcome& outcome = outcomes[t];
      result.stats.attempts += outcome.attempts;
      result.stats.generator_failures += outcome.generator_failures;
      result.stats.invalid_resampled += outcome.invalid;
      next_attempt[slot] = outcome.next_attempt;
      if (!outcome.candidate) continue;
      bool duplicate = false;
      for (const std::optional<Candidate>& other : accepted) {
        if (other && meanJointDistance(other->path, outcome.candidate->path) < settings_.min_distance) {
          duplicate = true;
          break;
        }
      }
      if (!duplicate) {
        accepted[slot] = std::move(outcome.candidate);
      } else {
        ++result.stats.duplicates;
        if (next_attempt[slot] < total_attempts) retry.push_back(slot);
      }
    }
    pending = std::move(retry);
    if (std::chrono::steady_clock::now() > deadline) break;
  }

  result.stats.collision_checks = base.checkCount();
  for (const auto& workspace : workspaces) {
    if (workspace) result.stats.collision_checks += workspace->world.checkCount();
  }
  for (const std::optional<Candidate>& candidate : accepted) {
    if (!candidate) continue;
    Trajectory trajectory = makeTrajectory(*model_, scene, candidate->path, settings_.velocity_scaling);
    trajectory.generator = candidate->generator->name();
    trajectory.id = formatId(trajectory.generator, request.seed, result.trajectories.size());
    ++result.stats.per_generator[trajectory.generator];
    result.trajectories.push_back(std::move(trajectory));
  }
  if (static_cast<int>(result.trajectories.size()) < count) {
    const bool timed_out = std::chrono::steady_clock::now() > deadline;
    result.status = Status::error(
        StatusCode::kPlanningFailed,
        "found " + std::to_string(result.trajectories.size()) + " of " + std::to_string(count) + " trajectories" +
            (timed_out ? " within the time budget of " + std::to_string(request.time_budget) + " s" : "") + " (" +
            std::to_string(result.stats.generator_failures) + " generator failures, " +
            std::to_string(result.stats.invalid_resampled) + " invalid after resampling, " +
            std::to_string(result.stats.duplicates) + " near-duplicates)");
  } else {
    result.status = Status::success();
  }
  return result;
}

}  // namespace coactive
