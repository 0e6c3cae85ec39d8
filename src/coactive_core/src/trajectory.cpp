#include "coactive_core/trajectory.h"

namespace coactive {

double jointPathLength(const Trajectory& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.waypoints.size(); ++i) {
    length += (trajectory.waypoints[i].positions - trajectory.waypoints[i - 1].positions).norm();
  }
  return length;
}

double objectPathLength(const Trajectory& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.waypoints.size(); ++i) {
    length += (trajectory.waypoints[i].object.translation() - trajectory.waypoints[i - 1].object.translation()).norm();
  }
  return length;
}

}  // namespace coactive
