#include "coactive_proposer/proposer_ros.h"

#include <coactive_msgs/GetWeights.h>

#include <cmath>

#include "coactive_learner/feature_layout.h"
#include "coactive_learner/features.h"
#include "coactive_ros/bounded_service.h"
#include "coactive_ros/conversions.h"
#include "coactive_ros/names.h"

namespace coactive {
namespace {

constexpr char kLogger[] = "coactive.proposer.node";

}  // namespace

ProposerRos::ProposerRos(ros::NodeHandle nh, ros::NodeHandle private_nh, Planner planner, ProposerSettings settings)
    : nh_(std::move(nh)), private_nh_(std::move(private_nh)), planner_(std::move(planner)), settings_(settings) {
  weights_client_ = nh_.serviceClient<coactive_msgs::GetWeights>(std::string("/") + learner_names::kNodeName + "/" +
                                                                 learner_names::kGetWeightsService);
  server_ = advertiseBoundedService<coactive_msgs::ProposeTrajectories>(
      private_nh_, proposer_names::kProposeService, settings_.max_request_bytes, &ProposerRos::propose, this);
}

bool ProposerRos::propose(coactive_msgs::ProposeTrajectories::Request& req,
                          coactive_msgs::ProposeTrajectories::Response& res) {
  Status status;
  try {
    status = answer(req, &res);
  } catch (const std::exception& error) {
    status = Status::error(StatusCode::kInternalError, std::string("propose: ") + error.what());
  }
  if (!status.ok()) {
    res.proposals.clear();
    res.seed_indices.clear();
    res.scores.clear();
    res.seed_scores.clear();
    ROS_WARN_NAMED(kLogger, "propose refused: %s", status.toString().c_str());
  }
  res.status = conversions::toMsg(status);
  return true;
}

Status ProposerRos::answer(const coactive_msgs::ProposeTrajectories::Request& req,
                           coactive_msgs::ProposeTrajectories::Response* res) {
  if (req.profile.empty()) return Status::error(StatusCode::kInvalidArgument, "profile is empty");
  if (req.seeds.empty() || static_cast<int>(req.seeds.size()) > settings_.max_seeds) {
    return Status::error(StatusCode::kCountOutOfRange, "seeds has " + std::to_string(req.seeds.size()) +
                                                           " trajectories; 1 .. " +
                                                           std::to_string(settings_.max_seeds) + " allowed");
  }
  if (!std::isfinite(req.time_budget) || req.time_budget < 0.0 || req.time_budget > settings_.max_time_budget) {
    return Status::error(StatusCode::kInvalidArgument,
                         "time_budget must be in [0, " + std::to_string(settings_.max_time_budget) + "] s");
  }
  if (!req.held.empty() && req.held.size() != req.seeds.size()) {
    return Status::error(StatusCode::kInvalidArgument, "held has " + std::to_string(req.held.size()) + " entries for " +
                                                           std::to_string(req.seeds.size()) +
                                                           " seeds (give none or one per seed)");
  }
  Result<Scene> scene = conversions::sceneFromMsg(req.scene);
  if (!scene.ok()) return scene.status();
  std::vector<Trajectory> seeds;
  for (std::size_t i = 0; i < req.seeds.size(); ++i) {
    Result<Trajectory> seed = conversions::trajectoryFromMsg(req.seeds[i]);
    if (!seed.ok())
      return Status::error(seed.status().code, "seeds[" + std::to_string(i) + "]: " + seed.status().message);
    seeds.push_back(std::move(seed).value());
  }
  // The profile's latest weights, from the learner (the only owner of w).
  coactive_msgs::GetWeights weights;
  weights.request.profile = req.profile;
  weights.request.latest = true;
  if (!weights_client_.waitForExistence(ros::Duration(settings_.learner_timeout)) || !weights_client_.call(weights)) {
    return Status::error(StatusCode::kInternalError,
                         "the learner's " + weights_client_.getService() + " could not be called");
  }
  if (weights.response.status.code == coactive_msgs::Status::UNKNOWN_PROFILE || weights.response.weights.version == 0) {
    res->weight_version = 0;
    return Status::success("profile '" + req.profile + "' has learned nothing yet: no proposals");
  }
  if (weights.response.status.code != coactive_msgs::Status::OK) return conversions::fromMsg(weights.response.status);
  const coactive_msgs::Weights& w = weights.response.weights;
  if (static_cast<int>(w.object_object.size() + w.environment.size()) != kFeatureDim) {
    return Status::error(StatusCode::kDimensionMismatch, "the learner's weights have the wrong length");
  }
  Eigen::VectorXd weight(kFeatureDim);
  for (std::size_t i = 0; i < w.object_object.size(); ++i) weight[static_cast<Eigen::Index>(i)] = w.object_object[i];
  for (std::size_t i = 0; i < w.environment.size(); ++i) {
    weight[static_cast<Eigen::Index>(w.object_object.size() + i)] = w.environment[i];
  }
  Result<std::shared_ptr<const PreparedScene>> prepared = PreparedScene::make(scene.value());
  if (!prepared.ok()) return prepared.status();
  Eigen::VectorXd phi(kFeatureDim);
  const TrajectoryScore score = [&](const Trajectory& trajectory) {
    if (!extractor_.compute(*prepared.value(), trajectory, phi).ok()) return -std::numeric_limits<double>::infinity();
    return weight.dot(phi);
  };
  ProposeSettings settings;
  settings.time_budget = req.time_budget > 0.0 ? req.time_budget : settings_.default_time_budget;
  settings.iterations_per_call = settings_.iterations_per_call;
  for (const coactive_msgs::HeldWaypoints& held : req.held)
    settings.held_waypoints.emplace_back(held.indices.begin(), held.indices.end());
  const ProposeResult proposed = planner_.propose(scene.value(), seeds, score, req.seed, settings);
  if (!proposed.status.ok()) return proposed.status;
  for (const Proposal& p : proposed.proposals) {
    // The score of the trajectory as sent (the message carries waypoint times in nanoseconds), so that the learner
    // scores a returned proposal exactly as reported; one that no longer beats its seed is dropped.
    coactive_msgs::Trajectory sent = conversions::toMsg(p.trajectory);
    const Result<Trajectory> received = conversions::trajectoryFromMsg(sent);
    const double sent_score = received.ok() ? score(received.value()) : -std::numeric_limits<double>::infinity();
    if (!(sent_score > p.seed_score)) continue;
    res->proposals.push_back(std::move(sent));
    res->seed_indices.push_back(static_cast<std::uint32_t>(p.seed));
    res->scores.push_back(sent_score);
    res->seed_scores.push_back(p.seed_score);
  }
  res->weight_version = w.version;
  ROS_INFO_NAMED(kLogger, "%s: %s, weight version %lu", req.profile.c_str(), proposed.status.message.c_str(),
                 static_cast<unsigned long>(w.version));
  return Status::success(proposed.status.message + " under weight version " + std::to_string(w.version));
}

}  // namespace coactive
