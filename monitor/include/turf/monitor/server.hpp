// The live monitor (issue 14 items 2-3): an HTTP server (cpp-httplib, Debian's
// libcpp-httplib-dev; server-sent events for the live stream) serving the page embedded from
// monitor/web/ and a small JSON API:
//   GET  /                    the page (index.html, app.js, style.css; works offline)
//   GET  /api/state           robots, selected robot, playback state, monitor figures
//   GET  /api/stream?robot=N  server-sent events: one JSON update per new sample of robot N
//                             (camera JPEG, label PNG, contour, horizon, projected points, grid,
//                             variables, field view with every robot's truth and belief, paths)
//   POST /api/control         {"action": "pause"|"resume"|"step"|"speed", "ticks": n, "speed": x}
//   POST /api/train           {"robot", "col", "row", "threshold", "class", "positive"}
//   POST /api/undo            {"robot"}
//   GET  /api/table?robot=N   the robot's table (262,144 bytes, a download)
//   POST /api/table?robot=N   a table upload (exactly 262,144 bytes), used from the next frame
//   POST /api/table/save      {"robot", "name"}: saves under the directory given (--monitor-dir)
// Bad requests get a 4xx JSON {"error": "..."}: unknown robot 404, malformed JSON or fields 400,
// bodies over 512 KiB 413, a table of the wrong size 422, anything but GET/POST 405. The run
// never blocks on a socket: the agents' listeners only swap a "latest sample" slot; encoding and
// sending happen on the server's threads, and a slow client just misses samples.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "turf/agents/telemetry.hpp"
#include "turf/monitor/playback.hpp"
#include "turf/monitor/sample.hpp"
#include "turf/monitor/trainer.hpp"

namespace turf::monitor {

/// Where the monitor listens and what it may write.
struct MonitorOptions {
  std::string address = "127.0.0.1";  ///< bind address (loopback unless asked otherwise)
  int port = 0;                       ///< 0 = any free port
  std::string table_dir;              ///< saves go here; empty: saving on the server refused
  int threads = 8;                    ///< HTTP worker threads (each open stream holds one)
};

/// A robot the monitor shows.
struct MonitorRobot {
  std::string name;           ///< its name
  hal::Pose2 start_in_field;  ///< maps its beliefs (start frame) into the field frame
  bool agent = true;          ///< false: a mover (truth only, no telemetry)
};

/// Ground truth of the field for the field view (built by the application from the world).
struct FieldView {
  double time_s = 0.0;                  ///< simulation time
  double length_m = 9.0;                ///< field length
  double width_m = 6.0;                 ///< field width
  Eigen::Vector2d centre_m{0.0, 0.0};   ///< field centre (the view's centre)
  std::vector<hal::Pose2> truth;        ///< per robot (MonitorRobot order)
  std::optional<Eigen::Vector2d> ball;  ///< the ball, if any
  std::vector<Eigen::Vector3d> posts;   ///< obstacle posts (x, y, radius), m
};

/// What the monitor measured (for the printed figures).
struct MonitorStats {
  long updates_sent = 0;        ///< stream messages sent (all clients)
  long samples = 0;             ///< samples taken from the selected robot
  double first_update_s = 0.0;  ///< wall time of the first update (steady clock)
  double last_update_s = 0.0;   ///< wall time of the last update
  double encode_s = 0.0;        ///< wall time spent encoding images
  long bytes_sent = 0;          ///< bytes of stream messages
};

/// The live monitor. Thread-safe: listeners are called on the run's thread, requests on the
/// server's.
class Monitor {
 public:
  /// A monitor of `robots` driving `playback` (not owned). Does not listen yet.
  Monitor(const MonitorOptions& options, Playback& playback, std::vector<MonitorRobot> robots);
  ~Monitor();
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  /// Binds and starts serving on its own thread; throws std::runtime_error when it cannot bind.
  void start();
  /// Stops serving (open streams end); idempotent.
  void stop();
  /// The bound port (after start()).
  int port() const { return port_; }
  /// http://ADDRESS:PORT/
  std::string url() const;

  /// The telemetry listener of agent `robot` (owned by the monitor).
  agents::TelemetryListener* listener(int robot);
  /// True when a field view is due (at most 20 per wall second); cheap.
  bool wantsField();
  /// The field's truth now.
  void publishField(const FieldView& view);
  /// Figures so far.
  MonitorStats stats() const;

 private:
  class Link;
  struct Server;
  void onSample(RobotSample sample);
  std::string updateJson(int robot, std::uint64_t& last_sample_id);
  std::string stateJson() const;

  MonitorOptions options_;
  Playback& playback_;
  std::vector<MonitorRobot> robots_;
  std::vector<std::unique_ptr<Link>> links_;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  int port_ = 0;
  std::atomic<int> selected_{0};
  std::atomic<bool> stopping_{false};
  std::atomic<double> next_field_wall_s_{0.0};
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t version_ = 0;
  std::vector<std::shared_ptr<const RobotSample>> latest_;  // per robot
  std::vector<std::uint64_t> sample_id_;
  std::vector<std::string> cached_images_;  // per robot: images JSON of its latest sample
  std::vector<std::uint64_t> cached_id_;
  std::shared_ptr<const FieldView> field_;
  std::vector<std::vector<Eigen::Vector2d>> truth_trail_, belief_trail_;
  std::vector<hal::Pose2> beliefs_;
  std::vector<std::vector<Eigen::Vector2d>> paths_;
  MonitorStats stats_;
};

}  // namespace turf::monitor
