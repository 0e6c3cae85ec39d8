#pragma once
// The evaluation's online mode: the same protocol as the offline harness, with the candidates sampled by
// planner_node (SampleTrajectories) and the ranking and learning done by learner_node (RankTrajectories,
// SubmitFeedback, ResetWeights) through their ROS services (coactive_ros's RosServices). ROS glue; the protocol is
// protocolSession() of the ROS-free harness, so both modes give the same numbers when the services agree with the
// libraries.
// Thread safety: a ServiceRanker and the functions here use their own service clients; use one per thread.

#include <ros/ros.h>

#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_learner/ranker.h"
#include "coactive_ros/service_client.h"
#include "coactive_sim/candidate_cache.h"
#include "coactive_sim/evaluation.h"

namespace coactive {
namespace sim {

/// Samples `spec.count` trajectories for `scene` with seed `spec.seed` through planner_node (all of them, or an
/// error naming the service).
Result<std::vector<Trajectory>> sampleThroughPlanner(RosServices& services, const Scene& scene,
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
  mutable RosServices services_;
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
