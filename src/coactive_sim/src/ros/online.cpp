#include "coactive_sim/online.h"

#include <stdexcept>

#include "coactive_core/scene_yaml.h"
#include "coactive_sim/task_suite.h"

namespace coactive {
namespace sim {

Result<std::vector<Trajectory>> sampleThroughPlanner(RosServices& services, const Scene& scene,
                                                     const CandidateSpec& spec) {
  SamplingSettings settings;
  settings.count = static_cast<std::uint32_t>(spec.count);
  settings.seed = spec.seed;
  settings.time_budget = spec.time_budget;
  settings.num_waypoints = static_cast<std::uint32_t>(spec.num_waypoints);
  settings.accept_partial = false;
  return services.sampleTrajectories(scene, settings);
}

ServiceRanker::ServiceRanker(ros::NodeHandle nh, ServiceNames names, std::string profile)
    : services_(std::move(nh), std::move(names)), profile_(std::move(profile)) {}

void ServiceRanker::score(const CandidateSet& candidates, Eigen::VectorXd* scores) const {
  const Result<TrajectoryRanking> ranking =
      services_.rankTrajectories(profile_, candidates.scene(), candidates.trajectories());
  if (!ranking.ok()) throw std::runtime_error(ranking.status().toString());
  *scores =
      Eigen::Map<const Eigen::VectorXd>(ranking->scores.data(), static_cast<Eigen::Index>(ranking->scores.size()));
  last_order_.assign(ranking->order.begin(), ranking->order.end());
  version_ = ranking->weight_version;
}

Status ServiceRanker::update(const CandidateSet& candidates, const Preference& preference) {
  const int n = static_cast<int>(candidates.trajectories().size());
  if (preference.shown_index < 0 || preference.shown_index >= n || preference.better_index < 0 ||
      preference.better_index >= n) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the online mode sends re-rank feedback between candidates only (shown_index and "
                         "better_index must name candidates)");
  }
  const Result<std::uint64_t> version =
      services_.submitFeedback(profile_, candidates.scene(), candidates.trajectories()[preference.shown_index],
                               candidates.trajectories()[preference.better_index], FeedbackType::kRerank);
  if (!version.ok()) return version.status();
  version_ = version.value();
  return Status::success();
}

void ServiceRanker::reset() {
  const Result<std::uint64_t> version = services_.resetWeights(profile_);
  if (!version.ok() && version.status().code == StatusCode::kUnknownProfile) {
    version_ = 0;  // a profile that never learned ranks with zero weights already
    return;
  }
  if (!version.ok()) throw std::runtime_error(version.status().toString());
  version_ = version.value();
}

Result<std::vector<CurveRow>> runOnline(ros::NodeHandle& nh, const ServiceNames& names,
                                        const std::vector<std::string>& task_paths, const CandidateSpec& spec,
                                        const JointLimitTable& limits, const EvalSettings& settings,
                                        const std::string& profile) {
  std::vector<CurveRow> rows;
  FeatureExtractor extractor;
  RosServices services(nh, names);
  for (const std::string& path : task_paths) {
    Result<Scene> scene = loadSceneFile(path);
    if (!scene.ok()) return scene.status();
    TaskInfo info;
    info.path = path;
    const std::string::size_type slash = scene->id.find('/');
    info.setting = slash == std::string::npos ? "" : scene->id.substr(0, slash);
    info.name = slash == std::string::npos ? scene->id : scene->id.substr(slash + 1);
    info.scene = scene.value();
    info.environment = info.scene.environment;
    info.object = info.scene.held.type.empty() ? info.scene.held.name : info.scene.held.type;
    Result<std::vector<Trajectory>> candidates = sampleThroughPlanner(services, info.scene, spec);
    if (!candidates.ok()) return candidates.status();
    Result<EvalTask> task = makeEvalTask(info, std::move(candidates).value(), limits, settings, extractor);
    if (!task.ok()) return task.status();
    for (std::uint32_t seed : settings.seeds) {
      ServiceRanker ranker(nh, names, profile);
      ranker.reset();
      const SessionResult session = protocolSession(ranker, task.value(), settings, seed, "tpp");
      for (const RoundRecord& r : session.rounds) {
        CurveRow row;
        row.experiment = "online";
        row.setting = info.setting;
        row.ranker = "tpp";
        row.feedback = strategyName(settings.strategy);
        row.task = info.name;
        row.category = categoryName(info.scene.category);
        row.seed = seed;
        row.round = r.round;
        row.ndcg1 = r.ndcg1;
        row.ndcg3 = r.ndcg3;
        row.regret = r.regret;
        rows.push_back(row);
      }
    }
  }
  return rows;
}

}  // namespace sim
}  // namespace coactive
