#pragma once
// A minimal PNG reader for the browser test's screenshots: 8-bit RGB or RGBA, not interlaced
// (what Chromium writes). Pixels come back as RGB.
#include <cstdint>
#include <string>
#include <vector>

namespace fullback::replay::test {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3
  Rgb at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return {};
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Reads a PNG file; false with `error` when it is not one this reader handles.
bool read_png(const std::string& path, PngImage& out, std::string& error);

}  // namespace fullback::replay::test
