#pragma once
// FCL geometry of a scene or robot primitive (ROS-free), the one shape factory of the stack: the planner's
// CollisionWorld, the learner's distances and the sampler benchmark's reference checker use it.

#include <fcl/geometry/collision_geometry.h>

#include <memory>

#include "coactive_core/scene.h"

namespace coactive {

/// A box, cylinder (radius, length along z) or sphere of `shape`'s dimensions, centred on its origin.
std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape& shape);

}  // namespace coactive
