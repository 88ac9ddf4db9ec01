// `turf hw scan`, `turf hw set-return-delay`, `turf hw run` and `turf servo-emulator`: the
// Dynamixel HAL on the command line. `turf hw scan --port DEV [--protocol 1|2] [--baud B]` pings
// every ID and lists ID, model and firmware. `turf hw set-return-delay --port DEV --ids 1-20,200
// --value 0` writes Return Delay Time (EEPROM) and reads it back. `turf hw run SCENARIO --port
// DEV [--camera SRC]` runs the agent on the robot (scenarios/hw_run.hpp). `turf servo-emulator
// --pty [...]` serves an emulated bus (control tables, motion, fault injection) on a new
// pseudo-terminal, prints its path, and runs until SIGINT/SIGTERM or --duration-s.
// References: ROBOTIS e-Manual Protocol 1.0/2.0 and Return Delay Time; docs/hardware.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "turf/apps/hw_run.hpp"
#include "turf/hal/dynamixel/bus.hpp"
#include "turf/hal/dynamixel/emulator.hpp"
#include "turf/hal/dynamixel/posix_serial.hpp"
#include "turf/hal/dynamixel/servo_setup.hpp"
#include "turf/hal/dynamixel/stop_signal.hpp"

namespace turf::cli {
namespace {

namespace dxl = turf::hal::dynamixel;

struct ScanArgs {
  std::string port;
  int protocol = 1;
  int baud = 1'000'000;
  std::string ids;
  bool allow_slow_latency = false;
  bool power_on = false;
  double slack_ms = 5.0;
};

struct ReturnDelayArgs {
  std::string port;
  int protocol = 1;
  int baud = 0;
  std::string ids;
  int value = 0;
  bool power_on = false;
  bool allow_slow_latency = false;
  double slack_ms = 5.0;
};

struct EmulatorArgs {
  bool pty = false;
  int protocol = 1;
  int baud = 1'000'000;
  std::string ids = "1-20";
  std::string model;
  bool cm730 = false;
  std::vector<std::string> faults;
  double duration_s = 0.0;
  bool no_pacing = false;
  int return_delay = 0;
  int status_return_level = 2;
};

struct HwRunArgs {
  apps::MonitorFlags monitor;
  std::string scenario;
  std::string port;
  int protocol = 1;
  int baud = 0;
  std::string camera;
  std::string start;
  std::string planner;
  std::vector<std::string> params;
  std::string lut;
  std::string seed = "1";
  std::string duration;
  bool allow_slow_latency = false;
  double slack_ms = 0.5;
  bool gamecontroller = false;
  int team_number = -1;
  int player_number = -1;
  std::string gc_revision;
  int gc_port = 3838;
  int status_port = 3939;
};

dxl::Protocol protocolOf(int p) {
  return p == 2 ? dxl::Protocol::V2 : dxl::Protocol::V1;
}

std::string modelName(dxl::Protocol p, std::uint16_t number) {
  if (const dxl::ServoModel* m = dxl::findModel(p, number)) return std::string(m->name);
  if (p == dxl::Protocol::V1 && number == dxl::Cm730Layout{}.model_number) return "CM-730";
  return "unknown";
}

/// An open port and a bus on it whose deadlines allow the slowest Return Delay Time.
struct OpenBus {
  std::unique_ptr<dxl::SerialPort> port;
  std::unique_ptr<dxl::DynamixelBus> bus;
};

OpenBus openBus(const std::string& path, dxl::Protocol p, int baud, bool allow_slow_latency,
                double slack_ms, dxl::Clock& clock) {
  dxl::SerialOptions o;
  o.baud_bps = baud;
  o.require_low_latency = !allow_slow_latency;
  auto port = dxl::SerialPort::open(path, o, clock);
  if (!port) throw std::runtime_error(port.error());
  const dxl::SerialInfo& info = port.value()->info();
  if (!info.notes.empty()) std::fprintf(stderr, "%s", info.notes.c_str());
  dxl::BusTiming t;
  t.baud_bps = baud;
  t.latency_allowance_us = 1000.0 * info.latency_timer_ms.value_or(1);
  t.return_delay_us = dxl::kMaxReturnDelayUs;  // the factory 250 x 2 us must not hide servos
  t.margin_us = 1000.0 * slack_ms;
  OpenBus ob;
  ob.port = std::move(port.value());
  ob.bus = std::make_unique<dxl::DynamixelBus>(*ob.port, p, t);
  return ob;
}

/// DARwIn-OP: the servos answer only once the CM-730 has switched DXL power on.
void powerOn(dxl::DynamixelBus& bus, dxl::Clock& clock) {
  const dxl::Cm730Layout cm;
  const std::uint8_t on = 1;
  auto r = bus.write(cm.id, cm.dxl_power.address, std::span(&on, 1));
  if (!r) throw std::runtime_error("CM-730 (ID 200) did not switch DXL power on: " + r.error());
  clock.sleepUntil(clock.now() + std::chrono::milliseconds(300));
}

void scan(const ScanArgs& a) {
  const dxl::Protocol p = protocolOf(a.protocol);
  std::vector<std::uint8_t> ids;
  if (a.ids.empty()) {
    for (int id = 0; id <= 252; ++id) ids.push_back(static_cast<std::uint8_t>(id));
  } else {
    auto parsed = dxl::parseIdList(a.ids);
    if (!parsed) throw CLI::ValidationError("--ids", parsed.error());
    ids = parsed.value();
  }
  dxl::SteadyClock clock;
  OpenBus ob = openBus(a.port, p, a.baud, a.allow_slow_latency, a.slack_ms, clock);
  dxl::DynamixelBus& bus = *ob.bus;
  const dxl::SerialInfo& info = ob.port->info();
  if (a.power_on) powerOn(bus, clock);
  std::printf("%-4s %-7s %-12s %s\n", "ID", "model#", "model", "firmware");
  int found = 0;
  for (std::uint8_t id : ids) {
    auto r = bus.ping(id);
    if (!r && (r.error().find("transport error") != std::string::npos ||
               r.error().find("write to") != std::string::npos))
      throw std::runtime_error("lost " + a.port + " during the scan: " + r.error());
    if (!r) continue;
    ++found;
    if (!r->modelKnown()) {
      std::printf("%-4d %-7s %-12s %s\n", r->id, "?", "?", "?");
      std::fprintf(stderr, "turf: ID %d %s\n", r->id, r->model_error.c_str());
    } else {
      std::printf("%-4d %-7d %-12s %d\n", r->id, r->model_number,
                  modelName(p, r->model_number).c_str(), r->firmware);
    }
    std::fflush(stdout);
  }
  std::fprintf(
      stderr, "turf: %d device(s) on %s (protocol %d.0, %d baud, latency timer %s)\n", found,
      a.port.c_str(), a.protocol, a.baud,
      info.latency_timer_ms ? (std::to_string(*info.latency_timer_ms) + " ms").c_str() : "n/a");
  if (found == 0)
    throw std::runtime_error("no Dynamixel answered on " + a.port +
                             ": check power, wiring, --baud and --protocol (docs/hardware.md)");
}

void setReturnDelay(const ReturnDelayArgs& a) {
  const dxl::Protocol p = protocolOf(a.protocol);
  auto ids = dxl::parseIdList(a.ids);
  if (!ids) throw CLI::ValidationError("--ids", ids.error());
  const int baud = a.baud > 0 ? a.baud : (p == dxl::Protocol::V1 ? 1'000'000 : 2'000'000);
  dxl::SteadyClock clock;
  OpenBus ob = openBus(a.port, p, baud, a.allow_slow_latency, a.slack_ms, clock);
  if (a.power_on) powerOn(*ob.bus, clock);
  const auto changes =
      dxl::setReturnDelayTime(*ob.bus, ids.value(), static_cast<std::uint8_t>(a.value));
  int failed = 0;
  for (const dxl::ReturnDelayChange& c : changes) {
    if (!c.ok()) {
      ++failed;
      std::printf("ID %-3d %-11s FAILED: %s\n", c.id, c.model.c_str(), c.error.c_str());
      continue;
    }
    std::printf("ID %-3d %-11s Return Delay Time (address %d): %s -> %d (%d us)%s\n", c.id,
                c.model.c_str(), c.address, c.before >= 0 ? std::to_string(c.before).c_str() : "?",
                c.after, 2 * c.after, c.torque_turned_off ? "; torque was on and is now off" : "");
  }
  std::fflush(stdout);
  std::fprintf(stderr, "turf: Return Delay Time %d set on %zu of %zu device(s) on %s\n", a.value,
               changes.size() - static_cast<std::size_t>(failed), changes.size(), a.port.c_str());
  if (failed > 0)
    throw std::runtime_error(std::to_string(failed) +
                             " device(s) not changed (see above); check power (--power-on on a "
                             "DARwIn-OP), --baud and --protocol");
}

void serveEmulator(const EmulatorArgs& a) {
  if (!a.pty) throw CLI::ValidationError("--pty", "only --pty is supported: give --pty");
  const dxl::Protocol p = protocolOf(a.protocol);
  auto ids = dxl::parseIdList(a.ids);
  if (!ids) throw CLI::ValidationError("--ids", ids.error());
  const dxl::ServoModel* model = a.model.empty()
                                     ? (p == dxl::Protocol::V1 ? &dxl::mx28() : &dxl::xm430W350())
                                     : dxl::findModel(a.model);
  if (!model)
    throw CLI::ValidationError("--model", "unknown model '" + a.model + "' (MX-28, XM430-W350)");
  if (model->protocol != p)
    throw CLI::ValidationError("--model", std::string(model->name) + " does not speak protocol " +
                                              std::to_string(a.protocol) + ".0");
  if (a.cm730 && p != dxl::Protocol::V1)
    throw CLI::ValidationError("--cm730", "the CM-730 speaks protocol 1.0 only");
  dxl::EmulatorConfig c;
  c.protocol = p;
  c.baud_bps = a.baud;
  c.pace_wire_time = !a.no_pacing;
  c.cm730 = a.cm730;
  c.return_delay_value = static_cast<std::uint8_t>(a.return_delay);
  c.status_return_level = static_cast<std::uint8_t>(a.status_return_level);
  std::vector<std::uint8_t> servo_ids;
  for (std::uint8_t id : ids.value())
    if (!(a.cm730 && id == dxl::Cm730Layout{}.id)) servo_ids.push_back(id);
  dxl::ServoBusEmulator emu(c, dxl::ServoBusEmulator::uniform(servo_ids, *model));
  for (const std::string& f : a.faults) {
    auto spec = dxl::parseFaultSpec(f);
    if (!spec) throw CLI::ValidationError("--fault", spec.error());
    emu.addFault(spec.value());
  }
  dxl::StopSignal stop;
  dxl::SteadyClock clock;
  auto master = dxl::PtyMaster::open(clock);
  if (!master) throw std::runtime_error(master.error());
  std::printf("%s\n", master.value()->slavePath().c_str());
  std::fflush(stdout);
  std::fprintf(
      stderr, "turf: emulating %zu x %s%s (protocol %d.0, %d baud%s) on %s; Ctrl-C to stop\n",
      servo_ids.size(), std::string(model->name).c_str(), a.cm730 ? " + CM-730" : "", a.protocol,
      a.baud, a.no_pacing ? ", unpaced" : "", master.value()->slavePath().c_str());
  dxl::EmulatorServer server(emu, *master.value());
  const dxl::Nanos until =
      a.duration_s > 0 ? clock.now() + dxl::secondsToNanos(a.duration_s) : dxl::Nanos::max();
  auto r = server.serve([&] { return stop.requested(); }, until);
  const dxl::EmulatorCounters n = emu.counters();
  std::fprintf(stderr,
               "turf: served %llu instructions, %llu replies, %llu faults applied, "
               "%llu bad bytes, %llu writes refused\n",
               static_cast<unsigned long long>(n.instructions),
               static_cast<unsigned long long>(n.replies),
               static_cast<unsigned long long>(n.faults_applied),
               static_cast<unsigned long long>(n.bad_bytes),
               static_cast<unsigned long long>(n.refused_writes));
  if (!r) throw std::runtime_error(r.error());
}

void runHw(const HwRunArgs& a) {
  const scenarios::Scenario s = loadScenarioArg(a.scenario);
  apps::HwRunOptions o;
  o.overrides = agentOverrides(a.planner, a.params, a.lut);
  o.seed = scenarios::parseSeed(a.seed, "--seed");
  if (!a.duration.empty()) o.duration_s = numberFlag(a.duration, "--duration", 0.01, 1e7, "s");
  // configuration is checked before the port is opened
  scenarios::makeAgentConfig(s, scenarios::findStart(s, a.start), o.overrides, o.seed);
  if (a.gamecontroller) {
    apps::RobotGameControlOptions g;
    g.team_number = a.team_number >= 0 ? a.team_number : s.gc_team_number;
    g.player_number = a.player_number >= 0 ? a.player_number : s.gc_player_number;
    if (g.team_number == 0 && a.team_number < 0)
      throw core::ConfigError(
          "--gamecontroller needs the robot's team number: --team-number N "
          "or gamecontroller.team_number in the scenario");
    if (g.player_number == 0 && a.player_number < 0)
      throw core::ConfigError(
          "--gamecontroller needs the robot's player number: "
          "--player-number N or gamecontroller.player_number in the scenario");
    if (!a.gc_revision.empty()) {
      g.revision = apps::parseRevision(a.gc_revision);
      if (!g.revision)
        throw core::ConfigError("--gamecontroller-revision: unknown revision '" + a.gc_revision +
                                "' (known: v19, v12)");
    }
    const std::string bad =
        apps::checkGameControlNumbers(g.team_number, g.player_number, g.revision);
    if (!bad.empty()) throw core::ConfigError(bad);
    g.listen = hal::gamecontroller::Endpoint::any(static_cast<std::uint16_t>(a.gc_port));
    g.status_port = static_cast<std::uint16_t>(a.status_port);
    o.game_control = g;
    std::fprintf(stderr,
                 "turf: obeying the GameController on UDP %d as team %d player %d (status to "
                 "the sender, port %d)\n",
                 a.gc_port, g.team_number, g.player_number, a.status_port);
  }
  dxl::StopSignal stop;
  dxl::SteadyClock clock;
  o.port = a.port;
  o.protocol = protocolOf(a.protocol);
  o.baud_bps = a.baud;
  o.camera = a.camera;
  o.start = a.start;
  o.allow_slow_latency = a.allow_slow_latency;
  o.deadline_margin_s = a.slack_ms * 1e-3;
  o.stop = [&stop] { return stop.requested(); };
  std::fprintf(stderr,
               "turf: running the %s agent on %s (protocol %d.0); Ctrl-C: torque off and stop\n",
               s.name.c_str(), a.port.c_str(), a.protocol);
  // the monitor and the recording see the same Agent as in simulation (no truth on hardware)
  apps::Monitoring monitoring(
      a.monitor, {{"robot0", scenarios::findStart(s, a.start), true}},
      {{"command", "hw run"}, {"scenario", a.scenario}, {"start", a.start}, {"port", a.port}},
      o.stop);
  o.hooks = monitoring.hooks();
  const apps::HwRunResult r = apps::runOnHardware(s, o, clock);
  std::printf("%s\n", apps::hwResultLine(r).c_str());
  std::fflush(stdout);
  monitoring.finish(0.0, apps::hwResultLine(r));
  if (r.loop.failed) throw std::runtime_error("the control loop stopped: " + r.loop.message);
  if (stop.requested() && stop.signalNumber()) throw Interrupted{stop.signalNumber()};
}

void addRun(CLI::App& hw) {
  auto a = std::make_shared<HwRunArgs>();
  CLI::App* cmd = hw.add_subcommand(
      "run",
      "Run the scenario's agent on a real robot (100 Hz, torque off on Ctrl-C).\n"
      "Example: turf hw run scenarios/slalom.yaml --port /dev/ttyUSB0 --camera /dev/video0");
  addMonitorFlags(cmd, a->monitor);
  cmd->add_option("scenario", a->scenario, "Scenario file (YAML). Default: the embedded slalom");
  cmd->add_option("--port", a->port, "Serial device (/dev/ttyUSB0, /dev/serial/by-id/..., a pty)")
      ->required();
  cmd->add_option("--protocol", a->protocol, "1: DARwIn-OP (MX-28 + CM-730); 2: OP3-like (XM430)")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  cmd->add_option("--baud", a->baud, "Line rate in bit/s (default 1000000 for 1, 2000000 for 2)")
      ->check(CLI::Range(9600, 10'500'000));
  cmd->add_option("--camera", a->camera,
                  "Camera: /dev/videoN, a device index, or an image/video file (default: none)");
  cmd->add_option("--start", a->start, "Start the scenario's goal is relative to");
  cmd->add_option("--planner", a->planner, "Planner by name (overrides the scenario's)");
  cmd->add_option("--planner-param", a->params,
                  "Planner parameter KEY=VALUE, repeatable (as for turf run)");
  cmd->add_option("--lut", a->lut, "Colour table file (overrides the scenario's)");
  cmd->add_option("--seed", a->seed, "Seed of the agent's random streams")->capture_default_str();
  cmd->add_option("--duration", a->duration, "Stop after S seconds (default: until Ctrl-C)");
  cmd->add_flag("--allow-slow-latency", a->allow_slow_latency,
                "Run even if the FTDI latency timer is above 1 ms (the 10 ms cycle will overrun)");
  cmd->add_option("--slack-ms", a->slack_ms,
                  "Extra wait per reply beyond wire time, Return Delay Time and USB latency (a "
                  "pty emulator on a busy host needs 5-20)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--gamecontroller", a->gamecontroller,
                "Obey a RoboCup GameController: listen on UDP 3838 (v19 or v12), answer with the "
                "robot's status on 3939; stand until the first packet; hold the last state and "
                "warn when packets stop");
  cmd->add_option(
      "--team-number", a->team_number,
      "GameController team number, 1..254 (else the scenario's gamecontroller.team_number)");
  cmd->add_option("--player-number", a->player_number,
                  "GameController player number, 1..20, 1..11 for v12 (else the scenario's)");
  cmd->add_option("--gamecontroller-revision", a->gc_revision,
                  "Accept only this revision: v19 or v12 (default: both)");
  cmd->add_option("--gamecontroller-port", a->gc_port, "UDP port of the game state (3838)")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--status-port", a->status_port, "UDP port of the status answers (3939)")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->callback([a] { runHw(*a); });
}

void addScan(CLI::App& hw) {
  auto a = std::make_shared<ScanArgs>();
  CLI::App* cmd =
      hw.add_subcommand("scan",
                        "Ping every ID on a Dynamixel bus and list ID, model and firmware.\n"
                        "Example: turf hw scan --port /dev/ttyUSB0 --protocol 1 --baud 1000000");
  cmd->add_option("--port", a->port, "Serial device (/dev/ttyUSB0, /dev/serial/by-id/..., a pty)")
      ->required();
  cmd->add_option("--protocol", a->protocol,
                  "Dynamixel protocol: 1 (MX-28, CM-730) or 2 (X series)")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  cmd->add_option("--baud", a->baud, "Line rate in bit/s (custom rates use termios2)")
      ->check(CLI::Range(9600, 10'500'000))
      ->capture_default_str();
  cmd->add_option("--ids", a->ids, "IDs to ping, e.g. 1-20,200 (default 0-252)");
  cmd->add_flag("--allow-slow-latency", a->allow_slow_latency,
                "Scan even if the FTDI latency timer is above 1 ms (warn instead of refusing)");
  cmd->add_option("--slack-ms", a->slack_ms,
                  "Extra wait per reply beyond wire time and latency (a loaded host or a pty "
                  "emulator needs some)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--power-on", a->power_on,
                "DARwIn-OP: switch servo power on through the CM-730 (ID 200) before scanning");
  cmd->callback([a] { scan(*a); });
}

void addSetReturnDelay(CLI::App& hw) {
  auto a = std::make_shared<ReturnDelayArgs>();
  CLI::App* cmd = hw.add_subcommand(
      "set-return-delay",
      "Write Return Delay Time (EEPROM: x 2 us, factory 250 = 500 us) to each ID and read it "
      "back.\n"
      "The HAL's 10 ms cycle needs 0. Address 5 on MX-28 and CM-730, 9 on X series (these are\n"
      "torqued off first: their EEPROM is writable only with torque off).\n"
      "Example: turf hw set-return-delay --port /dev/ttyUSB0 --power-on --ids 1-20,200 --value 0");
  cmd->add_option("--port", a->port, "Serial device (/dev/ttyUSB0, /dev/serial/by-id/..., a pty)")
      ->required();
  cmd->add_option("--protocol", a->protocol,
                  "Dynamixel protocol: 1 (MX-28, CM-730) or 2 (X series)")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  cmd->add_option("--baud", a->baud, "Line rate in bit/s (default 1000000 for 1, 2000000 for 2)")
      ->check(CLI::Range(9600, 10'500'000));
  cmd->add_option("--ids", a->ids, "Devices to change, e.g. 1-20,200")->required();
  cmd->add_option("--value", a->value, "Return Delay Time in 2 us units, 0..254")
      ->check(CLI::Range(0, 254))
      ->capture_default_str();
  cmd->add_flag("--power-on", a->power_on,
                "DARwIn-OP: switch servo power on through the CM-730 (ID 200) first");
  cmd->add_flag("--allow-slow-latency", a->allow_slow_latency,
                "Run even if the FTDI latency timer is above 1 ms");
  cmd->add_option("--slack-ms", a->slack_ms,
                  "Extra wait per reply beyond wire time and latency (a pty emulator needs some)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->callback([a] { setReturnDelay(*a); });
}

void addEmulator(CLI::App& app) {
  auto a = std::make_shared<EmulatorArgs>();
  CLI::App* cmd = app.add_subcommand(
      "servo-emulator",
      "Serve an emulated Dynamixel bus on a new pseudo-terminal and print its path.\n"
      "Example: turf servo-emulator --pty --protocol 1 --ids 1-20 --cm730 --fault no-reply:7\n"
      "Faults (repeatable --fault KIND[:ID[:VALUE]]): no-reply, late[:ID[:SECONDS]], bad-crc, "
      "truncated, wrong-id, garbage, error[:ID[:BYTE]], missing");
  cmd->add_flag("--pty", a->pty, "Serve on a new pseudo-terminal (required)");
  cmd->add_option("--protocol", a->protocol, "Dynamixel protocol: 1 or 2")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  cmd->add_option("--ids", a->ids, "Servo IDs, e.g. 1-20 or 1,3,5-7")->capture_default_str();
  cmd->add_option("--model", a->model,
                  "Servo model: MX-28 (protocol 1) or XM430-W350 (protocol 2)");
  cmd->add_flag("--cm730", a->cm730, "Also emulate a DARwIn-OP CM-730 (ID 200: DXL power, IMU)");
  cmd->add_option("--baud", a->baud, "Line rate used to pace replies, bit/s")
      ->check(CLI::Range(9600, 10'500'000))
      ->capture_default_str();
  cmd->add_flag("--no-pacing", a->no_pacing, "Answer at once instead of at wire speed");
  cmd->add_option("--return-delay", a->return_delay, "Return Delay Time of every servo (x 2 us)")
      ->check(CLI::Range(0, 254))
      ->capture_default_str();
  cmd->add_option("--status-return-level", a->status_return_level, "0, 1 or 2")
      ->check(CLI::Range(0, 2))
      ->capture_default_str();
  cmd->add_option("--fault", a->faults, "Inject a fault (repeatable), e.g. late:5:0.03");
  cmd->add_option("--duration-s", a->duration_s,
                  "Stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7));
  cmd->callback([a] { serveEmulator(*a); });
}

}  // namespace

/// Registers `turf hw scan`, `turf hw set-return-delay`, `turf hw run` and `turf servo-emulator`
/// (call once from main()).
void addHwCommands(CLI::App& app) {
  CLI::App* hw =
      app.add_subcommand("hw", "Hardware: the Dynamixel servo bus (see docs/hardware.md)");
  hw->require_subcommand(1);
  addScan(*hw);
  addSetReturnDelay(*hw);
  addRun(*hw);
  addEmulator(app);
}

}  // namespace turf::cli
