#include "coactive_learner/weight_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "coactive_learner/store_io.h"
#include "store_recovery.h"

namespace coactive {
namespace {

using store::io::ioError;

constexpr char kLockFile[] = "LOCK";
constexpr char kArchiveDir[] = "archive";
constexpr std::size_t kMaxPayloadLimit = 1u << 30;

Status checkVector(const std::string& name, const std::vector<double>& values, std::size_t expected) {
  if (values.size() != expected) {
    return Status::error(StatusCode::kDimensionMismatch, name + " has " + std::to_string(values.size()) +
                                                             " values, expected " + std::to_string(expected));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return Status::error(StatusCode::kNonFinite, name + "[" + std::to_string(i) + "] is not finite");
    }
  }
  return Status::success();
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

Status validateSettings(const std::string& directory, const WeightStoreSettings& settings) {
  auto invalid = [](const std::string& m) { return Status::error(StatusCode::kInvalidArgument, m); };
  if (directory.empty()) return invalid("store directory is empty");
  if (settings.dim_object == 0 || settings.dim_environment == 0) {
    return invalid("dim_object and dim_environment must be positive");
  }
  if (settings.dim_object > UINT32_MAX || settings.dim_environment > UINT32_MAX) return invalid("dimension too large");
  if (settings.keep_snapshots == 0) return invalid("keep_snapshots must be at least 1");
  if (settings.max_profile_length == 0 || settings.max_profile_length > UINT16_MAX) {
    return invalid("max_profile_length must be in 1..65535");
  }
  if (settings.max_request_id_length > UINT16_MAX) return invalid("max_request_id_length must be at most 65535");
  if (settings.max_payload_bytes > kMaxPayloadLimit) return invalid("max_payload_bytes must be at most 1 GiB");
  if (settings.seq_reserve == 0) return invalid("seq_reserve must be at least 1");
  return Status::success();
}

/// flock()s directory/LOCK exclusively; `create` makes the file (and records the pid), else a missing file is fine
/// and *fd stays -1.
Status lockStore(const std::string& directory, bool create, int* fd_out) {
  const std::string lock_path = directory + "/" + kLockFile;
  int fd = ::open(lock_path.c_str(), O_RDWR | O_CLOEXEC | (create ? O_CREAT : 0), 0644);
  if (fd < 0 && !create && errno == ENOENT) return Status::success();
  if (fd < 0) return ioError("cannot open lock file", lock_path, errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    int err = errno;
    char holder[32] = {0};
    ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
    ::close(fd);
    if (err == EWOULDBLOCK) {
      std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string("unknown");
      pid.erase(std::remove(pid.begin(), pid.end(), '\n'), pid.end());
      return Status::error(StatusCode::kStoreError, "store directory " + directory +
                                                        " is already open in another weight store (LOCK held by "
                                                        "process " +
                                                        pid + "); only one process may use it");
    }
    return ioError("cannot lock", lock_path, err);
  }
  if (create) {
    std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || store::io::pwriteAll(fd, pid.data(), pid.size(), 0) != 0) {
      int err = errno;
      ::close(fd);
      return ioError("cannot write lock file", lock_path, err);
    }
  }
  *fd_out = fd;
  return Status::success();
}

}  // namespace

const char* storeIoName(StoreIo io) {
  switch (io) {
    case StoreIo::kJournalWrite:
      return "journal write";
    case StoreIo::kJournalSync:
      return "journal fdatasync";
    case StoreIo::kJournalTruncate:
      return "journal truncate";
    case StoreIo::kFileWrite:
      return "file write";
    case StoreIo::kFileSync:
      return "file fsync";
    case StoreIo::kRename:
      return "rename";
    case StoreIo::kDirectorySync:
      return "directory fsync";
    case StoreIo::kRemove:
      return "remove";
  }
  return "unknown";
}

const char* recoveryIssueKindName(RecoveryIssue::Kind kind) {
  switch (kind) {
    case RecoveryIssue::Kind::kTornTail:
      return "torn journal tail";
    case RecoveryIssue::Kind::kJournalDamage:
      return "journal damage";
    case RecoveryIssue::Kind::kMissingRecords:
      return "missing records";
    case RecoveryIssue::Kind::kManifestDamage:
      return "MANIFEST damage";
    case RecoveryIssue::Kind::kCorruptSnapshot:
      return "corrupt snapshot";
    case RecoveryIssue::Kind::kRecordsFromArchive:
      return "records read from the archive";
    case RecoveryIssue::Kind::kLeftoverTempFile:
      return "leftover temporary file";
    case RecoveryIssue::Kind::kLegacyUpgrade:
      return "format 1 store upgraded";
  }
  return "unknown";
}

