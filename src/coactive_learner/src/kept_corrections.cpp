#include "coactive_learner/kept_corrections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "byte_codec.h"
#include "coactive_learner/store_format.h"
#include "coactive_learner/store_io.h"

namespace coactive {
namespace {

namespace io = store::io;
using codec::ByteReader;
using codec::ByteWriter;

constexpr char kMagic[] = "CKPT";
constexpr std::uint16_t kFormat = 1;
constexpr std::size_t kHeaderSize = 16;
constexpr char kSuffix[] = ".kept";
// Far above any real task file (a few corrections of tens of waypoints); a larger claim is damage.
constexpr std::uint32_t kMaxBody = 256u << 20;
constexpr std::uint32_t kMaxCount = 1u << 20;

/// FNV-1a, 64 bit.
class Hash {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value_ = (value_ ^ p[i]) * 0x100000001b3ull;
  }
  void text(const std::string& s) {
    number(static_cast<std::int64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void number(std::int64_t v) { bytes(&v, sizeof v); }
  /// Rounded to 1e-5, so that one scene converted twice hashes the same.
  void real(double v) { number(std::isfinite(v) ? std::llround(v * 1e5) : INT64_MIN); }
  void pose(const Eigen::Isometry3d& pose) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) real(pose.matrix()(r, c));
  }
  void shape(const Shape& shape) {
    number(static_cast<std::int64_t>(shape.type));
    for (int i = 0; i < 3; ++i) real(shape.dimensions[i]);
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 0xcbf29ce484222325ull;
};

void writeString(ByteWriter& w, const std::string& s) {
  w.u32(static_cast<std::uint32_t>(s.size()));
  w.bytes(s.data(), s.size());
}

bool readString(ByteReader& r, std::string* out) {
  const std::uint32_t n = r.u32();
  if (!r.ok() || n > r.remaining()) return false;
  *out = r.str(n);
  return r.ok();
}

void writePose(ByteWriter& w, const Eigen::Isometry3d& pose) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) w.f64(pose.matrix()(r, c));
}

Eigen::Isometry3d readPose(ByteReader& r) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 4; ++c) pose.matrix()(row, c) = r.f64();
  return pose;
}

void writePoint(ByteWriter& w, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) w.f64(p[i]);
}

Eigen::Vector3d readPoint(ByteReader& r) {
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) p[i] = r.f64();
  return p;
}

void encodeTrajectoryTo(ByteWriter& w, const Trajectory& t) {
  writeString(w, t.id);
  writeString(w, t.scene_id);
  writeString(w, t.generator);
  w.u32(static_cast<std::uint32_t>(t.joint_names.size()));
  for (const std::string& name : t.joint_names) writeString(w, name);
  w.u32(static_cast<std::uint32_t>(t.waypoints.size()));
  for (const Waypoint& p : t.waypoints) {
    w.f64(p.time);
    for (Eigen::Index j = 0; j < p.positions.size(); ++j) w.f64(p.positions[j]);
    // Velocities and accelerations: a flag (0: not known, 1: one value per joint each).
    const bool rates = p.velocities.size() == p.positions.size() && p.accelerations.size() == p.positions.size();
    w.u8(rates ? 1 : 0);
    for (Eigen::Index j = 0; rates && j < p.positions.size(); ++j) w.f64(p.velocities[j]);
    for (Eigen::Index j = 0; rates && j < p.positions.size(); ++j) w.f64(p.accelerations[j]);
    writePose(w, p.tool);
    writePose(w, p.object);
    writePoint(w, p.shoulder);
    writePoint(w, p.elbow);
    writePoint(w, p.wrist);
  }
}

