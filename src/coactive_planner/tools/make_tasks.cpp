// coactive_make_tasks: writes the task files of a suite (tasks/<setting>/*.yaml) from a compact suite spec
// (tools/suites/<setting>.yaml): environments, a catalogue of held objects and their grasps, and per task the
// start and goal placements. For every task it
//   - places the held object upright on a table at the start (a small lift above the surface) and collects the
//     collision-free IK solutions (robot, held object, scene; within the limits) over the yaw candidates, ranked
//     by joint distance from the robot's home configuration plus penalties near the limits;
//   - builds the goal candidates: upright on a table (pick_place), above a receptacle's opening (insert), or
//     tilted over a target vessel with the container's mouth above it (pour), and scores each with the sampler's
//     own goal search (TrajectorySampler::goalConfigurations) over several seeds;
//   - picks the cheapest start and a well-scored goal joined by a plain corridor (lift, carry, lower) that IK can
//     follow without jumps or collisions, falling back to the cheapest start and best goal (reported);
//   - writes the task file, reads it back with the task-file loader and checks start and goal again.
// The output is deterministic (every random number comes from a per-task seed).
// Usage: coactive_make_tasks <suite spec> <repository root> [--out <dir>] [--only <task name>] [--sample <n>]
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/scene_yaml.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/robot_model.h"
#include "coactive_planner/sampler.h"

