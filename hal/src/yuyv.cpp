// BT.601 full-range RGB <-> YUV, the JFIF convention most USB cameras use.
#include "turf/hal/yuyv.hpp"

#include <algorithm>
#include <cmath>

namespace turf::hal {
namespace {

std::uint8_t clampByte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

Yuv rgbToYuv(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const double y = 0.299 * r + 0.587 * g + 0.114 * b;
  const double u = 128.0 - 0.168736 * r - 0.331264 * g + 0.5 * b;
  const double v = 128.0 + 0.5 * r - 0.418688 * g - 0.081312 * b;
  return {clampByte(y), clampByte(u), clampByte(v)};
}

std::vector<std::uint8_t> rgbToYuyv(std::span<const std::uint8_t> rgb, int width, int height) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height * 2);
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* src = rgb.data() + static_cast<std::size_t>(row) * width * 3;
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(row) * width * 2;
    for (int col = 0; col + 1 < width; col += 2) {
      const Yuv a = rgbToYuv(src[3 * col], src[3 * col + 1], src[3 * col + 2]);
      const Yuv b = rgbToYuv(src[3 * col + 3], src[3 * col + 4], src[3 * col + 5]);
      dst[2 * col + 0] = a.y;
      dst[2 * col + 1] = static_cast<std::uint8_t>((a.u + b.u + 1) / 2);
      dst[2 * col + 2] = b.y;
      dst[2 * col + 3] = static_cast<std::uint8_t>((a.v + b.v + 1) / 2);
    }
  }
  return out;
}

Yuv yuvAt(const CameraFrame& frame, int col, int row) {
  const std::uint8_t* pair =
      frame.yuyv.data() + static_cast<std::size_t>(row) * frame.strideBytes() + (col & ~1) * 2;
  return {pair[(col & 1) ? 2 : 0], pair[1], pair[3]};
}

std::vector<std::uint8_t> yuyvToRgb(const CameraFrame& frame) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(frame.width) * frame.height * 3);
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const Yuv p = yuvAt(frame, col, row);
      const double u = p.u - 128.0;
      const double v = p.v - 128.0;
      std::uint8_t* dst = rgb.data() + (static_cast<std::size_t>(row) * frame.width + col) * 3;
      dst[0] = clampByte(p.y + 1.402 * v);
      dst[1] = clampByte(p.y - 0.344136 * u - 0.714136 * v);
      dst[2] = clampByte(p.y + 1.772 * u);
    }
  }
  return rgb;
}

}  // namespace turf::hal
