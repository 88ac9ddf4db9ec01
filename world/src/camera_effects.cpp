// Head-camera realism: see camera_effects.hpp for the order of the steps and their models.
#include "camera_effects.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "turf/hal/lens.hpp"
#include "yuyv_packer.hpp"

namespace turf::world::detail {
namespace {

constexpr int kNoiseBits = 18;
constexpr std::uint32_t kNoiseMask = (1u << kNoiseBits) - 1u;
constexpr int kMaxBlurRadius_px = 15;

void checkRange(const char* field, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    throw std::invalid_argument(std::string("turf::world: camera.") + field + " = " +
                                std::to_string(value) + " is out of range [" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "]");
  }
}

std::uint8_t clampByte(int v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0, 255));
}

/// Box blur of n samples spaced `stride` bytes apart, in place; edges repeat the end sample.
void boxBlur(std::uint8_t* data, int n, std::ptrdiff_t stride, int radius,
             std::vector<int>& scratch) {
  if (n < 2 || radius < 1) return;
  scratch.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) scratch[i] = data[i * stride];
  const auto at = [&](int i) { return scratch[std::clamp(i, 0, n - 1)]; };
  int sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += at(i);
  const int width = 2 * radius + 1;
  for (int i = 0; i < n; ++i) {
    data[i * stride] = static_cast<std::uint8_t>((sum + width / 2) / width);
    sum += at(i + radius + 1) - at(i - radius);
  }
}

}  // namespace

void validate(const CameraRealismSpec& c) {
  checkRange("noise_std", c.noise_std, 0.0, 20.0);
  checkRange("exposure_std", c.exposure_std, 0.0, 0.5);
  checkRange("white_balance_std", c.white_balance_std, 0.0, 0.3);
  checkRange("exposure_drift_std", c.exposure_drift_std, 0.0, 0.3);
  checkRange("exposure_drift_period_s", c.exposure_drift_period_s, 0.1, 1000.0);
  checkRange("distortion_k1", c.distortion_k1, -0.4, 0.4);
  checkRange("distortion_k2", c.distortion_k2, -0.2, 0.2);
  checkRange("vignetting", c.vignetting, 0.0, 0.6);
  checkRange("motion_blur_exposure_s", c.motion_blur_exposure_s, 0.0, 0.05);
}

CameraEffects::CameraEffects(const CameraRealismSpec& spec, const hal::CameraSpec& camera,
                             std::uint64_t seed)
    : spec_(spec), width_(camera.width), height_(camera.height), rng_(seed) {
  validate(spec_);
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
}

void CameraEffects::buildRemap() {
  if (!hal::distorted(image_k_)) return;
  // Scale s >= 1 such that every output pixel's pinhole point lies inside a render made with
  // focal lengths f / s (barrel distortion pulls the corners' rays from outside the pinhole view).
  const double half_w = image_k_.cx_px + 0.5, half_h = image_k_.cy_px + 0.5;
  double s = 1.0;
  const auto widen = [&](double u, double v) {
    const Eigen::Vector2d p = hal::undistortPixel(image_k_, u, v);
    s = std::max({s, std::abs(p.x() - image_k_.cx_px) / half_w,
                  std::abs(p.y() - image_k_.cy_px) / half_h});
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
      const int ur = std::clamp(static_cast<int>(std::lround(image_k_.cx_px +
                                                             (p.x() - image_k_.cx_px) / s)),
                                0, width_ - 1);
      const int vr = std::clamp(static_cast<int>(std::lround(image_k_.cy_px +
                                                             (p.y() - image_k_.cy_px) / s)),
                                0, height_ - 1);
      remap_[static_cast<std::size_t>(height_ - 1 - v) * width_ + u] =
          static_cast<std::uint32_t>((height_ - 1 - vr) * width_ + ur);
    }
  }
}

void CameraEffects::buildVignette() {
  if (spec_.vignetting == 0.0) return;
  const double corner2 = image_k_.cx_px * image_k_.cx_px + image_k_.cy_px * image_k_.cy_px;
  vignette_q12_.resize(static_cast<std::size_t>(width_) * height_ * 2);
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; u += 2) {
      const auto factor = [&](double uc) {
        const double du = uc - image_k_.cx_px, dv = v - image_k_.cy_px;
        const double f = 1.0 - spec_.vignetting * (du * du + dv * dv) / corner2;
        return static_cast<std::uint16_t>(std::lround(4096.0 * std::max(f, 0.0)));
      };
      const std::size_t i = (static_cast<std::size_t>(v) * width_ + u) * 2;
      vignette_q12_[i + 0] = factor(u);          // Y0
      vignette_q12_[i + 1] = factor(u + 0.5);    // U of the pair
      vignette_q12_[i + 2] = factor(u + 1);      // Y1
      vignette_q12_[i + 3] = factor(u + 0.5);    // V of the pair
    }
  }
}

void CameraEffects::buildNoise(std::mt19937_64& rng) {
  if (spec_.noise_std == 0.0) return;
  std::normal_distribution<double> normal(0.0, 1.0);
  noise_.resize(std::size_t{1} << kNoiseBits);
  for (std::size_t i = 0; i < noise_.size(); ++i) {
    const double sigma = (i % 2 == 0) ? spec_.noise_std : 0.5 * spec_.noise_std;  // Y : U, V
    noise_[i] = static_cast<std::int8_t>(std::clamp(std::lround(sigma * normal(rng)), -127L, 127L));
  }
}

void CameraEffects::gains(double log_gain, double out[3]) const {
  const double g = std::exp(log_gain);
  out[0] = g * red_gain_;
  out[1] = g;
  out[2] = g * blue_gain_;
}

