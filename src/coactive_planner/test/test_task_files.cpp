// Every task file under tasks/: it loads, fits its robot, starts within limits and collision-free holding the
// object just above a table, and its goal has a collision-free IK solution; the suites have their sizes, tags
// and splits; the two planner fixtures admit paths both over and around the laptop / mixing bowl.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/robot_model.h"
#include "coactive_planner/sampler.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;
const fs::path kRepo = COACTIVE_REPO_DIR;

struct RobotSetup {
  std::string urdf;
  std::string base;
  std::string tip;
};

const std::map<std::string, RobotSetup> kRobots = {
    {"baxter", {"urdf/baxter.urdf", "base", "right_gripper"}},
    {"pr2", {"urdf/pr2.urdf", "base_link", "r_gripper_tool_frame"}},
};

/// Robot model, disabled pairs and a sampler per robot, built once.
struct Robot {
  std::unique_ptr<RobotModel> model;
  std::shared_ptr<const DisabledPairs> disabled;
  std::shared_ptr<const TrajectorySampler> sampler;
  CollisionSettings collision;
};

Robot* robotFor(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Robot>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  auto setup = kRobots.find(name);
  if (setup == kRobots.end()) return nullptr;
  Result<RobotModel> model =
      RobotModel::fromUrdfFile((kRepo / setup->second.urdf).string(), setup->second.base, setup->second.tip);
  if (!model.ok()) {
    ADD_FAILURE() << model.status().toString();
    return nullptr;
  }
  auto robot = std::make_unique<Robot>();
  robot->model = std::make_unique<RobotModel>(model.value());
  robot->disabled = std::make_shared<const DisabledPairs>(DisabledPairs::compute(*robot->model, robot->collision));
  Result<std::shared_ptr<const TrajectorySampler>> sampler =
      TrajectorySampler::create(*robot->model, robot->disabled, SamplerSettings{}, robot->collision);
  if (!sampler.ok()) {
    ADD_FAILURE() << sampler.status().toString();
    return nullptr;
  }
  robot->sampler = sampler.value();
  return cache.emplace(name, std::move(robot)).first->second.get();
}

std::vector<fs::path> taskFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kRepo / "tasks")) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool isFixture(const fs::path& file) { return file.stem().string().rfind("fixture_", 0) == 0; }

