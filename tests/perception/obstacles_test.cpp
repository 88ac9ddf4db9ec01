// Obstacles from the grid (paper sec. VI): clusters with centre, radius and nearest point,
// tracked with stable ids.
#include "turf/perception/obstacles.hpp"

#include <gtest/gtest.h>

namespace turf::perception {
namespace {

/// Marks the 3x3 cells around each point occupied (5 hits).
void addBlocks(OccupancyGrid& g, const std::vector<Eigen::Vector2f>& centres) {
  for (int k = 0; k < 5; ++k) {
    GroundScan s;
    for (const auto& c : centres)
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          GroundRay r;
          r.state = ColumnState::Blocked;
          r.has_hit = true;
          r.far_in_body = r.near_in_body = c + Eigen::Vector2f(0.02f * dx, 0.02f * dy);
          s.rays.push_back(r);
        }
    g.integrate(s, 0.0);
  }
}

OccupancyGridParams params() {
  OccupancyGridParams p;
  p.hit_depth_m = 0.0;
  p.decay_time_constant_s = 0.0;
  return p;
}

TEST(Obstacles, ClustersGiveCentreRadiusAndNearestPoint) {
  OccupancyGrid g(params());
  addBlocks(g, {{0.81f, 0.31f}, {0.51f, -0.19f}});
  const auto obs = clusterObstacles(g);
  ASSERT_EQ(obs.size(), 2u);
  // nearest first
  EXPECT_NEAR(obs[0].centre_in_body.x(), 0.51, 1e-6);
  EXPECT_NEAR(obs[0].centre_in_body.y(), -0.19, 1e-6);
  EXPECT_EQ(obs[0].cell_count, 9);
  EXPECT_NEAR(obs[0].radius_m, std::sqrt(2.0) * 0.02 + 0.01, 1e-6);
  EXPECT_NEAR(obs[0].nearest_in_body.x(), 0.49, 1e-6);
  EXPECT_NEAR(obs[0].nearest_in_body.y(), -0.17, 1e-6);
  EXPECT_NEAR(obs[0].distance_m, obs[0].nearest_in_body.norm(), 1e-12);
  EXPECT_NEAR(obs[1].centre_in_body.x(), 0.81, 1e-6);
}

TEST(Obstacles, SmallClustersAreNoise) {
  OccupancyGrid g(params());
  GroundScan s;
  GroundRay r;
  r.has_hit = true;
  r.far_in_body = r.near_in_body = {0.61f, 0.01f};
  s.rays.push_back(r);
  for (int k = 0; k < 5; ++k) g.integrate(s, 0.0);
  EXPECT_TRUE(clusterObstacles(g).empty());
}

TEST(Obstacles, TrackerKeepsIdsWhileTheRobotMoves) {
  OccupancyGrid g(params());
  addBlocks(g, {{0.81f, 0.31f}, {0.51f, -0.19f}});
  ObstacleTracker tracker;
  const auto first = tracker.update(g);
  ASSERT_EQ(first.size(), 2u);
  const int id_far = first[1].id, id_near = first[0].id;
  EXPECT_NE(id_far, id_near);

  // the robot walks 0.3 m forward in small steps and turns a little; ids stay
  for (int i = 0; i < 6; ++i) g.applyOdometry({0.05, 0.0, 0.03});
  const auto later = tracker.update(g);
  ASSERT_EQ(later.size(), 2u);
  for (const auto& o : later) {
    EXPECT_TRUE(o.id == id_far || o.id == id_near);
    EXPECT_EQ(o.age_updates, 2);
  }
  // a new obstacle gets a new id
  addBlocks(g, {{1.2f, -0.6f}});
  const auto third = tracker.update(g);
  ASSERT_EQ(third.size(), 3u);
  int new_ids = 0;
  for (const auto& o : third) new_ids += (o.id != id_far && o.id != id_near);
  EXPECT_EQ(new_ids, 1);
}

}  // namespace
}  // namespace turf::perception
