// Head-camera realism: see camera_effects.hpp for the order of the steps and their models.
#include "camera_effects.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "turf/hal/lens.hpp"
#include "turf/world/world_params.hpp"
#include "yuyv_packer.hpp"

namespace turf::world::detail {
namespace {

constexpr int kNoiseBits = 18;
constexpr std::uint32_t kNoiseMask = (1u << kNoiseBits) - 1u;
constexpr int kMaxBlurRadius_px = 15;
constexpr int kBlurBlockRows = 8;  // rows per block of the row blur

// The per-byte passes are compiled three times, for x86-64-v4 (AVX-512), for AVX2 and for the
// baseline x86-64, and the loader picks the one the CPU runs (GCC function multi-versioning);
// all give the same bytes (integer arithmetic only).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TURF_PIXEL_LOOP __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define TURF_PIXEL_LOOP
#endif

/// YUYV bytes: out = clamp(c + (in - c) * gain / 256 + noise), c = 0 for Y (even bytes) and
/// 128 for U, V (odd bytes), gain = 256 - darkening <= 256, over n bytes. Written as
/// (in * gain) / 256 + bias + noise with bias = c - c * gain / 256 from a table (0 for Y), so
/// every term fits 16 bits and no lane depends on its parity (the vectoriser then uses 16-bit
/// lanes without shuffles); both tables are bytes, to stream as little memory as possible.
TURF_PIXEL_LOOP void scaleAndAdd(std::uint8_t* p, const std::uint8_t* darkening,
                                 const std::uint8_t* bias, const std::int8_t* noise,
                                 std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint16_t gain = static_cast<std::uint16_t>(256u - darkening[i]);
    const std::uint16_t scaled = static_cast<std::uint16_t>(p[i] * gain + 128u) >> 8;
    const std::int16_t v = static_cast<std::int16_t>(scaled + bias[i] + noise[i]);
    p[i] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
  }
}

/// A YUYV byte pair read in place as one little-endian 16-bit word (Y in the low byte, the
/// chroma in the high byte); may_alias lets it view the frame's bytes.
using YuyvWord [[gnu::may_alias]] = std::uint16_t;
static_assert(std::endian::native == std::endian::little,
              "the row blur reads YUYV as 16-bit words with Y in the low byte");

/// y[u] = the low byte of words[u] for u < n: the Y of a YUYV row.
TURF_PIXEL_LOOP void lowBytes(std::uint16_t* y, const YuyvWord* words, std::size_t n) {
  for (std::size_t u = 0; u < n; ++u) y[u] = words[u] & 0xffu;
}

/// out[u] = a[u] + b[u] for u < n (the sums of two boxes side by side: one box twice as wide).
TURF_PIXEL_LOOP void addBoxes(std::uint16_t* out, const std::uint16_t* a, const std::uint16_t* b,
                              std::size_t n) {
  for (std::size_t u = 0; u < n; ++u) out[u] = static_cast<std::uint16_t>(a[u] + b[u]);
}

/// sum[u] += box[u] for u < n.
TURF_PIXEL_LOOP void addInto(std::uint16_t* sum, const std::uint16_t* box, std::size_t n) {
  for (std::size_t u = 0; u < n; ++u) sum[u] = static_cast<std::uint16_t>(sum[u] + box[u]);
}

/// The low byte of words[u] becomes round(sum[u] / n) for a box of n pixels, via a Q16
/// reciprocal; the high byte (the chroma) is kept.
TURF_PIXEL_LOOP void replaceLowBytes(YuyvWord* words, const std::uint16_t* sum,
                                     std::uint32_t inv_q16, std::size_t n) {
  for (std::size_t u = 0; u < n; ++u)
    words[u] =
        static_cast<std::uint16_t>((words[u] & 0xff00u) | ((sum[u] * inv_q16 + 32768u) >> 16));
}

/// sum[b] += add[b] - sub[b] over n bytes.
TURF_PIXEL_LOOP void slideSums(int* sum, const std::uint8_t* add, const std::uint8_t* sub,
                               std::size_t n) {
  for (std::size_t b = 0; b < n; ++b) sum[b] += add[b] - sub[b];
}

/// out[b] = round(sum[b] / n) for a box of n rows, via a Q16 reciprocal.
TURF_PIXEL_LOOP void averageSums(std::uint8_t* out, const int* sum, int inv_q16, std::size_t n) {
  for (std::size_t b = 0; b < n; ++b)
    out[b] = static_cast<std::uint8_t>((sum[b] * inv_q16 + 32768) >> 16);
}

}  // namespace

