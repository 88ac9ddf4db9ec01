// The one interface an agent sees: a robot with a lifecycle, simulated or real.
// Lifecycle follows ros2_control's hardware interface: activate -> (read, write)* -> deactivate.
#pragma once

#include "turf/hal/types.hpp"

namespace turf::hal {

/// A humanoid robot, simulated or real. Not thread-safe: one agent owns one Robot.
class Robot {
 public:
  virtual ~Robot() = default;

  /// Brings the robot up (for hardware: scan, goal = present, torque on). Idempotent.
  virtual Status activate() = 0;
  /// Reads the latest sensor state. Call once per control tick, after activate().
  virtual Sensors read() = 0;
  /// Sends joint targets. Call once per control tick, after read().
  virtual Status write(const Commands& commands) = 0;
  /// Makes the robot safe (torque off on hardware). Idempotent, also after a failed activate.
  virtual void deactivate() = 0;
  /// Short name for logs ("sim:robot0", "dynamixel:/dev/ttyUSB0").
  virtual std::string name() const = 0;
};

}  // namespace turf::hal
