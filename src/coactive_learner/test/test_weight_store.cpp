// Weight store: formats, versions and rollback, idempotent request ids, exact restart, torn tails versus damage
// (loud, never papered over), repair without version reuse, legacy stores, archive use and retention, crash windows
// of rotation and repair, failed writes, the directory lock, concurrency and SIGKILL at random points.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "coactive_learner/store_io.h"
#include "coactive_learner/store_tool.h"
#include "coactive_learner/weight_store.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "coactive_store_test_XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

std::string readBytes(const std::string& path) {
  std::string out;
  Status status = store::io::readFile(path, &out);
  EXPECT_TRUE(status.ok()) << status.toString();
  return out;
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

/// Every regular file of a directory tree and its bytes (to prove that nothing was touched).
std::map<std::string, std::string> snapshotFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename() != "LOCK") {
      files[entry.path().lexically_relative(dir).string()] = readBytes(entry.path().string());
    }
  }
  return files;
}

std::vector<std::string> namesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

WeightStoreSettings smallSettings(std::size_t snapshot_every = 0) {
  WeightStoreSettings s;
  s.dim_object = 3;
  s.dim_environment = 2;
  s.snapshot_every = snapshot_every;
  auto ticks = std::make_shared<std::atomic<std::int64_t>>(1000);
  s.clock = [ticks] { return ticks->fetch_add(1); };
  return s;
}

std::unique_ptr<WeightStore> openOk(const std::string& dir, const WeightStoreSettings& settings) {
  Result<std::unique_ptr<WeightStore>> store = WeightStore::open(dir, settings);
  EXPECT_TRUE(store.ok()) << store.status().toString();
  if (!store.ok()) return nullptr;
  return std::move(store).value();
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

using Dump = std::map<std::string, std::vector<WeightVersion>>;

Dump dumpState(const WeightStore& store) {
  Dump dump;
  for (const std::string& profile : store.profiles()) {
    std::uint64_t latest = store.latest(profile).value()->version;
    for (std::uint64_t v = 0; v <= latest; ++v) dump[profile].push_back(*store.version(profile, v).value());
  }
  return dump;
}

void expectSameState(const Dump& expected, const Dump& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (const auto& [profile, versions] : expected) {
    ASSERT_TRUE(actual.count(profile)) << profile;
    const auto& other = actual.at(profile);
    ASSERT_EQ(versions.size(), other.size()) << profile;
    for (std::size_t v = 0; v < versions.size(); ++v) {
      SCOPED_TRACE(profile + " v" + std::to_string(v));
      EXPECT_EQ(versions[v].version, other[v].version);
      EXPECT_EQ(versions[v].change, other[v].change);
      EXPECT_EQ(versions[v].source_version, other[v].source_version);
      EXPECT_EQ(versions[v].seq, other[v].seq);
      EXPECT_EQ(versions[v].time_ns, other[v].time_ns);
      EXPECT_TRUE(sameBits(versions[v].object, other[v].object));
      EXPECT_TRUE(sameBits(versions[v].environment, other[v].environment));
    }
  }
}

std::vector<double> randomVector(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = normal(rng);
  return v;
}

/// A seeded mix of feedback, set, reset and rollback over three profiles.
void randomOps(WeightStore& store, std::mt19937_64& rng, int count) {
  const std::size_t no = store.settings().dim_object;
  const std::size_t ne = store.settings().dim_environment;
  const WeightChange kinds[] = {WeightChange::kRerank, WeightChange::kZeroG, WeightChange::kInteractive};
  for (int i = 0; i < count; ++i) {
    std::string profile = "user" + std::to_string(rng() % 3) + "@baxter";
    int op = static_cast<int>(rng() % 20);
    if (op < 14 || !store.latest(profile).ok()) {
      std::string payload(rng() % 64, static_cast<char>('a' + i % 26));
      ASSERT_TRUE(
          store.applyFeedback(profile, kinds[rng() % 3], randomVector(rng, no), randomVector(rng, ne), payload).ok());
    } else if (op < 16) {
      ASSERT_TRUE(store.setWeights(profile, randomVector(rng, no), randomVector(rng, ne)).ok());
    } else if (op < 17) {
      ASSERT_TRUE(store.resetWeights(profile).ok());
    } else {
      std::uint64_t latest = store.latest(profile).value()->version;
      ASSERT_TRUE(store.rollback(profile, rng() % (latest + 1)).ok());
    }
  }
}

std::string onlyJournal(const TempDir& dir) {
  std::string found;
  for (const std::string& name : namesIn(dir.path())) {
    std::uint64_t first = 0;
    if (store::parseJournalFileName(name, &first)) {
      EXPECT_TRUE(found.empty()) << "more than one journal";
      found = name;
    }
  }
  return found;
}

std::string journalPath(const TempDir& dir) { return dir.file(onlyJournal(dir)); }

/// Rewrites the watermark of a cleanly closed journal to what a SIGKILL right after its last append leaves: the
/// slot of the last record N says {acked N-1, written N} (the close had made it {N, N}).
void simulateKillAfterLastAppend(const std::string& journal) {
  std::string bytes = readBytes(journal);
  Result<store::JournalScan> scan = store::scanJournal(bytes);
  ASSERT_TRUE(scan.ok());
  ASSERT_FALSE(scan->records.empty());
  const std::uint64_t n = scan->records.back().seq;
  const std::string slot = store::encodeWatermarkSlot({n - 1, n});
  bytes.replace(store::watermarkSlotOffset(n), slot.size(), slot);
  writeBytes(journal, bytes);
}

/// The highest version of each profile in a dump: every version number the store acknowledged so far.
std::map<std::string, std::uint64_t> highestVersions(const Dump& dump) {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [profile, versions] : dump) out[profile] = versions.back().version;
  return out;
}

/// Repairs `dir` and checks that no version number is given out again: a feedback for every profile that ever had
/// versions gets a version above all of them, and the repaired store then opens normally.
void expectRepairWithoutReuse(const std::string& dir, const WeightStoreSettings& settings,
                              const std::map<std::string, std::uint64_t>& acknowledged, std::uint64_t max_acked_seq) {
  WeightStoreSettings repair = settings;
  repair.repair_damage = true;
  auto store = openOk(dir, repair);
  ASSERT_TRUE(store);
  const RecoveryReport& report = store->recoveryReport();
  EXPECT_TRUE(report.repaired) << report.summary();
  EXPECT_GT(store->lastSeq(), max_acked_seq) << report.summary();
  const std::vector<double> zero_o(settings.dim_object, 0.0);
  const std::vector<double> zero_e(settings.dim_environment, 0.0);
  std::map<std::string, std::uint64_t> after;
  for (const auto& [profile, highest] : acknowledged) {
    auto v = store->applyFeedback(profile, WeightChange::kRerank, zero_o, zero_e);
    ASSERT_TRUE(v.ok()) << v.status().toString();
    EXPECT_GT(v.value()->version, highest) << profile << " reuses a version number";
    EXPECT_GT(v.value()->seq, max_acked_seq) << "seq reused";
    after[profile] = v.value()->version;
    if (highest > 1) {
      auto lost = store->version(profile, highest);
      if (!lost.ok()) {
        EXPECT_EQ(lost.status().code, StatusCode::kUnknownVersion);
        EXPECT_NE(lost.status().message.find("lost in recovery"), std::string::npos) << lost.status().message;
      }
    }
  }
  auto fresh = store->applyFeedback("newcomer", WeightChange::kRerank, zero_o, zero_e);
  ASSERT_TRUE(fresh.ok());
  EXPECT_GT(fresh.value()->version, report.versions_skipped) << "a new profile starts above the version floor";
  store.reset();
  store = openOk(dir, settings);
  ASSERT_TRUE(store) << "a repaired store opens without repair";
  EXPECT_TRUE(store->recoveryReport().clean()) << store->recoveryReport().summary();
  for (const auto& [profile, version] : after) EXPECT_EQ(store->latest(profile).value()->version, version);
}

/// Opens a damaged store: open() fails naming each of `must_name`, check() reports the same damage, and neither
/// changes a byte.
void expectLoudDamage(const std::string& dir, const WeightStoreSettings& settings,
                      const std::vector<std::string>& must_name) {
  const auto files = snapshotFiles(dir);
  auto failed = WeightStore::open(dir, settings);
  ASSERT_FALSE(failed.ok()) << "damage must not be papered over: "
                            << (failed.ok() ? failed.value()->recoveryReport().summary() : "");
  EXPECT_EQ(failed.status().code, StatusCode::kStoreError);
  const std::string& message = failed.status().message;
  for (const std::string& part : must_name) EXPECT_NE(message.find(part), std::string::npos) << part << "\n" << message;
  EXPECT_NE(message.find("coactive_store_tool repair"), std::string::npos) << message;
  EXPECT_EQ(snapshotFiles(dir), files) << "a refused open changes no file";
  Result<RecoveryReport> checked = WeightStore::check(dir, settings);
  ASSERT_TRUE(checked.ok()) << checked.status().toString();
  EXPECT_TRUE(checked->damaged());
  EXPECT_EQ(checked->damage_summary, message);
  EXPECT_EQ(snapshotFiles(dir), files) << "check changes no file";
}

// ---------------------------------------------------------------- format

