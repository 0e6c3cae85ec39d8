#include "coactive_markers/colors.h"

namespace coactive {
namespace markers {

Rgba rankColor(int rank) {
  switch (rank) {
    case 1:
      return {1.f, 0.f, 0.f, 1.f};
    case 2:
      return {0.f, 1.f, 0.f, 1.f};
    case 3:
      return {0.f, 0.f, 1.f, 1.f};
    default:
      return {0.5f, 0.5f, 0.5f, 1.f};
  }
}

Rgba attributeColor(Attribute attribute) {
  switch (attribute) {
    case Attribute::kHeavy:
      return {0.45f, 0.3f, 0.6f, 1.f};
    case Attribute::kFragile:
      return {1.f, 0.9f, 0.25f, 1.f};
    case Attribute::kSharp:
      return {0.72f, 0.74f, 0.8f, 1.f};
    case Attribute::kHot:
      return {1.f, 0.5f, 0.f, 1.f};
    case Attribute::kLiquid:
      return {0.35f, 0.75f, 1.f, 1.f};
    case Attribute::kElectronic:
      return {0.05f, 0.55f, 0.5f, 1.f};
    case Attribute::kHuman:
      return {0.95f, 0.76f, 0.62f, 1.f};
  }
  return kPlainColor;
}

const std::array<Attribute, kNumAttributes>& attributeColorPriority() {
  static const std::array<Attribute, kNumAttributes> kPriority = {
      Attribute::kHuman,      Attribute::kSharp,   Attribute::kHot,  Attribute::kLiquid,
      Attribute::kElectronic, Attribute::kFragile, Attribute::kHeavy};
  return kPriority;
}

Rgba attributeSetColor(const AttributeSet& attributes) {
  for (Attribute a : attributeColorPriority()) {
    if (has(attributes, a)) return attributeColor(a);
  }
  return kPlainColor;
}

Rgba objectColor(const SceneObject& object) {
  if (object.is_human) {
    Rgba see_through = attributeColor(Attribute::kHuman);
    see_through.a = kHumanAlpha;
    return see_through;
  }
  if (object.is_table && object.attributes.none()) return kTableColor;
  return attributeSetColor(object.attributes);
}

}  // namespace markers
}  // namespace coactive
