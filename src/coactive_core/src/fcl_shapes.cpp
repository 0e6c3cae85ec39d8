#include "coactive_core/fcl_shapes.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

namespace coactive {

std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape& shape) {
  switch (shape.type) {
    case Shape::Type::kBox:
      return std::make_shared<fcl::Boxd>(shape.dimensions.x(), shape.dimensions.y(), shape.dimensions.z());
    case Shape::Type::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.dimensions.x(), shape.dimensions.y());
    case Shape::Type::kSphere:
      return std::make_shared<fcl::Sphered>(shape.dimensions.x());
  }
  return nullptr;
}

}  // namespace coactive
