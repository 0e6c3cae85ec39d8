// learner_node: ranks trajectories and learns from corrections (services in coactive_learner/names.h).
#include <ros/ros.h>

#include "coactive_learner/learner_ros.h"
#include "coactive_learner/learner_service.h"
#include "coactive_learner/names.h"
#include "coactive_learner/store_tool.h"

namespace {
constexpr char kLogger[] = "coactive.learner.node";
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, coactive::learner_names::kNodeName);
  ros::NodeHandle nh("~");
  coactive::Result<coactive::LearnerNodeSettings> settings = coactive::loadLearnerNodeSettings(nh);
  if (!settings.ok()) {
    ROS_FATAL_NAMED(kLogger, "%s", settings.status().toString().c_str());
    return 1;
  }
  coactive::WeightStoreSettings store_settings;
  store_settings.dim_object = coactive::kObjectObjectDim;
  store_settings.dim_environment = coactive::kEnvironmentDim;
  store_settings.snapshot_every = settings->snapshot_every;
  store_settings.max_payload_bytes = settings->max_feedback_bytes;
  store_settings.archive_max_journals = settings->archive_max_journals;
  store_settings.archive_max_bytes = settings->archive_max_bytes;
  store_settings.request_id_window = settings->request_id_window;
  auto store = coactive::WeightStore::open(settings->store_dir, store_settings);
  if (!store.ok()) {
    auto checked = coactive::WeightStore::check(settings->store_dir, store_settings);
    if (checked.ok() && checked->damaged()) {
      ROS_FATAL_NAMED(
          kLogger, "%s",
          coactive::damagedStoreMessage(settings->store_dir, checked.value(), coactive::storeToolCommand()).c_str());
    } else {
      ROS_FATAL_NAMED(kLogger, "weight store %s: %s", settings->store_dir.c_str(), store.status().toString().c_str());
    }
    return 1;
  }
  const coactive::RecoveryReport& report = store.value()->recoveryReport();
  if (report.clean()) {
    ROS_INFO_NAMED(kLogger, "weight store %s: %s", settings->store_dir.c_str(), report.summary().c_str());
  } else {
    ROS_WARN_NAMED(kLogger, "weight store %s: %s", settings->store_dir.c_str(), report.summary().c_str());
  }
  // The store records which learner its weights were learned with (learner_service.h, LearnerRecord).
  const coactive::LearnerRecord learner = coactive::LearnerRecord::of(settings->service);
  std::string previous;
  const coactive::Status recorded = coactive::reconcileLearnerRecord(
      settings->store_dir, learner, !store.value()->profiles().empty(), settings->allow_learner_change, &previous);
  if (!recorded.ok()) {
    ROS_FATAL_NAMED(kLogger, "%s", recorded.toString().c_str());
    return 1;
  }
  if (!previous.empty()) {
    ROS_WARN_NAMED(kLogger, "learner changed (allow_learner_change): the store's weights were learned with %s",
                   previous.c_str());
  }
  ROS_INFO_NAMED(kLogger, "learner %s (feature scales %s)", learner.learner.c_str(), learner.scales_digest.c_str());
  coactive::KeptCorrectionSettings kept_settings;
  kept_settings.max_per_task = settings->max_kept_per_task;
  auto kept = coactive::KeptCorrections::open(settings->store_dir + "/kept_corrections", kept_settings);
  if (!kept.ok()) {
    ROS_FATAL_NAMED(kLogger, "%s", kept.status().toString().c_str());
    return 1;
  }
  auto service =
      std::make_shared<coactive::LearnerService>(std::move(store).value(), settings->service, std::move(kept).value());
  coactive::LearnerRos ros_glue(nh, service, settings->max_request_bytes);
  ros::AsyncSpinner spinner(settings->threads);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
