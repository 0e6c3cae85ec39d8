#include "coactive_learner/store_format.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "byte_codec.h"

namespace coactive {

const char* weightChangeName(WeightChange change) {
  switch (change) {
    case WeightChange::kRerank:
      return "RERANK";
    case WeightChange::kZeroG:
      return "ZERO_G";
    case WeightChange::kInteractive:
      return "INTERACTIVE";
    case WeightChange::kSet:
      return "SET";
    case WeightChange::kReset:
      return "RESET";
    case WeightChange::kRollback:
      return "ROLLBACK";
    case WeightChange::kInitial:
      return "INITIAL";
  }
  return "UNKNOWN_CHANGE";
}

WeightChange weightChange(FeedbackType type) {
  switch (type) {
    case FeedbackType::kRerank:
      return WeightChange::kRerank;
    case FeedbackType::kZeroG:
      return WeightChange::kZeroG;
    case FeedbackType::kInteractive:
      return WeightChange::kInteractive;
  }
  return WeightChange::kRerank;
}

bool isFeedbackChange(WeightChange change) {
  return change == WeightChange::kRerank || change == WeightChange::kZeroG || change == WeightChange::kInteractive;
}

namespace store {
namespace {

bool isKnownChange(std::uint8_t value) {
  switch (static_cast<WeightChange>(value)) {
    case WeightChange::kRerank:
    case WeightChange::kZeroG:
    case WeightChange::kInteractive:
    case WeightChange::kSet:
    case WeightChange::kReset:
    case WeightChange::kRollback:
    case WeightChange::kInitial:
      return true;
  }
  return false;
}

std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

using Writer = codec::ByteWriter;
using Reader = codec::ByteReader;

std::uint32_t readU32(const std::string& bytes, std::size_t offset) {
  Reader r(bytes, offset, offset + 4);
  return r.u32();
}

std::uint64_t readU64(const std::string& bytes, std::size_t offset) {
  Reader r(bytes, offset, offset + 8);
  return r.u64();
}

void patchU32(std::string* out, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*out)[at + i] = static_cast<char>((v >> (8 * i)) & 0xFFu);
}

bool decodeWatermarkSlot(const std::string& bytes, std::size_t offset, Watermark* out) {
  if (bytes.size() < offset + kWatermarkSlotSize) return false;
  if (crc32(bytes.data() + offset, 20) != readU32(bytes, offset + 20)) return false;
  out->acked_seq = readU64(bytes, offset);
  out->written_seq = readU64(bytes, offset + 8);
  return out->acked_seq <= out->written_seq;
}

void appendWeights(Writer& w, const WeightVersion& v) {
  for (double x : v.object) w.f64(x);
  for (double x : v.environment) w.f64(x);
}

bool parseNumberedName(const std::string& name, const std::string& prefix, const std::string& suffix,
                       std::uint64_t* number) {
  constexpr std::size_t kDigits = 20;
  if (name.size() != prefix.size() + kDigits + suffix.size()) return false;
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  if (name.compare(prefix.size() + kDigits, suffix.size(), suffix) != 0) return false;
  std::uint64_t value = 0;
  for (std::size_t i = prefix.size(); i < prefix.size() + kDigits; ++i) {
    char c = name[i];
    if (c < '0' || c > '9') return false;
    std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (value > (UINT64_MAX - digit) / 10) return false;
    value = value * 10 + digit;
  }
  *number = value;
  return true;
}

std::string numberedName(const std::string& prefix, std::uint64_t number, const std::string& suffix) {
  std::string digits = std::to_string(number);
  return prefix + std::string(20 - digits.size(), '0') + digits + suffix;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> kTable = makeCrcTable();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = kTable[(crc ^ p[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::string encodeManifest(const Manifest& manifest) {
  std::string out;
  Writer w(&out);
  w.magic(kManifestMagic);
  w.u16(kManifestFormatVersion);
  w.u16(0);
  w.u32(manifest.dim_object);
  w.u32(manifest.dim_environment);
  w.u64(manifest.active_first_seq);
  w.u64(manifest.reserved_seq);
  w.u64(0);
  w.u32(0);
  w.u32(crc32(out.data(), out.size()));
  return out;
}

Result<Manifest> decodeManifest(const std::string& bytes) {
  auto damaged = [](const std::string& why) { return Status::error(StatusCode::kStoreError, "MANIFEST " + why); };
  if (bytes.size() != kManifestSize) {
    return damaged("has " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(kManifestSize));
  }
  Reader r(bytes, 0, kManifestSize);
  if (!r.magic(kManifestMagic)) return damaged("has a bad magic");
  if (crc32(bytes.data(), kManifestSize - 4) != readU32(bytes, kManifestSize - 4)) return damaged("CRC mismatch");
  std::uint16_t format = r.u16();
  if (format != kManifestFormatVersion) {
    return Status::error(StatusCode::kInvalidArgument, "MANIFEST format " + std::to_string(format) +
                                                           " is not supported (this build reads format " +
                                                           std::to_string(kManifestFormatVersion) + ")");
  }
  r.u16();
  Manifest m;
  m.dim_object = r.u32();
  m.dim_environment = r.u32();
  m.active_first_seq = r.u64();
  m.reserved_seq = r.u64();
  if (m.active_first_seq == 0) return damaged("names journal 0");
  return m;
}

std::string encodeWatermarkSlot(const Watermark& watermark) {
  std::string out;
  Writer w(&out);
  w.u64(watermark.acked_seq);
  w.u64(watermark.written_seq);
  w.u32(0);
  w.u32(crc32(out.data(), out.size()));
  return out;
}

std::size_t watermarkSlotOffset(std::uint64_t written_seq) {
  return kJournalHeaderSizeV1 + kWatermarkSlotSize * static_cast<std::size_t>(written_seq % 2);
}

std::size_t JournalHeader::size() const {
  return format == kLegacyFormatVersion ? kJournalHeaderSizeV1 : kJournalHeaderSize;
}

std::string encodeJournalHeader(const JournalHeader& header) {
  std::string out;
  Writer w(&out);
  w.magic(kJournalMagic);
  w.u16(header.format);
  w.u16(0);
  w.u32(header.dim_object);
  w.u32(header.dim_environment);
  w.u64(header.first_seq);
  w.u32(0);
  w.u32(crc32(out.data(), out.size()));
  if (header.format != kLegacyFormatVersion) {
    const std::string slot = encodeWatermarkSlot(header.watermark);
    out += slot;
    out += slot;
  }
  return out;
}

Result<JournalHeader> decodeJournalHeader(const std::string& bytes) {
  if (bytes.size() < kJournalHeaderSizeV1) {
    return Status::error(StatusCode::kStoreError, "journal header truncated (" + std::to_string(bytes.size()) + " of " +
                                                      std::to_string(kJournalHeaderSizeV1) + " bytes)");
  }
  Reader r(bytes, 0, kJournalHeaderSizeV1);
  if (!r.magic(kJournalMagic)) return Status::error(StatusCode::kStoreError, "not a journal file (bad magic)");
  if (crc32(bytes.data(), 28) != readU32(bytes, 28)) {
    return Status::error(StatusCode::kStoreError, "journal header CRC mismatch");
  }
  JournalHeader h;
  h.format = r.u16();
  if (h.format != kFormatVersion && h.format != kLegacyFormatVersion) {
    return Status::error(StatusCode::kInvalidArgument, "journal format " + std::to_string(h.format) +
                                                           " is not supported (this build reads formats 1 and " +
                                                           std::to_string(kFormatVersion) + ")");
  }
  r.u16();
  h.dim_object = r.u32();
  h.dim_environment = r.u32();
  h.first_seq = r.u64();
  if (h.format == kLegacyFormatVersion) return h;
  if (bytes.size() < kJournalHeaderSize) {
    return Status::error(StatusCode::kStoreError, "journal watermark truncated (" + std::to_string(bytes.size()) +
                                                      " of " + std::to_string(kJournalHeaderSize) + " header bytes)");
  }
  Watermark slots[2];
  bool valid[2];
  for (int i = 0; i < 2; ++i) valid[i] = decodeWatermarkSlot(bytes, watermarkSlotOffset(i), &slots[i]);
  if (!valid[0] && !valid[1]) return Status::error(StatusCode::kStoreError, "both journal watermark slots damaged");
  int use = !valid[0] ? 1 : !valid[1] ? 0 : -1;
  if (use < 0) {
    const bool second_newer = slots[1].written_seq != slots[0].written_seq ? slots[1].written_seq > slots[0].written_seq
                                                                           : slots[1].acked_seq > slots[0].acked_seq;
    use = second_newer ? 1 : 0;
  }
  h.watermark = slots[use];
  h.watermark_slot_damaged = !(valid[0] && valid[1]);
  return h;
}

std::string encodeRecord(const Record& record, std::uint16_t format) {
  const WeightVersion& v = record.weights;
  const bool v2 = format != kLegacyFormatVersion;
  const std::size_t frame_size = v2 ? kRecordFrameSize : kRecordFrameSizeV1;
  const std::string& request_id = v2 ? record.request_id : std::string();
  std::string out;
  out.reserve(frame_size + 64 + record.profile.size() + request_id.size() +
              8 * (v.object.size() + v.environment.size()) + record.payload.size());
  Writer w(&out);
  w.magic(kRecordMagic);
  w.u16(format);
  w.u16(0);
  w.u32(0);          // body length, patched below
  w.u32(0);          // CRC, patched below
  if (v2) w.u32(0);  // header CRC, patched below
  w.u64(record.seq);
  w.u8(static_cast<std::uint8_t>(v.change));
  w.u8(0);
  w.u16(static_cast<std::uint16_t>(record.profile.size()));
  w.u16(static_cast<std::uint16_t>(request_id.size()));
  w.u16(0);
  w.u64(v.version);
  w.u64(v.source_version);
  w.i64(v.time_ns);
  w.u32(static_cast<std::uint32_t>(v.object.size()));
  w.u32(static_cast<std::uint32_t>(v.environment.size()));
  w.bytes(record.profile.data(), record.profile.size());
  w.bytes(request_id.data(), request_id.size());
  appendWeights(w, v);
  w.u32(static_cast<std::uint32_t>(record.payload.size()));
  w.bytes(record.payload.data(), record.payload.size());

  const std::uint32_t body_length = static_cast<std::uint32_t>(out.size() - frame_size);
  patchU32(&out, 8, body_length);
  if (v2) {
    patchU32(&out, 12, crc32(out.data() + frame_size, body_length));
    patchU32(&out, 16, crc32(out.data(), 16));
  } else {
    std::uint32_t crc = crc32(out.data() + 4, 8);
    patchU32(&out, 12, crc32(out.data() + frame_size, body_length, crc));
  }
  return out;
}

const char* frameErrorName(FrameError error) {
  switch (error) {
    case FrameError::kNone:
      return "none";
    case FrameError::kTruncatedFrame:
      return "frame header truncated";
    case FrameError::kBadMagic:
      return "no record frame";
    case FrameError::kUnsupportedFormat:
      return "unsupported record format";
    case FrameError::kBadHeaderCrc:
      return "frame header CRC mismatch";
    case FrameError::kTruncatedBody:
      return "record body truncated";
    case FrameError::kBadCrc:
      return "CRC mismatch";
    case FrameError::kBadBody:
      return "malformed record body";
  }
  return "unknown";
}

namespace {

/// The 8 bytes every frame of `format` starts with.
std::string frameStart(std::uint16_t format) {
  std::string out;
  Writer w(&out);
  w.magic(kRecordMagic);
  w.u16(format);
  w.u16(0);
  return out;
}

/// Checks the frame header at `offset`; on kNone (or kTruncatedBody) `body_length` is set.
FrameError checkFrameHeader(const std::string& bytes, std::size_t offset, std::uint16_t format,
                            std::uint32_t* body_length) {
  const bool v2 = format != kLegacyFormatVersion;
  const std::size_t frame_size = v2 ? kRecordFrameSize : kRecordFrameSizeV1;
  if (offset > bytes.size() || bytes.size() - offset < frame_size) {
    std::size_t n = offset > bytes.size() ? 0 : std::min<std::size_t>(4, bytes.size() - offset);
    return n > 0 && bytes.compare(offset, n, kRecordMagic, n) == 0 ? FrameError::kTruncatedFrame
                                                                   : FrameError::kBadMagic;
  }
  Reader r(bytes, offset, bytes.size());
  if (!r.magic(kRecordMagic)) return FrameError::kBadMagic;
  const std::uint16_t frame_format = r.u16();
  r.u16();
  *body_length = r.u32();
  if (v2) {
    if (crc32(bytes.data() + offset, 16) != readU32(bytes, offset + 16)) return FrameError::kBadHeaderCrc;
    if (frame_format != format || bytes.compare(offset, 8, frameStart(format)) != 0) {
      return FrameError::kUnsupportedFormat;
    }
    if (*body_length > kMaxRecordBody) return FrameError::kBadBody;
  }
  if (bytes.size() - offset - frame_size < *body_length) return FrameError::kTruncatedBody;
  return FrameError::kNone;
}

FrameError decodeBody(const std::string& bytes, std::size_t begin, std::size_t end, bool v2, Record* record) {
  Reader b(bytes, begin, end);
  Record rec;
  rec.seq = b.u64();
  const std::uint8_t change = b.u8();
  b.u8();
  const std::uint16_t profile_length = b.u16();
  const std::uint16_t request_id_length = b.u16();
  b.u16();
  rec.weights.version = b.u64();
  rec.weights.source_version = b.u64();
  rec.weights.time_ns = b.i64();
  const std::uint32_t n_object = b.u32();
  const std::uint32_t n_environment = b.u32();
  rec.profile = b.str(profile_length);
  rec.request_id = b.str(request_id_length);
  b.doubles(n_object, &rec.weights.object);
  b.doubles(n_environment, &rec.weights.environment);
  const std::uint32_t payload_length = b.u32();
  if (!b.ok() || payload_length != b.remaining() || (!v2 && request_id_length != 0)) return FrameError::kBadBody;
  rec.payload = b.str(payload_length);
  if (!b.ok() || !isKnownChange(change) || static_cast<WeightChange>(change) == WeightChange::kInitial ||
      rec.profile.empty() || rec.seq == 0 || rec.weights.version == 0) {
    return FrameError::kBadBody;
  }
  rec.weights.change = static_cast<WeightChange>(change);
  rec.weights.seq = rec.seq;
  *record = std::move(rec);
  return FrameError::kNone;
}

}  // namespace

FrameError decodeRecordAt(const std::string& bytes, std::size_t offset, Record* record, std::size_t* frame_size,
                          std::uint16_t format) {
  const bool v2 = format != kLegacyFormatVersion;
  const std::size_t header_size = v2 ? kRecordFrameSize : kRecordFrameSizeV1;
  std::uint32_t body_length = 0;
  FrameError error = checkFrameHeader(bytes, offset, format, &body_length);
  if (error != FrameError::kNone) return error;
  const std::size_t body_begin = offset + header_size;
  if (v2) {
    if (crc32(bytes.data() + body_begin, body_length) != readU32(bytes, offset + 12)) return FrameError::kBadCrc;
  } else {
    std::uint32_t crc = crc32(bytes.data() + offset + 4, 8);
    crc = crc32(bytes.data() + body_begin, body_length, crc);
    if (crc != readU32(bytes, offset + 12)) return FrameError::kBadCrc;
    if (bytes.compare(offset, 8, frameStart(format)) != 0) return FrameError::kUnsupportedFormat;
  }
  error = decodeBody(bytes, body_begin, body_begin + body_length, v2, record);
  if (error != FrameError::kNone) return error;
  *frame_size = header_size + body_length;
  return FrameError::kNone;
}

bool isFramePrefix(const std::string& bytes, std::size_t offset, std::uint16_t format, std::uint64_t expected_seq) {
  if (offset >= bytes.size()) return false;
  const std::size_t left = bytes.size() - offset;
  const std::size_t header_size = format != kLegacyFormatVersion ? kRecordFrameSize : kRecordFrameSizeV1;
  if (left < header_size) {
    const std::string start = frameStart(format);
    const std::size_t n = std::min(left, start.size());
    return bytes.compare(offset, n, start, 0, n) == 0;
  }
  std::uint32_t body_length = 0;
  if (checkFrameHeader(bytes, offset, format, &body_length) != FrameError::kTruncatedBody) return false;
  if (bytes.compare(offset, 8, frameStart(format)) != 0) return false;
  return left < header_size + 8 || readU64(bytes, offset + header_size) == expected_seq;
}

Result<JournalScan> scanJournal(const std::string& bytes) {
  Result<JournalHeader> header = decodeJournalHeader(bytes);
  if (!header.ok()) return header.status();
  JournalScan scan;
  scan.header = header.value();
  const std::uint16_t format = scan.header.format;
  std::size_t pos = scan.header.size();
  while (pos < bytes.size()) {
    Record record;
    std::size_t frame_size = 0;
    FrameError error = decodeRecordAt(bytes, pos, &record, &frame_size, format);
    if (error != FrameError::kNone) {
      scan.damaged = true;
      scan.damage.offset = pos;
      scan.damage.error = error;
      break;
    }
    scan.records.push_back(std::move(record));
    scan.offsets.push_back(pos);
    pos += frame_size;
  }
  scan.good_end = pos;
  if (scan.damaged) {
    const std::uint64_t next = scan.records.empty() ? scan.header.first_seq : scan.records.back().seq + 1;
    scan.tail_is_frame_prefix = isFramePrefix(bytes, pos, format, next);
  }
  return scan;
}

namespace {

void encodeVersionV2(Writer& b, const WeightVersion& v) {
  b.u8(static_cast<std::uint8_t>(v.change));
  b.u8(0);
  b.u16(0);
  b.u32(0);
  b.u64(v.version);
  b.u64(v.source_version);
  b.u64(v.seq);
  b.i64(v.time_ns);
  appendWeights(b, v);
}

void encodeVersionV1(Writer& b, const WeightVersion& v) {
  b.u8(static_cast<std::uint8_t>(v.change));
  b.u8(0);
  b.u16(0);
  b.u32(0);
  b.u64(v.source_version);
  b.u64(v.seq);
  b.i64(v.time_ns);
  appendWeights(b, v);
}

std::string encodeSnapshotBody(const Snapshot& s) {
  const bool v2 = s.format != kLegacyFormatVersion;
  std::string body;
  Writer b(&body);
  if (v2) b.u64(s.version_floor);
  b.u32(static_cast<std::uint32_t>(s.profiles.size()));
  for (const auto& [name, history] : s.profiles) {
    b.u16(static_cast<std::uint16_t>(name.size()));
    b.bytes(name.data(), name.size());
    if (v2) b.u64(history.next_version);
    b.u64(history.versions.size());
    for (const auto& v : history.versions) v2 ? encodeVersionV2(b, *v) : encodeVersionV1(b, *v);
  }
  if (!v2) return body;
  b.u32(static_cast<std::uint32_t>(s.request_ids.size()));
  for (const RequestIdEntry& e : s.request_ids) {
    b.u16(static_cast<std::uint16_t>(e.profile.size()));
    b.u16(static_cast<std::uint16_t>(e.request_id.size()));
    b.u32(0);
    b.u64(e.version);
    b.u64(e.seq);
    b.bytes(e.profile.data(), e.profile.size());
    b.bytes(e.request_id.data(), e.request_id.size());
  }
  return body;
}

}  // namespace

std::string encodeSnapshot(const Snapshot& snapshot) {
  const std::string body = encodeSnapshotBody(snapshot);
  std::string out;
  out.reserve(kSnapshotHeaderSize + body.size());
  Writer w(&out);
  w.magic(kSnapshotMagic);
  w.u16(snapshot.format);
  w.u16(0);
  w.u32(snapshot.dim_object);
  w.u32(snapshot.dim_environment);
  w.u64(snapshot.last_seq);
  w.u64(body.size());
  w.u32(crc32(body.data(), body.size()));
  w.u32(crc32(out.data(), out.size()));
  out += body;
  return out;
}

namespace {

Status snapshotDamage(const std::string& why) { return Status::error(StatusCode::kStoreError, "snapshot " + why); }

/// One profile's versions; `v2` reads explicit version numbers and next_version.
Status decodeHistory(Reader& b, const Snapshot& s, bool v2, const std::string& name, ProfileHistory* history) {
  const std::size_t version_size = (v2 ? 40 : 32) + 8 * (static_cast<std::size_t>(s.dim_object) + s.dim_environment);
  history->next_version = v2 ? b.u64() : 0;
  const std::uint64_t count = b.u64();
  if (!b.ok() || count == 0 || count > b.remaining() / version_size) {
    return snapshotDamage("profile table malformed (profile '" + name + "')");
  }
  history->versions.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) {
    auto v = std::make_shared<WeightVersion>();
    const std::uint8_t change = b.u8();
    b.u8();
    b.u16();
    b.u32();
    v->version = v2 ? b.u64() : i;
    v->source_version = b.u64();
    v->seq = b.u64();
    v->time_ns = b.i64();
    b.doubles(s.dim_object, &v->object);
    b.doubles(s.dim_environment, &v->environment);
    const bool ascending = i == 0 ? v->version == 0 : v->version > history->versions.back()->version;
    if (!b.ok() || !isKnownChange(change) ||
        (i == 0) != (static_cast<WeightChange>(change) == WeightChange::kInitial) || !ascending ||
        v->seq > s.last_seq) {
      return snapshotDamage("version table malformed (profile '" + name + "', entry " + std::to_string(i) + ")");
    }
    v->change = static_cast<WeightChange>(change);
    history->versions.push_back(std::move(v));
  }
  if (!v2) history->next_version = count;
  if (history->next_version <= history->versions.back()->version) {
    return snapshotDamage("next version of profile '" + name + "' is not above its latest");
  }
  return Status::success();
}

Status decodeRequestIds(Reader& b, Snapshot* s) {
  const std::uint32_t count = b.u32();
  if (!b.ok() || count > b.remaining() / 24) return snapshotDamage("request id table malformed");
  s->request_ids.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    RequestIdEntry e;
    const std::uint16_t profile_length = b.u16();
    const std::uint16_t id_length = b.u16();
    b.u32();
    e.version = b.u64();
    e.seq = b.u64();
    e.profile = b.str(profile_length);
    e.request_id = b.str(id_length);
    if (!b.ok() || e.profile.empty() || e.request_id.empty() || e.seq > s->last_seq) {
      return snapshotDamage("request id table malformed (entry " + std::to_string(i) + ")");
    }
    s->request_ids.push_back(std::move(e));
  }
  return Status::success();
}

}  // namespace

Result<Snapshot> decodeSnapshot(const std::string& bytes) {
  if (bytes.size() < kSnapshotHeaderSize) return snapshotDamage("truncated header");
  Reader h(bytes, 0, kSnapshotHeaderSize);
  if (!h.magic(kSnapshotMagic)) return snapshotDamage("has a bad magic");
  if (crc32(bytes.data(), 36) != readU32(bytes, 36)) return snapshotDamage("header CRC mismatch");
  Snapshot s;
  s.format = h.u16();
  if (s.format != kFormatVersion && s.format != kLegacyFormatVersion) {
    return Status::error(StatusCode::kInvalidArgument, "snapshot format " + std::to_string(s.format) +
                                                           " is not supported (this build reads formats 1 and " +
                                                           std::to_string(kFormatVersion) + ")");
  }
  const bool v2 = s.format == kFormatVersion;
  h.u16();
  s.dim_object = h.u32();
  s.dim_environment = h.u32();
  s.last_seq = h.u64();
  const std::uint64_t body_length = h.u64();
  const std::uint32_t body_crc = h.u32();
  if (bytes.size() - kSnapshotHeaderSize != body_length) {
    return snapshotDamage("size mismatch (" + std::to_string(bytes.size() - kSnapshotHeaderSize) +
                          " body bytes, header says " + std::to_string(body_length) + ")");
  }
  if (crc32(bytes.data() + kSnapshotHeaderSize, body_length) != body_crc) return snapshotDamage("body CRC mismatch");

  Reader b(bytes, kSnapshotHeaderSize, bytes.size());
  if (v2) s.version_floor = b.u64();
  const std::uint32_t profile_count = b.u32();
  for (std::uint32_t p = 0; p < profile_count && b.ok(); ++p) {
    std::string name = b.str(b.u16());
    if (!b.ok() || name.empty() || s.profiles.count(name)) return snapshotDamage("profile table malformed");
    Status status = decodeHistory(b, s, v2, name, &s.profiles[name]);
    if (!status.ok()) return status;
  }
  if (v2 && b.ok()) {
    Status status = decodeRequestIds(b, &s);
    if (!status.ok()) return status;
  }
  if (!b.ok() || b.remaining() != 0) return snapshotDamage("body malformed");
  return s;
}

std::uint16_t fileFormat(const std::string& bytes) {
  if (bytes.size() < 6) return 0;
  if (bytes.compare(0, 4, kJournalMagic) != 0 && bytes.compare(0, 4, kSnapshotMagic) != 0) return 0;
  Reader r(bytes, 4, 6);
  return r.u16();
}

std::string journalFileName(std::uint64_t first_seq) { return numberedName("journal-", first_seq, ".log"); }
std::string snapshotFileName(std::uint64_t last_seq) { return numberedName("snapshot-", last_seq, ".snap"); }

bool parseJournalFileName(const std::string& name, std::uint64_t* first_seq) {
  return parseNumberedName(name, "journal-", ".log", first_seq);
}
bool parseSnapshotFileName(const std::string& name, std::uint64_t* last_seq) {
  return parseNumberedName(name, "snapshot-", ".snap", last_seq);
}

}  // namespace store
}  // namespace coactive