namespace coactive {
namespace {

struct SpecError {
  std::string message;
};

[[noreturn]] void fail(const std::string& message) { throw SpecError{message}; }

YAML::Node need(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (!node.IsMap() || !node[key]) fail(where + ": missing key '" + key + "'");
  return node[key];
}

std::vector<double> numbers(const YAML::Node& node, std::size_t count, const std::string& where) {
  if (!node.IsSequence() || node.size() != count) fail(where + ": expected " + std::to_string(count) + " numbers");
  std::vector<double> values;
  for (const YAML::Node& item : node) values.push_back(item.as<double>());
  return values;
}

Eigen::Vector3d vector3(const YAML::Node& node, const std::string& where) {
  const std::vector<double> v = numbers(node, 3, where);
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double wrap(double angle) {
  const double wrapped = std::remainder(angle, 2.0 * M_PI);
  return wrapped <= -M_PI + 1e-12 ? wrapped + 2.0 * M_PI : wrapped;
}

/// Roll, pitch, yaw of a rotation, choosing of the two decompositions the one with the smaller roll and pitch
/// (an upright object reads as [0, 0, yaw]).
Eigen::Vector3d matrixRpy(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d ypr = rotation.eulerAngles(2, 1, 0);
  Eigen::Vector3d rpy(wrap(ypr.z()), wrap(ypr.y()), wrap(ypr.x()));
  const Eigen::Vector3d other(wrap(rpy.x() + M_PI), wrap(M_PI - rpy.y()), wrap(rpy.z() + M_PI));
  if (std::abs(other.x()) + std::abs(other.y()) < std::abs(rpy.x()) + std::abs(rpy.y()) - 1e-9) rpy = other;
  if (!rpyMatrix(rpy).isApprox(rotation, 1e-9)) fail("internal: rpy decomposition failed");
  return rpy;
}

/// Shortest decimal text of a number (up to 6 decimals), "-0" printed as "0".
std::string num(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(6) << value;
  std::string text = out.str();
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0" || text.empty()) text = "0";
  return text;
}

std::string list(const Eigen::VectorXd& values) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) text += (i ? ", " : "") + num(values[i]);
  return text + "]";
}

std::string poseText(const Eigen::Isometry3d& pose) {
  return "{position: " + list(pose.translation()) + ", rpy: " + list(matrixRpy(pose.linear())) + "}";
}

std::string flow(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string quoted(const std::string& text) {
  std::string result = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') result += '\\';
    result += c;
  }
  return result + "\"";
}

struct Grasp {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< object frame in the tool frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_height_along = Eigen::Vector3d::Zero();  ///< added times the object's upright half height
};

struct HeldSpec {
  std::string name;
  YAML::Node node;  ///< type, shape, attributes, grasp (a grasp name)
  Shape shape;
  Grasp grasp;
};

struct Suite {
  std::string setting;
  std::string robot;
  std::string arm;
  std::string urdf;
  std::string base;
  std::string tip;
  Eigen::VectorXd home;
  double lift = 0.02;
  double pour_clearance = 0.04;
  double insert_clearance = 0.015;
  std::map<std::string, Grasp> grasps;
  std::map<std::string, HeldSpec> held;
  std::map<std::string, YAML::Node> environments;
  std::vector<YAML::Node> tasks;
};

Shape shapeOf(const YAML::Node& node, const std::string& where) {
  const std::string type = need(node, "type", where).as<std::string>();
  const YAML::Node dims = need(node, "dimensions", where);
  if (type == "box") {
    const Eigen::Vector3d d = vector3(dims, where);
    return Shape::box(d.x(), d.y(), d.z());
  }
  if (type == "cylinder") {
    const std::vector<double> d = numbers(dims, 2, where);
    return Shape::cylinder(d[0], d[1]);
  }
  if (type == "sphere") return Shape::sphere(numbers(dims, 1, where)[0]);
  fail(where + ": unknown shape type '" + type + "'");
}

Suite loadSuite(const std::string& path) {
  YAML::Node root = YAML::LoadFile(path);
  Suite suite;
  suite.setting = need(root, "setting", path).as<std::string>();
  const YAML::Node robot = need(root, "robot", path);
  suite.robot = need(robot, "name", "robot").as<std::string>();
  suite.arm = need(robot, "arm", "robot").as<std::string>();
  suite.urdf = need(robot, "urdf", "robot").as<std::string>();
  suite.base = need(robot, "base", "robot").as<std::string>();
  suite.tip = need(robot, "tip", "robot").as<std::string>();
  const YAML::Node home = need(robot, "home", "robot");
  suite.home.resize(home.size());
  for (std::size_t i = 0; i < home.size(); ++i) suite.home[i] = home[i].as<double>();
  if (root["lift"]) suite.lift = root["lift"].as<double>();
  if (root["pour_clearance"]) suite.pour_clearance = root["pour_clearance"].as<double>();
  if (root["insert_clearance"]) suite.insert_clearance = root["insert_clearance"].as<double>();
  for (const auto& entry : need(root, "grasps", path)) {
    const std::string name = entry.first.as<std::string>();
    Grasp grasp;
    grasp.rotation = rpyMatrix(vector3(need(entry.second, "rpy", "grasps." + name), "grasps." + name + ".rpy"));
    if (entry.second["position"]) grasp.position = vector3(entry.second["position"], "grasps." + name + ".position");
    if (entry.second["half_height_along"]) {
      grasp.half_height_along = vector3(entry.second["half_height_along"], "grasps." + name + ".half_height_along");
    }
    suite.grasps[name] = grasp;
  }
  for (const auto& entry : need(root, "held_objects", path)) {
    HeldSpec held;
    held.name = entry.first.as<std::string>();
    held.node = entry.second;
    const std::string where = "held_objects." + held.name;
    held.shape = shapeOf(need(entry.second, "shape", where), where + ".shape");
    const std::string grasp = need(entry.second, "grasp", where).as<std::string>();
    if (!suite.grasps.count(grasp)) fail(where + ": unknown grasp '" + grasp + "'");
    held.grasp = suite.grasps.at(grasp);
    suite.held[held.name] = held;
  }
  for (const auto& entry : need(root, "environments", path)) {
    suite.environments[entry.first.as<std::string>()] = entry.second;
  }
  for (const YAML::Node& task : need(root, "tasks", path)) suite.tasks.push_back(task);
  return suite;
}

/// The task file text; `start` and `goal` are filled in by the caller once solved.
struct TaskText {
  std::string file;
  std::string id;
  std::string environment;
  std::string description;
  std::string category;
  std::string activity;
  const HeldSpec* held = nullptr;
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  std::vector<YAML::Node> objects;
};

std::string render(const Suite& suite, const TaskText& task, const std::vector<std::string>& joint_names,
                   const Eigen::VectorXd& start, const Eigen::Isometry3d& goal, const std::string& spec_name) {
  std::ostringstream out;
  out << "# Generated by coactive_make_tasks from src/coactive_planner/tools/suites/" << spec_name
      << "; edit the spec and regenerate (tasks/README.md).\n";
  out << "id: " << task.id << "\n";
  out << "description: " << quoted(task.description) << "\n";
  out << "frame_id: " << suite.base << "\n";
  out << "robot: " << suite.robot << "\n";
  out << "arm: " << suite.arm << "\n";
  out << "environment: " << task.environment << "\n";
  out << "category: " << task.category << "\n";
  out << "activity: " << task.activity << "\n";
  out << "joint_names: [";
  for (std::size_t i = 0; i < joint_names.size(); ++i) out << (i ? ", " : "") << joint_names[i];
  out << "]\n";
  out << "start: " << list(start) << "\n";
  out << "goal: " << poseText(goal) << "\n";
  out << "held_object:\n";
  out << "  name: " << task.held->name << "\n";
  out << "  type: " << need(task.held->node, "type", task.held->name).as<std::string>() << "\n";
  out << "  shape: " << flow(task.held->node["shape"]) << "\n";
  out << "  attributes: " << (task.held->node["attributes"] ? flow(task.held->node["attributes"]) : "[]") << "\n";
  out << "  grasp: " << poseText(task.grasp) << "\n";
  out << "objects:\n";
  for (const YAML::Node& object : task.objects) out << "  - " << flow(object) << "\n";
  return out.str();
}

/// Seeds of the sampler's goal search that every written goal must pass (the task-file test uses the same).
const std::vector<std::uint32_t> kGoalSeeds = {1, 2, 3, 4, 5};

/// Fraction of a joint's range a start keeps from its limits where the IK allows (results/eval/analysis.md, "the arm
/// picks things up away from its joint limits"): 0.15 rad alone is 0.08 of the PR2 shoulder lift's range.
constexpr double kStartRangeMargin = 0.15;

/// Penalty (rad) for joints within 0.15 rad or kStartRangeMargin of their range of a limit, whichever is more, and
/// for continuous joints beyond +-2 rad: planners treat them as [-pi, pi], so a path that turns one past +-pi has to
/// go the long way round.
double limitPenalty(const RobotModel& model, const Eigen::VectorXd& q) {
  double penalty = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    const JointLimits& limits = model.limits()[i];
    if (limits.continuous) {
      penalty += std::max(0.0, std::abs(q[i]) - 2.0);
      continue;
    }
    const double margin = std::min(q[i] - limits.lower, limits.upper - q[i]);
    penalty += std::max(0.0, std::max(0.15, kStartRangeMargin * (limits.upper - limits.lower)) - margin);
  }
  return penalty;
}

