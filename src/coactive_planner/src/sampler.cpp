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

/// The task every generator of a request reads; goals are filled in once the goal search succeeded.
PlanningTask planningTask(const RobotModel& model, const Scene& scene, const SamplerSettings& settings,
                          std::chrono::steady_clock::time_point deadline) {
  PlanningTask task;
  task.model = &model;
  task.scene = &scene;
  task.start = scene.start;
  task.start_object = model.toolPose(scene.start) * scene.held.grasp;
  task.goal_tool = scene.goal * scene.held.grasp.inverse();
  task.resolution = settings.resolution;
  task.path_ik = settings.path_ik;
  task.goal_ik = settings.goal_ik;
  task.max_checks_per_plan = settings.max_checks_per_plan;
  task.deadline = deadline;
  return task;
}

/// What every slot of one request shares.
struct SlotContext {
  const RobotModel* model = nullptr;
  const SamplerSettings* settings = nullptr;
  const PlanningTask* task = nullptr;
  std::vector<const TrajectoryGenerator*> own;  ///< by slot: the generator the schedule assigns
  const TrajectoryGenerator* fallback = nullptr;
  std::uint32_t seed = 0;
  int waypoints = 0;
  int total_attempts = 0;  ///< own plus fallback attempts
};

/// Attempts of one slot from `first_attempt` on, until a candidate passes the dense check, the attempts run out
/// or the deadline has passed.
SlotOutcome runSlot(const SlotContext& context, int slot, int first_attempt, GeneratorWorkspace& workspace) {
  const PlanningTask& task = *context.task;
  SlotOutcome outcome;
  int attempt = first_attempt;
  for (; attempt < context.total_attempts; ++attempt) {
    if (std::chrono::steady_clock::now() > task.deadline) break;
    const TrajectoryGenerator* generator =
        attempt < context.settings->attempts_per_slot ? context.own[slot] : context.fallback;
    std::mt19937 rng(derivedSeed(context.seed, slot, attempt));
    ++outcome.attempts;
    std::optional<JointPath> path = generator->generate(task, workspace, rng);
    if (!path || path->empty() || !reachesPose(*context.model, path->back(), task.goal_tool)) {
      ++outcome.generator_failures;
      continue;
    }
    JointPath resampled = resamplePath(*path, context.waypoints);
    resampled.front() = task.start;
    if (!checkPath(workspace.world, resampled, context.settings->resolution).ok()) {
      ++outcome.invalid;
      continue;
    }
    outcome.candidate = Candidate{std::move(resampled), generator, attempt};
    break;
  }
  outcome.next_attempt = attempt + 1;
  return outcome;
}

/// The slots still looking for a trajectory and what earlier rounds accepted.
struct RoundState {
  RoundState(int count, int threads) : workspaces(threads), accepted(count), next_attempt(count, 0), pending(count) {
    for (int i = 0; i < count; ++i) pending[i] = i;
  }

  std::vector<std::unique_ptr<GeneratorWorkspace>> workspaces;  ///< by worker thread, made on first use
  std::vector<std::optional<Candidate>> accepted;               ///< by slot
  std::vector<int> next_attempt;                                ///< by slot
  std::vector<int> pending;                                     ///< slots of the next round, ascending
};

std::vector<SlotOutcome> runRound(const SlotContext& context, const CollisionWorld& base, int threads,
                                  RoundState* state) {
  std::vector<SlotOutcome> outcomes(state->pending.size());
  parallelFor(state->pending.size(), threads, [&](std::size_t t, int w) {
    if (!state->workspaces[w]) {
      state->workspaces[w] = std::make_unique<GeneratorWorkspace>(base, context.settings->resolution);
    }
    const int slot = state->pending[t];
    outcomes[t] = runSlot(context, slot, state->next_attempt[slot], *state->workspaces[w]);
  });
  return outcomes;
}

/// Accepts a round's candidates in slot order (so the result does not depend on thread timing) unless they are
/// near-duplicates of an accepted one; a rejected slot with attempts left is pending for the next round.
void acceptRound(const SlotContext& context, std::vector<SlotOutcome>* outcomes, RoundState* state,
                 SampleStats* stats) {
  std::vector<int> retry;
  for (std::size_t t = 0; t < state->pending.size(); ++t) {
    const int slot = state->pending[t];
    SlotOutcome& outcome = (*outcomes)[t];
    stats->attempts += outcome.attempts;
    stats->generator_failures += outcome.generator_failures;
    stats->invalid_resampled += outcome.invalid;
    state->next_attempt[slot] = outcome.next_attempt;
    if (!outcome.candidate) continue;
    const bool duplicate =
        std::any_of(state->accepted.begin(), state->accepted.end(), [&](const std::optional<Candidate>& other) {
          return other && meanJointDistance(other->path, outcome.candidate->path) < context.settings->min_distance;
        });
    if (!duplicate) {
      state->accepted[slot] = std::move(outcome.candidate);
    } else {
      ++stats->duplicates;
      if (state->next_attempt[slot] < context.total_attempts) retry.push_back(slot);
    }
  }
  state->pending = std::move(retry);
}

