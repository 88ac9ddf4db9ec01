// Dribbling decisions (agents/dribble.hpp): which phase, which way, never pushing the ball
// backward.
#include "turf/agents/dribble.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace turf::agents {
namespace {

const Eigen::Vector2d kTarget{3.0, 0.0};
const Eigen::Vector2d kBall{1.0, 0.0};
const Eigen::Vector2d kAlongX{1.0, 0.0};

DribbleDecision decide(const hal::Pose2& me, bool was_dribbling = false,
                       const Eigen::Vector2d& travel = kAlongX) {
  return decideDribble(DribbleParams{}, me, kBall, travel, kTarget, planning::MotionLimits{},
                       was_dribbling);
}

TEST(Dribble, BehindTheBallAndFacingTheLineItDribblesForward) {
  const DribbleDecision d = decide({0.8, 0.0, 0.0});
  EXPECT_EQ(d.phase, "dribble");
  ASSERT_TRUE(d.direct);
  EXPECT_GT(d.command.vx_m_s, 0.05);
  EXPECT_LE(d.command.vx_m_s, DribbleParams{}.speed_m_s + 1e-12);
  EXPECT_NEAR(d.command.vy_m_s, 0.0, 1e-9);
}

TEST(Dribble, SidestepsToKeepTheBallCentred) {
  // ball 3 cm to the robot's left: step left, still dribbling
  const DribbleDecision d = decide({0.8, -0.03, 0.0}, true);
  EXPECT_EQ(d.phase, "dribble");
  EXPECT_GT(d.command.vy_m_s, 0.0);
}

TEST(Dribble, OnTheTargetsSideItPassesTheBallOnItsOwnSide) {
  // robot between the ball and the target, a little to the left: pass on the left, behind-ish
  const DribbleDecision d = decide({1.4, 0.1, M_PI});
  EXPECT_EQ(d.phase, "pass");
  EXPECT_FALSE(d.direct);
  EXPECT_GT(d.target_in_field.y(), kBall.y() + 0.2);
  EXPECT_LT(d.target_in_field.x(), kBall.x());
  const DribbleDecision right = decide({1.4, -0.1, M_PI});
  EXPECT_LT(right.target_in_field.y(), kBall.y() - 0.2);
}

TEST(Dribble, FromFarBehindItApproachesThePointBehindTheBall) {
  const DribbleDecision d = decide({-0.5, 0.6, 0.0});
  EXPECT_EQ(d.phase, "approach");
  EXPECT_FALSE(d.direct);
  EXPECT_NEAR(d.target_in_field.x(), kBall.x() - DribbleParams{}.behind_ball_m, 1e-9);
  EXPECT_NEAR(d.target_in_field.y(), kBall.y(), 1e-9);
}

TEST(Dribble, NearTheApproachPointItAlignsWithTheLineOfTravel) {
  // at the approach point but facing 60 degrees off the line: turn toward it, not dribble
  const DribbleDecision d = decide({0.78, 0.0, 1.05});
  EXPECT_EQ(d.phase, "align");
  ASSERT_TRUE(d.direct);
  EXPECT_LT(d.command.omega_rad_s, 0.0);
}

TEST(Dribble, TheLineOfTravelComesFromThePlannedPath) {
  // a path from the ball bending left around an obstacle: travel points up the first leg
  const std::vector<Eigen::Vector2d> path{{1.0, 0.0}, {1.3, 0.3}, {2.0, 0.3}, {3.0, 0.0}};
  const Eigen::Vector2d u = travelDirection(path, kBall, kTarget, 0.3);
  EXPECT_NEAR(u.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(u.y(), u.x()), M_PI / 4, 1e-6);
  // no usable path: straight to the target
  const Eigen::Vector2d straight = travelDirection({}, kBall, kTarget, 0.3);
  EXPECT_NEAR(straight.x(), 1.0, 1e-12);
  // the travel line changes the approach point: behind the ball along the path's direction
  const DribbleDecision d = decide({0.0, -1.0, 0.0}, false, u);
  EXPECT_EQ(d.phase, "approach");
  EXPECT_LT(d.target_in_field.y(), kBall.y());
  EXPECT_LT(d.target_in_field.x(), kBall.x());
}

TEST(Dribble, TheBallGettingAwayEndsDribbling) {
  // the ball rolled 0.6 m ahead: no longer dribbling, go behind it again
  const DribbleDecision d = decide({0.4, 0.0, 0.0}, true);
  EXPECT_EQ(d.phase, "approach");
}

TEST(Dribble, AtTheTargetItStandsStill) {
  const DribbleDecision d = decideDribble(DribbleParams{}, {2.7, 0.0, 0.0}, {2.95, 0.02}, kAlongX,
                                          kTarget, planning::MotionLimits{}, true);
  EXPECT_EQ(d.phase, "done");
  EXPECT_TRUE(d.direct);
  EXPECT_EQ(d.command.vx_m_s, 0.0);
  EXPECT_EQ(d.command.omega_rad_s, 0.0);
}

}  // namespace
}  // namespace turf::agents
