#include "coactive_planner/planner_server.h"

#include <ros/package.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <sstream>

#include "coactive_planner/names.h"
#include "coactive_planner/ompl_logging.h"
#include "coactive_ros/bounded_service.h"
#include "coactive_ros/conversions.h"
#include "coactive_ros/ros_params.h"

namespace coactive {
namespace {

using ros_params::badParam;
using ros_params::readInt;
using ros_params::readPositiveDouble;
using ros_params::readRequiredString;
using ros_params::readString;
namespace names = planner_names;

constexpr char kLogger[] = "coactive.planner.server";

template <typename Response>
bool fail(Response& res, const Status& status) {
  res.status = conversions::toMsg(status);
  ROS_DEBUG_STREAM_NAMED(kLogger, "request refused: " << status.toString());
  return true;
}

/// The request's scene, refused before conversion when it has more objects than the cap.
Result<Scene> sceneWithinLimits(const coactive_msgs::Scene& msg, const PlannerLimits& limits) {
  if (msg.objects.size() > static_cast<std::size_t>(limits.max_objects)) {
    return Status::error(StatusCode::kRequestTooLarge, "scene.objects has " + std::to_string(msg.objects.size()) +
                                                           " entries, the cap is " +
                                                           std::to_string(limits.max_objects));
  }
  return conversions::sceneFromMsg(msg);
}

/// The annotated trajectory of a CorrectWaypoint request, or just its joint path when no annotation is given.
Result<Trajectory> correctionInput(const coactive_msgs::Trajectory& msg) {
  const bool annotated = !msg.object_poses.empty() || !msg.tool_poses.empty() || !msg.shoulder_positions.empty() ||
                         !msg.elbow_positions.empty() || !msg.wrist_positions.empty();
  if (annotated) return conversions::trajectoryFromMsg(msg);
  Result<Trajectory> path = conversions::jointPathFromMsg(msg.joint_trajectory);
  if (!path.ok()) return path.status();
  Trajectory trajectory = std::move(path).value();
  trajectory.id = msg.id;
  trajectory.scene_id = msg.scene_id;
  trajectory.generator = msg.generator;
  return trajectory;
}

}  // namespace

Status readRobotConfig(const ros::NodeHandle& nh, RobotModelOptions* options) {
  const std::string ns = std::string(names::kRobotConfigNamespace) + "/";
  Status status = ros_params::readNumberMap(nh, ns + "acceleration_limits", &options->acceleration_limits);
  if (status.ok()) status = ros_params::readNumberMap(nh, ns + "velocity_limits", &options->velocity_limits);
  if (status.ok()) {
    status = ros_params::readNumberMap(nh, ns + "other_joint_positions", &options->other_joint_positions);
  }
  std::map<std::string, std::string> arm;
  if (status.ok()) status = ros_params::readStringMap(nh, ns + "arm_links", &arm);
  if (!status.ok()) return status;
  for (const auto& [point, link] : arm) {
    if (!setArmLink(&options->arm_points, point, link)) {
      return badParam(nh, ns + "arm_links/" + point, "is not an arm point (shoulder, elbow, wrist)");
    }
  }
  return Status::success();
}

Result<PlannerNodeConfig> loadPlannerNodeConfig(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh) {
  int max_request_bytes = static_cast<int>(PlannerNodeConfig().max_request_bytes);
  PlannerNodeConfig config;
  if (Status robot = readRobotConfig(nh, &config.model_options); !robot.ok()) return robot;
  PlannerLimits& limits = config.planner.limits;
  SamplerSettings& sampler = config.planner.sampler;
  const Status checks[] = {
      readRequiredString(nh, names::kRobotDescriptionParam, &config.robot_description),
      readRequiredString(private_nh, names::kBaseLinkParam, &config.base_link),
      readRequiredString(private_nh, names::kTipLinkParam, &config.tip_link),
      readInt(private_nh, names::kMaxCountParam, 1, 100000, &limits.max_count),
      readInt(private_nh, names::kMaxObjectsParam, 0, 100000, &limits.max_objects),
      readInt(private_nh, names::kMaxWaypointsParam, 2, 1000000, &limits.max_waypoints),
      readPositiveDouble(private_nh, names::kDefaultTimeBudgetParam, &config.planner.default_time_budget),
      readPositiveDouble(private_nh, names::kMaxTimeBudgetParam, &limits.max_time_budget),
      readInt(private_nh, names::kThreadsParam, 1, 64, &sampler.threads),
      readInt(private_nh, names::kServiceThreadsParam, 1, 64, &config.service_threads),
      readPositiveDouble(private_nh, names::kCorrectTimeBudgetParam, &config.planner.correct_time_budget),
      readInt(private_nh, names::kMaxRequestBytesParam, 1024, 1 << 30, &max_request_bytes),
      readInt(private_nh, names::kNumWaypointsParam, 2, 1000000, &sampler.num_waypoints),
      ros_params::readNumberMap(private_nh, names::kOtherJointPositionsParam,
                                &config.model_options.other_joint_positions),
      ros_params::readBool(private_nh, names::kDropUnloadableMeshesParam, &config.model_options.drop_unloadable_meshes),
  };
  // package:// mesh URIs through the ROS package index.
  config.model_options.package_path = [](const std::string& package) { return ros::package::getPath(package); };
  for (const Status& status : checks) {
    if (!status.ok()) return status;
  }
  std::string limits_file;
  Status limits_status = readString(private_nh, names::kLimitsFileParam, &limits_file);
  if (limits_status.ok() && !limits_file.empty()) {
    limits_status = loadRobotConfig(limits_file, &config.model_options);
  }
  if (!limits_status.ok()) return badParam(private_nh, names::kLimitsFileParam, limits_status.message);
  config.max_request_bytes = static_cast<std::size_t>(max_request_bytes);
  if (sampler.num_waypoints > limits.max_waypoints) {
    return badParam(private_nh, names::kNumWaypointsParam,
                    "(" + std::to_string(sampler.num_waypoints) + ") exceeds ~" + names::kMaxWaypointsParam + " (" +
                        std::to_string(limits.max_waypoints) + ")");
  }
  return config;
}

void routeOmplLoggingToRosconsole() {
  routeOmplLogging(
      [](OmplLogLevel level, const std::string& message) {
        switch (level) {
          case OmplLogLevel::kDebug:
          case OmplLogLevel::kInfo:
            ROS_DEBUG_STREAM_NAMED("coactive.planner.ompl", message);
            break;
          case OmplLogLevel::kWarn:
            ROS_WARN_STREAM_NAMED("coactive.planner.ompl", message);
            break;
          case OmplLogLevel::kError:
            ROS_ERROR_STREAM_NAMED("coactive.planner.ompl", message);
            break;
        }
      },
      OmplLogLevel::kInfo);
}

Result<std::unique_ptr<PlannerServer>> PlannerServer::create(ros::NodeHandle private_nh,
                                                             const PlannerNodeConfig& config) {
  Result<RobotModel> model =
      RobotModel::fromUrdf(config.robot_description, config.base_link, config.tip_link, config.model_options);
  if (!model.ok()) return model.status();
  for (const std::string& warning : model->warnings()) ROS_WARN_STREAM_NAMED(kLogger, warning);
  std::ostringstream accelerations;
  for (int j = 0; j < model->dof(); ++j) {
    accelerations << (j ? ", " : "") << model->jointNames()[j] << " " << model->limits()[j].acceleration;
  }
  ROS_INFO_STREAM_NAMED(kLogger, "acceleration limits (rad/s^2): " << accelerations.str());
  Result<Planner> planner = Planner::create(model.value(), config.planner);
  if (!planner.ok()) return planner.status();
  for (const std::string& line : planner->disabledPairs().describe(planner->model())) {
    ROS_DEBUG_STREAM_NAMED(kLogger, "collision pair never checked: " << line);
  }
  ROS_INFO_STREAM_NAMED(
      kLogger, "planning for " << model->name() << " " << config.base_link << " -> " << config.tip_link << " ("
                               << model->dof() << " joints, " << model->movingGeometry().size() << " moving and "
                               << model->staticGeometry().size() << " static collision elements, meshes included)");
  return std::unique_ptr<PlannerServer>(
      new PlannerServer(std::move(private_nh), planner.value(), config.max_request_bytes));
}

PlannerServer::PlannerServer(ros::NodeHandle private_nh, Planner planner, std::size_t max_request_bytes)
    : nh_(std::move(private_nh)), planner_(std::move(planner)), max_request_bytes_(max_request_bytes) {
  const std::size_t cap = max_request_bytes_;
  servers_.push_back(advertiseBoundedService<coactive_msgs::SampleTrajectories>(
      nh_, names::kSampleTrajectoriesService, cap, &PlannerServer::sampleTrajectories, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::CompleteTrajectory>(
      nh_, names::kCompleteTrajectoryService, cap, &PlannerServer::completeTrajectory, this));
  servers_.push_back(advertiseBoundedService<coactive_msgs::CorrectWaypoint>(nh_, names::kCorrectWaypointService, cap,
                                                                             &PlannerServer::correctWaypoint, this));
}

bool PlannerServer::sampleTrajectories(coactive_msgs::SampleTrajectories::Request& req,
                                       coactive_msgs::SampleTrajectories::Response& res) {
  try {
    const PlannerLimits& limits = planner_.settings().limits;
    Result<Scene> scene = sceneWithinLimits(req.scene, limits);
    if (!scene.ok()) return fail(res, scene.status());
    SampleRequest request;
    request.count = static_cast<int>(std::min<std::uint32_t>(req.count, INT_MAX));
    request.seed = req.seed;
    request.time_budget = req.time_budget;
    request.num_waypoints = static_cast<int>(std::min<std::uint32_t>(req.num_waypoints, INT_MAX));
    const SampleResult result = planner_.sample(scene.value(), request);
    res.trajectories.reserve(result.trajectories.size());
    for (const Trajectory& trajectory : result.trajectories) res.trajectories.push_back(conversions::toMsg(trajectory));
    res.status = conversions::toMsg(result.status);
    ROS_INFO_STREAM_NAMED(kLogger, "sample_trajectories '" << req.scene.id << "': " << result.trajectories.size()
                                                           << " of " << req.count << " ("
                                                           << result.stats.collision_checks << " collision checks) "
                                                           << result.status.toString());
  } catch (const std::exception& error) {
    res.trajectories.clear();
    return fail(res, Status::error(StatusCode::kInternalError, std::string("sample_trajectories: ") + error.what()));
  }
  return true;
}

bool PlannerServer::completeTrajectory(coactive_msgs::CompleteTrajectory::Request& req,
                                       coactive_msgs::CompleteTrajectory::Response& res) {
  res.first_invalid_waypoint = -1;
  try {
    const PlannerLimits& limits = planner_.settings().limits;
    if (req.path.points.size() > static_cast<std::size_t>(limits.max_waypoints)) {
      return fail(res, Status::error(StatusCode::kRequestTooLarge,
                                     "path has " + std::to_string(req.path.points.size()) + " points, the cap is " +
                                         std::to_string(limits.max_waypoints)));
    }
    Result<Scene> scene = sceneWithinLimits(req.scene, limits);
    if (!scene.ok()) return fail(res, scene.status());
    Result<Trajectory> path = conversions::jointPathFromMsg(req.path);
    if (!path.ok()) return fail(res, path.status());
    const CompleteResult result = planner_.complete(
        scene.value(), path.value(), static_cast<int>(std::min<std::uint32_t>(req.num_waypoints, INT_MAX)));
    res.status = conversions::toMsg(result.status);
    if (!result.trajectory.waypoints.empty()) res.trajectory = conversions::toMsg(result.trajectory);
    res.first_invalid_waypoint = result.first_invalid_waypoint;
    res.colliding_pair = result.colliding_pair;
  } catch (const std::exception& error) {
    return fail(res, Status::error(StatusCode::kInternalError, std::string("complete_trajectory: ") + error.what()));
  }
  return true;
}

bool PlannerServer::correctWaypoint(coactive_msgs::CorrectWaypoint::Request& req,
                                    coactive_msgs::CorrectWaypoint::Response& res) {
  try {
    const PlannerLimits& limits = planner_.settings().limits;
    if (req.trajectory.joint_trajectory.points.size() > static_cast<std::size_t>(limits.max_waypoints)) {
      return fail(res, Status::error(StatusCode::kRequestTooLarge,
                                     "trajectory has " + std::to_string(req.trajectory.joint_trajectory.points.size()) +
                                         " waypoints, the cap is " + std::to_string(limits.max_waypoints)));
    }
    Result<Scene> scene = sceneWithinLimits(req.scene, limits);
    if (!scene.ok()) return fail(res, scene.status());
    Result<Trajectory> trajectory = correctionInput(req.trajectory);
    if (!trajectory.ok()) return fail(res, trajectory.status());
    Result<CorrectionRequest> request = conversions::correctionRequestFromMsg(req);
    if (!request.ok()) return fail(res, request.status());
    if (request->targets.size() > static_cast<std::size_t>(limits.max_waypoints)) {
      return fail(res, Status::error(StatusCode::kRequestTooLarge,
                                     "waypoint_indices has " + std::to_string(request->targets.size()) +
                                         " entries, the cap is " + std::to_string(limits.max_waypoints)));
    }
    const CorrectResult result = planner_.correct(scene.value(), trajectory.value(), request.value());
    res.status = conversions::toMsg(result.status);
    if (result.status.ok()) conversions::toMsg(result.correction, &res);
    ROS_INFO_STREAM_NAMED(kLogger, "correct_waypoint '" << req.trajectory.id << "': " << result.status.toString());
  } catch (const std::exception& error) {
    return fail(res, Status::error(StatusCode::kInternalError, std::string("correct_waypoint: ") + error.what()));
  }
  return true;
}

}  // namespace coactive
