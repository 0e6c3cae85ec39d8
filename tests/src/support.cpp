#include "coactive_tests/support.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "coactive_core/scene_yaml.h"
#include "coactive_learner/names.h"

namespace coactive {
namespace test_support {

Scene loadTask(const std::string& path) {
  Result<Scene> scene = loadSceneFile(path);
  if (!scene.ok()) {
    ROS_FATAL("cannot load task %s: %s", path.c_str(), scene.status().toString().c_str());
    std::abort();
  }
  return scene.value();
}

std::vector<Trajectory> syntheticCandidates(const Scene& scene, int count, std::uint64_t seed, int waypoints) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d goal = scene.goal.translation();
  const Eigen::Vector3d start = goal + Eigen::Vector3d(-0.15, 0.45, 0.1);
  const Eigen::Vector3d shoulder = goal + Eigen::Vector3d(-0.6, 0.3, 0.35);
  const std::size_t dof = scene.joint_names.size();
  std::vector<Trajectory> out;
  for (int c = 0; c < count; ++c) {
    const double lift = 0.05 + 0.4 * unit(rng);
    const double detour = -0.3 + 0.6 * unit(rng);
    const double tilt = (c % 3 == 0) ? 1.2 * unit(rng) : 0.2 * unit(rng);
    const double bob = (c % 4 == 0) ? 0.05 * unit(rng) : 0.0;
    Eigen::VectorXd joint_amplitude(static_cast<Eigen::Index>(dof));
    for (std::size_t j = 0; j < dof; ++j) joint_amplitude[static_cast<Eigen::Index>(j)] = -0.4 + 0.8 * unit(rng);
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(goal - start).normalized();

    Trajectory t;
    t.id = "synthetic_" + std::to_string(seed) + "_" + std::to_string(c);
    t.scene_id = scene.id;
    t.generator = "test_synthetic";
    t.joint_names = scene.joint_names;
    for (int i = 0; i < waypoints; ++i) {
      const double u = static_cast<double>(i) / (waypoints - 1);
      const double arc = std::sin(M_PI * u);
      Waypoint w;
      w.time = 0.1 * i;
      w.positions = scene.start + joint_amplitude * (std::sin(M_PI * u) + u);
      Eigen::Vector3d p = (1.0 - u) * start + u * goal;
      p.z() += lift * arc + bob * std::sin(8 * M_PI * u);
      p += detour * arc * across;
      w.object = Eigen::Translation3d(p) * Eigen::AngleAxisd(tilt * arc, Eigen::Vector3d::UnitX());
      w.tool = w.object * Eigen::Translation3d(0, 0, 0.1);
      w.shoulder = shoulder;
      w.wrist = p + Eigen::Vector3d(0, 0, 0.15);
      w.elbow = 0.5 * (shoulder + w.wrist) + Eigen::Vector3d(0, 0, -0.2 + 0.1 * joint_amplitude[0]);
      t.waypoints.push_back(w);
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::string learnerService(const char* service) { return std::string("/") + learner_names::kNodeName + "/" + service; }

bool waitForService(const std::string& name, double seconds) {
  return ros::service::waitForService(name, ros::Duration(seconds));
}

bool waitForLearner(double seconds) {
  namespace n = learner_names;
  for (const char* service : {n::kRankService, n::kFeedbackService, n::kGetWeightsService, n::kSetWeightsService,
                              n::kResetWeightsService, n::kRollbackWeightsService, n::kGetKeptCorrectionsService}) {
    if (!waitForService(learnerService(service), seconds)) return false;
  }
  return true;
}

void removeTemporaryStore(const std::string& dir) {
  if (dir.rfind("/tmp/coactive_", 0) != 0 || dir.find("_store_") == std::string::npos) return;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

void removeLearnerStore() {
  std::string dir;
  if (ros::param::get(std::string("/") + learner_names::kNodeName + "/" + learner_names::kStoreDirParam, dir)) {
    removeTemporaryStore(dir);
  }
}

std::map<std::string, std::string> readTree(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    files[entry.path().lexically_relative(dir).string()] = bytes.str();
  }
  return files;
}

}  // namespace test_support
}  // namespace coactive
