// Versioned, checksummed binary containers (checkpoints). A file is: magic, format version, payload
// size, payload, CRC-32 of the payload. Readers check every one of these and every read against the
// payload's end, so a truncated, corrupted or foreign file is refused with a clear message, never read
// past its end.
#pragma once

#include "ballast/geom/types.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace ballast::io {

std::uint32_t crc32(const void* data, size_t size);

class BinaryWriter {
 public:
  template <typename T>
    requires std::is_trivially_copyable_v<T>
  void put(const T& v) {
    append(&v, sizeof(T));
  }
  template <typename T>
    requires std::is_trivially_copyable_v<T>
  void putVector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    append(s.data(), s.size());
  }
  void putVec3(const geom::Vec3& v) { put(v.x()), put(v.y()), put(v.z()); }
  void putQuat(const geom::Quat& q) { put(q.w()), put(q.x()), put(q.y()), put(q.z()); }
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

// Reads what a BinaryWriter wrote; every accessor throws InputError(file, 0, ...) naming what was being
// read when the payload ends early or a count is implausible.
class BinaryReader {
 public:
  BinaryReader(std::vector<unsigned char> bytes, std::string file) : bytes_(std::move(bytes)), file_(std::move(file)) {}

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
  geom::Vec3 getVec3(const char* what);
  geom::Quat getQuat(const char* what);
  bool atEnd() const { return pos_ == bytes_.size(); }
  [[noreturn]] void fail(const char* what, const std::string& why) const;

 private:
  void need(size_t n, const char* what) const;
  std::vector<unsigned char> bytes_;
  std::string file_;
  size_t pos_ = 0;
};

// Writes magic + version + payload + CRC atomically (temporary name, then rename).
void writeContainer(const std::string& path, const std::string& magic, std::uint32_t version,
                    const BinaryWriter& payload);

// Reads and checks a container: wrong magic ("not a ... file"), another version ("written by format
// version N, this build reads M"), truncation or a CRC mismatch ("corrupted") are InputErrors.
BinaryReader readContainer(const std::string& path, const std::string& magic, std::uint32_t version);

}  // namespace ballast::io
