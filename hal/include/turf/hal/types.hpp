// The robot's contract in SI units: what a hal::Robot delivers (Sensors) and takes (Commands).
// Angles in rad, angular rates in rad/s, lengths in m, torques in N m, times in s.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace turf::hal {

/// Number of actuated joints of a DARwIn-OP-class robot.
inline constexpr int kJointCount = 20;

/// Joint index, in ROBOTIS framework order: index = Dynamixel ID - 1, odd IDs are the right side.
enum class JointId : std::uint8_t {
  RShoulderPitch = 0,
  LShoulderPitch,
  RShoulderRoll,
  LShoulderRoll,
  RElbow,
  LElbow,
  RHipYaw,
  LHipYaw,
  RHipRoll,
  LHipRoll,
  RHipPitch,
  LHipPitch,
  RKnee,
  LKnee,
  RAnklePitch,
  LAnklePitch,
  RAnkleRoll,
  LAnkleRoll,
  HeadPan,
  HeadTilt,
};

/// Array index of a joint id.
constexpr int index(JointId id) {
  return static_cast<int>(id);
}

/// Freshness of one joint's state: a missing servo affects only its own joint.
enum class JointHealth : std::uint8_t {
  Fresh,  ///< read in the latest cycle
  Stale,  ///< no valid reply in the latest cycle; values are from an older one
  Fault,  ///< the servo reported an error (overload, overheating, voltage, ...)
};

/// State of one joint as read from its servo (or the simulator).
struct JointState {
  double position_rad = 0.0;                ///< joint angle, right-hand rule about the joint axis
  double velocity_rad_s = 0.0;              ///< joint rate
  double effort_nm = 0.0;                   ///< estimated torque (servos report load, not torque)
  double temperature_c = 0.0;               ///< servo temperature
  double voltage_v = 0.0;                   ///< servo supply voltage
  double stamp_s = 0.0;                     ///< time the value was read, on the robot clock
  JointHealth health = JointHealth::Stale;  ///< freshness of this reading
  std::uint8_t error_bits = 0;              ///< raw servo error/fault bits (0 = none)
};

/// Inertial measurement in the torso frame (x forward, y left, z up).
struct ImuSample {
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();      ///< angular rate
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d(0, 0, 9.81);  ///< specific force (reads +g at rest)
  double roll_rad = 0.0;                                     ///< torso roll estimate
  double pitch_rad = 0.0;  ///< torso pitch estimate (positive = leaning forward)
  double yaw_rad = 0.0;    ///< torso yaw, integrated (drifts on a real robot)
  double stamp_s = 0.0;    ///< time of the sample
  bool valid = false;      ///< false when the robot has no IMU reading this cycle
};

/// Pinhole intrinsics of a camera image, in pixels of that image, with radial lens distortion
/// (OpenCV / Brown model, radial terms only: a normalised point (x, y) at r^2 = x^2 + y^2 is
/// imaged at (x, y) * (1 + k1 r^2 + k2 r^4); k1 = k2 = 0 is an ideal pinhole; hal/lens.hpp).
struct CameraIntrinsics {
  double fx_px = 266.5;  ///< focal length along image columns
  double fy_px = 266.5;  ///< focal length along image rows
  double cx_px = 159.5;  ///< principal point column
  double cy_px = 119.5;  ///< principal point row
  double k1 = 0.0;       ///< radial distortion, r^2 term (negative: barrel)
  double k2 = 0.0;       ///< radial distortion, r^4 term
};

/// One camera image as a V4L2 camera delivers it: packed YUYV 4:2:2 (Y0 U Y1 V per 2 pixels).
struct CameraFrame {
  int width = 0;                   ///< pixels per row (even)
  int height = 0;                  ///< rows
  std::vector<std::uint8_t> yuyv;  ///< width * height * 2 bytes, row-major
  CameraIntrinsics intrinsics;     ///< intrinsics at this resolution
  double stamp_s = 0.0;            ///< exposure time on the robot clock
  std::uint64_t sequence = 0;      ///< frame counter since activation

  /// Bytes per row (2 per pixel).
  int strideBytes() const { return width * 2; }
  /// True if the buffer size matches width and height.
  bool wellFormed() const {
    return width > 0 && height > 0 && width % 2 == 0 &&
           yuyv.size() == static_cast<std::size_t>(width) * height * 2;
  }
};

/// Everything the robot delivers in one read().
struct Sensors {
  std::array<JointState, kJointCount> joints{};  ///< by JointId index
  ImuSample imu;                                 ///< latest IMU sample
  std::optional<CameraFrame> camera;             ///< present only when a new frame arrived
  double time_s = 0.0;                           ///< robot clock at the read
};

/// Target of one joint.
struct JointCommand {
  double position_rad = 0.0;  ///< goal angle
  bool enabled = true;        ///< false leaves the joint limp (torque off)
};

/// Everything the agent sends in one write().
struct Commands {
  std::array<JointCommand, kJointCount> joints{};  ///< by JointId index
  double time_s = 0.0;                             ///< robot clock the commands were computed for
};

/// Outcome of a lifecycle call.
struct Status {
  bool ok = true;       ///< true on success
  std::string message;  ///< what went wrong, when !ok

  /// Success.
  static Status success() { return {}; }
  /// Failure with a message naming what failed.
  static Status failure(std::string why) { return {false, std::move(why)}; }
};

}  // namespace turf::hal
