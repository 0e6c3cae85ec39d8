#include "store_recovery.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "coactive_learner/store_io.h"

namespace coactive {
namespace store {
namespace {

constexpr char kArchiveDir[] = "archive";

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string seqRange(std::uint64_t first, std::uint64_t last) {
  return first == last ? "seq " + std::to_string(first) : "seqs " + std::to_string(first) + ".." + std::to_string(last);
}

/// A journal recovery may read: in the store directory or in archive/.
struct JournalRef {
  std::uint64_t first = 0;
  bool archived = false;
  std::string name() const {
    return (archived ? std::string(kArchiveDir) + "/" : std::string()) + journalFileName(first);
  }
};

/// Builds a RecoveryPlan; each step below is one rule of weight_store.h.
class Planner {
 public:
  Planner(const std::string& directory, const WeightStoreSettings& settings)
      : directory_(directory), settings_(settings) {
    plan_.state.request_ids.setCapacity(settings.request_id_window);
  }

  Result<RecoveryPlan> run() {
    Status status = listFiles();
    if (status.ok()) status = readManifest();
    if (status.ok()) status = classify();
    if (status.ok()) status = loadNewestSnapshot();
    if (status.ok()) status = replayJournals();
    if (!status.ok()) return status;
    checkManifest();
    finish();
    return std::move(plan_);
  }

 private:
  std::string path(const std::string& name) const { return directory_ + "/" + name; }

  std::size_t addIssue(RecoveryIssue::Kind kind, const std::string& file, std::uint64_t offset, std::uint64_t bytes,
                       const std::string& reason, bool damage) {
    RecoveryIssue issue;
    issue.kind = kind;
    issue.file = file;
    issue.offset = offset;
    issue.bytes = bytes;
    issue.reason = reason;
    issue.damage = damage;
    plan_.report.issues.push_back(issue);
    return plan_.report.issues.size() - 1;
  }

  Status listFiles();
  Status readManifest();
  Status classify();
  Status loadNewestSnapshot();
  Status replayJournals();
  Status replayJournal(const JournalRef& journal, bool last, std::uint64_t next_first);
  void applyRecords(const JournalRef& journal, const JournalScan& scan, const std::string& bytes);
  void judgeTail(const JournalRef& journal, const JournalScan& scan, const std::string& bytes, bool last);
  void cutAt(const JournalRef& journal, std::uint64_t offset, std::uint64_t file_size, std::size_t issue);
  void moveLaterJournalsAside(const std::vector<JournalRef>& journals, std::size_t from, const std::string& why);
  void checkManifest();
  void finish();
  std::string damageSummary() const;

