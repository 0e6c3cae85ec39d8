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

namespace coactive {
namespace {

using store::io::ioError;

constexpr char kLockFile[] = "LOCK";
constexpr char kArchiveDir[] = "archive";
constexpr std::size_t kMaxPayloadLimit = 1u << 30;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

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

std::shared_ptr<WeightVersion> zeros(std::size_t dim_object, std::size_t dim_environment) {
  auto v = std::make_shared<WeightVersion>();
  v->object.assign(dim_object, 0.0);
  v->environment.assign(dim_environment, 0.0);
  return v;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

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
    case RecoveryIssue::Kind::kMidJournalCorruption:
      return "mid-journal corruption";
    case RecoveryIssue::Kind::kCorruptSnapshot:
      return "corrupt snapshot";
    case RecoveryIssue::Kind::kLeftoverTempFile:
      return "leftover temporary file";
  }
  return "unknown";
}

bool RecoveryReport::clean() const {
  return std::all_of(issues.begin(), issues.end(),
                     [](const RecoveryIssue& i) { return i.kind == RecoveryIssue::Kind::kLeftoverTempFile; });
}

bool RecoveryReport::hasIssue(RecoveryIssue::Kind kind) const {
  return std::any_of(issues.begin(), issues.end(), [kind](const RecoveryIssue& i) { return i.kind == kind; });
}

std::string RecoveryReport::summary() const {
  std::ostringstream out;
  out << "restored seq " << last_seq << " from " << (snapshot_file.empty() ? std::string("no snapshot") : snapshot_file)
      << " + " << records_replayed << " journal records (" << journals_read << " journals, " << records_skipped
      << " records already in the snapshot)";
  if (bytes_discarded > 0) out << "; " << bytes_discarded << " damaged bytes cut from journals";
  for (const RecoveryIssue& issue : issues) {
    out << "; " << recoveryIssueKindName(issue.kind) << " in " << issue.file << " at offset " << issue.offset << " ("
        << issue.bytes << " bytes";
    if (!issue.reason.empty()) out << ", " << issue.reason;
    if (issue.good_records_after > 0) out << ", " << issue.good_records_after << " valid records after it";
    out << ")";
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
  if (journal_fd_ >= 0) ::close(journal_fd_);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

Result<std::unique_ptr<WeightStore>> WeightStore::open(const std::string& directory, WeightStoreSettings settings) {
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
  if (settings.max_payload_bytes > kMaxPayloadLimit) return invalid("max_payload_bytes must be at most 1 GiB");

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
    Status status = store::io::syncDirectory(parent.string(), store->settings_.fault_hook);
    if (!status.ok()) return status;
  }
  Status status = store->lockDirectory();
  if (!status.ok()) return status;
  status = store->recover();
  if (!status.ok()) return status;
  return Result<std::unique_ptr<WeightStore>>(std::move(store));
}

std::string WeightStore::path(const std::string& name) const { return directory_ + "/" + name; }

int WeightStore::fault(StoreIo io) const { return store::io::injected(settings_.fault_hook, io); }

std::int64_t WeightStore::now() const {
  if (settings_.clock) return settings_.clock();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Status WeightStore::lockDirectory() {
  const std::string lock_path = path(kLockFile);
  int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return ioError("cannot open lock file", lock_path, errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    int err = errno;
    char holder[32] = {0};
    ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
    ::close(fd);
    if (err == EWOULDBLOCK) {
      std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string("unknown");
      pid.erase(std::remove(pid.begin(), pid.end(), '\n'), pid.end());
      return Status::error(StatusCode::kStoreError, "store directory " + directory_ +
                                                        " is already open in another weight store (LOCK held by "
                                                        "process " +
                                                        pid + "); only one process may use it");
    }
    return ioError("cannot lock", lock_path, err);
  }
  std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || store::io::pwriteAll(fd, pid.data(), pid.size(), 0) != 0) {
    int err = errno;
    ::close(fd);
    return ioError("cannot write lock file", lock_path, err);
  }
  lock_fd_ = fd;
  return Status::success();
}

Status WeightStore::recover() {
  std::vector<std::string> names;
  Status status = store::io::listDirectory(directory_, &names);
  if (!status.ok()) return status;
  std::sort(names.begin(), names.end());

  bool removed_temp = false;
  std::vector<std::uint64_t> snapshots;
  std::vector<std::uint64_t> journals;
  for (const std::string& name : names) {
    std::uint64_t number = 0;
    if (endsWith(name, ".tmp")) {
      struct stat st {};
      ::lstat(path(name).c_str(), &st);
      if (int err = fault(StoreIo::kRemove)) return ioError("cannot remove", path(name), err);
      if (::unlink(path(name).c_str()) != 0) return ioError("cannot remove", path(name), errno);
      RecoveryIssue issue;
      issue.kind = RecoveryIssue::Kind::kLeftoverTempFile;
      issue.file = name;
      issue.bytes = static_cast<std::uint64_t>(st.st_size);
      issue.reason = "interrupted write, deleted";
      report_.issues.push_back(issue);
      removed_temp = true;
    } else if (store::parseSnapshotFileName(name, &number)) {
      snapshots.push_back(number);
    } else if (store::parseJournalFileName(name, &number)) {
      journals.push_back(number);
    }
  }
  if (removed_temp) {
    status = store::io::syncDirectory(directory_, settings_.fault_hook);
    if (!status.ok()) return status;
  }
  std::sort(snapshots.rbegin(), snapshots.rend());
  std::sort(journals.begin(), journals.end());

  // I5: the newest snapshot that decodes.
  for (std::uint64_t seq : snapshots) {
    const std::string name = store::snapshotFileName(seq);
    std::string bytes;
    status = store::io::readFile(path(name), &bytes);
    if (!status.ok()) return status;
    Result<store::Snapshot> snapshot = store::decodeSnapshot(bytes);
    if (!snapshot.ok() && snapshot.status().code == StatusCode::kInvalidArgument) {
      return Status::error(StatusCode::kStoreError, name + ": " + snapshot.status().message);
    }
    std::string damage = snapshot.ok() ? "" : snapshot.status().message;
    if (snapshot.ok() && snapshot->last_seq != seq) {
      damage = "header says last seq " + std::to_string(snapshot->last_seq);
    }
    if (damage.empty()) {
      if (snapshot->dim_object != settings_.dim_object || snapshot->dim_environment != settings_.dim_environment) {
        return Status::error(StatusCode::kDimensionMismatch,
                             name + " holds weights of dimensions " + std::to_string(snapshot->dim_object) + "/" +
                                 std::to_string(snapshot->dim_environment) + ", the store is configured for " +
                                 std::to_string(settings_.dim_object) + "/" +
                                 std::to_string(settings_.dim_environment));
      }
      profiles_ = std::move(snapshot.value().profiles);
      seq_ = snapshot_seq_ = seq;
      report_.snapshot_file = name;
      report_.snapshot_seq = seq;
      break;
    }
    RecoveryIssue issue;
    issue.kind = RecoveryIssue::Kind::kCorruptSnapshot;
    issue.file = name;
    issue.bytes = bytes.size();
    issue.reason = damage;
    issue.moved_to = store::io::quarantineName(directory_, name);
    status = store::io::renameDurably(directory_, name, directory_, issue.moved_to, settings_.fault_hook);
    if (!status.ok()) return status;
    report_.issues.push_back(issue);
  }

  const std::uint64_t base = seq_;
  std::vector<std::uint64_t> to_read;
  for (std::size_t i = 0; i < journals.size(); ++i) {
    if (i + 1 == journals.size() || journals[i + 1] > base + 1) to_read.push_back(journals[i]);
  }
  if (!to_read.empty() && to_read.front() > base + 1) {
    return Status::error(
        StatusCode::kStoreError,
        "records " + std::to_string(base + 1) + ".." + std::to_string(to_read.front() - 1) + " are missing: " +
            (report_.snapshot_file.empty() ? std::string("no readable snapshot") : report_.snapshot_file) +
            " is followed by " + store::journalFileName(to_read.front()) + " in " + directory_);
  }

  bool have_active = false;
  std::uint64_t active_first = 0;
  std::uint64_t active_size = 0;
  for (std::size_t k = 0; k < to_read.size(); ++k) {
    const std::uint64_t first = to_read[k];
    const std::string name = store::journalFileName(first);
    const bool last = k + 1 == to_read.size();
    std::string bytes;
    status = store::io::readFile(path(name), &bytes);
    if (!status.ok()) return status;

    std::size_t bad_offset = std::string::npos;
    std::string bad_reason;
    std::size_t good_after = 0;
    bool torn = false;
    Result<store::JournalScan> scan = store::scanJournal(bytes);
    if (!scan.ok()) {
      if (scan.status().code == StatusCode::kInvalidArgument) {
        return Status::error(StatusCode::kStoreError, name + ": " + scan.status().message);
      }
      bad_offset = 0;
      bad_reason = scan.status().message;
    } else if (scan->header.dim_object != settings_.dim_object ||
               scan->header.dim_environment != settings_.dim_environment) {
      return Status::error(StatusCode::kDimensionMismatch,
                           name + " holds weights of dimensions " + std::to_string(scan->header.dim_object) + "/" +
                               std::to_string(scan->header.dim_environment) + ", the store is configured for " +
                               std::to_string(settings_.dim_object) + "/" + std::to_string(settings_.dim_environment));
    } else if (scan->header.first_seq != first) {
      bad_offset = 0;
      bad_reason = "header says first seq " + std::to_string(scan->header.first_seq);
    } else {
      ++report_.journals_read;
      const store::JournalScan& s = scan.value();
      for (std::size_t i = 0; i < s.records.size(); ++i) {
        const store::Record& record = s.records[i];
        if (record.seq <= base && seq_ == base && record.seq >= first) {
          ++report_.records_skipped;
          continue;
        }
        std::string problem;
        if (record.seq != seq_ + 1) {
          problem = "record seq " + std::to_string(record.seq) + " where " + std::to_string(seq_ + 1) + " was expected";
        } else if (!validateProfile(record.profile, UINT16_MAX).ok()) {
          problem = "invalid profile name in record seq " + std::to_string(record.seq);
        } else if (!checkVector("w_O", record.weights.object, settings_.dim_object).ok() ||
                   !checkVector("w_E", record.weights.environment, settings_.dim_environment).ok()) {
          problem = "weights of wrong length or not finite in record seq " + std::to_string(record.seq);
        } else {
          auto it = profiles_.find(record.profile);
          std::uint64_t expected = it == profiles_.end() ? 1 : it->second.size();
          if (record.weights.version != expected) {
            problem = "record seq " + std::to_string(record.seq) + " is version " +
                      std::to_string(record.weights.version) + " of profile " + quoted(record.profile) +
                      ", expected version " + std::to_string(expected);
          } else if (record.weights.change == WeightChange::kRollback &&
                     record.weights.source_version >= record.weights.version) {
            problem = "record seq " + std::to_string(record.seq) + " rolls back to a later version";
          }
        }
        if (!problem.empty()) {
          bad_offset = s.offsets[i];
          bad_reason = problem;
          good_after = s.records.size() - i - 1 + (s.damaged ? s.damage.records_after : 0);
          break;
        }
        auto& versions = profiles_[record.profile];
        if (versions.empty()) versions.push_back(zeros(settings_.dim_object, settings_.dim_environment));
        versions.push_back(std::make_shared<WeightVersion>(record.weights));
        seq_ = record.seq;
        ++report_.records_replayed;
      }
      if (bad_offset == std::string::npos && s.damaged) {
        if (s.damage.error == store::FrameError::kUnsupportedFormat) {
          return Status::error(StatusCode::kStoreError, name + ": the record at offset " +
                                                            std::to_string(s.damage.offset) +
                                                            " has an unsupported format version");
        }
        bad_offset = s.damage.offset;
        bad_reason = store::frameErrorName(s.damage.error);
        good_after = s.damage.records_after;
        torn = last && !s.damage.good_record_follows;
      }
    }

    if (bad_offset == std::string::npos) {
      if (last) {
        have_active = true;
        active_first = first;
        active_size = bytes.size();
      }
      continue;
    }

    RecoveryIssue issue;
    issue.kind = torn ? RecoveryIssue::Kind::kTornTail : RecoveryIssue::Kind::kMidJournalCorruption;
    issue.file = name;
    issue.offset = bad_offset;
    issue.bytes = bytes.size() - bad_offset;
    issue.reason = bad_reason;
    issue.good_records_after = good_after;
    if (!torn && !settings_.salvage_mid_journal_corruption) {
      std::string later = last ? "" : " (" + std::to_string(to_read.size() - k - 1) + " later journal files follow)";
      return Status::error(StatusCode::kStoreError,
                           "mid-journal corruption in " + path(name) + " at offset " + std::to_string(bad_offset) +
                               ": " + bad_reason + "; " + std::to_string(good_after) +
                               " valid records follow in that file" + later +
                               ". Nothing was changed; inspect the files or reopen with "
                               "salvage_mid_journal_corruption to move everything from there on aside");
    }

    // Move the damaged bytes aside, then cut the journal back to its last good record (I6).
    issue.moved_to = store::io::quarantineName(directory_, name);
    store::io::AtomicWrite copy =
        store::io::writeFileAtomically(directory_, issue.moved_to, bytes.substr(bad_offset), settings_.fault_hook);
    if (!copy.status.ok()) return copy.status;
    int err = fault(StoreIo::kJournalTruncate);
    if (err == 0) {
      int fd = ::open(path(name).c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0 || ::ftruncate(fd, static_cast<off_t>(bad_offset)) != 0 || ::fsync(fd) != 0) err = errno;
      if (fd >= 0) ::close(fd);
    }
    if (err != 0) return ioError("cannot truncate damaged journal", path(name), err);
    report_.bytes_discarded += issue.bytes;
    report_.issues.push_back(issue);

    if (bad_offset < store::kJournalHeaderSize) {
      // Not even the header survived: the file is empty now and is dropped; appends go elsewhere.
      if (int rerr = fault(StoreIo::kRemove)) return ioError("cannot remove", path(name), rerr);
      if (::unlink(path(name).c_str()) != 0) return ioError("cannot remove", path(name), errno);
      status = store::io::syncDirectory(directory_, settings_.fault_hook);
      if (!status.ok()) return status;
    } else {
      have_active = true;
      active_first = first;
      active_size = bad_offset;
    }
    if (!torn) {
      for (std::size_t j = k + 1; j < to_read.size(); ++j) {
        RecoveryIssue moved;
        moved.kind = RecoveryIssue::Kind::kMidJournalCorruption;
        moved.file = store::journalFileName(to_read[j]);
        struct stat st {};
        ::lstat(path(moved.file).c_str(), &st);
        moved.bytes = static_cast<std::uint64_t>(st.st_size);
        moved.reason = "follows the corruption in " + name;
        moved.moved_to = store::io::quarantineName(directory_, moved.file);
        status = store::io::renameDurably(directory_, moved.file, directory_, moved.moved_to, settings_.fault_hook);
        if (!status.ok()) return status;
        report_.issues.push_back(moved);
      }
      break;
    }
  }

  if (have_active && active_first > seq_ + 1) {
    return Status::error(StatusCode::kStoreError, "journal " + store::journalFileName(active_first) +
                                                      " starts after the restored seq " + std::to_string(seq_));
  }
  if (have_active) {
    status = openActiveJournal(active_first, active_size);
  } else {
    status = createJournal(seq_ + 1);
    if (status.ok() && journal_fd_ < 0) status = Status::error(StatusCode::kStoreError, "no active journal");
  }
  if (!status.ok()) return status;
  if (directory_sync_pending_) return Status::error(StatusCode::kStoreError, "cannot make the new journal durable");
  report_.last_seq = seq_;
  records_since_snapshot_ = static_cast<std::size_t>(seq_ - snapshot_seq_);
  return Status::success();
}

Status WeightStore::openActiveJournal(std::uint64_t first_seq, std::uint64_t size) {
  const std::string file = path(store::journalFileName(first_seq));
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
  return Status::success();
}

Status WeightStore::createJournal(std::uint64_t first_seq) {
  store::JournalHeader header;
  header.dim_object = static_cast<std::uint32_t>(settings_.dim_object);
  header.dim_environment = static_cast<std::uint32_t>(settings_.dim_environment);
  header.first_seq = first_seq;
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

Status WeightStore::appendFrame(const std::string& frame) {
  const std::string file = path(store::journalFileName(journal_first_seq_));
  std::string what = "cannot append to";
  int err = fault(StoreIo::kJournalWrite);
  if (err != 0) {
    store::io::pwriteAll(journal_fd_, frame.data(), frame.size() / 2, journal_size_);
  } else {
    err = store::io::pwriteAll(journal_fd_, frame.data(), frame.size(), journal_size_);
  }
  if (err == 0) {
    what = "cannot fdatasync";
    err = fault(StoreIo::kJournalSync);
    if (err == 0 && ::fdatasync(journal_fd_) != 0) err = errno;
  }
  if (err == 0) {
    journal_size_ += frame.size();
    return Status::success();
  }
  // Cut the partial record off so the next append follows a valid record.
  int cut = fault(StoreIo::kJournalTruncate);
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
                                                    const std::string& payload) {
  if (!broken_.empty()) return Status::error(StatusCode::kStoreError, broken_);
  if (directory_sync_pending_) {
    Status synced = store::io::syncDirectory(directory_, settings_.fault_hook);
    if (!synced.ok()) {
      return Status::error(StatusCode::kStoreError, synced.message +
                                                        " (the active journal is not yet durable); "
                                                        "nothing was changed");
    }
    directory_sync_pending_ = false;
  }
  auto it = profiles_.find(profile);
  next->version = it == profiles_.end() ? 1 : it->second.size();
  next->seq = seq_ + 1;
  next->time_ns = now();
  store::Record record;
  record.seq = next->seq;
  record.profile = profile;
  record.weights = *next;
  record.payload = payload;
  Status status = appendFrame(store::encodeRecord(record));
  if (!status.ok()) return status;
  {
    std::unique_lock<std::shared_mutex> lock(state_mutex_);
    auto& versions = profiles_[profile];
    if (versions.empty()) versions.push_back(zeros(settings_.dim_object, settings_.dim_environment));
    versions.push_back(next);
    seq_ = next->seq;
  }
  ++records_since_snapshot_;
  if (settings_.snapshot_every > 0 && records_since_snapshot_ >= settings_.snapshot_every) {
    maintenance_status_ = rotateAndSnapshot();
  }
  return VersionPtr(std::move(next));
}

Status WeightStore::rotateAndSnapshot() {
  if (!broken_.empty()) return Status::error(StatusCode::kStoreError, broken_);
  const std::uint64_t seq = seq_;
  if (seq > snapshot_seq_) {
    std::string bytes = store::encodeSnapshot(static_cast<std::uint32_t>(settings_.dim_object),
                                              static_cast<std::uint32_t>(settings_.dim_environment), seq, profiles_);
    store::io::AtomicWrite write =
        store::io::writeFileAtomically(directory_, store::snapshotFileName(seq), bytes, settings_.fault_hook);
    if (!write.status.ok()) return write.status;
    snapshot_seq_ = seq;
    records_since_snapshot_ = 0;
  }
  if (journal_first_seq_ <= seq) {
    if (directory_sync_pending_) {
      Status synced = store::io::syncDirectory(directory_, settings_.fault_hook);
      if (!synced.ok()) return synced;
      directory_sync_pending_ = false;
    }
    Status created = createJournal(seq + 1);
    if (!created.ok()) return created;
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
    const std::string file = path(store::snapshotFileName(snapshots[i]));
    int err = fault(StoreIo::kRemove);
    if (err == 0 && ::unlink(file.c_str()) != 0) err = errno;
    if (err != 0) return ioError("cannot remove", file, err);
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
      if (!status.ok()) return status;
    } else {
      int err = fault(StoreIo::kRemove);
      if (err == 0 && ::unlink(path(name).c_str()) != 0) err = errno;
      if (err != 0) return ioError("cannot remove", path(name), err);
      removed = true;
    }
  }
  return removed ? store::io::syncDirectory(directory_, settings_.fault_hook) : Status::success();
}

Result<WeightStore::VersionPtr> WeightStore::latest(const std::string& profile) const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  auto it = profiles_.find(profile);
  if (it == profiles_.end()) {
    return Status::error(StatusCode::kUnknownProfile, "no weights stored for profile " + quoted(profile));
  }
  return it->second.back();
}

Result<WeightStore::VersionPtr> WeightStore::version(const std::string& profile, std::uint64_t version) const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  auto it = profiles_.find(profile);
  if (it == profiles_.end()) {
    return Status::error(StatusCode::kUnknownProfile, "no weights stored for profile " + quoted(profile));
  }
  if (version >= it->second.size()) {
    return Status::error(StatusCode::kUnknownVersion, "profile " + quoted(profile) + " has no version " +
                                                          std::to_string(version) + " (latest is " +
                                                          std::to_string(it->second.size() - 1) + ")");
  }
  return it->second[version];
}

