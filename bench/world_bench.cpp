// World benchmarks: one rendered 320x240 head-camera frame (render + read-back +
// hal::rgbToYuyv; and the same through the HAL, where the world packs YUYV itself), a
// physics-only tick (servos, posing, Bullet substeps, contacts; no camera due), and full
// ticks with cameras at 30 Hz for 1 and 4 robots. Real-time factor = 10 ms / time per tick.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "turf/hal/yuyv.hpp"
#include "turf/world/world.hpp"

namespace {

using namespace turf;

world::WorldSpec benchSpec(int robots) {
  world::WorldSpec spec;
  for (int i = 0; i < robots; ++i) {
    world::RobotSpec r;
    r.name = "robot" + std::to_string(i);
    r.start = {-3.0 + 0.6 * i, 0.8 * (i % 2), 0.0};
    spec.robots.push_back(r);
  }
  for (int k = 0; k < 10; ++k) {  // the paper's barrier of 10 posts, 0.8 m apart
    world::PostSpec p;
    p.position_m = {0.0, -3.6 + 0.8 * k};
    spec.posts.push_back(p);
  }
  spec.ball.position_m = {-1.0, 0.2};
  return spec;
}

/// Commands of a gentle in-place sway (hip roll and head pan), like an agent's tick.
hal::Commands sway(const hal::RobotModel& m, int tick) {
  auto q = world::standingPosture(m);
  q[hal::index(hal::JointId::LHipRoll)] += 0.05 * std::sin(0.1 * tick);
  q[hal::index(hal::JointId::RHipRoll)] += 0.05 * std::sin(0.1 * tick);
  q[hal::index(hal::JointId::HeadPan)] = 0.6 * std::sin(0.05 * tick);
  q[hal::index(hal::JointId::HeadTilt)] = 0.4;
  hal::Commands c;
  for (int j = 0; j < hal::kJointCount; ++j) c.joints[j] = {q[j], true};
  return c;
}

/// Labels a run with its real-time factor as a plain number (a benchmark counter would print
/// it as a rate with an SI prefix, "1.3k/s"): simulated 10 ms per tick over the wall time.
void labelRealTimeFactor(benchmark::State& state, int ticks, double wall_s) {
  char label[64];
  std::snprintf(label, sizeof label, "rtf=%.0f", wall_s > 0.0 ? 0.01 * ticks / wall_s : 0.0);
  state.SetLabel(label);
}

void tick(world::World& w, int k) {
  for (int i = 0; i < w.robotCount(); ++i) {
    w.robot(i).read();
    w.robot(i).write(sway(w.spec().model, k));
  }
  w.step();
}

void BM_WorldRenderFrame320x240(benchmark::State& state) {
  world::World w(benchSpec(1), 1);
  for (auto _ : state) {
    const world::RgbImage img = w.renderCamera(0);
    auto yuyv = hal::rgbToYuyv(img.rgb, img.width, img.height);
    benchmark::DoNotOptimize(yuyv.data());
  }
  state.SetLabel(w.rendererName());
}
BENCHMARK(BM_WorldRenderFrame320x240)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WorldFrameThroughHal(benchmark::State& state) {
  // A camera frame due every tick: one step = physics + render + read-back + YUYV packing.
  world::WorldSpec spec = benchSpec(1);
  spec.model.camera.frame_rate_hz = 100.0;
  world::World w(spec, 1);
  w.robot(0).activate();
  int k = 0;
  for (auto _ : state) tick(w, k++);
}
BENCHMARK(BM_WorldFrameThroughHal)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Camera realism switches of BM_WorldFrameRealism, by benchmark argument.
const char* const kRealismNames[] = {"ideal",      "shading",    "noise",       "exposure",
                                     "distortion", "vignetting", "motion_blur", "all"};

world::CameraRealismSpec realismArm(int arm) {
  const world::CameraRealismSpec all = world::realisticCamera();
  world::CameraRealismSpec c;  // ideal
  switch (arm) {
    case 1:
      c.shading = true;
      break;
    case 2:
      c.noise_std = all.noise_std;
      break;
    case 3:
      c.exposure_std = all.exposure_std;
      c.white_balance_std = all.white_balance_std;
      c.exposure_drift_std = all.exposure_drift_std;
      break;
    case 4:
      c.distortion_k1 = all.distortion_k1;
      c.distortion_k2 = all.distortion_k2;
      break;
    case 5:
      c.vignetting = all.vignetting;
      break;
    case 6:
      c.motion_blur_exposure_s = all.motion_blur_exposure_s;
      break;
    case 7:
      c = all;
      break;
    default:
      break;
  }
  return c;
}

void BM_WorldFrameRealism(benchmark::State& state) {
  // Issue 12's speed target: the camera's cost per frame (render + read-back + realism + YUYV,
  // the world's render stage) with each realism switch alone and all on, against the ideal
  // camera measured in the same run (argument 0 of each head motion runs first). A frame is due
  // every tick; the head pans (second argument 1: motion blur has work to do) or holds still
  // (0: the camera moves only with the walk's sway).
  static double ideal_ms[2] = {0.0, 0.0};
  const int arm = static_cast<int>(state.range(0));
  const int pan = static_cast<int>(state.range(1));
  world::WorldSpec spec = benchSpec(1);
  spec.model.camera.frame_rate_hz = 100.0;
  spec.camera = realismArm(arm);
  world::World w(spec, 1);
  w.robot(0).activate();
  int k = 0;
  const auto step = [&] {
    if (pan == 1) {
      tick(w, k++);
    } else {
      w.robot(0).read();
      w.robot(0).write(sway(w.spec().model, 0));
      w.step();
    }
  };
  for (int i = 0; i < 20; ++i) step();  // warm up: blur needs a previous frame
  const world::WorldStageTimes before = w.stageTimes();
  for (auto _ : state) step();
  const world::WorldStageTimes& after = w.stageTimes();
  const double frames = static_cast<double>(after.frames - before.frames);
  const double ms = frames > 0 ? 1e3 * (after.render_s - before.render_s) / frames : 0.0;
  if (arm == 0) ideal_ms[pan] = ms;
  state.counters["camera_ms"] = ms;
  if (ideal_ms[pan] > 0.0) state.counters["x_ideal"] = ms / ideal_ms[pan];
  state.SetLabel(std::string(kRealismNames[arm]) + (pan == 1 ? ", head panning" : ", head still"));
}
BENCHMARK(BM_WorldFrameRealism)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {1}})
    ->Args({0, 0})
    ->Args({7, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_WorldPhysicsStep(benchmark::State& state) {
  // Robots not activated: their cameras are not rendered, everything else runs.
  world::World w(benchSpec(static_cast<int>(state.range(0))), 1);
  int k = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) w.step(), ++k;
  labelRealTimeFactor(state, k,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}
BENCHMARK(BM_WorldPhysicsStep)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WorldFullStep(benchmark::State& state) {
  world::World w(benchSpec(static_cast<int>(state.range(0))), 1);
  for (int i = 0; i < w.robotCount(); ++i) w.robot(i).activate();
  int k = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) tick(w, k++);
  labelRealTimeFactor(state, k,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}
BENCHMARK(BM_WorldFullStep)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