  const std::string directory_;
  const WeightStoreSettings& settings_;
  RecoveryPlan plan_;
  std::vector<std::uint64_t> snapshots_;         ///< newest first
  std::vector<std::uint64_t> journals_;          ///< in the directory, ascending
  std::vector<std::uint64_t> archived_;          ///< in archive/, ascending
  std::map<std::uint64_t, std::size_t> counts_;  ///< records in each journal read (directory ones)
  bool manifest_file_ = false;
  bool stopped_ = false;        ///< damage ended the replay: nothing after it is applied
  std::uint64_t acked_ = 0;     ///< highest watermark acked seq of the journals read
  std::uint64_t observed_ = 0;  ///< highest seq anything on disk mentions
};

Status Planner::listFiles() {
  std::vector<std::string> names;
  Status status = io::listDirectory(directory_, &names);
  if (!status.ok()) return status;
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    std::uint64_t number = 0;
    if (endsWith(name, ".tmp")) {
      plan_.temp_files.push_back(name);
      addIssue(RecoveryIssue::Kind::kLeftoverTempFile, name, 0, io::fileSize(path(name)), "interrupted write, deleted",
               false);
    } else if (name == kManifestFileName) {
      manifest_file_ = true;
    } else if (parseSnapshotFileName(name, &number)) {
      snapshots_.push_back(number);
      observed_ = std::max(observed_, number);
    } else if (parseJournalFileName(name, &number)) {
      journals_.push_back(number);
      observed_ = std::max(observed_, number - 1);
    }
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path(kArchiveDir), ec)) {
    status = io::listDirectory(path(kArchiveDir), &names);
    if (!status.ok()) return status;
    for (const std::string& name : names) {
      std::uint64_t number = 0;
      if (parseJournalFileName(name, &number)) archived_.push_back(number);
    }
  }
  std::sort(snapshots_.rbegin(), snapshots_.rend());
  std::sort(journals_.begin(), journals_.end());
  std::sort(archived_.begin(), archived_.end());
  return Status::success();
}

Status Planner::readManifest() {
  if (!manifest_file_) return Status::success();
  std::string bytes;
  Status status = io::readFile(path(kManifestFileName), &bytes);
  if (!status.ok()) return status;
  Result<Manifest> manifest = decodeManifest(bytes);
  if (!manifest.ok()) {
    if (manifest.status().code == StatusCode::kInvalidArgument) {
      return Status::error(StatusCode::kStoreError, manifest.status().message);
    }
    addIssue(RecoveryIssue::Kind::kManifestDamage, kManifestFileName, 0, bytes.size(),
             manifest.status().message + ": the bound on acknowledged seqs is unknown", true);
    return Status::success();
  }
  if (manifest->dim_object != settings_.dim_object || manifest->dim_environment != settings_.dim_environment) {
    return Status::error(StatusCode::kDimensionMismatch,
                         std::string(kManifestFileName) + " is for weights of dimensions " +
                             std::to_string(manifest->dim_object) + "/" + std::to_string(manifest->dim_environment) +
                             ", the store is configured for " + std::to_string(settings_.dim_object) + "/" +
                             std::to_string(settings_.dim_environment));
  }
  plan_.have_manifest = true;
  plan_.manifest = manifest.value();
  observed_ = std::max(observed_, plan_.manifest.reserved_seq);
  return Status::success();
}

// R5: without a MANIFEST, only a legacy store (format 1 files) or an interrupted creation/upgrade (an empty
// format 2 journal as the newest file) is acceptable.
Status Planner::classify() {
  if (plan_.have_manifest || manifest_file_) return Status::success();
  std::vector<std::string> newer;
  auto formatOf = [&](const std::string& name, std::uint16_t* format) {
    std::string prefix;
    Status status = io::readFilePrefix(path(name), 8, &prefix);
    *format = fileFormat(prefix);
    return status;
  };
  for (std::uint64_t seq : snapshots_) {
    std::uint16_t format = 0;
    Status status = formatOf(snapshotFileName(seq), &format);
    if (!status.ok()) return status;
    if (format >= kFormatVersion) newer.push_back(snapshotFileName(seq));
  }
  for (std::size_t i = 0; i < journals_.size() + archived_.size(); ++i) {
    const bool archived = i >= journals_.size();
    const JournalRef ref{archived ? archived_[i - journals_.size()] : journals_[i], archived};
    std::uint16_t format = 0;
    Status status = formatOf(ref.name(), &format);
    if (!status.ok()) return status;
    const bool empty_newest =
        !archived && i + 1 == journals_.size() && io::fileSize(path(ref.name())) == kJournalHeaderSize;
    if (format >= kFormatVersion && !empty_newest) newer.push_back(ref.name());
  }
  if (newer.empty()) {
    plan_.legacy = true;
    return Status::success();
  }
  std::string files = newer[0] + (newer.size() > 1 ? " and " + std::to_string(newer.size() - 1) + " more" : "");
  addIssue(RecoveryIssue::Kind::kManifestDamage, kManifestFileName, 0, 0,
           "MANIFEST is missing but the directory holds format 2 files (" + files +
               "): the bound on acknowledged seqs and the active journal are unknown",
           true);
  return Status::success();
}

// R2: the newest snapshot that decodes; damaged ones are reported (moved aside when the plan is applied).
Status Planner::loadNewestSnapshot() {
  for (std::uint64_t seq : snapshots_) {
    const std::string name = snapshotFileName(seq);
    std::string bytes;
    Status status = io::readFile(path(name), &bytes);
    if (!status.ok()) return status;
    Result<Snapshot> snapshot = decodeSnapshot(bytes);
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
      plan_.state = StoreState::fromSnapshot(std::move(snapshot).value(), settings_.request_id_window);
      plan_.snapshot_seq = seq;
      plan_.report.snapshot_file = name;
      plan_.report.snapshot_seq = seq;
      return Status::success();
    }
    const std::size_t issue = addIssue(RecoveryIssue::Kind::kCorruptSnapshot, name, 0, bytes.size(), damage, false);
    plan_.corrupt_snapshots.push_back({name, issue});
  }
  return Status::success();
}