double tiltDegrees(const Eigen::Isometry3d& pose) {
  return std::acos(std::clamp(pose.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
}

/// Whether `point` lies over the footprint of `object` (box footprint in its own frame, or a disc).
bool over(const SceneObject& object, const Eigen::Vector3d& point) {
  const Eigen::Vector3d local = object.pose.inverse() * point;
  if (object.shape.type == Shape::Type::kBox) {
    return std::abs(local.x()) <= 0.5 * object.shape.dimensions.x() &&
           std::abs(local.y()) <= 0.5 * object.shape.dimensions.y();
  }
  return local.head<2>().norm() <= object.shape.dimensions.x();
}

double topOf(const SceneObject& object) {
  return object.pose.translation().z() + object.shape.verticalHalfExtent(object.pose.linear());
}

/// Gap between the bottom of the held object at `pose` and the highest table top under its centre (NaN if none).
double gapAboveTable(const Scene& scene, const Eigen::Isometry3d& pose) {
  double top = -std::numeric_limits<double>::infinity();
  for (const SceneObject& object : scene.objects) {
    if (object.is_table && over(object, pose.translation())) top = std::max(top, topOf(object));
  }
  if (!std::isfinite(top)) return std::nan("");
  return pose.translation().z() - scene.held.shape.verticalHalfExtent(pose.linear()) - top;
}

TEST(TaskFiles, EveryTaskIsValidForItsRobot) {
  const std::vector<fs::path> files = taskFiles();
  ASSERT_GE(files.size(), 2u + 16u + 35u) << "two fixtures and the two suites";
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    Result<Scene> loaded = loadSceneFile(file.string());
    ASSERT_TRUE(loaded.ok()) << loaded.status().toString();
    const Scene& scene = loaded.value();
    EXPECT_EQ(scene.id, file.parent_path().filename().string() + "/" + file.stem().string());
    EXPECT_FALSE(scene.environment.empty());
    EXPECT_FALSE(scene.held.type.empty()) << "held_object.type tags the object for the splits";
    Robot* robot = robotFor(scene.robot);
    ASSERT_NE(robot, nullptr) << "unknown robot '" << scene.robot << "'";
    const RobotModel& model = *robot->model;
    EXPECT_EQ(scene.frame_id, model.baseLink());
    ASSERT_EQ(scene.joint_names, model.jointNames());

    // Start: within limits, collision-free with the held object, upright and just above a table.
    EXPECT_TRUE(model.withinLimits(scene.start)) << "start outside the joint limits";
    CollisionWorld world(model, robot->disabled, scene, robot->collision);
    Contact contact;
    EXPECT_FALSE(world.inCollision(scene.start, &contact)) << contact.body_a << " / " << contact.body_b;
    const Eigen::Isometry3d start_object = model.toolPose(scene.start) * scene.held.grasp;
    EXPECT_LT(tiltDegrees(start_object), 1.0) << "the object starts upright";
    const double gap = gapAboveTable(scene, start_object);
    EXPECT_GE(gap, 0.0) << "start object above a table";
    EXPECT_LE(gap, 0.05) << "start object held just above the table";

    // Goal: the sampler's own search finds collision-free configurations, whatever its seed.
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      const Result<std::vector<Eigen::VectorXd>> goals =
          robot->sampler->goalConfigurations(world, scene.goal * scene.held.grasp.inverse(), scene.start, seed);
      EXPECT_TRUE(goals.ok()) << "goal search seed " << seed << ": " << goals.status().toString();
    }

    // Goal orientation and support by activity.
    if (scene.activity == Activity::kPour) {
      EXPECT_GT(tiltDegrees(scene.goal), 60.0) << "pouring tilts the container";
      const Eigen::Vector3d mouth =
          scene.goal * Eigen::Vector3d(0, 0, scene.held.shape.verticalHalfExtent(Eigen::Matrix3d::Identity()));
      const bool over_vessel = std::any_of(scene.objects.begin(), scene.objects.end(), [&](const SceneObject& o) {
        return !o.is_table && over(o, mouth) && mouth.z() > topOf(o);
      });
      EXPECT_TRUE(over_vessel) << "the container's mouth is above the target vessel";
    } else {
      EXPECT_LT(tiltDegrees(scene.goal), 1.0) << "the object arrives upright";
    }
    if (scene.activity == Activity::kPickPlace) {
      const double goal_gap = gapAboveTable(scene, scene.goal);
      EXPECT_GE(goal_gap, 0.0);
      EXPECT_LE(goal_gap, 0.05) << "placed just above a table";
    }
    if (scene.activity == Activity::kInsert) {
      const double bottom = scene.goal.translation().z() - scene.held.shape.verticalHalfExtent(scene.goal.linear());
      const bool above_opening = std::any_of(scene.objects.begin(), scene.objects.end(), [&](const SceneObject& o) {
        return !o.is_table && over(o, scene.goal.translation()) && bottom >= topOf(o) && bottom <= topOf(o) + 0.05;
      });
      EXPECT_TRUE(above_opening) << "the object waits just above the receptacle's opening";
    }
  }
}

struct SuiteSummary {
  int tasks = 0;
  std::set<std::string> ids, environments, types;
  std::map<std::string, std::set<std::string>> types_by_environment, environments_by_type;
  std::set<TaskCategory> categories;
  std::set<Activity> activities;
};

