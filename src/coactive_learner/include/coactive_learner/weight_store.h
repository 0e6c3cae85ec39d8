#pragma once
// Durable, versioned weight store of the learner (SPEC 3.3, 6): per profile (a user on a robot) the
// history of weight vectors w_O and w_E, where every accepted feedback, set, reset and rollback is a new
// version. ROS-free; the node chooses the directory.
//
// Files in the store directory (formats in store_format.h):
//   LOCK                          flock()ed exclusively while a WeightStore has the directory open; holds its pid
//   MANIFEST                      dimensions, the active journal F and the reserved seq R (written atomically)
//   journal-<F>.log               records with seq >= F, appended in seq order; F is the seq the file was
//                                 created for (20 digits). Format 2 headers carry a watermark (below).
//   snapshot-<S>.snap             every profile's full version history and the request id window after record S
//   archive/journal-<F>.log       journals no longer needed for recovery (payload history), if archiving is on;
//                                 pruned to archive_max_journals / archive_max_bytes, oldest first
//   <file>.corrupt-<n>            bytes moved aside by recovery (torn tails, corrupt snapshots, repaired damage)
//   *.tmp                         a file being written; never part of the state; deleted at open
//
// Invariants (what makes a crash at any instant safe, and damage impossible to miss):
//   I1 A call that changes weights returns success only after its record is written to the active journal
//      and fdatasync()ed. Per append: pwrite the frame, pwrite the watermark slot {acked = seq of the previous
//      record (its fdatasync completed), written = this record's seq}, one fdatasync, then acknowledge. The
//      in-memory state changes only after that, so a failed write changes nothing. Opening writes {L, L} (L the
//      restored seq) and a clean close {last, last}, so the watermark then vouches for every record present.
//   I2 Records carry a store-wide seq, consecutive across journals. Journal F holds only records with
//      seq >= F, and once journal F' > F exists nothing is appended to journal F, so journal F holds records
//      < F' only (exactly up to F' - 1).
//   I3 Snapshots, new journals and MANIFEST are written as <name>.tmp, fsync()ed, renamed, and the directory
//      fsync()ed; a file under its final name is complete. No record is appended to a journal before MANIFEST
//      names it durably, and no record gets a seq above MANIFEST's reserved seq R: when the next seq would exceed
//      R, MANIFEST is first rewritten with R = seq - 1 + seq_reserve. So R bounds every seq ever acknowledged.
//   I4 Maintenance at seq S (every `snapshot_every` records, under the writer mutex so no record is
//      appended meanwhile) creates journal-(S+1) (I3, header watermark {S, S}), rewrites MANIFEST to name it,
//      switches appends to it, writes snapshot-S (I3), then removes snapshots beyond the newest
//      `keep_snapshots` and moves to archive/ (or deletes) the journals whose records all lie at or below the
//      oldest kept snapshot (by I2: the next journal's F - 1 <= that seq). So snapshot-S implies that
//      journal-(S+1) and a MANIFEST naming it (or a later one) existed. A crash between the steps leaves an
//      empty journal newer than MANIFEST's F, a snapshot whose records are still in a journal, or an obsolete
//      journal, never a missing file, and recovery accepts each of them.
//
// Recovery (open(); check() runs the same analysis and changes nothing):
//   R1 Temporary files are ignored (and deleted once recovery succeeds).
//   R2 The newest snapshot that decodes is loaded; a damaged one is moved aside and reported, and the next older
//      one is tried. The journals after it are replayed in F order, from the directory, or from archive/ where
//      the directory lacks them (reported). Records must have consecutive seqs and consistent versions, and a
//      journal that is not the newest must end exactly before the next one starts.
//   R3 Framing never resynchronises: a frame is read only where the previous good one ends, and after the first
//      damage nothing further in that file is trusted (payload bytes can look like records).
//   R4 A torn tail is only what an append cut short leaves: in the journal MANIFEST names, after its last good
//      record L, a strict prefix of the next record's frame (store::isFramePrefix), with L >= the watermark's
//      acked seq A. It is copied to <journal>.corrupt-<n>, fsync()ed, and cut off; that record was never
//      acknowledged. Everything else is damage: a complete frame with a bad CRC, garbage or zeros after the last
//      record, a flipped bit anywhere, L < A (acknowledged records were truncated away), a journal missing
//      between others, the journal MANIFEST names missing, a newer journal holding records, a snapshot not older
//      than that journal, a restored seq above R, MANIFEST missing or damaged while format 2 files exist. Damage makes
//      open() fail with kStoreError and a message naming the damaged files, the surviving seq, the acknowledged seqs
//      that are lost or at risk, and the way out (coactive_store_tool check / repair); nothing on disk is changed.
//   R5 Legacy stores (format 1 journals and snapshots, no MANIFEST) are recovered by the same rules except R4:
//      damage at the end of the newest format 1 journal counts as a torn tail, as it always did (without
//      resynchronising, R3). The store then gets a format 2 journal-(L+1) and a MANIFEST with R = L + seq_reserve.
//      The only format 2 file such a directory may hold is an empty newest journal (an interrupted upgrade, or
//      an interrupted creation of a new store).
//   R6 Repair (settings.repair_damage, used by coactive_store_tool repair): the same analysis, but instead of
//      failing it keeps everything before the first damage, moves the damaged bytes and every later journal
//      aside (<file>.corrupt-<n>), and makes sure no version number is ever given out twice: with B = MANIFEST's R
//      (at least any seq the files mention; without MANIFEST, the highest seq found on disk + seq_reserve, which
//      assumes no newer journal vanished with it), each profile's next version becomes
//      next + (B - L), new profiles start above the version floor raised by as much, and seq continues at B + 1.
//      The skipped versions are gaps: version() reports them as kUnknownVersion, "lost in recovery". Order:
//      MANIFEST with R = B, quarantine, journal-(B+1), snapshot-B (holding the gaps), MANIFEST naming
//      journal-(B+1); a crash in between leaves a store that open() refuses and repair finishes.
//   A process kill cannot lose an acknowledged record (the page cache survives it); power loss cannot either
//   as long as the disk honours fdatasync/fsync. A watermark slot torn by a power loss falls back to the other
//   slot, one append older.
//
// Idempotency: a feedback whose (profile, non-empty request id) is among the last `request_id_window` feedbacks
// that carried an id (store-wide) is not applied again; applyFeedback returns the version it created then. The
// window lives in journal records and snapshots, so it survives restarts and rotations; a repair keeps the ids of
// the surviving records.
//
// Threading: all methods are thread-safe. Writers are serialised by one mutex held across the journal
// write and fdatasync (and, every `snapshot_every` records, the rotation and snapshot); readers take a
// shared lock on the in-memory state only and never wait for disk I/O. One process per directory: open()
// and check() fail with kStoreError if another WeightStore (in any process) holds the directory's LOCK.

