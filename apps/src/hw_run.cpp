// runOnHardware (see hw_run.hpp): the same Agent and runner as in simulation, on a DynamixelRobot.
#include "turf/apps/hw_run.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "turf/agents/agent.hpp"
#include "turf/hal/dynamixel/camera.hpp"

namespace turf::apps {
namespace dxl = hal::dynamixel;
using scenarios::Scenario;

namespace {

bool isDevice(const std::string& source) {
  if (source.rfind("/dev/", 0) == 0) return true;
  return !source.empty() && std::isdigit(static_cast<unsigned char>(source[0])) &&
         source.find_first_not_of("0123456789") == std::string::npos;
}

std::unique_ptr<dxl::CameraSource> openCameraOrThrow(const std::string& source) {
  if (source.empty()) return nullptr;
  dxl::CameraOptions o;
  o.background_thread = isDevice(source);  // files are read in grab(): one frame per call
  auto cam = dxl::openCamera(source, o);
  if (!cam) throw std::runtime_error(cam.error());
  return std::move(cam.value());
}

dxl::DynamixelRobotConfig robotConfig(const Scenario& scenario, const HwRunOptions& o) {
  dxl::DynamixelRobotConfig c =
      o.protocol == dxl::Protocol::V1 ? dxl::darwinOpConfig(o.port) : dxl::op3LikeConfig(o.port);
  if (o.baud_bps > 0) c.timing.baud_bps = o.baud_bps;
  c.timing.margin_us = o.deadline_margin_s * 1e6;
  c.model = scenario.world.model;
  c.cycle.period_s = o.period_s;
  c.stop_requested = o.stop;
  return c;
}

void countStale(const dxl::DynamixelRobot& robot, const hal::RobotModel& model, HwRunResult* r) {
  const auto& bindings = robot.cycle().bindings();
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    if (robot.cycle().readings()[i].health == hal::JointHealth::Fresh) continue;
    ++r->stale_joints;
    r->stale_list += (r->stale_list.empty() ? "" : ", ") + std::to_string(bindings[i].dxl_id) +
                     " (" + std::string(model.joint(bindings[i].joint).name) + ")";
  }
}

}  // namespace

HardwareBackend::HardwareBackend(hal::Robot& robot, dxl::Clock& clock, double period_s)
    : robot_(robot),
      clock_(clock),
      period_(dxl::secondsToNanos(period_s)),
      t0_(clock.now()),
      next_(t0_),
      tick_begin_(t0_) {}

void HardwareBackend::advance() {
  const dxl::Nanos done = clock_.now();
  const double took_s = dxl::nanosToSeconds(done - tick_begin_);
  ++stats_.ticks;
  total_tick_s_ += took_s;
  stats_.max_tick_s = std::max(stats_.max_tick_s, took_s);
  next_ += period_;
  if (done > next_) {  // overrun: start a new schedule now instead of bursting to catch up
    ++stats_.overruns;
    next_ = done;
  }
  clock_.sleepUntil(next_);
  tick_begin_ = clock_.now();
}

double HardwareBackend::timeS() const {
  return dxl::nanosToSeconds(clock_.now() - t0_);
}

dxl::ControlLoopStats HardwareBackend::stats() const {
  dxl::ControlLoopStats s = stats_;
  s.mean_tick_s = s.ticks > 0 ? total_tick_s_ / static_cast<double>(s.ticks) : 0.0;
  s.elapsed_s = timeS();
  return s;
}

