// Servo speed limit, stance-foot bookkeeping and forward-kinematic posing of one humanoid.
#include "humanoid.hpp"

#include <algorithm>
#include <cmath>

namespace turf::world::detail {
namespace {

using hal::JointId;
using hal::Side;

Side otherSide(Side s) {
  return s == Side::Left ? Side::Right : Side::Left;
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

JointArray Humanoid::standingPosture(const hal::Kinematics& kin) {
  JointArray q{};
  for (Side side : {Side::Left, Side::Right}) {
    hal::Pose3 sole = hal::Pose3::Identity();
    const Eigen::Vector3d hip = kin.hipInTorso(side);
    sole.translation() = Eigen::Vector3d(hip.x(), hip.y(), -kStandingHeight_m);
    const auto leg = kin.solveLeg(side, sole);
    if (leg) hal::Kinematics::legToJoints(side, *leg, q);
  }
  // Arms hang slightly out to the sides with the elbows a little bent forward.
  q[index(JointId::LShoulderRoll)] = 0.15;
  q[index(JointId::RShoulderRoll)] = -0.15;
  q[index(JointId::LElbow)] = -0.4;
  q[index(JointId::RElbow)] = -0.4;
  return q;
}

Humanoid::Humanoid(const hal::RobotModel& model, const hal::Pose2& start)
    : model_(model), kin_(model.body) {
  q_ = standingPosture(kin_);
  target_ = q_;
  enabled_.fill(true);
  // Torso straight above the start point; the left sole is the first planted foot.
  hal::Pose3 torso = hal::Pose3::Identity();
  torso.linear() =
      Eigen::AngleAxisd(start.heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  torso.translation() =
      Eigen::Vector3d(start.x_m, start.y_m, -soleInTorso(Side::Left).translation().z());
  stance_ = Side::Left;
  stance_sole_in_world_ = flattenToGround(torso * soleInTorso(stance_));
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

void Humanoid::pose() {
  // Stance switch: the other sole went more than the hysteresis below the planted one.
  const hal::Pose3 stance_sole = soleInTorso(stance_);
  const hal::Pose3 other_sole = soleInTorso(otherSide(stance_));
  const double other_height_m = (stance_sole.inverse() * other_sole).translation().z();
  if (other_height_m < -kStanceSwitch_m) {
    const hal::Pose3 torso = stance_sole_in_world_ * stance_sole.inverse();
    stance_ = otherSide(stance_);
    stance_sole_in_world_ = flattenToGround(torso * other_sole);
  }
  torso_in_world_ = stance_sole_in_world_ * soleInTorso(stance_).inverse();
  const hal::LinkPoses in_torso = kin_.linkPoses(q_);
  for (int l = 0; l < hal::kLinkCount; ++l) links_in_world_[l] = torso_in_world_ * in_torso[l];
}

void Humanoid::step(double dt_s, double speed_scale) {
  moveServos(dt_s, speed_scale);
  pose();
}

}  // namespace turf::world::detail