bool RecoveryReport::clean() const {
  return std::all_of(issues.begin(), issues.end(), [](const RecoveryIssue& i) {
    return i.kind == RecoveryIssue::Kind::kLeftoverTempFile || i.kind == RecoveryIssue::Kind::kLegacyUpgrade;
  });
}

bool RecoveryReport::damaged() const {
  return std::any_of(issues.begin(), issues.end(), [](const RecoveryIssue& i) { return i.damage; });
}

bool RecoveryReport::hasIssue(RecoveryIssue::Kind kind) const {
  return std::any_of(issues.begin(), issues.end(), [kind](const RecoveryIssue& i) { return i.kind == kind; });
}

std::string RecoveryReport::summary() const {
  std::ostringstream out;
  out << "restored seq " << last_seq << " from " << (snapshot_file.empty() ? std::string("no snapshot") : snapshot_file)
      << " + " << records_replayed << " journal records (" << journals_read << " journals, " << records_skipped
      << " records already in the snapshot)";
  if (bytes_discarded > 0) out << "; " << bytes_discarded << " bytes of torn appends cut from journals";
  if (repaired) {
    out << "; REPAIRED: continuing after seq " << bound_seq << ", every profile skipped " << versions_skipped
        << " version numbers (lost in recovery)";
  }
  for (const RecoveryIssue& issue : issues) {
    out << "; " << (issue.damage ? "DAMAGE: " : "") << recoveryIssueKindName(issue.kind) << " in " << issue.file;
    if (issue.offset > 0) out << " at offset " << issue.offset;
    out << " (";
    if (issue.bytes > 0) out << issue.bytes << " bytes, ";
    out << issue.reason << ")";
    if (!issue.moved_to.empty()) out << " kept in " << issue.moved_to;
  }
  return out.str();
}

Status WeightStore::validateProfile(const std::string& profile, std::size_t max_length) {
  if (profile.empty()) return Status::error(StatusCode::kInvalidArgument, "profile is empty");
  if (profile.size() > max_length) {
    return Status::error(StatusCode::kInvalidArgument, "profile is " + std::to_string(profile.size()) +
                                                           " characters long, at most " + std::to_string(max_length) +
                                                           " allowed");
  }
  if (profile[0] == '.') return Status::error(StatusCode::kInvalidArgument, "profile must not start with '.'");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(profile[i]);
    bool ok = std::isalnum(c) || c == '.' || c == '_' || c == '@' || c == '+' || c == '-';
    if (!ok) {
      std::ostringstream code;
      code << "character code " << static_cast<int>(c);
      return Status::error(StatusCode::kInvalidArgument,
                           "profile contains " + (std::isprint(c) ? quoted(std::string(1, profile[i])) : code.str()) +
                               " at index " + std::to_string(i) + " (allowed: letters, digits, . _ @ + -)");
    }
  }
  return Status::success();
}

WeightStore::WeightStore(std::string directory, WeightStoreSettings settings)
    : directory_(std::move(directory)), settings_(std::move(settings)) {}

WeightStore::~WeightStore() {
  // A clean close vouches for every record present (I1), so a later loss of the last one is damage, not a tear.
  if (journal_fd_ >= 0 && broken_.empty() &&
      (watermark_.acked_seq != state_.seq || watermark_.written_seq != state_.seq)) {
    writeWatermark(state_.seq, state_.seq);
  }
  if (journal_fd_ >= 0) ::close(journal_fd_);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

Result<std::unique_ptr<WeightStore>> WeightStore::open(const std::string& directory, WeightStoreSettings settings) {
  Status status = validateSettings(directory, settings);
  if (!status.ok()) return status;
  std::error_code ec;
  bool created = std::filesystem::create_directories(directory, ec);
  if (ec)
    return Status::error(StatusCode::kStoreError, "cannot create store directory " + directory + ": " + ec.message());
  if (!std::filesystem::is_directory(directory, ec)) {
    return Status::error(StatusCode::kStoreError, "store path " + directory + " is not a directory");
  }
  std::unique_ptr<WeightStore> store(new WeightStore(directory, std::move(settings)));
  if (created) {
    std::filesystem::path parent = std::filesystem::absolute(directory, ec).parent_path();
    status = store::io::syncDirectory(parent.string(), store->settings_.fault_hook);
    if (!status.ok()) return status;
  }
  status = store->lockDirectory();
  if (!status.ok()) return status;
  status = store->recover();
  if (!status.ok()) return status;
  return Result<std::unique_ptr<WeightStore>>(std::move(store));
}

Result<RecoveryReport> WeightStore::check(const std::string& directory, WeightStoreSettings settings) {
  Status status = validateSettings(directory, settings);
  if (!status.ok()) return status;
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    return Status::error(StatusCode::kStoreError, "no store directory " + directory);
  }
  int lock_fd = -1;
  status = lockStore(directory, false, &lock_fd);
  if (!status.ok()) return status;
  settings.repair_damage = false;
  Result<store::RecoveryPlan> plan = store::planRecovery(directory, settings);
  if (lock_fd >= 0) ::close(lock_fd);
  if (!plan.ok()) return plan.status();
  return std::move(plan.value().report);
}

