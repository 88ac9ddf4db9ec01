// Per-tick telemetry of an agent (issue 14; the paper's shared variables streamed to a host,
// sec. VII and Figs. 2-4): after every tick the agent hands a listener a view of what it sensed,
// believed and decided. The view holds references into the agent's own state, valid only during
// the call: nothing is copied or allocated when no listener is attached, and a listener copies
// only what it keeps. The same on simulated and real robots (the agent sees only hal::Robot).
// The link runs both ways like the seed's debugger: a listener may hand back a colour table,
// which the agent uses from its next camera frame.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "turf/hal/pose2.hpp"
#include "turf/hal/types.hpp"
#include "turf/perception/color_table.hpp"
#include "turf/perception/obstacles.hpp"
#include "turf/perception/occupancy_grid.hpp"
#include "turf/planning/planner.hpp"

namespace turf::agents {

struct AgentTelemetry;
struct VisionOutput;

/// Wall time of the stages of one tick, s (measured: never part of a deterministic output).
struct StageTimings {
  double vision_s = 0.0;  ///< camera pipeline (0 when no frame arrived)
  double plan_s = 0.0;    ///< planner call(s)
  double total_s = 0.0;   ///< the whole tick, read to write
};

/// Head angles of one tick, rad.
struct HeadAngles {
  double pan_target_rad = 0.0;     ///< commanded pan
  double tilt_target_rad = 0.0;    ///< commanded tilt
  double pan_measured_rad = 0.0;   ///< pan read from the servo
  double tilt_measured_rad = 0.0;  ///< tilt read from the servo
};

/// A view of one tick; every reference and pointer is valid only during
/// TelemetryListener::onTick().
struct TickTelemetry {
  const AgentTelemetry& beliefs;  ///< cumulative beliefs: odometry (start frame), command, path
  const hal::Sensors& sensors;    ///< what the robot delivered (joints, IMU, camera if any)
  /// The camera frame processed this tick; null when no frame arrived.
  const hal::CameraFrame* frame = nullptr;
  /// Label images, contour, projected points and ball of this tick's frame; null when no frame
  /// arrived or vision is off.
  const VisionOutput* vision = nullptr;
  /// The local map after this tick (null with vision off); body frame of this tick.
  const perception::OccupancyGrid* grid = nullptr;
  /// Tracked obstacles (body frame); null with vision off.
  const std::vector<perception::Obstacle>* obstacles = nullptr;
  /// The colour table the frame was labelled with; null with vision off.
  const perception::ColorTable* colour_table = nullptr;
  HeadAngles head;       ///< head targets and readings
  StageTimings timings;  ///< where the tick's wall time went
};

/// Receives an agent's telemetry. Called on the agent's thread, inside Agent::tick(); must not
/// block for long (copy what you need and return).
class TelemetryListener {
 public:
  virtual ~TelemetryListener() = default;
  /// One tick's variables (valid during the call only).
  virtual void onTick(const TickTelemetry& tick) = 0;
  /// Asked before each camera frame is processed: a colour table to use from this frame on, or
  /// null to keep the current one (the default). Called on the agent's thread.
  virtual std::shared_ptr<const perception::ColorTable> takeColorTable() { return nullptr; }
};

/// Fans one agent's telemetry out to several listeners (monitor and recorder); not owned.
/// The first listener's colour table wins when several hand one back.
class TelemetryFanout final : public TelemetryListener {
 public:
  /// Adds a listener (ignored when null).
  void add(TelemetryListener* l) {
    if (l) listeners_.push_back(l);
  }
  /// True when it has no listener.
  bool empty() const { return listeners_.empty(); }
  /// Passes the tick to every listener in order.
  void onTick(const TickTelemetry& tick) override {
    for (TelemetryListener* l : listeners_) l->onTick(tick);
  }
  /// The first non-null table of the listeners.
  std::shared_ptr<const perception::ColorTable> takeColorTable() override {
    std::shared_ptr<const perception::ColorTable> t;
    for (TelemetryListener* l : listeners_)
      if (auto x = l->takeColorTable(); x && !t) t = std::move(x);
    return t;
  }

 private:
  std::vector<TelemetryListener*> listeners_;
};

}  // namespace turf::agents