CameraEffects::CameraEffects(const CameraRealismSpec& spec, const hal::CameraSpec& camera,
                             std::uint64_t seed)
    : spec_(spec), width_(camera.width), height_(camera.height), rng_(seed) {
  checkRanges(spec_);
  image_k_ = camera.intrinsics;
  image_k_.k1 = spec_.distortion_k1;
  image_k_.k2 = spec_.distortion_k2;
  render_k_ = camera.intrinsics;
  std::normal_distribution<double> normal(0.0, 1.0);
  log_gain_episode_ = spec_.exposure_std * normal(rng_);
  red_gain_ = std::clamp(1.0 + spec_.white_balance_std * normal(rng_), 0.5, 1.5);
  blue_gain_ = std::clamp(1.0 + spec_.white_balance_std * normal(rng_), 0.5, 1.5);
  drift_ = spec_.exposure_drift_std * normal(rng_);  // the wander's stationary distribution
  buildRemap();
  buildVignette();
  buildNoise(rng_);
  if (spec_.motion_blur_exposure_s > 0.0) {  // the blur's scratch, kept across frames
    const std::size_t w = static_cast<std::size_t>(width_);
    const std::size_t block = kBlurBlockRows * (w + 2 * kMaxBlurRadius_px);
    box_levels_.assign(5 * block, 0);  // boxes 1 .. 16 wide
    box_sum_.assign(block, 0);
    kept_rows_.assign(static_cast<std::size_t>(2 * kMaxBlurRadius_px + 2) * w * 2, 0);
    column_sums_.assign(w * 2, 0);
  }
}

void CameraEffects::buildRemap() {
  if (!hal::distorted(image_k_)) return;
  // Scale s >= 1 such that every output pixel's pinhole point lies inside a render made with
  // focal lengths f / s (barrel distortion pulls the corners' rays from outside the pinhole view).
  const double half_w = image_k_.cx_px + 0.5, half_h = image_k_.cy_px + 0.5;
  double s = 1.0;
  const auto widen = [&](double u, double v) {
    const Eigen::Vector2d p = hal::undistortPixel(image_k_, u, v);
    s = std::max(
        {s, std::abs(p.x() - image_k_.cx_px) / half_w, std::abs(p.y() - image_k_.cy_px) / half_h});
  };
  for (int u = 0; u < width_; ++u) {
    widen(u, 0);
    widen(u, height_ - 1);
  }
  for (int v = 0; v < height_; ++v) {
    widen(0, v);
    widen(width_ - 1, v);
  }
  render_k_.fx_px = image_k_.fx_px / s;
  render_k_.fy_px = image_k_.fy_px / s;
  remap_.resize(static_cast<std::size_t>(width_) * height_);
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) {
      const Eigen::Vector2d p = hal::undistortPixel(image_k_, u, v);
      const int ur =
          std::clamp(static_cast<int>(std::lround(image_k_.cx_px + (p.x() - image_k_.cx_px) / s)),
                     0, width_ - 1);
      const int vr =
          std::clamp(static_cast<int>(std::lround(image_k_.cy_px + (p.y() - image_k_.cy_px) / s)),
                     0, height_ - 1);
      remap_[static_cast<std::size_t>(height_ - 1 - v) * width_ + u] =
          static_cast<std::uint32_t>((height_ - 1 - vr) * width_ + ur);
    }
  }
}

void CameraEffects::buildVignette() {
  const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 2;
  darkening_.assign(bytes, 0);
  bias_.assign(bytes, 0);
  if (spec_.vignetting == 0.0) return;
  // the schema caps vignetting at 0.6: the gain stays above 100 / 256, its darkening a byte
  const double corner2 = image_k_.cx_px * image_k_.cx_px + image_k_.cy_px * image_k_.cy_px;
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; u += 2) {
      const auto gain = [&](double uc) {
        const double du = uc - image_k_.cx_px, dv = v - image_k_.cy_px;
        const double f = 1.0 - spec_.vignetting * (du * du + dv * dv) / corner2;
        return static_cast<int>(std::lround(256.0 * std::max(f, 0.0)));
      };
      const std::size_t i = (static_cast<std::size_t>(v) * width_ + u) * 2;
      const int gains[4] = {gain(u), gain(u + 0.5), gain(u + 1), gain(u + 0.5)};  // Y0 U Y1 V
      for (int k = 0; k < 4; ++k) {
        darkening_[i + k] = static_cast<std::uint8_t>(std::clamp(256 - gains[k], 0, 255));
        const int g = 256 - darkening_[i + k];
        bias_[i + k] = static_cast<std::uint8_t>((k % 2 == 1) ? 128 - (g >> 1) : 0);
      }
    }
  }
}