bool decodeTrajectoryFrom(ByteReader& r, Trajectory* t) {
  if (!readString(r, &t->id) || !readString(r, &t->scene_id) || !readString(r, &t->generator)) return false;
  const std::uint32_t joints = r.u32();
  if (!r.ok() || joints > r.remaining() / 4) return false;
  t->joint_names.resize(joints);
  for (std::string& name : t->joint_names) {
    if (!readString(r, &name)) return false;
  }
  const std::uint32_t waypoints = r.u32();
  const std::size_t waypoint_bytes = 8 * (1 + static_cast<std::size_t>(joints) + 12 + 12 + 9) + 1;
  if (!r.ok() || waypoints > r.remaining() / waypoint_bytes) return false;
  t->waypoints.resize(waypoints);
  for (Waypoint& p : t->waypoints) {
    p.time = r.f64();
    p.positions.resize(joints);
    for (std::uint32_t j = 0; j < joints; ++j) p.positions[j] = r.f64();
    const std::uint8_t rates = r.u8();
    if (rates > 1) return false;
    if (rates == 1) {
      if (joints > r.remaining() / 16) return false;
      p.velocities.resize(joints);
      p.accelerations.resize(joints);
      for (std::uint32_t j = 0; j < joints; ++j) p.velocities[j] = r.f64();
      for (std::uint32_t j = 0; j < joints; ++j) p.accelerations[j] = r.f64();
    }
    p.tool = readPose(r);
    p.object = readPose(r);
    p.shoulder = readPoint(r);
    p.elbow = readPoint(r);
    p.wrist = readPoint(r);
  }
  return r.ok();
}

std::string encodeTask(const std::string& scene_id, const std::vector<KeptCorrection>& entries) {
  std::string body;
  ByteWriter b(&body);
  writeString(b, scene_id);
  b.u32(static_cast<std::uint32_t>(entries.size()));
  for (const KeptCorrection& e : entries) {
    b.u64(e.weight_version);
    b.u64(e.scene_fingerprint);
    encodeTrajectoryTo(b, e.trajectory);
  }
  std::string file;
  ByteWriter w(&file);
  w.magic(kMagic);
  w.u16(kFormat);
  w.u16(0);
  w.u32(static_cast<std::uint32_t>(body.size()));
  w.u32(store::crc32(body.data(), body.size()));
  file += body;
  return file;
}

/// kStoreError naming what is wrong, for a file that is not what encodeTask wrote.
Status decodeTask(const std::string& bytes, std::string* scene_id, std::vector<KeptCorrection>* entries) {
  auto damage = [](const std::string& why) { return Status::error(StatusCode::kStoreError, why); };
  ByteReader h(bytes, 0, bytes.size());
  if (bytes.size() < kHeaderSize || !h.magic(kMagic)) return damage("not a kept-corrections file (magic)");
  const std::uint16_t format = h.u16();
  h.u16();
  const std::uint32_t length = h.u32();
  const std::uint32_t crc = h.u32();
  if (format != kFormat) return damage("format " + std::to_string(format) + " is not 1");
  if (length > kMaxBody || length != bytes.size() - kHeaderSize) {
    return damage("body length " + std::to_string(length) + " does not match the file's " +
                  std::to_string(bytes.size() - kHeaderSize) + " bytes");
  }
  if (store::crc32(bytes.data() + kHeaderSize, length) != crc) return damage("body fails its CRC");
  ByteReader r(bytes, kHeaderSize, bytes.size());
  if (!readString(r, scene_id)) return damage("truncated scene id");
  const std::uint32_t count = r.u32();
  if (!r.ok() || count > kMaxCount) return damage("bad entry count");
  entries->assign(count, KeptCorrection());
  for (KeptCorrection& e : *entries) {
    e.weight_version = r.u64();
    e.scene_fingerprint = r.u64();
    if (!decodeTrajectoryFrom(r, &e.trajectory)) return damage("truncated or malformed entry");
  }
  if (r.remaining() != 0) return damage(std::to_string(r.remaining()) + " bytes after the last entry");
  return Status::success();
}

}  // namespace

