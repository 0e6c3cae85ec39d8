#include "coactive_learner/store_format.h"

#include <algorithm>
#include <array>
#include <cstring>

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

class Writer {
 public:
  explicit Writer(std::string* out) : out_(out) {}
  void bytes(const void* data, std::size_t size) { out_->append(static_cast<const char*>(data), size); }
  void u8(std::uint8_t v) { out_->push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void i64(std::int64_t v) { le(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    le(bits, 8);
  }
  void magic(const char* m) { bytes(m, 4); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_->push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
  }
  std::string* out_;
};

/// Bounds-checked little-endian reader; after any overrun ok() is false and reads return 0.
class Reader {
 public:
  Reader(const std::string& bytes, std::size_t begin, std::size_t end) : data_(bytes.data()), pos_(begin), end_(end) {}
  bool ok() const { return ok_; }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return ok_ ? end_ - pos_ : 0; }
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::int64_t i64() { return static_cast<std::int64_t>(le(8)); }
  double f64() {
    std::uint64_t bits = le(8);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  bool magic(const char* m) {
    if (!take(4)) return false;
    return std::memcmp(data_ + pos_ - 4, m, 4) == 0;
  }
  std::string str(std::size_t n) {
    if (!take(n)) return {};
    return std::string(data_ + pos_ - n, n);
  }
  bool doubles(std::size_t n, std::vector<double>* out) {
    if (n > remaining() / 8) {
      ok_ = false;
      return false;
    }
    out->resize(n);
    for (std::size_t i = 0; i < n; ++i) (*out)[i] = f64();
    return ok_;
  }

 private:
  bool take(std::size_t n) {
    if (!ok_ || end_ - pos_ < n) {
      ok_ = false;
      return false;
    }
    pos_ += n;
    return true;
  }
  std::uint64_t le(int n) {
    if (!take(static_cast<std::size_t>(n))) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[pos_ - n + i])) << (8 * i);
    return v;
  }
  const char* data_;
  std::size_t pos_;
  std::size_t end_;
  bool ok_ = true;
};