TEST(StoreFormat, Crc32MatchesTheStandardCheckValue) {
  EXPECT_EQ(store::crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(store::crc32("6789", 4, store::crc32("12345", 5)), 0xCBF43926u) << "continuation";
  EXPECT_EQ(store::crc32("", 0), 0u);
}

TEST(StoreFormat, RecordRoundTripIsBitExact) {
  store::Record record;
  record.seq = 42;
  record.profile = "alice@baxter";
  record.weights.version = 7;
  record.weights.change = WeightChange::kRollback;
  record.weights.source_version = 3;
  record.weights.time_ns = -5;
  record.weights.object = {0.1, -0.0, 5e-324, std::numeric_limits<double>::max()};
  record.weights.environment = {-1e-300, 3.0};
  record.payload = std::string("\0\1binary\xff", 10);
  std::string frame = store::encodeRecord(record);
  store::Record back;
  std::size_t size = 0;
  ASSERT_EQ(store::decodeRecordAt(frame, 0, &back, &size), store::FrameError::kNone);
  EXPECT_EQ(size, frame.size());
  EXPECT_EQ(back.seq, 42u);
  EXPECT_EQ(back.profile, record.profile);
  EXPECT_EQ(back.weights.version, 7u);
  EXPECT_EQ(back.weights.change, WeightChange::kRollback);
  EXPECT_EQ(back.weights.source_version, 3u);
  EXPECT_EQ(back.weights.time_ns, -5);
  EXPECT_TRUE(sameBits(back.weights.object, record.weights.object));
  EXPECT_TRUE(sameBits(back.weights.environment, record.weights.environment));
  EXPECT_EQ(back.payload, record.payload);

  for (std::size_t i = 0; i < frame.size(); ++i) {
    std::string damaged = frame;
    damaged[i] ^= 0x10;
    EXPECT_NE(store::decodeRecordAt(damaged, 0, &back, &size), store::FrameError::kNone) << "flip at byte " << i;
  }
  EXPECT_EQ(store::decodeRecordAt(frame.substr(0, frame.size() - 1), 0, &back, &size),
            store::FrameError::kTruncatedBody);
  EXPECT_EQ(store::decodeRecordAt(frame.substr(0, 3), 0, &back, &size), store::FrameError::kTruncatedFrame);
}

TEST(StoreFormat, SnapshotRoundTripAndDamage) {
  store::Snapshot snapshot;
  snapshot.dim_object = 3;
  snapshot.dim_environment = 2;
  snapshot.last_seq = 9;
  snapshot.version_floor = 4;
  for (int p = 0; p < 2; ++p) {
    store::ProfileHistory& history = snapshot.profiles["p" + std::to_string(p)];
    for (int v : {0, 1, 2, 6}) {  // versions 3..5 were lost in a repair
      auto w = std::make_shared<WeightVersion>();
      w->version = v;
      w->change = v == 0 ? WeightChange::kInitial : WeightChange::kSet;
      w->seq = v == 0 ? 0 : v + p;
      w->time_ns = 100 + v;
      w->object = {1.0 * v, 2.0, 3.0};
      w->environment = {p * 0.5, -1.0};
      history.versions.push_back(w);
    }
    history.next_version = 9;
  }
  snapshot.request_ids.push_back({"p1", "req-a", 2, 3});
  snapshot.request_ids.push_back({"p0", "req-b", 6, 6});
  std::string bytes = store::encodeSnapshot(snapshot);
  Result<store::Snapshot> back = store::decodeSnapshot(bytes);
  ASSERT_TRUE(back.ok()) << back.status().toString();
  EXPECT_EQ(back->format, store::kFormatVersion);
  EXPECT_EQ(back->last_seq, 9u);
  EXPECT_EQ(back->version_floor, 4u);
  ASSERT_EQ(back->profiles.size(), 2u);
  const store::ProfileHistory& p1 = back->profiles.at("p1");
  ASSERT_EQ(p1.versions.size(), 4u);
  EXPECT_EQ(p1.versions[3]->version, 6u);
  EXPECT_EQ(p1.next_version, 9u);
  EXPECT_TRUE(sameBits(p1.versions[2]->environment, snapshot.profiles.at("p1").versions[2]->environment));
  EXPECT_EQ(p1.versions[2]->seq, 3u);
  ASSERT_EQ(back->request_ids.size(), 2u);
  EXPECT_EQ(back->request_ids[1].request_id, "req-b");
  EXPECT_EQ(back->request_ids[1].version, 6u);

  for (std::size_t i = 0; i < bytes.size(); i += 7) {
    std::string damaged = bytes;
    damaged[i] ^= 0x01;
    EXPECT_FALSE(store::decodeSnapshot(damaged).ok()) << "flip at byte " << i;
  }
  EXPECT_FALSE(store::decodeSnapshot(bytes.substr(0, bytes.size() - 1)).ok());

  // Format 1 (written before format 2 existed) is still read: versions 0..n-1, no gaps, no request ids.
  store::Snapshot legacy = snapshot;
  legacy.format = store::kLegacyFormatVersion;
  for (auto& entry : legacy.profiles) {
    entry.second.versions.pop_back();
    entry.second.next_version = 3;
  }
  Result<store::Snapshot> old = store::decodeSnapshot(store::encodeSnapshot(legacy));
  ASSERT_TRUE(old.ok()) << old.status().toString();
  EXPECT_EQ(old->format, store::kLegacyFormatVersion);
  EXPECT_EQ(old->profiles.at("p0").next_version, 3u);
  EXPECT_EQ(old->profiles.at("p0").versions[2]->version, 2u);
  EXPECT_TRUE(old->request_ids.empty());
  EXPECT_EQ(old->version_floor, 0u);
}

TEST(StoreFormat, ManifestAndWatermarkRoundTrip) {
  store::Manifest manifest;
  manifest.dim_object = 196;
  manifest.dim_environment = 75;
  manifest.active_first_seq = 101;
  manifest.reserved_seq = 1100;
  const std::string bytes = store::encodeManifest(manifest);
  ASSERT_EQ(bytes.size(), store::kManifestSize);
  Result<store::Manifest> back = store::decodeManifest(bytes);
  ASSERT_TRUE(back.ok()) << back.status().toString();
  EXPECT_EQ(back->active_first_seq, 101u);
  EXPECT_EQ(back->reserved_seq, 1100u);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string damaged = bytes;
    damaged[i] ^= 0x04;
    EXPECT_FALSE(store::decodeManifest(damaged).ok()) << "flip at byte " << i;
  }

  store::JournalHeader header;
  header.dim_object = 3;
  header.dim_environment = 2;
  header.first_seq = 11;
  header.watermark = {10, 10};
  std::string journal = store::encodeJournalHeader(header);
  ASSERT_EQ(journal.size(), store::kJournalHeaderSize);
  // Appends of 11 and 12 write slots 1 and 0; the newer slot counts, and a damaged slot falls back to the other.
  const std::string s11 = store::encodeWatermarkSlot({10, 11});
  journal.replace(store::watermarkSlotOffset(11), s11.size(), s11);
  const std::string s12 = store::encodeWatermarkSlot({11, 12});
  journal.replace(store::watermarkSlotOffset(12), s12.size(), s12);
  Result<store::JournalHeader> decoded = store::decodeJournalHeader(journal);
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(decoded->watermark.acked_seq, 11u);
  EXPECT_EQ(decoded->watermark.written_seq, 12u);
  EXPECT_FALSE(decoded->watermark_slot_damaged);
  journal[store::watermarkSlotOffset(12) + 3] ^= 0x01;
  decoded = store::decodeJournalHeader(journal);
  ASSERT_TRUE(decoded.ok());
  EXPECT_TRUE(decoded->watermark_slot_damaged);
  EXPECT_EQ(decoded->watermark.written_seq, 11u) << "the other slot, one append older";
  journal[store::watermarkSlotOffset(11) + 3] ^= 0x01;
  EXPECT_EQ(store::decodeJournalHeader(journal).status().code, StatusCode::kStoreError) << "both slots damaged";
}

TEST(StoreFormat, OnlyATruncatedFrameIsAFramePrefix) {
  store::Record record;
  record.seq = 7;
  record.profile = "alice";
  record.request_id = "retry-1";
  record.weights.version = 3;
  record.weights.change = WeightChange::kZeroG;
  record.weights.object = {1, 2, 3};
  record.weights.environment = {4, 5};
  record.payload = std::string(100, 'p');
  const std::string frame = store::encodeRecord(record);
  store::Record back;
  std::size_t size = 0;
  ASSERT_EQ(store::decodeRecordAt(frame, 0, &back, &size), store::FrameError::kNone);
  EXPECT_EQ(back.request_id, "retry-1");
  for (std::size_t cut = 1; cut < frame.size(); ++cut) {
    EXPECT_TRUE(store::isFramePrefix(frame.substr(0, cut), 0, store::kFormatVersion, 7)) << "cut at " << cut;
  }
  EXPECT_FALSE(store::isFramePrefix(frame, 0, store::kFormatVersion, 7)) << "a complete frame";
  EXPECT_FALSE(store::isFramePrefix(frame.substr(0, 40), 0, store::kFormatVersion, 8)) << "another record's seq";
  std::string flipped = frame;
  flipped[30] ^= 0x01;
  EXPECT_FALSE(store::isFramePrefix(flipped, 0, store::kFormatVersion, 7)) << "complete frame, bad CRC";
  std::string longer = frame.substr(0, 60);
  longer[9] ^= 0x01;  // the body length: the frame header's CRC catches it
  EXPECT_FALSE(store::isFramePrefix(longer, 0, store::kFormatVersion, 7));
  EXPECT_EQ(store::decodeRecordAt(longer, 0, &back, &size), store::FrameError::kBadHeaderCrc);
  EXPECT_FALSE(store::isFramePrefix(std::string(50, '\0'), 0, store::kFormatVersion, 7)) << "zeros";
  EXPECT_FALSE(store::isFramePrefix(std::string("CARC\x01\x00\x00\x00garbage", 15), 0, store::kFormatVersion, 7));
  EXPECT_FALSE(store::isFramePrefix("garbage", 0, store::kFormatVersion, 7));

  // Format 1 frames (no request id, no header CRC) still decode.
  record.request_id.clear();
  const std::string old = store::encodeRecord(record, store::kLegacyFormatVersion);
  ASSERT_EQ(store::decodeRecordAt(old, 0, &back, &size, store::kLegacyFormatVersion), store::FrameError::kNone);
  EXPECT_EQ(size, old.size());
  EXPECT_EQ(back.payload, record.payload);
  EXPECT_NE(store::decodeRecordAt(old, 0, &back, &size), store::FrameError::kNone) << "not a format 2 frame";
}

TEST(StoreFormat, FileNamesSortNumerically) {
  EXPECT_EQ(store::journalFileName(42), "journal-00000000000000000042.log");
  std::uint64_t n = 0;
  EXPECT_TRUE(store::parseSnapshotFileName(store::snapshotFileName(18446744073709551615ull), &n));
  EXPECT_EQ(n, 18446744073709551615ull);
  EXPECT_FALSE(store::parseJournalFileName("journal-00000000000000000042.log.tmp", &n));
  EXPECT_FALSE(store::parseJournalFileName("journal-00000000000000000042.log.corrupt-1", &n));
  EXPECT_FALSE(store::parseJournalFileName("journal-0000000000000000004x.log", &n));
}

// ---------------------------------------------------------------- API semantics

TEST(WeightStore, ProfileNamesAreValidated) {
  for (const std::string& bad :
       {std::string(""), std::string("a/b"), std::string("../x"), std::string(".hidden"), std::string("a\\b"),
        std::string("a b"), std::string("a\0b", 3), std::string(200, 'x')}) {
    EXPECT_EQ(WeightStore::validateProfile(bad, 128).code, StatusCode::kInvalidArgument) << bad;
  }
  for (const std::string good : {"alice@baxter", "bob_pr2-1.x", "u+1", "A"}) {
    EXPECT_TRUE(WeightStore::validateProfile(good, 128).ok()) << good;
  }
  TempDir dir;
  auto store = openOk(dir.path(), smallSettings());
  Result<WeightStore::VersionPtr> r = store->setWeights("a/b", {1, 2, 3}, {4, 5});
  EXPECT_EQ(r.status().code, StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message.find("'/'"), std::string::npos) << r.status().message;
}

