#include "coactive_planner/joint_space_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace coactive {
namespace {

/// Uniform and Gaussian sampling from a generator owned by the planner context (OMPL's own samplers draw their
/// seeds from a process-wide sequence, which would make parallel plans depend on thread timing).
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::mt19937* rng)
      : ob::StateSampler(space), bounds_(space->as<ob::RealVectorStateSpace>()->getBounds()), rng_(rng) {}

  void sampleUniform(ob::State* state) override {
    double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < bounds_.low.size(); ++i) {
      values[i] = std::uniform_real_distribution<double>(bounds_.low[i], bounds_.high[i])(*rng_);
    }
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* center = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < bounds_.low.size(); ++i) {
      const double low = std::max(bounds_.low[i], center[i] - distance);
      const double high = std::min(bounds_.high[i], center[i] + distance);
      values[i] = low < high ? std::uniform_real_distribution<double>(low, high)(*rng_) : low;
    }
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* center = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < bounds_.low.size(); ++i) {
      const double v = std::normal_distribution<double>(center[i], std_dev)(*rng_);
      values[i] = std::clamp(v, bounds_.low[i], bounds_.high[i]);
    }
  }

 private:
  ob::RealVectorBounds bounds_;
  std::mt19937* rng_;
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRRT : public og::RRT {
 public:
  SeededRRT(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRT(si) { rng_.setLocalSeed(seed); }
};

}  // namespace

struct JointSpacePlanner::Impl {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  std::mt19937 rng;
  Eigen::VectorXd scratch;
};

JointSpacePlanner::JointSpacePlanner(CollisionWorld* world, double resolution)
    : world_(world), resolution_(resolution), impl_(std::make_unique<Impl>()) {
  const RobotModel& model = world_->model();
  const int dof = model.dof();
  impl_->space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(i, model.limits()[i].lower);
    bounds.setHigh(i, model.limits()[i].upper);
  }
  impl_->space->setBounds(bounds);
  std::mt19937* rng = &impl_->rng;
  impl_->space->setStateSamplerAllocator(
      [rng](const ob::StateSpace* space) { return std::make_shared<SeededSampler>(space, rng); });
  impl_->space->setLongestValidSegmentFraction(resolution_ / impl_->space->getMaximumExtent());
  impl_->si = std::make_shared<ob::SpaceInformation>(impl_->space);
  impl_->scratch.resize(dof);
  Impl* impl = impl_.get();
  impl_->si->setStateValidityChecker([impl, world, dof](const ob::State* state) {
    const double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < dof; ++i) impl->scratch[i] = values[i];
    return !world->inCollision(impl->scratch);
  });
  impl_->si->setup();
}

JointSpacePlanner::~JointSpacePlanner() = default;

