// Ground projection of contour pixels (paper sec. V, eqs. 2-3) and the horizon (sec. IV: the
// horizon is accounted for after the vertical scan). See the header for frames and conventions.
#include "turf/perception/ground_projection.hpp"

#include <cmath>
#include <limits>

#include "turf/hal/lens.hpp"

namespace turf::perception {

hal::Pose3 torsoInBody(const TorsoPose& torso) {
  hal::Pose3 p = hal::Pose3::Identity();
  p.linear() = (Eigen::AngleAxisd(torso.pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(torso.roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = Eigen::Vector3d(0.0, 0.0, torso.height_m);
  return p;
}

hal::Pose3 torsoInBodyFromStance(const hal::Pose3& sole_in_torso) {
  // the sole lies on the ground: torso in ground = inverse(sole in torso)
  const hal::Pose3 torso_in_ground = sole_in_torso.inverse();
  const Eigen::Matrix3d& r = torso_in_ground.linear();
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  hal::Pose3 body_in_ground = hal::Pose3::Identity();
  body_in_ground.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  body_in_ground.translation() =
      Eigen::Vector3d(torso_in_ground.translation().x(), torso_in_ground.translation().y(), 0.0);
  return body_in_ground.inverse() * torso_in_ground;
}

CameraModel cameraModel(const hal::Kinematics& kinematics, double head_pan_rad,
                        double head_tilt_rad, const hal::Pose3& torso_in_body,
                        const hal::CameraIntrinsics& intrinsics) {
  CameraModel m;
  m.intrinsics = intrinsics;
  m.camera_in_body = torso_in_body * kinematics.cameraInTorso(head_pan_rad, head_tilt_rad);
  return m;
}

Eigen::Vector3d pixelRayInBody(const CameraModel& camera, double u_px, double v_px) {
  const hal::CameraIntrinsics& k = camera.intrinsics;
  // A distorted image's pixel is first moved to where the pinhole camera would see its ray.
  const Eigen::Vector2d p = hal::undistortPixel(k, u_px, v_px);
  const Eigen::Vector3d ray_in_camera(1.0, -(p.x() - k.cx_px) / k.fx_px,
                                      -(p.y() - k.cy_px) / k.fy_px);
  return camera.camera_in_body.linear() * ray_in_camera;
}

bool projectPixel(const CameraModel& camera, double u_px, double v_px,
                  Eigen::Vector2d& point_in_body) {
  // eq. 2: P0 = camera centre, P1 - P0 = ray; eq. 3: t such that z = 0
  const Eigen::Vector3d p0 = camera.camera_in_body.translation();
  const Eigen::Vector3d d = pixelRayInBody(camera, u_px, v_px);
  if (d.z() >= 0.0 || p0.z() <= 0.0) return false;
  const double t = -p0.z() / d.z();
  point_in_body = Eigen::Vector2d(p0.x() + t * d.x(), p0.y() + t * d.y());
  return true;
}

namespace {

/// The horizon row of a pinhole camera at pinhole column u_px.
double pinholeHorizonRow(const CameraModel& camera, double u_px) {
  // ray z = R20 + R21 a + R22 b with a = -(u - cx)/fx, b = -(v - cy)/fy; z = 0 on the horizon
  const hal::CameraIntrinsics& k = camera.intrinsics;
  const Eigen::Matrix3d& r = camera.camera_in_body.linear();
  const double a = -(u_px - k.cx_px) / k.fx_px;
  const double z0 = r(2, 0) + r(2, 1) * a;  // z at b = 0
  const double dz_db = r(2, 2);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (std::abs(dz_db) < 1e-12) return z0 < 0.0 ? -kInf : kInf;
  // rows below the horizon (larger v, smaller b) must look down: needs dz_db > 0
  const double b = -z0 / dz_db;
  if (dz_db < 0.0) return kInf;  // camera upside down: treat every boundary as out of range
  return k.cy_px - k.fy_px * b;
}

}  // namespace

double horizonRow(const CameraModel& camera, double u_px) {
  const hal::CameraIntrinsics& k = camera.intrinsics;
  if (!hal::distorted(k)) return pinholeHorizonRow(camera, u_px);
  // Distorted image: find the pinhole column u_p whose horizon point the lens images at column
  // u_px (fixed-point steps; the lens is close to the identity), then return that point's
  // distorted row. A horizon far outside the image (beyond 2 focal lengths of the centre, where
  // the radial model is not valid) is returned as the pinhole row: it is off the image either way.
  const double limit_px = 2.0 * k.fy_px;
  double u_p = u_px;
  for (int i = 0; i < 6; ++i) {
    const double v_p = pinholeHorizonRow(camera, u_p);
    if (!std::isfinite(v_p) || std::abs(v_p - k.cy_px) > limit_px) return v_p;
    u_p += u_px - hal::distortPixel(k, u_p, v_p).x();
  }
  const double v_p = pinholeHorizonRow(camera, u_p);
  if (!std::isfinite(v_p) || std::abs(v_p - k.cy_px) > limit_px) return v_p;
  return hal::distortPixel(k, u_p, v_p).y();
}

void applyHorizon(Contour& contour, const CameraModel& camera, const ProjectionParams& params) {
  const double s = contour.scale_px;
  for (int c = 0; c < contour.columns; ++c) {
    if (contour.state[c] != ColumnState::Boundary) continue;
    const double u = s * (c + 0.5) - 0.5;
    const double v_edge = s * (contour.boundary_row[c] + 1) - 0.5;
    if (v_edge <= horizonRow(camera, u) + params.horizon_margin_px) {
      contour.state[c] = ColumnState::OutOfRange;
    }
  }
}

std::vector<Eigen::Vector2f> GroundScan::hitPoints() const {
  std::vector<Eigen::Vector2f> pts;
  for (const GroundRay& r : rays) {
    if (r.has_hit) pts.push_back(r.far_in_body);
  }
  return pts;
}

namespace {

/// Far end of the free part of a column: the highest image row that still sees the ground,
/// clipped at max_free_range_m from the camera foot along the same bearing.
bool farFreePoint(const CameraModel& camera, double u, double v_top, const Eigen::Vector2d& foot,
                  double max_range, Eigen::Vector2d& far) {
  if (!projectPixel(camera, u, v_top, far)) return false;
  const Eigen::Vector2d d = far - foot;
  const double n = d.norm();
  if (n > max_range && n > 0.0) far = foot + d * (max_range / n);
  return true;
}

}  // namespace

void project(const Contour& contour, const CameraModel& camera, const ProjectionParams& params,
             GroundScan& out) {
  const double s = contour.scale_px;
  const double v_bottom = s * contour.rows - 0.5;  // bottom edge of the image
  const Eigen::Vector3d p0 = camera.camera_in_body.translation();
  const Eigen::Vector2d foot(p0.x(), p0.y());
  out.camera_in_body = foot.cast<float>();
  out.rays.resize(contour.columns);

  for (int c = 0; c < contour.columns; ++c) {
    GroundRay& ray = out.rays[c];
    ray = GroundRay{};
    ray.state = contour.state[c];
    const double u = s * (c + 0.5) - 0.5;
    Eigen::Vector2d near;
    if (!projectPixel(camera, u, v_bottom, near)) {
      ray.state = ColumnState::OutOfRange;  // the whole column looks above the horizon
      continue;
    }
    ray.near_in_body = near.cast<float>();
    const double horizon = horizonRow(camera, u);
    const double v_top = std::max(horizon + params.horizon_margin_px, -0.5);

    switch (contour.state[c]) {
      case ColumnState::Boundary: {
        const double v_edge = s * (contour.boundary_row[c] + 1) - 0.5;
        Eigen::Vector2d hit;
        if (v_edge > horizon + params.horizon_margin_px && projectPixel(camera, u, v_edge, hit) &&
            (hit - foot).norm() <= params.max_range_m) {
          ray.has_hit = true;
          ray.has_free = true;
          ray.far_in_body = hit.cast<float>();
          break;
        }
        ray.state = ColumnState::OutOfRange;
        [[fallthrough]];
      }
      case ColumnState::Free:
      case ColumnState::OutOfRange: {
        Eigen::Vector2d far;
        if (v_top < v_bottom &&
            farFreePoint(camera, u, v_top, foot, params.max_free_range_m, far)) {
          ray.has_free = true;
          ray.far_in_body = far.cast<float>();
        }
        break;
      }
      case ColumnState::Blocked:
        ray.has_hit = true;
        ray.far_in_body = ray.near_in_body;
        break;
    }
  }
}

GroundScan project(const Contour& contour, const CameraModel& camera,
                   const ProjectionParams& params) {
  GroundScan scan;
  project(contour, camera, params, scan);
  return scan;
}

}  // namespace turf::perception

namespace turf::perception {

const core::ParamSchema<ProjectionParams>& projectionParamSchema() {
  static const core::ParamSchema<ProjectionParams> s = [] {
    core::ParamSchema<ProjectionParams> p;
    p.real("horizon_margin_px", &ProjectionParams::horizon_margin_px, "px", 0.0, 50.0,
           "boundaries within this many pixels below the horizon are out of range")
        .real("max_range_m", &ProjectionParams::max_range_m, "m", 0.2, 10.0,
              "boundaries farther than this are out of range")
        .real("max_free_range_m", &ProjectionParams::max_free_range_m, "m", 0.2, 10.0,
              "free rays are clipped at this distance from the camera foot");
    return p;
  }();
  return s;
}

}  // namespace turf::perception
