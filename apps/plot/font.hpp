// A 5x9 bitmap font of printable ASCII (32..126) drawn for this project: capitals and digits 7 rows tall
// above the baseline, lowercase x-height 5, descenders 2 rows below. Advance 6 columns (one of spacing).
#pragma once

#include <array>
#include <cstddef>

namespace ballast::apps::plot::font {

inline constexpr int kColumns = 5;   // glyph width
inline constexpr int kRows = 9;      // glyph height, descenders included
inline constexpr int kAscent = 7;    // rows above the baseline
inline constexpr int kAdvance = 6;   // horizontal step from one glyph to the next

using Glyph = std::array<const char*, kRows>;  // rows top to bottom, each kColumns of '#' (ink) or '.'

// The glyph of c; characters outside 32..126 get the glyph of '?'.
const Glyph& glyph(char c);

inline bool ink(char c, int column, int row) { return glyph(c)[static_cast<std::size_t>(row)][column] == '#'; }

}  // namespace ballast::apps::plot::font
