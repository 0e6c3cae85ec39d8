#include "coactive_ros/service_client.h"

#include <coactive_msgs/GetKeptCorrections.h>
#include <coactive_msgs/ProposeTrajectories.h>
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/ResetWeights.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <coactive_msgs/SubmitFeedback.h>

#include "coactive_ros/conversions.h"
#include "coactive_ros/names.h"

namespace coactive {
namespace {

static_assert(coactive_msgs::SubmitFeedback::Request::RERANK == static_cast<int>(FeedbackType::kRerank), "");
static_assert(coactive_msgs::SubmitFeedback::Request::ZERO_G == static_cast<int>(FeedbackType::kZeroG), "");
static_assert(coactive_msgs::SubmitFeedback::Request::INTERACTIVE == static_cast<int>(FeedbackType::kInteractive), "");

/// The same status with "<service>: " in front of its message (the caller sees which service refused).
Status named(const std::string& service, const Status& status) {
  return status.ok() ? status : Status::error(status.code, service + ": " + status.message);
}

/// The trajectories of a service's answer; the first that does not convert is an error naming the service.
Result<std::vector<Trajectory>> trajectoriesFromMsgs(const std::string& service,
                                                     const std::vector<coactive_msgs::Trajectory>& msgs) {
  std::vector<Trajectory> trajectories;
  trajectories.reserve(msgs.size());
  for (std::size_t i = 0; i < msgs.size(); ++i) {
    Result<Trajectory> trajectory = conversions::trajectoryFromMsg(msgs[i]);
    if (!trajectory.ok()) {
      return Status::error(trajectory.status().code, service + " returned a bad trajectories[" + std::to_string(i) +
                                                         "]: " + trajectory.status().message);
    }
    trajectories.push_back(std::move(trajectory).value());
  }
  return trajectories;
}

}  // namespace

RosServices::RosServices(ros::NodeHandle nh, ServiceNames names) : nh_(std::move(nh)), names_(std::move(names)) {}

std::string RosServices::plannerService(const std::string& service) const {
  return nh_.resolveName(names_.planner + "/" + service);
}

std::string RosServices::learnerService(const std::string& service) const {
  return nh_.resolveName(names_.learner + "/" + service);
}

Status RosServices::waitForServices(double timeout) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  const std::vector<std::string> services = {
      plannerService(planner_names::kSampleTrajectoriesService), plannerService(planner_names::kCorrectWaypointService),
      learnerService(learner_names::kRankService), learnerService(learner_names::kFeedbackService)};
  for (const std::string& name : services) {
    const double left = std::max(0.01, (deadline - ros::WallTime::now()).toSec());
    if (!ros::service::waitForService(name, ros::Duration(left))) {
      return Status::error(StatusCode::kInternalError,
                           "service " + name + " did not appear within " + std::to_string(timeout) + " s");
    }
  }
  return Status::success();
}

template <typename Srv>
Status RosServices::call(const std::string& name, Srv* srv, bool read_only) {
  // A call that fails in transport (the server just started or restarted) is retried when it changes nothing on the
  // server (sample, rank, correct, kept corrections); a feedback or reset is not, so it can never be applied twice.
  const int attempts = read_only ? kReadOnlyAttempts : 1;
  for (int attempt = 1;; ++attempt) {
    ros::ServiceClient client = nh_.serviceClient<Srv>(name);
    if (!client.exists() && !client.waitForExistence(ros::Duration(names_.wait_timeout))) {
      return Status::error(StatusCode::kInternalError, "service " + name + " is not available");
    }
    if (client.call(*srv)) return named(name, conversions::fromMsg(srv->response.status));
    if (attempt >= attempts) {
      return Status::error(StatusCode::kInternalError,
                           "service " + name + " could not be called" +
                               (attempts > 1 ? " (" + std::to_string(attempts) + " attempts)" : std::string()));
    }
    ROS_WARN_NAMED("coactive.ros.services", "service %s: call failed in transport, retrying (attempt %d of %d)",
                   name.c_str(), attempt + 1, attempts);
    ros::Duration(kRetryDelay).sleep();
  }
}

Result<std::vector<Trajectory>> RosServices::sampleTrajectories(const Scene& scene, const SamplingSettings& settings) {
  coactive_msgs::SampleTrajectories srv;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.count = settings.count;
  srv.request.seed = settings.seed;
  srv.request.time_budget = settings.time_budget;
  srv.request.num_waypoints = settings.num_waypoints;
  const std::string name = plannerService(planner_names::kSampleTrajectoriesService);
  const Status status = call(name, &srv, true);
  const bool partial =
      settings.accept_partial && status.code == StatusCode::kPlanningFailed && !srv.response.trajectories.empty();
  if (!status.ok() && !partial) return status;
  if (partial) {
    ROS_WARN_STREAM_NAMED("coactive.ros.services",
                          status.toString() << "; using the " << srv.response.trajectories.size() << " found");
  }
  return trajectoriesFromMsgs(name, srv.response.trajectories);
}