#include <atomic>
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
#include "coactive_learner/store_state.h"

namespace coactive {
namespace store {
struct RecoveryPlan;
}

/// A file operation of the store; the fault hook of WeightStoreSettings may make any of them fail.
enum class StoreIo {
  kJournalWrite,     ///< appending a record; an injected failure first writes half the record (as a full disk)
  kJournalSync,      ///< fdatasync of the journal after an append
  kJournalTruncate,  ///< cutting a failed append (or a torn tail) off the journal
  kFileWrite,        ///< writing a snapshot, new journal, MANIFEST or quarantine file (.tmp)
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
  std::size_t archive_max_journals = 100;        ///< archive/ keeps at most this many journals; 0 = no limit
  std::uint64_t archive_max_bytes = 1ull << 30;  ///< and at most this many bytes of them; 0 = no limit
  /// Largest payload a record may carry (kRequestTooLarge beyond). learner_node journals the serialized
  /// SubmitFeedback request as the payload, so this caps the feedback requests it accepts. At most 1 GiB.
  std::size_t max_payload_bytes = 4u << 20;
  std::size_t max_profile_length = 128;
  std::size_t max_request_id_length = 128;  ///< longer feedback request ids are kInvalidArgument; <= 65535
  std::size_t request_id_window = 1000;     ///< feedback request ids remembered for idempotency; 0 = none
  /// Seqs reserved per MANIFEST update (I3); a repair skips at most this many versions per profile beyond
  /// those the lost records could have used. >= 1.
  std::uint64_t seq_reserve = 1000;
  /// Repair damage instead of refusing the store (R6). coactive_store_tool repair sets it; learner_node never.
  bool repair_damage = false;
  /// Wall clock in ns since the Unix epoch for WeightVersion::time_ns; empty = std::chrono::system_clock.
  std::function<std::int64_t()> clock;
  /// Fault injection for tests: called before each file operation; a non-zero errno makes it fail with that
  /// error. Empty in production.
  std::function<int(StoreIo)> fault_hook;
};

/// One irregularity found while opening a store.
struct RecoveryIssue {
  enum class Kind {
    kTornTail,            ///< an append cut short by a crash (R4); cut off and kept aside; never acknowledged
    kJournalDamage,       ///< damaged or inconsistent bytes in a journal that are not a torn tail (damage)
    kMissingRecords,      ///< records that must exist are gone: truncation, a missing journal (damage)
    kManifestDamage,      ///< MANIFEST missing, damaged or contradicting the files (damage)
    kCorruptSnapshot,     ///< a snapshot that does not decode; moved aside, an older one used
    kRecordsFromArchive,  ///< records the directory lacks were read from an intact journal in archive/
    kLeftoverTempFile,    ///< a *.tmp from an interrupted write; deleted (never part of the state)
    kLegacyUpgrade,       ///< a format 1 store got a MANIFEST and a format 2 journal (routine)
  };
  Kind kind = Kind::kTornTail;
  std::string file;          ///< file name inside the store directory (archive/... for archived journals)
  std::uint64_t offset = 0;  ///< first damaged byte
  std::uint64_t bytes = 0;   ///< damaged bytes from offset (to the end of the file)
  std::string reason;        ///< e.g. "CRC mismatch", "record body truncated"
  std::string moved_to;      ///< side file holding the bytes, empty if nothing was moved
  /// Damage: open() refuses the store unless repairing. Torn tails, corrupt snapshots with a usable older one,
  /// archive use, temp files and the legacy upgrade are not damage.
  bool damage = false;
};
const char* recoveryIssueKindName(RecoveryIssue::Kind kind);

/// What open() or check() found and did; the node logs summary().
struct RecoveryReport {
  std::string snapshot_file;  ///< the snapshot the state was built on; empty if none
  std::uint64_t snapshot_seq = 0;
  std::size_t journals_read = 0;
  std::size_t records_replayed = 0;   ///< journal records applied on top of the snapshot
  std::size_t records_skipped = 0;    ///< journal records already contained in the snapshot
  std::uint64_t last_seq = 0;         ///< seq of the newest record in the restored state (before any repair)
  std::uint64_t bytes_discarded = 0;  ///< bytes cut from journals (kept in side files)
  std::uint64_t reserved_seq = 0;     ///< MANIFEST's R after open (the bound on acknowledged seqs)
  /// Damage only: the highest seq known to have been acknowledged (watermarks); above last_seq = certainly lost.
  std::uint64_t acknowledged_seq = 0;
  /// Damage only: the highest seq that may have been acknowledged; repair continues after it.
  std::uint64_t bound_seq = 0;
  bool repaired = false;               ///< R6 ran: seq continues at bound_seq + 1
  std::uint64_t versions_skipped = 0;  ///< R6: version numbers each profile skipped (lost in recovery)
  std::string damage_summary;          ///< damage only: what is lost or at risk and what to do (open()'s message)
  std::vector<RecoveryIssue> issues;

