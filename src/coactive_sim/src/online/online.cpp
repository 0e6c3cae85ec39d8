#include "coactive_sim/online.h"

#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/ResetWeights.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <coactive_msgs/SubmitFeedback.h>

#include <stdexcept>

#include "coactive_planner/conversions.h"
#include "coactive_planner/scene_yaml.h"
#include "coactive_sim/task_suite.h"

namespace coactive {
namespace sim {
namespace {

template <typename Service>
Status call(ros::NodeHandle& nh, const std::string& name, double wait_seconds, Service* srv) {
  if (!ros::service::waitForService(name, ros::Duration(wait_seconds))) {
    return Status::error(StatusCode::kInternalError, "service " + name + " is not available");
  }
  ros::ServiceClient client = nh.serviceClient<Service>(name);
  if (!client.call(*srv)) return Status::error(StatusCode::kInternalError, "call to " + name + " failed");
  return conversions::fromMsg(srv->response.status);
}

}  // namespace

Result<std::vector<Trajectory>> sampleThroughPlanner(ros::NodeHandle& nh, const ServiceNames& names, const Scene& scene,
                                                     const CandidateSpec& spec) {
  coactive_msgs::SampleTrajectories srv;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.count = static_cast<std::uint32_t>(spec.count);
  srv.request.seed = spec.seed;
  srv.request.time_budget = spec.time_budget;
  srv.request.num_waypoints = static_cast<std::uint32_t>(spec.num_waypoints);
  const std::string name = names.planner + "/sample_trajectories";
  const Status status = call(nh, name, names.wait_seconds, &srv);
  if (!status.ok()) return Status::error(status.code, name + ": " + status.message);
  std::vector<Trajectory> trajectories;
  for (const coactive_msgs::Trajectory& msg : srv.response.trajectories) {
    Result<Trajectory> t = conversions::trajectoryFromMsg(msg);
    if (!t.ok()) return Status::error(t.status().code, name + " returned a bad trajectory: " + t.status().message);
    trajectories.push_back(std::move(t).value());
  }
  return trajectories;
}

ServiceRanker::ServiceRanker(ros::NodeHandle nh, ServiceNames names, std::string profile)
    : nh_(std::move(nh)), names_(std::move(names)), profile_(std::move(profile)) {}

void ServiceRanker::score(const CandidateSet& candidates, Eigen::VectorXd* scores) const {
  coactive_msgs::RankTrajectories srv;
  srv.request.profile = profile_;
  srv.request.scene = conversions::toMsg(candidates.scene());
  for (const Trajectory& t : candidates.trajectories()) srv.request.trajectories.push_back(conversions::toMsg(t));
  ros::NodeHandle nh = nh_;
  const std::string name = names_.learner + "/rank";
  const Status status = call(nh, name, names_.wait_seconds, &srv);
  if (!status.ok()) throw std::runtime_error(name + ": " + status.toString());
  if (srv.response.scores.size() != candidates.size()) {
    throw std::runtime_error(name + " returned " + std::to_string(srv.response.scores.size()) + " scores for " +
                             std::to_string(candidates.size()) + " trajectories");
  }
  scores->resize(static_cast<Eigen::Index>(candidates.size()));
  for (std::size_t i = 0; i < candidates.size(); ++i) (*scores)[static_cast<Eigen::Index>(i)] = srv.response.scores[i];
  last_order_.assign(srv.response.order.begin(), srv.response.order.end());
  version_ = srv.response.weight_version;
}

Status ServiceRanker::update(const CandidateSet& candidates, const Preference& preference) {
  const int n = static_cast<int>(candidates.trajectories().size());
  if (preference.shown_index < 0 || preference.shown_index >= n || preference.better_index < 0 ||
      preference.better_index >= n) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the online mode sends re-rank feedback between candidates only (shown_index and "
                         "better_index must name candidates)");
  }
  coactive_msgs::SubmitFeedback srv;
  srv.request.profile = profile_;
  srv.request.scene = conversions::toMsg(candidates.scene());
  srv.request.shown = conversions::toMsg(candidates.trajectories()[preference.shown_index]);
  srv.request.better = conversions::toMsg(candidates.trajectories()[preference.better_index]);
  srv.request.type = coactive_msgs::SubmitFeedback::Request::RERANK;
  const std::string name = names_.learner + "/feedback";
  const Status status = call(nh_, name, names_.wait_seconds, &srv);
  if (status.ok()) version_ = srv.response.version;
  return status.ok() ? status : Status::error(status.code, name + ": " + status.message);
}

void ServiceRanker::reset() {
  coactive_msgs::ResetWeights srv;
  srv.request.profile = profile_;
  const std::string name = names_.learner + "/reset_weights";
  const Status status = call(nh_, name, names_.wait_seconds, &srv);
  if (status.code == StatusCode::kUnknownProfile) {
    version_ = 0;  // a profile that never learned ranks with zero weights already
    return;
  }
  if (!status.ok()) throw std::runtime_error(name + ": " + status.toString());
  version_ = srv.response.version;
}

Result<std::vector<CurveRow>> runOnline(ros::NodeHandle& nh, const ServiceNames& names,
                                        const std::vector<std::string>& task_paths, const CandidateSpec& spec,
                                        const JointLimitTable& limits, const EvalSettings& settings,
                                        const std::string& profile) {
  std::vector<CurveRow> rows;
  FeatureExtractor extractor;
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
    Result<std::vector<Trajectory>> candidates = sampleThroughPlanner(nh, names, info.scene, spec);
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
