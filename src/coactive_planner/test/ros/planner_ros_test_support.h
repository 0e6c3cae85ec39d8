#pragma once
// Helpers of the planner_node rostests: service names, test parameters, the scene of ~scene_file.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/names.h"

namespace coactive {
namespace planner_test {

/// "/coactive_planner/<service>".
inline std::string serviceName(const std::string& service) {
  return std::string("/") + planner_names::kNodeName + "/" + service;
}

/// A private string parameter of the test node; a missing one is a test failure (and "").
inline std::string param(const std::string& key) {
  std::string value;
  if (!ros::param::get("~" + key, value)) ADD_FAILURE() << "test parameter ~" << key << " is not set";
  return value;
}

/// The task file named by ~scene_file, loaded; a failure to load is a test failure.
inline Result<Scene> sceneParam() {
  Result<Scene> scene = loadSceneFile(param("scene_file"));
  EXPECT_TRUE(scene.ok()) << scene.status().toString();
  return scene;
}

/// Waits up to 60 s for the service, then calls it; false when it does not exist or the call fails.
template <typename Service>
bool callService(const std::string& service, Service& srv) {
  const std::string full = serviceName(service);
  if (!ros::service::waitForService(full, ros::Duration(60.0))) return false;
  return ros::service::call(full, srv);
}

}  // namespace planner_test
}  // namespace coactive
