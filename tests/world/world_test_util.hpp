// Small scene builders and command helpers shared by the world tests.
#pragma once

#include <algorithm>
#include <array>

#include "turf/hal/kinematics.hpp"
#include "turf/world/world.hpp"

namespace turf::world::testing {

/// The upright stand these tests' geometry is written for: soles flat right under the hips,
/// torso origin 0.295 m up, no lean (sole targets at z = -0.295 in the torso frame keep it).
inline StandSpec uprightStand(const hal::RobotModel& model) {
  const Eigen::Vector3d hip = hal::Kinematics(model.body).hipInTorso(hal::Side::Left);
  return {0.295, 0.0, hip.x(), hip.y()};
}

/// A world spec with one robot at the origin facing +x standing upright (uprightStand), no
/// ball, no posts, no noise.
inline WorldSpec quietSpec() {
  WorldSpec spec;
  spec.robots = {RobotSpec{}};
  spec.robots[0].stand = uprightStand(spec.model);
  spec.ball.present = false;
  spec.physics.joint_noise_rad = 0.0;
  spec.physics.gyro_noise_rad_s = 0.0;
  return spec;
}

/// Commands holding the given joint positions, all joints powered.
inline hal::Commands commandsFor(const std::array<double, hal::kJointCount>& q, double time_s) {
  hal::Commands c;
  c.time_s = time_s;
  for (int j = 0; j < hal::kJointCount; ++j) c.joints[j] = {q[j], true};
  return c;
}

/// Joint positions with both legs re-solved for sole targets given in the torso frame.
inline std::array<double, hal::kJointCount> withSoles(const hal::RobotModel& model,
                                                      std::array<double, hal::kJointCount> q,
                                                      const Eigen::Vector3d& left_sole_m,
                                                      const Eigen::Vector3d& right_sole_m) {
  const hal::Kinematics kin(model.body);
  for (hal::Side side : {hal::Side::Left, hal::Side::Right}) {
    hal::Pose3 sole = hal::Pose3::Identity();
    sole.translation() = side == hal::Side::Left ? left_sole_m : right_sole_m;
    const auto leg = kin.solveLeg(side, sole);
    if (leg) hal::Kinematics::legToJoints(side, *leg, q);
  }
  return q;
}

/// Steps the world `n` times, writing the same commands before each step.
inline void holdFor(World& world, const hal::Commands& c, int n) {
  for (int k = 0; k < n; ++k) {
    world.robot(0).read();
    world.robot(0).write(c);
    world.step();
  }
}

/// Moves both sole targets (torso frame) in a straight line from (l0, r0) to (l1, r1) over
/// `ticks` ticks, then holds `settle` more ticks, as a walk engine would; returns the
/// contact events of kind `kind` seen meanwhile.
inline int moveSoles(World& world, const std::array<double, hal::kJointCount>& q0,
                     const Eigen::Vector3d& l0, const Eigen::Vector3d& r0,
                     const Eigen::Vector3d& l1, const Eigen::Vector3d& r1, int ticks,
                     int settle = 10, ContactKind kind = ContactKind::RobotPost) {
  int events = 0;
  const hal::RobotModel& model = world.spec().model;
  for (int k = 1; k <= ticks + settle; ++k) {
    const double a = std::min(1.0, static_cast<double>(k) / ticks);
    const auto q = withSoles(model, q0, (1 - a) * l0 + a * l1, (1 - a) * r0 + a * r1);
    holdFor(world, commandsFor(q, world.time()), 1);
    for (const ContactEvent& e : world.newContacts()) events += e.kind == kind;
  }
  return events;
}

}  // namespace turf::world::testing
