#pragma once
// Task suites for the evaluation: the task files of one setting (tasks/grocery, tasks/household), their tags for
// the generalisation splits, and which robot model plans for them. ROS-free.
// Thread safety: plain data and pure functions.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_planner/robot_model.h"

namespace coactive {
namespace sim {

/// The URDF chain a task's robot plans with (config/robots.yaml).
struct RobotSpec {
  std::string name;       ///< Scene::robot, e.g. "baxter"
  std::string urdf;       ///< absolute path
  std::string base_link;  ///< must equal the task files' frame_id
  std::string tip_link;
  std::string limits;  ///< absolute path of the robot's config file (loadRobotConfig); empty: the defaults
  /// The model options the config file gives (limits, arm links, joints outside the chain).
  Result<RobotModelOptions> modelOptions() const;
};

/// Reads robot specs; relative URDF paths are resolved against `repo_root`. Errors name the file and key.
Result<std::map<std::string, RobotSpec>> loadRobotSpecs(const std::string& path, const std::string& repo_root);

struct TaskInfo {
  std::string path;     ///< task file
  std::string setting;  ///< "grocery" or "household" (the suite directory's name)
  std::string name;     ///< file name without .yaml, e.g. "g03_knife_checkout_a"
  Scene scene;
  std::string environment;         ///< Scene::environment
  std::string object;              ///< held_object.type (its name when the type is empty), the split tag
  std::uint64_t content_hash = 0;  ///< FNV-1a of the task file's bytes (the candidate cache key uses it)
};

/// Every *.yaml in `dir` except the planner fixtures (fixture_*.yaml; tasks/README.md), sorted by file name; the
/// setting is the directory's last component. The status names the first file that does not load. An empty or
/// missing directory is kInvalidArgument.
Result<std::vector<TaskInfo>> loadTaskSuite(const std::string& dir);

/// The three generalisation splits of the paper's Fig. 7.
enum class Split { kSameEnvNewObject = 0, kNewEnvSameObject, kNewEnvNewObject };
constexpr int kNumSplits = 3;
const char* splitName(Split split);  ///< "same_env_new_object", ...

/// Indices of the tasks a pre-trained learner trains on before task `test` under `split` (never `test` itself):
/// same environment and another object; another environment and the same object; or both different.
std::vector<int> trainingTasks(const std::vector<TaskInfo>& tasks, int test, Split split);

/// FNV-1a 64-bit hash of `bytes`.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t seed = 1469598103934665603ull);

}  // namespace sim
}  // namespace coactive