std::vector<std::string> WeightStore::profiles() const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  std::vector<std::string> names;
  names.reserve(profiles_.size());
  for (const auto& entry : profiles_) names.push_back(entry.first);
  return names;
}

std::uint64_t WeightStore::lastSeq() const {
  std::shared_lock<std::shared_mutex> lock(state_mutex_);
  return seq_;
}

Result<WeightStore::VersionPtr> WeightStore::applyFeedback(const std::string& profile, WeightChange change,
                                                           const std::vector<double>& delta_object,
                                                           const std::vector<double>& delta_environment,
                                                           const std::string& payload) {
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
  std::lock_guard<std::mutex> lock(write_mutex_);
  auto next = std::make_shared<WeightVersion>();
  next->change = change;
  auto it = profiles_.find(profile);
  if (it == profiles_.end()) {
    next->object = delta_object;
    next->environment = delta_environment;
  } else {
    const WeightVersion& current = *it->second.back();
    next->object = current.object;
    next->environment = current.environment;
    for (std::size_t i = 0; i < delta_object.size(); ++i) next->object[i] += delta_object[i];
    for (std::size_t i = 0; i < delta_environment.size(); ++i) next->environment[i] += delta_environment[i];
  }
  status = checkVector("object weights after the update", next->object, settings_.dim_object);
  if (status.ok())
    status = checkVector("environment weights after the update", next->environment, settings_.dim_environment);
  if (!status.ok()) return status;
  return commit(profile, std::move(next), payload);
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
  return commit(profile, std::move(next), "");
}