TEST(WeightStore, SettingsAreChecked) {
  TempDir dir;
  WeightStoreSettings s = smallSettings();
  s.dim_object = 0;
  EXPECT_EQ(WeightStore::open(dir.path(), s).status().code, StatusCode::kInvalidArgument);
  s = smallSettings();
  s.keep_snapshots = 0;
  EXPECT_EQ(WeightStore::open(dir.path(), s).status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(WeightStore::open("", smallSettings()).status().code, StatusCode::kInvalidArgument);
  writeBytes(dir.file("plainfile"), "x");
  EXPECT_EQ(WeightStore::open(dir.file("plainfile"), smallSettings()).status().code, StatusCode::kStoreError);
}

TEST(WeightStore, VersionsAndRollbackSemantics) {
  TempDir dir;
  auto store = openOk(dir.path(), smallSettings());
  EXPECT_EQ(store->latest("alice").status().code, StatusCode::kUnknownProfile);
  EXPECT_EQ(store->rollback("alice", 0).status().code, StatusCode::kUnknownProfile);
  EXPECT_EQ(store->resetWeights("alice").status().code, StatusCode::kUnknownProfile);

  auto v1 = store->applyFeedback("alice", WeightChange::kRerank, {1, 2, 3}, {4, 5}, "scene+shown+better");
  ASSERT_TRUE(v1.ok()) << v1.status().toString();
  EXPECT_EQ(v1.value()->version, 1u);
  auto v0 = store->version("alice", 0);
  ASSERT_TRUE(v0.ok());
  EXPECT_EQ(v0.value()->object, std::vector<double>({0, 0, 0}));
  EXPECT_EQ(v0.value()->change, WeightChange::kInitial);

  auto v2 = store->applyFeedback("alice", WeightChange::kZeroG, {1, 1, 1}, {-4, 0.5});
  ASSERT_TRUE(v2.ok());
  EXPECT_EQ(v2.value()->version, 2u);
  EXPECT_EQ(v2.value()->object, std::vector<double>({2, 3, 4}));
  EXPECT_EQ(v2.value()->environment, std::vector<double>({0, 5.5}));

  auto v3 = store->setWeights("alice", {9, 9, 9}, {9, 9});
  ASSERT_TRUE(v3.ok());
  auto v4 = store->rollback("alice", 1);
  ASSERT_TRUE(v4.ok());
  EXPECT_EQ(v4.value()->version, 4u);
  EXPECT_EQ(v4.value()->change, WeightChange::kRollback);
  EXPECT_EQ(v4.value()->source_version, 1u);
  EXPECT_EQ(v4.value()->object, v1.value()->object);
  auto v5 = store->applyFeedback("alice", WeightChange::kInteractive, {1, 0, 0}, {0, 0});
  EXPECT_EQ(v5.value()->object, std::vector<double>({2, 2, 3})) << "feedback after rollback builds on version 1";
  auto v6 = store->resetWeights("alice");
  ASSERT_TRUE(v6.ok());
  EXPECT_EQ(v6.value()->object, std::vector<double>({0, 0, 0}));
  EXPECT_EQ(v6.value()->change, WeightChange::kReset);

  EXPECT_EQ(store->version("alice", 2).value()->object, std::vector<double>({2, 3, 4})) << "history is kept";
  EXPECT_EQ(store->latest("alice").value()->version, 6u);
  EXPECT_EQ(store->version("alice", 7).status().code, StatusCode::kUnknownVersion);
  EXPECT_EQ(store->rollback("alice", 7).status().code, StatusCode::kUnknownVersion);
  EXPECT_EQ(store->lastSeq(), 6u);

  auto other = store->setWeights("bob", {1, 1, 1}, {1, 1});
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other.value()->version, 1u) << "versions are per profile";
  EXPECT_EQ(other.value()->seq, 7u) << "seq is store-wide";
  EXPECT_EQ(store->profiles(), std::vector<std::string>({"alice", "bob"}));
}

TEST(WeightStore, RejectedRequestsChangeNothing) {
  TempDir dir;
  WeightStoreSettings settings = smallSettings();
  settings.max_payload_bytes = 10;
  auto store = openOk(dir.path(), settings);
  const double nan = std::nan("");
  const double huge = std::numeric_limits<double>::max();
  ASSERT_TRUE(store->setWeights("alice", {1, 2, 3}, {4, 5}).ok());
  ASSERT_TRUE(store->setWeights("big", {huge, 0, 0}, {0, 0}).ok());
  const Dump before = dumpState(*store);
  const auto files = snapshotFiles(dir.path());

  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kSet, {0, 0, 0}, {0, 0}).status().code,
            StatusCode::kInvalidFeedbackType);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {0, 0}, {0, 0}).status().code,
            StatusCode::kDimensionMismatch);
  auto r = store->applyFeedback("alice", WeightChange::kRerank, {0, nan, 0}, {0, 0});
  EXPECT_EQ(r.status().code, StatusCode::kNonFinite);
  EXPECT_NE(r.status().message.find("delta_object[1]"), std::string::npos) << r.status().message;
  EXPECT_EQ(store->applyFeedback("big", WeightChange::kRerank, {huge, 0, 0}, {0, 0}).status().code,
            StatusCode::kNonFinite)
      << "the sum overflows";
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {0, 0, 0}, {0, 0}, std::string(11, 'x')).status().code,
            StatusCode::kRequestTooLarge);
  EXPECT_EQ(store->applyFeedback("", WeightChange::kRerank, {0, 0, 0}, {0, 0}).status().code,
            StatusCode::kInvalidArgument);
  auto wrong = store->setWeights("alice", {1, 2, 3}, {4, 5, 6});
  EXPECT_EQ(wrong.status().code, StatusCode::kDimensionMismatch);
  EXPECT_EQ(wrong.status().message, "environment has 3 values, expected 2");
  EXPECT_EQ(store->setWeights("alice", {1, 2, INFINITY}, {4, 5}).status().code, StatusCode::kNonFinite);
  EXPECT_EQ(store->rollback("alice", 9).status().code, StatusCode::kUnknownVersion);
  EXPECT_EQ(store->rollback("carol", 0).status().code, StatusCode::kUnknownProfile);
  expectSameState(before, dumpState(*store));
  EXPECT_EQ(snapshotFiles(dir.path()), files) << "no byte of the store changed";
}

TEST(WeightStore, RestartRestoresExactly) {
  for (std::size_t snapshot_every : {0u, 3u, 7u}) {
    for (bool archive : {true, false}) {
      SCOPED_TRACE("snapshot_every " + std::to_string(snapshot_every) + (archive ? " archive" : " delete"));
      TempDir dir;
      WeightStoreSettings settings = smallSettings(snapshot_every);
      settings.archive_journals = archive;
      std::mt19937_64 rng(1234 + snapshot_every);
      Dump expected;
      {
        auto store = openOk(dir.path(), settings);
        randomOps(*store, rng, 40);
        EXPECT_TRUE(store->lastMaintenanceStatus().ok()) << store->lastMaintenanceStatus().toString();
        expected = dumpState(*store);
      }
      auto store = openOk(dir.path(), settings);
      EXPECT_TRUE(store->recoveryReport().issues.empty()) << store->recoveryReport().summary();
      EXPECT_EQ(store->lastSeq(), 40u);
      expectSameState(expected, dumpState(*store));
      if (snapshot_every > 0) {
        EXPECT_FALSE(store->recoveryReport().snapshot_file.empty());
        EXPECT_LT(store->recoveryReport().records_replayed, snapshot_every);
      }
      // Continue writing after the restart, restart again.
      randomOps(*store, rng, 15);
      expected = dumpState(*store);
      store.reset();
      store = openOk(dir.path(), settings);
      expectSameState(expected, dumpState(*store));
      if (snapshot_every == 3) {
        std::size_t snapshots = 0;
        std::size_t journals = 0;
        for (const std::string& name : namesIn(dir.path())) {
          std::uint64_t n = 0;
          snapshots += store::parseSnapshotFileName(name, &n);
          journals += store::parseJournalFileName(name, &n);
        }
        EXPECT_EQ(snapshots, settings.keep_snapshots) << "old snapshots are removed";
        EXPECT_LE(journals, 2u) << "old journals are compacted";
        EXPECT_EQ(fs::exists(dir.file("archive")), archive);
      }
    }
  }
}

TEST(WeightStore, FullDimensionsRoundTrip) {
  TempDir dir;
  WeightStoreSettings settings;
  settings.dim_object = 196;
  settings.dim_environment = 75;
  settings.snapshot_every = 4;
  std::mt19937_64 rng(7);
  Dump expected;
  {
    auto store = openOk(dir.path(), settings);
    randomOps(*store, rng, 10);
    expected = dumpState(*store);
  }
  auto store = openOk(dir.path(), settings);
  expectSameState(expected, dumpState(*store));
  store.reset();
  settings.dim_environment = 74;
  auto reopened = WeightStore::open(dir.path(), settings);
  EXPECT_EQ(reopened.status().code, StatusCode::kDimensionMismatch) << reopened.status().toString();
}

// ---------------------------------------------------------------- torn tails and damage

struct SmallStore {
  Dump state;              ///< after all records
  Dump state_before_last;  ///< after all but the last record
  std::string journal;     ///< file name
  std::string bytes;       ///< journal bytes (with the watermark of a kill after the last append, if asked)
  std::string manifest;    ///< MANIFEST bytes
  std::vector<std::size_t> offsets;
};

/// `records` feedbacks alternating over p0 and p1, each with `payload(i)` (20 x's by default). With `killed`, the
/// journal's watermark is what a SIGKILL right after the last append leaves, so that record may still tear.
SmallStore makeSmallStore(const TempDir& dir, int records, bool killed = false,
                          const std::function<std::string(int)>& payload = nullptr) {
  SmallStore s;
  auto store = openOk(dir.path(), smallSettings());
  std::mt19937_64 rng(99);
  for (int i = 0; i < records; ++i) {
    if (i + 1 == records) s.state_before_last = dumpState(*store);
    EXPECT_TRUE(store
                    ->applyFeedback("p" + std::to_string(i % 2), WeightChange::kRerank, randomVector(rng, 3),
                                    randomVector(rng, 2), payload ? payload(i) : std::string(20, 'x'))
                    .ok());
  }
  s.state = dumpState(*store);
  store.reset();
  s.journal = onlyJournal(dir);
  if (killed) simulateKillAfterLastAppend(dir.file(s.journal));
  s.bytes = readBytes(dir.file(s.journal));
  s.manifest = readBytes(dir.file(store::kManifestFileName));
  Result<store::JournalScan> scan = store::scanJournal(s.bytes);
  EXPECT_TRUE(scan.ok());
  EXPECT_FALSE(scan->damaged);
  s.offsets = scan->offsets;
  return s;
}

