#pragma once
// ROS glue of learner_node: the node's settings from private parameters, and the six services as thin wrappers
// that check request sizes, convert coactive_msgs to core types, call LearnerService and fill the status.
//
// Threading: the callbacks are re-entrant; the node runs them on an AsyncSpinner with several threads.

#include <coactive_msgs/GetKeptCorrections.h>
#include <coactive_msgs/GetWeights.h>
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/ResetWeights.h>
#include <coactive_msgs/RollbackWeights.h>
#include <coactive_msgs/SetWeights.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <ros/ros.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coactive_learner/learner_service.h"

namespace coactive {

/// Everything learner_node reads at start.
struct LearnerNodeSettings {
  std::string store_dir;                         ///< empty = defaultStoreDirectory()
  int threads = 4;                               ///< AsyncSpinner threads
  std::size_t snapshot_every = 100;              ///< WeightStoreSettings::snapshot_every
  std::size_t max_feedback_bytes = 4u << 20;     ///< WeightStoreSettings::max_payload_bytes
  std::size_t archive_max_journals = 100;        ///< WeightStoreSettings::archive_max_journals
  std::uint64_t archive_max_bytes = 1ull << 30;  ///< WeightStoreSettings::archive_max_bytes
  std::size_t request_id_window = 1000;          ///< WeightStoreSettings::request_id_window
  std::size_t max_request_bytes = 128u << 20;    ///< LearnerRos: requests above are refused undecoded
  std::size_t max_kept_per_task = 4;             ///< KeptCorrectionSettings::max_per_task
  bool allow_learner_change = false;             ///< reconcileLearnerRecord's allow_change
  LearnerServiceSettings service;
};

/// $ROS_HOME/coactive_learner, else $HOME/.ros/coactive_learner.
std::string defaultStoreDirectory();

/// Reads the private parameters of names.h; a missing one keeps its default, a wrong type or range is
/// kInvalidArgument naming the resolved key.
Result<LearnerNodeSettings> loadLearnerNodeSettings(const ros::NodeHandle& private_nh);

/// Advertises the services on `private_nh` for as long as it lives. The feedback callback logs (ROS_WARN) every
/// failed automatic journal rotation or snapshot of the store once, and every correction that was learned but could
/// not be kept (or forgotten).
class LearnerRos {
 public:
  /// Requests above `max_request_bytes` are refused before they are decoded (coactive_ros/bounded_service.h).
  LearnerRos(ros::NodeHandle private_nh, std::shared_ptr<LearnerService> service,
             std::size_t max_request_bytes = kDefaultMaxRequestBytes);

  /// 1000 candidates of 30 waypoints take about 11 MB.
  static constexpr std::size_t kDefaultMaxRequestBytes = 128u << 20;

  bool rank(coactive_msgs::RankTrajectories::Request& req, coactive_msgs::RankTrajectories::Response& res);
  bool feedback(coactive_msgs::SubmitFeedback::Request& req, coactive_msgs::SubmitFeedback::Response& res);
  bool getWeights(coactive_msgs::GetWeights::Request& req, coactive_msgs::GetWeights::Response& res);
  bool setWeights(coactive_msgs::SetWeights::Request& req, coactive_msgs::SetWeights::Response& res);
  bool resetWeights(coactive_msgs::ResetWeights::Request& req, coactive_msgs::ResetWeights::Response& res);
  bool rollbackWeights(coactive_msgs::RollbackWeights::Request& req, coactive_msgs::RollbackWeights::Response& res);
  bool getKeptCorrections(coactive_msgs::GetKeptCorrections::Request& req,
                          coactive_msgs::GetKeptCorrections::Response& res);

 private:
  /// Runs a weight-changing call and answers its new version (or its error; an exception is kInternalError).
  template <typename Response, typename Call>
  bool replyVersion(Response& res, const Call& call);
  /// Size caps checked on the message before anything is converted.
  Status checkSceneSize(const coactive_msgs::Scene& scene) const;
  Status checkTrajectorySize(const coactive_msgs::Trajectory& trajectory, const std::string& field) const;

  ros::NodeHandle nh_;
  std::shared_ptr<LearnerService> service_;
  std::vector<ros::ServiceServer> servers_;
  /// WeightStore::maintenanceFailures() already logged, so each failed rotation/snapshot is logged once.
  std::atomic<std::uint64_t> logged_maintenance_failures_{0};
  /// LearnerService::keptFailures() already logged.
  std::atomic<std::uint64_t> logged_kept_failures_{0};
  void logNewKeptFailures();
};

}  // namespace coactive