std::uint32_t readU32(const std::string& bytes, std::size_t offset) {
  Reader r(bytes, offset, offset + 4);
  return r.u32();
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

std::string encodeJournalHeader(const JournalHeader& header) {
  std::string out;
  Writer w(&out);
  w.magic(kJournalMagic);
  w.u16(kFormatVersion);
  w.u16(0);
  w.u32(header.dim_object);
  w.u32(header.dim_environment);
  w.u64(header.first_seq);
  w.u32(0);
  w.u32(crc32(out.data(), out.size()));
  return out;
}

Result<JournalHeader> decodeJournalHeader(const std::string& bytes) {
  if (bytes.size() < kJournalHeaderSize) {
    return Status::error(StatusCode::kStoreError, "journal header truncated (" + std::to_string(bytes.size()) + " of " +
                                                      std::to_string(kJournalHeaderSize) + " bytes)");
  }
  Reader r(bytes, 0, kJournalHeaderSize);
  if (!r.magic(kJournalMagic)) return Status::error(StatusCode::kStoreError, "not a journal file (bad magic)");
  if (crc32(bytes.data(), 28) != readU32(bytes, 28)) {
    return Status::error(StatusCode::kStoreError, "journal header CRC mismatch");
  }
  std::uint16_t format = r.u16();
  if (format != kFormatVersion) {
    return Status::error(StatusCode::kInvalidArgument, "journal format " + std::to_string(format) +
                                                           " is not supported (this build reads format " +
                                                           std::to_string(kFormatVersion) + ")");
  }
  r.u16();
  JournalHeader h;
  h.dim_object = r.u32();
  h.dim_environment = r.u32();
  h.first_seq = r.u64();
  return h;
}

std::string encodeRecord(const Record& record) {
  const WeightVersion& v = record.weights;
  std::string out;
  out.reserve(kRecordFrameSize + 64 + record.profile.size() + 8 * (v.object.size() + v.environment.size()) +
              record.payload.size());
  Writer w(&out);
  w.magic(kRecordMagic);
  w.u16(kFormatVersion);
  w.u16(0);
  w.u32(0);  // body length, patched below
  w.u32(0);  // CRC, patched below
  w.u64(record.seq);
  w.u8(static_cast<std::uint8_t>(v.change));
  w.u8(0);
  w.u16(static_cast<std::uint16_t>(record.profile.size()));
  w.u32(0);
  w.u64(v.version);
  w.u64(v.source_version);
  w.i64(v.time_ns);
  w.u32(static_cast<std::uint32_t>(v.object.size()));
  w.u32(static_cast<std::uint32_t>(v.environment.size()));
  w.bytes(record.profile.data(), record.profile.size());
  appendWeights(w, v);
  w.u32(static_cast<std::uint32_t>(record.payload.size()));
  w.bytes(record.payload.data(), record.payload.size());

  std::uint32_t body_length = static_cast<std::uint32_t>(out.size() - kRecordFrameSize);
  for (int i = 0; i < 4; ++i) out[8 + i] = static_cast<char>((body_length >> (8 * i)) & 0xFFu);
  std::uint32_t crc = crc32(out.data() + 4, 8);
  crc = crc32(out.data() + kRecordFrameSize, body_length, crc);
  for (int i = 0; i < 4; ++i) out[12 + i] = static_cast<char>((crc >> (8 * i)) & 0xFFu);
  return out;
}

const char* frameErrorName(FrameError error) {
  switch (error) {
    case FrameError::kNone:
      return "none";
    case FrameError::kTruncatedFrame:
      return "frame header truncated";
    case FrameError::kBadMagic:
      return "no record magic";
    case FrameError::kUnsupportedFormat:
      return "unsupported record format";
    case FrameError::kTruncatedBody:
      return "record body truncated";
    case FrameError::kBadCrc:
      return "CRC mismatch";
    case FrameError::kBadBody:
      return "malformed record body";
  }
  return "unknown";
}

FrameError decodeRecordAt(const std::string& bytes, std::size_t offset, Record* record, std::size_t* frame_size) {
  if (offset > bytes.size() || bytes.size() - offset < kRecordFrameSize) {
    std::size_t n = offset > bytes.size() ? 0 : std::min<std::size_t>(4, bytes.size() - offset);
    return n > 0 && bytes.compare(offset, n, kRecordMagic, n) == 0 ? FrameError::kTruncatedFrame
                                                                   : FrameError::kBadMagic;
  }
  Reader r(bytes, offset, bytes.size());
  if (!r.magic(kRecordMagic)) return FrameError::kBadMagic;
  std::uint16_t format = r.u16();
  r.u16();
  std::uint32_t body_length = r.u32();
  std::uint32_t stored_crc = r.u32();
  if (bytes.size() - offset - kRecordFrameSize < body_length) return FrameError::kTruncatedBody;
  std::uint32_t crc = crc32(bytes.data() + offset + 4, 8);
  crc = crc32(bytes.data() + offset + kRecordFrameSize, body_length, crc);
  if (crc != stored_crc) return FrameError::kBadCrc;
  if (format != kFormatVersion) return FrameError::kUnsupportedFormat;

  std::size_t body_begin = offset + kRecordFrameSize;
  Reader b(bytes, body_begin, body_begin + body_length);
  Record rec;
  rec.seq = b.u64();
  std::uint8_t change = b.u8();
  b.u8();
  std::uint16_t profile_length = b.u16();
  b.u32();
  rec.weights.version = b.u64();
  rec.weights.source_version = b.u64();
  rec.weights.time_ns = b.i64();
  std::uint32_t n_object = b.u32();
  std::uint32_t n_environment = b.u32();
  rec.profile = b.str(profile_length);
  b.doubles(n_object, &rec.weights.object);
  b.doubles(n_environment, &rec.weights.environment);
  std::uint32_t payload_length = b.u32();
  if (!b.ok() || payload_length != b.remaining()) return FrameError::kBadBody;
  rec.payload = b.str(payload_length);
  if (!b.ok() || !isKnownChange(change) || static_cast<WeightChange>(change) == WeightChange::kInitial ||
      rec.profile.empty() || rec.seq == 0 || rec.weights.version == 0) {
    return FrameError::kBadBody;
  }
  rec.weights.change = static_cast<WeightChange>(change);
  rec.weights.seq = rec.seq;
  *record = std::move(rec);
  *frame_size = kRecordFrameSize + body_length;
  return FrameError::kNone;
}

Result<JournalScan> scanJournal(const std::string& bytes) {
  Result<JournalHeader> header = decodeJournalHeader(bytes);
  if (!header.ok()) return header.status();
  JournalScan scan;
  scan.header = header.value();
  std::size_t pos = kJournalHeaderSize;
  while (pos < bytes.size()) {
    Record record;
    std::size_t frame_size = 0;
    FrameError error = decodeRecordAt(bytes, pos, &record, &frame_size);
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
  if (!scan.damaged) return scan;

  for (std::size_t at = bytes.find(kRecordMagic, scan.damage.offset + 1, 4); at != std::string::npos;
       at = bytes.find(kRecordMagic, at + 1, 4)) {
    Record record;
    std::size_t frame_size = 0;
    if (decodeRecordAt(bytes, at, &record, &frame_size) != FrameError::kNone) continue;
    scan.damage.good_record_follows = true;
    scan.damage.next_good_offset = at;
    std::size_t p = at;
    while (decodeRecordAt(bytes, p, &record, &frame_size) == FrameError::kNone) {
      ++scan.damage.records_after;
      p += frame_size;
    }
    break;
  }
  return scan;
}

std::string encodeSnapshot(std::uint32_t dim_object, std::uint32_t dim_environment, std::uint64_t last_seq,
                           const SnapshotProfiles& profiles) {
  std::string body;
  Writer b(&body);
  b.u32(static_cast<std::uint32_t>(profiles.size()));
  for (const auto& [name, versions] : profiles) {
    b.u16(static_cast<std::uint16_t>(name.size()));
    b.bytes(name.data(), name.size());
    b.u64(versions.size());
    for (const auto& v : versions) {
      b.u8(static_cast<std::uint8_t>(v->change));
      b.u8(0);
      b.u16(0);
      b.u32(0);
      b.u64(v->source_version);
      b.u64(v->seq);
      b.i64(v->time_ns);
      appendWeights(b, *v);
    }
  }
  std::string out;
  out.reserve(kSnapshotHeaderSize + body.size());
  Writer w(&out);
  w.magic(kSnapshotMagic);
  w.u16(kFormatVersion);
  w.u16(0);
  w.u32(dim_object);
  w.u32(dim_environment);
  w.u64(last_seq);
  w.u64(body.size());
  w.u32(crc32(body.data(), body.size()));
  w.u32(crc32(out.data(), out.size()));
  out += body;
  return out;
}

Result<Snapshot> decodeSnapshot(const std::string& bytes) {
  auto damaged = [](const std::string& why) { return Status::error(StatusCode::kStoreError, "snapshot " + why); };
  if (bytes.size() < kSnapshotHeaderSize) return damaged("truncated header");
  Reader h(bytes, 0, kSnapshotHeaderSize);
  if (!h.magic(kSnapshotMagic)) return damaged("has a bad magic");
  if (crc32(bytes.data(), 36) != readU32(bytes, 36)) return damaged("header CRC mismatch");
  std::uint16_t format = h.u16();
  if (format != kFormatVersion) {
    return Status::error(StatusCode::kInvalidArgument, "snapshot format " + std::to_string(format) +
                                                           " is not supported (this build reads format " +
                                                           std::to_string(kFormatVersion) + ")");
  }
  h.u16();
  Snapshot s;
  s.dim_object = h.u32();
  s.dim_environment = h.u32();
  s.last_seq = h.u64();
  std::uint64_t body_length = h.u64();
  std::uint32_t body_crc = h.u32();
  if (bytes.size() - kSnapshotHeaderSize != body_length) {
    return damaged("size mismatch (" + std::to_string(bytes.size() - kSnapshotHeaderSize) +
                   " body bytes, header says " + std::to_string(body_length) + ")");
  }
  if (crc32(bytes.data() + kSnapshotHeaderSize, body_length) != body_crc) return damaged("body CRC mismatch");

  Reader b(bytes, kSnapshotHeaderSize, bytes.size());
  std::uint32_t profile_count = b.u32();
  const std::size_t version_size = 32 + 8 * (static_cast<std::size_t>(s.dim_object) + s.dim_environment);
  for (std::uint32_t p = 0; p < profile_count && b.ok(); ++p) {
    std::string name = b.str(b.u16());
    std::uint64_t count = b.u64();
    if (!b.ok() || name.empty() || count == 0 || count > b.remaining() / version_size || s.profiles.count(name)) {
      return damaged("profile table malformed");
    }
    auto& versions = s.profiles[name];
    versions.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i) {
      auto v = std::make_shared<WeightVersion>();
      v->version = i;
      std::uint8_t change = b.u8();
      b.u8();
      b.u16();
      b.u32();
      v->source_version = b.u64();
      v->seq = b.u64();
      v->time_ns = b.i64();
      b.doubles(s.dim_object, &v->object);
      b.doubles(s.dim_environment, &v->environment);
      if (!b.ok() || !isKnownChange(change) ||
          (i == 0) != (static_cast<WeightChange>(change) == WeightChange::kInitial) || v->seq > s.last_seq) {
        return damaged("version table malformed (profile '" + name + "', version " + std::to_string(i) + ")");
      }
      v->change = static_cast<WeightChange>(change);
      versions.push_back(std::move(v));
    }
  }
  if (!b.ok() || b.remaining() != 0) return damaged("body malformed");
  return s;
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