/// Why no configuration was found, for the failure message.
struct SearchLog {
  int reached = 0;
  Contact contact;
};

constexpr double kLiftHeight = 0.15;  ///< m the object rises above its start and goal placements in the corridor test

/// Largest joint step between two configurations, continuous joints compared modulo 2 pi.
double jointStep(const RobotModel& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double step = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    const double d = model.limits()[i].continuous ? std::remainder(b[i] - a[i], 2.0 * M_PI) : b[i] - a[i];
    step = std::max(step, std::abs(d));
  }
  return step;
}

/// Whether the held object can follow the plain corridor from its start placement to the goal: straight up by
/// kLiftHeight, across to above the goal (orientation interpolated), straight down onto it - with IK seeded by
/// the previous step, no joint jump and no collision. Paths of the planner's tool-path generators begin and end
/// like this, so a start and goal for which it fails starve them.
bool corridorFeasible(const RobotModel& model, CollisionWorld& world, Eigen::VectorXd q,
                      const Eigen::Isometry3d& start_object, const Eigen::Isometry3d& goal_object,
                      const Eigen::Isometry3d& grasp, std::mt19937& rng) {
  const IkSettings ik = defaultPathIkSettings();
  const Eigen::Isometry3d grasp_inverse = grasp.inverse();
  Eigen::Isometry3d lift = start_object, above = goal_object;
  lift.translation().z() += kLiftHeight;
  above.translation().z() += kLiftHeight;
  const std::vector<Eigen::Isometry3d> keys = {start_object, lift, above, goal_object};
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const double distance = (keys[k].translation() - keys[k - 1].translation()).norm();
    const double angle = Eigen::AngleAxisd(keys[k].linear() * keys[k - 1].linear().transpose()).angle();
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(distance / 0.02, angle / 0.08))));
    const Eigen::Quaterniond from(keys[k - 1].linear()), to(keys[k].linear());
    for (int i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
      object.translation() = keys[k - 1].translation() + t * (keys[k].translation() - keys[k - 1].translation());
      object.linear() = from.slerp(t, to).toRotationMatrix();
      Result<Eigen::VectorXd> next = model.inverseKinematics(object * grasp_inverse, q, rng, ik);
      if (!next.ok() || jointStep(model, q, next.value()) > 0.3 || world.inCollision(next.value())) return false;
      q = next.value();
    }
  }
  return true;
}