void CameraEffects::buildNoise(std::mt19937_64& rng) {
  // a frame reads noise_[offset, offset + frame bytes) with offset < 2^18: no wrap-around
  noise_.assign((std::size_t{1} << kNoiseBits) + static_cast<std::size_t>(width_) * height_ * 2, 0);
  if (spec_.noise_std == 0.0) return;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t i = 0; i < noise_.size(); ++i) {
    const double sigma = (i % 2 == 0) ? spec_.noise_std : 0.5 * spec_.noise_std;  // Y : U, V
    noise_[i] = static_cast<std::int8_t>(std::clamp(std::lround(sigma * normal(rng)), -127L, 127L));
  }
}

std::array<std::uint16_t, 3> CameraEffects::currentGains() const {
  const double g = std::exp(log_gain_episode_ + drift_);
  const auto q8 = [](double gain) {
    return static_cast<std::uint16_t>(std::clamp(std::lround(256.0 * gain), 0L, 65535L));
  };
  return {q8(g * red_gain_), q8(g), q8(g * blue_gain_)};
}

std::array<std::uint16_t, 3> CameraEffects::beginFrame(double time_s) {
  frame_dt_s_ = last_time_s_ < 0.0 ? 0.0 : time_s - last_time_s_;
  last_time_s_ = time_s;
  if (frame_dt_s_ > 0.0 && spec_.exposure_drift_std > 0.0) {
    // Ornstein-Uhlenbeck step: keeps the wander's std dev at exposure_drift_std.
    const double a = std::exp(-frame_dt_s_ / spec_.exposure_drift_period_s);
    std::normal_distribution<double> normal(0.0, 1.0);
    drift_ = a * drift_ + spec_.exposure_drift_std * std::sqrt(1.0 - a * a) * normal(rng_);
  }
  return currentGains();
}

std::vector<std::uint8_t> CameraEffects::pack(const std::uint8_t* rgba, YuyvPacker& packer) const {
  if (remap_.empty()) return packer.packRgbaBottomUp(rgba, width_, height_);
  return packer.packRgbaBottomUpRemapped(rgba, remap_.data(), width_, height_);
}

void CameraEffects::blur(std::vector<std::uint8_t>& yuyv, double shift_u_px, double shift_v_px) {
  const int ru =
      std::min(kMaxBlurRadius_px, static_cast<int>(std::lround(std::abs(shift_u_px) / 2)));
  const int rv =
      std::min(kMaxBlurRadius_px, static_cast<int>(std::lround(std::abs(shift_v_px) / 2)));
  if (ru >= 1) blurRows(yuyv, ru);
  if (rv >= 1) blurColumns(yuyv, rv);
}

void CameraEffects::blurRows(std::vector<std::uint8_t>& yuyv, int ru) {
  // Luminance along each row: the sums of boxes 1, 2, 4, 8, 16 pixels wide (each level the sum
  // of two of the level below, side by side), then the box of n = 2 ru + 1 pixels as the sum of
  // the levels of n's binary digits, placed end to end. Rows go in blocks, each row padded by
  // its ends repeated and the block's rows laid end to end, so every pass is one loop over a
  // contiguous block (values between rows are computed and never used) and a pass reads what
  // the pass before wrote a whole block earlier. Sums of at most 31 bytes fit 16 bits.
  const int n = 2 * ru + 1;
  const std::uint32_t inv_q16 = static_cast<std::uint32_t>((65536 + n / 2) / n);
  int top = 0;  // the widest level used: 2^top <= n
  while ((2 << top) <= n) ++top;
  const std::size_t w = static_cast<std::size_t>(width_);
  const std::size_t stride = w + 2 * kMaxBlurRadius_px;  // a row: pixels -15 .. w - 1 + 15
  const std::size_t block = kBlurBlockRows * stride;
  const auto level = [&](int k) { return box_levels_.data() + k * block; };
  for (int v0 = 0; v0 < height_; v0 += kBlurBlockRows) {
    const int rows = std::min(kBlurBlockRows, height_ - v0);
    const auto words = [&](int r) {
      return reinterpret_cast<YuyvWord*>(yuyv.data() + static_cast<std::size_t>(v0 + r) * w * 2);
    };
    for (int r = 0; r < rows; ++r) {
      std::uint16_t* y = level(0) + r * stride + kMaxBlurRadius_px;
      lowBytes(y, words(r), w);
      for (int k = 1; k <= ru; ++k) {
        y[-k] = y[0];
        y[w - 1 + k] = y[w - 1];
      }
    }
    const std::size_t used = rows * stride;
    for (int k = 1; k <= top; ++k) {  // level k at pixel i: pixels i .. i + 2^k - 1
      const std::size_t half = std::size_t{1} << (k - 1);
      addBoxes(level(k), level(k - 1), level(k - 1) + half, used - half);
    }
    // the box of pixel u: pixels u - ru .. u + ru; n is odd and at least 3, so two levels or more
    const std::size_t first = kMaxBlurRadius_px, count = used - 2 * kMaxBlurRadius_px;
    std::uint16_t* sum = box_sum_.data();
    std::ptrdiff_t start = -ru;
    int terms = 0;
    const std::uint16_t* previous = nullptr;
    for (int k = top; k >= 0; --k) {
      if ((n & (1 << k)) == 0) continue;
      const std::uint16_t* term = level(k) + first + start;
      if (terms == 1) addBoxes(sum + first, previous, term, count);
      if (terms >= 2) addInto(sum + first, term, count);
      previous = term;
      ++terms;
      start += std::ptrdiff_t{1} << k;
    }
    for (int r = 0; r < rows; ++r)
      replaceLowBytes(words(r), sum + r * stride + kMaxBlurRadius_px, inv_q16, w);
  }
}

