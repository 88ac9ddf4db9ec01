// Radial lens distortion of a camera image (the radial part of the Brown-Conrady model as
// OpenCV writes it: x_d = x_u (1 + k1 r^2 + k2 r^4), r^2 = x_u^2 + y_u^2, in normalised image
// coordinates x = (u - cx) / fx, y = (v - cy) / fy). The simulator distorts rendered images with
// it (world/) and perception undistorts pixels before projecting them onto the ground, so both
// sides use the one definition here. Undistortion is the fixed-point iteration OpenCV's
// undistortPoints uses (x_u = x_d / (1 + k1 r_u^2 + k2 r_u^4), starting at r_u = r_d).
#pragma once

#include <Eigen/Core>

#include "turf/hal/types.hpp"

namespace turf::hal {

/// True when the intrinsics carry a lens distortion (k1 or k2 non-zero).
bool distorted(const CameraIntrinsics& k);

/// Where the ideal (pinhole) normalised point `undistorted` is imaged by the lens.
Eigen::Vector2d distortNormalized(const CameraIntrinsics& k, const Eigen::Vector2d& undistorted);

/// The pinhole normalised point that the lens images at `distorted_point` (inverse of
/// distortNormalized; 20 fixed-point iterations, exact to < 1e-9 for |k1|, |k2| <= 0.5 inside
/// the image).
Eigen::Vector2d undistortNormalized(const CameraIntrinsics& k,
                                    const Eigen::Vector2d& distorted_point);

/// Pixel (u, v) of the distorted image -> the pinhole pixel of the same ray (same fx, cx).
Eigen::Vector2d undistortPixel(const CameraIntrinsics& k, double u_px, double v_px);

/// Pinhole pixel -> the pixel where the distorted image shows it.
Eigen::Vector2d distortPixel(const CameraIntrinsics& k, double u_px, double v_px);

}  // namespace turf::hal