HwRunResult runOnHardware(const Scenario& scenario, const HwRunOptions& options,
                          dxl::Clock& clock) {
  // configuration first: a bad override is refused before the port is touched
  const hal::Pose2 start = scenarios::findStart(scenario, options.start);
  agents::AgentConfig ac =
      scenarios::makeAgentConfig(scenario, start, options.overrides, options.seed);
  dxl::DynamixelRobotConfig config = robotConfig(scenario, options);
  ac.model = config.model;
  // the GameController listener is bound before the port is opened (a bad number or a busy
  // port is refused before the robot moves)
  hal::gamecontroller::SteadyClock gc_clock;
  std::unique_ptr<RobotGameControl> game;
  if (options.game_control) {
    auto g = RobotGameControl::open(gc_clock, *options.game_control);
    if (!g) throw std::runtime_error("--gamecontroller: " + g.error());
    game = std::move(g.value());
    ac.team_number = options.game_control->team_number;
    ac.player_number = options.game_control->player_number;
  }
  dxl::SerialOptions serial;
  serial.require_low_latency = !options.allow_slow_latency;
  auto opened = dxl::DynamixelRobot::open(options.port, serial, config, clock,
                                          openCameraOrThrow(options.camera));
  if (!opened) throw std::runtime_error(opened.error());
  dxl::DynamixelRobot& robot = *opened.value();

  HardwareBackend backend(robot, clock, options.period_s);
  scenarios::RunOptions ro;
  ro.duration_s = options.duration_s > 0 ? options.duration_s : 1e12;
  ro.pose_log_rate_hz = scenario.limits.pose_log_rate_hz;
  ro.starts = {start};
  ro.stop = options.stop;
  ro.hooks = options.hooks;
  if (game) ro.game_state = [&game](double) { return &game->update(); };
  scenarios::Runner runner(backend, {ac}, ro);
  const scenarios::RunResult run = runner.run();

  HwRunResult r;
  r.robot = robot.name();
  r.loop = backend.stats();
  // a failure while a stop was requested is the robot honouring the stop (torque off first)
  const bool stop_requested = options.stop && options.stop();
  r.loop.stopped = run.stopped || (run.failure && stop_requested);
  r.loop.failed = run.failure && !stop_requested;
  if (r.loop.failed) r.loop.message = *run.failure;
  countStale(robot, config.model, &r);
  const dxl::CycleStats& cs = robot.cycle().stats();
  r.mean_read_s = cs.reads > 0 ? cs.total_read_s / static_cast<double>(cs.reads) : 0.0;
  r.max_read_s = cs.max_read_s;
  r.camera_frames = run.robots.at(0).telemetry.frames;
  r.poses = run.robots.at(0).poses;
  if (game) {
    r.gc_packets = game->receiver().stats().accepted;
    r.gc_dropped = game->receiver().stats().droppedTotal();
    r.gc_status_sent = game->statusSent();
    r.gc_last_state = run.robots.at(0).telemetry.game_reason;
  }
  return r;
}

std::string hwResultLine(const HwRunResult& r) {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "robot=%s ticks=%lld elapsed_s=%.2f tick_mean_ms=%.2f tick_max_ms=%.2f overruns=%lld "
      "bus_read_mean_ms=%.2f bus_read_max_ms=%.2f stale_joints=%d frames=%ld end=%s",
      r.robot.c_str(), static_cast<long long>(r.loop.ticks), r.loop.elapsed_s,
      1e3 * r.loop.mean_tick_s, 1e3 * r.loop.max_tick_s, static_cast<long long>(r.loop.overruns),
      1e3 * r.mean_read_s, 1e3 * r.max_read_s, r.stale_joints, r.camera_frames,
      r.loop.failed ? "failed" : (r.loop.stopped ? "stopped" : "duration"));
  std::string line = buf;
  if (!r.stale_list.empty()) line += " stale=" + r.stale_list;
  if (!r.gc_last_state.empty())
    line += " gc_packets=" + std::to_string(r.gc_packets) +
            " gc_dropped=" + std::to_string(r.gc_dropped) +
            " gc_status_sent=" + std::to_string(r.gc_status_sent) + " gc_last=\"" +
            r.gc_last_state + "\"";
  if (r.loop.failed) line += " error=\"" + r.loop.message + "\"";
  return line;
}

}  // namespace turf::apps
