#pragma once
// Small synthetic scenes and trajectories for gtests of the packages above the core (header-only, test use only):
// a cup of water carried over a laptop beside a cashier, on a three-joint arm.

#include <Eigen/Geometry>
#include <string>

#include "coactive_core/scene.h"
#include "coactive_core/trajectory.h"

namespace coactive {
namespace testing {

inline Scene makeScene() {
  Scene scene;
  scene.id = "test/cup_over_laptop";
  scene.frame_id = "base";
  scene.joint_names = {"j0", "j1", "j2"};
  scene.start = Eigen::Vector3d(0.0, -0.5, 1.0);
  scene.goal.translation() = Eigen::Vector3d(0.7, -0.3, 0.1);
  scene.held.name = "cup_of_water";
  scene.held.shape = Shape::cylinder(0.04, 0.1);
  scene.held.attributes.set(static_cast<int>(Attribute::kLiquid));
  scene.held.grasp.translation() = Eigen::Vector3d(0.0, 0.0, 0.08);
  SceneObject table;
  table.id = "counter";
  table.shape = Shape::box(1.0, 2.0, 0.05);
  table.pose.translation() = Eigen::Vector3d(0.8, 0.0, -0.2);
  table.is_table = true;
  SceneObject laptop;
  laptop.id = "laptop";
  laptop.shape = Shape::box(0.3, 0.2, 0.02);
  laptop.pose.translation() = Eigen::Vector3d(0.7, 0.0, -0.16);
  laptop.attributes.set(static_cast<int>(Attribute::kElectronic));
  SceneObject person;
  person.id = "cashier";
  person.shape = Shape::cylinder(0.2, 1.7);
  person.pose.translation() = Eigen::Vector3d(1.5, 0.0, 0.0);
  person.attributes.set(static_cast<int>(Attribute::kHuman));
  person.is_human = true;
  scene.objects = {table, laptop, person};
  return scene;
}

/// `n` waypoints 0.5 s apart; the object arcs from (0.4, 0.3, 0) to (0.7, -0.3, 0.1) at height `lift`.
inline Trajectory makeTrajectory(const std::string& id, std::size_t n, double lift) {
  Trajectory t;
  t.id = id;
  t.scene_id = "test/cup_over_laptop";
  t.generator = "test";
  t.joint_names = {"j0", "j1", "j2"};
  for (std::size_t i = 0; i < n; ++i) {
    const double s = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    Waypoint w;
    w.time = 0.5 * static_cast<double>(i);
    w.positions = Eigen::Vector3d(s, -0.5 + s * lift, 1.0 - s);
    w.object.translation() = Eigen::Vector3d(0.4 + 0.3 * s, 0.3 - 0.6 * s, 0.1 * s + lift * 4.0 * s * (1.0 - s));
    w.tool = w.object * Eigen::Translation3d(0.0, 0.0, -0.08);
    t.waypoints.push_back(w);
  }
  return t;
}

}  // namespace testing
}  // namespace coactive
