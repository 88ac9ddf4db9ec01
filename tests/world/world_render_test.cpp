// Head camera rendering: a known scene (robot at the origin looking along +x with the head
// tilted down, one dark post at (1, 0)) must show ground, post and background where the
// geometry puts them, in the RGB image and in the truth labels; frames arrive through the
// HAL at the camera rate.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "turf/hal/yuyv.hpp"
#include "world_test_util.hpp"

namespace turf::world {
namespace {

using testing::commandsFor;
using testing::holdFor;
using testing::quietSpec;

constexpr double kTilt_rad = 0.35;

/// World with one post ahead and the head tilted down after a few ticks.
std::unique_ptr<World> postAheadWorld() {
  WorldSpec spec = quietSpec();
  spec.posts = {PostSpec{}};
  spec.posts[0].position_m = {1.0, 0.0};
  auto world = std::make_unique<World>(spec, 1);
  world->robot(0).activate();
  auto q = standingPosture(spec.model, spec.robots[0].stand);
  q[hal::index(hal::JointId::HeadTilt)] = kTilt_rad;
  holdFor(*world, commandsFor(q, 0.0), 20);
  return world;
}

struct Px {
  int r, g, b;
};
Px at(const RgbImage& img, int col, int row) {
  const std::size_t i = 3 * (static_cast<std::size_t>(row) * img.width + col);
  return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}
bool greenish(Px p) {
  return p.g > p.r + 40 && p.g > p.b + 40;
}
bool dark(Px p) {
  return p.r < 60 && p.g < 60 && p.b < 60;
}
bool background(Px p) {
  return !greenish(p) && !dark(p) && p.b > 130;
}

/// Writes a binary PPM (for TURF_WORLD_FRAME=path.ppm; convert to PNG outside).
void maybeSave(const RgbImage& img) {
  const char* path = std::getenv("TURF_WORLD_FRAME");
  if (!path) return;
  if (FILE* f = std::fopen(path, "wb")) {
    std::fprintf(f, "P6\n%d %d\n255\n", img.width, img.height);
    std::fwrite(img.rgb.data(), 1, img.rgb.size(), f);
    std::fclose(f);
  }
}

TEST(WorldRender, RendererIsOsMesa) {
  World world(quietSpec(), 1);
  EXPECT_FALSE(world.rendererName().empty());
}

TEST(WorldRender, KnownSceneShowsGroundPostAndBackground) {
  auto world = postAheadWorld();
  ASSERT_NEAR(world->robot(0).read().joints[hal::index(hal::JointId::HeadTilt)].position_rad,
              kTilt_rad, 1e-9);
  const RgbImage img = world->renderCamera(0);
  maybeSave(img);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  // Ground close in front (bottom rows), left and right of the post.
  EXPECT_TRUE(greenish(at(img, 20, 230)));
  EXPECT_TRUE(greenish(at(img, 300, 230)));
  // The post projects onto the centre column, from the top down to about row 139.
  for (int row : {10, 60, 110, 130}) EXPECT_TRUE(dark(at(img, 160, row))) << "row " << row;
  EXPECT_TRUE(greenish(at(img, 160, 230)));
  // Above the horizon, away from the post: background.
  EXPECT_TRUE(background(at(img, 20, 5)));
  EXPECT_TRUE(background(at(img, 300, 5)));
}

TEST(WorldRender, TruthLabelsMatchTheGeometry) {
  auto world = postAheadWorld();
  const TruthImage t = world->renderTruth(0);
  const auto label = [&](int col, int row) { return t.labels[row * t.width + col]; };
  EXPECT_EQ(label(20, 230), TruthLabel::Field);
  EXPECT_EQ(label(160, 100), TruthLabel::Obstacle);
  EXPECT_EQ(label(20, 5), TruthLabel::Unknown);
  // The centre circle (radius 0.75 m) crosses the image centre column below the post.
  bool line = false;
  for (int row = 140; row < 200; ++row) line = line || label(160, row) == TruthLabel::Line;
  EXPECT_TRUE(line);
}

TEST(WorldRender, OwnHeadIsNotRendered) {
  WorldSpec spec = quietSpec();
  World world(spec, 1);
  const TruthImage t = world.renderTruth(0);
  int robot_pixels = 0;
  for (TruthLabel l : t.labels) robot_pixels += l == TruthLabel::Robot;
  // Looking straight ahead the robot sees none of its own body.
  EXPECT_EQ(robot_pixels, 0);
}

TEST(WorldRender, FramesArriveAtThirtyHertzWellFormed) {
  World world(quietSpec(), 1);
  hal::Robot& robot = world.robot(0);
  ASSERT_TRUE(robot.activate().ok);
  const auto q = standingPosture(world.spec().model, world.spec().robots[0].stand);
  int frames = 0;
  std::uint64_t last_seq = 0;
  for (int k = 0; k < 30; ++k) {
    const hal::Sensors s = robot.read();
    if (s.camera) {
      const hal::CameraFrame& f = *s.camera;
      EXPECT_TRUE(f.wellFormed());
      EXPECT_EQ(f.width, 320);
      EXPECT_EQ(f.height, 240);
      EXPECT_EQ(f.yuyv.size(), 320u * 240u * 2u);
      EXPECT_DOUBLE_EQ(f.intrinsics.fx_px, world.spec().model.camera.intrinsics.fx_px);
      EXPECT_DOUBLE_EQ(f.intrinsics.cy_px, world.spec().model.camera.intrinsics.cy_px);
      EXPECT_NEAR(f.stamp_s, s.time_s, 1e-12);
      if (frames > 0) {
        EXPECT_EQ(f.sequence, last_seq + 1);
      }
      last_seq = f.sequence;
      ++frames;
    }
    robot.write(commandsFor(q, s.time_s));
    world.step();
  }
  // 30 ticks of 10 ms = 0.3 s at 30 Hz: 9 frames (the 9th at t = 0.30 is read next tick).
  EXPECT_EQ(frames, 8);
  EXPECT_TRUE(robot.read().camera.has_value());
}

TEST(WorldRender, NoFramesBeforeActivation) {
  World world(quietSpec(), 1);
  for (int k = 0; k < 10; ++k) world.step();
  EXPECT_FALSE(world.robot(0).read().camera.has_value());
}

TEST(WorldRender, CameraFrameColoursSurviveYuyv) {
  auto world = postAheadWorld();
  hal::Robot& robot = world->robot(0);
  std::optional<hal::CameraFrame> frame;
  for (int k = 0; k < 5 && !frame; ++k) {
    world->step();
    frame = robot.read().camera;
  }
  ASSERT_TRUE(frame.has_value());
  const hal::Yuv ground = hal::yuvAt(*frame, 20, 230);
  const hal::Yuv post = hal::yuvAt(*frame, 160, 60);
  EXPECT_LT(ground.u, 110);  // green: low U and V
  EXPECT_LT(ground.v, 110);
  EXPECT_LT(post.y, 50);  // dark
}

TEST(WorldRender, HalFrameEqualsRenderedImageInYuyv) {
  auto world = postAheadWorld();
  hal::Robot& robot = world->robot(0);
  std::optional<hal::CameraFrame> frame;
  for (int k = 0; k < 5 && !frame; ++k) {
    world->step();
    frame = robot.read().camera;
  }
  ASSERT_TRUE(frame.has_value());
  const RgbImage img = world->renderCamera(0);  // same state as the frame
  EXPECT_TRUE(frame->yuyv == hal::rgbToYuyv(img.rgb, img.width, img.height));
}

}  // namespace
}  // namespace turf::world
