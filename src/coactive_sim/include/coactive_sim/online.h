#pragma once
// The evaluation's online mode: the same protocol as the offline harness, with the candidates sampled by
// planner_node (SampleTrajectories) and the ranking and learning done by learner_node (RankTrajectories,
// SubmitFeedback, ResetWeights) through their ROS services. ROS glue (roscpp); the protocol itself is
// protocolSession() of the ROS-free harness, so both modes give the same numbers when the services agree with the
// libraries.
// Thread safety: a ServiceRanker and the functions here use their own service clients; use one per thread.

#include <ros/ros.h>

#include <string>
#include <vector>

#include "coactive_learner/ranker.h"
#include "coactive_planner/scene.h"
#include "coactive_planner/status.h"
#include "coactive_planner/trajectory.h"
#include "coactive_sim/candidate_cache.h"
#include "coactive_sim/evaluation.h"

namespace coactive {
namespace sim {

/// Where the nodes' services live (their private namespaces).
struct ServiceNames {
  std::string planner = "/coactive_planner";
  std::string learner = "/coactive_learner";
  double wait_seconds = 30.0;  ///< how long to wait for a service to appear
};

/// Samples `spec.count` trajectories for `scene` with seed `spec.seed` through planner_node. The status names the
/// service and its status when the call or the node fails.
Result<std::vector<Trajectory>> sampleThroughPlanner(ros::NodeHandle& nh, const ServiceNames& names, const Scene& scene,
                                                     const CandidateSpec& spec);

/// A Ranker whose scores are learner_node's for one profile and whose updates are the node's feedback service.
/// Only re-rank preferences between candidates can be sent (the node learns from trajectories, not features).
/// score() throws std::runtime_error naming the service when a call fails (Ranker::score has no status).
class ServiceRanker : public Ranker {
 public:
  ServiceRanker(ros::NodeHandle nh, ServiceNames names, std::string profile);

  std::string name() const override { return "tpp_online"; }
  void score(const CandidateSet& candidates, Eigen::VectorXd* scores) const override;
  /// SubmitFeedback(RERANK) with the two candidates' trajectories; kInvalidArgument for a preference whose
  /// trajectories are not candidates.
  Status update(const CandidateSet& candidates, const Preference& preference) override;
  /// ResetWeights for the profile (a profile the node does not know has zero weights already); throws
  /// std::runtime_error when the call fails.
  void reset() override;

  /// The node's own order from the last score() call (to check it against the local tie-break).
  const std::vector<std::uint32_t>& lastNodeOrder() const { return last_order_; }
  std::uint64_t weightVersion() const { return version_; }

 private:
  ros::NodeHandle nh_;
  ServiceNames names_;
  std::string profile_;
  mutable std::vector<std::uint32_t> last_order_;
  mutable std::uint64_t version_ = 0;
};

/// The online mode: for each task file in `task_paths`, samples candidates through planner_node, makes the EvalTask
/// (s* with `limits`), and runs protocolSession() for every seed with a ServiceRanker of `profile` (reset first).
/// Returns one CurveRow per evaluated ranking (experiment "online").
Result<std::vector<CurveRow>> runOnline(ros::NodeHandle& nh, const ServiceNames& names,
                                        const std::vector<std::string>& task_paths, const CandidateSpec& spec,
                                        const JointLimitTable& limits, const EvalSettings& settings,
                                        const std::string& profile);

}  // namespace sim
}  // namespace coactive