// R2: the journals after the snapshot, in F order; archive/ fills in what the directory lacks.
Status Planner::replayJournals() {
  std::map<std::uint64_t, JournalRef> all;
  for (std::uint64_t first : archived_) all[first] = {first, true};
  for (std::uint64_t first : journals_) all[first] = {first, false};
  for (const auto& entry : all) observed_ = std::max(observed_, entry.first - 1);
  const std::uint64_t base = plan_.state.seq;
  std::vector<JournalRef> chain;
  for (auto it = all.begin(); it != all.end(); ++it) {
    auto next = std::next(it);
    if (next == all.end() || next->first > base + 1) chain.push_back(it->second);
  }
  if (!chain.empty() && chain.front().first > base + 1) {
    addIssue(
        RecoveryIssue::Kind::kMissingRecords, chain.front().name(), 0, 0,
        "records " + seqRange(base + 1, chain.front().first - 1) + " are missing: " +
            (plan_.report.snapshot_file.empty() ? std::string("no readable snapshot") : plan_.report.snapshot_file) +
            " is followed by " + chain.front().name(),
        true);
    stopped_ = true;
    moveLaterJournalsAside(chain, 0, "follows the missing records");
    return Status::success();
  }
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const bool last = k + 1 == chain.size();
    Status status = replayJournal(chain[k], last, last ? 0 : chain[k + 1].first);
    if (!status.ok()) return status;
    if (stopped_) {
      moveLaterJournalsAside(chain, k + 1, "follows the damage in " + chain[k].name());
      break;
    }
  }
  for (auto it = journals_.rbegin(); it != journals_.rend(); ++it) {
    const std::string name = journalFileName(*it);
    const bool aside = std::any_of(plan_.journals_aside.begin(), plan_.journals_aside.end(),
                                   [&](const AsideFile& f) { return f.name == name; });
    if (aside || (plan_.cut_file == name && plan_.cut_offset < kJournalHeaderSizeV1)) continue;
    plan_.newest_journal = *it;
    break;
  }
  return Status::success();
}

Status Planner::replayJournal(const JournalRef& journal, bool last, std::uint64_t next_first) {
  const std::string name = journal.name();
  std::string bytes;
  Status status = io::readFile(path(name), &bytes);
  if (!status.ok()) return status;
  Result<JournalScan> scan = scanJournal(bytes);
  if (!scan.ok()) {
    if (scan.status().code == StatusCode::kInvalidArgument) {
      return Status::error(StatusCode::kStoreError, name + ": " + scan.status().message);
    }
    cutAt(journal, 0, bytes.size(),
          addIssue(RecoveryIssue::Kind::kJournalDamage, name, 0, bytes.size(), scan.status().message, true));
    return Status::success();
  }
  const JournalHeader& header = scan->header;
  if (header.dim_object != settings_.dim_object || header.dim_environment != settings_.dim_environment) {
    return Status::error(StatusCode::kDimensionMismatch,
                         name + " holds weights of dimensions " + std::to_string(header.dim_object) + "/" +
                             std::to_string(header.dim_environment) + ", the store is configured for " +
                             std::to_string(settings_.dim_object) + "/" + std::to_string(settings_.dim_environment));
  }
  if (header.first_seq != journal.first) {
    cutAt(journal, 0, bytes.size(),
          addIssue(RecoveryIssue::Kind::kJournalDamage, name, 0, bytes.size(),
                   "header says first seq " + std::to_string(header.first_seq), true));
    return Status::success();
  }
  if (header.format == kFormatVersion) {
    acked_ = std::max(acked_, header.watermark.acked_seq);
    observed_ = std::max(observed_, header.watermark.written_seq);
  }
  ++plan_.report.journals_read;
  applyRecords(journal, scan.value(), bytes);
  if (!stopped_ && scan->damaged) judgeTail(journal, scan.value(), bytes, last);
  if (stopped_) return Status::success();
  if (header.format == kFormatVersion && plan_.state.seq < header.watermark.acked_seq) {
    addIssue(RecoveryIssue::Kind::kMissingRecords, name, scan->good_end, 0,
             "ends after seq " + std::to_string(plan_.state.seq) + ", but its watermark says records up to seq " +
                 std::to_string(header.watermark.acked_seq) + " were acknowledged (the file was truncated)",
             true);
    stopped_ = true;
  } else if (!last && plan_.state.seq + 1 != next_first) {
    addIssue(RecoveryIssue::Kind::kMissingRecords, name, scan->good_end, 0,
             "ends after seq " + std::to_string(plan_.state.seq) + " but the next journal starts at seq " +
                 std::to_string(next_first) + ": records " + seqRange(plan_.state.seq + 1, next_first - 1) +
                 " are missing",
             true);
    stopped_ = true;
  }
  return Status::success();
}

