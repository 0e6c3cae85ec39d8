#include "coactive_sim/task_suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coactive_core/scene_yaml.h"

namespace coactive {
namespace sim {
namespace fs = std::filesystem;

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

const char* splitName(Split split) {
  switch (split) {
    case Split::kSameEnvNewObject:
      return "same_env_new_object";
    case Split::kNewEnvSameObject:
      return "new_env_same_object";
    case Split::kNewEnvNewObject:
      return "new_env_new_object";
  }
  return "unknown";
}

Result<std::map<std::string, RobotSpec>> loadRobotSpecs(const std::string& path, const std::string& repo_root) {
  auto error = [&](const std::string& what) { return Status::error(StatusCode::kInvalidArgument, path + ": " + what); };
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return error(e.what());
  }
  if (!root["robots"] || !root["robots"].IsMap()) return error("key 'robots' must be a map of robot name to spec");
  std::map<std::string, RobotSpec> specs;
  for (const auto& entry : root["robots"]) {
    RobotSpec spec;
    spec.name = entry.first.as<std::string>();
    for (const char* key : {"urdf", "base_link", "tip_link"}) {
      const YAML::Node value = entry.second[key];
      if (!value || !value.IsScalar() || value.as<std::string>().empty()) {
        return error("robots." + spec.name + "." + key + " must be a non-empty string");
      }
    }
    spec.urdf = entry.second["urdf"].as<std::string>();
    if (!fs::path(spec.urdf).is_absolute()) spec.urdf = (fs::path(repo_root) / spec.urdf).lexically_normal().string();
    spec.base_link = entry.second["base_link"].as<std::string>();
    spec.tip_link = entry.second["tip_link"].as<std::string>();
    if (const YAML::Node limits = entry.second["config"]) {
      if (!limits.IsScalar() || limits.as<std::string>().empty()) {
        return error("robots." + spec.name + ".config must be a non-empty string");
      }
      spec.limits = limits.as<std::string>();
      if (!fs::path(spec.limits).is_absolute()) {
        spec.limits = (fs::path(repo_root) / spec.limits).lexically_normal().string();
      }
    }
    specs[spec.name] = spec;
  }
  return specs;
}

Result<RobotModelOptions> RobotSpec::modelOptions() const {
  RobotModelOptions options;
  if (!limits.empty()) {
    const Status status = loadRobotConfig(limits, &options);
    if (!status.ok()) return status;
  }
  return options;
}

Result<std::vector<TaskInfo>> loadTaskSuite(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return Status::error(StatusCode::kInvalidArgument, "task directory " + dir + " does not exist");
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string stem = entry.path().stem().string();
    if (entry.is_regular_file() && entry.path().extension() == ".yaml" && stem.rfind("fixture_", 0) != 0) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) return Status::error(StatusCode::kInvalidArgument, "no task files (*.yaml) in " + dir);
  const std::string setting = fs::path(dir).lexically_normal().filename().empty()
                                  ? fs::path(dir).lexically_normal().parent_path().filename().string()
                                  : fs::path(dir).lexically_normal().filename().string();
  std::vector<TaskInfo> tasks;
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    Result<Scene> scene = parseSceneYaml(bytes.str(), file.string());
    if (!scene.ok()) return scene.status();
    TaskInfo task;
    task.path = file.string();
    task.setting = setting;
    task.name = file.stem().string();
    task.scene = std::move(scene).value();
    task.environment = task.scene.environment;
    task.object = task.scene.held.type.empty() ? task.scene.held.name : task.scene.held.type;
    task.content_hash = fnv1a(bytes.str());
    tasks.push_back(std::move(task));
  }
  return tasks;
}

std::vector<int> trainingTasks(const std::vector<TaskInfo>& tasks, int test, Split split) {
  std::vector<int> train;
  const TaskInfo& t = tasks.at(test);
  for (int i = 0; i < static_cast<int>(tasks.size()); ++i) {
    if (i == test) continue;
    const bool same_env = tasks[i].environment == t.environment;
    const bool same_object = tasks[i].object == t.object;
    const bool keep = (split == Split::kSameEnvNewObject && same_env && !same_object) ||
                      (split == Split::kNewEnvSameObject && !same_env && same_object) ||
                      (split == Split::kNewEnvNewObject && !same_env && !same_object);
    if (keep) train.push_back(i);
  }
  return train;
}

}  // namespace sim
}  // namespace coactive