std::optional<JointPath> JointSpacePlanner::plan(const Eigen::VectorXd& start,
                                                 const std::vector<Eigen::VectorXd>& goals,
                                                 const JointPlanSettings& settings, std::uint32_t seed) {
  if (goals.empty()) return std::nullopt;
  const int dof = world_->model().dof();
  impl_->rng.seed(seed);
  const ob::SpaceInformationPtr& si = impl_->si;
  // OMPL waits (sleeping, until the termination condition holds) for a goal it can sample; with no valid goal or
  // start there is nothing to plan, so say so at once instead of spending the whole deadline.
  const RobotModel& model = world_->model();
  std::vector<Eigen::VectorXd> valid_goals;
  for (const Eigen::VectorXd& goal : goals) {
    if (goal.size() == dof && model.withinLimits(goal, 1e-9) && !world_->inCollision(goal)) valid_goals.push_back(goal);
  }
  if (valid_goals.empty() || start.size() != dof || !model.withinLimits(start, 1e-9) || world_->inCollision(start)) {
    return std::nullopt;
  }

  auto toState = [&](const Eigen::VectorXd& q, ob::ScopedState<ob::RealVectorStateSpace>* state) {
    for (int i = 0; i < dof; ++i) (*state)[i] = q[i];
  };
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start_state(impl_->space);
  toState(start, &start_state);
  pdef->addStartState(start_state);
  auto goal_states = std::make_shared<ob::GoalStates>(si);
  for (const Eigen::VectorXd& goal : valid_goals) {
    ob::ScopedState<ob::RealVectorStateSpace> goal_state(impl_->space);
    toState(goal, &goal_state);
    goal_states->addState(goal_state);
  }
  goal_states->setThreshold(1e-9);
  pdef->setGoal(goal_states);

  std::shared_ptr<ob::Planner> planner;
  const std::uint32_t planner_seed = static_cast<std::uint32_t>(impl_->rng());
  if (settings.type == OmplPlannerType::kRRTConnect) {
    auto rrt_connect = std::make_shared<SeededRRTConnect>(si, planner_seed);
    if (settings.range > 0.0) rrt_connect->setRange(settings.range);
    rrt_connect->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    planner = rrt_connect;
  } else {
    auto rrt = std::make_shared<SeededRRT>(si, planner_seed);
    if (settings.range > 0.0) rrt->setRange(settings.range);
    rrt->setGoalBias(settings.goal_bias);
    rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    planner = rrt;
  }
  planner->setProblemDefinition(pdef);  // setNearestNeighbors() has already run the planner's setup()

  const std::uint64_t first_check = world_->checkCount();
  CollisionWorld* world = world_;
  const std::uint64_t max_checks = settings.max_checks;
  const auto deadline = settings.deadline;
  ob::PlannerTerminationCondition ptc([world, first_check, max_checks, deadline] {
    return world->checkCount() - first_check > max_checks || std::chrono::steady_clock::now() > deadline;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return std::nullopt;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  JointPath result;
  for (std::size_t k = 0; k < path->getStateCount(); ++k) {
    const double* values = path->getState(k)->as<ob::RealVectorStateSpace::StateType>()->values;
    result.push_back(Eigen::Map<const Eigen::VectorXd>(values, dof));
  }
  if (result.empty()) return std::nullopt;
  // Snap the end onto the goal it reached so the path ends exactly at a goal configuration.
  std::size_t nearest = 0;
  for (std::size_t g = 1; g < valid_goals.size(); ++g) {
    if ((valid_goals[g] - result.back()).norm() < (valid_goals[nearest] - result.back()).norm()) nearest = g;
  }
  result.back() = valid_goals[nearest];
  result.front() = start;
  return result;
}

void JointSpacePlanner::shortcut(JointPath* path, int attempts, std::mt19937& rng) {
  for (int attempt = 0; attempt < attempts && path->size() > 2; ++attempt) {
    JointPath& p = *path;
    std::vector<double> cumulative(p.size(), 0.0);
    for (std::size_t i = 1; i < p.size(); ++i) cumulative[i] = cumulative[i - 1] + (p[i] - p[i - 1]).norm();
    const double total = cumulative.back();
    if (total <= 0.0) return;
    std::uniform_real_distribution<double> uniform(0.0, total);
    double s1 = uniform(rng);
    double s2 = uniform(rng);
    if (s1 > s2) std::swap(s1, s2);
    auto locate = [&](double s) {
      std::size_t i = std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin();
      return std::min(std::max<std::size_t>(i, 1), p.size() - 1) - 1;
    };
    const std::size_t i1 = locate(s1);
    const std::size_t i2 = locate(s2);
    if (i1 == i2) continue;
    auto point = [&](std::size_t i, double s) {
      const double length = cumulative[i + 1] - cumulative[i];
      const double t = length > 0.0 ? std::clamp((s - cumulative[i]) / length, 0.0, 1.0) : 0.0;
      return Eigen::VectorXd(p[i] + (p[i + 1] - p[i]) * t);
    };
    const Eigen::VectorXd a = point(i1, s1);
    const Eigen::VectorXd b = point(i2, s2);
    if (world_->segmentInCollision(a, b, resolution_)) continue;
    JointPath shorter(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i1) + 1);
    shorter.push_back(a);
    shorter.push_back(b);
    shorter.insert(shorter.end(), p.begin() + static_cast<std::ptrdiff_t>(i2) + 1, p.end());
    p = std::move(shorter);
  }
}

}  // namespace coactive
