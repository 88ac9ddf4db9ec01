// `turf run [SCENARIO] --start S --seed N --out DIR [--via-bus [--protocol 1|2]]`: one headless
// episode, one result line; --via-bus runs the agent through the Dynamixel HAL on a pty.
#include <algorithm>
#include <cstdio>
#include <string>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/apps/serial_bus_bridge.hpp"
#include "turf/core/atomic_file.hpp"
#include "turf/hal/dynamixel/stop_signal.hpp"
#include "turf/scenarios/episode.hpp"
#include "turf/scenarios/episode_outputs.hpp"

namespace turf::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string start;
  std::string seed = "1";
  std::string out;
  std::string planner;
  std::string lut;
  std::string duration;
  std::string frames_every;
  std::string fidelity;
  std::string camera;
  std::string behaviour;
  bool save_frames = false;
  bool via_bus = false;
  int protocol = 1;
  std::vector<std::string> params;
  apps::MonitorFlags monitor;
};

void printBus(const apps::SerialBusStats& b, int protocol) {
  std::fprintf(stderr,
               "turf: serial bus %s (protocol %d.0): %lld cycles, bulk read + sync write "
               "mean %.2f ms max %.2f ms, %llu timeouts, %llu corrupt\n",
               b.port.c_str(), protocol, static_cast<long long>(b.cycles), 1e3 * b.mean_cycle_s,
               1e3 * b.max_cycle_s, static_cast<unsigned long long>(b.timeouts),
               static_cast<unsigned long long>(b.corrupt));
}

void run(const RunArgs& a) {
  // everything the user gave is checked before the world is built
  scenarios::Scenario s = loadScenarioArg(a.scenario);
  applyFidelityFlag(s, a.fidelity);
  applyCameraFlag(s, a.camera);
  scenarios::EpisodeOptions o;
  o.start = a.start;
  scenarios::findStart(s, a.start);
  o.seed = scenarios::parseSeed(a.seed, "--seed");
  o.overrides = agentOverrides(a.planner, a.params, a.lut);
  applyBehaviourFlag(s, a.behaviour, o.overrides);
  scenarios::makeAgentConfig(s, scenarios::findStart(s, a.start), o.overrides, o.seed);
  if (!a.duration.empty()) o.duration_s = durationFlag(a.duration);
  if (!a.frames_every.empty() && !a.save_frames)
    throw core::ConfigError("--frames-every: needs --frames (and --out)");
  if (a.save_frames && a.out.empty()) throw core::ConfigError("--frames: needs --out DIR");
  if (a.save_frames)
    o.frame_interval_s = a.frames_every.empty()
                             ? 1.0
                             : numberFlag(a.frames_every, "--frames-every", 0.01, 3600, "s");
  // from here on SIGINT/SIGTERM stop the run cleanly instead of killing it
  hal::dynamixel::StopSignal stop;
  o.stop = [&stop] { return stop.requested(); };
  if (!a.out.empty()) core::requireWritableDirectory(a.out, "--out");
  std::optional<apps::SerialBusStats> bus;
  if (a.via_bus) {
    apps::SerialBusOptions b;
    b.protocol = a.protocol == 2 ? hal::dynamixel::Protocol::V2 : hal::dynamixel::Protocol::V1;
    o.backend = apps::serialBusBackendFactory(b);
    o.after_run = [&bus](const scenarios::Backend& be) {
      bus = static_cast<const apps::SerialBusBackend&>(be).stats(0);
    };
  }
  const hal::Pose2 start_pose = scenarios::findStart(s, a.start);
  std::vector<monitor::MonitorRobot> robots{{"robot0", start_pose, true}};
  for (const auto& m : s.movers) robots.push_back({m.name, m.start, false});
  apps::Monitoring monitoring(a.monitor, robots,
                              {{"command", "run"},
                               {"scenario", a.scenario},
                               {"scenario_source", s.source},
                               {"start", a.start},
                               {"seed", a.seed},
                               {"lut", a.lut},
                               {"planner", a.planner}},
                              o.stop);
  o.hooks = monitoring.hooks();
  const scenarios::EpisodeResult r = scenarios::runEpisode(s, o);
  std::printf("%s\n", scenarios::resultLine(r).c_str());
  std::fflush(stdout);
  std::fprintf(
      stderr, "turf: %.2f s simulated in %.2f s wall (real-time factor %.1f), %ld frames\n",
      r.sim_time_s, r.wall_time_s, r.sim_time_s / std::max(1e-9, r.wall_time_s), r.camera_frames);
  if (bus) printBus(*bus, a.protocol);
  if (!a.out.empty()) {
    scenarios::writeEpisodeOutputs(s, r, a.out);
    std::fprintf(stderr, "turf: wrote %s/{pose_log.csv,path.png,result.json%s}\n", a.out.c_str(),
                 r.frames.empty() ? "" : ",frames/");
  }
  monitoring.finish(r.sim_time_s, scenarios::resultLine(r));
  if (r.stopped) throw Interrupted{stop.signalNumber() ? stop.signalNumber() : 2};
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one episode headless and print: outcome, time to goal, path length, minimum "
      "clearance, contacts.\nExample: turf run scenarios/slalom.yaml --start center "
      "--seed 1 --out out/run1");
  cmd->add_option("scenario", args->scenario,
                  "Scenario file (YAML). Default: the embedded slalom scenario");
  cmd->add_option("--start", args->start,
                  "Named start of the scenario (slalom: center, left, right)");
  cmd->add_option("--seed", args->seed,
                  "Episode seed, an integer in [0, 2^63-1]; same scenario + seed = same episode")
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "Directory for pose_log.csv, path.png, result.json, frames/ (checked at start)");
  cmd->add_option("--planner", args->planner, "Planner by name (overrides the scenario's)");
  cmd->add_option("--planner-param", args->params,
                  "Planner parameter KEY=VALUE, repeatable (e.g. repulsion_range_m=0.3)");
  cmd->add_option("--lut", args->lut, "Colour table file (overrides the scenario's)");
  cmd->add_option("--duration", args->duration,
                  "Timeout in simulated seconds, 0.1..3600 (overrides the scenario's)");
  cmd->add_option("--fidelity", args->fidelity, kFidelityHelp);
  cmd->add_option("--camera", args->camera, kCameraHelp);
  cmd->add_option("--behaviour", args->behaviour, kBehaviourHelp);
  cmd->add_flag("--frames", args->save_frames, "Save camera frames as PNG into DIR/frames/");
  cmd->add_option("--frames-every", args->frames_every,
                  "With --frames: seconds between saved frames (default 1)");
  cmd->add_flag("--via-bus", args->via_bus,
                "Drive the simulated servos through the Dynamixel HAL over an emulated bus on a "
                "pseudo-terminal (the real-robot code path; docs/hardware.md)");
  cmd->add_option("--protocol", args->protocol,
                  "With --via-bus: 1 (20 MX-28 + CM-730, 1 Mbps) or 2 (20 XM430, 2 Mbps)")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  addMonitorFlags(cmd, args->monitor);
  cmd->callback([args] { run(*args); });
}

}  // namespace turf::cli
