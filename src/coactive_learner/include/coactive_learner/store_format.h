#pragma once
// On-disk format of the weight store (see weight_store.h for the files and the crash invariants): CRC-32, the
// MANIFEST, the journal file header with its watermark, journal records and snapshots, their encoders and their
// checking decoders. Pure functions on byte buffers, so tests and tools can build, read and damage files directly.
//
// All integers are little-endian; doubles are IEEE-754 binary64 stored as their little-endian bit pattern, so a
// value read back is bit-for-bit the value written. This build writes format 2 journals and snapshots and reads
// format 1 ones (written before MANIFEST and watermarks existed) as well.
//
// MANIFEST (format 1), 48 bytes:
//   "CAMF" | u16 format (1) | u16 0 | u32 dim_object | u32 dim_environment | u64 active_first_seq |
//   u64 reserved_seq | u64 0 | u32 0 | u32 crc32(bytes 0..43)
// Journal file (journal-<first seq, 20 digits>.log):
//   header, 32 bytes: "CAJL" | u16 format | u16 0 | u32 dim_object | u32 dim_environment | u64 first_seq |
//                     u32 0 | u32 crc32(bytes 0..27)
//   format 2 only: two watermark slots at offsets 32 and 56, 24 bytes each, rewritten in place:
//                     u64 acked_seq | u64 written_seq | u32 0 | u32 crc32(bytes 0..19 of the slot)
//                  an append of seq W writes slot W % 2; the valid slot with the larger (written, acked) counts.
//   then records, back to back (from offset 32 in format 1, 80 in format 2). A format 2 record frame, 20 bytes:
//     "CARC" | u16 format (2) | u16 0 | u32 body_length | u32 crc32(body) | u32 crc32(bytes 0..15 of the frame) |
//     body: u64 seq | u8 change | u8 0 | u16 profile_length | u16 request_id_length | u16 0 | u64 version |
//           u64 source_version | i64 time_ns | u32 n_object | u32 n_environment | profile bytes |
//           request_id bytes | n_object + n_environment doubles (the weights after the change, not a delta) |
//           u32 payload_length | payload bytes
//   A format 1 frame, 16 bytes: "CARC" | u16 1 | u16 0 | u32 body_length | u32 crc32(bytes 4..11 + body) | body,
//     the body as above without request_id (its length field is 0).
// Snapshot file (snapshot-<last seq, 20 digits>.snap):
//   header, 40 bytes: "CASN" | u16 format | u16 0 | u32 dim_object | u32 dim_environment | u64 last_seq |
//                     u64 body_length | u32 crc32(body) | u32 crc32(bytes 0..35)
//   format 2 body: u64 version_floor | u32 profile_count, then per profile (sorted by name): u16 name_length | name |
//     u64 next_version | u64 version_count, then per version (ascending; a missing number was lost in recovery):
//     u8 change | u8 0 | u16 0 | u32 0 | u64 version | u64 source_version | u64 seq | i64 time_ns |
//     dim_object + dim_environment doubles; then u32 request_id_count and per entry (oldest first):
//     u16 profile_length | u16 request_id_length | u32 0 | u64 version | u64 seq | profile | request_id.
//   format 1 body: u32 profile_count, per profile: u16 name_length | name | u64 version_count, per version
//     0..count-1: u8 change | u8 0 | u16 0 | u32 0 | u64 source_version | u64 seq | i64 time_ns | doubles.
//   Payloads are not in snapshots.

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

