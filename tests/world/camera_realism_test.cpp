// Camera realism (issue 12 item 1): each switch does what it says on frames delivered through
// the HAL, seeded, and the ideal camera is untouched; the lens model and its undistortion in the
// ground projection agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

#include "turf/hal/lens.hpp"
#include "turf/hal/yuyv.hpp"
#include "turf/perception/ground_projection.hpp"
#include "world_test_util.hpp"

namespace turf::world {
namespace {

using testing::commandsFor;
using testing::quietSpec;

/// A world with one post 1 m ahead, the head tilted down `tilt_rad` and panning at `pan_rate`.
WorldSpec postAheadSpec(const CameraRealismSpec& camera) {
  WorldSpec spec = quietSpec();
  spec.posts = {PostSpec{}};
  spec.posts[0].position_m = {1.0, 0.0};
  spec.camera = camera;
  return spec;
}

/// The first frame delivered after `ticks` ticks holding the head at (pan, tilt).
hal::CameraFrame frameAfter(World& w, int ticks, double tilt_rad, double pan_rate_rad_s = 0.0) {
  auto q = standingPosture(w.spec().model, w.spec().robots[0].stand);
  q[hal::index(hal::JointId::HeadTilt)] = tilt_rad;
  std::optional<hal::CameraFrame> last;
  for (int k = 0; k < ticks; ++k) {
    q[hal::index(hal::JointId::HeadPan)] = 0.8 * std::sin(pan_rate_rad_s * 0.01 * k / 0.8);
    hal::Sensors s = w.robot(0).read();
    if (s.camera) last = *s.camera;
    w.robot(0).write(commandsFor(q, w.time()));
    w.step();
  }
  EXPECT_TRUE(last.has_value());
  return last.value_or(hal::CameraFrame{});
}

hal::CameraFrame frameOf(const CameraRealismSpec& camera, std::uint64_t seed, double tilt_rad,
                         double pan_rate_rad_s = 0.0, int ticks = 40) {
  World w(postAheadSpec(camera), seed);
  w.robot(0).activate();
  return frameAfter(w, ticks, tilt_rad, pan_rate_rad_s);
}

/// Mean luma over a rectangle of columns [c0, c1) and rows [r0, r1).
double meanY(const hal::CameraFrame& f, int c0, int c1, int r0, int r1) {
  double sum = 0.0;
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) sum += hal::yuvAt(f, c, r).y;
  return sum / ((c1 - c0) * (r1 - r0));
}

/// Standard deviation of luma differences between two frames over a rectangle.
double diffStd(const hal::CameraFrame& a, const hal::CameraFrame& b, int c0, int c1, int r0,
               int r1) {
  std::vector<double> d;
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) d.push_back(hal::yuvAt(a, c, r).y - hal::yuvAt(b, c, r).y);
  const double mean = std::accumulate(d.begin(), d.end(), 0.0) / d.size();
  double ss = 0.0;
  for (double x : d) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / d.size());
}

/// Sum of (Y(c+1) - Y(c))^2 along the rows of the image's middle band (edge energy; a blur
/// spreads an edge over more pixels with smaller steps, so the sum of squares falls).
double horizontalEdges(const hal::CameraFrame& f) {
  double e = 0.0;
  for (int r = 60; r < 180; ++r)
    for (int c = 0; c + 1 < f.width; ++c) {
      const double d = hal::yuvAt(f, c + 1, r).y - hal::yuvAt(f, c, r).y;
      e += d * d;
    }
  return e;
}

constexpr double kLookDown_rad = 0.9;  // the camera sees only carpet

TEST(CameraRealism, AnIdealSpecDeliversTheSameFramesAsNoSpec) {
  const hal::CameraFrame a = frameOf(CameraRealismSpec{}, 3, 0.35);
  World w(postAheadSpec(CameraRealismSpec{}), 3);
  w.robot(0).activate();
  const hal::CameraFrame b = frameAfter(w, 40, 0.35);
  EXPECT_EQ(a.yuyv, b.yuyv);
  EXPECT_EQ(a.intrinsics.k1, 0.0);
}

TEST(CameraRealism, TheRealisticCameraIsSeededAndDiffersFromTheIdealOne) {
  const CameraRealismSpec real = realisticCamera();
  const hal::CameraFrame a = frameOf(real, 5, 0.35);
  const hal::CameraFrame b = frameOf(real, 5, 0.35);
  const hal::CameraFrame c = frameOf(real, 6, 0.35);
  const hal::CameraFrame ideal = frameOf(CameraRealismSpec{}, 5, 0.35);
  EXPECT_EQ(a.yuyv, b.yuyv);
  EXPECT_NE(a.yuyv, c.yuyv);
  EXPECT_NE(a.yuyv, ideal.yuyv);
  EXPECT_DOUBLE_EQ(a.intrinsics.k1, real.distortion_k1);
  EXPECT_DOUBLE_EQ(a.intrinsics.k2, real.distortion_k2);
}

