// Low-poly triangle meshes for the OSMesa renderer, built on the CPU in scenario coordinates.
// Idea: every vertex carries two colours, a Lambert-shaded one for the camera image (directional
// lights, computed here once per vertex, so GL lighting stays off) and a flat class colour for
// ground-truth renders, so both renders share one vertex array. Two lightings: the ideal one
// (one light, ambient 0.75: nearly flat colours) and the realistic one of the camera realism
// switch `camera.shading` (ambient 0.35 and three lights: vertical surfaces show gradients).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "turf/world/world.hpp"
#include "turf/world/world_spec.hpp"

namespace turf::world::detail {

/// One vertex as the GL arrays read it (interleaved, 20 bytes).
struct Vertex {
  float x, y, z;                       ///< position in the scenario frame, m
  std::array<std::uint8_t, 4> shaded;  ///< lit colour, RGBA
  std::array<std::uint8_t, 4> label;   ///< truth colour, RGBA (see labelColour)
};

/// Colour and truth class of a surface.
struct Material {
  Rgb rgb;           ///< base colour
  TruthLabel label;  ///< ground-truth class
};

/// One directional light.
struct DirectionalLight {
  Eigen::Vector3d towards_light;  ///< unit vector from the surface towards the light
  double intensity = 0.0;         ///< Lambert weight
};

/// Ambient term plus directional lights: colour = base * (ambient + sum_i w_i max(0, n . l_i)).
struct Lighting {
  double ambient = 0.75;                 ///< ambient weight
  std::vector<DirectionalLight> lights;  ///< directional lights
};

/// The ideal camera's lighting: ambient 0.75, one light of 0.25 high from the front left.
const Lighting& idealLighting();
/// The realistic lighting (`camera.shading`): ambient 0.35, key 0.5, fill 0.3, rim 0.15.
const Lighting& realisticLighting();

/// Flat colour that encodes a truth label (red channel = 32 * label).
std::array<std::uint8_t, 4> labelColour(TruthLabel label);
/// Inverse of labelColour for a read-back red value (nearest label).
TruthLabel labelFromRed(std::uint8_t red);
/// Lambert shading of a base colour for a unit surface normal under `lighting`.
std::array<std::uint8_t, 4> shade(const Rgb& rgb, const Eigen::Vector3d& normal,
                                  const Lighting& lighting = idealLighting());

/// Appends triangles to a vertex array. Winding is made counter-clockwise seen from outside
/// (from the side the normals point to), so back-face culling is safe.
class MeshBuilder {
 public:
  /// Builder writing into `out` (not owned), shading with `lighting` (not owned).
  explicit MeshBuilder(std::vector<Vertex>& out, const Lighting& lighting = idealLighting())
      : out_(out), lighting_(lighting) {}

  /// One triangle with per-vertex normals (the outward side is the mean normal's side).
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& na, const Eigen::Vector3d& nb, const Eigen::Vector3d& nc,
                const Material& m);
  /// A flat triangle with one face normal.
  void flatTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    const Eigen::Vector3d& n, const Material& m);
  /// A box with half extents `half_m` centred at `pose` (12 triangles).
  void box(const hal::Pose3& pose, const Eigen::Vector3d& half_m, const Material& m);
  /// A closed cylinder along the local z axis of `pose`, centred there.
  void cylinder(const hal::Pose3& pose, double radius_m, double half_length_m, int segments,
                const Material& m);
  /// A sphere (latitude-longitude tessellation).
  void sphere(const Eigen::Vector3d& centre_m, double radius_m, int slices, int stacks,
              const Material& m);
  /// A ground-plane rectangle of half sizes (hx, hy) at `pose` (normal +z).
  void groundRect(const hal::Pose3& pose, double hx_m, double hy_m, const Material& m);
  /// A ground-plane annulus at `pose` (normal +z).
  void groundRing(const hal::Pose3& pose, double inner_m, double outer_m, int segments,
                  const Material& m);

 private:
  void push(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Material& m);
  std::vector<Vertex>& out_;
  const Lighting& lighting_;
};

}  // namespace turf::world::detail
