// Kinematic humanoid body (fidelity tier 2). Idea: servos follow their targets under the
// MX-28 speed limit; the body is then posed by forward kinematics with the stance foot
// planted: torso_in_world = stance_sole_in_world * inverse(sole_in_torso(stance)). So the
// robot moves only because its legs moved.
// Stance = the sole that is lower. A switch happens when, after the servos moved, the other
// sole is more than kStanceSwitch_m below the stance sole, measured in the planted stance
// sole's frame (= world height, since that sole is flat on the ground; unlike the torso
// frame, this does not depend on the body tilt). The new stance sole is planted where it was
// when the two soles were level, interpolated within the tick from the heights before and
// after it, and projected flat onto the ground (z = 0, yaw only): until that moment the old
// stance foot carried the body, from then on the new one. A stance foot that lifts off a
// double support (a walk's next step) was level with the other at the start of the tick, so
// the other stays exactly where it stood and the lifting foot's first slide does not move the
// body; a swing foot that lands below the stance sole lands partway through the tick.
// (Planting the new sole where the moved legs put it instead, with the former 2 mm threshold
// hit two ticks into the lift, cost about 3% of every step, turn and sidestep.)
// Walk realism (WalkRealismSpec, off by default): at the stance switch the new sole's pose
// relative to the old stance sole is perturbed before it is planted (step length scale and
// error, width error, turn slip and turn error), so the body no longer moves exactly as the
// walk's odometry says; the old stance foot, now lifting, follows by forward kinematics (it
// slid on the carpet). Model and the source of the "realistic" numbers: docs/walk_realism.md.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "body.hpp"
#include "turf/hal/kinematics.hpp"
#include "turf/hal/pose2.hpp"
#include "turf/hal/robot_model.hpp"
#include "turf/world/world_spec.hpp"

namespace turf::world::detail {

/// One kinematic humanoid: joint state, servo targets, stance and link poses in the world.
class Humanoid final : public Body {
 public:
  /// Stance switch hysteresis, m: against switching back and forth while both soles are on
  /// the ground. Small, so that a lifting stance foot is given up on its first tick (a walk
  /// lifts mm per tick): it carries the body while below this, and its slide until then moves
  /// the body (about 1 um per step for the default walk).
  static constexpr double kStanceSwitch_m = 1e-4;

  /// A robot standing at `start` (torso ground projection and heading) in posture `stand`.
  Humanoid(const hal::RobotModel& model, const hal::Pose2& start, const StandSpec& stand = {});

  /// Standing posture: soles flat on the ground at (foot_x, +-foot_y) from the torso's ground
  /// point, torso origin body_height up, leaning body_tilt forward.
  static JointArray standingPosture(const hal::Kinematics& kin, const StandSpec& stand);

  /// Sets one joint's target (already clamped to limits) and whether it is powered.
  void setTarget(int joint, double target_rad, bool enabled) override;
  /// Makes every target equal the present position and powers every joint (goal = present).
  void holdPresentPosition() override;
  /// Powers off every joint (they hold their position in this kinematic model).
  void disableAll() override;

  /// One control tick: servos move, then the body is re-posed with the stance foot planted.
  /// A knocked-down body does not move (its servos are ignored until standUp()).
  void step(double dt_s, double speed_scale);

  /// Undoes the ground motion of the last step(): the torso keeps its ground position and
  /// heading of before the step while the legs keep their new angles, as if the feet slipped.
  /// For a body blocked by an obstacle ("the step does not happen").
  void keepGroundPose(const hal::Pose3& torso_before);
  /// Lies down (kinematic fall model): the torso on the ground, face down toward
  /// `direction_rad` (scenario frame) or on its back away from it, joints frozen.
  void knockDown(double direction_rad, bool on_back);
  /// Stands up in the stance posture where the torso's ground point is, same heading.
  void standUp();
  /// Stands in the stance posture at `pose` (torso ground point and heading).
  void placeAt(const hal::Pose2& pose);
  /// True between knockDown() and standUp().
  bool down() const { return down_; }

  /// Turns walk realism on (WalkRealismSpec): from now on each newly planted sole lands with
  /// the spec's seeded errors; the streams derive from `world_seed` and `robot_index`. The
  /// per-episode step scale is drawn here, once.
  void setWalkRealism(const WalkRealismSpec& spec, std::uint64_t world_seed, int robot_index);
  /// Number of stance switches (planted steps) since construction.
  long plantedSteps() const { return planted_steps_; }

  /// Actual joint positions, rad.
  const JointArray& positions() const override { return q_; }
  /// Joint velocities over the last tick, rad/s.
  const JointArray& velocities() const override { return qd_; }
  /// Always zero: a kinematic servo reports no load.
  const JointArray& efforts() const override { return effort_; }
  /// Torso pose in the scenario frame.
  const hal::Pose3& torsoInWorld() const override { return torso_in_world_; }
  /// Head camera pose in the scenario frame (x optical axis, y left, z up).
  hal::Pose3 cameraInWorld() const override;
  /// Link centre poses in the scenario frame (boxes axis-aligned in these frames).
  const hal::LinkPoses& linksInWorld() const override { return links_in_world_; }
  /// False: World steps this body itself.
  bool dynamic() const override { return false; }
  /// Box half extents of a link, m.
  Eigen::Vector3d halfExtents(hal::Link link) const { return kin_.linkHalfExtents(link); }
  /// The planted foot.
  hal::Side stance() const { return stance_; }

 private:
  void moveServos(double dt_s, double speed_scale);
  void pose();
  void switchStanceIfOtherSoleLower();
  hal::Pose3 soleInTorso(hal::Side side) const;
  hal::Pose3 withPlacementError(const hal::Pose3& planted);

  hal::RobotModel model_;
  hal::Kinematics kin_;
  JointArray q_{};
  JointArray qd_{};
  JointArray effort_{};
  JointArray target_{};
  std::array<bool, hal::kJointCount> enabled_{};
  hal::Side stance_ = hal::Side::Left;
  hal::Pose3 stance_sole_in_world_ = hal::Pose3::Identity();
  hal::Pose3 other_sole_in_world_ = hal::Pose3::Identity();  // as of the last pose()
  hal::Pose3 torso_in_world_ = hal::Pose3::Identity();
  hal::LinkPoses links_in_world_{};
  StandSpec stand_;
  bool down_ = false;
  long planted_steps_ = 0;
  WalkRealismSpec realism_;   // all zero: the sole lands where the legs put it
  double step_scale_ = 1.0;   // per-episode step-length scale (walk realism)
  std::mt19937_64 foot_rng_;  // per-step placement errors
  std::mt19937_64 slip_rng_;  // per-step turn slip noise
};

/// A pose projected flat on the ground: same x, y; z = 0; only the yaw of its x axis kept.
hal::Pose3 flattenToGround(const hal::Pose3& pose);

}  // namespace turf::world::detail