TEST(CameraRealism, SensorNoiseHasTheConfiguredStandardDeviation) {
  CameraRealismSpec noisy;
  noisy.noise_std = 4.0;
  const hal::CameraFrame clean = frameOf(CameraRealismSpec{}, 1, kLookDown_rad);
  const hal::CameraFrame f = frameOf(noisy, 1, kLookDown_rad);
  // luma noise per pixel (the 4:2:2 chroma noise does not enter Y)
  EXPECT_NEAR(diffStd(f, clean, 20, 300, 20, 220), 4.0, 0.4);
  EXPECT_NEAR(meanY(f, 20, 300, 20, 220), meanY(clean, 20, 300, 20, 220), 0.3);
}

TEST(CameraRealism, VignettingDarkensTheCornersByTheConfiguredFraction) {
  CameraRealismSpec v;
  v.vignetting = 0.4;
  const hal::CameraFrame clean = frameOf(CameraRealismSpec{}, 1, kLookDown_rad);
  const hal::CameraFrame f = frameOf(v, 1, kLookDown_rad);
  const double centre = meanY(f, 150, 170, 110, 130) / meanY(clean, 150, 170, 110, 130);
  const double corner = meanY(f, 0, 8, 0, 8) / meanY(clean, 0, 8, 0, 8);
  EXPECT_GT(centre, 0.98);
  EXPECT_NEAR(corner, 0.6, 0.05);
}

TEST(CameraRealism, ExposureErrorsChangeTheBrightnessFromEpisodeToEpisode) {
  CameraRealismSpec e;
  e.exposure_std = 0.2;
  const double base = meanY(frameOf(CameraRealismSpec{}, 1, kLookDown_rad), 0, 320, 0, 240);
  std::vector<double> log_ratio;
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
    log_ratio.push_back(std::log(meanY(frameOf(e, seed, kLookDown_rad), 0, 320, 0, 240) / base));
  const double mean = std::accumulate(log_ratio.begin(), log_ratio.end(), 0.0) / 12.0;
  double ss = 0.0;
  for (double x : log_ratio) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / 11.0);
  EXPECT_GT(sd, 0.08);  // luma follows the gain (chroma and clipping aside): about 0.2
  EXPECT_LT(sd, 0.35);
}

