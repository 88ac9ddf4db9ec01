// Planar geometry for clearances: monotone-chain hull, point-to-segment distances.
#include "footprint.hpp"

#include <algorithm>
#include <limits>

namespace turf::world::detail {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double segmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

std::vector<Eigen::Vector3d> boxCorners(const hal::Pose3& pose, const Eigen::Vector3d& half_m) {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    c.push_back(pose * Eigen::Vector3d(s.cwiseProduct(half_m)));
  }
  return c;
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (const auto& p : pts) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0.0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lo = k + 1; i-- > 0;) {  // upper hull
    while (k >= lo && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

double signedDistanceToConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  if (hull.empty()) return std::numeric_limits<double>::infinity();
  if (hull.size() == 1) return (hull[0] - p).norm();
  double d = std::numeric_limits<double>::infinity();
  bool inside = hull.size() >= 3;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    d = std::min(d, segmentDistance(a, b, p));
    if (cross(a, b, p) < 0.0) inside = false;
  }
  return inside ? -d : d;
}

std::vector<Eigen::Vector2d> boxFootprint(const hal::Pose3& pose, const Eigen::Vector3d& half_m) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& c : boxCorners(pose, half_m)) pts.emplace_back(c.x(), c.y());
  return convexHull(std::move(pts));
}

double boxMinZ(const hal::Pose3& pose, const Eigen::Vector3d& half_m) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& c : boxCorners(pose, half_m)) z = std::min(z, c.z());
  return z;
}

}  // namespace turf::world::detail