SuiteSummary summarise(const std::string& setting, std::set<std::string>* scene_types) {
  SuiteSummary summary;
  for (const fs::path& file : taskFiles()) {
    if (file.parent_path().filename() != setting || isFixture(file)) continue;
    Result<Scene> scene = loadSceneFile(file.string());
    if (!scene.ok()) continue;  // reported by EveryTaskIsValidForItsRobot
    ++summary.tasks;
    summary.ids.insert(scene->id);
    summary.environments.insert(scene->environment);
    summary.types.insert(scene->held.type);
    summary.types_by_environment[scene->environment].insert(scene->held.type);
    summary.environments_by_type[scene->held.type].insert(scene->environment);
    summary.categories.insert(scene->category);
    summary.activities.insert(scene->activity);
    scene_types->insert(scene->held.type);
    for (const SceneObject& object : scene->objects) scene_types->insert(object.type);
  }
  return summary;
}

void expectSplits(const SuiteSummary& suite) {
  EXPECT_GE(suite.environments.size(), 3u);
  // Same environment + new object: every environment holds tasks with several objects.
  for (const auto& entry : suite.types_by_environment) EXPECT_GE(entry.second.size(), 3u) << entry.first;
  // New environment + same object: most objects appear in two environments or more.
  int shared = 0;
  for (const auto& entry : suite.environments_by_type) shared += entry.second.size() >= 2;
  EXPECT_GE(shared, 5);
  EXPECT_EQ(suite.categories.size(), 3u) << "manipulation-, environment- and human-centric";
}

TEST(TaskFiles, SuitesHaveThePapersSizesTagsAndSplits) {
  std::set<std::string> types;
  const SuiteSummary grocery = summarise("grocery", &types);
  const SuiteSummary household = summarise("household", &types);
  EXPECT_EQ(grocery.tasks, 16);
  EXPECT_EQ(household.tasks, 35);
  EXPECT_EQ(grocery.ids.size(), 16u) << "unique ids";
  EXPECT_EQ(household.ids.size(), 35u);
  expectSplits(grocery);
  expectSplits(household);
  EXPECT_EQ(household.activities.size(), 3u) << "pick_place, pour and insert";
  EXPECT_TRUE(grocery.activities.count(Activity::kPickPlace));
  for (const std::string object :
       {"cup", "bowl", "bottle", "pen", "cereal_box", "flower_vase", "tomatoes", "egg_carton", "heavy_metal_box",
        "glass_table", "laptop", "knife", "hot_coffee", "bowl_of_water", "human"}) {
    EXPECT_TRUE(types.count(object)) << "the paper's object '" << object << "' appears in no task";
  }
}

/// Paths sampled in a fixture: some carry the object over `obstacle`, some never do.
void expectPathsOverAndAround(const std::string& file, const std::string& obstacle) {
  SCOPED_TRACE(file);
  Result<Scene> scene = loadSceneFile((kRepo / file).string());
  ASSERT_TRUE(scene.ok()) << scene.status().toString();
  Robot* robot = robotFor(scene->robot);
  ASSERT_NE(robot, nullptr);
  const SceneObject* target = scene->findObject(obstacle);
  ASSERT_NE(target, nullptr);
  SampleRequest request;
  request.count = 30;
  request.seed = 3;
  request.time_budget = 120.0;
  const SampleResult result = robot->sampler->sample(scene.value(), request);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  int over_it = 0;
  for (const Trajectory& trajectory : result.trajectories) {
    over_it += std::any_of(trajectory.waypoints.begin(), trajectory.waypoints.end(),
                           [&](const Waypoint& w) { return over(*target, w.object.translation()); });
  }
  testing::Test::RecordProperty("paths_over_" + obstacle, over_it);
  EXPECT_GE(over_it, 3) << "of " << result.trajectories.size() << " sampled paths, few pass over " << obstacle;
  EXPECT_GE(static_cast<int>(result.trajectories.size()) - over_it, 3) << "few paths avoid " << obstacle;
}

TEST(TaskFiles, GroceryFixtureAdmitsPathsOverAndAroundTheLaptop) {
  expectPathsOverAndAround("tasks/grocery/fixture_checkout.yaml", "laptop");
}

TEST(TaskFiles, KitchenFixtureAdmitsPathsOverAndAroundTheMixingBowl) {
  expectPathsOverAndAround("tasks/household/fixture_kitchen.yaml", "mixing_bowl");
}

}  // namespace
}  // namespace coactive