TEST(CameraRealism, ShadingPutsAGradientAcrossAPost) {
  CameraRealismSpec s;
  s.shading = true;
  const auto spread = [](const hal::CameraFrame& f) {
    // luma across the post's middle row: the post spans the centre columns at tilt 0.35
    double lo = 255.0, hi = 0.0;
    for (int c = 140; c < 180; ++c) {
      const double y = hal::yuvAt(f, c, 60).y;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    return hi - lo;
  };
  EXPECT_GT(spread(frameOf(s, 1, 0.35)), spread(frameOf(CameraRealismSpec{}, 1, 0.35)));
}

TEST(CameraRealism, MotionBlurSmearsTheImageOnlyWhileTheHeadTurns) {
  CameraRealismSpec b;
  b.motion_blur_exposure_s = 0.03;
  const double still_ideal = horizontalEdges(frameOf(CameraRealismSpec{}, 1, 0.35));
  const double still_blur = horizontalEdges(frameOf(b, 1, 0.35));
  EXPECT_NEAR(still_blur, still_ideal, 1e-9);  // no rotation, no blur
  const double turning_ideal = horizontalEdges(frameOf(CameraRealismSpec{}, 1, 0.35, 4.0, 46));
  const double turning_blur = horizontalEdges(frameOf(b, 1, 0.35, 4.0, 46));
  EXPECT_LT(turning_blur, 0.5 * turning_ideal);
}

TEST(CameraRealism, MotionBlurOfAPanIsABoxBlurOfTheSharpFrameAlongTheRows) {
  // A pure pan turns the camera about an axis in its image's vertical plane: the blur is a box
  // along the rows on the luminance, of some radius r (from the turn), with the row ends
  // repeated, and leaves the chroma alone. Checked against a direct box sum of the sharp frame
  // for every pixel (the delivered value is the box mean rounded to within 1 level).
  CameraRealismSpec b;
  b.motion_blur_exposure_s = 0.03;
  for (const double pan_rate : {1.5, 4.0, 9.0}) {
    SCOPED_TRACE(pan_rate);
    const hal::CameraFrame sharp = frameOf(CameraRealismSpec{}, 1, 0.35, pan_rate, 46);
    const hal::CameraFrame blurred = frameOf(b, 1, 0.35, pan_rate, 46);
    ASSERT_EQ(sharp.yuyv.size(), blurred.yuyv.size());
    for (std::size_t i = 1; i < sharp.yuyv.size(); i += 2)
      ASSERT_EQ(sharp.yuyv[i], blurred.yuyv[i]) << "chroma byte " << i;
    const int w = sharp.width, h = sharp.height;
    const auto lumaOf = [&](const hal::CameraFrame& f) {
      std::vector<int> y(static_cast<std::size_t>(w) * h);
      for (int row = 0; row < h; ++row)
        for (int c = 0; c < w; ++c)
          y[static_cast<std::size_t>(row) * w + c] = hal::yuvAt(f, c, row).y;
      return y;
    };
    const std::vector<int> ys = lumaOf(sharp), yb = lumaOf(blurred);
    // the largest difference from the box of radius r (stops once above 1), and the exact pixels
    const auto worst = [&](int r, int* exact) {
      *exact = 0;
      for (int row = 0; row < h; ++row)
        for (int c = 0; c < w; ++c) {
          int sum = 0;
          for (int k = -r; k <= r; ++k)
            sum += ys[static_cast<std::size_t>(row) * w + std::clamp(c + k, 0, w - 1)];
          const int mean = static_cast<int>(std::lround(static_cast<double>(sum) / (2 * r + 1)));
          const int d = std::abs(yb[static_cast<std::size_t>(row) * w + c] - mean);
          if (d > 1) return d;
          *exact += d == 0;
        }
      return 0;
    };
    int radius = -1, exact = 0;
    for (int r = 1; r <= 15 && radius < 0; ++r)
      if (worst(r, &exact) <= 1) radius = r;
    ASSERT_GE(radius, 1) << "no box radius 1..15 reproduces the blurred frame";
    EXPECT_GT(exact, 0.99 * w * h) << "radius " << radius;
    EXPECT_NE(sharp.yuyv, blurred.yuyv);
  }
}

TEST(CameraRealism, TheBarrelLensBendsTheImageAndTheTruthTheSameWay) {
  CameraRealismSpec lens;
  lens.distortion_k1 = -0.2;
  World w(postAheadSpec(lens), 1);
  w.robot(0).activate();
  frameAfter(w, 40, 0.35);
  const TruthImage t = w.renderTruth(0);
  World ideal(postAheadSpec(CameraRealismSpec{}), 1);
  ideal.robot(0).activate();
  frameAfter(ideal, 40, 0.35);
  const TruthImage ti = ideal.renderTruth(0);
  // barrel distortion pulls the post's edges toward the image centre: it looks narrower
  const auto width = [](const TruthImage& img, int row) {
    int n = 0;
    for (int c = 0; c < img.width; ++c)
      n += img.labels[static_cast<std::size_t>(row) * img.width + c] == TruthLabel::Obstacle;
    return n;
  };
  EXPECT_GT(width(ti, 60), 0);
  EXPECT_LT(width(t, 60), width(ti, 60));
  EXPECT_GT(width(t, 60), 0.7 * width(ti, 60));
}

TEST(CameraRealism, OutOfRangeSwitchesAreRefusedNamingTheField) {
  CameraRealismSpec bad;
  bad.noise_std = -1.0;
  try {
    World w(postAheadSpec(bad), 1);
    FAIL() << "accepted a negative noise";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("camera.noise_std"), std::string::npos) << e.what();
  }
  bad = {};
  bad.distortion_k1 = 0.9;
  EXPECT_THROW(World(postAheadSpec(bad), 1), std::invalid_argument);
}

TEST(Lens, UndistortInvertsDistortInsideTheImage) {
  hal::CameraIntrinsics k;
  k.k1 = -0.12;
  k.k2 = 0.02;
  for (double u : {0.0, 40.0, 159.5, 319.0})
    for (double v : {0.0, 119.5, 239.0}) {
      const Eigen::Vector2d d = hal::distortPixel(k, u, v);
      const Eigen::Vector2d back = hal::undistortPixel(k, d.x(), d.y());
      EXPECT_NEAR(back.x(), u, 1e-6);
      EXPECT_NEAR(back.y(), v, 1e-6);
    }
  EXPECT_FALSE(hal::distorted(hal::CameraIntrinsics{}));
}

TEST(Lens, GroundProjectionUndistortsThePixel) {
  // a ground point seen through a barrel lens projects back onto itself
  const hal::RobotModel model = hal::darwinOpModel();
  const hal::Kinematics kin(model.body);
  hal::CameraIntrinsics k = model.camera.intrinsics;
  k.k1 = -0.12;
  k.k2 = 0.02;
  const perception::CameraModel cam = perception::cameraModel(
      kin, 0.3, 0.4, perception::torsoInBody(perception::TorsoPose{0.29, 0.0, 0.3}), k);
  perception::CameraModel pinhole = cam;
  pinhole.intrinsics.k1 = pinhole.intrinsics.k2 = 0.0;
  for (double u : {10.0, 160.0, 300.0})
    for (double v : {150.0, 230.0}) {
      Eigen::Vector2d ideal_point, lens_point;
      ASSERT_TRUE(perception::projectPixel(pinhole, u, v, ideal_point));
      const Eigen::Vector2d d = hal::distortPixel(k, u, v);
      ASSERT_TRUE(perception::projectPixel(cam, d.x(), d.y(), lens_point));
      EXPECT_NEAR((lens_point - ideal_point).norm(), 0.0, 1e-6);
    }
}

}  // namespace
}  // namespace turf::world
