// Simulated sensors: noise models are zero-mean Gaussian per reading; the IMU's angular rate
// is the rotation R_before^T R_after over one tick as an axis-angle vector divided by dt
// (torso frame); yaw integrates the ZYX Euler rate from the noisy gyro.
#include "sim_robot.hpp"

#include <algorithm>
#include <cmath>

#include "rng.hpp"

namespace turf::world::detail {
namespace {

constexpr double kGravity_m_s2 = 9.81;

}  // namespace

SimRobot::SimRobot(std::string name, const hal::RobotModel& model, Body& body,
                   const PhysicsSpec& physics, std::uint64_t world_seed, int robot_index,
                   const LatencySpec& latency)
    : name_(std::move(name)),
      model_(model),
      body_(body),
      physics_(physics),
      joint_rng_(makeStream(world_seed, robot_index, RngPurpose::JointNoise)),
      imu_rng_(makeStream(world_seed, robot_index, RngPurpose::ImuNoise)),
      latency_(latency),
      servo_delay_ticks_(
          static_cast<int>(std::lround(latency.servo_delay_s / physics.control_dt_s))) {
  imu_.valid = true;
}

hal::Status SimRobot::activate() {
  if (!active_) {
    body_.holdPresentPosition();
    imu_.yaw_rad = 0.0;
    next_sequence_ = 0;
    pending_frame_.reset();
    frames_in_flight_.clear();
    commands_in_flight_.clear();
    active_ = true;
  }
  return hal::Status::success();
}

void SimRobot::deactivate() {
  body_.disableAll();
  active_ = false;
  pending_frame_.reset();
  frames_in_flight_.clear();
  commands_in_flight_.clear();
}

std::string SimRobot::name() const {
  return "sim:" + name_;
}

hal::Status SimRobot::write(const hal::Commands& commands) {
  if (!active_) return hal::Status::failure(name() + ": write() before activate()");
  if (servo_delay_ticks_ > 0) {
    commands_in_flight_.emplace_back(ticks_ + static_cast<std::uint64_t>(servo_delay_ticks_),
                                     commands);
  } else {
    apply(commands);
  }
  return hal::Status::success();
}

void SimRobot::beforeStep() {
  // a command written after tick t with a delay of d ticks drives the step to tick t + d + 1
  while (!commands_in_flight_.empty() && commands_in_flight_.front().first <= ticks_) {
    apply(commands_in_flight_.front().second);
    commands_in_flight_.pop_front();
  }
}

void SimRobot::apply(const hal::Commands& commands) {
  for (int j = 0; j < hal::kJointCount; ++j) {
    const hal::JointCommand& c = commands.joints[j];
    const double target = std::isfinite(c.position_rad) ? c.position_rad : body_.positions()[j];
    body_.setTarget(j, model_.clampToLimits(static_cast<hal::JointId>(j), target), c.enabled);
  }
}

hal::Sensors SimRobot::read() {
  hal::Sensors s;
  s.time_s = time_s_;
  for (int j = 0; j < hal::kJointCount; ++j) {
    hal::JointState& js = s.joints[j];
    js.position_rad = body_.positions()[j] + gaussian(joint_rng_, physics_.joint_noise_rad);
    js.velocity_rad_s = body_.velocities()[j];
    js.effort_nm = body_.efforts()[j];
    js.temperature_c = 40.0;
    js.voltage_v = 12.0;
    js.stamp_s = time_s_;
    js.health = hal::JointHealth::Fresh;
  }
  s.imu = imu_;
  if (pending_frame_) {
    s.camera = std::move(pending_frame_);
    pending_frame_.reset();
  }
  return s;
}

void SimRobot::afterStep(double time_s, double dt_s, const hal::Pose3& torso_before) {
  time_s_ = time_s;
  ++ticks_;
  while (!frames_in_flight_.empty() && frames_in_flight_.front().first <= ticks_) {
    pending_frame_ = std::move(frames_in_flight_.front().second);
    frames_in_flight_.pop_front();
  }
  const hal::Pose3& torso = body_.torsoInWorld();
  const Eigen::Matrix3d r = torso.linear();
  // Gyro: relative rotation over the tick, torso frame.
  const Eigen::AngleAxisd delta(torso_before.linear().transpose() * r);
  Eigen::Vector3d gyro = delta.axis() * (delta.angle() / dt_s);
  for (int k = 0; k < 3; ++k) gyro[k] += gaussian(imu_rng_, physics_.gyro_noise_rad_s);
  // Accelerometer: specific force (acceleration minus gravity) in the torso frame.
  const Eigen::Vector3d v = (torso.translation() - torso_before.translation()) / dt_s;
  const Eigen::Vector3d a = (v - torso_velocity_m_s_) / dt_s;
  torso_velocity_m_s_ = v;
  imu_.gyro_rad_s = gyro;
  imu_.accel_m_s2 = r.transpose() * (a + Eigen::Vector3d(0, 0, kGravity_m_s2));
  // Roll and pitch from the orientation (R = Rz(yaw) Ry(pitch) Rx(roll)).
  imu_.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  imu_.roll_rad = std::atan2(r(2, 1), r(2, 2));
  const double cp = std::cos(imu_.pitch_rad);
  if (std::abs(cp) > 1e-6) {
    const double yaw_rate =
        (std::sin(imu_.roll_rad) * gyro.y() + std::cos(imu_.roll_rad) * gyro.z()) / cp;
    imu_.yaw_rad = hal::wrapAngle(imu_.yaw_rad + yaw_rate * dt_s);
  }
  imu_.stamp_s = time_s;
}

void SimRobot::deliverFrame(hal::CameraFrame frame) {
  frame.sequence = next_sequence_++;
  if (latency_.camera_ticks > 0) {
    frames_in_flight_.emplace_back(ticks_ + static_cast<std::uint64_t>(latency_.camera_ticks),
                                   std::move(frame));
  } else {
    pending_frame_ = std::move(frame);
  }
}

}  // namespace turf::world::detail
