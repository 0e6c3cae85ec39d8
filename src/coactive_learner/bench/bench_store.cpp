// One durable feedback (SPEC 7, target <= 5 ms): WeightStore::applyFeedback (journal append, watermark update in
// the journal header, one fdatasync; a rotation and snapshot every 100 records) beside a straightforward reference
// that rewrites a JSON file of every weight version atomically (write .tmp, fsync, rename, fsync directory) on each
// feedback, and beside the floor: a bare pwrite + fdatasync of the same size. All with w_O/w_E of 196/75 and a 16 KiB
// payload (about the serialized scene, shown and better trajectories), at a history of 10 and of 200 versions.
//
// Files go to a fresh directory under $COACTIVE_BENCH_DIR, else /tmp; the context lines say which
// directory, its file system, and whether it is the file system of the working directory (fsync costs
// depend on it).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "coactive_learner/store_io.h"
#include "coactive_learner/weight_store.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kDimObject = 196;
constexpr std::size_t kDimEnvironment = 75;
constexpr std::size_t kPayloadBytes = 16 * 1024;

std::string benchRoot() {
  const char* env = std::getenv("COACTIVE_BENCH_DIR");
  return env && *env ? env : "/tmp";
}

std::vector<std::string>& createdDirectories() {
  static std::vector<std::string> dirs;
  return dirs;
}

std::string freshDirectory() {
  std::string pattern = benchRoot() + "/coactive_bench_store_XXXXXX";
  if (!::mkdtemp(pattern.data())) return {};
  createdDirectories().push_back(pattern);
  return pattern;
}

std::string fileSystemName(const std::string& path) {
  struct statfs st {};
  if (::statfs(path.c_str(), &st) != 0) return "unknown";
  switch (static_cast<unsigned long>(st.f_type)) {
    case 0xEF53:
      return "ext2/3/4";
    case 0x01021994:
      return "tmpfs";
    case 0x58465342:
      return "xfs";
    case 0x9123683E:
      return "btrfs";
    case 0x794C7630:
      return "overlayfs";
    default: {
      char hex[32];
      std::snprintf(hex, sizeof hex, "0x%lx", static_cast<unsigned long>(st.f_type));
      return hex;
    }
  }
}

std::vector<double> delta(std::size_t n, std::size_t i) {
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = 1e-3 * static_cast<double>((i * 31 + k * 7) % 97) - 0.05;
  return v;
}

WeightStoreSettings storeSettings() {
  WeightStoreSettings s;
  s.dim_object = kDimObject;
  s.dim_environment = kDimEnvironment;
  s.snapshot_every = 100;
  return s;
}

/// A store directory holding `history` feedback versions, built once per size and copied for each run.
const std::string& templateStore(int history) {
  static std::map<int, std::string> built;
  auto it = built.find(history);
  if (it != built.end()) return it->second;
  std::string dir = freshDirectory();
  {
    auto store = WeightStore::open(dir, storeSettings());
    const std::string payload(kPayloadBytes, 'p');
    for (int i = 0; i < history; ++i) {
      store.value()->applyFeedback("alice@baxter", WeightChange::kRerank, delta(kDimObject, i),
                                   delta(kDimEnvironment, i), payload);
    }
  }
  return built.emplace(history, dir).first->second;
}