constexpr std::uint16_t kFormatVersion = 2;        ///< journals and snapshots this build writes
constexpr std::uint16_t kLegacyFormatVersion = 1;  ///< journals and snapshots this build still reads
constexpr std::uint16_t kManifestFormatVersion = 1;
constexpr std::size_t kJournalHeaderSizeV1 = 32;  ///< format 1 header; also the fixed part of format 2's
constexpr std::size_t kWatermarkSlotSize = 24;
constexpr std::size_t kJournalHeaderSize = kJournalHeaderSizeV1 + 2 * kWatermarkSlotSize;  ///< format 2: 80
constexpr std::size_t kRecordFrameSizeV1 = 16;
constexpr std::size_t kRecordFrameSize = 20;  ///< format 2
constexpr std::size_t kSnapshotHeaderSize = 40;
constexpr std::size_t kManifestSize = 48;
/// Larger record bodies are never written (the payload cap is at most 1 GiB), so a longer length is damage.
constexpr std::uint64_t kMaxRecordBody = (1ull << 30) + (64ull << 20);
constexpr char kJournalMagic[] = "CAJL";
constexpr char kRecordMagic[] = "CARC";
constexpr char kSnapshotMagic[] = "CASN";
constexpr char kManifestMagic[] = "CAMF";
constexpr char kManifestFileName[] = "MANIFEST";

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), continuing from `crc` (0 to start).
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

/// The store-wide facts that must survive the loss of any journal (weight_store.h, "MANIFEST").
struct Manifest {
  std::uint32_t dim_object = 0;
  std::uint32_t dim_environment = 0;
  std::uint64_t active_first_seq = 1;  ///< the journal appends go to: journal-<active_first_seq>.log
  std::uint64_t reserved_seq = 0;      ///< no record with a larger seq was ever written, let alone acknowledged
};
std::string encodeManifest(const Manifest& manifest);
/// Checks magic, CRC and size; another format is kInvalidArgument, damage kStoreError.
Result<Manifest> decodeManifest(const std::string& bytes);

/// What a journal's header says about the appends to it (format 2).
struct Watermark {
  std::uint64_t acked_seq = 0;    ///< every record up to this seq had been fdatasync()ed when the slot was written
  std::uint64_t written_seq = 0;  ///< the record being appended when the slot was written (the newest one)
};
/// The 24 bytes of a watermark slot.
std::string encodeWatermarkSlot(const Watermark& watermark);
/// File offset of the slot an append of `written_seq` writes (32 or 56).
std::size_t watermarkSlotOffset(std::uint64_t written_seq);

struct JournalHeader {
  std::uint16_t format = kFormatVersion;
  std::uint32_t dim_object = 0;
  std::uint32_t dim_environment = 0;
  std::uint64_t first_seq = 1;          ///< records in this file have seq >= first_seq
  Watermark watermark;                  ///< format 2: from the newer valid slot
  bool watermark_slot_damaged = false;  ///< format 2: one slot failed its CRC, the other one was used
  /// Where records start: kJournalHeaderSizeV1 (format 1) or kJournalHeaderSize (format 2).
  std::size_t size() const;
};

/// One journal record: a new version of one profile.
struct Record {
  std::uint64_t seq = 0;
  std::string profile;
  std::string request_id;  ///< the client's idempotency key of a feedback; empty for none (always in format 1)
  WeightVersion weights;   ///< version, change, source_version, time_ns and the weights after the change
  std::string payload;     ///< opaque; for feedback the node stores the serialized request
};

/// The header in `header.format`; format 2 with both watermark slots set to `header.watermark`.
std::string encodeJournalHeader(const JournalHeader& header);
/// Checks magic, CRC and format (and for format 2 the watermark slots: one valid slot suffices); a readable
/// header of an unknown format version is kInvalidArgument, a damaged one kStoreError.
Result<JournalHeader> decodeJournalHeader(const std::string& bytes);

/// The complete frame (header + body) of a record in `format` (format 1 drops the request id).
std::string encodeRecord(const Record& record, std::uint16_t format = kFormatVersion);

/// How decoding a record frame at some offset failed.
enum class FrameError {
  kNone,
  kTruncatedFrame,     ///< fewer bytes than a frame header, starting like one
  kBadMagic,           ///< not a frame header (garbage, zeros)
  kUnsupportedFormat,  ///< an intact frame of another format
  kBadHeaderCrc,       ///< format 2: the frame header fails its own CRC
  kTruncatedBody,      ///< the frame header is intact but the body runs past the end of the bytes
  kBadCrc,             ///< the body fails the CRC
  kBadBody,            ///< intact but structurally invalid
};
const char* frameErrorName(FrameError error);

