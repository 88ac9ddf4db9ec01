// Triangle mesh primitives (box, cylinder, UV sphere, ground rectangles and rings) with
// per-vertex Lambert shading: colour = base * (ambient + sum of w_i max(0, n . l_i)).
#include "mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace turf::world::detail {
namespace {

using Eigen::Vector3d;

}  // namespace

const Lighting& idealLighting() {
  // one light high, a little from the front-left of the field
  static const Lighting l{0.75, {{Vector3d(0.3, 0.2, 1.0).normalized(), 0.25}}};
  return l;
}

const Lighting& realisticLighting() {
  // key light from the front left at about 55 deg elevation, a fill light opposite it and a
  // low rim light from the left: a horizontal surface gets about 1.0 (as under the ideal
  // lighting), a vertical one between 0.35 and 0.75 depending on its facing
  static const Lighting l{0.35,
                          {{Vector3d(0.5, 0.3, 0.8).normalized(), 0.5},
                           {Vector3d(-0.6, -0.4, 0.7).normalized(), 0.3},
                           {Vector3d(0.0, 0.9, 0.4).normalized(), 0.15}}};
  return l;
}

std::array<std::uint8_t, 4> labelColour(TruthLabel label) {
  return {static_cast<std::uint8_t>(32 * static_cast<int>(label)), 0, 0, 255};
}

TruthLabel labelFromRed(std::uint8_t red) {
  const int l = (static_cast<int>(red) + 16) / 32;
  return l > static_cast<int>(TruthLabel::Robot) ? TruthLabel::Unknown : static_cast<TruthLabel>(l);
}

std::array<std::uint8_t, 4> shade(const Rgb& rgb, const Vector3d& normal,
                                  const Lighting& lighting) {
  double k = lighting.ambient;
  for (const DirectionalLight& l : lighting.lights)
    k += l.intensity * std::max(0.0, normal.dot(l.towards_light));
  std::array<std::uint8_t, 4> out{0, 0, 0, 255};
  for (int i = 0; i < 3; ++i) {
    out[i] = static_cast<std::uint8_t>(std::clamp(std::lround(rgb[i] * k), 0L, 255L));
  }
  return out;
}

void MeshBuilder::push(const Vector3d& p, const Vector3d& n, const Material& m) {
  out_.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                  shade(m.rgb, n, lighting_), labelColour(m.label)});
}

void MeshBuilder::triangle(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                           const Vector3d& na, const Vector3d& nb, const Vector3d& nc,
                           const Material& m) {
  const bool ccw = (b - a).cross(c - a).dot(na + nb + nc) >= 0.0;
  push(a, na, m);
  if (ccw) {
    push(b, nb, m);
    push(c, nc, m);
  } else {
    push(c, nc, m);
    push(b, nb, m);
  }
}

void MeshBuilder::flatTriangle(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                               const Vector3d& n, const Material& m) {
  triangle(a, b, c, n, n, n, m);
}

void MeshBuilder::box(const hal::Pose3& pose, const Vector3d& half_m, const Material& m) {
  const Eigen::Matrix3d r = pose.linear();
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      Vector3d n_local = Vector3d::Zero();
      n_local[axis] = sign;
      std::array<Vector3d, 4> c;
      const double su[4] = {-1, 1, 1, -1};
      const double sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Vector3d p = Vector3d::Zero();
        p[axis] = sign * half_m[axis];
        p[u] = su[k] * half_m[u];
        p[v] = sv[k] * half_m[v];
        c[k] = pose * p;
      }
      const Vector3d n = r * n_local;
      flatTriangle(c[0], c[1], c[2], n, m);
      flatTriangle(c[0], c[2], c[3], n, m);
    }
  }
}

void MeshBuilder::cylinder(const hal::Pose3& pose, double radius_m, double half_length_m,
                           int segments, const Material& m) {
  const Eigen::Matrix3d r = pose.linear();
  const Vector3d top = pose * Vector3d(0, 0, half_length_m);
  const Vector3d bottom = pose * Vector3d(0, 0, -half_length_m);
  const Vector3d up = r * Vector3d::UnitZ();
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const Vector3d n0 = r * Vector3d(std::cos(a0), std::sin(a0), 0);
    const Vector3d n1 = r * Vector3d(std::cos(a1), std::sin(a1), 0);
    const Vector3d t0 = top + radius_m * n0, t1 = top + radius_m * n1;
    const Vector3d b0 = bottom + radius_m * n0, b1 = bottom + radius_m * n1;
    triangle(b0, b1, t1, n0, n1, n1, m);
    triangle(b0, t1, t0, n0, n1, n0, m);
    flatTriangle(top, t0, t1, up, m);
    flatTriangle(bottom, b1, b0, -up, m);
  }
}

void MeshBuilder::sphere(const Vector3d& centre_m, double radius_m, int slices, int stacks,
                         const Material& m) {
  const auto dir = [&](int i, int j) {
    const double theta = std::numbers::pi * j / stacks;  // from the north pole
    const double phi = 2.0 * std::numbers::pi * i / slices;
    return Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                    std::cos(theta));
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const Vector3d d00 = dir(i, j), d10 = dir(i + 1, j), d01 = dir(i, j + 1),
                     d11 = dir(i + 1, j + 1);
      const auto p = [&](const Vector3d& d) { return Vector3d(centre_m + radius_m * d); };
      if (j > 0) triangle(p(d00), p(d01), p(d10), d00, d01, d10, m);
      if (j + 1 < stacks) triangle(p(d10), p(d01), p(d11), d10, d01, d11, m);
    }
  }
}

void MeshBuilder::groundRect(const hal::Pose3& pose, double hx_m, double hy_m, const Material& m) {
  const Vector3d a = pose * Vector3d(-hx_m, -hy_m, 0), b = pose * Vector3d(hx_m, -hy_m, 0);
  const Vector3d c = pose * Vector3d(hx_m, hy_m, 0), d = pose * Vector3d(-hx_m, hy_m, 0);
  const Vector3d up = Vector3d::UnitZ();
  flatTriangle(a, b, c, up, m);
  flatTriangle(a, c, d, up, m);
}

void MeshBuilder::groundRing(const hal::Pose3& pose, double inner_m, double outer_m, int segments,
                             const Material& m) {
  const Vector3d up = Vector3d::UnitZ();
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const Vector3d u0(std::cos(a0), std::sin(a0), 0), u1(std::cos(a1), std::sin(a1), 0);
    const Vector3d i0 = pose * Vector3d(inner_m * u0), i1 = pose * Vector3d(inner_m * u1);
    const Vector3d o0 = pose * Vector3d(outer_m * u0), o1 = pose * Vector3d(outer_m * u1);
    flatTriangle(i0, o0, o1, up, m);
    flatTriangle(i0, o1, i1, up, m);
  }
}

}  // namespace turf::world::detail