std::uint64_t sceneFingerprint(const Scene& scene) {
  Hash h;
  h.text(scene.frame_id);
  h.number(static_cast<std::int64_t>(scene.joint_names.size()));
  for (const std::string& name : scene.joint_names) h.text(name);
  h.number(scene.start.size());
  for (Eigen::Index j = 0; j < scene.start.size(); ++j) h.real(scene.start[j]);
  h.pose(scene.goal);
  h.number(static_cast<std::int64_t>(scene.objects.size()));
  for (const SceneObject& o : scene.objects) {
    h.text(o.id);
    h.shape(o.shape);
    h.pose(o.pose);
    h.number(static_cast<std::int64_t>(o.attributes.to_ulong()));
    h.number(o.is_table ? 1 : 0);
    h.number(o.is_human ? 1 : 0);
  }
  h.shape(scene.held.shape);
  h.pose(scene.held.grasp);
  h.number(static_cast<std::int64_t>(scene.held.attributes.to_ulong()));
  return h.value();
}

std::string encodeKeptTrajectory(const Trajectory& trajectory) {
  std::string bytes;
  ByteWriter w(&bytes);
  encodeTrajectoryTo(w, trajectory);
  return bytes;
}

Result<Trajectory> decodeKeptTrajectory(const std::string& bytes) {
  ByteReader r(bytes, 0, bytes.size());
  Trajectory t;
  if (!decodeTrajectoryFrom(r, &t) || r.remaining() != 0) {
    return Status::error(StatusCode::kStoreError, "malformed kept trajectory");
  }
  return t;
}

Result<std::unique_ptr<KeptCorrections>> KeptCorrections::open(const std::string& directory,
                                                               KeptCorrectionSettings settings) {
  if (directory.empty()) return Status::error(StatusCode::kInvalidArgument, "the kept-corrections directory is empty");
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec || !std::filesystem::is_directory(directory, ec)) {
    return Status::error(StatusCode::kStoreError, "cannot create the kept-corrections directory " + directory);
  }
  // A .tmp is a write a crash interrupted: never part of the state (the file it was to replace is intact).
  for (auto it = std::filesystem::recursive_directory_iterator(directory, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->is_regular_file(ec) && name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) {
      std::error_code removed;
      std::filesystem::remove(it->path(), removed);
    }
  }
  return std::unique_ptr<KeptCorrections>(new KeptCorrections(directory, settings));
}

std::string KeptCorrections::profileDirectory(const std::string& profile) const { return directory_ + "/" + profile; }

std::string KeptCorrections::fileName(const std::string& scene_id) const {
  Hash h;
  h.text(scene_id);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.value()));
  return std::string(hex) + kSuffix;
}

Result<std::vector<KeptCorrection>> KeptCorrections::readTask(const std::string& profile_dir, const std::string& name,
                                                              std::string* scene_id, bool* moved_aside) const {
  if (moved_aside) *moved_aside = false;
  const std::string path = profile_dir + "/" + name;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::vector<KeptCorrection>();
  std::string bytes;
  Status status = io::readFile(path, &bytes);
  if (!status.ok()) return status;
  std::vector<KeptCorrection> entries;
  status = decodeTask(bytes, scene_id, &entries);
  if (status.ok()) return entries;
  const std::string aside = io::quarantineName(profile_dir, name);
  const Status moved = io::renameDurably(profile_dir, name, profile_dir, aside, nullptr);
  if (moved_aside) *moved_aside = moved.ok();
  return Status::error(StatusCode::kStoreError,
                       "kept corrections " + path + " are damaged (" + status.message + "); " +
                           (moved.ok() ? "moved aside to " + aside : "could not move them aside: " + moved.message) +
                           ", the task starts its kept corrections afresh");
}

Status KeptCorrections::writeTask(const std::string& profile_dir, const std::string& name, const std::string& scene_id,
                                  const std::vector<KeptCorrection>& entries) const {
  std::error_code ec;
  const bool created = !std::filesystem::is_directory(profile_dir, ec);
  if (created) {
    std::filesystem::create_directories(profile_dir, ec);
    if (ec) return Status::error(StatusCode::kStoreError, "cannot create " + profile_dir + ": " + ec.message());
  }
  io::AtomicWrite written = io::writeFileAtomically(profile_dir, name, encodeTask(scene_id, entries), nullptr);
  if (!written.status.ok()) return written.status;
  return created ? io::syncDirectory(directory_, nullptr) : Status::success();
}