std::string WeightStore::path(const std::string& name) const { return directory_ + "/" + name; }

int WeightStore::fault(StoreIo io) const { return store::io::injected(settings_.fault_hook, io); }

std::int64_t WeightStore::now() const {
  if (settings_.clock) return settings_.clock();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Status WeightStore::lockDirectory() { return lockStore(directory_, true, &lock_fd_); }

Status WeightStore::recover() {
  Result<store::RecoveryPlan> planned = store::planRecovery(directory_, settings_);
  if (!planned.ok()) return planned.status();
  store::RecoveryPlan& plan = planned.value();
  const bool repair = plan.report.damaged();
  if (repair && !settings_.repair_damage) return Status::error(StatusCode::kStoreError, plan.report.damage_summary);
  report_ = plan.report;
  reserved_seq_ = plan.have_manifest ? plan.manifest.reserved_seq : 0;
  Status status = Status::success();
  // R6: the bound goes to disk before any evidence of it is moved aside.
  if (repair) {
    status = writeManifest(plan.have_manifest ? plan.manifest.active_first_seq : plan.bound_seq + 1, plan.bound_seq);
  }
  if (status.ok()) status = removeTempFiles(plan.temp_files);
  if (status.ok()) status = quarantine(plan);
  if (!status.ok()) return status;
  {
    std::unique_lock<std::shared_mutex> lock(state_mutex_);
    state_ = std::move(plan.state);
  }
  snapshot_seq_ = plan.snapshot_seq;
  status = repair ? persistRepair(plan) : openJournalAfterRecovery(plan);
  if (!status.ok()) return status;
  report_.reserved_seq = reserved_seq_;
  records_since_snapshot_ = static_cast<std::size_t>(state_.seq - snapshot_seq_);
  return Status::success();
}

Status WeightStore::removeTempFiles(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    Status status = store::io::removeFile(path(name), settings_.fault_hook);
    if (!status.ok()) return status;
  }
  return names.empty() ? Status::success() : store::io::syncDirectory(directory_, settings_.fault_hook);
}

Status WeightStore::quarantine(store::RecoveryPlan& plan) {
  auto moveAside = [this](const std::string& name, std::size_t issue) {
    const std::string moved_to = store::io::quarantineName(directory_, name);
    Status status = store::io::renameDurably(directory_, name, directory_, moved_to, settings_.fault_hook);
    if (status.ok()) report_.issues[issue].moved_to = moved_to;
    return status;
  };
  for (const store::AsideFile& snapshot : plan.corrupt_snapshots) {
    Status status = moveAside(snapshot.name, snapshot.issue);
    if (!status.ok()) return status;
  }
  if (!plan.cut_file.empty()) {
    // I3/R4: the cut bytes are durable in their side file before the journal loses them.
    Status status = Status::success();
    if (plan.cut_offset < store::kJournalHeaderSizeV1) {
      status = moveAside(plan.cut_file, plan.cut_issue);
    } else {
      std::string bytes;
      status = store::io::readFile(path(plan.cut_file), &bytes);
      const std::string moved_to = store::io::quarantineName(directory_, plan.cut_file);
      if (status.ok()) {
        status =
            store::io::writeFileAtomically(directory_, moved_to, bytes.substr(plan.cut_offset), settings_.fault_hook)
                .status;
      }
      if (status.ok()) status = store::io::truncateFile(path(plan.cut_file), plan.cut_offset, settings_.fault_hook);
      if (status.ok()) report_.issues[plan.cut_issue].moved_to = moved_to;
    }
    if (!status.ok()) return status;
  }
  for (const store::AsideFile& journal : plan.journals_aside) {
    Status status = moveAside(journal.name, journal.issue);
    if (!status.ok()) return status;
  }
  return Status::success();
}

