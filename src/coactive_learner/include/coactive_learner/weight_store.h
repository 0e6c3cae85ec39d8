#pragma once
// Durable, versioned weight store of the learner (SPEC 3.3, 6): per profile (a user on a robot) the
// history of weight vectors w_O and w_E, where every accepted feedback, set, reset and rollback is a new
// version. ROS-free; the node chooses the directory.
//
// Files in the store directory (formats in store_format.h):
//   LOCK                          flock()ed exclusively while a WeightStore has the directory open; holds its pid
//   journal-<F>.log               records with seq >= F, appended in seq order; F is the seq the file was
//                                 created for (20 digits)
//   snapshot-<S>.snap             every profile's full version history after record S
//   archive/journal-<F>.log       journals no longer needed for recovery (payload history), if archiving is on
//   <file>.corrupt-<n>            damaged bytes moved aside during recovery (torn tails, corrupt snapshots)
//   *.tmp                         a file being written; never part of the state; deleted at open
//
// Invariants (what makes a crash at any instant safe):
//   I1 A call that changes weights returns success only after its record is written to the active journal
//      and fdatasync()ed. The in-memory state changes only after that, so a failed write changes nothing.
//   I2 Records carry a store-wide seq, consecutive across journals. Journal F holds only records with
//      seq >= F, and once journal F' > F exists nothing is appended to journal F, so journal F holds records
//      < F' only.
//   I3 Snapshots and new journals are written as <name>.tmp, fsync()ed, renamed, and the directory fsync()ed;
//      a file under its final name is complete. No record is appended to a new journal before the directory
//      sync that made it durable has succeeded.
//   I4 Maintenance at seq S (every `snapshot_every` records, under the writer mutex so no record is
//      appended meanwhile) writes snapshot-S (I3), then creates journal-(S+1) (I3) and switches appends to
//      it, then removes snapshots beyond the newest `keep_snapshots` and the journals whose records all lie
//      at or below the oldest kept snapshot (by I2: the next journal's F - 1 <= that seq). Every file needed
//      to rebuild the acknowledged state from the oldest kept snapshot therefore exists at every instant; a
//      crash between the steps leaves extra files (a snapshot whose records are still in the journal, an
//      empty new journal, an obsolete journal), never missing ones, and recovery accepts each of them.
//   I5 Recovery takes the newest snapshot that decodes (a damaged one is moved aside and reported, then the
//      next older one is tried), replays the records after it from the journals in F order, requires
//      consecutive seqs and consistent versions, and reports every irregularity in a RecoveryReport.
//   I6 Damage at the end of the newest journal with no valid record after it (a torn tail: a crash inside
//      an append) is copied to <journal>.corrupt-<n> (fsync()ed), then the journal is truncated to its last
//      good record, so later appends follow a valid record. Damage followed by a valid record, or in an older
//      journal, is mid-journal corruption: open() fails and changes nothing, unless
//      `salvage_mid_journal_corruption` is set (then everything from the damage on, including later good
//      records and journals, is moved aside and reported).
//   A process kill cannot lose an acknowledged record (the page cache survives it); power loss cannot either
//   as long as the disk honours fdatasync/fsync.
//
// Threading: all methods are thread-safe. Writers are serialised by one mutex held across the journal
// write and fdatasync (and, every `snapshot_every` records, the rotation and snapshot); readers take a
// shared lock on the in-memory state only and never wait for disk I/O. One process per directory: open()
// fails with kStoreError if another WeightStore (in any process) holds the directory's LOCK.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_learner/store_format.h"