Status KeptCorrections::keep(const std::string& profile, const Scene& scene, const Trajectory& trajectory,
                             std::uint64_t weight_version) {
  if (settings_.max_per_task == 0) return Status::success("keeping corrections is off");
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string profile_dir = profileDirectory(profile);
  const std::string name = fileName(scene.id);
  std::string stored_id;
  bool moved_aside = false;
  Result<std::vector<KeptCorrection>> read = readTask(profile_dir, name, &stored_id, &moved_aside);
  std::vector<KeptCorrection> entries;
  if (read.ok()) {
    if (!stored_id.empty() && stored_id != scene.id) {
      return Status::error(StatusCode::kStoreError, "kept corrections: scene ids " + stored_id + " and " + scene.id +
                                                        " share the file " + name + " (hash collision)");
    }
    entries = std::move(read).value();
  } else if (!moved_aside) {
    return read.status();  // unreadable, and still in place: change nothing
  }                        // else the damaged file is set aside: the task starts afresh
  entries.erase(std::remove_if(entries.begin(), entries.end(),
                               [&](const KeptCorrection& e) { return e.trajectory.id == trajectory.id; }),
                entries.end());
  entries.insert(entries.begin(), KeptCorrection{weight_version, sceneFingerprint(scene), trajectory});
  if (entries.size() > settings_.max_per_task) entries.resize(settings_.max_per_task);
  Status status = writeTask(profile_dir, name, scene.id, entries);
  if (status.ok() && moved_aside) status.message = read.status().message;
  return status;
}

Result<std::vector<KeptCorrection>> KeptCorrections::list(const std::string& profile, const Scene& scene) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string stored_id;
  Result<std::vector<KeptCorrection>> read =
      readTask(profileDirectory(profile), fileName(scene.id), &stored_id, nullptr);
  if (!read.ok()) return read.status();
  if (stored_id != scene.id) return std::vector<KeptCorrection>();
  const std::uint64_t fingerprint = sceneFingerprint(scene);
  std::vector<KeptCorrection> matching;
  for (KeptCorrection& e : read.value()) {
    if (e.scene_fingerprint == fingerprint) matching.push_back(std::move(e));
  }
  return matching;
}

Result<std::size_t> KeptCorrections::forgetAfter(const std::string& profile, std::uint64_t version) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string profile_dir = profileDirectory(profile);
  std::error_code ec;
  if (!std::filesystem::is_directory(profile_dir, ec)) return std::size_t{0};
  std::vector<std::string> names;
  Status status = io::listDirectory(profile_dir, &names);
  if (!status.ok()) return status;
  std::sort(names.begin(), names.end());
  std::size_t forgotten = 0;
  for (const std::string& name : names) {
    if (name.size() <= std::strlen(kSuffix) ||
        name.compare(name.size() - std::strlen(kSuffix), std::string::npos, kSuffix) != 0) {
      continue;
    }
    std::string scene_id;
    Result<std::vector<KeptCorrection>> read = readTask(profile_dir, name, &scene_id, nullptr);
    if (!read.ok()) continue;  // damaged: moved aside, nothing left to forget
    std::vector<KeptCorrection> entries = std::move(read).value();
    const std::size_t before = entries.size();
    entries.erase(std::remove_if(entries.begin(), entries.end(),
                                 [&](const KeptCorrection& e) { return e.weight_version > version; }),
                  entries.end());
    if (entries.size() == before) continue;
    status = entries.empty() ? io::removeFile(profile_dir + "/" + name, nullptr)
                             : writeTask(profile_dir, name, scene_id, entries);
    if (status.ok() && entries.empty()) status = io::syncDirectory(profile_dir, nullptr);
    if (!status.ok()) return status;
    forgotten += before - entries.size();
  }
  return forgotten;
}

}  // namespace coactive