// R6: no version number given out before the damage can be given out again.
Status WeightStore::persistRepair(const store::RecoveryPlan& plan) {
  const std::uint64_t bound = plan.bound_seq;
  report_.versions_skipped = bound > state_.seq ? bound - state_.seq : 0;
  report_.repaired = true;
  {
    std::unique_lock<std::shared_mutex> lock(state_mutex_);
    state_.skipTo(bound);
  }
  Status status = createJournal(bound + 1);
  if (!status.ok()) return status;
  const store::Snapshot snapshot = state_.toSnapshot(static_cast<std::uint32_t>(settings_.dim_object),
                                                     static_cast<std::uint32_t>(settings_.dim_environment));
  status = store::io::writeFileAtomically(directory_, store::snapshotFileName(bound), store::encodeSnapshot(snapshot),
                                          settings_.fault_hook)
               .status;
  if (!status.ok()) return status;
  snapshot_seq_ = bound;
  status = writeManifest(bound + 1, bound + settings_.seq_reserve);
  if (!status.ok()) return status;
  maintenance_status_ = removeObsoleteFiles();
  return Status::success();
}

Status WeightStore::openJournalAfterRecovery(const store::RecoveryPlan& plan) {
  const std::uint64_t last = state_.seq;
  if (plan.newest_journal != 0 && plan.newest_format == store::kFormatVersion) {
    Status status = openActiveJournal(plan.newest_journal, plan.newest_size);
    if (status.ok() && !plan.have_manifest) {
      status = writeManifest(plan.newest_journal, last + settings_.seq_reserve);
    } else if (status.ok() && plan.newest_journal != plan.manifest.active_first_seq) {
      status = writeManifest(plan.newest_journal, reserved_seq_);  // R4: a rotation that crashed before MANIFEST
    }
    if (status.ok() && (watermark_.acked_seq != last || watermark_.written_seq != last)) {
      status = writeWatermark(last, last);
    }
    return status;
  }
  // R5: no journal yet, or a format 1 one: a format 2 journal, then a MANIFEST naming it.
  Status status = createJournal(last + 1);
  if (status.ok()) {
    status = writeManifest(last + 1, plan.have_manifest ? std::max(reserved_seq_, last) : last + settings_.seq_reserve);
  }
  if (status.ok() && plan.newest_journal != 0) {
    RecoveryIssue issue;
    issue.kind = RecoveryIssue::Kind::kLegacyUpgrade;
    issue.file = store::journalFileName(last + 1);
    issue.reason = "format 1 journals kept for reading; appends go to this format 2 journal";
    report_.issues.push_back(issue);
  }
  return status;
}

Status WeightStore::openActiveJournal(std::uint64_t first_seq, std::uint64_t size) {
  const std::string file = path(store::journalFileName(first_seq));
  std::string head;
  Status status = store::io::readFilePrefix(file, store::kJournalHeaderSize, &head);
  if (!status.ok()) return status;
  Result<store::JournalHeader> header = store::decodeJournalHeader(head);
  if (!header.ok() || header->format != store::kFormatVersion) {
    return Status::error(StatusCode::kStoreError, "journal " + file + " has no format 2 header to append after");
  }
  int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return ioError("cannot open journal", file, errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || static_cast<std::uint64_t>(st.st_size) != size) {
    ::close(fd);
    return Status::error(StatusCode::kStoreError, "journal " + file + " changed size while opening");
  }
  if (journal_fd_ >= 0) ::close(journal_fd_);
  journal_fd_ = fd;
  journal_first_seq_ = first_seq;
  journal_size_ = size;
  watermark_slots_ = head.substr(store::kJournalHeaderSizeV1);
  watermark_ = header->watermark;
  return Status::success();
}

