// Log-odds occupancy grid (paper sec. VI.A; clamping after Hornung et al., "OctoMap", Autonomous
// Robots 2013; raytrace clearing as nav2's obstacle layer; time decay as STVL). See the header.
#include "turf/perception/occupancy_grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace turf::perception {

OccupancyGrid::OccupancyGrid(const OccupancyGridParams& params) : params_(params) {
  const auto& p = params_;
  if (!(p.cell_size_m > 0.0) || p.forward_m < 0.0 || p.backward_m < 0.0 || !(p.side_m > 0.0) ||
      p.forward_m + p.backward_m <= 0.0) {
    throw std::invalid_argument("occupancy grid: cell size and window must be positive");
  }
  if (!(p.prior_probability > 0.0 && p.prior_probability < 1.0) ||
      !(p.occupied_probability > 0.0 && p.occupied_probability < 1.0)) {
    throw std::invalid_argument("occupancy grid: probabilities must lie in (0, 1)");
  }
  if (p.min_log_odds > p.max_log_odds || p.hit_log_odds < 0.0 || p.miss_log_odds > 0.0) {
    throw std::invalid_argument("occupancy grid: need min <= max log-odds, hit >= 0, miss <= 0");
  }
  nx_ = static_cast<int>(std::lround((p.forward_m + p.backward_m) / p.cell_size_m));
  ny_ = static_cast<int>(std::lround(2.0 * p.side_m / p.cell_size_m));
  if (nx_ <= 0 || ny_ <= 0 || static_cast<long>(nx_) * ny_ > 16'000'000) {
    throw std::invalid_argument("occupancy grid: window has no cells or is too large");
  }
  prior_ = static_cast<float>(std::clamp(logit(p.prior_probability), p.min_log_odds, p.max_log_odds));
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  log_odds_.assign(n, prior_);
  observed_stamp_.assign(n, 0);
  hit_stamp_.assign(n, 0);
  scratch_.assign(n, prior_);
}

void OccupancyGrid::reset() {
  std::fill(log_odds_.begin(), log_odds_.end(), prior_);
  std::fill(observed_stamp_.begin(), observed_stamp_.end(), 0u);
  std::fill(hit_stamp_.begin(), hit_stamp_.end(), 0u);
  scan_id_ = 0;
  has_stamp_ = false;
  body_in_grid_ = {};
  body_in_odom_ = {};
}

Eigen::Vector2d OccupancyGrid::cellCentreInGrid(int ix, int iy) const {
  const double cs = params_.cell_size_m;
  return {-params_.backward_m + (ix + 0.5) * cs, -params_.side_m + (iy + 0.5) * cs};
}

Eigen::Vector2d OccupancyGrid::cellCentreInBody(int ix, int iy) const {
  // grid -> body is the inverse of body_in_grid_
  return body_in_grid_.inverse().apply(cellCentreInGrid(ix, iy));
}

bool OccupancyGrid::gridCell(float gx, float gy, int& ix, int& iy) const {
  const float inv = static_cast<float>(1.0 / params_.cell_size_m);
  const float fx = (gx + static_cast<float>(params_.backward_m)) * inv;
  const float fy = (gy + static_cast<float>(params_.side_m)) * inv;
  if (!(fx >= 0.0f && fy >= 0.0f)) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return ix < nx_ && iy < ny_;
}

bool OccupancyGrid::cellOf(const Eigen::Vector2d& point_in_body, int& ix, int& iy) const {
  const Eigen::Vector2d g = body_in_grid_.apply(point_in_body);
  return gridCell(static_cast<float>(g.x()), static_cast<float>(g.y()), ix, iy);
}

double OccupancyGrid::logOddsAt(const Eigen::Vector2d& point_in_body) const {
  int ix, iy;
  if (!cellOf(point_in_body, ix, iy)) return prior_;
  return log_odds_[index(ix, iy)];
}

double OccupancyGrid::probabilityAt(const Eigen::Vector2d& point_in_body) const {
  return sigmoid(logOddsAt(point_in_body));
}

bool OccupancyGrid::occupiedAt(const Eigen::Vector2d& point_in_body) const {
  return probabilityAt(point_in_body) > params_.occupied_probability;
}

void OccupancyGrid::markHit(std::size_t i) {
  if (hit_stamp_[i] == scan_id_) return;
  // hits are traced before misses, so a cell hit in this scan is never also missed
  float& l = log_odds_[i];
  l = std::min(static_cast<float>(params_.max_log_odds), l + static_cast<float>(params_.hit_log_odds));
  hit_stamp_[i] = scan_id_;
  observed_stamp_[i] = scan_id_;
  ++stats_.hit_cells;
}

void OccupancyGrid::markMiss(std::size_t i) {
  if (observed_stamp_[i] == scan_id_) return;
  float& l = log_odds_[i];
  l = std::max(static_cast<float>(params_.min_log_odds), l + static_cast<float>(params_.miss_log_odds));
  observed_stamp_[i] = scan_id_;
  ++stats_.miss_cells;
}

void OccupancyGrid::traceMisses(const Eigen::Vector2f& from, const Eigen::Vector2f& to) {
  // samples every half cell; consecutive samples in one cell are skipped by the stamps
  const Eigen::Vector2f d = to - from;
  const float len = d.norm();
  const float step = static_cast<float>(0.5 * params_.cell_size_m);
  const int n = static_cast<int>(len / step) + 1;
  const Eigen::Vector2f inc = n > 1 ? Eigen::Vector2f(d / static_cast<float>(n - 1)) : Eigen::Vector2f::Zero();
  Eigen::Vector2f p = from;
  for (int k = 0; k < n; ++k, p += inc) {
    int ix, iy;
    if (gridCell(p.x(), p.y(), ix, iy)) markMiss(index(ix, iy));
  }
}

