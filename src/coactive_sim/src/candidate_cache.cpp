#include "coactive_sim/candidate_cache.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coactive_planner/sampler.h"

namespace coactive {
namespace sim {
namespace {

constexpr char kMagic[] = "COACTIVE-CANDIDATES v1\n";
constexpr std::uint32_t kMaxCount = 1u << 20;

class Writer {
 public:
  void u32(std::uint32_t v) { raw(&v, sizeof(v)); }
  void u64(std::uint64_t v) { raw(&v, sizeof(v)); }
  void f64(double v) { raw(&v, sizeof(v)); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void pose(const Eigen::Isometry3d& p) {
    for (int i = 0; i < 3; ++i) f64(p.translation()[i]);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) f64(p.linear()(r, c));
    }
  }
  void vec3(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void raw(const void* data, std::size_t n) { bytes_.append(static_cast<const char*>(data), n); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes, std::size_t end) : bytes_(bytes), end_(end) {}
  bool u32(std::uint32_t* v) { return raw(v, sizeof(*v)); }
  bool f64(double* v) { return raw(v, sizeof(*v)); }
  bool str(std::string* s) {
    std::uint32_t n = 0;
    if (!u32(&n) || n > end_ - pos_) return false;
    s->assign(bytes_, pos_, n);
    pos_ += n;
    return true;
  }
  bool pose(Eigen::Isometry3d* p) {
    *p = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 3; ++i) {
      if (!f64(&p->translation()[i])) return false;
    }
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        if (!f64(&p->linear()(r, c))) return false;
      }
    }
    return true;
  }
  bool vec3(Eigen::Vector3d* v) { return f64(&(*v)[0]) && f64(&(*v)[1]) && f64(&(*v)[2]); }
  bool raw(void* out, std::size_t n) {
    if (n > end_ - pos_) return false;
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  std::size_t position() const { return pos_; }
  void seek(std::size_t p) { pos_ = p; }

 private:
  const std::string& bytes_;
  std::size_t end_;
  std::size_t pos_ = 0;
};

}  // namespace

CandidateSpec defaultCandidateSpec(const std::string& setting) {
  CandidateSpec spec;
  spec.count = setting == "household" ? 60 : 80;
  return spec;
}

std::uint64_t samplerFingerprint() {
  std::string mix;
  for (const GeneratorShare& share : SamplerSettings{}.generators) {
    char buffer[128];
    std::snprintf(buffer, sizeof(buffer), "%s:%.17g,", share.name.c_str(), share.weight);
    mix += buffer;
  }
  return fnv1a(mix);
}

std::string cacheKey(const TaskInfo& task, const CandidateSpec& spec, std::uint64_t urdf_hash) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "task=%s;hash=%016llx;robot=%016llx;sampler=%016llx;times=ns;count=%d;seed=%u;waypoints=%d",
                task.name.c_str(), static_cast<unsigned long long>(task.content_hash),
                static_cast<unsigned long long>(urdf_hash), static_cast<unsigned long long>(samplerFingerprint()),
                spec.count, spec.seed, spec.num_waypoints);
  return buffer;
}

std::string staleReason(const std::string& key, const TaskInfo& task, std::uint64_t urdf_hash) {
  const std::string want = cacheKey(task, CandidateSpec{}, urdf_hash);
  const std::string prefix = want.substr(0, want.find(";count="));
  if (key.compare(0, prefix.size(), prefix) != 0 || key.size() == prefix.size() || key[prefix.size()] != ';') {
    return "made for '" + key + "', the task file, robot model or sampler's generator mix is now '" + prefix + "'";
  }
  return "";
}

double toNanosecondTime(double seconds) {
  if (!std::isfinite(seconds)) return seconds;
  // ros::Duration(double) then toSec(): whole seconds by floor, the rest rounded to nanoseconds.
  std::int64_t sec = static_cast<std::int64_t>(std::floor(seconds));
  std::int64_t nsec = std::llround((seconds - static_cast<double>(sec)) * 1e9);
  sec += nsec / 1000000000;
  nsec %= 1000000000;
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
}

