#pragma once
// The exact index map of the 271 trajectory features phi = [phi_O (196), phi_E (75)] (SPEC section 4).
//
// phi_O, object-object interactions, indices [0, 196):
//   index = (p * 7 + q) * 4 + e
//   p  attribute of the scene object o_k        (heavy 0, fragile 1, sharp 2, hot 3, liquid 4, electronic 5, human 6)
//   q  attribute of the held object             (same order)
//   e  edge feature: 0 proximity x, 1 proximity y, 2 proximity z, 3 below
//   Block (p, q) = (1/N) sum over edges (j, k) of l_k^p * l_obj^q * phi_oo(j, k): p and q run over the M = 7
//   attributes, l_k^p in {0, 1} says whether o_k has attribute p and l_obj^q whether the held object has q, and
//   phi_oo(j, k) = [proximity x, proximity y, proximity z, below] is the edge's 4-vector, stored contiguously in
//   the block. So 7 x 7 blocks of 4 = 196 (NIPS 2013's w_pq in R^4 per attribute pair); the {0, 1} is the range of
//   the indicators, not of p and q. An object with two attributes adds its edges to two blocks, a held object
//   with two attributes likewise; objects or held objects without attributes add nothing.
//   Example: a liquid held over an electronic object sets index (5 * 7 + 4) * 4 + 3 = 159.
//
// phi_robot, indices [196, 223): 196 + 9 * t + i for third t in {0, 1, 2} and
//   i: 0 wrist max r, 1 wrist max theta, 2 wrist max z, 3 elbow min r, 4 elbow min theta, 5 elbow min z,
//      6 elbow z where the wrist r is largest, 7 elbow z where the wrist theta is largest,
//      8 elbow z where the wrist z is largest (cylindrical coordinates about the vertical through the shoulder).
//
// phi_obj, indices [223, 251): 223 + 9 * t + i for third t and
//   i: 0 cosine of the largest deviation of the held object's axis from its goal axis,
//      1/2 x(t) low/high band power, 3/4 y(t), 5/6 z(t), 7/8 deviation angle;
//   index 250: cosine of the largest deviation over the whole trajectory.
//
// phi_obj_env, indices [251, 271): 251 + 4 * t + i for third t and
//   i: 0 min vertical distance to the surface below, 1 min horizontal distance to surrounding objects,
//      2 min distance to the table, 3 min distance to the goal;
//   263 mean horizontal distance, 264 mean vertical distance (over all waypoints);
//   265 + 2 * t + b: spectrogram of the vertical distance, time window t (the thirds), band b (0 low, 1 high).

#include <array>
#include <cstddef>

#include "coactive_core/scene.h"

namespace coactive {

/// The four feature groups, in the order of the feature vector and of coactive_msgs/FeatureBreakdown.
enum class FeatureGroup : int { kObjectObject = 0, kRobot = 1, kObject = 2, kObjectEnv = 3 };
constexpr int kNumFeatureGroups = 4;

constexpr int kEdgeFeatures = 4;
constexpr int kObjectObjectDim = kEdgeFeatures * kNumAttributes * kNumAttributes;  // 196
constexpr int kRobotDim = 27;
constexpr int kObjectDim = 28;
constexpr int kObjectEnvDim = 20;
constexpr int kEnvironmentDim = kRobotDim + kObjectDim + kObjectEnvDim;  // 75, the length of w_E
constexpr int kFeatureDim = kObjectObjectDim + kEnvironmentDim;          // 271

constexpr int kObjectObjectOffset = 0;
constexpr int kRobotOffset = kObjectObjectOffset + kObjectObjectDim;  // 196
constexpr int kObjectOffset = kRobotOffset + kRobotDim;               // 223
constexpr int kObjectEnvOffset = kObjectOffset + kObjectDim;          // 251
static_assert(kObjectEnvOffset + kObjectEnvDim == kFeatureDim, "feature groups must tile the vector");

/// Edge features of one (waypoint, object) edge of the phi_O graph.
enum class EdgeFeature : int { kProximityX = 0, kProximityY = 1, kProximityZ = 2, kBelow = 3 };

/// Index of phi_O block (object attribute p, held attribute q), edge feature e.
constexpr int objectObjectIndex(Attribute object_attribute, Attribute held_attribute, EdgeFeature e) {
  return kObjectObjectOffset +
         (static_cast<int>(object_attribute) * kNumAttributes + static_cast<int>(held_attribute)) * kEdgeFeatures +
         static_cast<int>(e);
}

/// Per-third phi_robot terms.
enum class RobotFeature : int {
  kWristMaxR = 0,
  kWristMaxTheta,
  kWristMaxZ,
  kElbowMinR,
  kElbowMinTheta,
  kElbowMinZ,
  kElbowZAtWristMaxR,
  kElbowZAtWristMaxTheta,
  kElbowZAtWristMaxZ
};
constexpr int robotIndex(int third, RobotFeature f) { return kRobotOffset + 9 * third + static_cast<int>(f); }

/// Per-third phi_obj terms; bands are 0 low, 1 high.
enum class ObjectSignal : int { kX = 0, kY = 1, kZ = 2, kAngle = 3 };
constexpr int objectCosineIndex(int third) { return kObjectOffset + 9 * third; }
constexpr int objectPowerIndex(int third, ObjectSignal s, int band) {
  return kObjectOffset + 9 * third + 1 + 2 * static_cast<int>(s) + band;
}
constexpr int kObjectCosineOverallIndex = kObjectOffset + 27;  // 250

/// Per-third phi_obj_env distances.
enum class EnvDistance : int { kVertical = 0, kHorizontal = 1, kTable = 2, kGoal = 3 };
constexpr int objectEnvIndex(int third, EnvDistance d) { return kObjectEnvOffset + 4 * third + static_cast<int>(d); }
constexpr int kMeanHorizontalIndex = kObjectEnvOffset + 12;  // 263
constexpr int kMeanVerticalIndex = kObjectEnvOffset + 13;    // 264
constexpr int spectrogramIndex(int window, int band) { return kObjectEnvOffset + 14 + 2 * window + band; }

/// First index and length of a group in the feature vector.
struct FeatureRange {
  int offset;
  int size;
};
constexpr FeatureRange featureRange(FeatureGroup group) {
  switch (group) {
    case FeatureGroup::kObjectObject:
      return {kObjectObjectOffset, kObjectObjectDim};
    case FeatureGroup::kRobot:
      return {kRobotOffset, kRobotDim};
    case FeatureGroup::kObject:
      return {kObjectOffset, kObjectDim};
    case FeatureGroup::kObjectEnv:
      return {kObjectEnvOffset, kObjectEnvDim};
  }
  return {0, 0};
}

/// "object_object", "robot", "object", "object_env" (the FeatureBreakdown field names).
const char* featureGroupName(FeatureGroup group);

/// Which groups are switched on; a switched-off group contributes zeros (the dimension never changes).
struct FeatureGroupMask {
  bool object_object = true;
  bool robot = true;
  bool object = true;
  bool object_env = true;

  bool enabled(FeatureGroup group) const;
  static FeatureGroupMask all() { return {}; }
  static FeatureGroupMask only(FeatureGroup group);
};

}  // namespace coactive