  /// True if no data was damaged or lost (temp files and the legacy upgrade are routine and do not count).
  bool clean() const;
  /// True if an issue is damage (open() without repair fails).
  bool damaged() const;
  bool hasIssue(RecoveryIssue::Kind kind) const;
  std::string summary() const;
};

/// The store. Create with open(); destroying it closes the files and releases the lock.
class WeightStore {
 public:
  using VersionPtr = std::shared_ptr<const WeightVersion>;

  /// Opens (creating if needed) the store in `directory` and restores the last acknowledged state.
  /// Errors: kInvalidArgument (settings), kDimensionMismatch (files written with other dimensions),
  /// kStoreError (I/O, directory locked by another store, a file format this build does not read, damage
  /// without repair_damage: the message is RecoveryReport::damage_summary).
  static Result<std::unique_ptr<WeightStore>> open(const std::string& directory, WeightStoreSettings settings);
  /// Recovery's analysis without changing anything (no file is created, moved, cut or written): what open()
  /// would restore, or the damage it would refuse. kStoreError if the directory does not exist or is locked;
  /// repair_damage is ignored.
  static Result<RecoveryReport> check(const std::string& directory, WeightStoreSettings settings);

  ~WeightStore();
  WeightStore(const WeightStore&) = delete;
  WeightStore& operator=(const WeightStore&) = delete;

