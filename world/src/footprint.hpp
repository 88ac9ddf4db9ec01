// Horizontal clearance between a humanoid and vertical cylinders. Idea: the footprint is
// the union of the ground projections of the link boxes (each projection = convex hull of
// the box's 8 corners, Andrew's monotone chain); the clearance to a post is the signed
// distance from the post axis to that hull minus the post radius (negative inside).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "turf/hal/kinematics.hpp"

namespace turf::world::detail {

/// Convex hull (counter-clockwise, no repeated first point) of points in the plane.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);
/// Signed distance from p to a convex CCW polygon's boundary: negative when p is inside.
double signedDistanceToConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);
/// Ground projection (convex hull) of a box with half extents `half_m` at `pose`.
std::vector<Eigen::Vector2d> boxFootprint(const hal::Pose3& pose, const Eigen::Vector3d& half_m);
/// Lowest z of a box at `pose`, m.
double boxMinZ(const hal::Pose3& pose, const Eigen::Vector3d& half_m);

}  // namespace turf::world::detail