namespace coactive {

/// A file operation of the store; the fault hook of WeightStoreSettings may make any of them fail.
enum class StoreIo {
  kJournalWrite,     ///< appending a record; an injected failure first writes half the record (as a full disk)
  kJournalSync,      ///< fdatasync of the journal after an append
  kJournalTruncate,  ///< cutting a failed append (or a torn tail) off the journal
  kFileWrite,        ///< writing a snapshot, new journal or quarantine file (.tmp)
  kFileSync,         ///< fsync of that file
  kRename,           ///< rename of .tmp to the final name, or into archive/ or aside
  kDirectorySync,    ///< fsync of the store directory
  kRemove,           ///< unlink of an obsolete file
};
const char* storeIoName(StoreIo io);

struct WeightStoreSettings {
  std::size_t dim_object = 0;       ///< length of w_O (196 with the SPEC features); must be > 0
  std::size_t dim_environment = 0;  ///< length of w_E (75); must be > 0
  /// Rotate the journal and write a snapshot after this many records; 0 = only on snapshotNow().
  std::size_t snapshot_every = 100;
  std::size_t keep_snapshots = 2;  ///< >= 1; with 2, a damaged newest snapshot falls back to the previous one
  bool archive_journals = true;    ///< move obsolete journals (with their payloads) to archive/ instead of deleting
  std::size_t max_payload_bytes = 64u << 20;
  std::size_t max_profile_length = 128;
  /// See invariant I6. Off: mid-journal corruption makes open() fail so a person can look first.
  bool salvage_mid_journal_corruption = false;
  /// Wall clock in ns since the Unix epoch for WeightVersion::time_ns; empty = std::chrono::system_clock.
  std::function<std::int64_t()> clock;
  /// Fault injection for tests: called before each file operation; a non-zero errno makes it fail with that
  /// error. Empty in production.
  std::function<int(StoreIo)> fault_hook;
};

/// One irregularity found while opening a store.
struct RecoveryIssue {
  enum class Kind {
    kTornTail,              ///< damaged end of the newest journal; cut off and kept aside; earlier records kept
    kMidJournalCorruption,  ///< damage with valid records after it, a seq gap or inconsistent versions
    kCorruptSnapshot,       ///< a snapshot that does not decode; moved aside, an older one used
    kLeftoverTempFile,      ///< a *.tmp from an interrupted write; deleted (never part of the state)
  };
  Kind kind = Kind::kTornTail;
  std::string file;                    ///< file name inside the store directory
  std::uint64_t offset = 0;            ///< first damaged byte
  std::uint64_t bytes = 0;             ///< damaged bytes from offset (to the end of the file)
  std::string reason;                  ///< e.g. "CRC mismatch", "record body truncated"
  std::string moved_to;                ///< side file holding the bytes, empty if nothing was moved
  std::size_t good_records_after = 0;  ///< kMidJournalCorruption: valid records found after the damage
};
const char* recoveryIssueKindName(RecoveryIssue::Kind kind);

/// What open() found and did; the node logs summary().
struct RecoveryReport {
  std::string snapshot_file;  ///< the snapshot the state was built on; empty if none
  std::uint64_t snapshot_seq = 0;
  std::size_t journals_read = 0;
  std::size_t records_replayed = 0;   ///< journal records applied on top of the snapshot
  std::size_t records_skipped = 0;    ///< journal records already contained in the snapshot
  std::uint64_t last_seq = 0;         ///< seq of the newest record in the restored state
  std::uint64_t bytes_discarded = 0;  ///< bytes cut from journals (kept in side files)
  std::vector<RecoveryIssue> issues;

  /// True if no data was damaged (leftover temp files are routine and do not count).
  bool clean() const;
  bool hasIssue(RecoveryIssue::Kind kind) const;
  std::string summary() const;
};

/// The store. Create with open(); destroying it closes the files and releases the lock.
class WeightStore {
 public:
  using VersionPtr = std::shared_ptr<const WeightVersion>;

  /// Opens (creating if needed) the store in `directory` and restores the last acknowledged state.
  /// Errors: kInvalidArgument (settings), kDimensionMismatch (files written with other dimensions),
  /// kStoreError (I/O, directory locked by another store, mid-journal corruption without salvage; the
  /// message names the file and offset).
  static Result<std::unique_ptr<WeightStore>> open(const std::string& directory, WeightStoreSettings settings);