/// A collision-free start configuration and the object pose it holds.
struct StartOption {
  double cost = 0.0;
  Eigen::VectorXd q;
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
};

/// Collision-free IK solutions of `object * grasp^-1` (from `home` and random seeds), with their cost: the joint
/// distance from `home` plus the limit penalty. Near-duplicates of a kept solution are dropped.
void collectSolutions(const RobotModel& model, CollisionWorld& world, const Eigen::Isometry3d& object,
                      const Eigen::Isometry3d& grasp, const Eigen::VectorXd& home, std::mt19937& rng,
                      std::vector<StartOption>* options, SearchLog* log) {
  IkSettings ik;
  ik.max_attempts = 1;
  ik.max_iterations = 300;
  for (int attempt = 0; attempt < 30; ++attempt) {
    const Eigen::VectorXd seed = attempt == 0 ? home : model.randomConfiguration(rng);
    Result<Eigen::VectorXd> q = model.inverseKinematics(object * grasp.inverse(), seed, rng, ik);
    if (!q.ok() || !model.withinLimits(q.value())) continue;
    ++log->reached;
    if (world.inCollision(q.value(), &log->contact)) continue;
    const bool duplicate = std::any_of(options->begin(), options->end(), [&](const StartOption& other) {
      return (other.object.linear() - object.linear()).norm() < 1e-9 && jointStep(model, other.q, q.value()) < 0.1;
    });
    if (duplicate) continue;
    options->push_back({(q.value() - home).norm() + 4.0 * limitPenalty(model, q.value()), q.value(), object});
  }
}

const SceneObject& objectById(const Scene& scene, const std::string& id, const std::string& where) {
  const SceneObject* object = scene.findObject(id);
  if (!object) fail(where + ": no object '" + id + "' in the environment");
  return *object;
}

double topOf(const SceneObject& object) {
  return object.pose.translation().z() + object.shape.verticalHalfExtent(object.pose.linear());
}

/// Yaws to try, in radians: `yaw: auto` (every 15 degrees), a number or a list of numbers (degrees).
std::vector<double> yawCandidates(const YAML::Node& placement) {
  const YAML::Node yaw = placement["yaw"];
  if (yaw && yaw.IsSequence()) {
    std::vector<double> yaws;
    for (const YAML::Node& item : yaw) yaws.push_back(item.as<double>() * M_PI / 180.0);
    return yaws;
  }
  if (yaw && yaw.as<std::string>() != "auto") return {yaw.as<double>() * M_PI / 180.0};
  std::vector<double> yaws;
  for (int k = 0; k < 24; ++k) yaws.push_back(k * M_PI / 12.0 - M_PI);
  return yaws;
}

/// Upright object pose on a table at xy with yaw.
Eigen::Isometry3d onTable(const Scene& scene, const YAML::Node& placement, const Shape& shape, double lift, double yaw,
                          const std::string& where) {
  const SceneObject& table = objectById(scene, need(placement, "on", where).as<std::string>(), where);
  const std::vector<double> xy = numbers(need(placement, "xy", where), 2, where + ".xy");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() << xy[0], xy[1], topOf(table) + lift + shape.verticalHalfExtent(Eigen::Matrix3d::Identity());
  return pose;
}