/// Annotated trajectories of the accepted candidates, in slot order, numbered in their ids; timed and annotated on
/// `threads` threads (each trajectory on its own, so the result does not depend on them).
void addTrajectories(const SlotContext& context, const Scene& scene, const RoundState& state, int threads,
                     SampleResult* result) {
  std::vector<const Candidate*> accepted;
  for (const std::optional<Candidate>& candidate : state.accepted) {
    if (candidate) accepted.push_back(&*candidate);
  }
  std::vector<Trajectory> made(accepted.size());
  parallelFor(accepted.size(), threads, [&](std::size_t i, int /*worker*/) {
    made[i] = makeTrajectory(*context.model, scene, accepted[i]->path, context.settings->velocity_scaling);
  });
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    const Candidate* candidate = accepted[i];
    Trajectory& trajectory = made[i];
    trajectory.generator = candidate->generator->name();
    trajectory.id = formatId(trajectory.generator, context.seed, result->trajectories.size());
    ++result->stats.per_generator[trajectory.generator];
    result->trajectories.push_back(std::move(trajectory));
  }
}

Status finalStatus(const SampleResult& result, int count, const PlanningTask& task, double time_budget) {
  if (static_cast<int>(result.trajectories.size()) >= count) return Status::success();
  const bool timed_out = std::chrono::steady_clock::now() > task.deadline;
  return Status::error(StatusCode::kPlanningFailed,
                       "found " + std::to_string(result.trajectories.size()) + " of " + std::to_string(count) +
                           " trajectories" +
                           (timed_out ? " within the time budget of " + std::to_string(time_budget) + " s" : "") +
                           " (" + std::to_string(result.stats.generator_failures) + " generator failures, " +
                           std::to_string(result.stats.invalid_resampled) + " invalid after resampling, " +
                           std::to_string(result.stats.duplicates) + " near-duplicates)");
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
  std::vector<Eigen::VectorXd> found;  // every collision-free solution, in attempt order
  int reached = 0;
  Contact contact;
  for (int attempt = 0; attempt < settings_.goal_ik_attempts; ++attempt) {
    const Eigen::VectorXd seed_q = attempt == 0 ? start : model_->randomConfiguration(rng);
    const Result<Eigen::VectorXd> solution = model_->inverseKinematics(goal_tool, seed_q, rng, ik);
    if (!solution.ok()) continue;
    ++reached;
    if (!world.inCollision(solution.value(), &contact)) found.push_back(solution.value());
  }
  // The distinct solutions farthest from the joint limits first: a goal at a limit leaves the arm no room, and every
  // path into it ends in a strained posture.
  std::vector<double> margin(found.size());
  std::vector<std::size_t> order(found.size());
  for (std::size_t k = 0; k < found.size(); ++k) {
    margin[k] = model_->limitMargin(found[k]);
    order[k] = k;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return margin[a] > margin[b]; });
  std::vector<Eigen::VectorXd> solutions;
  for (std::size_t k : order) {
    if (static_cast<int>(solutions.size()) >= settings_.goal_solutions) break;
    const bool distinct = std::all_of(solutions.begin(), solutions.end(), [&](const Eigen::VectorXd& other) {
      return (other - found[k]).cwiseAbs().maxCoeff() > settings_.goal_solution_separation;
    });
    if (distinct) solutions.push_back(found[k]);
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
  const int count = std::max(0, request.count);

  CollisionWorld base(*model_, disabled_, scene, collision_);
  PlanningTask task = planningTask(*model_, scene, settings_, deadline);
  Result<std::vector<Eigen::VectorXd>> goals =
      goalConfigurations(base, task.goal_tool, task.start, derivedSeed(request.seed, -1, 0));
  if (!goals.ok()) {
    result.status = goals.status();
    result.stats.collision_checks = base.checkCount();
    return result;
  }
  task.goals = goals.value();
  result.stats.goal_solutions = static_cast<int>(task.goals.size());

  SlotContext context;
  context.model = model_;
  context.settings = &settings_;
  context.task = &task;
  for (int share : scheduleSlots(weights_, count)) context.own.push_back(generators_.at(weighted_names_[share]).get());
  context.fallback = generators_.at(settings_.fallback_generator).get();
  context.seed = request.seed;
  context.waypoints = request.num_waypoints > 0 ? request.num_waypoints : settings_.num_waypoints;
  context.total_attempts = settings_.attempts_per_slot + settings_.fallback_attempts;

  const int threads = std::max(1, settings_.threads);
  RoundState state(count, threads);
  while (!state.pending.empty()) {
    std::vector<SlotOutcome> outcomes = runRound(context, base, threads, &state);
    acceptRound(context, &outcomes, &state, &result.stats);
    if (std::chrono::steady_clock::now() > deadline) break;
  }

  result.stats.collision_checks = base.checkCount();
  for (const auto& workspace : state.workspaces) {
    if (workspace) result.stats.collision_checks += workspace->world.checkCount();
  }
  addTrajectories(context, scene, state, threads, &result);
  result.status = finalStatus(result, count, task, request.time_budget);
  return result;
}

}  // namespace coactive