  const std::string& directory() const { return directory_; }
  const WeightStoreSettings& settings() const { return settings_; }
  const RecoveryReport& recoveryReport() const { return report_; }

  /// The newest version; kUnknownProfile if the profile never had a change (the caller then uses zeros).
  Result<VersionPtr> latest(const std::string& profile) const;
  /// Any version 0..latest; kUnknownProfile, kUnknownVersion (also for versions lost in a repair).
  Result<VersionPtr> version(const std::string& profile, std::uint64_t version) const;
  std::vector<std::string> profiles() const;
  /// Seq of the newest record (0 for an empty store; after a repair the bound it continued after).
  std::uint64_t lastSeq() const;

  /// Learns from one feedback: the new version is latest + delta (a new profile starts at zeros).
  /// `change` must be kRerank, kZeroG or kInteractive (kInvalidFeedbackType); deltas of the configured
  /// lengths (kDimensionMismatch) and finite, as must the sum be (kNonFinite); payload at most
  /// max_payload_bytes (kRequestTooLarge); request id at most max_request_id_length (kInvalidArgument).
  /// A non-empty `request_id` already applied for this profile (within request_id_window) returns the
  /// version it created then and changes nothing. Durable before it returns (I1).
  Result<VersionPtr> applyFeedback(const std::string& profile, WeightChange change,
                                   const std::vector<double>& delta_object,
                                   const std::vector<double>& delta_environment, const std::string& payload = "",
                                   const std::string& request_id = "");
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
  /// Failed rotations/snapshots so far (automatic and snapshotNow()); lets a caller log each failure once. Never
  /// waits for a writer.
  std::uint64_t maintenanceFailures() const;

  /// Checks a profile name: 1..max_length characters from [A-Za-z0-9._@+-], not starting with '.'.
  static Status validateProfile(const std::string& profile, std::size_t max_length);

 private:
  WeightStore(std::string directory, WeightStoreSettings settings);

  Status lockDirectory();
  Status recover();
  // The steps of recover() after the analysis (recovery rules R1-R6 above).
  Status removeTempFiles(const std::vector<std::string>& names);
  Status quarantine(store::RecoveryPlan& plan);
  Status persistRepair(const store::RecoveryPlan& plan);
  Status openJournalAfterRecovery(const store::RecoveryPlan& plan);

  Status openActiveJournal(std::uint64_t first_seq, std::uint64_t size);
  Status createJournal(std::uint64_t first_seq);
  Status writeManifest(std::uint64_t active_first_seq, std::uint64_t reserved_seq);
  Status writeWatermark(std::uint64_t acked_seq, std::uint64_t written_seq);
  Status settlePendingWrites();
  Result<VersionPtr> commit(const std::string& profile, std::shared_ptr<WeightVersion> next, const std::string& payload,
                            const std::string& request_id);
  Status appendFrame(const std::string& frame, std::uint64_t seq);
  Status rotateAndSnapshot();
  Status removeObsoleteFiles();
  Status pruneArchive();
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
  std::string watermark_slots_;  ///< the active journal's 48 watermark bytes as on disk
  store::Watermark watermark_;   ///< the newer of them
  std::uint64_t snapshot_seq_ = 0;
  std::uint64_t reserved_seq_ = 0;  ///< MANIFEST's R as durable on disk
  std::size_t records_since_snapshot_ = 0;
  bool directory_sync_pending_ = false;  ///< a new journal's directory entry is not yet known durable (I3)
  bool manifest_pending_ = false;        ///< MANIFEST does not yet durably name the active journal (I3)
  std::string broken_;                   ///< non-empty: a failed append could not be undone; writes refused
  Status maintenance_status_;
  std::atomic<std::uint64_t> maintenance_failures_{0};  ///< read without the writer mutex

  mutable std::shared_mutex state_mutex_;  ///< guards state_; writers modify it under write_mutex_ too
  store::StoreState state_;
};

}  // namespace coactive
