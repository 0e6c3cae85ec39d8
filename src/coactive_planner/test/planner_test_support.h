#pragma once
// Shared helpers of the planner core gtests: model and fixture paths, small scene builders, tilt measures.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/planner.h"
#include "coactive_planner/robot_model.h"

namespace coactive {
namespace test {

inline std::string repoPath(const std::string& relative) { return std::string(COACTIVE_REPO_DIR) + "/" + relative; }
inline std::string referencePath(const std::string& relative) {
  return std::string(COACTIVE_REFERENCE_DIR) + "/" + relative;
}
inline std::string fixturePath(const std::string& name) {
  return std::string(COACTIVE_PLANNER_TEST_DIR) + "/fixtures/" + name;
}

/// Our Baxter model's right arm (urdf/baxter.urdf).
inline RobotModel baxter() {
  Result<RobotModel> model = RobotModel::fromUrdfFile(repoPath("urdf/baxter.urdf"), "base", "right_gripper");
  if (!model.ok()) throw std::runtime_error(model.status().toString());
  return model.value();
}

/// Rethink's reference Baxter description; its torso and pedestal meshes (package://baxter_description, not in
/// this repository) are dropped with a warning.
inline RobotModel referenceBaxter() {
  RobotModelOptions options;
  options.drop_unloadable_meshes = true;
  Result<RobotModel> model = RobotModel::fromUrdfFile(referencePath("baxter.urdf"), "base", "right_gripper", options);
  if (!model.ok()) throw std::runtime_error(model.status().toString());
  return model.value();
}

inline Scene loadScene(const std::string& path) {
  Result<Scene> scene = loadSceneFile(path);
  if (!scene.ok()) throw std::runtime_error(scene.status().toString());
  return scene.value();
}

/// The grocery checkout used by the sampler tests (Baxter, a cup of water, eleven objects).
inline Scene checkoutScene() { return loadScene(fixturePath("baxter_checkout.yaml")); }

inline Planner makePlanner(const RobotModel& model, const PlannerSettings& settings = {}) {
  Result<Planner> planner = Planner::create(model, settings);
  if (!planner.ok()) throw std::runtime_error(planner.status().toString());
  return planner.value();
}

/// Angle (rad) between the held object's z axis and the world vertical.
inline double tiltFromVertical(const Eigen::Isometry3d& object) {
  return std::acos(std::clamp(object.linear().col(2).z(), -1.0, 1.0));
}

inline double maxTilt(const Trajectory& trajectory) {
  double tilt = 0.0;
  for (const Waypoint& waypoint : trajectory.waypoints) tilt = std::max(tilt, tiltFromVertical(waypoint.object));
  return tilt;
}

inline double degrees(double deg) { return deg * M_PI / 180.0; }

}  // namespace test
}  // namespace coactive