/// Goal candidates of a pour: the container tilted by `tilt_deg` about the horizontal axis across its approach
/// direction (from the start, or `from`), its mouth `pour_clearance` above the middle of the target vessel.
std::vector<Eigen::Isometry3d> pourGoals(const Suite& suite, const Scene& scene, const YAML::Node& goal_spec,
                                         double half_height, const Eigen::Isometry3d& start_object,
                                         const std::string& where) {
  const SceneObject& target = objectById(scene, goal_spec["pour_into"].as<std::string>(), where);
  const double tilt = need(goal_spec, "tilt_deg", where).as<double>() * M_PI / 180.0;
  Eigen::Vector3d towards = target.pose.translation() - start_object.translation();
  if (goal_spec["from"]) {
    const std::vector<double> from = numbers(goal_spec["from"], 2, where + ".goal.from");
    towards = -Eigen::Vector3d(from[0], from[1], 0.0);
  }
  towards.z() = 0.0;
  if (towards.norm() < 1e-6) fail(where + ": pour direction undefined");
  towards.normalize();
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(towards).normalized();
  Eigen::Vector3d mouth = target.pose.translation();
  mouth.z() = topOf(target) + suite.pour_clearance;
  std::vector<Eigen::Isometry3d> candidates;
  for (double yaw : yawCandidates(goal_spec)) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(tilt, axis).toRotationMatrix() *
                    Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = mouth - pose.linear() * Eigen::Vector3d(0, 0, half_height);
    candidates.push_back(pose);
  }
  return candidates;
}

/// Goal poses of the held object by activity: on a table, above a receptacle's opening, or pouring.
std::vector<Eigen::Isometry3d> goalCandidates(const Suite& suite, const Scene& scene, const YAML::Node& goal_spec,
                                              const Shape& held_shape, const Eigen::Isometry3d& start_object,
                                              const std::string& where) {
  const double half_height = held_shape.verticalHalfExtent(Eigen::Matrix3d::Identity());
  std::vector<Eigen::Isometry3d> candidates;
  if (goal_spec["on"]) {
    for (double yaw : yawCandidates(goal_spec)) {
      candidates.push_back(onTable(scene, goal_spec, held_shape, suite.lift, yaw, where + ".goal"));
    }
  } else if (goal_spec["insert_into"]) {
    const SceneObject& target = objectById(scene, goal_spec["insert_into"].as<std::string>(), where);
    for (double yaw : yawCandidates(goal_spec)) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      pose.translation() = target.pose.translation();
      pose.translation().z() = topOf(target) + suite.insert_clearance + half_height;
      candidates.push_back(pose);
    }
  } else if (goal_spec["pour_into"]) {
    candidates = pourGoals(suite, scene, goal_spec, half_height, start_object, where);
  } else {
    fail(where + ": goal needs 'on', 'insert_into' or 'pour_into'");
  }
  return candidates;
}

/// A goal pose and how many distinct collision-free configurations the sampler's goal search found for it.
struct GoalOption {
  int score = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// The candidates the goal search reaches for some seed, best score first (a goal reachable in only one way
/// starves the sampler); `failure` keeps the last search failure.
std::vector<GoalOption> scoreGoals(const TrajectorySampler& sampler, CollisionWorld& world,
                                   const std::vector<Eigen::Isometry3d>& candidates, const Eigen::Isometry3d& grasp,
                                   const Eigen::VectorXd& start, std::string* failure) {
  const Eigen::Isometry3d grasp_inverse = grasp.inverse();
  std::vector<GoalOption> scored;
  for (const Eigen::Isometry3d& candidate : candidates) {
    GoalOption option{0, candidate};
    for (std::uint32_t seed : kGoalSeeds) {
      Result<std::vector<Eigen::VectorXd>> found =
          sampler.goalConfigurations(world, candidate * grasp_inverse, start, seed);
      if (found.ok())
        option.score += static_cast<int>(found->size());
      else
        *failure = found.status().toString();
    }
    if (option.score > 0) scored.push_back(option);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const GoalOption& a, const GoalOption& b) { return a.score > b.score; });
  return scored;
}