void roundTimesToNanoseconds(std::vector<Trajectory>* trajectories) {
  for (Trajectory& t : *trajectories) {
    for (Waypoint& w : t.waypoints) w.time = toNanosecondTime(w.time);
  }
}

std::string cachePath(const std::string& cache_dir, const TaskInfo& task) {
  return (std::filesystem::path(cache_dir) / task.setting / (task.name + ".cand")).string();
}

Status writeCandidates(const std::string& path, const std::string& key, const std::vector<Trajectory>& trajectories) {
  Writer w;
  w.raw(kMagic, std::strlen(kMagic));
  w.str(key);
  w.u32(static_cast<std::uint32_t>(trajectories.size()));
  for (const Trajectory& t : trajectories) {
    w.str(t.id);
    w.str(t.scene_id);
    w.str(t.generator);
    w.u32(static_cast<std::uint32_t>(t.joint_names.size()));
    for (const std::string& name : t.joint_names) w.str(name);
    w.u32(static_cast<std::uint32_t>(t.waypoints.size()));
    for (const Waypoint& wp : t.waypoints) {
      if (static_cast<std::size_t>(wp.positions.size()) != t.joint_names.size()) {
        return Status::error(StatusCode::kWrongJointCount,
                             path + ": trajectory " + t.id + " has waypoints whose joint count differs from its names");
      }
      w.f64(wp.time);
      for (int i = 0; i < wp.positions.size(); ++i) w.f64(wp.positions[i]);
      w.pose(wp.tool);
      w.pose(wp.object);
      w.vec3(wp.shoulder);
      w.vec3(wp.elbow);
      w.vec3(wp.wrist);
    }
  }
  w.u64(fnv1a(w.bytes()));

  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    out.flush();
    if (!out) return Status::error(StatusCode::kStoreError, "cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Status::error(StatusCode::kStoreError, "cannot rename " + tmp + " to " + path + ": " + ec.message());
  return Status::success();
}

Result<CachedCandidates> readCandidates(const std::string& path) {
  auto corrupt = [&](const std::string& why) {
    return Status::error(StatusCode::kStoreError, path + ": " + why + " (regenerate with `make candidates`)");
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) return corrupt("missing candidate cache");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const std::size_t magic = std::strlen(kMagic);
  if (bytes.size() < magic + 8 || bytes.compare(0, magic, kMagic) != 0) return corrupt("not a candidate cache file");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != fnv1a(bytes.substr(0, bytes.size() - 8))) return corrupt("checksum mismatch (torn or corrupt file)");

  Reader r(bytes, bytes.size() - 8);
  r.seek(magic);
  std::string key;
  std::uint32_t count = 0;
  if (!r.str(&key) || !r.u32(&count) || count > kMaxCount) return corrupt("bad header");
  std::vector<Trajectory> trajectories(count);
  for (Trajectory& t : trajectories) {
    std::uint32_t joints = 0, waypoints = 0;
    if (!r.str(&t.id) || !r.str(&t.scene_id) || !r.str(&t.generator) || !r.u32(&joints) || joints > 64) {
      return corrupt("bad trajectory header");
    }
    t.joint_names.resize(joints);
    for (std::string& name : t.joint_names) {
      if (!r.str(&name)) return corrupt("bad joint name");
    }
    if (!r.u32(&waypoints) || waypoints > kMaxCount) return corrupt("bad waypoint count");
    t.waypoints.resize(waypoints);
    for (Waypoint& wp : t.waypoints) {
      wp.positions.resize(joints);
      bool ok = r.f64(&wp.time);
      for (std::uint32_t i = 0; ok && i < joints; ++i) ok = r.f64(&wp.positions[i]);
      ok = ok && r.pose(&wp.tool) && r.pose(&wp.object) && r.vec3(&wp.shoulder) && r.vec3(&wp.elbow) &&
           r.vec3(&wp.wrist);
      if (!ok) return corrupt("truncated waypoint in trajectory " + t.id);
    }
  }
  if (r.position() != bytes.size() - 8) return corrupt("trailing bytes");
  return CachedCandidates{key, std::move(trajectories)};
}

}  // namespace sim
}  // namespace coactive
