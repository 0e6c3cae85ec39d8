#pragma once
// CoactiveServices over ROS: the planner's and the learner's services (coactive_ros/names.h) through
// ros::ServiceClient — the one client of those services in the stack (the marker server, the demo person, the
// simulated robot and the online evaluation use it).
// Every call resolves the service in the node handle's namespace, waits up to `wait_timeout` for it to appear and
// reports a missing service, a failed call and a refused request as a Status naming the service; nothing throws.
// A read-only call (sample, rank, correct, kept corrections) that fails in transport is retried twice; a feedback
// or a reset is never retried, so it cannot be applied twice.
// Threading: each call blocks the calling thread until the service answers; one instance per thread.

#include <ros/ros.h>

#include <string>
#include <vector>

#include "coactive_core/services.h"

namespace coactive {

/// Where the nodes' services live: the namespaces the planner and the learner advertise them in (their private
/// handles), resolved relative to the client's node handle.
struct ServiceNames {
  std::string planner = "coactive_planner";
  std::string learner = "coactive_learner";
  std::string proposer = "coactive_proposer";
  double wait_timeout = 30.0;  ///< s to wait for a service that does not exist (yet)
};

class RosServices : public CoactiveServices {
 public:
  RosServices(ros::NodeHandle nh, ServiceNames names = {});

  /// Waits up to `timeout` seconds for every planner and learner service; the Status names the first one missing.
  Status waitForServices(double timeout);

  Result<std::vector<Trajectory>> sampleTrajectories(const Scene& scene, const SamplingSettings& settings) override;
  Result<TrajectoryRanking> rankTrajectories(const std::string& profile, const Scene& scene,
                                             const std::vector<Trajectory>& candidates) override;
  Result<std::uint64_t> submitFeedback(const std::string& profile, const Scene& scene, const Trajectory& shown,
                                       const Trajectory& better, FeedbackType type) override;
  Result<CorrectionResult> correctWaypoints(const Scene& scene, const Trajectory& trajectory,
                                            const CorrectionRequest& request) override;
  Result<std::uint64_t> resetWeights(const std::string& profile) override;
  Result<std::vector<Trajectory>> keptCorrections(const std::string& profile, const Scene& scene) override;
  /// proposer_node's ~propose (read-only: retried like the other queries).
  Result<std::vector<Trajectory>> proposeTrajectories(const std::string& profile, const Scene& scene,
                                                      const std::vector<Trajectory>& seeds,
                                                      const std::vector<std::vector<std::size_t>>& held,
                                                      std::uint32_t seed) override;

  /// The resolved name of a planner or learner service, e.g. "/coactive_planner/sample_trajectories".
  std::string plannerService(const std::string& service) const;
  std::string learnerService(const std::string& service) const;

 private:
  /// `read_only`: a transport failure is retried (kReadOnlyAttempts in all, kRetryDelay s apart).
  template <typename Srv>
  Status call(const std::string& name, Srv* srv, bool read_only = false);
  static constexpr int kReadOnlyAttempts = 3;
  static constexpr double kRetryDelay = 0.5;

  ros::NodeHandle nh_;
  ServiceNames names_;
};

}  // namespace coactive