/// The store of `s` in another directory, with the journal replaced by `journal_bytes`.
void writeStore(const TempDir& dir, const SmallStore& s, const std::string& journal_bytes) {
  writeBytes(dir.file(store::kManifestFileName), s.manifest);
  writeBytes(dir.file(s.journal), journal_bytes);
}

TEST(WeightStoreRecovery, TornTailAtEveryByteOfTheLastRecord) {
  TempDir original;
  const SmallStore s = makeSmallStore(original, 5, true);
  const std::size_t last = s.offsets.back();
  for (std::size_t cut = last + 1; cut < s.bytes.size(); ++cut) {
    SCOPED_TRACE("journal cut at byte " + std::to_string(cut));
    TempDir dir;
    writeStore(dir, s, s.bytes.substr(0, cut));
    auto store = openOk(dir.path(), smallSettings());
    ASSERT_TRUE(store);
    const RecoveryReport& report = store->recoveryReport();
    ASSERT_EQ(report.issues.size(), 1u) << report.summary();
    const RecoveryIssue& issue = report.issues[0];
    EXPECT_EQ(issue.kind, RecoveryIssue::Kind::kTornTail);
    EXPECT_FALSE(issue.damage);
    EXPECT_EQ(issue.file, s.journal);
    EXPECT_EQ(issue.offset, last);
    EXPECT_EQ(issue.bytes, cut - last);
    EXPECT_EQ(report.bytes_discarded, cut - last);
    EXPECT_EQ(report.records_replayed, 4u);
    EXPECT_FALSE(report.clean());
    EXPECT_FALSE(report.damaged());
    EXPECT_NE(report.summary().find("torn journal tail"), std::string::npos);
    expectSameState(s.state_before_last, dumpState(*store));
    EXPECT_EQ(readBytes(dir.file(issue.moved_to)), s.bytes.substr(last, cut - last)) << "damaged bytes are kept";
    const std::string journal = readBytes(dir.file(s.journal));
    ASSERT_EQ(journal.size(), last) << "journal cut to the last good record";
    EXPECT_EQ(journal.substr(store::kJournalHeaderSize),
              s.bytes.substr(store::kJournalHeaderSize, last - store::kJournalHeaderSize));

    ASSERT_TRUE(store->setWeights("p0", {1, 2, 3}, {4, 5}).ok()) << "appends work after recovery";
    Dump after = dumpState(*store);
    store.reset();
    store = openOk(dir.path(), smallSettings());
    EXPECT_TRUE(store->recoveryReport().clean()) << store->recoveryReport().summary();
    expectSameState(after, dumpState(*store));
  }
}

TEST(WeightStoreRecovery, TornLastRecordAfterACleanCloseIsDamage) {
  // The clean close recorded the last record's acknowledgement in the watermark: losing it is not a torn append.
  TempDir original;
  const SmallStore s = makeSmallStore(original, 5);
  for (std::size_t cut : {s.offsets.back() + 3, s.offsets.back() + 40, s.bytes.size() - 1}) {
    SCOPED_TRACE("journal cut at byte " + std::to_string(cut));
    TempDir dir;
    writeStore(dir, s, s.bytes.substr(0, cut));
    expectLoudDamage(dir.path(), smallSettings(), {s.journal, "acknowledged record seq 5 is lost"});
  }
}

/// A kSet record of profile "p0" (the small stores' dimensions 3 + 2) with every weight `value`.
store::Record setRecord(std::uint64_t seq, std::uint64_t version, double value) {
  store::Record record;
  record.seq = seq;
  record.profile = "p0";
  record.weights.version = version;
  record.weights.change = WeightChange::kSet;
  record.weights.object = {value, value, value};
  record.weights.environment = {value, value};
  return record;
}

/// (A): a feedback whose payload holds a valid encoded record, torn mid-append, must restart cleanly with every
/// acknowledged record; framing never resynchronises on the embedded frame.
TEST(WeightStoreRecovery, EmbeddedRecordInATornAppendIsNotTrusted) {
  const store::Record forged = setRecord(5, 3, 9.0);
  // In the current format and in format 1, so that neither decoder could be fooled.
  const std::string forged_frame =
      store::encodeRecord(forged) + store::encodeRecord(forged, store::kLegacyFormatVersion);
  TempDir original;
  const SmallStore s =
      makeSmallStore(original, 5, true, [&](int i) { return i == 4 ? "xx" + forged_frame + "yy" : ""; });
  const std::size_t embedded = s.bytes.find(forged_frame, s.offsets.back());
  ASSERT_NE(embedded, std::string::npos);
  for (std::size_t cut : {embedded + forged_frame.size(), embedded + forged_frame.size() + 1, s.bytes.size() - 1}) {
    SCOPED_TRACE("journal cut at byte " + std::to_string(cut));
    TempDir dir;
    writeStore(dir, s, s.bytes.substr(0, cut));
    auto store = openOk(dir.path(), smallSettings());
    ASSERT_TRUE(store);
    const RecoveryReport& report = store->recoveryReport();
    EXPECT_FALSE(report.damaged()) << report.summary();
    ASSERT_TRUE(report.hasIssue(RecoveryIssue::Kind::kTornTail)) << report.summary();
    EXPECT_EQ(report.records_replayed, 4u);
    expectSameState(s.state_before_last, dumpState(*store));
    EXPECT_EQ(store->latest("p0").value()->object, s.state_before_last.at("p0").back().object) << "not the forgery";
    store.reset();
    store = openOk(dir.path(), smallSettings());
    EXPECT_TRUE(store->recoveryReport().clean()) << "restarts every time: " << store->recoveryReport().summary();
  }
}

TEST(WeightStoreRecovery, GarbageAndZerosAfterTheLastRecordAreDamage) {
  const store::Record bogus = setRecord(4, 3, 1.0);
  std::string bad_crc = store::encodeRecord(bogus);
  bad_crc[bad_crc.size() - 1] ^= 0x01;
  const std::vector<std::string> tails = {std::string(100, '\0'), std::string("CARC\x01\x00\x00\x00garbage", 15),
                                          std::string(7, 'g'), bad_crc};
  for (bool killed : {false, true}) {
    for (const std::string& tail : tails) {
      SCOPED_TRACE(std::string(killed ? "killed, " : "closed, ") + "tail of " + std::to_string(tail.size()));
      TempDir dir;
      const SmallStore s = makeSmallStore(dir, 3, killed);
      writeBytes(dir.file(s.journal), s.bytes + tail);
      expectLoudDamage(dir.path(), smallSettings(),
                       {s.journal + " at offset " + std::to_string(s.bytes.size()), "after seq 3"});
    }
  }
}

TEST(WeightStoreRecovery, FlippedBitInTheLastRecordIsDamage) {
  for (bool killed : {false, true}) {
    SCOPED_TRACE(killed ? "killed after the last append" : "closed cleanly");
    TempDir dir;
    const SmallStore s = makeSmallStore(dir, 4, killed);
    std::string damaged = s.bytes;
    damaged[s.offsets.back() + 40] ^= 0x01;
    writeBytes(dir.file(s.journal), damaged);
    expectLoudDamage(dir.path(), smallSettings(),
                     {"CRC mismatch after seq 3", "surviving records end at seq 3",
                      killed ? "bounds every acknowledged seq by 1000" : "acknowledged record seq 4 is lost"});
    expectRepairWithoutReuse(dir.path(), smallSettings(), highestVersions(s.state), 4);
  }
}

TEST(WeightStoreRecovery, FlippedByteMidJournalIsDamage) {
  TempDir original;
  const SmallStore s = makeSmallStore(original, 5);
  // A byte in record 2's weights, then one in its length field (the frame header's own CRC catches it).
  for (std::size_t at : {s.offsets[1] + 60, s.offsets[1] + 9}) {
    SCOPED_TRACE("flip at byte " + std::to_string(at));
    TempDir dir;
    std::string damaged = s.bytes;
    damaged[at] ^= 0x40;
    writeStore(dir, s, damaged);
    expectLoudDamage(dir.path(), smallSettings(),
                     {s.journal + " at offset " + std::to_string(s.offsets[1]),
                      "acknowledged records seqs 2..5 are lost", "'p0' at version 1"});

    WeightStoreSettings repair = smallSettings();
    repair.repair_damage = true;
    auto store = openOk(dir.path(), repair);
    ASSERT_TRUE(store);
    const RecoveryReport& report = store->recoveryReport();
    ASSERT_TRUE(report.hasIssue(RecoveryIssue::Kind::kJournalDamage)) << report.summary();
    EXPECT_FALSE(report.hasIssue(RecoveryIssue::Kind::kTornTail));
    EXPECT_EQ(report.records_replayed, 1u);
    EXPECT_TRUE(report.repaired);
    EXPECT_EQ(report.bound_seq, 1000u) << "MANIFEST's reserved seq";
    EXPECT_EQ(report.versions_skipped, 999u);
    EXPECT_EQ(readBytes(dir.file(report.issues[0].moved_to)), damaged.substr(s.offsets[1]));
    EXPECT_EQ(store->lastSeq(), 1000u);
    EXPECT_EQ(store->version("p0", 2).status().code, StatusCode::kUnknownVersion);
    auto next = store->setWeights("p0", {1, 2, 3}, {4, 5});
    ASSERT_TRUE(next.ok());
    EXPECT_EQ(next.value()->version, 1001u) << "p0 had version 1 restored and 999 versions skipped";
    EXPECT_EQ(next.value()->seq, 1001u);
    store.reset();
    auto reopened = openOk(dir.path(), smallSettings());
    ASSERT_TRUE(reopened) << "repaired store opens normally";
    EXPECT_TRUE(reopened->recoveryReport().clean()) << reopened->recoveryReport().summary();
    EXPECT_EQ(reopened->latest("p0").value()->version, 1001u);
  }
}

