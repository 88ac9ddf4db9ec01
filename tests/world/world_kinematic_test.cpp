// Kinematic posing: the body moves only because the legs moved, with the stance foot
// planted (torso_in_world = stance_sole_in_world * inverse(sole_in_torso)).
#include <gtest/gtest.h>

#include "world_test_util.hpp"

namespace turf::world {
namespace {

using testing::commandsFor;
using testing::holdFor;
using testing::quietSpec;
using testing::withSoles;

Eigen::Vector3d hip(const hal::RobotModel& m, hal::Side side) {
  return hal::Kinematics(m.body).hipInTorso(side);
}

TEST(WorldKinematic, StartsStandingAtTheStartPose) {
  WorldSpec spec = quietSpec();
  spec.robots[0].start = {0.5, -0.3, 0.7};
  World world(spec, 3);
  const RobotTruth t = world.truth(0);
  EXPECT_NEAR(t.base.x_m, 0.5, 1e-12);
  EXPECT_NEAR(t.base.y_m, -0.3, 1e-12);
  EXPECT_NEAR(t.base.heading_rad, 0.7, 1e-12);
  EXPECT_NEAR(t.torso.translation().z(), 0.295, 1e-9);
  EXPECT_NEAR((t.torso.linear() * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-12);  // no tilt
  EXPECT_FALSE(t.fallen);
}

TEST(WorldKinematic, HoldingStillStaysPutExactly) {
  WorldSpec spec = quietSpec();
  spec.physics.joint_noise_rad = 0.001;  // noise on readings must not move the body
  World world(spec, 3);
  world.robot(0).activate();
  const RobotTruth before = world.truth(0);
  holdFor(world, commandsFor(standingPosture(spec.model, spec.robots[0].stand), 0.0), 200);
  const RobotTruth after = world.truth(0);
  EXPECT_TRUE(after.torso.matrix() == before.torso.matrix());
  EXPECT_TRUE(after.camera.matrix() == before.camera.matrix());
}

TEST(WorldKinematic, ShiftingBothSolesBackMovesTheTorsoForward) {
  WorldSpec spec = quietSpec();
  World world(spec, 3);
  world.robot(0).activate();
  const auto q0 = standingPosture(spec.model, spec.robots[0].stand);
  const Eigen::Vector3d l = hip(spec.model, hal::Side::Left) + Eigen::Vector3d(-0.02, 0, 0);
  const Eigen::Vector3d r = hip(spec.model, hal::Side::Right) + Eigen::Vector3d(-0.02, 0, 0);
  const auto q = withSoles(spec.model, q0, {l.x(), l.y(), -0.295}, {r.x(), r.y(), -0.295});
  holdFor(world, commandsFor(q, 0.0), 100);
  const RobotTruth t = world.truth(0);
  EXPECT_NEAR(t.torso.translation().x(), 0.02, 1e-9);
  EXPECT_NEAR(t.torso.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(t.torso.translation().z(), 0.295, 1e-9);
}

TEST(WorldKinematic, ServosRespectTheSpeedLimit) {
  WorldSpec spec = quietSpec();
  World world(spec, 3);
  hal::Robot& robot = world.robot(0);
  robot.activate();
  auto q = standingPosture(spec.model, spec.robots[0].stand);
  q[hal::index(hal::JointId::HeadPan)] = 1.0;
  holdFor(world, commandsFor(q, 0.0), 1);
  const double per_tick = spec.model.joint(hal::JointId::HeadPan).max_speed_rad_s * 0.01;
  EXPECT_NEAR(robot.read().joints[hal::index(hal::JointId::HeadPan)].position_rad, per_tick, 1e-12);
  EXPECT_NEAR(robot.read().joints[hal::index(hal::JointId::HeadPan)].velocity_rad_s,
              per_tick / 0.01, 1e-9);
}

TEST(WorldKinematic, SteppingOntoTheSwingFootSwitchesStance) {
  WorldSpec spec = quietSpec();
  World world(spec, 3);
  world.robot(0).activate();
  const auto q0 = standingPosture(spec.model, spec.robots[0].stand);
  const Eigen::Vector3d hl = hip(spec.model, hal::Side::Left);
  const Eigen::Vector3d hr = hip(spec.model, hal::Side::Right);
  const Eigen::Vector3d left{hl.x(), hl.y(), -0.295};
  const Eigen::Vector3d right{hr.x(), hr.y(), -0.295};
  const Eigen::Vector3d up(0, 0, 0.03), ahead(0.04, 0, 0), down(0, 0, -0.035);
  // 1. Lift the right foot 3 cm: the body stays where it is (left foot planted).
  testing::moveSoles(world, q0, left, right, left, right + up, 60);
  EXPECT_NEAR(world.truth(0).torso.translation().x(), 0.0, 1e-9);
  EXPECT_NEAR(world.truth(0).torso.translation().z(), 0.295, 1e-9);
  // 2. Swing it 4 cm forward in the air.
  testing::moveSoles(world, q0, left, right + up, left, right + up + ahead, 60);
  EXPECT_NEAR(world.truth(0).torso.translation().x(), 0.0, 1e-9);
  // 3. Put it down 5 mm below the left sole: the right foot becomes the stance foot once it
  //    is 0.1 mm lower (planted flat where it was), and the body then stands on
  //    the right leg: torso height = right leg length, the left foot 5 mm in the air.
  testing::moveSoles(world, q0, left, right + up + ahead, left, right + up + ahead + down, 60);
  const Eigen::Vector3d p3 = world.truth(0).torso.translation();
  EXPECT_NEAR(p3.z(), 0.300, 1e-9);
  EXPECT_NEAR(p3.x(), 0.0, 1e-4);
  // 4. Shift the body 3 cm forward over the new stance foot (right sole 3 cm back): the
  //    torso follows the right foot, the lifted left foot comes along.
  const Eigen::Vector3d back(-0.03, 0, 0);
  const Eigen::Vector3d r3 = right + up + ahead + down;
  testing::moveSoles(world, q0, left, r3, left + back, r3 + back, 60);
  const Eigen::Vector3d p4 = world.truth(0).torso.translation();
  EXPECT_NEAR(p4.x() - p3.x(), 0.03, 1e-6);
  EXPECT_NEAR(p4.y() - p3.y(), 0.0, 1e-6);
  EXPECT_NEAR(p4.z(), p3.z(), 1e-6);
}

TEST(WorldKinematic, AFootLandingWhileSlidingIsPlantedWhereItTouchedDown) {
  WorldSpec spec = quietSpec();
  spec.physics.servo_max_speed_scale = 1000.0;  // every target reached within its tick
  World world(spec, 3);
  world.robot(0).activate();
  const auto q0 = standingPosture(spec.model, spec.robots[0].stand);
  const Eigen::Vector3d hl = hip(spec.model, hal::Side::Left);
  const Eigen::Vector3d hr = hip(spec.model, hal::Side::Right);
  const Eigen::Vector3d left{hl.x(), hl.y(), -0.295};
  const Eigen::Vector3d right{hr.x(), hr.y(), -0.295};
  const Eigen::Vector3d up(0, 0, 0.001), down(0, 0, -0.001), ahead(0.02, 0, 0);
  testing::moveSoles(world, q0, left, right, left, right + up, 10);  // right foot 1 mm up
  EXPECT_NEAR(world.truth(0).torso.translation().x(), 0.0, 1e-9);
  // One tick: the right sole slides 2 cm forward and from 1 mm above to 1 mm below the left
  // one. It touched down half way, 1 cm ahead; the body then stands on it, 1 mm higher.
  testing::moveSoles(world, q0, left, right + up, left, right + down + ahead, 1, 0);
  const Eigen::Vector3d p = world.truth(0).torso.translation();
  EXPECT_NEAR(p.x(), -0.01, 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.z(), 0.296, 1e-9);
}

TEST(WorldKinematic, ExtremeLegAnglesTipTheBodyOver) {
  WorldSpec spec = quietSpec();
  World world(spec, 3);
  world.robot(0).activate();
  auto q = standingPosture(spec.model, spec.robots[0].stand);
  // Ankles pitched hard on both feet: the body leans far forward and counts as fallen.
  q[hal::index(hal::JointId::LAnklePitch)] += 1.3;
  q[hal::index(hal::JointId::RAnklePitch)] += 1.3;
  holdFor(world, commandsFor(q, 0.0), 100);
  EXPECT_TRUE(world.truth(0).fallen);
}

TEST(WorldKinematic, ImuReadsGravityAtRestAndTiltWhenLeaning) {
  WorldSpec spec = quietSpec();
  World world(spec, 3);
  hal::Robot& robot = world.robot(0);
  robot.activate();
  auto q = standingPosture(spec.model, spec.robots[0].stand);
  holdFor(world, commandsFor(q, 0.0), 5);
  hal::Sensors s = robot.read();
  EXPECT_TRUE(s.imu.valid);
  EXPECT_NEAR(s.imu.accel_m_s2.z(), 9.81, 1e-6);
  EXPECT_NEAR(s.imu.gyro_rad_s.norm(), 0.0, 1e-9);
  // Pitch both ankles by 0.2 rad: the whole body pitches about the ankles.
  q[hal::index(hal::JointId::LAnklePitch)] += 0.2;
  q[hal::index(hal::JointId::RAnklePitch)] += 0.2;
  holdFor(world, commandsFor(q, 0.0), 50);
  s = robot.read();
  EXPECT_NEAR(std::abs(s.imu.pitch_rad), 0.2, 1e-6);
  EXPECT_NEAR(s.imu.roll_rad, 0.0, 1e-9);
}

}  // namespace
}  // namespace turf::world
