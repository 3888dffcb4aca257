// The built-in 5×7 bitmap font used to label images (printable ASCII only).
#pragma once

#include <array>
#include <cstdint>

namespace fclass {

/// Glyph width and height in font pixels.
inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

/// The 7 rows of character `c`, top row first; in each row bit 4 is the leftmost
/// column and bit 0 the rightmost. Characters outside ' '..'~' give the glyph of '?'.
const std::array<std::uint8_t, kGlyphHeight>& glyph(char c);

}  // namespace fclass
