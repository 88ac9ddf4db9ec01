// Agent telemetry (issue 14 item 1): a listener receives the tick's variables (pose, command,
// head angles, contour, projected points, grid, timings); without a listener no view is built;
// a colour table handed back is used from the next camera frame.
#include "turf/agents/telemetry.hpp"

#include <gtest/gtest.h>

#include "../perception/synthetic_frames.hpp"
#include "../support/test_data.hpp"
#include "turf/agents/agent.hpp"

namespace turf::agents {
namespace {

/// A perfect-servo robot whose camera delivers a uniform frame every third read.
class CameraRobot final : public hal::Robot {
 public:
  explicit CameraRobot(hal::Yuv colour) : colour_(colour) {}
  hal::Status activate() override { return hal::Status::success(); }
  hal::Sensors read() override {
    hal::Sensors s;
    s.time_s = 0.01 * static_cast<double>(reads_);
    for (int j = 0; j < hal::kJointCount; ++j)
      s.joints[j].position_rad = last_.joints[j].position_rad;
    s.imu.valid = true;
    if (reads_ % 3 == 0) {
      s.camera = perception::testing::makeFrame(320, 240, [&](int, int) { return colour_; });
      s.camera->stamp_s = s.time_s;
      s.camera->sequence = static_cast<std::uint64_t>(reads_ / 3);
    }
    ++reads_;
    return s;
  }
  hal::Status write(const hal::Commands& c) override {
    last_ = c;
    return hal::Status::success();
  }
  void deactivate() override {}
  std::string name() const override { return "camera-fake"; }

 private:
  hal::Yuv colour_;
  long reads_ = 0;
  hal::Commands last_;
};

/// Keeps what a monitor would keep; may hand back one table.
class Recorder final : public TelemetryListener {
 public:
  void onTick(const TickTelemetry& t) override {
    ++ticks;
    last_time_s = t.beliefs.time_s;
    last_head_tilt_target = t.head.tilt_target_rad;
    has_grid = t.grid != nullptr;
    if (t.vision) {
      ++frames;
      contour_columns = t.vision->contour.columns;
      label_a = t.vision->label_a;
      points = t.vision->scan.rays.size();
      vision_s += t.timings.vision_s;
      ASSERT_NE(t.frame, nullptr);
    }
    EXPECT_GE(t.timings.total_s, t.timings.vision_s);
  }
  std::shared_ptr<const perception::ColorTable> takeColorTable() override {
    return std::exchange(table, nullptr);
  }
  long ticks = 0, frames = 0;
  double last_time_s = -1.0, last_head_tilt_target = 0.0, vision_s = 0.0;
  bool has_grid = false;
  int contour_columns = 0;
  std::size_t points = 0;
  perception::LabelImage label_a;
  std::shared_ptr<const perception::ColorTable> table;
};

AgentConfig visionConfig() {
  AgentConfig c;
  c.vision.lut_path = turf::testing::defaultLutPath();
  c.yaw_source = YawSource::Walk;
  return c;
}

TEST(Telemetry, AListenerGetsEveryTicksVariables) {
  CameraRobot robot({120, 100, 100});
  Agent agent(visionConfig(), robot);
  Recorder rec;
  agent.setTelemetryListener(&rec);
  ASSERT_TRUE(agent.start().ok);
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(agent.tick().ok);
  EXPECT_EQ(rec.ticks, 30);
  EXPECT_EQ(rec.frames, 10);
  EXPECT_EQ(agent.telemetryViewsBuilt(), 30);
  EXPECT_DOUBLE_EQ(rec.last_time_s, 0.29);
  EXPECT_TRUE(rec.has_grid);
  EXPECT_EQ(rec.contour_columns, 80);  // label B of a 320x240 frame
  EXPECT_EQ(rec.points, 80u);          // one projected ray per contour column
  EXPECT_EQ(rec.label_a.width, 320);
  EXPECT_NE(rec.last_head_tilt_target, 0.0);
  EXPECT_GT(rec.vision_s, 0.0);
}

TEST(Telemetry, WithoutAListenerNoViewIsBuilt) {
  CameraRobot robot({120, 100, 100});
  Agent agent(visionConfig(), robot);
  ASSERT_TRUE(agent.start().ok);
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(agent.tick().ok);
  EXPECT_EQ(agent.telemetryViewsBuilt(), 0);
  Recorder rec;  // attached later: views from then on only, detached again: none
  agent.setTelemetryListener(&rec);
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(agent.tick().ok);
  agent.setTelemetryListener(nullptr);
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(agent.tick().ok);
  EXPECT_EQ(agent.telemetryViewsBuilt(), 5);
  EXPECT_EQ(rec.ticks, 5);
}

TEST(Telemetry, AHandedBackTableIsUsedFromTheNextFrame) {
  const hal::Yuv colour{120, 100, 100};
  CameraRobot robot(colour);
  Agent agent(visionConfig(), robot);
  Recorder rec;
  agent.setTelemetryListener(&rec);
  ASSERT_TRUE(agent.start().ok);
  ASSERT_TRUE(agent.tick().ok);  // frame 0 with the shipped table
  const std::uint8_t before = rec.label_a.at(10, 10);
  auto table = std::make_shared<perception::ColorTable>(agent.vision()->colorTable());
  (*table)[perception::ColorTable::index(colour.y, colour.u, colour.v)] =
      perception::color::kObstacle;
  ASSERT_NE(before, perception::color::kObstacle);
  rec.table = table;
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(agent.tick().ok);  // the next frame comes at read 3
  EXPECT_EQ(rec.label_a.at(10, 10), perception::color::kObstacle);
  EXPECT_EQ(agent.vision()->colorTable(), *table);
}

}  // namespace
}  // namespace turf::agents
