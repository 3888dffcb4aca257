#include "engine/report/image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "engine/core/error.h"
#include "engine/report/bitmap_font.h"

namespace fclass {

RgbImage::RgbImage(int w, int h, Rgb background) : width(w), height(h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("RgbImage: negative size " + std::to_string(w) + "x" +
                                std::to_string(h));
  }
  rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = background.r;
    rgb[i + 1] = background.g;
    rgb[i + 2] = background.b;
  }
}

void RgbImage::set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  if (!contains(x, y)) return;
  const size_t i = 3 * (static_cast<size_t>(y) * width + x);
  rgb[i] = r;
  rgb[i + 1] = g;
  rgb[i + 2] = b;
}

Rgb RgbImage::at(int x, int y) const {
  if (!contains(x, y)) {
    throw std::out_of_range("RgbImage::at(" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(width) + "x" + std::to_string(height));
  }
  const size_t i = 3 * (static_cast<size_t>(y) * width + x);
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void RgbImage::fillRect(int x, int y, int w, int h, Rgb c) {
  for (int yy = std::max(0, y); yy < std::min(height, y + h); ++yy) {
    for (int xx = std::max(0, x); xx < std::min(width, x + w); ++xx) set(xx, yy, c);
  }
}

void RgbImage::blit(const RgbImage& src, int x, int y) {
  for (int sy = 0; sy < src.height; ++sy) {
    for (int sx = 0; sx < src.width; ++sx) {
      if (contains(x + sx, y + sy)) set(x + sx, y + sy, src.at(sx, sy));
    }
  }
}

void RgbImage::drawText(int x, int y, const std::string& text, Rgb color, int scale) {
  if (scale < 1) scale = 1;
  int pen_x = x;
  int pen_y = y;
  for (char ch : text) {
    if (ch == '\n') {
      pen_x = x;
      pen_y += 9 * scale;
      continue;
    }
    const auto& rows = glyph(ch);
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int col = 0; col < kGlyphWidth; ++col) {
        if ((rows[row] >> (kGlyphWidth - 1 - col)) & 1) {
          fillRect(pen_x + col * scale, pen_y + row * scale, scale, scale, color);
        }
      }
    }
    pen_x += (kGlyphWidth + 1) * scale;
  }
}

int textWidth(const std::string& text, int scale) {
  if (scale < 1) scale = 1;
  int longest = 0;
  int current = 0;
  for (char ch : text) {
    if (ch == '\n') {
      current = 0;
      continue;
    }
    ++current;
    longest = std::max(longest, current);
  }
  // The last glyph needs no trailing gap.
  return longest == 0 ? 0 : longest * (kGlyphWidth + 1) * scale - scale;
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void writePng(const RgbImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("writePng: image of size " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " with " +
                                std::to_string(image.rgb.size()) + " bytes");
  }
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) throw InputError(path + ": cannot create PNG file: " + std::strerror(errno));

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) throw std::runtime_error("libpng: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: png_create_info_struct failed");
  }
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) {
    rows[y] = const_cast<png_bytep>(image.rgb.data() + static_cast<size_t>(y) * image.width * 3);
  }
  // libpng reports errors by longjmp; nothing with a destructor is created below.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng failed while writing");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) {
    throw InputError(path + ": cannot write PNG file: " + std::strerror(errno));
  }
}

}  // namespace fclass
