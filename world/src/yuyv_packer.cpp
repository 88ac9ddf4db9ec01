// Cached BT.601 conversion; the packing (Y0 U Y1 V, chroma = rounded mean of the pair)
// mirrors hal::rgbToYuyv so both produce the same bytes (a test checks this). A run of equal
// pixels is converted once.
#include "yuyv_packer.hpp"

#include <cstring>

namespace turf::world::detail {

hal::Yuv YuyvPacker::yuv(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const std::uint32_t rgb = (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b;
  const std::uint32_t key = (rgb << 1) | 1u;
  Entry& e = cache_[(rgb * 2654435761u) >> (32 - kBits)];
  if (e.key != key) {
    e.key = key;
    e.value = hal::rgbToYuv(r, g, b);
  }
  return e.value;
}

std::vector<std::uint8_t> YuyvPacker::pack(std::span<const std::uint8_t> rgb, int width,
                                           int height) {
  return packRows(rgb.data(), static_cast<std::ptrdiff_t>(width) * 3, 3, width, height);
}

std::vector<std::uint8_t> YuyvPacker::packRgbaBottomUp(const std::uint8_t* rgba, int width,
                                                       int height) {
  const std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(width) * 4;
  return packRows(rgba + (height - 1) * stride, -stride, 4, width, height);
}

template <class PixelAt>
std::vector<std::uint8_t> YuyvPacker::packWith(PixelAt pixel_at, int pixel_bytes, int width,
                                               int height) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height * 2);
  // flat regions repeat the pixel before: reuse its conversion without touching the cache
  std::uint32_t last_rgb = 0xffffffffu;
  hal::Yuv last{0, 0, 0};
  const auto convert = [&](const std::uint8_t* p) {
    const std::uint32_t key = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
    if (key != last_rgb) {
      last_rgb = key;
      last = yuv(p[0], p[1], p[2]);
    }
    return last;
  };
  // and a pixel pair equal to the pair before gives the same four bytes
  std::uint64_t last_pair = ~std::uint64_t{0};
  std::uint8_t last_bytes[4] = {0, 0, 0, 0};
  for (int row = 0; row < height; ++row) {
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(row) * width * 2;
    for (int col = 0; col + 1 < width; col += 2) {
      const std::uint8_t* a_px = pixel_at(row, col);
      const std::uint8_t* b_px = pixel_at(row, col + 1);
      const std::uint64_t pair = (std::uint64_t{a_px[0]} << 40) | (std::uint64_t{a_px[1]} << 32) |
                                 (std::uint64_t{a_px[2]} << 24) | (std::uint64_t{b_px[0]} << 16) |
                                 (std::uint64_t{b_px[1]} << 8) | b_px[2];
      if (pair != last_pair) {
        last_pair = pair;
        const hal::Yuv a = convert(a_px);
        const hal::Yuv b = convert(b_px);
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

std::vector<std::uint8_t> YuyvPacker::packRows(const std::uint8_t* first_row,
                                               std::ptrdiff_t row_step, int pixel_bytes, int width,
                                               int height) {
  return packWith([=](int row, int col) { return first_row + row * row_step + pixel_bytes * col; },
                  pixel_bytes, width, height);
}

std::vector<std::uint8_t> YuyvPacker::packRgbaBottomUpRemapped(const std::uint8_t* rgba,
                                                               const std::uint32_t* source,
                                                               int width, int height) {
  return packWith(
      [=](int row, int col) {
        const std::size_t out = static_cast<std::size_t>(height - 1 - row) * width + col;
        return rgba + 4 * std::size_t{source[out]};
      },
      4, width, height);
}

}  // namespace turf::world::detail