std::vector<std::uint8_t> CameraEffects::pack(const std::uint8_t* rgba, const double gain[3],
                                              YuyvPacker& packer) const {
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  std::vector<std::uint8_t> img(pixels * 4);
  if (remap_.empty()) {
    std::copy(rgba, rgba + pixels * 4, img.begin());
  } else {
    for (std::size_t p = 0; p < pixels; ++p)
      std::memcpy(img.data() + 4 * p, rgba + 4 * std::size_t{remap_[p]}, 4);
  }
  const std::uint16_t q[4] = {static_cast<std::uint16_t>(std::lround(256.0 * gain[0])),
                              static_cast<std::uint16_t>(std::lround(256.0 * gain[1])),
                              static_cast<std::uint16_t>(std::lround(256.0 * gain[2])), 256};
  if (q[0] != 256 || q[1] != 256 || q[2] != 256) {
    for (std::size_t i = 0; i < img.size(); ++i) {
      const unsigned v = (static_cast<unsigned>(img[i]) * q[i & 3u] + 128u) >> 8;
      img[i] = static_cast<std::uint8_t>(std::min(v, 255u));
    }
  }
  return packer.packRgbaBottomUp(img.data(), width_, height_);
}

void CameraEffects::blur(std::vector<std::uint8_t>& yuyv, double shift_u_px,
                         double shift_v_px) const {
  const int ru = std::min(kMaxBlurRadius_px, static_cast<int>(std::lround(std::abs(shift_u_px) / 2)));
  const int rv = std::min(kMaxBlurRadius_px, static_cast<int>(std::lround(std::abs(shift_v_px) / 2)));
  std::vector<int> scratch;
  const std::ptrdiff_t row_bytes = static_cast<std::ptrdiff_t>(width_) * 2;
  if (ru >= 1) {
    for (int v = 0; v < height_; ++v) {
      std::uint8_t* row = yuyv.data() + v * row_bytes;
      boxBlur(row, width_, 2, ru, scratch);                    // Y
      boxBlur(row + 1, width_ / 2, 4, std::max(1, ru / 2), scratch);  // U (one per pair)
      boxBlur(row + 3, width_ / 2, 4, std::max(1, ru / 2), scratch);  // V
    }
  }
  if (rv >= 1) {
    for (std::ptrdiff_t b = 0; b < row_bytes; ++b) boxBlur(yuyv.data() + b, height_, row_bytes, rv, scratch);
  }
}

void CameraEffects::vignette(std::vector<std::uint8_t>& yuyv) const {
  if (vignette_q12_.empty()) return;
  for (std::size_t i = 0; i < yuyv.size(); ++i) {
    const int centre = (i & 1u) ? 128 : 0;  // Y scales to black, chroma to grey
    yuyv[i] = clampByte(centre + (((yuyv[i] - centre) * vignette_q12_[i]) >> 12));
  }
}

void CameraEffects::addNoise(std::vector<std::uint8_t>& yuyv, std::uint32_t offset) const {
  if (noise_.empty()) return;
  for (std::size_t i = 0; i < yuyv.size(); ++i) {
    yuyv[i] = clampByte(yuyv[i] + noise_[(offset + i) & kNoiseMask]);
  }
}

std::vector<std::uint8_t> CameraEffects::expose(const std::uint8_t* rgba, double time_s,
                                                const hal::Pose3& camera_in_world,
                                                YuyvPacker& packer) {
  const double dt_s = last_time_s_ < 0.0 ? 0.0 : time_s - last_time_s_;
  if (dt_s > 0.0 && spec_.exposure_drift_std > 0.0) {
    // Ornstein-Uhlenbeck step: keeps the wander's std dev at exposure_drift_std.
    const double a = std::exp(-dt_s / spec_.exposure_drift_period_s);
    std::normal_distribution<double> normal(0.0, 1.0);
    drift_ = a * drift_ + spec_.exposure_drift_std * std::sqrt(1.0 - a * a) * normal(rng_);
  }
  double g[3];
  gains(log_gain_episode_ + drift_, g);
  std::vector<std::uint8_t> yuyv = pack(rgba, g, packer);
  if (spec_.motion_blur_exposure_s > 0.0 && dt_s > 0.0) {
    // rotation of the camera since the last frame, in the camera frame (x forward, y left, z up)
    const Eigen::AngleAxisd turn(last_camera_.linear().transpose() * camera_in_world.linear());
    const Eigen::Vector3d rot = turn.angle() * turn.axis();
    const double k = spec_.motion_blur_exposure_s / dt_s;
    blur(yuyv, image_k_.fx_px * rot.z() * k, image_k_.fy_px * rot.y() * k);
  }
  vignette(yuyv);
  const std::uint32_t offset = static_cast<std::uint32_t>(rng_() & kNoiseMask) & ~3u;
  addNoise(yuyv, offset);
  last_time_s_ = time_s;
  last_camera_ = camera_in_world;
  return yuyv;
}

std::vector<std::uint8_t> CameraEffects::preview(const std::uint8_t* rgba,
                                                 YuyvPacker& packer) const {
  double g[3];
  gains(log_gain_episode_ + drift_, g);
  std::vector<std::uint8_t> yuyv = pack(rgba, g, packer);
  vignette(yuyv);
  addNoise(yuyv, 0);
  return yuyv;
}

std::vector<std::uint8_t> CameraEffects::remap(const std::uint8_t* rgba) const {
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  std::vector<std::uint8_t> out(rgba, rgba + pixels * 4);
  if (remap_.empty()) return out;
  for (std::size_t p = 0; p < pixels; ++p)
    std::memcpy(out.data() + 4 * p, rgba + 4 * std::size_t{remap_[p]}, 4);
  return out;
}

}  // namespace turf::world::detail