TEST(WeightStoreRecovery, TruncationMidFileIsDamageAndRepairReusesNoVersion) {
  TempDir original;
  const SmallStore s = makeSmallStore(original, 6, true);
  // At a record boundary (every remaining frame is intact) and inside record 3.
  for (std::size_t cut : {s.offsets[2], s.offsets[2] + 30}) {
    SCOPED_TRACE("journal truncated at byte " + std::to_string(cut));
    TempDir dir;
    writeStore(dir, s, s.bytes.substr(0, cut));
    expectLoudDamage(dir.path(), smallSettings(),
                     {s.journal, "surviving records end at seq 2", "acknowledged records seqs 3..5 are lost",
                      "watermark says records up to seq 5 were acknowledged"});
    expectRepairWithoutReuse(dir.path(), smallSettings(), highestVersions(s.state), 6);
  }
}

TEST(WeightStoreRecovery, DeletedJournalsAndManifestAreDamage) {
  enum Case { kActiveJournal, kAllJournals, kManifest };
  for (Case c : {kActiveJournal, kAllJournals, kManifest}) {
    SCOPED_TRACE("case " + std::to_string(c));
    TempDir dir;
    Dump acknowledged;
    {
      auto store = openOk(dir.path(), smallSettings());
      std::mt19937_64 rng(12);
      randomOps(*store, rng, 8);
      ASSERT_TRUE(store->snapshotNow().ok());
      randomOps(*store, rng, 4);
      acknowledged = dumpState(*store);
    }
    std::vector<std::string> must_name;
    if (c == kActiveJournal || c == kAllJournals) {
      ASSERT_TRUE(fs::remove(dir.file(store::journalFileName(9))));
      must_name = {store::journalFileName(9) + ": the active journal MANIFEST names is missing",
                   "surviving records end at seq 8"};
    }
    if (c == kAllJournals) fs::remove_all(dir.file("archive"));
    if (c == kManifest) {
      ASSERT_TRUE(fs::remove(dir.file(store::kManifestFileName)));
      must_name = {"MANIFEST is missing", "surviving records end at seq 12", "none beyond seq 1012"};
    }
    expectLoudDamage(dir.path(), smallSettings(), must_name);
    expectRepairWithoutReuse(dir.path(), smallSettings(), highestVersions(acknowledged), 12);
  }
}

TEST(WeightStoreRecovery, SequenceGapIsDamageNotATornTail) {
  TempDir dir;
  const SmallStore s = makeSmallStore(dir, 4);
  // Drop record 2 completely: every remaining frame is valid, but seq 3 follows seq 1.
  std::string gap = s.bytes.substr(0, s.offsets[1]) + s.bytes.substr(s.offsets[2]);
  writeBytes(dir.file(s.journal), gap);
  expectLoudDamage(dir.path(), smallSettings(), {"record seq 3 where 2 was expected"});
}

TEST(WeightStoreRecovery, UnsupportedFormatIsNotTreatedAsDamage) {
  TempDir dir;
  const SmallStore s = makeSmallStore(dir, 2);
  std::string newer = s.bytes;
  newer[4] = 3;  // format version 3, header CRC recomputed: a valid file of a newer release
  std::uint32_t crc = store::crc32(newer.data(), 28);
  for (int i = 0; i < 4; ++i) newer[28 + i] = static_cast<char>((crc >> (8 * i)) & 0xFF);
  writeBytes(dir.file(s.journal), newer);
  auto failed = WeightStore::open(dir.path(), smallSettings());
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.status().message.find("format 3 is not supported"), std::string::npos) << failed.status().message;
  EXPECT_EQ(readBytes(dir.file(s.journal)), newer) << "left untouched";
}

