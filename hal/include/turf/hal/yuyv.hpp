// Colour conversions between RGB and YUYV 4:2:2 (ITU-R BT.601, full range as webcams deliver).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "turf/hal/types.hpp"

namespace turf::hal {

/// One pixel in YUV.
struct Yuv {
  std::uint8_t y, u, v;  ///< luma and chroma, 0..255 (chroma centred on 128)
};

/// Converts one RGB pixel to YUV (BT.601 full range).
Yuv rgbToYuv(std::uint8_t r, std::uint8_t g, std::uint8_t b);

/// Packs an RGB image (3 bytes per pixel, row-major, width even) into YUYV; chroma is the
/// mean of each horizontal pixel pair.
std::vector<std::uint8_t> rgbToYuyv(std::span<const std::uint8_t> rgb, int width, int height);

/// YUV of pixel (col, row) of a well-formed YUYV frame.
Yuv yuvAt(const CameraFrame& frame, int col, int row);

/// Converts a YUYV frame back to RGB (3 bytes per pixel), for saving and viewing.
std::vector<std::uint8_t> yuyvToRgb(const CameraFrame& frame);

}  // namespace turf::hal