void BM_StoreDurableFeedback(benchmark::State& state) {
  const int history = static_cast<int>(state.range(0));
  const std::string dir = freshDirectory();
  fs::copy(templateStore(history), dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(dir + "/LOCK");
  auto opened = WeightStore::open(dir, storeSettings());
  if (!opened.ok()) {
    state.SkipWithError(opened.status().toString().c_str());
    return;
  }
  auto store = std::move(opened).value();
  const std::string payload(kPayloadBytes, 'q');
  const std::vector<double> d_object = delta(kDimObject, 1);
  const std::vector<double> d_environment = delta(kDimEnvironment, 2);
  for (auto _ : state) {
    auto r = store->applyFeedback("alice@baxter", WeightChange::kRerank, d_object, d_environment, payload);
    if (!r.ok()) {
      state.SkipWithError(r.status().toString().c_str());
      break;
    }
  }
  store.reset();
  fs::remove_all(dir);
}

/// The reference: all versions as JSON text, the whole file rewritten atomically on every feedback.
class JsonWeightFile {
 public:
  explicit JsonWeightFile(std::string dir) : dir_(std::move(dir)) {}

  void addVersion(const std::vector<double>& object, const std::vector<double>& environment) {
    versions_.push_back({object, environment});
  }
  bool applyFeedback(const std::vector<double>& d_object, const std::vector<double>& d_environment) {
    Version next = versions_.empty() ? Version{std::vector<double>(kDimObject), std::vector<double>(kDimEnvironment)}
                                     : versions_.back();
    for (std::size_t i = 0; i < kDimObject; ++i) next.object[i] += d_object[i];
    for (std::size_t i = 0; i < kDimEnvironment; ++i) next.environment[i] += d_environment[i];
    versions_.push_back(std::move(next));
    return save();
  }

 private:
  struct Version {
    std::vector<double> object;
    std::vector<double> environment;
  };
  static void appendArray(std::string* out, const std::vector<double>& values) {
    char number[32];
    out->push_back('[');
    for (std::size_t i = 0; i < values.size(); ++i) {
      int n = std::snprintf(number, sizeof number, i ? ",%.17g" : "%.17g", values[i]);
      out->append(number, static_cast<std::size_t>(n));
    }
    out->push_back(']');
  }
  bool save() const {
    std::string json = "{\"alice@baxter\":[";
    for (std::size_t v = 0; v < versions_.size(); ++v) {
      json += v ? ",{\"version\":" : "{\"version\":";
      json += std::to_string(v);
      json += ",\"object_object\":";
      appendArray(&json, versions_[v].object);
      json += ",\"environment\":";
      appendArray(&json, versions_[v].environment);
      json += "}";
    }
    json += "]}\n";
    return store::io::writeFileAtomically(dir_, "weights.json", json, nullptr).status.ok();
  }

  std::string dir_;
  std::vector<Version> versions_;
};

void BM_ReferenceJsonRewrite(benchmark::State& state) {
  const int history = static_cast<int>(state.range(0));
  const std::string dir = freshDirectory();
  JsonWeightFile file(dir);
  for (int i = 0; i < history; ++i) file.addVersion(delta(kDimObject, i), delta(kDimEnvironment, i));
  const std::vector<double> d_object = delta(kDimObject, 1);
  const std::vector<double> d_environment = delta(kDimEnvironment, 2);
  for (auto _ : state) {
    if (!file.applyFeedback(d_object, d_environment)) {
      state.SkipWithError("write failed");
      break;
    }
  }
  fs::remove_all(dir);
}

/// The floor: appending the bytes of one record and fdatasync, nothing else.
void BM_FloorAppendFdatasync(benchmark::State& state) {
  const std::string dir = freshDirectory();
  const std::string path = dir + "/raw.log";
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const std::string bytes(kPayloadBytes + 8 * (kDimObject + kDimEnvironment) + 90, 'r');
  std::uint64_t offset = 0;
  for (auto _ : state) {
    if (store::io::pwriteAll(fd, bytes.data(), bytes.size(), offset) != 0 || ::fdatasync(fd) != 0) {
      state.SkipWithError("write failed");
      break;
    }
    offset += bytes.size();
  }
  ::close(fd);
  fs::remove_all(dir);
}

BENCHMARK(BM_StoreDurableFeedback)->ArgName("history")->Arg(10)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReferenceJsonRewrite)->ArgName("history")->Arg(10)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FloorAppendFdatasync)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  const std::string root = coactive::benchRoot();
  struct stat here {
  }, there{};
  bool same = ::stat(".", &here) == 0 && ::stat(root.c_str(), &there) == 0 && here.st_dev == there.st_dev;
  benchmark::AddCustomContext("store_dir", root);
  benchmark::AddCustomContext("store_filesystem", coactive::fileSystemName(root));
  benchmark::AddCustomContext("same_filesystem_as_cwd", same ? "yes" : "no");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  for (const std::string& dir : coactive::createdDirectories()) std::filesystem::remove_all(dir, ec);
  return 0;
}