struct StartAndGoal {
  const StartOption* start = nullptr;
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  bool corridor = false;  ///< joined by a feasible corridor
};

/// The cheapest start and a well-scored goal (at least half the top score) joined by a feasible corridor,
/// trying first the goals whose orientation is closest to the start's (a box need not turn half a circle);
/// without a corridor, the cheapest start and the best-scored goal.
StartAndGoal chooseStartAndGoal(const RobotModel& model, CollisionWorld& world, const std::vector<StartOption>& starts,
                                std::vector<GoalOption> goals, const Eigen::Isometry3d& grasp, std::mt19937& rng) {
  const int top_score = goals.front().score;
  goals.erase(std::remove_if(goals.begin(), goals.end(), [&](const GoalOption& o) { return 2 * o.score < top_score; }),
              goals.end());
  StartAndGoal chosen{&starts.front(), goals.front().pose, false};
  for (std::size_t i = 0; i < starts.size() && i < 12 && !chosen.corridor; ++i) {
    auto turn = [&](const GoalOption& o) {
      return Eigen::AngleAxisd(o.pose.linear() * starts[i].object.linear().transpose()).angle();
    };
    std::vector<GoalOption> by_turn = goals;
    std::stable_sort(by_turn.begin(), by_turn.end(),
                     [&](const GoalOption& a, const GoalOption& b) { return turn(a) < turn(b) - 1e-9; });
    for (const GoalOption& option : by_turn) {
      if (corridorFeasible(model, world, starts[i].q, starts[i].object, option.pose, grasp, rng)) {
        chosen = {&starts[i], option.pose, true};
        break;
      }
    }
  }
  return chosen;
}

/// Command line of the tool.
struct Options {
  std::string spec_path;
  std::string repo;
  std::string out_dir;  ///< empty: <repo>/tasks/<setting>
  std::string only;     ///< empty: every task
  int sample_count = 0;
};

/// False, with the usage printed, when the two positional arguments are missing.
bool parseArguments(int argc, char** argv, Options* options) {
  if (argc < 3) {
    std::cerr << "usage: coactive_make_tasks <suite spec> <repository root> [--out <dir>] [--only <task id>] "
                 "[--sample <n>]\n";
    return false;
  }
  options->spec_path = argv[1];
  options->repo = argv[2];
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--out")
      options->out_dir = argv[i + 1];
    else if (flag == "--only")
      options->only = argv[i + 1];
    else if (flag == "--sample")
      options->sample_count = std::stoi(argv[i + 1]);
    else
      fail("unknown option " + flag);
  }
  return true;
}

/// What every task of one suite shares.
struct SuiteContext {
  const Suite* suite = nullptr;
  const RobotModel* model = nullptr;
  CollisionSettings collision;
  std::shared_ptr<const DisabledPairs> disabled;
  std::shared_ptr<const TrajectorySampler> sampler;
  std::string spec_name;
  std::string out_dir;
  int sample_count = 0;
};

