#include "engine/report/image.h"

#include <png.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"

namespace {

// Reads an 8-bit RGB PNG back with libpng (test-only reader).
fclass::RgbImage readPng(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f != nullptr);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_read_info(png, info);
  const int w = static_cast<int>(png_get_image_width(png, info));
  const int h = static_cast<int>(png_get_image_height(png, info));
  REQUIRE(png_get_color_type(png, info) == PNG_COLOR_TYPE_RGB);
  REQUIRE(png_get_bit_depth(png, info) == 8);
  fclass::RgbImage img(w, h);
  for (int y = 0; y < h; ++y)
    png_read_row(png, img.rgb.data() + static_cast<size_t>(y) * w * 3, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return img;
}

}  // namespace

TEST_CASE("an image starts filled with its background and clips writes") {
  fclass::RgbImage img(4, 3, {10, 20, 30});
  REQUIRE(img.rgb.size() == 36);
  CHECK(img.at(3, 2).g == 20);
  img.set(1, 2, 200, 100, 50);
  CHECK(img.at(1, 2).r == 200);
  CHECK(img.rgb[3 * (2 * 4 + 1) + 2] == 50);
  img.set(-1, 0, 1, 1, 1);  // ignored
  img.set(4, 0, 1, 1, 1);   // ignored
  CHECK(img.at(0, 0).r == 10);
  CHECK_THROWS_AS(img.at(4, 0), std::out_of_range);
  CHECK_THROWS_AS(fclass::RgbImage(-1, 2), std::invalid_argument);
}

TEST_CASE("fillRect and blit are clipped to the image") {
  fclass::RgbImage img(5, 5);
  img.fillRect(3, 3, 10, 10, {255, 0, 0});
  CHECK(img.at(4, 4).r == 255);
  CHECK(img.at(2, 2).r == 0);
  fclass::RgbImage small(2, 2, {0, 9, 0});
  img.blit(small, -1, -1);
  CHECK(img.at(0, 0).g == 9);
  CHECK(img.at(1, 1).g == 0);
}

TEST_CASE("drawText renders glyph pixels at the requested scale") {
  fclass::RgbImage img(20, 20);
  const fclass::Rgb white{255, 255, 255};
  // 'I' is .###. / ..#.. x5 / .###. ; at scale 2 its top bar covers x = 2..7, y = 0..1.
  img.drawText(0, 0, "I", white, 2);
  CHECK(img.at(2, 0).r == 255);
  CHECK(img.at(7, 1).r == 255);
  CHECK(img.at(0, 0).r == 0);
  CHECK(img.at(8, 0).r == 0);
  CHECK(img.at(4, 6).r == 255);  // stem, row 3
  CHECK(img.at(2, 6).r == 0);
  int lit = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) lit += img.rgb[i] == 255;
  CHECK(lit == 11 * 4);                       // 'I' has 11 font pixels, each 2x2
  CHECK(fclass::textWidth("I", 2) == 5 * 2);  // no gap after the last glyph
  CHECK(fclass::textWidth("ab\nlonger", 1) == 6 * 6 - 1);
  CHECK(fclass::textWidth("") == 0);
}

TEST_CASE("writePng round-trips pixels through libpng") {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_report";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "img.png").string();
  fclass::RgbImage img(7, 5, {1, 2, 3});
  img.set(6, 4, 250, 128, 7);
  img.drawText(0, 0, "x", {9, 9, 9});
  fclass::writePng(img, path);
  const fclass::RgbImage back = readPng(path);
  CHECK(back.width == 7);
  CHECK(back.height == 5);
  CHECK(back.rgb == img.rgb);
}

TEST_CASE("writePng into a missing directory is an input error naming the path") {
  fclass::RgbImage img(2, 2);
  try {
    fclass::writePng(img, "/nonexistent_dir_fclass/x.png");
    FAIL("no exception");
  } catch (const fclass::InputError& e) {
    CHECK(std::string(e.what()).find("/nonexistent_dir_fclass/x.png: cannot create PNG file") !=
          std::string::npos);
  }
}