Status WeightStore::createJournal(std::uint64_t first_seq) {
  store::JournalHeader header;
  header.dim_object = static_cast<std::uint32_t>(settings_.dim_object);
  header.dim_environment = static_cast<std::uint32_t>(settings_.dim_environment);
  header.first_seq = first_seq;
  header.watermark = {first_seq - 1, first_seq - 1};
  store::io::AtomicWrite write = store::io::writeFileAtomically(
      directory_, store::journalFileName(first_seq), store::encodeJournalHeader(header), settings_.fault_hook);
  if (!write.renamed) return write.status;
  // The new journal exists under its final name: by I2 nothing more may go to the old one.
  Status opened = openActiveJournal(first_seq, store::kJournalHeaderSize);
  if (!opened.ok()) {
    broken_ = "the new journal " + store::journalFileName(first_seq) + " cannot be opened (" + opened.message +
              "); reopen the store";
    return opened;
  }
  if (!write.status.ok()) directory_sync_pending_ = true;
  return write.status;
}

Status WeightStore::writeManifest(std::uint64_t active_first_seq, std::uint64_t reserved_seq) {
  store::Manifest manifest;
  manifest.dim_object = static_cast<std::uint32_t>(settings_.dim_object);
  manifest.dim_environment = static_cast<std::uint32_t>(settings_.dim_environment);
  manifest.active_first_seq = active_first_seq;
  manifest.reserved_seq = reserved_seq;
  Status status = store::io::writeFileAtomically(directory_, store::kManifestFileName, store::encodeManifest(manifest),
                                                 settings_.fault_hook)
                      .status;
  if (!status.ok()) return status;
  // The directory sync that made MANIFEST durable made every earlier entry (a new journal) durable too.
  reserved_seq_ = reserved_seq;
  directory_sync_pending_ = false;
  if (active_first_seq == journal_first_seq_) manifest_pending_ = false;
  return Status::success();
}

Status WeightStore::writeWatermark(std::uint64_t acked_seq, std::uint64_t written_seq) {
  const std::string file = path(store::journalFileName(journal_first_seq_));
  const std::string slot = store::encodeWatermarkSlot({acked_seq, written_seq});
  const std::size_t at = store::watermarkSlotOffset(written_seq);
  int err = store::io::pwriteAll(journal_fd_, slot.data(), slot.size(), at);
  if (err == 0 && ::fdatasync(journal_fd_) != 0) err = errno;
  if (err != 0) return ioError("cannot write the watermark of", file, err);
  watermark_slots_.replace(at - store::kJournalHeaderSizeV1, slot.size(), slot);
  watermark_ = {acked_seq, written_seq};
  return Status::success();
}

Status WeightStore::settlePendingWrites() {
  if (directory_sync_pending_) {
    Status synced = store::io::syncDirectory(directory_, settings_.fault_hook);
    if (!synced.ok()) {
      return Status::error(StatusCode::kStoreError, synced.message + " (the active journal is not yet durable)");
    }
    directory_sync_pending_ = false;
  }
  if (manifest_pending_) {
    Status named = writeManifest(journal_first_seq_, std::max(reserved_seq_, state_.seq));
    if (!named.ok()) {
      return Status::error(
          StatusCode::kStoreError,
          named.message + " (MANIFEST does not yet name the active journal, which is not yet durable)");
    }
  }
  return Status::success();
}

Status WeightStore::appendFrame(const std::string& frame, std::uint64_t seq) {
  const std::string file = path(store::journalFileName(journal_first_seq_));
  const std::size_t slot_at = store::watermarkSlotOffset(seq);
  const std::size_t slot_index = slot_at - store::kJournalHeaderSizeV1;
  const std::string slot = store::encodeWatermarkSlot({seq - 1, seq});
  std::string what = "cannot append to";
  bool slot_written = false;
  int err = fault(StoreIo::kJournalWrite);
  if (err != 0) {
    store::io::pwriteAll(journal_fd_, frame.data(), frame.size() / 2, journal_size_);
  } else {
    err = store::io::pwriteAll(journal_fd_, frame.data(), frame.size(), journal_size_);
  }
  if (err == 0) {
    slot_written = true;
    err = store::io::pwriteAll(journal_fd_, slot.data(), slot.size(), slot_at);
  }
  if (err == 0) {
    what = "cannot fdatasync";
    err = fault(StoreIo::kJournalSync);
    if (err == 0 && ::fdatasync(journal_fd_) != 0) err = errno;
  }
  if (err == 0) {
    journal_size_ += frame.size();
    watermark_slots_.replace(slot_index, slot.size(), slot);
    watermark_ = {seq - 1, seq};
    return Status::success();
  }
  // Undo: the old watermark back and the partial record cut off, so the next append follows a valid record.
  int cut = fault(StoreIo::kJournalTruncate);
  if (cut == 0 && slot_written) {
    cut = store::io::pwriteAll(journal_fd_, watermark_slots_.data() + slot_index, slot.size(), slot_at);
  }
  if (cut == 0 && ::ftruncate(journal_fd_, static_cast<off_t>(journal_size_)) != 0) cut = errno;
  if (cut == 0 && ::fdatasync(journal_fd_) != 0) cut = errno;
  Status status = ioError(what, file, err);
  status.message += "; nothing was changed";
  if (cut != 0) {
    broken_ = "writes are refused: cutting the failed append off " + file + " failed (" + std::strerror(cut) +
              "); reopen the store to recover";
    status.message += "; " + broken_;
  }
  return status;
}