/// Decodes the `format` frame starting at `offset`. On success `record` is filled and `frame_size` is the frame's
/// size.
FrameError decodeRecordAt(const std::string& bytes, std::size_t offset, Record* record, std::size_t* frame_size,
                          std::uint16_t format = kFormatVersion);

/// True if bytes[offset..] is a strict prefix of a `format` frame of record `expected_seq`: what an append cut
/// short leaves. Either fewer bytes than a frame header that agree with the start of one (magic, format, zero
/// field), or an intact frame header (format 2: its CRC holds) whose body runs past the end of the bytes and
/// whose visible body begins with `expected_seq`. Complete frames, garbage and zeros are not prefixes.
bool isFramePrefix(const std::string& bytes, std::size_t offset, std::uint16_t format, std::uint64_t expected_seq);

/// The first damaged stretch of a journal.
struct JournalDamage {
  std::size_t offset = 0;  ///< first byte that is not part of a good record
  FrameError error = FrameError::kNone;
};

/// The good records of a journal file's bytes, and the first damage if any. Nothing after the first damage is
/// read: a frame is trusted only at the offset where the previous good frame ends.
struct JournalScan {
  JournalHeader header;
  std::vector<Record> records;
  std::vector<std::size_t> offsets;  ///< frame offset of each record
  std::size_t good_end = 0;          ///< end of the last good record (file offset)
  bool damaged = false;
  JournalDamage damage;
  bool tail_is_frame_prefix = false;  ///< damaged, and the damage is a strict prefix of the next record's frame
};

/// Scans a whole journal file. Fails only if the file header is unreadable; damage after the header is
/// described in the result.
Result<JournalScan> scanJournal(const std::string& bytes);

/// A profile's history in memory and in snapshots.
struct ProfileHistory {
  /// Ascending version numbers, version 0 (all zeros) first; a number that is missing was lost in a repair.
  std::vector<std::shared_ptr<const WeightVersion>> versions;
  std::uint64_t next_version = 1;  ///< the version the profile's next change gets (> versions.back()->version)
};

/// The weights of every profile.
using SnapshotProfiles = std::map<std::string, ProfileHistory>;

/// One entry of the idempotency window: a feedback's (profile, request id) and the version it created.
struct RequestIdEntry {
  std::string profile;
  std::string request_id;
  std::uint64_t version = 0;
  std::uint64_t seq = 0;
};

struct Snapshot {
  std::uint16_t format = kFormatVersion;
  std::uint32_t dim_object = 0;
  std::uint32_t dim_environment = 0;
  std::uint64_t last_seq = 0;       ///< the state after journal record last_seq
  std::uint64_t version_floor = 0;  ///< a profile created later starts at version_floor + 1 (lower ones were lost)
  SnapshotProfiles profiles;
  std::vector<RequestIdEntry> request_ids;  ///< the idempotency window, oldest first
};

/// Encodes in `snapshot.format`; format 1 cannot hold gaps, a version floor or request ids (they are dropped).
std::string encodeSnapshot(const Snapshot& snapshot);
/// Checks magic, both CRCs, the size and the structure (ascending versions from 0, consistent dimensions).
/// A well-formed snapshot of an unknown format is kInvalidArgument; any damage is kStoreError.
Result<Snapshot> decodeSnapshot(const std::string& bytes);
/// The format field of a snapshot or journal file's header; 0 if the bytes are too short or not such a file.
std::uint16_t fileFormat(const std::string& bytes);

/// "journal-00000000000000000042.log" and "snapshot-00000000000000000042.snap".
std::string journalFileName(std::uint64_t first_seq);
std::string snapshotFileName(std::uint64_t last_seq);
/// Parses those names; false for anything else (temporary and quarantined files included).
bool parseJournalFileName(const std::string& name, std::uint64_t* first_seq);
bool parseSnapshotFileName(const std::string& name, std::uint64_t* last_seq);

}  // namespace store
}  // namespace coactive
