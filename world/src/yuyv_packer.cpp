// Cached BT.601 conversion; the packing (Y0 U Y1 V, chroma = rounded mean of the pair)
// mirrors hal::rgbToYuyv so both produce the same bytes (a test checks this).
#include "yuyv_packer.hpp"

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
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height * 2);
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* src = rgb.data() + static_cast<std::size_t>(row) * width * 3;
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(row) * width * 2;
    for (int col = 0; col + 1 < width; col += 2) {
      const hal::Yuv a = yuv(src[3 * col], src[3 * col + 1], src[3 * col + 2]);
      const hal::Yuv b = yuv(src[3 * col + 3], src[3 * col + 4], src[3 * col + 5]);
      dst[2 * col + 0] = a.y;
      dst[2 * col + 1] = static_cast<std::uint8_t>((a.u + b.u + 1) / 2);
      dst[2 * col + 2] = b.y;
      dst[2 * col + 3] = static_cast<std::uint8_t>((a.v + b.v + 1) / 2);
    }
  }
  return out;
}

}  // namespace turf::world::detail
