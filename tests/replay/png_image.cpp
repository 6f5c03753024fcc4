#include "png_image.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fullback/replay/column_codec.h>

namespace fullback::replay::test {
namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

bool read_png(const std::string& path, PngImage& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::uint8_t kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (d.size() < 8 || std::memcmp(d.data(), kSig, 8) != 0) {
    error = path + ": not a PNG file";
    return false;
  }
  int depth = 0, type = 0, interlace = 0;
  std::vector<std::uint8_t> idat;
  for (std::size_t p = 8; p + 8 <= d.size();) {
    const std::uint32_t len = be32(&d[p]);
    const std::string tag(reinterpret_cast<const char*>(&d[p + 4]), 4);
    if (p + 12 + len > d.size()) break;
    const std::uint8_t* body = &d[p + 8];
    if (tag == "IHDR") {
      out.width = static_cast<int>(be32(body));
      out.height = static_cast<int>(be32(body + 4));
      depth = body[8];
      type = body[9];
      interlace = body[12];
    } else if (tag == "IDAT") {
      idat.insert(idat.end(), body, body + len);
    }
    p += 12 + len;
  }
  const int channels = type == 2 ? 3 : type == 6 ? 4 : 0;
  if (depth != 8 || channels == 0 || interlace != 0 || out.width <= 0 || out.height <= 0) {
    error = path + ": unsupported PNG (depth " + std::to_string(depth) + ", colour type " + std::to_string(type) + ")";
    return false;
  }
  std::vector<std::uint8_t> raw;
  if (!inflate_bytes(idat, raw)) {
    error = path + ": corrupt image data";
    return false;
  }
  const std::size_t stride = static_cast<std::size_t>(out.width) * static_cast<std::size_t>(channels);
  if (raw.size() < (stride + 1) * static_cast<std::size_t>(out.height)) {
    error = path + ": image data too short";
    return false;
  }
  std::vector<std::uint8_t> prev(stride, 0), line(stride);
  out.rgb.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3, 0);
  for (int y = 0; y < out.height; ++y) {
    const std::uint8_t* src = &raw[static_cast<std::size_t>(y) * (stride + 1)];
    const int filter = src[0];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? line[i - static_cast<std::size_t>(channels)] : 0;
      const int b = prev[i];
      const int c = i >= static_cast<std::size_t>(channels) ? prev[i - static_cast<std::size_t>(channels)] : 0;
      int v = src[i + 1];
      switch (filter) {
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) / 2; break;
        case 4: v += paeth(a, b, c); break;
        default: break;
      }
      line[i] = static_cast<std::uint8_t>(v);
    }
    for (int x = 0; x < out.width; ++x)
      for (int k = 0; k < 3; ++k)
        out.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)) * 3 +
                static_cast<std::size_t>(k)] = line[static_cast<std::size_t>(x * channels + k)];
    prev.swap(line);
  }
  return true;
}

}  // namespace fullback::replay::test
