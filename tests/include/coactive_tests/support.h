#pragma once
// Shared helpers of the rostest clients: task files, deterministic candidate trajectories that need no planner,
// service names, and reading the learner's store directory.

#include <coactive_msgs/Trajectory.h>
#include <ros/ros.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/trajectory.h"

namespace coactive {
namespace test_support {

/// Loads a task file; aborts the test program with the loader's message if it cannot.
Scene loadTask(const std::string& path);

/// `count` distinct annotated trajectories for `scene`: `waypoints` waypoints 0.1 s apart, starting exactly at
/// scene.start, the held object carried from beside the goal to the goal with seeded lift, detour, tilt and
/// bobbing. Plausible but not kinematically exact (the learner needs no robot model). Deterministic for a seed.
std::vector<Trajectory> syntheticCandidates(const Scene& scene, int count, std::uint64_t seed, int waypoints = 30);

/// "/coactive_learner/<service>".
std::string learnerService(const char* service);

/// Waits up to `seconds` for a service; false if it did not appear.
bool waitForService(const std::string& name, double seconds);

/// Waits up to `seconds` for every service of learner_node (it advertises them one after the other, so a call right
/// after the first appeared can fail in transport); false if one did not appear.
bool waitForLearner(double seconds);

/// Deletes a store directory the .test file made under /tmp (name "/tmp/coactive_*_store_*"); others are kept.
void removeTemporaryStore(const std::string& dir);

/// Removes the running learner_node's store (its ~store_dir parameter) when it is a temporary one; call it after a
/// test passed, so that a failing test leaves its store for inspection.
void removeLearnerStore();

/// Every regular file below `dir` (relative path -> bytes).
std::map<std::string, std::string> readTree(const std::string& dir);

}  // namespace test_support
}  // namespace coactive
