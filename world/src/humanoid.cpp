// Servo speed limit, stance-foot bookkeeping and forward-kinematic posing of one humanoid
// (the stance rule is explained in humanoid.hpp).
#include "humanoid.hpp"

#include <algorithm>
#include <cmath>

#include "rng.hpp"

namespace turf::world::detail {
namespace {

using hal::JointId;
using hal::Side;

Side otherSide(Side s) {
  return s == Side::Left ? Side::Right : Side::Left;
}

/// Torso pose over its ground point (origin below it, heading along x) in a standing posture.
hal::Pose3 torsoOverGround(const StandSpec& stand) {
  hal::Pose3 torso = hal::Pose3::Identity();
  torso.translation() = Eigen::Vector3d(0.0, 0.0, stand.body_height_m);
  torso.linear() =
      Eigen::AngleAxisd(stand.body_tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return torso;
}

/// Ground pose a fraction `s` of the way from a to b, both flattened (x, y, yaw interpolated).
hal::Pose3 flatBetween(const hal::Pose3& a, const hal::Pose3& b, double s) {
  const hal::Pose3 fa = flattenToGround(a);
  const hal::Pose3 fb = flattenToGround(b);
  const double yaw_a = std::atan2(fa.linear()(1, 0), fa.linear()(0, 0));
  const double yaw_b = std::atan2(fb.linear()(1, 0), fb.linear()(0, 0));
  hal::Pose3 out = hal::Pose3::Identity();
  out.translation() = fa.translation() + s * (fb.translation() - fa.translation());
  out.linear() =
      Eigen::AngleAxisd(yaw_a + s * hal::wrapAngle(yaw_b - yaw_a), Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  return out;
}

/// A flat ground pose (x, y, yaw).
hal::Pose3 groundPose(double x_m, double y_m, double yaw_rad) {
  hal::Pose3 p = hal::Pose3::Identity();
  p.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  p.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

/// Stance width changes up to this much count as part of a turn (the walk widens its stance
/// a little, about 2 mm, while turning in place), m.
constexpr double kTurnWidthSlack_m = 0.005;

/// Share of turning in a step, in [0, 1]: 1 when the new sole's pose relative to the old one
/// (`dx`, `dy`, `dyaw`) is a pure turn about the point midway between the feet of a stance
/// 2 * `foot_y_m` wide, 0 for a step without turn. The rest of the displacement is walking
/// (sideways only beyond kTurnWidthSlack_m); the turn counts as the arc its lever (foot_y_m)
/// sweeps.
double turnShare(double dx, double dy, double dyaw, double foot_y_m) {
  const double side = dy >= 0.0 ? 1.0 : -1.0;  // the new sole is left (+) or right of the old
  const Eigen::Vector2d centre(0.0, side * foot_y_m);
  const Eigen::Vector2d pure_turn =
      centre + Eigen::Rotation2Dd(dyaw) * Eigen::Vector2d(0.0, side * foot_y_m);
  const double sideways_m = std::max(0.0, std::abs(dy - pure_turn.y()) - kTurnWidthSlack_m);
  const double walked_m = std::hypot(dx - pure_turn.x(), sideways_m);
  const double turned_m = std::abs(dyaw) * foot_y_m;
  if (turned_m + walked_m <= 0.0) return 0.0;
  return turned_m / (turned_m + walked_m);
}

}  // namespace

hal::Pose3 flattenToGround(const hal::Pose3& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const double yaw_rad = std::atan2(r(1, 0), r(0, 0));
  hal::Pose3 flat = hal::Pose3::Identity();
  flat.translation() = Eigen::Vector3d(pose.translation().x(), pose.translation().y(), 0.0);
  flat.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return flat;
}

JointArray Humanoid::standingPosture(const hal::Kinematics& kin, const StandSpec& stand) {
  JointArray q{};
  const hal::Pose3 torso_inverse = torsoOverGround(stand).inverse();
  for (Side side : {Side::Left, Side::Right}) {
    hal::Pose3 sole_on_ground = hal::Pose3::Identity();
    const double sign = side == Side::Left ? 1.0 : -1.0;
    sole_on_ground.translation() = Eigen::Vector3d(stand.foot_x_m, sign * stand.foot_y_m, 0.0);
    const auto leg = kin.solveLeg(side, torso_inverse * sole_on_ground);
    if (leg) hal::Kinematics::legToJoints(side, *leg, q);
  }
  // Arms hang slightly out to the sides with the elbows a little bent forward.
  q[index(JointId::LShoulderRoll)] = 0.15;
  q[index(JointId::RShoulderRoll)] = -0.15;
  q[index(JointId::LElbow)] = -0.4;
  q[index(JointId::RElbow)] = -0.4;
  return q;
}

Humanoid::Humanoid(const hal::RobotModel& model, const hal::Pose2& start, const StandSpec& stand)
    : model_(model), kin_(model.body), stand_(stand) {
  placeAt(start);
}

void Humanoid::placeAt(const hal::Pose2& start) {
  const StandSpec& stand = stand_;
  down_ = false;
  qd_.fill(0.0);
  q_ = standingPosture(kin_, stand);
  target_ = q_;
  enabled_.fill(true);
  // Torso origin above the start point, leaning as in the posture, the left sole on the
  // ground; the left sole is the first planted foot.
  hal::Pose3 torso = hal::Pose3::Identity();
  torso.linear() =
      Eigen::AngleAxisd(start.heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      torsoOverGround(stand).linear();
  torso.translation() = Eigen::Vector3d(start.x_m, start.y_m, 0.0);
  torso.translation().z() = -(torso * soleInTorso(Side::Left)).translation().z();
  stance_ = Side::Left;
  stance_sole_in_world_ = flattenToGround(torso * soleInTorso(stance_));
  other_sole_in_world_ = torso * soleInTorso(otherSide(stance_));
  pose();
}

void Humanoid::setTarget(int joint, double target_rad, bool enabled) {
  target_[joint] = target_rad;
  enabled_[joint] = enabled;
}

void Humanoid::holdPresentPosition() {
  target_ = q_;
  enabled_.fill(true);
}

void Humanoid::disableAll() {
  enabled_.fill(false);
}

hal::Pose3 Humanoid::soleInTorso(Side side) const {
  return kin_.soleInTorso(side, hal::Kinematics::legFromJoints(side, q_));
}

hal::Pose3 Humanoid::cameraInWorld() const {
  return torso_in_world_ *
         kin_.cameraInTorso(q_[index(JointId::HeadPan)], q_[index(JointId::HeadTilt)]);
}

void Humanoid::moveServos(double dt_s, double speed_scale) {
  for (int j = 0; j < hal::kJointCount; ++j) {
    const double before = q_[j];
    if (enabled_[j]) {
      const double max_step = model_.joints[j].max_speed_rad_s * speed_scale * dt_s;
      q_[j] += std::clamp(target_[j] - q_[j], -max_step, max_step);
      q_[j] = model_.clampToLimits(static_cast<JointId>(j), q_[j]);
    }
    qd_[j] = (q_[j] - before) / dt_s;
  }
}

void Humanoid::switchStanceIfOtherSoleLower() {
  const hal::Pose3 stance_sole = soleInTorso(stance_);
  const hal::Pose3 other_sole = soleInTorso(otherSide(stance_));
  const double height_m = (stance_sole.inverse() * other_sole).translation().z();
  if (height_m >= -kStanceSwitch_m) return;
  // Height of the other sole at the start of the tick: the stance sole is flat at z = 0.
  const double height_before_m = other_sole_in_world_.translation().z();
  const double level = std::clamp(height_before_m / (height_before_m - height_m), 0.0, 1.0);
  // Where the other sole would be had the old stance foot carried the body all tick.
  const hal::Pose3 carried = stance_sole_in_world_ * stance_sole.inverse() * other_sole;
  stance_ = otherSide(stance_);
  stance_sole_in_world_ = withPlacementError(flatBetween(other_sole_in_world_, carried, level));
  ++planted_steps_;
}

void Humanoid::setWalkRealism(const WalkRealismSpec& spec, std::uint64_t world_seed,
                              int robot_index) {
  realism_ = spec;
  foot_rng_ = makeStream(world_seed, robot_index, RngPurpose::FootPlacement);
  slip_rng_ = makeStream(world_seed, robot_index, RngPurpose::TurnSlip);
  std::mt19937_64 scale_rng = makeStream(world_seed, robot_index, RngPurpose::StepScale);
  step_scale_ = 1.0 + gaussian(scale_rng, spec.step_scale_std);
}

hal::Pose3 Humanoid::withPlacementError(const hal::Pose3& planted) {
  if (!realism_.enabled()) return planted;
  // the step: the new sole in the frame of the old stance sole (both flat)
  const hal::Pose3 rel = stance_sole_in_world_.inverse() * planted;
  const double dx = rel.translation().x(), dy = rel.translation().y();
  const double dyaw = std::atan2(rel.linear()(1, 0), rel.linear()(0, 0));
  double achieved_yaw = dyaw;
  if (realism_.turn_slip > 0.0 || realism_.turn_slip_std > 0.0) {
    const double slip =
        std::clamp(realism_.turn_slip + gaussian(slip_rng_, realism_.turn_slip_std), 0.0, 1.0);
    achieved_yaw = dyaw * (1.0 - turnShare(dx, dy, dyaw, stand_.foot_y_m) * slip);
  }
  // draw order fixed: length, width, turn (a zero deviation draws nothing)
  const double ex = gaussian(foot_rng_, realism_.foot_length_std_m);
  const double ey = gaussian(foot_rng_, realism_.foot_width_std_m);
  const double eyaw = gaussian(foot_rng_, realism_.foot_turn_std_rad);
  return stance_sole_in_world_ * groundPose(step_scale_ * dx + ex, dy + ey, achieved_yaw + eyaw);
}

void Humanoid::pose() {
  switchStanceIfOtherSoleLower();
  torso_in_world_ = stance_sole_in_world_ * soleInTorso(stance_).inverse();
  other_sole_in_world_ = torso_in_world_ * soleInTorso(otherSide(stance_));
  const hal::LinkPoses in_torso = kin_.linkPoses(q_);
  for (int l = 0; l < hal::kLinkCount; ++l) links_in_world_[l] = torso_in_world_ * in_torso[l];
}

void Humanoid::step(double dt_s, double speed_scale) {
  if (down_) {
    qd_.fill(0.0);
    return;
  }
  moveServos(dt_s, speed_scale);
  pose();
}

void Humanoid::keepGroundPose(const hal::Pose3& torso_before) {
  // the rigid ground motion (x, y, yaw) that takes the new torso back over the old ground pose
  const hal::Pose3 now = flattenToGround(torso_in_world_);
  const hal::Pose3 before = flattenToGround(torso_before);
  const hal::Pose3 back = before * now.inverse();
  stance_sole_in_world_ = back * stance_sole_in_world_;
  other_sole_in_world_ = back * other_sole_in_world_;
  torso_in_world_ = back * torso_in_world_;
  for (auto& l : links_in_world_) l = back * l;
}

void Humanoid::knockDown(double direction_rad, bool on_back) {
  if (down_) return;
  down_ = true;
  qd_.fill(0.0);
  // lying along the fall direction: the torso's z axis (head) points that way, its x axis
  // (chest) down to the carpet (face down) or up (on its back); half the torso depth up
  const hal::Pose3 ground = flattenToGround(torso_in_world_);
  const Eigen::Vector3d head_dir(std::cos(direction_rad), std::sin(direction_rad), 0.0);
  const Eigen::Vector3d chest(0.0, 0.0, on_back ? 1.0 : -1.0);
  Eigen::Matrix3d r;
  r.col(0) = chest;
  r.col(2) = head_dir;
  r.col(1) = r.col(2).cross(r.col(0));
  hal::Pose3 lying = hal::Pose3::Identity();
  lying.linear() = r;
  lying.translation() = ground.translation() + 0.15 * head_dir +
                        Eigen::Vector3d(0, 0, 0.5 * model_.body.torso_size_x_m + 0.005);
  torso_in_world_ = lying;
  const hal::LinkPoses in_torso = kin_.linkPoses(q_);
  for (int l = 0; l < hal::kLinkCount; ++l) links_in_world_[l] = torso_in_world_ * in_torso[l];
}

void Humanoid::standUp() {
  if (!down_) return;
  const hal::Pose3 t = torso_in_world_;
  // heading: the way the body lay, seen from its feet
  const Eigen::Vector3d head = t.linear().col(2);
  placeAt({t.translation().x() - 0.15 * head.x(), t.translation().y() - 0.15 * head.y(),
           std::atan2(head.y(), head.x())});
}

}  // namespace turf::world::detail