void CameraEffects::blurColumns(std::vector<std::uint8_t>& yuyv, int rv) {
  // every byte along the columns: running sums of whole rows (vectorised), ends repeated
  const int n = 2 * rv + 1;
  const int inv_q16 = (65536 + n / 2) / n;
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 2;
  // the rows still needed unblurred: a ring of 2 rv + 2 rows (row v is overwritten after its
  // sum is taken, and row v - rv is subtracted later)
  const int ring = 2 * rv + 2;
  const auto keep = [&](int v) {
    std::memcpy(kept_rows_.data() + static_cast<std::size_t>(v % ring) * row_bytes,
                yuyv.data() + static_cast<std::size_t>(v) * row_bytes, row_bytes);
  };
  for (int v = 0; v < std::min(height_, rv + 1); ++v) keep(v);
  const auto rowAt = [&](int v) {
    return kept_rows_.data() +
           static_cast<std::size_t>(std::clamp(v, 0, height_ - 1) % ring) * row_bytes;
  };
  std::fill(column_sums_.begin(), column_sums_.end(), 0);
  for (int k = -rv; k <= rv; ++k) {
    const std::uint8_t* r = rowAt(k);
    for (std::size_t b = 0; b < row_bytes; ++b) column_sums_[b] += r[b];
  }
  for (int v = 0; v < height_; ++v) {
    if (v + rv + 1 < height_) keep(v + rv + 1);
    averageSums(yuyv.data() + v * row_bytes, column_sums_.data(), inv_q16, row_bytes);
    slideSums(column_sums_.data(), rowAt(v + rv + 1), rowAt(v - rv), row_bytes);
  }
}

void CameraEffects::vignetteAndNoise(std::vector<std::uint8_t>& yuyv, std::uint32_t offset) const {
  if (spec_.vignetting == 0.0 && spec_.noise_std == 0.0) return;
  scaleAndAdd(yuyv.data(), darkening_.data(), bias_.data(), noise_.data() + offset, yuyv.size());
}

std::vector<std::uint8_t> CameraEffects::finishFrame(const std::uint8_t* rgba,
                                                     const hal::Pose3& camera_in_world,
                                                     YuyvPacker& packer) {
  std::vector<std::uint8_t> yuyv = pack(rgba, packer);
  if (spec_.motion_blur_exposure_s > 0.0 && frame_dt_s_ > 0.0) {
    // rotation of the camera since the last frame, in the camera frame (x forward, y left, z up)
    const Eigen::AngleAxisd turn(last_camera_.linear().transpose() * camera_in_world.linear());
    const Eigen::Vector3d rot = turn.angle() * turn.axis();
    const double k = spec_.motion_blur_exposure_s / frame_dt_s_;
    blur(yuyv, image_k_.fx_px * rot.z() * k, image_k_.fy_px * rot.y() * k);
  }
  last_camera_ = camera_in_world;
  const std::uint32_t offset = static_cast<std::uint32_t>(rng_() & kNoiseMask) & ~3u;
  vignetteAndNoise(yuyv, offset);
  return yuyv;
}

std::vector<std::uint8_t> CameraEffects::preview(const std::uint8_t* rgba,
                                                 YuyvPacker& packer) const {
  std::vector<std::uint8_t> yuyv = pack(rgba, packer);
  vignetteAndNoise(yuyv, 0);
  return yuyv;
}

std::vector<std::uint8_t> CameraEffects::remap(const std::uint8_t* rgba) const {
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  if (remap_.empty()) return {rgba, rgba + pixels * 4};
  std::vector<std::uint8_t> out(pixels * 4);
  for (std::size_t p = 0; p < pixels; ++p)
    std::memcpy(out.data() + 4 * p, rgba + 4 * std::size_t{remap_[p]}, 4);
  return out;
}

}  // namespace turf::world::detail
