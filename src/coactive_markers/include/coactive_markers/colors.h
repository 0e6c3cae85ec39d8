#pragma once
// Colour tables of the marker display. ROS-free.
//
// Legend (also in the package README):
//   trajectory paths     rank 1 red (1, 0, 0), rank 2 green (0, 1, 0), rank 3 blue (0, 0, 1)
//   correction           corrected path magenta, old waypoint red, new waypoint green; while dragging, the live
//                        deformation cyan
//   scene objects        coloured by their most safety-relevant attribute, in this priority:
//                        human skin (0.95, 0.76, 0.62), sharp steel (0.72, 0.74, 0.80), hot orange (1.0, 0.5, 0.0),
//                        liquid sky (0.35, 0.75, 1.0), electronic teal (0.05, 0.55, 0.5),
//                        fragile yellow (1.0, 0.9, 0.25), heavy purple (0.45, 0.3, 0.6);
//                        tables wood (0.55, 0.42, 0.28); objects without attributes grey (0.6, 0.6, 0.6)
//   held object          the same attribute colours, drawn at the start and (translucent) at the goal
// No scene colour is a saturated red, green or blue, so the three paths stay distinguishable (and countable in a
// screenshot: see tests/).

#include <array>

#include "coactive_core/scene.h"

namespace coactive {
namespace markers {

struct Rgba {
  float r = 0.f;
  float g = 0.f;
  float b = 0.f;
  float a = 1.f;
};

/// Path colour of rank 1, 2, 3 (red, green, blue); grey for any other rank.
Rgba rankColor(int rank);
/// Colour of one attribute.
Rgba attributeColor(Attribute attribute);
/// Attributes in the order that decides an object's colour (most safety-relevant first).
const std::array<Attribute, kNumAttributes>& attributeColorPriority();
/// Colour of a set of attributes: the first present in attributeColorPriority(), grey for none.
Rgba attributeSetColor(const AttributeSet& attributes);
/// Colour of a scene object: tables wood, people skin, otherwise attributeSetColor().
/// People are drawn see-through (alpha kHumanAlpha), so that what stands behind them in the camera's view stays
/// visible; they are tall (1.7 m) beside the counter and would hide much of the scene.
Rgba objectColor(const SceneObject& object);

constexpr Rgba kCorrectedPathColor{1.f, 0.f, 1.f, 1.f};
constexpr Rgba kPreviewPathColor{0.f, 0.85f, 0.85f, 1.f};  ///< cyan: the deformation a drag in progress would give
constexpr Rgba kOldWaypointColor{1.f, 0.f, 0.f, 1.f};
constexpr Rgba kNewWaypointColor{0.f, 1.f, 0.f, 1.f};
constexpr float kHumanAlpha = 0.35f;
constexpr Rgba kTableColor{0.55f, 0.42f, 0.28f, 1.f};
constexpr Rgba kPlainColor{0.6f, 0.6f, 0.6f, 1.f};

}  // namespace markers
}  // namespace coactive