TEST(WeightStoreRecovery, StoreToolChecksAndRepairs) {
  TempDir dir;
  const SmallStore s = makeSmallStore(dir, 5);
  writeBytes(dir.file(s.journal), s.bytes.substr(0, s.offsets[3]));
  const auto files = snapshotFiles(dir.path());
  const std::pair<std::size_t, std::size_t> dims{3, 2};
  std::ostringstream out;
  std::ostringstream err;
  EXPECT_EQ(runStoreTool({"check", dir.path()}, dims, out, err), 1) << out.str() << err.str();
  EXPECT_NE(out.str().find("DAMAGED"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("acknowledged records seqs 4..5 are lost"), std::string::npos) << out.str();
  EXPECT_EQ(snapshotFiles(dir.path()), files) << "check changes nothing";
  EXPECT_EQ(runStoreTool({"check", dir.path(), "--dims", "3", "3"}, dims, out, err), 2) << "other dimensions";
  EXPECT_EQ(runStoreTool({"repair"}, dims, out, err), 2) << "usage";
  EXPECT_EQ(runStoreTool({"repair", dir.file("typo")}, dims, out, err), 2) << "no store there";
  EXPECT_FALSE(fs::exists(dir.file("typo"))) << "repair creates no store";
  EXPECT_NE(err.str().find("usage"), std::string::npos);
  out.str("");
  EXPECT_EQ(runStoreTool({"repair", dir.path(), "--dims", "3", "2"}, {196, 75}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("REPAIRED"), std::string::npos) << out.str();
  out.str("");
  EXPECT_EQ(runStoreTool({"check", dir.path()}, dims, out, err), 0) << out.str();
  EXPECT_NE(out.str().find("OK (clean)"), std::string::npos) << out.str();
  out.str("");
  EXPECT_EQ(runStoreTool({"repair", dir.path()}, dims, out, err), 0);
  EXPECT_NE(out.str().find("nothing to repair"), std::string::npos) << out.str();
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_GT(store->applyFeedback("p1", WeightChange::kRerank, {0, 0, 0}, {0, 0}).value()->version, 2u);
}

/// Repair interrupted at each of its file operations (the n-th fails): the store stays refused until a repair
/// completes, and the completed repair still reuses no version.
TEST(WeightStoreRecovery, InterruptedRepairCanBeRerun) {
  TempDir original;
  const SmallStore s = makeSmallStore(original, 6, true);
  for (int fail_at = 0;; ++fail_at) {
    SCOPED_TRACE("file operation " + std::to_string(fail_at) + " fails");
    TempDir dir;
    writeStore(dir, s, s.bytes.substr(0, s.offsets[2] + 30));
    auto ops = std::make_shared<int>(0);
    WeightStoreSettings repair = smallSettings();
    repair.repair_damage = true;
    repair.fault_hook = [ops, fail_at](StoreIo) { return (*ops)++ == fail_at ? EIO : 0; };
    auto interrupted = WeightStore::open(dir.path(), repair);
    if (interrupted.ok()) {
      EXPECT_GT(fail_at, 3) << "a repair does several durable steps";
      break;
    }
    bool opens = false;
    {
      // Only a repair whose last MANIFEST rename happened (its directory sync failed) may open normally.
      auto normal = WeightStore::open(dir.path(), smallSettings());
      opens = normal.ok();
      if (opens) {
        EXPECT_GT(normal.value()->lastSeq(), 6u);
        for (const auto& [profile, highest] : highestVersions(s.state)) {
          EXPECT_GT(normal.value()->setWeights(profile, {0, 0, 0}, {0, 0}).value()->version, highest);
        }
      }
    }
    if (!opens) expectRepairWithoutReuse(dir.path(), smallSettings(), highestVersions(s.state), 6);
  }
}

// ---------------------------------------------------------------- crash windows of snapshot and rotation

Dump writeAndSnapshot(const TempDir& dir, const WeightStoreSettings& settings, int records, int seed) {
  auto store = openOk(dir.path(), settings);
  std::mt19937_64 rng(seed);
  randomOps(*store, rng, records);
  EXPECT_TRUE(store->snapshotNow().ok());
  return dumpState(*store);
}

TEST(WeightStoreCrashWindows, LeftoverTemporaryFilesAreRemoved) {
  TempDir dir;
  Dump expected = writeAndSnapshot(dir, smallSettings(), 10, 1);
  writeBytes(dir.file(store::snapshotFileName(20) + ".tmp"), "half a snapshot");
  writeBytes(dir.file(store::journalFileName(11 + 5) + ".tmp"), "CAJL");
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_TRUE(store->recoveryReport().clean()) << "temp files are routine";
  EXPECT_EQ(store->recoveryReport().issues.size(), 2u);
  EXPECT_TRUE(store->recoveryReport().hasIssue(RecoveryIssue::Kind::kLeftoverTempFile));
  EXPECT_FALSE(fs::exists(dir.file(store::snapshotFileName(20) + ".tmp")));
  expectSameState(expected, dumpState(*store));
}

/// A MANIFEST naming journal `first` (dimensions of smallSettings, reserved seq 1000).
void writeManifest(const TempDir& dir, std::uint64_t first) {
  store::Manifest manifest;
  manifest.dim_object = 3;
  manifest.dim_environment = 2;
  manifest.active_first_seq = first;
  manifest.reserved_seq = 1000;
  writeBytes(dir.file(store::kManifestFileName), store::encodeManifest(manifest));
}

TEST(WeightStoreCrashWindows, NewJournalCreatedButManifestNotUpdated) {
  // I4's first step done: journal-11 exists (empty); MANIFEST still names journal-1; no snapshot-10 yet.
  TempDir dir;
  Dump expected = writeAndSnapshot(dir, smallSettings(), 10, 2);
  ASSERT_TRUE(fs::remove(dir.file(store::snapshotFileName(10))));
  fs::rename(dir.file("archive/" + store::journalFileName(1)), dir.file(store::journalFileName(1)));
  writeManifest(dir, 1);
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_TRUE(store->recoveryReport().issues.empty()) << store->recoveryReport().summary();
  EXPECT_EQ(store->recoveryReport().records_replayed, 10u);
  expectSameState(expected, dumpState(*store));
  ASSERT_TRUE(store->setWeights("late", {1, 2, 3}, {4, 5}).ok());
  expected = dumpState(*store);
  store.reset();
  Result<store::Manifest> manifest = store::decodeManifest(readBytes(dir.file(store::kManifestFileName)));
  ASSERT_TRUE(manifest.ok());
  EXPECT_EQ(manifest->active_first_seq, 11u) << "open finished the rotation";
  EXPECT_GT(fs::file_size(dir.file(store::journalFileName(11))), store::kJournalHeaderSize) << "seq 11 went there";
  store = openOk(dir.path(), smallSettings());
  EXPECT_TRUE(store->recoveryReport().clean()) << store->recoveryReport().summary();
  expectSameState(expected, dumpState(*store));
}

TEST(WeightStoreCrashWindows, ManifestUpdatedButSnapshotNotWritten) {
  TempDir dir;
  Dump expected = writeAndSnapshot(dir, smallSettings(), 10, 2);
  ASSERT_TRUE(fs::remove(dir.file(store::snapshotFileName(10))));
  fs::rename(dir.file("archive/" + store::journalFileName(1)), dir.file(store::journalFileName(1)));
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_TRUE(store->recoveryReport().issues.empty()) << store->recoveryReport().summary();
  EXPECT_EQ(store->recoveryReport().records_replayed, 10u);
  expectSameState(expected, dumpState(*store));
}

TEST(WeightStoreCrashWindows, JournalNewerThanManifestWithRecordsIsDamage) {
  // Nothing is appended to a journal before MANIFEST names it, so records there mean MANIFEST is stale.
  TempDir dir;
  writeAndSnapshot(dir, smallSettings(), 10, 2);
  {
    auto store = openOk(dir.path(), smallSettings());
    ASSERT_TRUE(store->setWeights("late", {1, 2, 3}, {4, 5}).ok());
  }
  ASSERT_TRUE(fs::remove(dir.file(store::snapshotFileName(10))));
  fs::rename(dir.file("archive/" + store::journalFileName(1)), dir.file(store::journalFileName(1)));
  writeManifest(dir, 1);
  expectLoudDamage(dir.path(), smallSettings(), {store::journalFileName(11) + ": holds 1 records but is newer"});
}

TEST(WeightStoreCrashWindows, NewJournalCreatedButOldOneNotYetRemoved) {
  TempDir dir;
  Dump expected = writeAndSnapshot(dir, smallSettings(), 10, 3);
  fs::rename(dir.file("archive/" + store::journalFileName(1)), dir.file(store::journalFileName(1)));
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_TRUE(store->recoveryReport().issues.empty());
  EXPECT_EQ(store->recoveryReport().journals_read, 1u) << "the obsolete journal is not even read";
  expectSameState(expected, dumpState(*store));
  std::mt19937_64 rng(33);
  randomOps(*store, rng, 5);
  ASSERT_TRUE(store->snapshotNow().ok());
  EXPECT_FALSE(fs::exists(dir.file(store::journalFileName(1)))) << "cleaned up at the next rotation";
}

TEST(WeightStoreCrashWindows, SnapshotNotWrittenAndOldJournalStillActive) {
  // The crash came while writing snapshot-10: only its .tmp exists; journal-1 holds everything.
  TempDir dir;
  Dump expected;
  {
    auto store = openOk(dir.path(), smallSettings());
    std::mt19937_64 rng(4);
    randomOps(*store, rng, 10);
    expected = dumpState(*store);
  }
  writeBytes(dir.file(store::snapshotFileName(10) + ".tmp"), std::string(1000, 'S'));
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_TRUE(store->recoveryReport().snapshot_file.empty());
  EXPECT_EQ(store->recoveryReport().records_replayed, 10u);
  expectSameState(expected, dumpState(*store));
}

TEST(WeightStoreCrashWindows, CorruptNewestSnapshotFallsBackToThePreviousOne) {
  TempDir dir;
  WeightStoreSettings settings = smallSettings();
  Dump expected;
  {
    auto store = openOk(dir.path(), settings);
    std::mt19937_64 rng(5);
    randomOps(*store, rng, 10);
    ASSERT_TRUE(store->snapshotNow().ok());
    randomOps(*store, rng, 10);
    ASSERT_TRUE(store->snapshotNow().ok());
    randomOps(*store, rng, 3);
    expected = dumpState(*store);
  }
  std::string snap = readBytes(dir.file(store::snapshotFileName(20)));
  snap[snap.size() / 2] ^= 0x01;
  writeBytes(dir.file(store::snapshotFileName(20)), snap);
  auto store = openOk(dir.path(), settings);
  ASSERT_TRUE(store);
  const RecoveryReport& report = store->recoveryReport();
  ASSERT_TRUE(report.hasIssue(RecoveryIssue::Kind::kCorruptSnapshot)) << report.summary();
  EXPECT_EQ(report.snapshot_file, store::snapshotFileName(10));
  EXPECT_EQ(report.records_replayed, 13u);
  EXPECT_TRUE(fs::exists(dir.file(report.issues[0].moved_to)));
  expectSameState(expected, dumpState(*store));
}

TEST(WeightStoreCrashWindows, MissingRecordsAreAnErrorNotAnEmptyStore) {
  TempDir dir;
  WeightStoreSettings settings = smallSettings();
  settings.keep_snapshots = 1;
  settings.archive_journals = false;
  writeAndSnapshot(dir, settings, 10, 6);
  std::string snap = readBytes(dir.file(store::snapshotFileName(10)));
  snap[50] ^= 0x01;
  writeBytes(dir.file(store::snapshotFileName(10)), snap);
  expectLoudDamage(dir.path(), settings, {"records seqs 1..10 are missing"});
}

// ---------------------------------------------------------------- archive and retention

TEST(WeightStoreArchive, ArchivedJournalsRebuildWhatTheDirectoryLacks) {
  for (bool corrupt_snapshot : {true, false}) {
    SCOPED_TRACE(corrupt_snapshot ? "the only snapshot is corrupt" : "a needed journal was deleted");
    TempDir dir;
    WeightStoreSettings settings = smallSettings();
    settings.keep_snapshots = 1;
    Dump expected;
    {
      auto store = openOk(dir.path(), settings);
      std::mt19937_64 rng(21);
      randomOps(*store, rng, 10);
      ASSERT_TRUE(store->snapshotNow().ok());
      randomOps(*store, rng, 3);
      expected = dumpState(*store);
    }
    ASSERT_TRUE(fs::exists(dir.file("archive/" + store::journalFileName(1))));
    if (corrupt_snapshot) {
      std::string snap = readBytes(dir.file(store::snapshotFileName(10)));
      snap[50] ^= 0x01;
      writeBytes(dir.file(store::snapshotFileName(10)), snap);
    } else {
      ASSERT_TRUE(fs::remove(dir.file(store::snapshotFileName(10))));
    }
    auto store = openOk(dir.path(), settings);
    ASSERT_TRUE(store);
    const RecoveryReport& report = store->recoveryReport();
    EXPECT_FALSE(report.damaged()) << report.summary();
    ASSERT_TRUE(report.hasIssue(RecoveryIssue::Kind::kRecordsFromArchive)) << report.summary();
    EXPECT_NE(report.summary().find("archive/" + store::journalFileName(1)), std::string::npos) << report.summary();
    EXPECT_NE(report.summary().find("records seqs 1..10 were missing"), std::string::npos) << report.summary();
    EXPECT_EQ(report.records_replayed, 13u);
    expectSameState(expected, dumpState(*store));
  }
}

TEST(WeightStoreArchive, DamagedArchivedJournalIsNotUsed) {
  TempDir dir;
  WeightStoreSettings settings = smallSettings();
  settings.keep_snapshots = 1;
  writeAndSnapshot(dir, settings, 10, 6);
  ASSERT_TRUE(fs::remove(dir.file(store::snapshotFileName(10))));
  const std::string archived = dir.file("archive/" + store::journalFileName(1));
  std::string bytes = readBytes(archived);
  bytes[bytes.size() - 5] ^= 0x01;
  writeBytes(archived, bytes);
  expectLoudDamage(dir.path(), settings, {"archive/" + store::journalFileName(1), "CRC mismatch after seq 9"});
}

TEST(WeightStoreArchive, ArchiveIsPrunedToItsLimits) {
  TempDir dir;
  WeightStoreSettings settings = smallSettings(2);
  settings.archive_max_journals = 3;
  Dump expected;
  {
    auto store = openOk(dir.path(), settings);
    std::mt19937_64 rng(22);
    randomOps(*store, rng, 30);
    EXPECT_TRUE(store->lastMaintenanceStatus().ok()) << store->lastMaintenanceStatus().toString();
    expected = dumpState(*store);
  }
  auto archived = namesIn(dir.file("archive"));
  ASSERT_EQ(archived.size(), 3u) << "at most archive_max_journals";
  EXPECT_EQ(archived.back(), store::journalFileName(27)) << "the newest are kept";
  auto store = openOk(dir.path(), settings);
  expectSameState(expected, dumpState(*store));
  store.reset();

  settings.archive_max_journals = 0;
  settings.archive_max_bytes = fs::file_size(dir.file("archive/" + archived.back())) + 1;
  store = openOk(dir.path(), settings);
  std::mt19937_64 rng(23);
  randomOps(*store, rng, 4);
  archived = namesIn(dir.file("archive"));
  std::uint64_t bytes = 0;
  for (const std::string& name : archived) bytes += fs::file_size(dir.file("archive/" + name));
  EXPECT_LE(bytes, settings.archive_max_bytes);
}

// ---------------------------------------------------------------- idempotency, reservation, legacy stores

TEST(WeightStore, RequestIdsMakeFeedbackIdempotentAcrossRestartsAndRotations) {
  TempDir dir;
  WeightStoreSettings settings = smallSettings();
  settings.request_id_window = 3;
  auto store = openOk(dir.path(), settings);
  auto first = store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-1");
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first.value()->version, 1u);
  auto retry = store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-1");
  ASSERT_TRUE(retry.ok());
  EXPECT_EQ(retry.value()->version, 1u) << "the retry gets the version of the first attempt";
  EXPECT_EQ(store->lastSeq(), 1u) << "and is not applied again";
  EXPECT_EQ(store->applyFeedback("bob", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-1").value()->version, 1u)
      << "ids are per profile";
  EXPECT_EQ(store->lastSeq(), 2u);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}).value()->version, 2u);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}).value()->version, 3u)
      << "no id, no idempotency";
  EXPECT_EQ(
      store->applyFeedback("alice", WeightChange::kRerank, {0, 0, 0}, {0, 0}, "", std::string(129, 'r')).status().code,
      StatusCode::kInvalidArgument);

  store.reset();
  store = openOk(dir.path(), settings);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-1").value()->version, 1u)
      << "survives a restart (journal records)";
  ASSERT_TRUE(store->snapshotNow().ok());
  store.reset();
  store = openOk(dir.path(), settings);
  EXPECT_FALSE(store->recoveryReport().snapshot_file.empty());
  EXPECT_EQ(store->recoveryReport().records_replayed, 0u);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-1").value()->version, 1u)
      << "survives a rotation (snapshot)";
  EXPECT_EQ(store->lastSeq(), 4u);

  // The window holds 3 ids: two newer ones push req-1 out, so a very late retry is applied again.
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-2").value()->version, 4u);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-3").value()->version, 5u);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-1").value()->version, 6u);
  store.reset();
  store = openOk(dir.path(), settings);
  EXPECT_EQ(store->applyFeedback("alice", WeightChange::kRerank, {1, 0, 0}, {0, 0}, "p", "req-3").value()->version, 5u);
  EXPECT_EQ(store->lastSeq(), 7u);
}

