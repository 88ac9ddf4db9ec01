// Fast RGB -> YUYV packing for rendered frames, bit-identical to hal::rgbToYuyv. Idea: a
// rendered image has few distinct colours (flat carpet, lines, posts), so each pixel's YUV
// comes from a small direct-mapped cache in front of hal::rgbToYuv (the colour authority);
// chroma of a pixel pair is averaged exactly as hal::rgbToYuyv does.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "turf/hal/yuyv.hpp"

namespace turf::world::detail {

/// RGB -> YUYV converter with a colour cache. Not thread-safe; results never depend on the
/// cache state.
class YuyvPacker {
 public:
  /// Packs an RGB image (3 bytes per pixel, width even) into YUYV (2 bytes per pixel).
  std::vector<std::uint8_t> pack(std::span<const std::uint8_t> rgb, int width, int height);
  /// Packs an RGBA image stored bottom row first (as GL reads it back; width even) into YUYV,
  /// top row first: the same bytes as pack() of the flipped RGB image.
  std::vector<std::uint8_t> packRgbaBottomUp(const std::uint8_t* rgba, int width, int height);
  /// Packs the image whose bottom-up pixel p is pixel source[p] of the bottom-up RGBA `rgba`
  /// (a lens remap), top row first: the same bytes as packRgbaBottomUp of the remapped image.
  std::vector<std::uint8_t> packRgbaBottomUpRemapped(const std::uint8_t* rgba,
                                                     const std::uint32_t* source, int width,
                                                     int height);

 private:
  hal::Yuv yuv(std::uint32_t rgb);  // rgb = R | G << 8 | B << 16
  template <class RgbAt>
  std::vector<std::uint8_t> packWith(RgbAt rgb_at, int width, int height);

  struct Entry {
    std::uint32_t key = 0;  ///< (rgb << 1) | 1 (rgb = R | G << 8 | B << 16); 0 = empty
    hal::Yuv value{0, 0, 0};
  };
  static constexpr int kBits = 12;
  std::array<Entry, 1 << kBits> cache_{};
};

}  // namespace turf::world::detail
