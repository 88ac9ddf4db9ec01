// The static scene of a WorldSpec as plain shapes, shared by the Bullet world and the
// renderer so both see exactly the same geometry: the KidSize field (carpet and lines, on
// the ground plane), obstacle posts and slalom goalposts, and the two soccer goals.
// Field layout follows the RoboCup Humanoid KidSize rules (field 9 x 6 m, lines 5 cm).
#pragma once

#include <vector>

#include "mesh.hpp"
#include "turf/world/world_spec.hpp"

namespace turf::world::detail {

/// What a static solid is, for contacts and labels.
enum class SolidKind : std::uint8_t { Post, SoccerGoal };

/// A static solid: a cylinder along its local z axis or a box, centred at `pose`.
struct StaticSolid {
  enum class Shape : std::uint8_t { Cylinder, Box };
  Shape shape = Shape::Cylinder;                     ///< which primitive
  hal::Pose3 pose = hal::Pose3::Identity();          ///< centre and orientation, scenario frame
  double radius_m = 0.0;                             ///< cylinder radius
  double half_length_m = 0.0;                        ///< cylinder half length along local z
  Eigen::Vector3d half_m = Eigen::Vector3d::Zero();  ///< box half extents
  Material material;                                 ///< colour and truth class
  SolidKind kind = SolidKind::Post;                  ///< post or soccer goal part
  int index = 0;  ///< post index, or goal index (0: -x end, 1: +x end)
};

/// Pose of the field frame (x along the touchlines) in the scenario frame.
hal::Pose3 fieldInScenario(const FieldSpec& field);
/// All static solids: posts first (in spec order), then the soccer goals' posts and crossbars.
std::vector<StaticSolid> staticSolids(const WorldSpec& spec);
/// Appends the ground layer (carpet, then the lines on top, in painter's order).
void buildGround(const FieldSpec& field, std::vector<Vertex>& out,
                 const Lighting& lighting = idealLighting());
/// Appends the meshes of static solids.
void buildSolids(const std::vector<StaticSolid>& solids, std::vector<Vertex>& out,
                 const Lighting& lighting = idealLighting());

/// Cylinder tessellation used everywhere.
inline constexpr int kCylinderSegments = 16;

}  // namespace turf::world::detail
