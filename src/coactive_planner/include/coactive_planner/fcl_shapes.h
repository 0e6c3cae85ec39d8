#pragma once
// FCL geometry of a scene or robot primitive (ROS-free; used by CollisionWorld and the sampler benchmark's
// reference checker).

#include <fcl/geometry/collision_geometry.h>

#include <memory>

#include "coactive_planner/scene.h"

namespace coactive {

/// A box, cylinder (radius, length along z) or sphere of `shape`'s dimensions, centred on its origin.
std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape& shape);

}  // namespace coactive
