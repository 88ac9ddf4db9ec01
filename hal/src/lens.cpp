// Radial lens distortion (see lens.hpp for the model and its source).
#include "turf/hal/lens.hpp"

namespace turf::hal {
namespace {

constexpr int kUndistortIterations = 20;

double radialFactor(const CameraIntrinsics& k, double r2) {
  return 1.0 + k.k1 * r2 + k.k2 * r2 * r2;
}

}  // namespace

bool distorted(const CameraIntrinsics& k) {
  return k.k1 != 0.0 || k.k2 != 0.0;
}

Eigen::Vector2d distortNormalized(const CameraIntrinsics& k, const Eigen::Vector2d& undistorted) {
  return undistorted * radialFactor(k, undistorted.squaredNorm());
}

Eigen::Vector2d undistortNormalized(const CameraIntrinsics& k,
                                    const Eigen::Vector2d& distorted_point) {
  if (!distorted(k)) return distorted_point;
  Eigen::Vector2d u = distorted_point;
  for (int i = 0; i < kUndistortIterations; ++i) {
    const double f = radialFactor(k, u.squaredNorm());
    if (!(f > 1e-6)) break;  // outside the lens model's valid range: keep the last estimate
    u = distorted_point / f;
  }
  return u;
}

Eigen::Vector2d undistortPixel(const CameraIntrinsics& k, double u_px, double v_px) {
  const Eigen::Vector2d n((u_px - k.cx_px) / k.fx_px, (v_px - k.cy_px) / k.fy_px);
  const Eigen::Vector2d p = undistortNormalized(k, n);
  return {k.cx_px + k.fx_px * p.x(), k.cy_px + k.fy_px * p.y()};
}

Eigen::Vector2d distortPixel(const CameraIntrinsics& k, double u_px, double v_px) {
  const Eigen::Vector2d n((u_px - k.cx_px) / k.fx_px, (v_px - k.cy_px) / k.fy_px);
  const Eigen::Vector2d p = distortNormalized(k, n);
  return {k.cx_px + k.fx_px * p.x(), k.cy_px + k.fy_px * p.y()};
}

}  // namespace turf::hal
