// The application's wiring of the live monitor and the recorder (issue 14) into a run: which
// flags turn them on, the run hooks (telemetry listeners per agent, the run control, a tick
// observer sending ground truth from the world), and what happens at the end (the recording is
// closed; the monitor keeps serving until Ctrl-C unless --monitor-exit). monitor/ never sees
// world/: the truth is converted here.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "turf/monitor/playback.hpp"
#include "turf/monitor/recorder.hpp"
#include "turf/monitor/server.hpp"
#include "turf/scenarios/runner.hpp"

namespace turf::apps {

/// The monitor and recording flags of `turf run`, `turf match`, `turf hw run`.
struct MonitorFlags {
  bool monitor = false;       ///< --monitor given
  std::string address_port;   ///< its value: ADDR:PORT, :PORT, PORT or empty (127.0.0.1:0)
  bool monitor_exit = false;  ///< --monitor-exit: stop serving when the run ends
  bool paused = false;        ///< --monitor-paused: start paused
  double speed = 0.0;         ///< --monitor-speed: x real time, 0 = as fast as possible
  std::string table_dir;      ///< --monitor-dir: where the page may save tables
  std::string record;         ///< --record FILE.mcap
};

/// Parses ADDR:PORT (":PORT", "PORT" or "" allowed; default 127.0.0.1:0); throws
/// core::ConfigError naming --monitor.
monitor::MonitorOptions parseMonitorAddress(const std::string& text);

/// Monitor and recorder of one run. Not thread-safe; lives for the run.
class Monitoring {
 public:
  /// Starts the monitor (prints its URL to stderr) and opens the recording as the flags say.
  /// `robots`: every world robot (agents first). `run`: metadata of the recording. `stop`:
  /// the stop request (a signal), which also ends a paused wait. Throws core::ConfigError
  /// for a bad flag or an unwritable recording.
  Monitoring(const MonitorFlags& flags, std::vector<monitor::MonitorRobot> robots,
             const monitor::McapMap& run, std::function<bool()> stop);
  ~Monitoring();

  /// True when neither monitor nor recorder is on (then hooks() is empty).
  bool off() const { return !monitor_ && !recorder_; }
  /// The hooks to give the run.
  scenarios::RunHooks hooks();
  /// After the run: logs `summary` into the recording and closes it; prints the monitor's
  /// figures; keeps serving until the stop request unless --monitor-exit.
  void finish(double time_s, const std::string& summary);

 private:
  class Control;
  void onTick(const scenarios::Runner& runner);

  MonitorFlags flags_;
  std::vector<monitor::MonitorRobot> robots_;
  std::function<bool()> stop_;
  monitor::SteadyClock clock_;
  std::unique_ptr<monitor::Playback> playback_;
  std::unique_ptr<monitor::Monitor> monitor_;
  std::unique_ptr<monitor::Recorder> recorder_;
  std::unique_ptr<Control> control_;
  std::vector<std::unique_ptr<agents::TelemetryFanout>> fanouts_;
  std::thread watcher_;
  std::atomic<bool> done_{false};
  double wall_start_s_ = 0.0;
};

}  // namespace turf::apps
