#include "ballast/io/binary.hpp"

#include "ballast/io/files.hpp"

#include <array>
#include <fstream>
#include <iterator>

namespace ballast::io {

std::uint32_t crc32(const void* data, size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1u ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void BinaryReader::need(size_t n, const char* what) const {
  if (n > bytes_.size() - pos_) fail(what, "the file ends early");
}

void BinaryReader::fail(const char* what, const std::string& why) const {
  throw InputError(file_, 0, std::string("reading ") + what + " at byte " + std::to_string(pos_) + ": " + why);
}

std::string BinaryReader::getString(const char* what) {
  const auto n = get<std::uint64_t>(what);
  need(n, what);
  std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
  pos_ += n;
  return s;
}

geom::Vec3 BinaryReader::getVec3(const char* what) {
  const double x = get<double>(what), y = get<double>(what), z = get<double>(what);
  return {x, y, z};
}

geom::Quat BinaryReader::getQuat(const char* what) {
  const double w = get<double>(what), x = get<double>(what), y = get<double>(what), z = get<double>(what);
  return {w, x, y, z};
}

void writeContainer(const std::string& path, const std::string& magic, std::uint32_t version,
                    const BinaryWriter& payload) {
  const auto& b = payload.bytes();
  const std::uint64_t size = b.size();
  const std::uint32_t crc = crc32(b.data(), b.size());
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(magic.data(), static_cast<std::streamsize>(magic.size()));
    out.write(reinterpret_cast<const char*>(&version), sizeof version);
    out.write(reinterpret_cast<const char*>(&size), sizeof size);
    out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    out.write(reinterpret_cast<const char*>(&crc), sizeof crc);
  });
}

BinaryReader readContainer(const std::string& path, const std::string& magic, std::uint32_t version) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::vector<unsigned char> all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t head = magic.size() + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  if (all.size() < magic.size() || std::memcmp(all.data(), magic.data(), magic.size()) != 0)
    throw InputError(path, 0, "not a " + magic + " file");
  if (all.size() < head) throw InputError(path, 0, "truncated header");
  std::uint32_t v;
  std::memcpy(&v, all.data() + magic.size(), sizeof v);
  if (v != version)
    throw InputError(path, 0, "written by format version " + std::to_string(v) + ", this build reads version " +
                                  std::to_string(version));
  std::uint64_t size;
  std::memcpy(&size, all.data() + magic.size() + sizeof v, sizeof size);
  if (size > all.size() - head || all.size() - head - size != sizeof(std::uint32_t))
    throw InputError(path, 0, "truncated or padded: the header announces " + std::to_string(size) + " payload bytes");
  std::uint32_t crc;
  std::memcpy(&crc, all.data() + head + size, sizeof crc);
  std::vector<unsigned char> payload(all.begin() + static_cast<long>(head), all.begin() + static_cast<long>(head + size));
  if (crc32(payload.data(), payload.size()) != crc) throw InputError(path, 0, "corrupted: checksum mismatch");
  return BinaryReader(std::move(payload), path);
}

}  // namespace ballast::io
