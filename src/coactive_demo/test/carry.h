#pragma once
// A test trajectory for the demo's tests: a straight carry of the test scene's cup of water (coactive_core/testing.h's
// makeScene) beside the laptop, upright or tilted by `tilt` rad about x in the middle third.

#include <string>

#include "coactive_core/testing.h"

namespace coactive {
namespace demo {

inline Trajectory carry(const std::string& id, double tilt) {
  Trajectory t = testing::makeTrajectory(id, 12, 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    Waypoint& w = t.waypoints[i];
    const double s = static_cast<double>(i) / 11.0;
    w.object.translation() = Eigen::Vector3d(0.3, 0.3 - 0.6 * s, 0.1);  // clear of the laptop
    w.object.linear() = Eigen::AngleAxisd((i >= 4 && i <= 7) ? tilt : 0.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    w.tool = w.object * Eigen::Translation3d(0.0, 0.0, -0.08);
  }
  return t;
}

}  // namespace demo
}  // namespace coactive
