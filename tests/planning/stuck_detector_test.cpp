// Stuck detector: no progress of 0.1 m toward the goal within 5 s.
#include "turf/planning/stuck_detector.hpp"

#include <gtest/gtest.h>

namespace turf::planning {
namespace {

TEST(StuckDetector, SteadyProgressIsNotStuck) {
  StuckDetector d;
  for (int i = 0; i <= 200; ++i) EXPECT_FALSE(d.update(0.1 * i, 3.0 - 0.01 * i));  // 0.1 m/s
}

TEST(StuckDetector, NoProgressForFiveSecondsIsStuck) {
  StuckDetector d;
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(d.update(0.1 * i, 2.0)) << i;
  EXPECT_TRUE(d.update(5.0, 2.0));
  EXPECT_TRUE(d.stuck());
  EXPECT_DOUBLE_EQ(d.secondsWithoutProgress(), 5.0);
}

TEST(StuckDetector, DitheringBelowTheThresholdIsNotProgress) {
  StuckDetector d;
  bool stuck = false;
  for (int i = 0; i <= 60 && !stuck; ++i) stuck = d.update(0.1 * i, 2.0 - 0.09 * (i % 2));
  EXPECT_TRUE(stuck);
}

TEST(StuckDetector, ProgressAndResetClearIt) {
  StuckDetector d({0.1, 5.0});
  d.update(0.0, 2.0);
  EXPECT_TRUE(d.update(6.0, 2.0));
  EXPECT_FALSE(d.update(6.5, 1.85));  // 0.15 m closer
  d.reset();
  EXPECT_FALSE(d.update(100.0, 5.0));
  EXPECT_FALSE(d.stuck());
}

}  // namespace
}  // namespace turf::planning
