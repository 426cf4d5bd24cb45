// The byte streams that state is saved to and restored from (checkpoints). Each library writes its own
// fields with put*, field by field so that no padding byte gets in, and reads them back in the same
// order with get*. A reader checks every read and every count against the bytes left, so a truncated,
// corrupted or foreign stream is refused with a message naming what was being read, never read past
// its end.
#pragma once

#include "ballast/base/errors.hpp"

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace ballast {

class ByteWriter {
 public:
  template <typename T>
    requires std::is_trivially_copyable_v<T>
  void put(const T& v) {
    append(&v, sizeof(T));
  }
  template <typename T>
    requires std::is_trivially_copyable_v<T>
  void putVector(std::span<const T> v) {
    put<std::uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  template <typename T>
    requires std::is_trivially_copyable_v<T>
  void putVector(const std::vector<T>& v) {
    putVector(std::span<const T>(v));
  }
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    append(s.data(), s.size());
  }
  void putBool(bool b) { put<std::uint8_t>(b ? 1 : 0); }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  void append(const void* p, size_t n) {
    if (n == 0) return;
    const size_t old = bytes_.size();
    bytes_.resize(old + n);
    std::memcpy(bytes_.data() + old, p, n);
  }
  std::vector<unsigned char> bytes_;
};

// Reads what a ByteWriter wrote; every accessor throws InputError(source, 0, ...) naming what was being
// read when the bytes end early or a count is implausible.
class ByteReader {
 public:
  ByteReader(std::vector<unsigned char> bytes, std::string source) : bytes_(std::move(bytes)), source_(std::move(source)) {}

  template <typename T>
    requires std::is_trivially_copyable_v<T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <typename T>
    requires std::is_trivially_copyable_v<T>
  std::vector<T> getVector(const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (n > (bytes_.size() - pos_) / (sizeof(T) ? sizeof(T) : 1)) fail(what, "count exceeds the file");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));  // an empty vector's data() may be null
    pos_ += n * sizeof(T);
    return v;
  }
  std::string getString(const char* what);
  bool getBool(const char* what);
  // An enum stored as one byte, refused when above `last`.
  template <typename E>
  E getEnum(const char* what, int last) {
    const auto v = get<std::uint8_t>(what);
    if (v > last) fail(what, "value " + std::to_string(v) + " out of range");
    return static_cast<E>(v);
  }
  // A count of items that take at least `minBytesEach` bytes each: refused when the rest cannot hold it.
  std::uint64_t getCount(const char* what, std::uint64_t minBytesEach);
  bool atEnd() const { return pos_ == bytes_.size(); }
  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const char* what, const std::string& why) const;

 private:
  void need(size_t n, const char* what) const;
  std::vector<unsigned char> bytes_;
  std::string source_;
  size_t pos_ = 0;
};

}  // namespace ballast
