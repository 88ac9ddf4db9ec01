// Kinematic humanoid body (fidelity tier 2). Idea: servos follow their targets under the
// MX-28 speed limit; the body is then posed by forward kinematics with the stance foot
// planted: torso_in_world = stance_sole_in_world * inverse(sole_in_torso(stance)). So the
// robot moves only because its legs moved. Stance = the sole that is lower; a switch happens
// when the other sole is more than 2 mm below the stance sole (hysteresis), measured in the
// planted stance sole's frame (= world height, since that sole is flat on the ground; unlike
// the torso frame, this does not depend on the body tilt). At a switch the new stance sole's
// pose is projected flat onto the ground (z = 0, yaw only).
#pragma once

#include <array>

#include "turf/hal/kinematics.hpp"
#include "turf/hal/pose2.hpp"
#include "turf/hal/robot_model.hpp"

namespace turf::world::detail {

/// Joint-position array by JointId index.
using JointArray = std::array<double, hal::kJointCount>;

/// One kinematic humanoid: joint state, servo targets, stance and link poses in the world.
class Humanoid {
 public:
  /// Height of the torso origin above the ground in the initial standing posture, m.
  static constexpr double kStandingHeight_m = 0.295;
  /// Stance switch hysteresis, m.
  static constexpr double kStanceSwitch_m = 0.002;

  /// A robot standing at `start` (torso ground projection and heading) in the initial posture.
  Humanoid(const hal::RobotModel& model, const hal::Pose2& start);

  /// Crouched standing posture: soles flat under the hips, torso origin 0.295 m up, no tilt.
  static JointArray standingPosture(const hal::Kinematics& kin);

  /// Sets one joint's target (already clamped to limits) and whether it is powered.
  void setTarget(int joint, double target_rad, bool enabled);
  /// Makes every target equal the present position and powers every joint (goal = present).
  void holdPresentPosition();
  /// Powers off every joint (they hold their position in this kinematic model).
  void disableAll();

  /// One control tick: servos move, then the body is re-posed with the stance foot planted.
  void step(double dt_s, double speed_scale);

  /// Actual joint positions, rad.
  const JointArray& positions() const { return q_; }
  /// Joint velocities over the last tick, rad/s.
  const JointArray& velocities() const { return qd_; }
  /// Torso pose in the scenario frame.
  const hal::Pose3& torsoInWorld() const { return torso_in_world_; }
  /// Head camera pose in the scenario frame (x optical axis, y left, z up).
  hal::Pose3 cameraInWorld() const;
  /// Link centre poses in the scenario frame (boxes axis-aligned in these frames).
  const hal::LinkPoses& linksInWorld() const { return links_in_world_; }
  /// Box half extents of a link, m.
  Eigen::Vector3d halfExtents(hal::Link link) const { return kin_.linkHalfExtents(link); }
  /// The planted foot.
  hal::Side stance() const { return stance_; }

 private:
  void moveServos(double dt_s, double speed_scale);
  void pose();
  hal::Pose3 soleInTorso(hal::Side side) const;

  hal::RobotModel model_;
  hal::Kinematics kin_;
  JointArray q_{};
  JointArray qd_{};
  JointArray target_{};
  std::array<bool, hal::kJointCount> enabled_{};
  hal::Side stance_ = hal::Side::Left;
  hal::Pose3 stance_sole_in_world_ = hal::Pose3::Identity();
  hal::Pose3 torso_in_world_ = hal::Pose3::Identity();
  hal::LinkPoses links_in_world_{};
};

/// A pose projected flat on the ground: same x, y; z = 0; only the yaw of its x axis kept.
hal::Pose3 flattenToGround(const hal::Pose3& pose);

}  // namespace turf::world::detail
