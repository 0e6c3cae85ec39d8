#pragma once
// Parameter names of the learner node (relative, private). The node and service names are in coactive_ros/names.h
// (advertised on the node's private handle, so with the default node name they are /coactive_learner/rank etc.).

#include "coactive_ros/names.h"

namespace coactive {
namespace learner_names {

// Private parameters (all optional; checked at start, a wrong type or range stops the node naming the key).
constexpr char kStoreDirParam[] = "store_dir";                  ///< string; default $ROS_HOME/coactive_learner
constexpr char kThreadsParam[] = "threads";                     ///< int 1..64, AsyncSpinner threads (default 4)
constexpr char kMaxTrajectoriesParam[] = "max_trajectories";    ///< int >= 1, candidates per rank call
constexpr char kMaxWaypointsParam[] = "max_waypoints";          ///< int >= 2, waypoints per trajectory
constexpr char kMaxObjectsParam[] = "max_objects";              ///< int >= 0, scene objects
constexpr char kMaxJointsParam[] = "max_joints";                ///< int >= 1, joints of the chain
constexpr char kStartToleranceParam[] = "start_tolerance";      ///< double > 0, rad: trajectory start vs scene start
constexpr char kSnapshotEveryParam[] = "snapshot_every";        ///< int >= 0, store records between snapshots
constexpr char kTieSeedParam[] = "tie_seed";                    ///< int >= 0, seed of the tie-break order
constexpr char kFeatureWaypointsParam[] = "feature_waypoints";  ///< int, N of the features (multiple of 3, >= 6)
constexpr char kTauParam[] = "tau";                             ///< double > 0, m: phi_O proximity threshold
/// bool; true = the straightforward reference feature code (for benchmarks only; same features, slower).
constexpr char kReferenceFeaturesParam[] = "reference_features";
// The weight store (weight_store.h):
/// int 1024..1073741824: largest serialized SubmitFeedback request (the journal keeps it whole); default 4 MiB.
constexpr char kMaxFeedbackBytesParam[] = "max_feedback_bytes";
/// int >= 0: archived journals (archive/ of the store) kept, oldest pruned first; 0 = no limit (default 100).
constexpr char kArchiveMaxJournalsParam[] = "archive_max_journals";
/// int >= 0: MiB of archived journals kept, oldest pruned first; 0 = no limit (default 1024).
constexpr char kArchiveMaxMegabytesParam[] = "archive_max_megabytes";
/// int 0..1000000: feedback request ids remembered for idempotency (default 1000; 0 = none).
constexpr char kRequestIdWindowParam[] = "request_id_window";
/// int 1024..1073741824: largest serialized request of any service, bytes; a bigger one is refused with
/// REQUEST_TOO_LARGE before it is decoded (default 128 MiB, as planner_node's ~max_request_bytes).
constexpr char kMaxRequestBytesParam[] = "max_request_bytes";
/// int 0..1000: accepted corrections (ZERO_G, INTERACTIVE) kept per profile and task in <store_dir>/kept_corrections
/// and offered by get_kept_corrections (default 4; 0 keeps none).
constexpr char kMaxKeptPerTaskParam[] = "max_kept_per_task";
/// string, the update rule: "tpp" (default, the paper's) or "tpp_scaled" (needs feature_scales); tpp_variants.h.
constexpr char kLearnerParam[] = "learner";
/// list of kFeatureDim numbers >= 0, the fixed scales of tpp_scaled (config/feature_scales.yaml holds the shipped
/// ones, loaded by learner.launch).
constexpr char kFeatureScalesParam[] = "feature_scales";
/// bool (default false): continue a store whose LEARNER record names another rule or other scales.
constexpr char kAllowLearnerChangeParam[] = "allow_learner_change";

}  // namespace learner_names
}  // namespace coactive