/// The task's file name, id, tags, held object, grasp and scene objects from its spec.
TaskText taskText(const Suite& suite, const YAML::Node& spec, const std::string& name, const std::string& where) {
  TaskText task;
  task.file = name + ".yaml";
  task.id = suite.setting + "/" + name;
  task.environment = need(spec, "environment", where).as<std::string>();
  task.category = need(spec, "category", where).as<std::string>();
  task.activity = need(spec, "activity", where).as<std::string>();
  task.description = need(spec, "description", where).as<std::string>();
  const std::string held_name = need(spec, "object", where).as<std::string>();
  if (!suite.held.count(held_name)) fail(where + ": unknown held object '" + held_name + "'");
  task.held = &suite.held.at(held_name);
  if (!suite.environments.count(task.environment)) fail(where + ": unknown environment " + task.environment);
  std::vector<std::string> removed;
  if (spec["remove"]) removed = spec["remove"].as<std::vector<std::string>>();
  for (const YAML::Node& object : need(suite.environments.at(task.environment), "objects", task.environment)) {
    const std::string id = need(object, "id", task.environment).as<std::string>();
    if (std::find(removed.begin(), removed.end(), id) == removed.end()) task.objects.push_back(object);
  }
  if (spec["add"]) {
    for (const YAML::Node& object : spec["add"]) task.objects.push_back(object);
  }
  const double half_height = task.held->shape.verticalHalfExtent(Eigen::Matrix3d::Identity());
  Grasp grasp = task.held->grasp;
  if (spec["grasp"]) {
    const std::string grasp_name = spec["grasp"].as<std::string>();
    if (!suite.grasps.count(grasp_name)) fail(where + ": unknown grasp '" + grasp_name + "'");
    grasp = suite.grasps.at(grasp_name);
  }
  task.grasp.linear() = grasp.rotation;
  task.grasp.translation() = grasp.position + half_height * grasp.half_height_along;
  return task;
}

/// Collision-free start options over the yaw candidates of the spec's start placement, cheapest first; empty,
/// with the failure printed, when there is none.
std::vector<StartOption> startOptions(const SuiteContext& context, const Scene& scene, CollisionWorld& world,
                                      const TaskText& task, const YAML::Node& start_spec, const std::string& where,
                                      std::mt19937& rng) {
  const Suite& suite = *context.suite;
  std::vector<StartOption> starts;
  SearchLog log;
  for (double yaw : yawCandidates(start_spec)) {
    const Eigen::Isometry3d object = onTable(scene, start_spec, task.held->shape, suite.lift, yaw, where + ".start");
    collectSolutions(*context.model, world, object, task.grasp, suite.home, rng, &starts, &log);
  }
  if (starts.empty()) {
    std::cerr << where << ": FAILED, no collision-free start configuration (" << log.reached << " IK solutions, e.g. "
              << log.contact.body_a << " / " << log.contact.body_b << ")\n";
    return starts;
  }
  std::sort(starts.begin(), starts.end(), [](const StartOption& a, const StartOption& b) { return a.cost < b.cost; });
  return starts;
}

/// Writes the task file, reads it back and checks its start and, with the planner's own goal search, its goal;
/// prints the task's summary line (and, with --sample, what the sampler makes of it). False on a failed check.
bool writeAndCheck(const SuiteContext& context, const TaskText& task, const StartAndGoal& chosen,
                   const std::string& where) {
  const RobotModel& model = *context.model;
  const std::string text =
      render(*context.suite, task, model.jointNames(), chosen.start->q, chosen.goal, context.spec_name);
  const std::string path = context.out_dir + "/" + task.file;
  std::ofstream(path) << text;
  Result<Scene> loaded = loadSceneFile(path);
  if (!loaded.ok()) fail(loaded.status().toString());
  CollisionWorld check(model, context.disabled, loaded.value(), context.collision);
  Contact contact;
  if (!model.withinLimits(loaded->start) || check.inCollision(loaded->start, &contact)) {
    std::cerr << where << ": FAILED, written start invalid (" << contact.body_a << " / " << contact.body_b << ")\n";
    return false;
  }
  int solutions = 0;
  std::string goal_problem;
  for (std::uint32_t seed : kGoalSeeds) {
    Result<std::vector<Eigen::VectorXd>> goals =
        context.sampler->goalConfigurations(check, loaded->goal * loaded->held.grasp.inverse(), loaded->start, seed);
    if (goals.ok())
      solutions += static_cast<int>(goals->size());
    else
      goal_problem = goals.status().toString();
  }
  if (!goal_problem.empty()) {
    std::cerr << where << ": FAILED, the goal search fails for some seeds: " << goal_problem << "\n";
    return false;
  }
  std::cout << task.file << ": start cost " << num(chosen.start->cost)
            << (chosen.corridor ? "" : " (no straight corridor)") << ", goal " << list(chosen.goal.translation())
            << ", goal solutions " << solutions << " over " << kGoalSeeds.size() << " seeds";
  if (context.sample_count > 0) {
    SampleRequest request;
    request.count = context.sample_count;
    request.seed = 7;
    request.time_budget = 30.0;
    SampleResult result = context.sampler->sample(loaded.value(), request);
    std::cout << ", sampled " << result.trajectories.size() << "/" << context.sample_count << " ("
              << statusCodeName(result.status.code) << ")";
    for (const auto& entry : result.stats.per_generator) std::cout << " " << entry.first << "=" << entry.second;
  }
  std::cout << "\n";
  return true;
}

