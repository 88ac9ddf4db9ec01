// The Bullet side of a World: ground plane, static posts and goals, the dynamic ball, and
// one kinematic box per humanoid link. Bullet types stay in physics.cpp (pimpl).
// Contacts: Bullet's default broadphase filter drops kinematic-static and
// kinematic-kinematic pairs, so robot links get their own group and a pair filter (all pairs
// except the ground and links of the same robot); Bullet then keeps manifolds for them but
// gives no response (both bodies have infinite mass). After every substep the manifolds are
// scanned; a pair touches when a contact point is within kTouchDistance_m. The ball is pushed
// by the kinematic links through Bullet's normal contact response; link transforms are
// interpolated over the fixed substeps so Bullet derives their velocities from consecutive
// poses.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "scene.hpp"
#include "turf/hal/kinematics.hpp"
#include "turf/world/world.hpp"

namespace turf::world::detail {

/// A pair that touches now (one per kind, robot and other).
struct Touch {
  ContactKind kind;         ///< what touches
  int robot = -1;           ///< robot index (-1 for ball contacts)
  int other = -1;           ///< post, goal or robot index; -1 for the ball
  Eigen::Vector3d point_m;  ///< a contact point, scenario frame

  /// Order used to compare touch sets from tick to tick.
  friend bool operator<(const Touch& a, const Touch& b) {
    if (a.kind != b.kind) return a.kind < b.kind;
    if (a.robot != b.robot) return a.robot < b.robot;
    return a.other < b.other;
  }
};

/// Link box half extents, by hal::Link index.
using LinkExtents = std::array<Eigen::Vector3d, hal::kLinkCount>;

/// The Bullet world of one World. Not thread-safe.
class Physics {
 public:
  /// Two pairs closer than this touch, m.
  static constexpr double kTouchDistance_m = 0.001;

  /// Builds the bodies; `initial_links` holds each robot's link poses at the start.
  Physics(const WorldSpec& spec, const std::vector<StaticSolid>& solids, const LinkExtents& extents,
          const std::vector<hal::LinkPoses>& initial_links);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  /// Moves the links from their current poses to `links` over `substeps` fixed substeps of
  /// dt_s / substeps each, stepping Bullet after each.
  void step(double dt_s, int substeps, const std::vector<hal::LinkPoses>& links);
  /// Every pair that touched at any substep of the last tick, sorted and unique by
  /// (kind, robot, other).
  std::vector<Touch> touching() const;
  /// Ball centre, scenario frame (zero when there is no ball).
  Eigen::Vector3d ballPosition() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace turf::world::detail
