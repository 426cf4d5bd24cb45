// A PNG reader for the tests, written against the PNG specification independently of the encoder: it
// checks the signature, every chunk's length and CRC-32, IHDR, the zlib stream and the filter bytes,
// and undoes all five filter types, so any valid 8-bit RGB PNG decodes.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace ballast::test {

struct DecodedPng {
  std::string error;  // empty when the file is valid
  std::uint32_t width = 0, height = 0;
  int bitDepth = 0, colourType = 0, compression = -1, filter = -1, interlace = -1;
  std::vector<std::string> chunks;          // chunk types in file order
  std::vector<std::uint8_t> filterBytes;    // one per row
  std::vector<std::uint8_t> rgb;            // 3 bytes per pixel, rows top to bottom

  struct Pixel {
    int r, g, b;
    bool operator==(const Pixel&) const = default;
  };
  Pixel at(std::uint32_t x, std::uint32_t y) const {
    const size_t i = 3 * (static_cast<size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

inline std::uint32_t bigEndian(const std::string& s, size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

inline DecodedPng decodePng(const std::string& file) {
  DecodedPng png;
  auto fail = [&](const std::string& why) {
    png.error = why;
    return png;
  };
  if (file.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) return fail("bad signature");
  std::string idat;
  size_t at = 8;
  while (at < file.size()) {
    if (at + 12 > file.size()) return fail("truncated chunk header");
    const std::uint32_t len = bigEndian(file, at);
    if (at + 12 + len > file.size()) return fail("chunk runs past the end");
    const std::string type = file.substr(at + 4, 4), data = file.substr(at + 8, len);
    const auto* p = reinterpret_cast<const Bytef*>(file.data() + at + 4);
    if (crc32(crc32(0L, Z_NULL, 0), p, len + 4) != bigEndian(file, at + 8 + len)) return fail("bad CRC in " + type);
    png.chunks.push_back(type);
    if (type == "IHDR") {
      if (len != 13) return fail("IHDR length");
      png.width = bigEndian(data, 0), png.height = bigEndian(data, 4);
      png.bitDepth = std::uint8_t(data[8]), png.colourType = std::uint8_t(data[9]);
      png.compression = std::uint8_t(data[10]), png.filter = std::uint8_t(data[11]), png.interlace = std::uint8_t(data[12]);
    } else if (type == "IDAT") {
      idat += data;
    } else if (type == "IEND") {
      if (len != 0) return fail("IEND not empty");
      if (at + 12 != file.size()) return fail("bytes after IEND");
    }
    at += 12 + len;
  }
  if (png.chunks.empty() || png.chunks.front() != "IHDR") return fail("IHDR not first");
  if (png.chunks.back() != "IEND") return fail("IEND not last");
  if (png.bitDepth != 8 || png.colourType != 2 || png.compression != 0 || png.filter != 0 || png.interlace != 0)
    return fail("not 8-bit RGB without interlace");
  const size_t stride = 3 * static_cast<size_t>(png.width);
  const size_t expected = png.height * (stride + 1);
  std::vector<std::uint8_t> raw(expected + 1);
  uLongf rawLen = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &rawLen, reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())) != Z_OK)
    return fail("zlib stream does not inflate");
  if (rawLen != expected) return fail("inflated to " + std::to_string(rawLen) + " bytes, expected " + std::to_string(expected));
  png.rgb.assign(stride * png.height, 0);
  for (size_t y = 0; y < png.height; ++y) {
    const std::uint8_t f = raw[y * (stride + 1)];
    png.filterBytes.push_back(f);
    if (f > 4) return fail("filter type " + std::to_string(f) + " in row " + std::to_string(y));
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= 3 ? png.rgb[y * stride + i - 3] : 0;         // left
      const int b = y > 0 ? png.rgb[(y - 1) * stride + i] : 0;        // up
      const int c = i >= 3 && y > 0 ? png.rgb[(y - 1) * stride + i - 3] : 0;  // up-left
      int pred = 0;
      if (f == 1) pred = a;
      else if (f == 2) pred = b;
      else if (f == 3) pred = (a + b) / 2;
      else if (f == 4) {
        const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      png.rgb[y * stride + i] = static_cast<std::uint8_t>(raw[y * (stride + 1) + 1 + i] + pred);
    }
  }
  return png;
}

}  // namespace ballast::test