/// Solves, writes and checks task `index` of the suite; false (the reason printed) when it fails.
bool makeTask(const SuiteContext& context, const YAML::Node& spec, std::size_t index, const std::string& name) {
  const Suite& suite = *context.suite;
  const RobotModel& model = *context.model;
  const std::string where = "task " + name;
  const TaskText task = taskText(suite, spec, name, where);

  // A first parse gives the scene objects (tables, targets) the placements refer to.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.dof());
  Result<Scene> parsed = parseSceneYaml(
      render(suite, task, model.jointNames(), zero, Eigen::Isometry3d::Identity(), context.spec_name), task.file);
  if (!parsed.ok()) fail(parsed.status().toString());
  Scene scene = parsed.value();
  CollisionWorld world(model, context.disabled, scene, context.collision);
  std::mt19937 rng(1000 + static_cast<unsigned>(index));

  const std::vector<StartOption> starts =
      startOptions(context, scene, world, task, need(spec, "start", where), where, rng);
  if (starts.empty()) return false;
  const Eigen::Isometry3d start_object = starts.front().object;  // for the pour direction
  const std::vector<Eigen::Isometry3d> candidates =
      goalCandidates(suite, scene, need(spec, "goal", where), task.held->shape, start_object, where);
  std::string goal_failure;
  std::vector<GoalOption> goals =
      scoreGoals(*context.sampler, world, candidates, task.grasp, starts.front().q, &goal_failure);
  if (goals.empty()) {
    std::cerr << where << ": FAILED, no collision-free goal configuration (" << goal_failure << ")\n";
    return false;
  }
  const StartAndGoal chosen = chooseStartAndGoal(model, world, starts, std::move(goals), task.grasp, rng);
  return writeAndCheck(context, task, chosen, where);
}

int run(int argc, char** argv) {
  Options options;
  if (!parseArguments(argc, argv, &options)) return 2;
  const Suite suite = loadSuite(options.spec_path);
  SuiteContext context;
  context.suite = &suite;
  context.out_dir = options.out_dir.empty() ? options.repo + "/tasks/" + suite.setting : options.out_dir;
  context.spec_name = options.spec_path.substr(options.spec_path.find_last_of('/') + 1);
  context.sample_count = options.sample_count;

  Result<RobotModel> model = RobotModel::fromUrdfFile(options.repo + "/" + suite.urdf, suite.base, suite.tip);
  if (!model.ok()) fail(model.status().toString());
  context.model = &model.value();
  if (suite.home.size() != model->dof()) fail("robot.home has the wrong number of joints");
  context.disabled = std::make_shared<const DisabledPairs>(DisabledPairs::compute(model.value(), context.collision));
  Result<std::shared_ptr<const TrajectorySampler>> sampler =
      TrajectorySampler::create(model.value(), context.disabled, SamplerSettings{}, context.collision);
  if (!sampler.ok()) fail(sampler.status().toString());
  context.sampler = sampler.value();

  int failures = 0;
  for (std::size_t t = 0; t < suite.tasks.size(); ++t) {
    const YAML::Node& spec = suite.tasks[t];
    const std::string name = need(spec, "name", "tasks[" + std::to_string(t) + "]").as<std::string>();
    if (!options.only.empty() && options.only != name) continue;
    if (!makeTask(context, spec, t, name)) ++failures;
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  try {
    return coactive::run(argc, argv);
  } catch (const coactive::SpecError& e) {
    std::cerr << "coactive_make_tasks: " << e.message << "\n";
  } catch (const YAML::Exception& e) {
    std::cerr << "coactive_make_tasks: " << e.what() << "\n";
  }
  return 2;
}
