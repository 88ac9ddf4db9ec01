// Cached BT.601 conversion; the packing (Y0 U Y1 V, chroma = rounded mean of the pair)
// mirrors hal::rgbToYuyv so both produce the same bytes (a test checks this). A run of equal
// pixels, and a pixel pair equal to the pair before, is converted once.
#include "yuyv_packer.hpp"

#include <bit>
#include <cstring>

namespace turf::world::detail {
namespace {

static_assert(std::endian::native == std::endian::little,
              "RGBA pixels are read as 32-bit words with R in the low byte");

/// RGB of a 3-byte pixel as R | G << 8 | B << 16.
std::uint32_t rgbOf3(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16);
}

/// RGB of a 4-byte RGBA pixel as R | G << 8 | B << 16: one 32-bit load, the alpha masked off
/// (byte loads and shifts dominated the packer's time).
std::uint32_t rgbOf4(const std::uint8_t* p) {
  std::uint32_t word = 0;
  std::memcpy(&word, p, 4);
  return word & 0xffffffu;
}

}  // namespace

hal::Yuv YuyvPacker::yuv(std::uint32_t rgb) {
  const std::uint32_t key = (rgb << 1) | 1u;
  Entry& e = cache_[(rgb * 2654435761u) >> (32 - kBits)];
  if (e.key != key) {
    e.key = key;
    e.value = hal::rgbToYuv(static_cast<std::uint8_t>(rgb), static_cast<std::uint8_t>(rgb >> 8),
                            static_cast<std::uint8_t>(rgb >> 16));
  }
  return e.value;
}

template <class RgbAt>
std::vector<std::uint8_t> YuyvPacker::packWith(RgbAt rgb_at, int width, int height) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height * 2);
  // flat regions repeat the pixel before: reuse its conversion without touching the cache
  std::uint32_t last_rgb = 0xffffffffu;  // no RGB value: the first pixel converts
  hal::Yuv last{0, 0, 0};
  const auto convert = [&](std::uint32_t rgb) {
    if (rgb != last_rgb) {
      last_rgb = rgb;
      last = yuv(rgb);
    }
    return last;
  };
  // and a pixel pair equal to the pair before gives the same four bytes
  std::uint64_t last_pair = ~std::uint64_t{0};
  std::uint8_t last_bytes[4] = {0, 0, 0, 0};
  for (int row = 0; row < height; ++row) {
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(row) * width * 2;
    for (int col = 0; col + 1 < width; col += 2) {
      const std::uint32_t a_rgb = rgb_at(row, col);
      const std::uint32_t b_rgb = rgb_at(row, col + 1);
      const std::uint64_t pair = (std::uint64_t{a_rgb} << 32) | b_rgb;
      if (pair != last_pair) {
        last_pair = pair;
        const hal::Yuv a = convert(a_rgb);
        const hal::Yuv b = convert(b_rgb);
        last_bytes[0] = a.y;
        last_bytes[1] = static_cast<std::uint8_t>((a.u + b.u + 1) / 2);
        last_bytes[2] = b.y;
        last_bytes[3] = static_cast<std::uint8_t>((a.v + b.v + 1) / 2);
      }
      std::memcpy(dst + 2 * col, last_bytes, 4);
    }
  }
  return out;
}

std::vector<std::uint8_t> YuyvPacker::pack(std::span<const std::uint8_t> rgb, int width,
                                           int height) {
  const std::uint8_t* data = rgb.data();
  return packWith(
      [=](int row, int col) {
        return rgbOf3(data + (static_cast<std::size_t>(row) * width + col) * 3);
      },
      width, height);
}

std::vector<std::uint8_t> YuyvPacker::packRgbaBottomUp(const std::uint8_t* rgba, int width,
                                                       int height) {
  return packWith(
      [=](int row, int col) {
        return rgbOf4(rgba + (static_cast<std::size_t>(height - 1 - row) * width + col) * 4);
      },
      width, height);
}

std::vector<std::uint8_t> YuyvPacker::packRgbaBottomUpRemapped(const std::uint8_t* rgba,
                                                               const std::uint32_t* source,
                                                               int width, int height) {
  return packWith(
      [=](int row, int col) {
        const std::size_t out = static_cast<std::size_t>(height - 1 - row) * width + col;
        return rgbOf4(rgba + 4 * std::size_t{source[out]});
      },
      width, height);
}

}  // namespace turf::world::detail