Result<WeightStore::VersionPtr> WeightStore::commit(const std::string& profile, std::shared_ptr<WeightVersion> next,
                                                    const std::string& payload, const std::string& request_id) {
  if (!broken_.empty()) return Status::error(StatusCode::kStoreError, broken_);
  Status status = settlePendingWrites();
  const std::uint64_t seq = state_.seq + 1;
  if (status.ok() && seq > reserved_seq_) status = writeManifest(journal_first_seq_, seq - 1 + settings_.seq_reserve);
  if (!status.ok()) return Status::error(StatusCode::kStoreError, status.message + "; nothing was changed");
  store::Record record;
  record.seq = seq;
  record.profile = profile;
  record.request_id = request_id;
  record.weights = std::move(*next);
  record.weights.version = state_.nextVersion(profile);
  record.weights.seq = seq;
  record.weights.time_ns = now();
  record.payload = payload;
  status = appendFrame(store::encodeRecord(record), seq);
  if (!status.ok()) return status;
  VersionPtr applied;
  {
    std::unique_lock<std::shared_mutex> lock(state_mutex_);
    state_.apply(record);
    applied = state_.profiles[profile].versions.back();
  }
  ++records_since_snapshot_;
  if (settings_.snapshot_every > 0 && records_since_snapshot_ >= settings_.snapshot_every) {
    maintenance_status_ = rotateAndSnapshot();
    if (!maintenance_status_.ok()) ++maintenance_failures_;
  }
  return applied;
}

Status WeightStore::rotateAndSnapshot() {
  if (!broken_.empty()) return Status::error(StatusCode::kStoreError, broken_);
  Status status = settlePendingWrites();
  if (!status.ok()) return status;
  const std::uint64_t seq = state_.seq;
  if (journal_first_seq_ <= seq) {
    // I4: journal-(seq+1), then MANIFEST naming it, then the snapshot.
    status = createJournal(seq + 1);
    if (journal_first_seq_ != seq + 1) return status;
    manifest_pending_ = true;
    if (!status.ok()) return status;
    status = writeManifest(seq + 1, reserved_seq_);
    if (!status.ok()) return status;
  }
  if (seq > snapshot_seq_) {
    const store::Snapshot snapshot = state_.toSnapshot(static_cast<std::uint32_t>(settings_.dim_object),
                                                       static_cast<std::uint32_t>(settings_.dim_environment));
    store::io::AtomicWrite write = store::io::writeFileAtomically(
        directory_, store::snapshotFileName(seq), store::encodeSnapshot(snapshot), settings_.fault_hook);
    if (!write.status.ok()) return write.status;
    snapshot_seq_ = seq;
    records_since_snapshot_ = 0;
  }
  return removeObsoleteFiles();
}