void Planner::applyRecords(const JournalRef& journal, const JournalScan& scan, const std::string& bytes) {
  const std::uint64_t base = plan_.snapshot_seq;
  std::size_t applied = 0;
  std::uint64_t first_applied = 0;
  for (std::size_t i = 0; i < scan.records.size(); ++i) {
    const Record& record = scan.records[i];
    observed_ = std::max(observed_, record.seq);
    if (record.seq <= base && plan_.state.seq == base && record.seq >= journal.first) {
      ++plan_.report.records_skipped;
      continue;
    }
    const std::string problem = plan_.state.check(record, settings_.dim_object, settings_.dim_environment);
    if (!problem.empty()) {
      const std::uint64_t offset = scan.offsets[i];
      cutAt(
          journal, offset, bytes.size(),
          addIssue(RecoveryIssue::Kind::kJournalDamage, journal.name(), offset, bytes.size() - offset, problem, true));
      break;
    }
    plan_.state.apply(record);
    ++plan_.report.records_replayed;
    if (applied++ == 0) first_applied = record.seq;
  }
  if (!journal.archived) counts_[journal.first] = scan.records.size();
  if (journal.archived && applied > 0) {
    addIssue(RecoveryIssue::Kind::kRecordsFromArchive, journal.name(), 0, bytes.size(),
             "records " + seqRange(first_applied, plan_.state.seq) + " were missing from the store directory", false);
  }
}

// R4 / R5: is the damage after the last good record a torn append or damage?
void Planner::judgeTail(const JournalRef& journal, const JournalScan& scan, const std::string& bytes, bool last) {
  if (scan.damage.error == FrameError::kUnsupportedFormat) {
    cutAt(journal, scan.damage.offset, bytes.size(),
          addIssue(RecoveryIssue::Kind::kJournalDamage, journal.name(), scan.damage.offset,
                   bytes.size() - scan.damage.offset, "a record of an unsupported format", true));
    return;
  }
  const JournalHeader& header = scan.header;
  const std::uint64_t last_seq = plan_.state.seq;
  std::string why;
  bool torn = false;
  if (!last || journal.archived) {
    why = "; only the newest journal can end in an interrupted append";
  } else if (header.format == kLegacyFormatVersion) {
    torn = plan_.legacy;
    if (!torn) why = "; a format 1 journal is never appended to once MANIFEST exists";
  } else if (!plan_.have_manifest || journal.first != plan_.manifest.active_first_seq) {
    why = "; only the journal MANIFEST names is appended to";
  } else if (!scan.tail_is_frame_prefix) {
    why = scan.damage.error == FrameError::kBadCrc || scan.damage.error == FrameError::kBadBody
              ? "; a complete record that fails its check is damage, not an interrupted append"
              : "; not the beginning of a record frame, so not an interrupted append";
  } else if (last_seq < header.watermark.acked_seq) {
    why = "; the watermark says records up to seq " + std::to_string(header.watermark.acked_seq) +
          " were acknowledged (the file was truncated)";
  } else {
    torn = true;
  }
  const std::uint64_t offset = scan.damage.offset;
  const std::string reason = std::string(frameErrorName(scan.damage.error)) + " after seq " + std::to_string(last_seq);
  const std::size_t issue = addIssue(torn ? RecoveryIssue::Kind::kTornTail : RecoveryIssue::Kind::kJournalDamage,
                                     journal.name(), offset, bytes.size() - offset, reason + why, !torn);
  cutAt(journal, offset, bytes.size(), issue);
  if (torn) plan_.report.bytes_discarded += bytes.size() - offset;
}

void Planner::cutAt(const JournalRef& journal, std::uint64_t offset, std::uint64_t file_size, std::size_t issue) {
  if (plan_.report.issues[issue].damage) stopped_ = true;
  if (journal.archived) return;
  plan_.cut_file = journal.name();
  plan_.cut_offset = offset;
  plan_.cut_file_size = file_size;
  plan_.cut_issue = issue;
}

void Planner::moveLaterJournalsAside(const std::vector<JournalRef>& journals, std::size_t from,
                                     const std::string& why) {
  for (std::size_t j = from; j < journals.size(); ++j) {
    if (journals[j].archived) continue;
    const std::string name = journals[j].name();
    const std::size_t issue = addIssue(RecoveryIssue::Kind::kJournalDamage, name, 0, io::fileSize(path(name)),
                                       why + "; nothing in it can be applied", true);
    plan_.journals_aside.push_back({name, issue});
  }
}

