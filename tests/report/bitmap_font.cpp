#include "engine/report/bitmap_font.h"

#include <catch2/catch.hpp>

TEST_CASE("glyphs of the built-in font") {
  // '0'..'9', 'A'..'Z', 'a'..'z' and '_' all have some ink; space has none.
  for (char c : std::string("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_.-")) {
    int ink = 0;
    for (auto row : fclass::glyph(c)) ink += row != 0;
    INFO(c);
    CHECK(ink > 0);
  }
  for (auto row : fclass::glyph(' ')) CHECK(row == 0);
  // Rows use only the low 5 bits.
  for (int c = 32; c < 127; ++c)
    for (auto row : fclass::glyph(static_cast<char>(c))) CHECK(row < 32);
  // Known shape: 'L' is a left column with a full bottom bar.
  const auto& l = fclass::glyph('L');
  CHECK(l[0] == 0x10);
  CHECK(l[6] == 0x1F);
  // Unknown characters fall back to '?'.
  CHECK(fclass::glyph('\x01') == fclass::glyph('?'));
  CHECK(fclass::glyph('\x7f') == fclass::glyph('?'));
}

TEST_CASE("distinct characters have distinct glyphs") {
  for (int a = 33; a < 127; ++a)
    for (int b = a + 1; b < 127; ++b) {
      INFO(static_cast<char>(a) << " vs " << static_cast<char>(b));
      CHECK(fclass::glyph(static_cast<char>(a)) != fclass::glyph(static_cast<char>(b)));
    }
}