Status WeightStore::removeObsoleteFiles() {
  std::vector<std::string> names;
  Status status = store::io::listDirectory(directory_, &names);
  if (!status.ok()) return status;
  std::vector<std::uint64_t> snapshots;
  std::vector<std::uint64_t> journals;
  for (const std::string& name : names) {
    std::uint64_t number = 0;
    if (store::parseSnapshotFileName(name, &number) && number <= snapshot_seq_) snapshots.push_back(number);
    if (store::parseJournalFileName(name, &number)) journals.push_back(number);
  }
  if (snapshots.empty()) return Status::success();
  std::sort(snapshots.rbegin(), snapshots.rend());
  std::sort(journals.begin(), journals.end());
  const std::size_t keep = std::min(settings_.keep_snapshots, snapshots.size());
  const std::uint64_t oldest_kept = snapshots[keep - 1];

  bool removed = false;
  for (std::size_t i = keep; i < snapshots.size(); ++i) {
    status = store::io::removeFile(path(store::snapshotFileName(snapshots[i])), settings_.fault_hook);
    if (!status.ok()) return status;
    removed = true;
  }
  const std::string archive = path(kArchiveDir);
  for (std::size_t i = 0; i + 1 < journals.size(); ++i) {
    if (journals[i] == journal_first_seq_ || journals[i + 1] - 1 > oldest_kept) continue;
    const std::string name = store::journalFileName(journals[i]);
    if (settings_.archive_journals) {
      std::error_code ec;
      if (std::filesystem::create_directory(archive, ec)) {
        status = store::io::syncDirectory(directory_, settings_.fault_hook);
        if (!status.ok()) return status;
      }
      if (ec) return Status::error(StatusCode::kStoreError, "cannot create " + archive + ": " + ec.message());
      status = store::io::renameDurably(directory_, name, archive, name, settings_.fault_hook);
    } else {
      status = store::io::removeFile(path(name), settings_.fault_hook);
      removed = true;
    }
    if (!status.ok()) return status;
  }
  if (removed) status = store::io::syncDirectory(directory_, settings_.fault_hook);
  return status.ok() ? pruneArchive() : status;
}

Status WeightStore::pruneArchive() {
  const std::string archive = path(kArchiveDir);
  std::error_code ec;
  if ((settings_.archive_max_journals == 0 && settings_.archive_max_bytes == 0) ||
      !std::filesystem::is_directory(archive, ec)) {
    return Status::success();
  }
  std::vector<std::string> names;
  Status status = store::io::listDirectory(archive, &names);
  if (!status.ok()) return status;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> journals;  // first seq, bytes
  std::uint64_t total = 0;
  for (const std::string& name : names) {
    std::uint64_t first = 0;
    if (!store::parseJournalFileName(name, &first)) continue;
    journals.emplace_back(first, store::io::fileSize(archive + "/" + name));
    total += journals.back().second;
  }
  std::sort(journals.begin(), journals.end());
  std::size_t count = journals.size();
  std::size_t removed = 0;
  while (removed < journals.size() && ((settings_.archive_max_journals > 0 && count > settings_.archive_max_journals) ||
                                       (settings_.archive_max_bytes > 0 && total > settings_.archive_max_bytes))) {
    status =
        store::io::removeFile(archive + "/" + store::journalFileName(journals[removed].first), settings_.fault_hook);
    if (!status.ok()) return status;
    total -= journals[removed].second;
    --count;
    ++removed;
  }
  return removed > 0 ? store::io::syncDirectory(archive, settings_.fault_hook) : Status::success();
}

Result<WeightStore::VersionPtr> WeightStore::latest(const std::string& profile) const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  auto it = state_.profiles.find(profile);
  if (it == state_.profiles.end()) {
    return Status::error(StatusCode::kUnknownProfile, "no weights stored for profile " + quoted(profile));
  }
  return it->second.versions.back();
}

Result<WeightStore::VersionPtr> WeightStore::version(const std::string& profile, std::uint64_t version) const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  auto it = state_.profiles.find(profile);
  if (it == state_.profiles.end()) {
    return Status::error(StatusCode::kUnknownProfile, "no weights stored for profile " + quoted(profile));
  }
  VersionPtr found = state_.find(profile, version);
  if (found) return found;
  const std::string latest = std::to_string(it->second.versions.back()->version);
  if (version < it->second.next_version) {
    return Status::error(StatusCode::kUnknownVersion, "version " + std::to_string(version) + " of profile " +
                                                          quoted(profile) + " was lost in recovery (latest is " +
                                                          latest + ")");
  }
  return Status::error(StatusCode::kUnknownVersion, "profile " + quoted(profile) + " has no version " +
                                                        std::to_string(version) + " (latest is " + latest + ")");
}

std::vector<std::string> WeightStore::profiles() const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  std::vector<std::string> names;
  names.reserve(state_.profiles.size());
  for (const auto& entry : state_.profiles) names.push_back(entry.first);
  return names;
}

std::uint64_t WeightStore::lastSeq() const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  return state_.seq;
}