Result<TrajectoryRanking> RosServices::rankTrajectories(const std::string& profile, const Scene& scene,
                                                        const std::vector<Trajectory>& candidates) {
  coactive_msgs::RankTrajectories srv;
  srv.request.profile = profile;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.trajectories.reserve(candidates.size());
  for (const Trajectory& t : candidates) srv.request.trajectories.push_back(conversions::toMsg(t));
  const std::string name = learnerService(learner_names::kRankService);
  const Status status = call(name, &srv, true);
  if (!status.ok()) return status;
  if (srv.response.scores.size() != candidates.size() || srv.response.order.size() != candidates.size()) {
    return Status::error(StatusCode::kInternalError, name + " returned " + std::to_string(srv.response.scores.size()) +
                                                         " scores and " + std::to_string(srv.response.order.size()) +
                                                         " ranks for " + std::to_string(candidates.size()) +
                                                         " trajectories");
  }
  TrajectoryRanking ranking;
  ranking.order.assign(srv.response.order.begin(), srv.response.order.end());
  ranking.scores = srv.response.scores;
  ranking.weight_version = srv.response.weight_version;
  return ranking;
}

Result<std::uint64_t> RosServices::submitFeedback(const std::string& profile, const Scene& scene,
                                                  const Trajectory& shown, const Trajectory& better,
                                                  FeedbackType type) {
  coactive_msgs::SubmitFeedback srv;
  srv.request.profile = profile;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.shown = conversions::toMsg(shown);
  srv.request.better = conversions::toMsg(better);
  srv.request.type = static_cast<std::uint8_t>(type);
  const Status status = call(learnerService(learner_names::kFeedbackService), &srv);
  if (!status.ok()) return status;
  return static_cast<std::uint64_t>(srv.response.version);
}

Result<CorrectionResult> RosServices::correctWaypoints(const Scene& scene, const Trajectory& trajectory,
                                                       const CorrectionRequest& request) {
  coactive_msgs::CorrectWaypoint srv;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.trajectory = conversions::toMsg(trajectory);
  conversions::toMsg(request, &srv.request);
  const std::string name = plannerService(planner_names::kCorrectWaypointService);
  const Status status = call(name, &srv, true);
  if (!status.ok()) return status;
  Result<CorrectionResult> corrected = conversions::correctionResultFromMsg(srv.response);
  if (!corrected.ok()) {
    return Status::error(corrected.status().code, name + " returned a bad correction: " + corrected.status().message);
  }
  return corrected;
}

Result<std::uint64_t> RosServices::resetWeights(const std::string& profile) {
  coactive_msgs::ResetWeights srv;
  srv.request.profile = profile;
  const Status status = call(learnerService(learner_names::kResetWeightsService), &srv);
  if (!status.ok()) return status;
  return static_cast<std::uint64_t>(srv.response.version);
}

Result<std::vector<Trajectory>> RosServices::keptCorrections(const std::string& profile, const Scene& scene) {
  coactive_msgs::GetKeptCorrections srv;
  srv.request.profile = profile;
  srv.request.scene = conversions::toMsg(scene);
  const std::string name = learnerService(learner_names::kGetKeptCorrectionsService);
  const Status status = call(name, &srv, true);
  if (!status.ok()) return status;
  return trajectoriesFromMsgs(name, srv.response.trajectories);
}

Result<std::vector<Trajectory>> RosServices::proposeTrajectories(const std::string& profile, const Scene& scene,
                                                                 const std::vector<Trajectory>& seeds,
                                                                 const std::vector<std::vector<std::size_t>>& held,
                                                                 std::uint32_t seed) {
  coactive_msgs::ProposeTrajectories srv;
  srv.request.profile = profile;
  srv.request.scene = conversions::toMsg(scene);
  for (const Trajectory& t : seeds) srv.request.seeds.push_back(conversions::toMsg(t));
  for (const std::vector<std::size_t>& list : held) {
    srv.request.held.emplace_back();
    srv.request.held.back().indices.assign(list.begin(), list.end());
  }
  srv.request.seed = seed;
  const std::string name = nh_.resolveName(names_.proposer + "/" + proposer_names::kProposeService);
  const Status status = call(name, &srv, true);
  if (!status.ok()) return status;
  return trajectoriesFromMsgs(name, srv.response.proposals);
}

}  // namespace coactive
