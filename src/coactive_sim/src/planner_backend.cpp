#include "coactive_sim/planner_backend.h"

#include <fstream>
#include <sstream>

#include "coactive_sim/candidate_cache.h"

namespace coactive {
namespace sim {

WaypointCorrector plannerCorrector(const Planner& planner, const Scene& scene) {
  const Planner* p = &planner;
  const Scene* s = &scene;
  return [p, s](const Trajectory& trajectory, const CorrectionRequest& request) -> Result<Trajectory> {
    CorrectResult result = p->correct(*s, trajectory, request);
    if (!result.status.ok()) return result.status;
    return std::move(result.correction.trajectory);
  };
}

Result<std::shared_ptr<const PlannerPool>> PlannerPool::load(const std::map<std::string, RobotSpec>& specs,
                                                             const PlannerSettings& settings) {
  auto pool = std::make_shared<PlannerPool>();
  for (const auto& [name, spec] : specs) {
    std::ifstream in(spec.urdf);
    if (!in) return Status::error(StatusCode::kInvalidArgument, "robot " + name + ": cannot read " + spec.urdf);
    std::ostringstream text;
    text << in.rdbuf();
    Result<RobotModelOptions> options = spec.modelOptions();
    if (!options.ok()) return Status::error(options.status().code, "robot " + name + ": " + options.status().message);
    Result<RobotModel> model = RobotModel::fromUrdf(text.str(), spec.base_link, spec.tip_link, options.value());
    if (!model.ok()) return Status::error(model.status().code, "robot " + name + ": " + model.status().message);
    // The cache key's robot hash covers what shapes the candidates: the URDF and the limits the timing uses.
    if (!spec.limits.empty()) {
      std::ifstream limits(spec.limits);
      text << "\n# limits\n" << limits.rdbuf();
    }
    Result<Planner> planner = Planner::create(model.value(), settings);
    if (!planner.ok()) return Status::error(planner.status().code, "robot " + name + ": " + planner.status().message);
    Entry entry;
    entry.planner = std::make_shared<Planner>(std::move(planner).value());
    entry.urdf_hash = fnv1a(text.str());
    entry.limits = jointLimitTable(model.value());
    pool->entries_[name] = std::move(entry);
  }
  return std::shared_ptr<const PlannerPool>(std::move(pool));
}

const Planner* PlannerPool::planner(const std::string& robot) const {
  const auto it = entries_.find(robot);
  return it == entries_.end() ? nullptr : it->second.planner.get();
}

std::uint64_t PlannerPool::urdfHash(const std::string& robot) const {
  const auto it = entries_.find(robot);
  return it == entries_.end() ? 0 : it->second.urdf_hash;
}

JointLimitTable PlannerPool::limits(const std::string& robot) const {
  const auto it = entries_.find(robot);
  return it == entries_.end() ? JointLimitTable{} : it->second.limits;
}

Result<std::vector<EvalTask>> loadEvalSuite(const std::string& suite_dir, const std::string& cache_dir,
                                            const PlannerPool& pool, const EvalSettings& settings) {
  Result<std::vector<TaskInfo>> infos = loadTaskSuite(suite_dir);
  if (!infos.ok()) return infos.status();
  FeatureExtractor extractor;
  std::vector<EvalTask> tasks;
  for (TaskInfo& info : infos.value()) {
    if (pool.planner(info.scene.robot) == nullptr) {
      return Status::error(StatusCode::kInvalidArgument, info.path + ": no robot model for '" + info.scene.robot + "'");
    }
    const std::string path = cachePath(cache_dir, info);
    Result<CachedCandidates> cached = readCandidates(path);
    if (!cached.ok()) return cached.status();
    const std::string stale = staleReason(cached->key, info, pool.urdfHash(info.scene.robot));
    if (!stale.empty()) {
      return Status::error(StatusCode::kStoreError, path + ": stale candidates (" + stale + "); run `make candidates`");
    }
    const JointLimitTable limits = pool.limits(info.scene.robot);
    Result<EvalTask> task =
        makeEvalTask(std::move(info), std::move(cached.value().trajectories), limits, settings, extractor);
    if (!task.ok()) return task.status();
    tasks.push_back(std::move(task).value());
  }
  return tasks;
}

CorrectionBackend plannerBackend(const PlannerPool& pool) {
  const PlannerPool* p = &pool;
  CorrectionBackend backend;
  backend.corrector_for = [p](const EvalTask& task) -> WaypointCorrector {
    const Planner* planner = p->planner(task.info.scene.robot);
    return planner ? plannerCorrector(*planner, task.info.scene) : WaypointCorrector();
  };
  backend.make_extractor = []() { return std::make_unique<FeatureExtractor>(); };
  return backend;
}

}  // namespace sim
}  // namespace coactive