Result<WeightStore::VersionPtr> WeightStore::resetWeights(const std::string& profile) {
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (profiles_.find(profile) == profiles_.end()) {
    return Status::error(StatusCode::kUnknownProfile, "no weights stored for profile " + quoted(profile));
  }
  auto next = zeros(settings_.dim_object, settings_.dim_environment);
  next->change = WeightChange::kReset;
  return commit(profile, std::move(next), "");
}

Result<WeightStore::VersionPtr> WeightStore::rollback(const std::string& profile, std::uint64_t version) {
  std::lock_guard<std::mutex> lock(write_mutex_);
  auto it = profiles_.find(profile);
  if (it == profiles_.end()) {
    return Status::error(StatusCode::kUnknownProfile, "no weights stored for profile " + quoted(profile));
  }
  if (version >= it->second.size()) {
    return Status::error(StatusCode::kUnknownVersion, "profile " + quoted(profile) + " has no version " +
                                                          std::to_string(version) + " (latest is " +
                                                          std::to_string(it->second.size() - 1) + ")");
  }
  auto next = std::make_shared<WeightVersion>(*it->second[version]);
  next->change = WeightChange::kRollback;
  next->source_version = version;
  return commit(profile, std::move(next), "");
}

Status WeightStore::snapshotNow() {
  std::lock_guard<std::mutex> lock(write_mutex_);
  Status status = rotateAndSnapshot();
  maintenance_status_ = status;
  return status;
}

Status WeightStore::lastMaintenanceStatus() const {
  std::lock_guard<std::mutex> lock(write_mutex_);
  return maintenance_status_;
}

}  // namespace coactive
