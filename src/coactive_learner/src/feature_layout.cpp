#include "coactive_learner/feature_layout.h"

namespace coactive {

const char* featureGroupName(FeatureGroup group) {
  switch (group) {
    case FeatureGroup::kObjectObject:
      return "object_object";
    case FeatureGroup::kRobot:
      return "robot";
    case FeatureGroup::kObject:
      return "object";
    case FeatureGroup::kObjectEnv:
      return "object_env";
  }
  return "unknown";
}

bool FeatureGroupMask::enabled(FeatureGroup group) const {
  switch (group) {
    case FeatureGroup::kObjectObject:
      return object_object;
    case FeatureGroup::kRobot:
      return robot;
    case FeatureGroup::kObject:
      return object;
    case FeatureGroup::kObjectEnv:
      return object_env;
  }
  return false;
}

FeatureGroupMask FeatureGroupMask::only(FeatureGroup group) {
  FeatureGroupMask mask{false, false, false, false};
  switch (group) {
    case FeatureGroup::kObjectObject:
      mask.object_object = true;
      break;
    case FeatureGroup::kRobot:
      mask.robot = true;
      break;
    case FeatureGroup::kObject:
      mask.object = true;
      break;
    case FeatureGroup::kObjectEnv:
      mask.object_env = true;
      break;
  }
  return mask;
}

}  // namespace coactive