Result<WeightStore::VersionPtr> WeightStore::applyFeedback(const std::string& profile, WeightChange change,
                                                           const std::vector<double>& delta_object,
                                                           const std::vector<double>& delta_environment,
                                                           const std::string& payload, const std::string& request_id) {
  if (!isFeedbackChange(change)) {
    return Status::error(StatusCode::kInvalidFeedbackType, std::string("feedback type ") + weightChangeName(change) +
                                                               " (" + std::to_string(static_cast<int>(change)) +
                                                               ") is not RERANK, ZERO_G or INTERACTIVE");
  }
  Status status = validateProfile(profile, settings_.max_profile_length);
  if (status.ok()) status = checkVector("delta_object", delta_object, settings_.dim_object);
  if (status.ok()) status = checkVector("delta_environment", delta_environment, settings_.dim_environment);
  if (!status.ok()) return status;
  if (payload.size() > settings_.max_payload_bytes) {
    return Status::error(StatusCode::kRequestTooLarge, "feedback payload of " + std::to_string(payload.size()) +
                                                           " bytes exceeds the cap of " +
                                                           std::to_string(settings_.max_payload_bytes));
  }
  if (request_id.size() > settings_.max_request_id_length) {
    return Status::error(StatusCode::kInvalidArgument,
                         "request_id is " + std::to_string(request_id.size()) + " bytes long, at most " +
                             std::to_string(settings_.max_request_id_length) + " allowed");
  }
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (!request_id.empty()) {
    const store::RequestIdEntry* done = state_.request_ids.find(profile, request_id);
    if (done) {
      VersionPtr then = state_.find(profile, done->version);
      if (then) return then;
    }
  }
  auto next = std::make_shared<WeightVersion>();
  next->change = change;
  auto it = state_.profiles.find(profile);
  if (it == state_.profiles.end()) {
    next->object = delta_object;
    next->environment = delta_environment;
  } else {
    const WeightVersion& current = *it->second.versions.back();
    next->object = current.object;
    next->environment = current.environment;
    for (std::size_t i = 0; i < delta_object.size(); ++i) next->object[i] += delta_object[i];
    for (std::size_t i = 0; i < delta_environment.size(); ++i) next->environment[i] += delta_environment[i];
  }
  status = checkVector("object weights after the update", next->object, settings_.dim_object);
  if (status.ok())
    status = checkVector("environment weights after the update", next->environment, settings_.dim_environment);
  if (!status.ok()) return status;
  return commit(profile, std::move(next), payload, request_id);
}

Result<WeightStore::VersionPtr> WeightStore::setWeights(const std::string& profile, const std::vector<double>& object,
                                                        const std::vector<double>& environment) {
  Status status = validateProfile(profile, settings_.max_profile_length);
  if (status.ok()) status = checkVector("object_object", object, settings_.dim_object);
  if (status.ok()) status = checkVector("environment", environment, settings_.dim_environment);
  if (!status.ok()) return status;
  auto next = std::make_shared<WeightVersion>();
  next->change = WeightChange::kSet;
  next->object = object;
  next->environment = environment;
  std::lock_guard<std::mutex> lock(write_mutex_);
  return commit(profile, std::move(next), "", "");
}

Result<WeightStore::VersionPtr> WeightStore::resetWeights(const std::string& profile) {
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (state_.profiles.find(profile) == state_.profiles.end()) {
    return Status::error(StatusCode::kUnknownProfile, "no weights stored for profile " + quoted(profile));
  }
  auto next = std::make_shared<WeightVersion>();
  next->change = WeightChange::kReset;
  next->object.assign(settings_.dim_object, 0.0);
  next->environment.assign(settings_.dim_environment, 0.0);
  return commit(profile, std::move(next), "", "");
}

Result<WeightStore::VersionPtr> WeightStore::rollback(const std::string& profile, std::uint64_t version) {
  std::lock_guard<std::mutex> lock(write_mutex_);
  Result<VersionPtr> source = this->version(profile, version);
  if (!source.ok()) return source.status();
  auto next = std::make_shared<WeightVersion>(*source.value());
  next->change = WeightChange::kRollback;
  next->source_version = version;
  return commit(profile, std::move(next), "", "");
}

Status WeightStore::snapshotNow() {
  std::lock_guard<std::mutex> lock(write_mutex_);
  Status status = rotateAndSnapshot();
  maintenance_status_ = status;
  if (!status.ok()) ++maintenance_failures_;
  return status;
}

Status WeightStore::lastMaintenanceStatus() const {
  std::lock_guard<std::mutex> lock(write_mutex_);
  return maintenance_status_;
}

std::uint64_t WeightStore::maintenanceFailures() const { return maintenance_failures_.load(); }

}  // namespace coactive
