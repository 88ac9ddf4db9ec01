// Walk realism and latency (issue 12 item 3): with the realism terms on, a kinematic robot no
// longer achieves its walk's odometry (the feet land off, turns slip), by more the larger the
// errors, the same way for the same seed; off, it achieves it as before. Camera frames arrive
// k ticks after their exposure stamp; a servo delay shifts the joints' response by whole ticks,
// for kinematic and dynamic robots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "turf/agents/walk_engine.hpp"
#include "turf/world/world_params.hpp"
#include "world_test_util.hpp"

namespace turf::world {
namespace {

/// A held velocity command (m/s, rad/s) for a duration.
struct Command {
  double duration_s, vx_m_s, vy_m_s, omega_rad_s;
};

/// The end of a walk: the walk's odometry, the achieved torso ground pose (start frame), and
/// the torso ground pose at every tick.
struct Walked {
  hal::Pose2 odometry;
  hal::Pose2 achieved;
  std::vector<hal::Pose2> track;
  long steps = 0;
  double errorM() const { return (achieved.position() - odometry.position()).norm(); }
};

WorldSpec walkSpec(const WalkRealismSpec& realism = {}) {
  WorldSpec spec;
  spec.robots = {RobotSpec{}};
  spec.robots[0].start = {0.5, -0.3, 0.7};
  spec.ball.present = false;
  spec.model.camera.frame_rate_hz = 0.0;  // no rendering
  spec.walk_realism = realism;
  return spec;
}

/// Drives robot 0 with the real walk engine (read, walk, write, step), as an agent does.
Walked walk(const WorldSpec& spec, std::uint64_t seed, const Command& c) {
  World world(spec, seed);
  hal::Robot& robot = world.robot(0);
  EXPECT_TRUE(robot.activate().ok);
  agents::WalkEngine engine(spec.model.body, agents::WalkParams{});
  const auto rest = standingPosture(spec.model, spec.robots[0].stand);
  Walked w;
  double last_s = 0.0;
  while (world.time() < c.duration_s - 1e-9) {
    const hal::Sensors s = robot.read();
    engine.setVelocity(c.vx_m_s, c.vy_m_s, c.omega_rad_s);
    const agents::WalkOutput legs = engine.update(s.time_s - last_s);
    last_s = s.time_s;
    auto q = rest;
    hal::Kinematics::legToJoints(hal::Side::Left, legs.left, q);
    hal::Kinematics::legToJoints(hal::Side::Right, legs.right, q);
    EXPECT_TRUE(robot.write(testing::commandsFor(q, s.time_s)).ok);
    world.step();
    w.track.push_back(spec.robots[0].start.inverse() * world.truth(0).base);
  }
  w.odometry = engine.odometry();
  w.achieved = w.track.back();
  w.steps = engine.stepCount();
  return w;
}

const Command kForward{20.0, 0.2, 0.0, 0.0};
const Command kTurnInPlace{6.0, 0.0, 0.0, 0.4};  // 2.4 rad: no wrap
const Command kCurve{10.0, 0.2, 0.0, 0.3};

WalkRealismSpec footErrors(double std_m) {
  WalkRealismSpec r;
  r.foot_length_std_m = std_m;
  r.foot_width_std_m = std_m;
  return r;
}

double medianFinalError(const WalkRealismSpec& r, const Command& c) {
  std::vector<double> e;
  for (std::uint64_t seed = 1; seed <= 7; ++seed) e.push_back(walk(walkSpec(r), seed, c).errorM());
  std::nth_element(e.begin(), e.begin() + 3, e.end());
  return e[3];
}

TEST(WalkRealism, OffAchievesTheOdometryAndTheIdealPresetIsOff) {
  const Walked w = walk(walkSpec(), 3, kCurve);
  EXPECT_GT(w.odometry.position().norm(), 1.0);
  EXPECT_LT(w.errorM(), 2e-3);
  EXPECT_FALSE(walkRealismPreset("ideal")->enabled());
  const Walked ideal = walk(walkSpec(*walkRealismPreset("ideal")), 3, kCurve);
  for (std::size_t k = 0; k < w.track.size(); ++k) {
    ASSERT_EQ(w.track[k].x_m, ideal.track[k].x_m);
    ASSERT_EQ(w.track[k].heading_rad, ideal.track[k].heading_rad);
  }
}

TEST(WalkRealism, FootErrorsMakeTruthAndOdometryDivergeMoreForLargerErrors) {
  const double small = medianFinalError(footErrors(0.002), kForward);
  const double large = medianFinalError(footErrors(0.008), kForward);
  // 80 steps, each off by a few mm: a random walk of the feet, well above rounding
  EXPECT_GT(small, 0.005);
  EXPECT_GT(large, 2.0 * small);
}

TEST(WalkRealism, SameSeedSameTrajectoryOtherSeedAnother) {
  const WorldSpec spec = walkSpec(*walkRealismPreset("realistic"));
  const Walked a = walk(spec, 11, kCurve), b = walk(spec, 11, kCurve), c = walk(spec, 12, kCurve);
  ASSERT_EQ(a.track.size(), b.track.size());
  for (std::size_t k = 0; k < a.track.size(); ++k) {
    ASSERT_EQ(a.track[k].x_m, b.track[k].x_m);
    ASSERT_EQ(a.track[k].y_m, b.track[k].y_m);
    ASSERT_EQ(a.track[k].heading_rad, b.track[k].heading_rad);
  }
  EXPECT_GT((a.achieved.position() - c.achieved.position()).norm(), 1e-3);
}

TEST(WalkRealism, TurnSlipLosesTheFractionOnATurnInPlaceAndLessWhileWalking) {
  WalkRealismSpec slip;
  slip.turn_slip = 0.3;
  const Walked turn = walk(walkSpec(slip), 1, kTurnInPlace);
  ASSERT_GT(turn.odometry.heading_rad, 1.5);
  // unwrap the achieved heading along the track
  double achieved = 0.0;
  for (std::size_t k = 1; k < turn.track.size(); ++k)
    achieved += hal::wrapAngle(turn.track[k].heading_rad - turn.track[k - 1].heading_rad);
  const double kept_in_place = achieved / turn.odometry.heading_rad;
  EXPECT_NEAR(kept_in_place, 0.7, 0.07);
  const Walked curve = walk(walkSpec(slip), 1, kCurve);
  double curve_achieved = 0.0;
  for (std::size_t k = 1; k < curve.track.size(); ++k)
    curve_achieved += hal::wrapAngle(curve.track[k].heading_rad - curve.track[k - 1].heading_rad);
  const double kept_walking = curve_achieved / curve.odometry.heading_rad;
  EXPECT_GT(kept_walking, kept_in_place + 0.05);
  EXPECT_LT(kept_walking, 0.999);
  // a straight walk does not turn, so nothing slips
  EXPECT_LT(walk(walkSpec(slip), 1, kForward).errorM(), 2e-3);
}

TEST(WalkRealism, StepScaleBiasScalesTheDistanceWalked) {
  WalkRealismSpec bias;
  bias.step_scale_std = 0.1;
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Walked w = walk(walkSpec(bias), seed, kForward);
    worst = std::max(worst, std::abs(w.achieved.x_m / w.odometry.x_m - 1.0));
  }
  EXPECT_GT(worst, 0.02);
}

TEST(WalkRealism, OutOfRangeValuesAreRefusedByTheWorld) {
  WorldSpec spec = walkSpec();
  spec.walk_realism.turn_slip = 1.5;
  try {
    World w(spec, 1);
    FAIL() << "accepted turn_slip 1.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("walk_realism.turn_slip"), std::string::npos);
  }
  spec = walkSpec();
  spec.latency.servo_delay_s = -0.01;
  EXPECT_THROW(World(spec, 1), std::invalid_argument);
}

/// Read frames over 0.5 s: (sensors time - frame stamp) of every frame read.
std::vector<double> frameAges(int camera_ticks) {
  WorldSpec spec = testing::quietSpec();
  spec.model.camera.width = 32;
  spec.model.camera.height = 24;
  spec.model.camera.intrinsics.fx_px = 27.0;
  spec.model.camera.intrinsics.fy_px = 27.0;
  spec.model.camera.intrinsics.cx_px = 16.0;
  spec.model.camera.intrinsics.cy_px = 12.0;
  spec.latency.camera_ticks = camera_ticks;
  World world(spec, 1);
  world.robot(0).activate();
  std::vector<double> ages;
  for (int k = 0; k < 50; ++k) {
    const hal::Sensors s = world.robot(0).read();
    if (s.camera) ages.push_back(s.time_s - s.camera->stamp_s);
    world.step();
  }
  return ages;
}

TEST(Latency, CameraFramesArriveTheGivenTicksAfterTheirExposure) {
  const std::vector<double> now = frameAges(0), late = frameAges(3);
  ASSERT_GE(now.size(), 12u);
  ASSERT_GE(late.size(), 12u);
  for (double a : now) EXPECT_NEAR(a, 0.0, 1e-9);
  for (double a : late) EXPECT_NEAR(a, 0.03, 1e-9);
}

/// Head pan position at every tick after a step command to 0.5 rad at t = 0.
std::vector<double> panResponse(Fidelity fidelity, double servo_delay_s) {
  WorldSpec spec = testing::quietSpec();
  spec.model.camera.frame_rate_hz = 0.0;
  spec.robots[0].fidelity = fidelity;
  spec.latency.servo_delay_s = servo_delay_s;
  World world(spec, 1);
  world.robot(0).activate();
  auto q = standingPosture(spec.model, spec.robots[0].stand);
  q[hal::index(hal::JointId::HeadPan)] = 0.5;
  std::vector<double> pan;
  for (int k = 0; k < 30; ++k) {
    const hal::Sensors s = world.robot(0).read();
    pan.push_back(s.joints[hal::index(hal::JointId::HeadPan)].position_rad);
    world.robot(0).write(testing::commandsFor(q, s.time_s));
    world.step();
  }
  return pan;
}

void expectShiftedBy(const std::vector<double>& base, const std::vector<double>& late, int ticks,
                     double tolerance) {
  // the delayed response is the undelayed one, `ticks` later; before that, nothing moves
  for (int k = 0; k <= ticks; ++k) EXPECT_NEAR(late[k], base[0], tolerance) << "tick " << k;
  for (std::size_t k = ticks; k < late.size(); ++k)
    EXPECT_NEAR(late[k], base[k - ticks], tolerance) << "tick " << k;
  EXPECT_GT(base[ticks + 1] - base[0], 0.01);  // and it does move
}

TEST(Latency, ServoDelayShiftsTheKinematicJointResponseByWholeTicks) {
  const auto base = panResponse(Fidelity::Kinematic, 0.0);
  expectShiftedBy(base, panResponse(Fidelity::Kinematic, 0.04), 4, 1e-12);
  // rounded to control ticks: 0.034 s is 3 ticks at 100 Hz
  expectShiftedBy(base, panResponse(Fidelity::Kinematic, 0.034), 3, 1e-12);
}

TEST(Latency, ServoDelayShiftsTheDynamicJointResponse) {
  const auto base = panResponse(Fidelity::Dynamic, 0.0);
  const auto late = panResponse(Fidelity::Dynamic, 0.05);
  // under physics the body is not exactly the same 5 ticks later (it settles meanwhile), but
  // the head has not started turning while the command is in flight
  EXPECT_GT(base[5] - base[0], 0.01);
  EXPECT_LT(std::abs(late[5] - late[0]), 0.005);
  EXPECT_NEAR(late[15], base[10], 0.02);
}

}  // namespace
}  // namespace turf::world