  ~WeightStore();
  WeightStore(const WeightStore&) = delete;
  WeightStore& operator=(const WeightStore&) = delete;

  const std::string& directory() const { return directory_; }
  const WeightStoreSettings& settings() const { return settings_; }
  const RecoveryReport& recoveryReport() const { return report_; }

  /// The newest version; kUnknownProfile if the profile never had a change (the caller then uses zeros).
  Result<VersionPtr> latest(const std::string& profile) const;
  /// Any version 0..latest; kUnknownProfile, kUnknownVersion.
  Result<VersionPtr> version(const std::string& profile, std::uint64_t version) const;
  std::vector<std::string> profiles() const;
  /// Seq of the newest record (0 for an empty store).
  std::uint64_t lastSeq() const;

  /// Learns from one feedback: the new version is latest + delta (a new profile starts at zeros).
  /// `change` must be kRerank, kZeroG or kInteractive (kInvalidFeedbackType); deltas of the configured
  /// lengths (kDimensionMismatch) and finite, as must the sum be (kNonFinite); payload at most
  /// max_payload_bytes (kRequestTooLarge). Durable before it returns (I1).
  Result<VersionPtr> applyFeedback(const std::string& profile, WeightChange change,
                                   const std::vector<double>& delta_object,
                                   const std::vector<double>& delta_environment, const std::string& payload = "");
  /// Overwrites the weights as a new version (creates the profile if needed).
  Result<VersionPtr> setWeights(const std::string& profile, const std::vector<double>& object,
                                const std::vector<double>& environment);
  /// All zeros as a new version; kUnknownProfile for a profile without versions.
  Result<VersionPtr> resetWeights(const std::string& profile);
  /// Makes `version`'s weights current as a new version (history kept); kUnknownProfile, kUnknownVersion.
  Result<VersionPtr> rollback(const std::string& profile, std::uint64_t version);

  /// Rotates the journal and writes a snapshot now (also done every snapshot_every records).
  Status snapshotNow();
  /// Outcome of the last automatic rotation/snapshot. A failure there does not fail the write that
  /// triggered it (that record is already durable); it is retried after the next write.
  Status lastMaintenanceStatus() const;

  /// Checks a profile name: 1..max_length characters from [A-Za-z0-9._@+-], not starting with '.'.
  static Status validateProfile(const std::string& profile, std::size_t max_length);

 private:
  WeightStore(std::string directory, WeightStoreSettings settings);

  Status lockDirectory();
  Status recover();
  Status openActiveJournal(std::uint64_t first_seq, std::uint64_t size);
  Status createJournal(std::uint64_t first_seq);
  Result<VersionPtr> commit(const std::string& profile, std::shared_ptr<WeightVersion> next,
                            const std::string& payload);
  Status appendFrame(const std::string& frame);
  Status rotateAndSnapshot();
  Status removeObsoleteFiles();
  int fault(StoreIo io) const;
  std::int64_t now() const;
  std::string path(const std::string& name) const;

  const std::string directory_;
  const WeightStoreSettings settings_;
  RecoveryReport report_;

  mutable std::mutex write_mutex_;  ///< serialises writers; guards the members below up to state_mutex_
  int lock_fd_ = -1;
  int journal_fd_ = -1;
  std::uint64_t journal_first_seq_ = 1;
  std::uint64_t journal_size_ = 0;
  std::uint64_t snapshot_seq_ = 0;
  std::size_t records_since_snapshot_ = 0;
  bool directory_sync_pending_ = false;  ///< a new journal's directory entry is not yet known durable (I3)
  std::string broken_;                   ///< non-empty: a failed append could not be undone; writes refused
  Status maintenance_status_;

  mutable std::shared_mutex state_mutex_;  ///< guards profiles_ and seq_; writers modify under write_mutex_ too
  store::SnapshotProfiles profiles_;
  std::uint64_t seq_ = 0;
};

}  // namespace coactive