void OccupancyGrid::traceHits(const Eigen::Vector2f& from, const Eigen::Vector2f& dir) {
  const float step = static_cast<float>(0.5 * params_.cell_size_m);
  const int n = static_cast<int>(params_.hit_depth_m / step) + 1;
  Eigen::Vector2f p = from;
  for (int k = 0; k < n; ++k, p += dir * step) {
    int ix, iy;
    if (gridCell(p.x(), p.y(), ix, iy)) markHit(index(ix, iy));
  }
}

void OccupancyGrid::decayUnobserved(double dt_s) {
  if (params_.decay_time_constant_s <= 0.0 || dt_s <= 0.0) return;
  // l <- prior + (l - prior) exp(-dt / tau): exact exponential relaxation, never compounding
  const float keep = static_cast<float>(std::exp(-dt_s / params_.decay_time_constant_s));
  const std::size_t n = log_odds_.size();
  float* l = log_odds_.data();
  const std::uint32_t* seen = observed_stamp_.data();
  const float prior = prior_;
  const std::uint32_t id = scan_id_;
  for (std::size_t i = 0; i < n; ++i) {
    if (seen[i] != id) l[i] = prior + (l[i] - prior) * keep;
  }
}

IntegrateStats OccupancyGrid::integrate(const GroundScan& scan, double stamp_s) {
  ++scan_id_;
  if (scan_id_ == 0) {  // wrapped: clear the stamps once every 2^32 scans
    std::fill(observed_stamp_.begin(), observed_stamp_.end(), 0u);
    std::fill(hit_stamp_.begin(), hit_stamp_.end(), 0u);
    scan_id_ = 1;
  }
  stats_ = {};
  const hal::Pose2& T = body_in_grid_;
  const float c = static_cast<float>(std::cos(T.heading_rad));
  const float s = static_cast<float>(std::sin(T.heading_rad));
  const float tx = static_cast<float>(T.x_m), ty = static_cast<float>(T.y_m);
  const auto toGrid = [&](const Eigen::Vector2f& p) {
    return Eigen::Vector2f(tx + c * p.x() - s * p.y(), ty + s * p.x() + c * p.y());
  };
  const Eigen::Vector2f camera = toGrid(scan.camera_in_body);

  // hits first (they win over misses of neighbouring rays), then misses
  for (const GroundRay& r : scan.rays) {
    if (!r.has_hit) continue;
    const Eigen::Vector2f far = toGrid(r.far_in_body);
    Eigen::Vector2f dir = far - camera;
    const float n = dir.norm();
    dir = n > 1e-6f ? Eigen::Vector2f(dir / n) : Eigen::Vector2f(1.0f, 0.0f);
    traceHits(far, dir);
  }
  for (const GroundRay& r : scan.rays) {
    if (!r.has_free) continue;
    const Eigen::Vector2f near = toGrid(r.near_in_body);
    Eigen::Vector2f far = toGrid(r.far_in_body);
    if (r.has_hit) {
      const Eigen::Vector2f d = far - near;
      const float len = d.norm();
      const float gap = static_cast<float>(params_.miss_gap_m);
      if (len <= gap) continue;
      far = near + d * ((len - gap) / len);
    }
    traceMisses(near, far);
  }

  // decay what this scan did not observe
  const double dt = has_stamp_ ? stamp_s - last_stamp_s_ : 0.0;
  decayUnobserved(dt);
  last_stamp_s_ = stamp_s;
  has_stamp_ = true;
  return stats_;
}

void OccupancyGrid::applyOdometry(const hal::Pose2& delta) {
  body_in_grid_ = body_in_grid_ * delta;
  body_in_odom_ = body_in_odom_ * delta;
  if (body_in_grid_.position().norm() > params_.recentre_distance_m ||
      std::abs(body_in_grid_.heading_rad) > params_.recentre_angle_rad) {
    recentre();
  }
}

void OccupancyGrid::recentre() {
  // new anchor = current body frame; sample the old grid at each new cell centre (bilinear)
  const hal::Pose2 T = body_in_grid_;  // new anchor in old anchor
  const double cs = params_.cell_size_m;
  const double inv = 1.0 / cs;
  const double c = std::cos(T.heading_rad), s = std::sin(T.heading_rad);
  const auto sample = [&](double gx, double gy) -> float {
    // continuous cell coordinates with centres at integers
    const double fx = (gx + params_.backward_m) * inv - 0.5;
    const double fy = (gy + params_.side_m) * inv - 0.5;
    const int x0 = static_cast<int>(std::floor(fx));
    const int y0 = static_cast<int>(std::floor(fy));
    const float ax = static_cast<float>(fx - x0), ay = static_cast<float>(fy - y0);
    const auto at = [&](int x, int y) -> float {
      return (x < 0 || y < 0 || x >= nx_ || y >= ny_) ? prior_ : log_odds_[index(x, y)];
    };
    const float top = at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax;
    const float bottom = at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax;
    return top * (1 - ay) + bottom * ay;
  };
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d p = cellCentreInGrid(ix, iy);  // in the new anchor
      scratch_[index(ix, iy)] = sample(T.x_m + c * p.x() - s * p.y(), T.y_m + s * p.x() + c * p.y());
    }
  }
  log_odds_.swap(scratch_);
  // stamps belong to old cells; a new scan id makes them stale
  std::fill(observed_stamp_.begin(), observed_stamp_.end(), 0u);
  std::fill(hit_stamp_.begin(), hit_stamp_.end(), 0u);
  body_in_grid_ = {};
}

}  // namespace turf::perception
