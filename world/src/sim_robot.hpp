// The simulated hal::Robot of one humanoid: the HAL face of its Body (kinematic or dynamic).
// Lifecycle as on hardware (activate: goal = present, torque on; deactivate: torque off). Sensors
// are made from the simulation state plus seeded noise: encoder noise on joint positions, gyro from
// the torso's rotation over the last tick plus noise, accelerometer from the torso's second
// difference of position plus gravity, roll/pitch from the torso orientation and yaw integrated
// from the noisy gyro (starting at 0 at activation, drifting as on a real robot).
// Latency (LatencySpec): camera frames wait LatencySpec::camera_ticks world ticks between
// rendering (their stamp) and read(); written commands wait servo_delay_s (whole ticks) before
// they become the body's targets. Both queues are emptied by activate() and deactivate().
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <string>

#include "body.hpp"
#include "turf/hal/robot.hpp"
#include "turf/world/world_spec.hpp"

namespace turf::world::detail {

/// hal::Robot backed by a Body of a World. Not thread-safe.
class SimRobot final : public hal::Robot {
 public:
  /// Robot `robot_index` of a world with seed `world_seed`; `body` is owned by the world.
  SimRobot(std::string name, const hal::RobotModel& model, Body& body, const PhysicsSpec& physics,
           std::uint64_t world_seed, int robot_index, const LatencySpec& latency = {});

  /// Goal = present position, all joints powered; always succeeds.
  hal::Status activate() override;
  /// Joint states (with encoder noise), IMU, a camera frame if one arrived, the time.
  hal::Sensors read() override;
  /// Stores joint targets (clamped to limits); fails before activate().
  hal::Status write(const hal::Commands& commands) override;
  /// Powers every joint off; the camera stops delivering.
  void deactivate() override;
  /// "sim:<robot name>".
  std::string name() const override;

  /// True between activate() and deactivate(): the camera is rendered only then.
  bool active() const { return active_; }
  /// World side, before a tick moves the servos: delayed commands that are due become targets.
  void beforeStep();
  /// World side: updates the IMU after a tick from the torso poses before and after it.
  void afterStep(double time_s, double dt_s, const hal::Pose3& torso_before);
  /// World side: hands over a rendered frame (stamp set by the caller); numbers it.
  void deliverFrame(hal::CameraFrame frame);
  /// Command delay in whole control ticks (LatencySpec::servo_delay_s rounded).
  int servoDelayTicks() const { return servo_delay_ticks_; }

 private:
  void apply(const hal::Commands& commands);

  std::string name_;
  hal::RobotModel model_;
  Body& body_;
  PhysicsSpec physics_;
  std::mt19937_64 joint_rng_;
  std::mt19937_64 imu_rng_;
  bool active_ = false;
  double time_s_ = 0.0;
  hal::ImuSample imu_;
  Eigen::Vector3d torso_velocity_m_s_ = Eigen::Vector3d::Zero();
  std::optional<hal::CameraFrame> pending_frame_;
  std::uint64_t next_sequence_ = 0;
  LatencySpec latency_;
  int servo_delay_ticks_ = 0;
  std::uint64_t ticks_ = 0;  // afterStep() calls so far
  /// Frames rendered but not yet delivered, with the tick they are delivered at.
  std::deque<std::pair<std::uint64_t, hal::CameraFrame>> frames_in_flight_;
  /// Commands written but not yet applied, with the tick count after which they apply.
  std::deque<std::pair<std::uint64_t, hal::Commands>> commands_in_flight_;
};

}  // namespace turf::world::detail
