// A small 8-bit RGB raster image with text drawing and PNG output.
//
// Used for contact sheets of generated corpora and for segmentation pictures. Pixel
// (0, 0) is the top-left corner; x grows to the right, y downwards, like the scan grid.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fclass {

/// An sRGB colour, 8 bits per channel.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

/// An RGB image stored row-major, 3 bytes per pixel (`rgb[3 * (y * width + x) + c]`).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes

  RgbImage() = default;
  /// A width × height image filled with `background`. Throws std::invalid_argument
  /// when a dimension is negative.
  RgbImage(int width, int height, Rgb background = {});

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// Sets pixel (x, y); coordinates outside the image are ignored (clipping).
  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b);
  void set(int x, int y, Rgb c) { set(x, y, c.r, c.g, c.b); }
  /// The colour at (x, y), which must be inside the image.
  Rgb at(int x, int y) const;
  /// Fills the rectangle [x, x + w) × [y, y + h), clipped to the image.
  void fillRect(int x, int y, int w, int h, Rgb c);
  /// Copies `src` with its top-left corner at (x, y), clipped to the image.
  void blit(const RgbImage& src, int x, int y);
  /// Draws `text` with the built-in 5×7 font, top-left corner at (x, y); each font pixel
  /// becomes a scale × scale block, a glyph advances 6·scale pixels, '\n' starts a new
  /// line 9·scale pixels lower. Characters outside printable ASCII draw as '?'.
  void drawText(int x, int y, const std::string& text, Rgb color, int scale = 1);
};

/// Width in pixels of `text` drawn by RgbImage::drawText at `scale` (longest line).
int textWidth(const std::string& text, int scale = 1);

/// Writes `image` as an 8-bit RGB PNG. Throws fclass::InputError when the file cannot
/// be created (e.g. missing directory) and std::runtime_error when libpng fails.
void writePng(const RgbImage& image, const std::string& path);

}  // namespace fclass
