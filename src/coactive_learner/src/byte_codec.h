#pragma once
// Little-endian byte encoding shared by the learner's file formats (store_format.cpp, kept_corrections.cpp);
// internal to coactive_learner.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace coactive {
namespace codec {

/// Appends little-endian values to a string.
class ByteWriter {
 public:
  explicit ByteWriter(std::string* out) : out_(out) {}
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
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::size_t begin, std::size_t end)
      : data_(bytes.data()), pos_(begin), end_(end) {}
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

}  // namespace codec
}  // namespace coactive
