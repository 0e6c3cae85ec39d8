#pragma once
// The evaluation's cached candidate sets: the trajectories the planner library sampled once per task, stored so that
// every evaluation run ranks exactly the same candidates. ROS-free.
//
// File format (one file per task, results/cache/<setting>/<task>.cand, native little-endian as on x86-64):
//   "COACTIVE-CANDIDATES v1\n"; u32 key length, key bytes; u32 trajectory count; per trajectory: strings id,
//   scene_id, generator (u32 length + bytes), u32 joint count + joint names, u32 waypoint count, and per waypoint
//   f64 time, f64 positions[joints], tool and object as 12 f64 each (translation, then the rotation row-major),
//   shoulder, elbow, wrist as 3 f64 each; finally u64 FNV-1a of every byte before it.
// The key (cacheKey) names the task file's content hash and the sampling request, so a stale cache is detected
// instead of silently used. Files are written to a temporary name and renamed, so a reader never sees a torn file.
// Thread safety: pure functions; distinct paths may be written concurrently.

#include <cstdint>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_sim/task_suite.h"

namespace coactive {
namespace sim {

/// How a candidate set is sampled.
struct CandidateSpec {
  int count = 80;             ///< trajectories per task
  std::uint32_t seed = 1;     ///< sampler seed
  double time_budget = 60.0;  ///< seconds per task
  int num_waypoints = 30;
};

/// The evaluation's default: about as many candidates per task as the paper's expert labelled (1300 trajectories
/// over 16 grocery tasks, 2100 over 35 household tasks): 80 per grocery task, 60 per household task.
CandidateSpec defaultCandidateSpec(const std::string& setting);

/// "task=<name>;hash=<hex>;robot=<hex>;times=ns;count=..;seed=..;waypoints=..": what the cached set was made from.
std::string cacheKey(const TaskInfo& task, const CandidateSpec& spec, std::uint64_t urdf_hash);

/// Hash of the sampler's default generator mix (names and shares), part of the key: candidates sampled with another
/// mix are stale. Other sampler settings (IK, resolution) are not in it.
std::uint64_t samplerFingerprint();

/// Empty when `key` was made from this task file, robot model and generator mix (any count or seed), else the reason
/// it is stale.
std::string staleReason(const std::string& key, const TaskInfo& task, std::uint64_t urdf_hash);

/// `seconds` as a ROS message carries it (ros::Duration: whole seconds and rounded nanoseconds, back to a double).
double toNanosecondTime(double seconds);
/// Rounds every waypoint time to the nanosecond, so that a cached set equals what planner_node sends over ROS and
/// the online mode sees exactly the offline candidates. coactive_candidates applies it before writing.
void roundTimesToNanoseconds(std::vector<Trajectory>* trajectories);

/// <cache_dir>/<setting>/<task name>.cand.
std::string cachePath(const std::string& cache_dir, const TaskInfo& task);

Status writeCandidates(const std::string& path, const std::string& key, const std::vector<Trajectory>& trajectories);

struct CachedCandidates {
  std::string key;
  std::vector<Trajectory> trajectories;
};

/// kStoreError naming the file for a missing, torn or corrupt file ("regenerate with make candidates").
Result<CachedCandidates> readCandidates(const std::string& path);

}  // namespace sim
}  // namespace coactive
