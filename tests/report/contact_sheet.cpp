#include "engine/report/contact_sheet.h"

#include <catch2/catch.hpp>

TEST_CASE("a contact sheet lays pictures out in rows with captions") {
  std::vector<fclass::ContactSheetItem> items;
  for (int i = 0; i < 5; ++i) {
    items.push_back({fclass::RgbImage(20, 10, {200, 0, static_cast<std::uint8_t>(i)}),
                     "item" + std::to_string(i) + "\nline2"});
  }
  const fclass::RgbImage sheet = fclass::contactSheet(items, 2, "T");
  // 2 columns of (20 + 6) px plus a 6 px margin; 3 rows of (10 + 6 + 2 * 9) px under a
  // 20 px title, plus the bottom margin.
  CHECK(sheet.width == 6 + 2 * 26);
  CHECK(sheet.height == 20 + 3 * 34 + 6);
  // Picture 3 (row 1, column 1) starts at (6 + 26, 20 + 34).
  CHECK(sheet.at(32, 54).r == 200);
  CHECK(sheet.at(32, 54).b == 3);
  CHECK(sheet.at(31, 54).r == 40);  // background left of it
  // Some caption text was drawn below picture 0.
  int lit = 0;
  for (int y = 20 + 10 + 3; y < 20 + 34; ++y)
    for (int x = 6; x < 26; ++x) lit += sheet.at(x, y).r == 235;
  CHECK(lit > 20);
}
