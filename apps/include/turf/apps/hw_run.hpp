// The agent on real hardware (`turf hw run`): a DynamixelRobot on a serial port, the head camera
// through OpenCV videoio, the scenario's agent wired as in simulation (scenarios/wiring.hpp, so
// overrides behave as in `turf run`), and the runner on a HardwareBackend that paces the loop at
// a fixed period on an injected clock, stopped by a predicate (SIGINT/SIGTERM) with torque off.
// Reference: docs/hardware.md ("Running on the robot").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "turf/apps/game_control.hpp"
#include "turf/hal/dynamixel/control_loop.hpp"
#include "turf/hal/dynamixel/dynamixel_robot.hpp"
#include "turf/scenarios/runner.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/scenarios/wiring.hpp"

namespace turf::apps {

/// Options of a run on hardware.
struct HwRunOptions {
  std::string port;  ///< serial device (/dev/ttyUSB0, a pty)
  hal::dynamixel::Protocol protocol = hal::dynamixel::Protocol::V1;  ///< 1.0 DARwIn-OP, 2.0 OP3
  int baud_bps = 0;    ///< 0 = the robot's default (1 M for 1.0, 2 M for 2.0)
  std::string camera;  ///< OpenCV source ("/dev/video0", "0", a file); empty = none
  std::string start;   ///< start the goal is relative to; empty = scenario default
  scenarios::AgentOverrides overrides;  ///< planner, parameters, colour table (as turf run)
  std::uint64_t seed = 1;               ///< seed of the agent's random streams
  double duration_s = 0.0;              ///< stop after this long; 0 = until stop()
  double period_s = 0.01;               ///< control period (100 Hz, as in simulation)
  double deadline_margin_s = 0.0005;    ///< scheduling slack on reply deadlines
  bool allow_slow_latency = false;      ///< open even if the FTDI latency timer is above 1 ms
  std::function<bool()> stop;           ///< stop request (e.g. StopSignal::requested)
  std::optional<RobotGameControlOptions> game_control;  ///< obey a GameController (UDP 3838,
                                                        ///< status on 3939); none: play
  scenarios::RunHooks hooks;  ///< monitor / recorder (telemetry listeners, run control)
};

/// What a run on hardware did.
struct HwRunResult {
  std::string robot;                         ///< robot name ("dynamixel:/dev/ttyUSB0")
  hal::dynamixel::ControlLoopStats loop;     ///< ticks, tick durations, overruns, why it ended
  double mean_read_s = 0.0;                  ///< mean bulk read of joints (+ IMU)
  double max_read_s = 0.0;                   ///< longest bulk read
  int stale_joints = 0;                      ///< joints not fresh in the last read
  std::string stale_list;                    ///< their IDs ("7 (r_hip_yaw), ...")
  long camera_frames = 0;                    ///< frames the agent received
  std::vector<scenarios::PoseSample> poses;  ///< odometry log (no ground truth on hardware)
  std::uint64_t gc_packets = 0;              ///< GameController packets accepted
  std::uint64_t gc_dropped = 0;              ///< GameController datagrams dropped
  std::uint64_t gc_status_sent = 0;          ///< status packets sent
  std::string gc_last_state;  ///< the last game state obeyed ("" without GameController)
};

/// The runner's backend on hardware: one robot, time from the clock, advance() sleeps until the
/// next absolute period (re-based after an overrun, as runControlLoop does). Not thread-safe.
class HardwareBackend final : public scenarios::Backend {
 public:
  /// Paces `robot` (not owned) at `period_s` on `clock` (not owned).
  HardwareBackend(hal::Robot& robot, hal::dynamixel::Clock& clock, double period_s);
  /// 1.
  int robotCount() const override { return 1; }
  /// The robot.
  hal::Robot& robot(int) override { return robot_; }
  /// Records the tick's duration, then waits for the next period.
  void advance() override;
  /// Clock time since construction, s.
  double timeS() const override;
  /// Tick timing so far (ticks, mean/max tick time, overruns, elapsed).
  hal::dynamixel::ControlLoopStats stats() const;

 private:
  hal::Robot& robot_;
  hal::dynamixel::Clock& clock_;
  hal::dynamixel::Nanos period_;
  hal::dynamixel::Nanos t0_;
  hal::dynamixel::Nanos next_;
  hal::dynamixel::Nanos tick_begin_;
  hal::dynamixel::ControlLoopStats stats_;
  double total_tick_s_ = 0.0;
};

/// Opens the port and camera, activates the robot, runs the agent at options.period_s on `clock`
/// until stop, failure or duration, then torque off. Throws std::runtime_error when the port,
/// camera or activation fails (with the HAL's message), core::ConfigError for an unknown start or
/// a bad override.
HwRunResult runOnHardware(const scenarios::Scenario& scenario, const HwRunOptions& options,
                          hal::dynamixel::Clock& clock);

/// One result line: ticks, tick and bus cycle times, overruns, stale joints, how it ended.
std::string hwResultLine(const HwRunResult& r);

}  // namespace turf::apps
