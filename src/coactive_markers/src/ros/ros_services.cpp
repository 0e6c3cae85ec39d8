#include "coactive_markers/ros_services.h"

#include <coactive_msgs/CorrectWaypoint.h>
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/SampleTrajectories.h>
#include <coactive_msgs/SubmitFeedback.h>

#include "coactive_learner/names.h"
#include "coactive_planner/conversions.h"
#include "coactive_planner/names.h"

namespace coactive {
namespace markers {
namespace {

static_assert(coactive_msgs::SubmitFeedback::Request::RERANK == static_cast<int>(FeedbackType::kRerank), "");
static_assert(coactive_msgs::SubmitFeedback::Request::ZERO_G == static_cast<int>(FeedbackType::kZeroG), "");
static_assert(coactive_msgs::SubmitFeedback::Request::INTERACTIVE == static_cast<int>(FeedbackType::kInteractive), "");

std::string join(const char* node, const char* service) { return std::string(node) + "/" + service; }

template <typename Srv>
Status call(ros::NodeHandle& nh, const std::string& name, Srv* srv) {
  ros::ServiceClient client = nh.serviceClient<Srv>(name);
  if (!client.call(*srv)) {
    return Status::error(StatusCode::kInternalError, "service " + client.getService() + " could not be called");
  }
  return conversions::fromMsg(srv->response.status);
}

}  // namespace

ServiceNames ServiceNames::defaults() {
  ServiceNames names;
  names.sample_trajectories = join(planner_names::kNodeName, planner_names::kSampleTrajectoriesService);
  names.correct_waypoint = join(planner_names::kNodeName, planner_names::kCorrectWaypointService);
  names.rank = join(learner_names::kNodeName, learner_names::kRankService);
  names.feedback = join(learner_names::kNodeName, learner_names::kFeedbackService);
  return names;
}

RosServices::RosServices(ros::NodeHandle nh, ServiceNames names) : nh_(nh), names_(std::move(names)) {}

Status RosServices::waitForServices(double timeout) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  for (const std::string& name : {names_.sample_trajectories, names_.correct_waypoint, names_.rank, names_.feedback}) {
    const double left = std::max(0.01, (deadline - ros::WallTime::now()).toSec());
    if (!ros::service::waitForService(nh_.resolveName(name), ros::Duration(left))) {
      return Status::error(StatusCode::kInternalError, "service " + nh_.resolveName(name) + " did not appear within " +
                                                           std::to_string(timeout) + " s");
    }
  }
  return Status::success();
}

Result<std::vector<Trajectory>> RosServices::sampleTrajectories(const Scene& scene, const SamplingSettings& settings) {
  coactive_msgs::SampleTrajectories srv;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.count = settings.count;
  srv.request.seed = settings.seed;
  srv.request.time_budget = settings.time_budget;
  srv.request.num_waypoints = settings.num_waypoints;
  Status status = call(nh_, names_.sample_trajectories, &srv);
  if (!status.ok() && !(status.code == StatusCode::kPlanningFailed && !srv.response.trajectories.empty())) {
    return status;
  }
  if (!status.ok())
    ROS_WARN_NAMED("markers", "planner: %s; using the %zu found", status.toString().c_str(),
                   srv.response.trajectories.size());
  std::vector<Trajectory> trajectories;
  for (std::size_t i = 0; i < srv.response.trajectories.size(); ++i) {
    Result<Trajectory> trajectory = conversions::trajectoryFromMsg(srv.response.trajectories[i]);
    if (!trajectory.ok()) {
      return Status::error(trajectory.status().code,
                           "planner trajectories[" + std::to_string(i) + "]: " + trajectory.status().message);
    }
    trajectories.push_back(std::move(trajectory).value());
  }
  return trajectories;
}

Result<Ranking> RosServices::rankTrajectories(const std::string& profile, const Scene& scene,
                                              const std::vector<Trajectory>& candidates) {
  coactive_msgs::RankTrajectories srv;
  srv.request.profile = profile;
  srv.request.scene = conversions::toMsg(scene);
  for (const Trajectory& t : candidates) srv.request.trajectories.push_back(conversions::toMsg(t));
  Status status = call(nh_, names_.rank, &srv);
  if (!status.ok()) return status;
  Ranking ranking;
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
  Status status = call(nh_, names_.feedback, &srv);
  if (!status.ok()) return status;
  return static_cast<std::uint64_t>(srv.response.version);
}

Result<Trajectory> RosServices::correctWaypointToolPose(const Scene& scene, const Trajectory& trajectory,
                                                        std::size_t waypoint, const Eigen::Isometry3d& tool_pose) {
  coactive_msgs::CorrectWaypoint srv;
  srv.request.scene = conversions::toMsg(scene);
  srv.request.trajectory = conversions::toMsg(trajectory);
  srv.request.waypoint_index = static_cast<std::uint32_t>(waypoint);
  srv.request.mode = coactive_msgs::CorrectWaypoint::Request::TOOL_POSE;
  srv.request.tool_pose = conversions::toMsg(tool_pose);
  Status status = call(nh_, names_.correct_waypoint, &srv);
  if (!status.ok()) return status;
  return conversions::trajectoryFromMsg(srv.response.trajectory);
}

}  // namespace markers
}  // namespace coactive