TEST(WeightStore, ManifestReservesSeqsAheadOfTheJournal) {
  TempDir dir;
  WeightStoreSettings settings = smallSettings();
  settings.seq_reserve = 4;
  auto store = openOk(dir.path(), settings);
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(store->setWeights("alice", {1, 2, 3}, {4, 5}).ok());
    Result<store::Manifest> manifest = store::decodeManifest(readBytes(dir.file(store::kManifestFileName)));
    ASSERT_TRUE(manifest.ok());
    EXPECT_GE(manifest->reserved_seq, store->lastSeq()) << "every acknowledged seq is reserved first";
    EXPECT_LE(manifest->reserved_seq, store->lastSeq() + 4);
  }
  store.reset();
  const std::string journal = journalPath(dir);
  writeBytes(journal, readBytes(journal).substr(0, store::kJournalHeaderSize));
  Result<RecoveryReport> checked = WeightStore::check(dir.path(), settings);
  ASSERT_TRUE(checked.ok());
  EXPECT_TRUE(checked->damaged());
  EXPECT_EQ(checked->bound_seq, 12u) << "reserved up to 8 + 4 when seq 9 was written";
  expectRepairWithoutReuse(dir.path(), settings, {{"alice", 10}}, 10);
}

/// A format 1 store (before MANIFEST and watermarks): journal-1 with records 1..4 and a torn fifth append.
void writeLegacyStore(const TempDir& dir, const std::string& torn_payload, Dump* expected) {
  store::JournalHeader header;
  header.format = store::kLegacyFormatVersion;
  header.dim_object = 3;
  header.dim_environment = 2;
  std::string bytes = store::encodeJournalHeader(header);
  std::map<std::string, std::vector<double>> latest;
  for (int seq = 1; seq <= 5; ++seq) {
    store::Record record;
    record.seq = seq;
    record.profile = seq % 2 ? "old" : "older";
    record.weights.version = (seq + 1) / 2;
    record.weights.change = WeightChange::kSet;
    record.weights.seq = seq;
    record.weights.time_ns = seq;
    record.weights.object = {1.0 * seq, 2, 3};
    record.weights.environment = {4, 5};
    record.payload = seq == 5 ? torn_payload : "";
    const std::string frame = store::encodeRecord(record, store::kLegacyFormatVersion);
    bytes += seq == 5 ? frame.substr(0, frame.size() - 3) : frame;
    if (seq == 5) break;
    auto& versions = (*expected)[record.profile];
    if (versions.empty()) {
      WeightVersion zero;
      zero.object = {0, 0, 0};
      zero.environment = {0, 0};
      versions.push_back(zero);
    }
    versions.push_back(record.weights);
  }
  writeBytes(dir.file(store::journalFileName(1)), bytes);
}

TEST(WeightStoreLegacy, Format1StoreIsRecoveredAndUpgraded) {
  TempDir dir;
  // The torn fifth record's payload holds a valid format 1 record: the old forward search would resync onto it.
  store::Record forged;
  forged.seq = 5;
  forged.profile = "old";
  forged.weights.version = 3;
  forged.weights.change = WeightChange::kSet;
  forged.weights.object = {7, 7, 7};
  forged.weights.environment = {7, 7};
  Dump expected;
  writeLegacyStore(dir, "x" + store::encodeRecord(forged, store::kLegacyFormatVersion) + "y", &expected);
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  const RecoveryReport& report = store->recoveryReport();
  EXPECT_FALSE(report.damaged()) << report.summary();
  EXPECT_TRUE(report.hasIssue(RecoveryIssue::Kind::kTornTail)) << report.summary();
  EXPECT_TRUE(report.hasIssue(RecoveryIssue::Kind::kLegacyUpgrade)) << report.summary();
  expectSameState(expected, dumpState(*store));
  ASSERT_TRUE(fs::exists(dir.file(store::kManifestFileName)));
  ASSERT_TRUE(fs::exists(dir.file(store::journalFileName(5))));
  EXPECT_EQ(store::fileFormat(readBytes(dir.file(store::journalFileName(5)))), store::kFormatVersion);
  ASSERT_TRUE(store->setWeights("old", {1, 1, 1}, {1, 1}).ok());
  expected = dumpState(*store);
  store.reset();
  store = openOk(dir.path(), smallSettings());
  EXPECT_TRUE(store->recoveryReport().clean()) << store->recoveryReport().summary();
  expectSameState(expected, dumpState(*store));

  // From now on it is a format 2 store: losing MANIFEST is damage, not another legacy upgrade.
  store.reset();
  ASSERT_TRUE(fs::remove(dir.file(store::kManifestFileName)));
  expectLoudDamage(dir.path(), smallSettings(), {"MANIFEST is missing"});
}

TEST(WeightStoreLegacy, InterruptedCreationIsANewStore) {
  TempDir dir;
  { auto store = openOk(dir.path(), smallSettings()); }
  // A crash between creating journal-1 and writing MANIFEST.
  ASSERT_TRUE(fs::remove(dir.file(store::kManifestFileName)));
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_TRUE(store->recoveryReport().clean()) << store->recoveryReport().summary();
  ASSERT_TRUE(store->setWeights("a", {1, 2, 3}, {4, 5}).ok());
  EXPECT_TRUE(fs::exists(dir.file(store::kManifestFileName)));
}

// ---------------------------------------------------------------- failed writes

TEST(WeightStoreFailures, FailedAppendLeavesWeightsAndFilesUnchanged) {
  for (StoreIo failing : {StoreIo::kJournalWrite, StoreIo::kJournalSync}) {
    SCOPED_TRACE(storeIoName(failing));
    TempDir dir;
    auto fail = std::make_shared<std::atomic<bool>>(false);
    WeightStoreSettings settings = smallSettings();
    settings.fault_hook = [fail, failing](StoreIo io) { return *fail && io == failing ? ENOSPC : 0; };
    auto store = openOk(dir.path(), settings);
    ASSERT_TRUE(store->setWeights("alice", {1, 2, 3}, {4, 5}).ok());
    const Dump before = dumpState(*store);
    const auto files = snapshotFiles(dir.path());

    *fail = true;
    auto r = store->applyFeedback("alice", WeightChange::kRerank, {1, 1, 1}, {1, 1}, "payload");
    EXPECT_EQ(r.status().code, StatusCode::kStoreError);
    EXPECT_NE(r.status().message.find("No space left on device"), std::string::npos) << r.status().message;
    EXPECT_NE(r.status().message.find("nothing was changed"), std::string::npos);
    EXPECT_EQ(store->setWeights("bob", {1, 2, 3}, {4, 5}).status().code, StatusCode::kStoreError);
    EXPECT_EQ(store->rollback("alice", 0).status().code, StatusCode::kStoreError);
    EXPECT_EQ(store->resetWeights("alice").status().code, StatusCode::kStoreError);
    expectSameState(before, dumpState(*store));
    EXPECT_EQ(snapshotFiles(dir.path()), files) << "the half-written record was cut off again";

    *fail = false;
    ASSERT_TRUE(store->applyFeedback("alice", WeightChange::kRerank, {1, 1, 1}, {1, 1}).ok());
    EXPECT_EQ(store->latest("alice").value()->version, 2u);
    Dump after = dumpState(*store);
    store.reset();
    store = openOk(dir.path(), smallSettings());
    EXPECT_TRUE(store->recoveryReport().issues.empty()) << store->recoveryReport().summary();
    expectSameState(after, dumpState(*store));
  }
}

TEST(WeightStoreFailures, UndoFailureRefusesWritesUntilReopen) {
  TempDir dir;
  auto fail = std::make_shared<std::atomic<bool>>(false);
  WeightStoreSettings settings = smallSettings();
  settings.fault_hook = [fail](StoreIo io) {
    return *fail && (io == StoreIo::kJournalWrite || io == StoreIo::kJournalTruncate) ? EIO : 0;
  };
  auto store = openOk(dir.path(), settings);
  ASSERT_TRUE(store->setWeights("alice", {1, 2, 3}, {4, 5}).ok());
  const Dump before = dumpState(*store);
  *fail = true;
  auto r = store->setWeights("alice", {7, 7, 7}, {7, 7});
  EXPECT_EQ(r.status().code, StatusCode::kStoreError);
  EXPECT_NE(r.status().message.find("writes are refused"), std::string::npos) << r.status().message;
  *fail = false;
  EXPECT_EQ(store->setWeights("alice", {7, 7, 7}, {7, 7}).status().code, StatusCode::kStoreError)
      << "a journal with a half record behind the last good one must not be appended to";
  expectSameState(before, dumpState(*store));
  store.reset();
  store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store);
  EXPECT_TRUE(store->recoveryReport().hasIssue(RecoveryIssue::Kind::kTornTail)) << "the half record is found";
  expectSameState(before, dumpState(*store));
  EXPECT_TRUE(store->setWeights("alice", {7, 7, 7}, {7, 7}).ok());
}

/// Real file-size limit instead of the hook: the kernel accepts part of the record, then refuses (EFBIG).
TEST(WeightStoreFailures, RealShortWriteFromTheFileSizeLimit) {
  TempDir dir;
  auto store = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(store->setWeights("alice", {1, 2, 3}, {4, 5}).ok());
  const Dump before = dumpState(*store);
  const std::string journal = dir.file(onlyJournal(dir));
  const auto size = fs::file_size(journal);

  struct rlimit old_limit {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  struct rlimit limit = old_limit;
  limit.rlim_cur = size + 100;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limit), 0);
  auto r = store->applyFeedback("alice", WeightChange::kRerank, {1, 1, 1}, {1, 1}, std::string(1000, 'p'));
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::signal(SIGXFSZ, old_handler);

  EXPECT_EQ(r.status().code, StatusCode::kStoreError);
  EXPECT_NE(r.status().message.find("File too large"), std::string::npos) << r.status().message;
  EXPECT_EQ(fs::file_size(journal), size) << "the partial record was cut off";
  expectSameState(before, dumpState(*store));
  ASSERT_TRUE(store->applyFeedback("alice", WeightChange::kRerank, {1, 1, 1}, {1, 1}, std::string(1000, 'p')).ok());
  Dump after = dumpState(*store);
  store.reset();
  store = openOk(dir.path(), smallSettings());
  EXPECT_TRUE(store->recoveryReport().issues.empty());
  expectSameState(after, dumpState(*store));
}

