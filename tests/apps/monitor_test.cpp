// The monitor library without a browser (issue 14): run control (pause, step, resume, pacing
// on an injected clock; no sleeps), the MCAP writer read back by the reader, base64, the
// colour-table trainer's click and undo.
#include <gtest/gtest.h>

#include <thread>

#include "../perception/synthetic_frames.hpp"
#include "turf/monitor/foxglove.hpp"
#include "turf/monitor/mcap.hpp"
#include "turf/monitor/playback.hpp"
#include "turf/monitor/trainer.hpp"

namespace turf::monitor {
namespace {

/// A clock that jumps to whatever time is waited for.
class JumpClock final : public Clock {
 public:
  double nowS() override { return now_s; }
  void waitUntil(double t_s, std::unique_lock<std::mutex>&, std::condition_variable&) override {
    waited_s += t_s - now_s;
    now_s = t_s;
  }
  double now_s = 100.0, waited_s = 0.0;
};

TEST(Playback, PausedOnlyStepsLetTicksThrough) {
  JumpClock clock;
  Playback p(clock, /*paused=*/true);
  EXPECT_FALSE(p.ready());
  p.step(2);
  EXPECT_TRUE(p.ready());
  EXPECT_TRUE(p.waitTurn(0.00));
  EXPECT_TRUE(p.waitTurn(0.01));
  EXPECT_FALSE(p.ready());
  EXPECT_EQ(p.state().ticks, 2);
  p.resume();
  EXPECT_TRUE(p.ready());
  p.quit();
  EXPECT_FALSE(p.waitTurn(0.02));
}

TEST(Playback, ResumeWakesAWaitingLoop) {
  JumpClock clock;
  Playback p(clock, true);
  std::thread loop([&] { EXPECT_TRUE(p.waitTurn(0.0)); });
  p.resume();  // before or after the loop started waiting: either way it goes on
  loop.join();
  EXPECT_EQ(p.state().ticks, 1);
}

TEST(Playback, SpeedPacesSimulatedTimeOnTheClock) {
  JumpClock clock;
  Playback p(clock, false, /*speed=*/2.0);
  for (int k = 0; k <= 100; ++k) ASSERT_TRUE(p.waitTurn(0.01 * k));
  EXPECT_NEAR(clock.waited_s, 0.5, 1e-9);  // 1 s simulated at 2x real time
  p.setSpeed(0.0);
  const double before = clock.waited_s;
  for (int k = 101; k <= 200; ++k) ASSERT_TRUE(p.waitTurn(0.01 * k));
  EXPECT_EQ(clock.waited_s, before);  // unpaced
}

TEST(Mcap, WrittenFileReadsBack) {
  const std::string path = perception::testing::tempPath(".mcap");
  {
    McapWriter w(path, "test");
    w.addMetadata("turf.run", {{"seed", "7"}});
    const auto s = w.addSchema(kLog, "jsonschema", jsonSchema(kLog));
    const auto c = w.addChannel(s, "/log", "json", {{"robot", "r0"}});
    for (int k = 0; k < 3; ++k) w.write(c, 1000u * k, "{\"k\":" + std::to_string(k) + "}");
    EXPECT_THROW(w.write(99, 0, "{}"), McapError);
    w.close();
  }
  const McapFile f = readMcap(path);
  EXPECT_TRUE(f.complete);
  ASSERT_NE(f.channel("/log"), nullptr);
  EXPECT_EQ(f.channel("/log")->metadata.at("robot"), "r0");
  EXPECT_EQ(f.schemas.at(f.channel("/log")->schema_id).name, "foxglove.Log");
  ASSERT_EQ(f.messages.size(), 3u);
  EXPECT_EQ(f.messages[2].data, "{\"k\":2}");
  EXPECT_EQ(f.messages[2].log_time_ns, 2000u);
  EXPECT_EQ(f.metadata.at("turf.run").at("seed"), "7");
  EXPECT_THROW(readMcap(path + ".missing"), McapError);
}

TEST(Mcap, Crc32AndBase64MatchTheStandards) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);  // the CRC-32 check value
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Decode("Zm8="), "fo");
  EXPECT_THROW(base64Decode("Zm8"), std::invalid_argument);
}

TEST(TableTrainer, AClickRelabelsItsColourAndUndoRestores) {
  const hal::Yuv field{120, 100, 100};
  auto frame = std::make_shared<const hal::CameraFrame>(
      perception::testing::makeFrame(64, 48, [&](int, int) { return field; }));
  perception::ColorTable base;
  TableTrainer t(base);
  const auto i = perception::ColorTable::index(field.y, field.u, field.v);
  EXPECT_EQ(t.click({frame, 5, 5, 14, perception::color::kObstacle, true}), 64 * 48);
  EXPECT_EQ(t.table()[i], perception::color::kObstacle);
  EXPECT_TRUE(t.undo());
  EXPECT_EQ(t.table()[i], 0);
  EXPECT_FALSE(t.undo());
  EXPECT_EQ(t.click({frame, 500, 5, 14, perception::color::kObstacle, true}), 0);  // outside
}

}  // namespace
}  // namespace turf::monitor
