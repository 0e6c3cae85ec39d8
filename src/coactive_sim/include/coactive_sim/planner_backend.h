#pragma once
// Binds the simulated users' waypoint corrections and the candidate sampling to the planner core
// (coactive_planner's Planner): one Planner per robot of the task suites. ROS-free.
// Thread safety: a PlannerPool is immutable after load(); its planners and correctors may be used concurrently.

#include <map>
#include <memory>
#include <string>

#include "coactive_planner/planner.h"
#include "coactive_planner/robot_model.h"
#include "coactive_sim/correction.h"
#include "coactive_sim/evaluation.h"
#include "coactive_sim/expert.h"
#include "coactive_sim/task_suite.h"

namespace coactive {
namespace sim {

/// A corrector that asks `planner` to deform the trajectory through the request's targets (Planner::correct) in
/// `scene`. Both must outlive the corrector.
WaypointCorrector plannerCorrector(const Planner& planner, const Scene& scene);

/// The planners of the robots named in config/robots.yaml, built on demand from their URDFs.
class PlannerPool {
 public:
  /// Builds a RobotModel and a Planner for every robot in `specs`; the status names the robot that fails.
  static Result<std::shared_ptr<const PlannerPool>> load(const std::map<std::string, RobotSpec>& specs,
                                                         const PlannerSettings& settings = {});

  /// nullptr when `robot` is unknown.
  const Planner* planner(const std::string& robot) const;
  /// FNV-1a of the robot's URDF text (part of the candidate cache key); 0 when unknown.
  std::uint64_t urdfHash(const std::string& robot) const;
  /// The robot's joint limits by name (empty when unknown).
  JointLimitTable limits(const std::string& robot) const;

 private:
  struct Entry {
    std::shared_ptr<Planner> planner;
    std::uint64_t urdf_hash = 0;
    JointLimitTable limits;
  };
  std::map<std::string, Entry> entries_;
};

/// Loads the tasks of `suite_dir`, reads each one's cached candidates from `cache_dir` (refusing stale ones) and
/// makes the EvalTasks, featurised and scored with the robot's joint limits from `pool`.
Result<std::vector<EvalTask>> loadEvalSuite(const std::string& suite_dir, const std::string& cache_dir,
                                            const PlannerPool& pool, const EvalSettings& settings);

/// Zero-G / interactive corrections through `pool`'s planners (which must outlive the backend).
CorrectionBackend plannerBackend(const PlannerPool& pool);

}  // namespace sim
}  // namespace coactive
