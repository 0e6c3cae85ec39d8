#pragma once
// Kept corrections: the trajectories a person made with a zero-G push or a waypoint drag that the learner accepted,
// kept per profile and task so that the task offers them again (issue 11, "corrections stick"). A client adds them
// to the task's sampled candidates before it ranks, so a person who fixed a trajectory sees it, or something the
// learned score ranks higher, on top the next time. ROS-free; the learner node keeps them beside its weight store.
//
// Files, below the directory given to open() (the node uses <store_dir>/kept_corrections):
//   <profile>/<h>.kept      the corrections of one task (scene id) of one profile; <h> is 16 hex digits of a hash of
//                           the scene id, and the file names the id itself
//   <profile>/<h>.kept.tmp  a file being written; one left by a crash is deleted by open()
//   *.corrupt-<n>           a file that failed its checks, moved aside when it was read
// A file is "CKPT" | u16 format 1 | u16 0 | u32 body length | u32 crc32(body) | body, the body the scene id and the
// entries newest first, each with the weight version its feedback created, the fingerprint of the scene it was made
// in and the trajectory (every waypoint's time, joint positions, velocities and accelerations when known, tool and
// object poses, arm points). Files are written whole (write .tmp, fsync, rename, fsync the directory), so a crash
// leaves the old or the new file.
//
// Which corrections a scene is offered: those of its id made in a scene with the same content (sceneFingerprint:
// frame, start configuration, goal, objects and held object, to 10 µm / 1e-5), so a correction is never offered
// among objects that moved. Each task keeps at most `max_per_task`, newest first; keeping one with the id of one
// already kept replaces it.
//
// Threading: every method may be called from any thread (one mutex).
// Failure: a method that returns an error changed nothing on disk; a damaged file is moved aside (it is never
// read again) and reported once by list() as kStoreError; the next keep() for that task starts it afresh.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"

namespace coactive {

struct KeptCorrectionSettings {
  std::size_t max_per_task = 4;  ///< corrections kept per profile and task (scene id); 0 keeps none
};

struct KeptCorrection {
  std::uint64_t weight_version = 0;  ///< the profile's version the correction's feedback created
  std::uint64_t scene_fingerprint = 0;
  Trajectory trajectory;
};

/// A 64-bit hash of what a correction depends on in a scene: frame, joint names, start configuration, goal, every
/// object (id, shape, pose, attributes, table/human flags) and the held object (shape, grasp, attributes).
/// Lengths are rounded to 1e-5 m and matrix entries and joint values to 1e-5, so conversions of the same scene
/// agree. The scene's id, category and free-text fields are not part of it.
std::uint64_t sceneFingerprint(const Scene& scene);

class KeptCorrections {
 public:
  /// Creates the directory if needed and deletes leftover .tmp files; kStoreError if it cannot create it,
  /// kInvalidArgument for an empty path.
  static Result<std::unique_ptr<KeptCorrections>> open(const std::string& directory, KeptCorrectionSettings settings);

  const std::string& directory() const { return directory_; }
  const KeptCorrectionSettings& settings() const { return settings_; }

  /// Keeps `trajectory` as a correction `profile` made in `scene`, newest first, durably before it returns. The
  /// caller has checked the profile name (WeightStore::validateProfile) and the trajectory (for the scene).
  Status keep(const std::string& profile, const Scene& scene, const Trajectory& trajectory,
              std::uint64_t weight_version);
  /// The corrections `profile` made in a scene of this id and content, newest first.
  Result<std::vector<KeptCorrection>> list(const std::string& profile, const Scene& scene) const;
  /// Forgets every correction of `profile` whose feedback created a version above `version` (0: all of them), in
  /// every task: a reset or a rollback of the weights takes back what the corrections taught, so they are not
  /// offered again. Returns how many were forgotten.
  Result<std::size_t> forgetAfter(const std::string& profile, std::uint64_t version);

 private:
  KeptCorrections(std::string directory, KeptCorrectionSettings settings)
      : directory_(std::move(directory)), settings_(settings) {}
  std::string profileDirectory(const std::string& profile) const;
  std::string fileName(const std::string& scene_id) const;
  /// The entries of one file (none if it does not exist). Damage moves the file aside (`moved_aside` tells whether
  /// that worked) and is kStoreError, as is a file that cannot be read.
  Result<std::vector<KeptCorrection>> readTask(const std::string& profile_dir, const std::string& name,
                                               std::string* scene_id, bool* moved_aside) const;
  Status writeTask(const std::string& profile_dir, const std::string& name, const std::string& scene_id,
                   const std::vector<KeptCorrection>& entries) const;

  const std::string directory_;
  const KeptCorrectionSettings settings_;
  mutable std::mutex mutex_;
};

/// The body encoding of one trajectory (exposed for tests): decode(encode(t)) == t, and decode rejects every
/// truncation and every length field that claims more than the bytes hold.
std::string encodeKeptTrajectory(const Trajectory& trajectory);
Result<Trajectory> decodeKeptTrajectory(const std::string& bytes);

}  // namespace coactive