TEST(WeightStoreFailures, FailedSnapshotDoesNotFailTheAcknowledgedWrite) {
  for (StoreIo failing : {StoreIo::kFileWrite, StoreIo::kFileSync, StoreIo::kRename, StoreIo::kDirectorySync}) {
    SCOPED_TRACE(storeIoName(failing));
    TempDir dir;
    auto fail = std::make_shared<std::atomic<bool>>(false);
    WeightStoreSettings settings = smallSettings(3);
    settings.fault_hook = [fail, failing](StoreIo io) { return *fail && io == failing ? EIO : 0; };
    auto store = openOk(dir.path(), settings);
    std::mt19937_64 rng(8);
    randomOps(*store, rng, 2);
    *fail = true;
    auto r = store->applyFeedback("alice", WeightChange::kRerank, {1, 1, 1}, {1, 1});
    EXPECT_TRUE(r.ok()) << "the record was durable before the snapshot was tried: " << r.status().toString();
    EXPECT_EQ(store->lastMaintenanceStatus().code, StatusCode::kStoreError);
    *fail = false;
    randomOps(*store, rng, 4);
    EXPECT_TRUE(store->lastMaintenanceStatus().ok()) << store->lastMaintenanceStatus().toString();
    Dump expected = dumpState(*store);
    store.reset();
    store = openOk(dir.path(), smallSettings(3));
    EXPECT_TRUE(store->recoveryReport().clean()) << store->recoveryReport().summary();
    expectSameState(expected, dumpState(*store));
  }
}

TEST(WeightStoreFailures, NewJournalNotKnownDurableIsNotWrittenTo) {
  TempDir dir;
  auto syncs_to_pass = std::make_shared<std::atomic<int>>(1000000);
  WeightStoreSettings settings = smallSettings();
  settings.fault_hook = [syncs_to_pass](StoreIo io) {
    return io == StoreIo::kDirectorySync && (*syncs_to_pass)-- <= 0 ? EIO : 0;
  };
  auto store = openOk(dir.path(), settings);
  std::mt19937_64 rng(9);
  randomOps(*store, rng, 5);
  const Dump before = dumpState(*store);
  *syncs_to_pass = 1;  // the new journal's directory sync passes, MANIFEST's (naming it) fails
  EXPECT_EQ(store->snapshotNow().code, StatusCode::kStoreError);
  ASSERT_TRUE(fs::exists(dir.file(store::journalFileName(6))));
  auto r = store->setWeights("alice", {1, 2, 3}, {4, 5});
  EXPECT_EQ(r.status().code, StatusCode::kStoreError);
  EXPECT_NE(r.status().message.find("not yet durable"), std::string::npos) << r.status().message;
  expectSameState(before, dumpState(*store));
  *syncs_to_pass = 1000000;
  ASSERT_TRUE(store->setWeights("alice", {1, 2, 3}, {4, 5}).ok());
  Dump after = dumpState(*store);
  store.reset();
  store = openOk(dir.path(), smallSettings());
  EXPECT_TRUE(store->recoveryReport().issues.empty()) << store->recoveryReport().summary();
  expectSameState(after, dumpState(*store));
  EXPECT_GT(fs::file_size(dir.file(store::journalFileName(6))), store::kJournalHeaderSize)
      << "the write went to the new journal (I2)";
}

// ---------------------------------------------------------------- lock and concurrency

TEST(WeightStore, SecondStoreOnTheSameDirectoryFailsClearly) {
  TempDir dir;
  auto first = openOk(dir.path(), smallSettings());
  ASSERT_TRUE(first);
  auto second = WeightStore::open(dir.path(), smallSettings());
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code, StatusCode::kStoreError);
  EXPECT_NE(second.status().message.find("already open in another weight store"), std::string::npos)
      << second.status().message;
  EXPECT_NE(second.status().message.find(std::to_string(::getpid())), std::string::npos) << "names the holder";

  pid_t child = ::fork();
  if (child == 0) _exit(WeightStore::open(dir.path(), smallSettings()).ok() ? 1 : 0);
  int wstatus = 0;
  ASSERT_EQ(::waitpid(child, &wstatus, 0), child);
  EXPECT_TRUE(WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0) << "another process is refused as well";

  first.reset();
  EXPECT_TRUE(WeightStore::open(dir.path(), smallSettings()).ok()) << "the lock goes with the store";
}

TEST(WeightStore, ConcurrentWritersAndReaders) {
  TempDir dir;
  auto store = openOk(dir.path(), smallSettings(16));
  constexpr int kWriters = 4;
  constexpr int kPerWriter = 40;
  std::atomic<bool> done{false};
  std::atomic<int> read_errors{0};
  std::thread reader([&] {
    while (!done) {
      for (int w = 0; w < kWriters; ++w) {
        auto latest = store->latest("w" + std::to_string(w));
        if (latest.ok() && latest.value()->object[0] != static_cast<double>(latest.value()->version)) ++read_errors;
      }
    }
  });
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&, w] {
      for (int i = 0; i < kPerWriter; ++i) {
        if (!store->applyFeedback("w" + std::to_string(w), WeightChange::kRerank, {1, 0, 0}, {0, 0}).ok()) {
          ++read_errors;
        }
      }
    });
  }
  for (auto& t : writers) t.join();
  done = true;
  reader.join();
  EXPECT_EQ(read_errors, 0);
  EXPECT_EQ(store->lastSeq(), static_cast<std::uint64_t>(kWriters * kPerWriter));
  Dump expected = dumpState(*store);
  for (int w = 0; w < kWriters; ++w) {
    EXPECT_EQ(store->latest("w" + std::to_string(w)).value()->object[0], kPerWriter);
  }
  store.reset();
  store = openOk(dir.path(), smallSettings(16));
  expectSameState(expected, dumpState(*store));
}

// ---------------------------------------------------------------- SIGKILL at random points

std::string crashProfile(std::uint64_t seq) { return "crash" + std::to_string(seq % 3); }
std::vector<double> crashDelta(std::uint64_t seq, std::size_t n, std::size_t salt) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(static_cast<double>(seq * 31 + i * 7 + salt));
  return v;
}

WeightStoreSettings crashSettings() {
  WeightStoreSettings s;
  s.dim_object = 20;
  s.dim_environment = 10;
  s.snapshot_every = 5;
  s.keep_snapshots = 2;
  return s;
}

/// Child: append feedback forever, reporting each seq through the pipe after applyFeedback returned.
[[noreturn]] void crashChild(const std::string& dir, int ack_fd, std::uint64_t seed) {
  auto opened = WeightStore::open(dir, crashSettings());
  if (!opened.ok()) _exit(3);
  auto store = std::move(opened).value();
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 100000; ++i) {
    std::uint64_t seq = store->lastSeq() + 1;
    std::string payload(rng() % (256 * 1024), static_cast<char>(seq));
    auto r = store->applyFeedback(crashProfile(seq), WeightChange::kRerank, crashDelta(seq, 20, 0),
                                  crashDelta(seq, 10, 1), payload);
    if (!r.ok() || r.value()->seq != seq) _exit(4);
    if (::write(ack_fd, &seq, sizeof seq) != sizeof seq) _exit(5);
  }
  _exit(0);
}

TEST(WeightStoreCrash, SigkillAtRandomPointsLosesNoAcknowledgedRecord) {
  TempDir dir;
  std::mt19937_64 rng(20240601);
  std::uint64_t max_acked = 0;
  int torn_tails = 0;
  int records_unacked_but_durable = 0;
  constexpr int kRounds = 16;
  for (int round = 0; round < kRounds; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const std::uint64_t child_seed = rng();
    pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      crashChild(dir.path(), fds[1], child_seed);
    }
    ::close(fds[1]);
    const int kill_after = static_cast<int>(rng() % 25);
    int acks = 0;
    std::uint64_t seq = 0;
    while (acks < kill_after && ::read(fds[0], &seq, sizeof seq) == sizeof seq) {
      EXPECT_EQ(seq, max_acked + 1) << "acks arrive in seq order";
      max_acked = seq;
      ++acks;
    }
    volatile std::uint64_t spin = rng() % 2000000;
    while (spin > 0) spin = spin - 1;
    ::kill(child, SIGKILL);
    while (::read(fds[0], &seq, sizeof seq) == sizeof seq) max_acked = seq;
    ::close(fds[0]);
    int wstatus = 0;
    ASSERT_EQ(::waitpid(child, &wstatus, 0), child);
    ASSERT_TRUE(WIFSIGNALED(wstatus)) << "child exited early with " << WEXITSTATUS(wstatus);

    auto store = openOk(dir.path(), crashSettings());
    ASSERT_TRUE(store);
    const RecoveryReport& report = store->recoveryReport();
    EXPECT_FALSE(report.damaged()) << report.summary();
    EXPECT_FALSE(report.hasIssue(RecoveryIssue::Kind::kCorruptSnapshot)) << report.summary();
    torn_tails += report.hasIssue(RecoveryIssue::Kind::kTornTail);
    const std::uint64_t last = store->lastSeq();
    ASSERT_GE(last, max_acked) << "an acknowledged record was lost";
    ASSERT_LE(last, max_acked + 1) << "at most the one record in flight can be durable without its ack";
    records_unacked_but_durable += last > max_acked;
    max_acked = last;

    // Every version equals the replay of the deltas of its seqs, bit for bit.
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> replay;
    std::map<std::string, std::uint64_t> versions;
    for (std::uint64_t s = 1; s <= last; ++s) {
      auto& w = replay[crashProfile(s)];
      if (w.first.empty()) {
        w.first.assign(20, 0.0);
        w.second.assign(10, 0.0);
      }
      std::vector<double> d_o = crashDelta(s, 20, 0);
      std::vector<double> d_e = crashDelta(s, 10, 1);
      for (std::size_t i = 0; i < 20; ++i) w.first[i] += d_o[i];
      for (std::size_t i = 0; i < 10; ++i) w.second[i] += d_e[i];
      auto v = store->version(crashProfile(s), ++versions[crashProfile(s)]);
      ASSERT_TRUE(v.ok()) << "seq " << s << ": " << v.status().toString();
      ASSERT_EQ(v.value()->seq, s);
      ASSERT_TRUE(sameBits(v.value()->object, w.first)) << "seq " << s;
      ASSERT_TRUE(sameBits(v.value()->environment, w.second)) << "seq " << s;
    }
    store.reset();
    store = openOk(dir.path(), crashSettings());
    EXPECT_TRUE(store->recoveryReport().issues.empty())
        << "recovery left nothing torn: " << store->recoveryReport().summary();
  }
  std::cout << "[ INFO     ] " << kRounds << " kills, " << max_acked << " records, " << torn_tails
            << " torn tails recovered, " << records_unacked_but_durable << " durable records whose ack was lost\n";
  EXPECT_GT(max_acked, 0u);
}

}  // namespace
}  // namespace coactive
