#pragma once
// On-disk format of the weight store (see weight_store.h for the files and the crash invariants): CRC-32,
// the journal file header, journal records and snapshots, their encoders and their checking decoders.
// Pure functions on byte buffers, so tests and tools can build, read and damage files directly.
//
// All integers are little-endian; doubles are IEEE-754 binary64 stored as their little-endian bit pattern,
// so a value read back is bit-for-bit the value written.
//
// Journal file (journal-<first seq, 20 digits>.log):
//   header, 32 bytes: "CAJL" | u16 format (1) | u16 0 | u32 dim_object | u32 dim_environment | u64 first_seq |
//                     u32 0 | u32 crc32(bytes 0..27)
//   then records, back to back. A record frame:
//     "CARC" | u16 format (1) | u16 0 | u32 body_length | u32 crc32(bytes 4..11 of the frame + body) | body
//   body: u64 seq | u8 change | u8 0 | u16 profile_length | u32 0 | u64 version | u64 source_version |
//         i64 time_ns | u32 n_object | u32 n_environment | profile bytes | n_object + n_environment doubles
//         (the weights after the change, not a delta) | u32 payload_length | payload bytes
// Snapshot file (snapshot-<last seq, 20 digits>.snap):
//   header, 40 bytes: "CASN" | u16 format (1) | u16 0 | u32 dim_object | u32 dim_environment | u64 last_seq |
//                     u64 body_length | u32 crc32(body) | u32 crc32(bytes 0..35)
//   body: u32 profile_count, then per profile (sorted by name): u16 name_length | name | u64 version_count,
//         then per version 0..count-1: u8 change | u8 0 | u16 0 | u32 0 | u64 source_version | u64 seq |
//         i64 time_ns | dim_object + dim_environment doubles. Payloads are not in snapshots.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coactive_core/services.h"
#include "coactive_core/status.h"

namespace coactive {

/// What created a weight version. The three feedback values equal coactive_msgs/SubmitFeedback's
/// RERANK, ZERO_G and INTERACTIVE constants.
enum class WeightChange : std::uint8_t {
  kRerank = 0,
  kZeroG = 1,
  kInteractive = 2,
  kSet = 10,
  kReset = 11,
  kRollback = 12,
  kInitial = 20,  ///< version 0, all zeros; implicit, never journaled
};

/// Short upper-case name, e.g. "ZERO_G".
const char* weightChangeName(WeightChange change);
/// True for kRerank, kZeroG and kInteractive.
bool isFeedbackChange(WeightChange change);
/// The change a feedback of `type` makes (kRerank, kZeroG, kInteractive: the same values).
WeightChange weightChange(FeedbackType type);

/// One version of a profile's weights. Immutable once created; shared between the store and readers.
struct WeightVersion {
  std::uint64_t version = 0;
  WeightChange change = WeightChange::kInitial;
  std::uint64_t source_version = 0;  ///< for kRollback: the version whose weights were restored; else 0
  std::uint64_t seq = 0;             ///< store-wide sequence number of the journal record (0 for version 0)
  std::int64_t time_ns = 0;          ///< wall-clock time of the change, ns since the Unix epoch (informative)
  std::vector<double> object;        ///< w_O
  std::vector<double> environment;   ///< w_E
};

namespace store {

constexpr std::uint16_t kFormatVersion = 1;
constexpr std::size_t kJournalHeaderSize = 32;
constexpr std::size_t kRecordFrameSize = 16;
constexpr std::size_t kSnapshotHeaderSize = 40;
constexpr char kJournalMagic[] = "CAJL";
constexpr char kRecordMagic[] = "CARC";
constexpr char kSnapshotMagic[] = "CASN";

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), continuing from `crc` (0 to start).
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

struct JournalHeader {
  std::uint32_t dim_object = 0;
  std::uint32_t dim_environment = 0;
  std::uint64_t first_seq = 1;  ///< records in this file have seq >= first_seq
};

/// One journal record: a new version of one profile.
struct Record {
  std::uint64_t seq = 0;
  std::string profile;
  WeightVersion weights;  ///< version, change, source_version, time_ns and the weights after the change
  std::string payload;    ///< opaque; for feedback the node stores the serialized scene, shown and better
};

std::string encodeJournalHeader(const JournalHeader& header);
/// Checks magic, CRC and format; a readable header of another format version is kInvalidArgument, a damaged
/// one kStoreError.
Result<JournalHeader> decodeJournalHeader(const std::string& bytes);

/// The complete frame (header + body) of a record.
std::string encodeRecord(const Record& record);

/// How decoding a record frame at some offset failed.
enum class FrameError { kNone, kTruncatedFrame, kBadMagic, kUnsupportedFormat, kTruncatedBody, kBadCrc, kBadBody };
const char* frameErrorName(FrameError error);

/// Decodes the frame starting at `offset`. On success `record` is filled and `frame_size` is the frame's size.
FrameError decodeRecordAt(const std::string& bytes, std::size_t offset, Record* record, std::size_t* frame_size);

/// A damaged stretch found by scanJournal.
struct JournalDamage {
  std::size_t offset = 0;  ///< first byte that is not part of a good record
  FrameError error = FrameError::kNone;
  bool good_record_follows = false;  ///< a valid frame starts somewhere after `offset` (mid-journal corruption)
  std::size_t next_good_offset = 0;  ///< where, if good_record_follows
  std::size_t records_after = 0;     ///< valid frames found back to back from next_good_offset
};

/// The good records of a journal file's bytes, and the first damage if any.
struct JournalScan {
  JournalHeader header;
  std::vector<Record> records;
  std::vector<std::size_t> offsets;  ///< frame offset of each record
  std::size_t good_end = 0;          ///< end of the last good record (file offset)
  bool damaged = false;
  JournalDamage damage;
};

/// Scans a whole journal file. Fails only if the file header is unreadable; damage after the header is
/// described in the result. After a damaged frame, looks for a later valid frame to tell a torn tail (none)
/// from mid-journal corruption.
Result<JournalScan> scanJournal(const std::string& bytes);

/// The weights of every profile, versions 0..latest (index = version).
using SnapshotProfiles = std::map<std::string, std::vector<std::shared_ptr<const WeightVersion>>>;

struct Snapshot {
  std::uint32_t dim_object = 0;
  std::uint32_t dim_environment = 0;
  std::uint64_t last_seq = 0;  ///< the state after journal record last_seq
  SnapshotProfiles profiles;
};

std::string encodeSnapshot(std::uint32_t dim_object, std::uint32_t dim_environment, std::uint64_t last_seq,
                           const SnapshotProfiles& profiles);
/// Checks magic, both CRCs, the size and the structure (versions numbered 0.., consistent dimensions).
/// A well-formed snapshot of another format is kInvalidArgument; any damage is kStoreError.
Result<Snapshot> decodeSnapshot(const std::string& bytes);

/// "journal-00000000000000000042.log" and "snapshot-00000000000000000042.snap".
std::string journalFileName(std::uint64_t first_seq);
std::string snapshotFileName(std::uint64_t last_seq);
/// Parses those names; false for anything else (temporary and quarantined files included).
bool parseJournalFileName(const std::string& name, std::uint64_t* first_seq);
bool parseSnapshotFileName(const std::string& name, std::uint64_t* last_seq);

}  // namespace store
}  // namespace coactive
