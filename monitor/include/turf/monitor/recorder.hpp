// Recordings (issue 14 item 4): `--record FILE.mcap` writes the agents' telemetry, camera frames
// and ground truth (where there is one) as an MCAP file (mcap.hpp) with JSON channels on
// Foxglove's schemas, so it opens in Foxglove as it is. Channels, per agent N:
//   /robotN/camera          foxglove.CompressedImage  every frame, JPEG
//   /robotN/camera_raw      foxglove.RawImage         every frame, YUYV as delivered (replay)
//   /robotN/proprioception  turf.Proprioception       every frame: joints, IMU, intrinsics
//   /robotN/labels          foxglove.CompressedImage  every frame, label image A as PNG
//   /robotN/telemetry       turf.AgentTelemetry       every tick (contour on frame ticks)
//   /robotN/grid            foxglove.Grid             every third frame, occupancy x 255, body
//   /robotN/scene           foxglove.SceneUpdate      every frame: planned path, obstacles
//   /tf                     foxglove.FrameTransform   field -> robotN/belief (every frame) and
//                                                     field -> robotN/truth (with truth)
//   /truth/scene            foxglove.SceneUpdate      10 Hz: posts, ball, true robots
//   /log                    foxglove.Log              start, end, what the run said
// Log times are the run's clock (simulation or robot time) in ns. Metadata "turf.run" holds
// what `turf replay` needs to rebuild the vision pipeline (scenario, start, seed, table).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "turf/agents/telemetry.hpp"
#include "turf/monitor/mcap.hpp"
#include "turf/monitor/server.hpp"

namespace turf::monitor {

/// Writes one recording. Listeners are called on the run's thread (possibly several threads
/// when agents tick in parallel: writes are serialised).
class Recorder {
 public:
  /// Opens `path` (throws McapError) for `robots` with run metadata.
  Recorder(const std::string& path, std::vector<MonitorRobot> robots, const McapMap& run);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// The listener of agent `robot` (owned by the recorder).
  agents::TelemetryListener* listener(int robot);
  /// True when ground truth is due (10 Hz of the run's clock at `time_s`).
  bool wantsTruth(double time_s) const;
  /// Ground truth now: /truth/scene and /tf truth frames.
  void recordTruth(const FieldView& view);
  /// A /log line at `time_s` (level: 1 debug .. 5 fatal).
  void log(double time_s, int level, const std::string& message);
  /// Finishes the file (summary, footer). Idempotent; throws McapError on write errors.
  void close();
  /// Messages written.
  std::uint64_t messageCount() const;

 private:
  class Link;
  struct Channels {
    std::uint16_t camera, raw, proprio, labels, telemetry, grid, scene;
  };
  void onTick(int robot, const agents::TickTelemetry& t);

  mutable std::mutex mutex_;
  McapWriter writer_;
  std::vector<MonitorRobot> robots_;
  std::vector<std::unique_ptr<Link>> links_;
  std::vector<Channels> channels_;
  std::vector<long> frames_;
  std::uint16_t tf_ = 0, truth_ = 0, log_ = 0;
  double next_truth_s_ = 0.0;
};

}  // namespace turf::monitor