// R4: MANIFEST must name an existing journal, no newer journal may hold records, and its bounds must hold.
void Planner::checkManifest() {
  if (!plan_.have_manifest) return;
  const Manifest& m = plan_.manifest;
  const std::string active = journalFileName(m.active_first_seq);
  if (!std::binary_search(journals_.begin(), journals_.end(), m.active_first_seq)) {
    addIssue(RecoveryIssue::Kind::kMissingRecords, active, 0, 0,
             "the active journal MANIFEST names is missing: the records from seq " +
                 std::to_string(m.active_first_seq) + " on are lost",
             true);
  }
  for (const auto& [first, count] : counts_) {
    if (first > m.active_first_seq && count > 0) {
      addIssue(RecoveryIssue::Kind::kManifestDamage, journalFileName(first), 0, 0,
               "holds " + std::to_string(count) + " records but is newer than the active journal MANIFEST names (" +
                   active + ")",
               true);
    }
  }
  if (!snapshots_.empty() && snapshots_.front() >= m.active_first_seq) {
    addIssue(RecoveryIssue::Kind::kManifestDamage, snapshotFileName(snapshots_.front()), 0, 0,
             "is not older than the active journal MANIFEST names (" + active + "): MANIFEST is stale", true);
  }
  if (plan_.state.seq > m.reserved_seq) {
    addIssue(RecoveryIssue::Kind::kManifestDamage, kManifestFileName, 0, 0,
             "reserves seqs up to " + std::to_string(m.reserved_seq) + " but records up to seq " +
                 std::to_string(plan_.state.seq) + " exist: MANIFEST is stale",
             true);
  }
}

void Planner::finish() {
  RecoveryReport& report = plan_.report;
  const std::uint64_t last = plan_.state.seq;
  report.last_seq = last;
  report.reserved_seq = plan_.have_manifest ? plan_.manifest.reserved_seq : 0;
  plan_.newest_format = 0;
  if (plan_.newest_journal != 0) {
    const std::string name = journalFileName(plan_.newest_journal);
    std::string prefix;
    if (io::readFilePrefix(path(name), 8, &prefix).ok()) plan_.newest_format = fileFormat(prefix);
    plan_.newest_size = plan_.cut_file == name ? plan_.cut_offset : io::fileSize(path(name));
  }
  if (!report.damaged()) return;
  std::uint64_t bound = std::max(observed_, last);
  if (!plan_.have_manifest) bound += settings_.seq_reserve;
  plan_.bound_seq = bound;
  report.bound_seq = bound;
  report.acknowledged_seq = std::max(acked_, last);
  report.damage_summary = damageSummary();
}

std::string Planner::damageSummary() const {
  const RecoveryReport& report = plan_.report;
  const std::uint64_t last = plan_.state.seq;
  std::ostringstream out;
  out << "weight store " << directory_ << " is damaged (nothing was changed):";
  for (const RecoveryIssue& issue : report.issues) {
    if (!issue.damage) continue;
    out << " " << issue.file;
    if (issue.offset > 0) out << " at offset " << issue.offset;
    out << ": " << issue.reason << ";";
  }
  out << " the surviving records end at seq " << last << " (";
  std::size_t shown = 0;
  for (const auto& [name, history] : plan_.state.profiles) {
    if (shown++ == 5) {
      out << ", and " << plan_.state.profiles.size() - 5 << " more";
      break;
    }
    out << (shown > 1 ? ", " : "") << "'" << name << "' at version " << history.versions.back()->version;
  }
  out << (plan_.state.profiles.empty() ? "no profiles)" : ")");
  if (report.acknowledged_seq > last) {
    const bool one = report.acknowledged_seq == last + 1;
    out << "; acknowledged record" << (one ? " " : "s ") << seqRange(last + 1, report.acknowledged_seq)
        << (one ? " is lost" : " are lost");
  } else {
    out << "; records after seq " << last << " may have been acknowledged and are lost";
  }
  if (plan_.have_manifest) {
    out << " (MANIFEST bounds every acknowledged seq by " << report.bound_seq << ")";
  } else {
    out << " (MANIFEST being gone, repair assumes none beyond seq " << report.bound_seq
        << ", the newest seq on disk + seq_reserve)";
  }
  out << ". Inspect with 'coactive_store_tool check " << directory_ << "'; 'coactive_store_tool repair " << directory_
      << "' keeps the surviving records, moves the damaged files aside and continues at seq " << report.bound_seq + 1
      << ", skipping " << report.bound_seq - last << " version numbers per profile so that none is reused";
  return out.str();
}

}  // namespace

Result<RecoveryPlan> planRecovery(const std::string& directory, const WeightStoreSettings& settings) {
  return Planner(directory, settings).run();
}

}  // namespace store
}  // namespace coactive
