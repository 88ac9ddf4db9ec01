// Episode outputs: the 8 Hz pose log (CSV), a path plot over the layout in the style of the
// paper's Figs. 11-13 (PNG, drawn with OpenCV), result.json, and kept camera frames (PNG).
#include "turf/scenarios/episode_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "turf/core/atomic_file.hpp"
#include "turf/hal/yuyv.hpp"

namespace turf::scenarios {
namespace {

/// Maps scenario metres to plot pixels (x right, y up).
struct PlotFrame {
  double min_x, max_y, px_per_m;
  int margin_px;
  cv::Point toPx(double x, double y) const {
    return {margin_px + static_cast<int>(std::lround((x - min_x) * px_per_m)),
            margin_px + static_cast<int>(std::lround((max_y - y) * px_per_m))};
  }
};

/// Encodes an image as PNG and writes it atomically.
void writePng(const cv::Mat& img, const std::filesystem::path& file) {
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error(file.string() + ": cannot encode");
  core::writeFileAtomically(
      file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

void drawAxes(cv::Mat& img, const PlotFrame& f, double min_x, double max_x, double min_y,
              double max_y) {
  const cv::Scalar grid(225, 225, 225), text(60, 60, 60);
  for (double x = std::ceil(min_x * 2) / 2; x <= max_x + 1e-9; x += 0.5) {
    cv::line(img, f.toPx(x, min_y), f.toPx(x, max_y), grid, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", x);
    cv::putText(img, label, f.toPx(x, min_y) + cv::Point(-12, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                text, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(min_y * 2) / 2; y <= max_y + 1e-9; y += 0.5) {
    cv::line(img, f.toPx(min_x, y), f.toPx(max_x, y), grid, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", y);
    cv::putText(img, label, f.toPx(min_x, y) + cv::Point(-38, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                text, 1, cv::LINE_AA);
  }
  cv::rectangle(img, f.toPx(min_x, max_y), f.toPx(max_x, min_y), text, 1);
  // axis names with units (scenario frame: x forward from the start, y left)
  const cv::Point x_end = f.toPx(max_x, min_y);
  cv::putText(img, "x [m]", x_end + cv::Point(-40, 34), cv::FONT_HERSHEY_SIMPLEX, 0.45, text, 1,
              cv::LINE_AA);
  cv::putText(img, "y [m]", f.toPx(min_x, max_y) + cv::Point(-44, -10), cv::FONT_HERSHEY_SIMPLEX,
              0.45, text, 1, cv::LINE_AA);
}

/// Draws a dashed polyline (dash and gap lengths in pixels along the line).
void dashedPolyline(cv::Mat& img, const std::vector<cv::Point>& pts, const cv::Scalar& colour,
                    int thickness, double dash_px, double gap_px) {
  double phase = 0.0;  // distance into the current dash+gap period
  const double period = dash_px + gap_px;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a(pts[i - 1]), b(pts[i]);
    const double len = cv::norm(b - a);
    double s = 0.0;
    while (s < len) {
      const bool on = phase < dash_px;
      const double step = std::min(len - s, on ? dash_px - phase : period - phase);
      if (on) {
        const cv::Point2d p = a + (b - a) * (s / len), q = a + (b - a) * ((s + step) / len);
        cv::line(img, cv::Point(cvRound(p.x), cvRound(p.y)), cv::Point(cvRound(q.x), cvRound(q.y)),
                 colour, thickness, cv::LINE_AA);
      }
      s += step;
      phase = std::fmod(phase + step, period);
      if (step <= 0.0) break;
    }
  }
}

void writePathPlot(const Scenario& s, const EpisodeResult& r, const std::filesystem::path& file) {
  double min_x = -0.5, max_x = s.goal_m.x() + 0.5, min_y = -1.0, max_y = 1.0;
  const auto include = [&](double x, double y, double pad) {
    min_x = std::min(min_x, x - pad);
    max_x = std::max(max_x, x + pad);
    min_y = std::min(min_y, y - pad);
    max_y = std::max(max_y, y + pad);
  };
  for (const auto& p : s.world.posts) include(p.position_m.x(), p.position_m.y(), 0.3);
  const bool dribble = r.ball_to_goal_m.has_value();
  for (const auto& p : r.poses) include(p.truth.x_m, p.truth.y_m, 0.2);
  if (dribble)
    for (const auto& p : r.poses)
      if (p.ball_m) include(p.ball_m->x(), p.ball_m->y(), 0.2);
  const PlotFrame f{min_x, max_y, 160.0, 50};
  const int kLegendRows = dribble ? 4 : 3, kLegendRowPx = 20;
  const int plot_bottom = f.toPx(min_x, min_y).y;
  const int legend_top = plot_bottom + 44;
  const int width = std::max(f.toPx(max_x, min_y).x + f.margin_px, 760);
  cv::Mat img(legend_top + kLegendRows * kLegendRowPx + 12, width, CV_8UC3,
              cv::Scalar(255, 255, 255));
  drawAxes(img, f, min_x, max_x, min_y, max_y);

  const cv::Scalar post_colour(40, 40, 40), goalpost_colour(60, 170, 40), goal_colour(0, 0, 220),
      truth_colour(200, 80, 20), odom_colour(0, 140, 255), contact_colour(0, 0, 255);
  for (const auto& p : s.world.posts) {
    cv::circle(img, f.toPx(p.position_m.x(), p.position_m.y()),
               static_cast<int>(std::lround(p.radius_m * f.px_per_m)),
               p.is_goalpost ? goalpost_colour : post_colour, cv::FILLED, cv::LINE_AA);
  }
  const cv::Point goal = f.toPx(s.goal_m.x(), s.goal_m.y());
  cv::drawMarker(img, goal, goal_colour, cv::MARKER_CROSS, 18, 2);
  if (!dribble)  // dribbling: the ball's tolerance counts (drawn below)
    cv::circle(img, goal, static_cast<int>(s.limits.goal_tolerance_m * f.px_per_m), goal_colour, 1,
               cv::LINE_AA);

  // Planned paths of the path planners (green, thin; start frame): each new path as it changed.
  const cv::Scalar planned_colour(90, 200, 90);
  for (const auto& path : r.planned_paths) {
    for (std::size_t i = 1; i < path.size(); ++i)
      cv::line(img, f.toPx(path[i - 1].x(), path[i - 1].y()), f.toPx(path[i].x(), path[i].y()),
               planned_colour, 1, cv::LINE_AA);
  }

  // Dribbling: the ball's true track (orange rings) and the ball's goal tolerance (dashed).
  const cv::Scalar ball_colour(0, 120, 250);
  if (dribble) {
    for (const auto& p : r.poses)
      if (p.ball_m)
        cv::circle(img, f.toPx(p.ball_m->x(), p.ball_m->y()), 4, ball_colour, 1, cv::LINE_AA);
    const int radius = static_cast<int>(s.limits.ball_goal_tolerance_m * f.px_per_m);
    std::vector<cv::Point> ring;
    for (int k = 0; k <= 64; ++k)
      ring.push_back(goal + cv::Point(cvRound(radius * std::cos(k * CV_PI / 32)),
                                      cvRound(radius * std::sin(k * CV_PI / 32))));
    dashedPolyline(img, ring, ball_colour, 1, 6.0, 4.0);
  }

  // Truth as blue dots at the log rate (as in the paper), then odometry on top as an orange
  // dashed line so it stays visible where it coincides with the truth.
  for (const auto& p : r.poses) {
    cv::circle(img, f.toPx(p.truth.x_m, p.truth.y_m), 3, truth_colour, cv::FILLED, cv::LINE_AA);
  }
  std::vector<cv::Point> odom;
  for (const auto& p : r.poses) odom.push_back(f.toPx(p.odometry.x_m, p.odometry.y_m));
  dashedPolyline(img, odom, odom_colour, 2, 7.0, 5.0);
  for (const auto& c : r.contact_log) {
    if (!isCollision(c.kind)) continue;  // touching the ball is not a collision
    cv::drawMarker(img, f.toPx(c.point_m.x(), c.point_m.y()), contact_colour,
                   cv::MARKER_TILTED_CROSS, 16, 2);
  }
  char title[256];
  std::snprintf(title, sizeof title, "%s  start=%s  seed=%llu  planner=%s  -> %s", s.name.c_str(),
                r.start.c_str(), static_cast<unsigned long long>(r.seed), r.planner.c_str(),
                toString(r.outcome));
  cv::putText(img, title, {f.margin_px, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);

  // legend: one entry per kind of mark, each drawn as on the plot
  const cv::Scalar ink(60, 60, 60);
  const auto entry = [&](int col, int row, const std::string& text, auto&& draw) {
    const cv::Point at(f.margin_px + col * 240, legend_top + row * kLegendRowPx);
    draw(at + cv::Point(10, 0));
    cv::putText(img, text, at + cv::Point(28, 5), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
                cv::LINE_AA);
  };
  char rate[64];
  std::snprintf(rate, sizeof rate, "true path (%.0f Hz samples)", s.limits.pose_log_rate_hz);
  entry(0, 0, rate,
        [&](cv::Point p) { cv::circle(img, p, 3, truth_colour, cv::FILLED, cv::LINE_AA); });
  entry(0, 1, "odometry (agent's estimate)", [&](cv::Point p) {
    dashedPolyline(img, {p + cv::Point(-10, 0), p + cv::Point(10, 0)}, odom_colour, 2, 7.0, 5.0);
  });
  entry(2, 2, "planned path (each replan)", [&](cv::Point p) {
    cv::line(img, p + cv::Point(-10, 0), p + cv::Point(10, 0), planned_colour, 1, cv::LINE_AA);
  });
  entry(0, 2, "collision (robot)", [&](cv::Point p) {
    cv::drawMarker(img, p, contact_colour, cv::MARKER_TILTED_CROSS, 12, 2);
  });
  entry(1, 0, "goal",
        [&](cv::Point p) { cv::drawMarker(img, p, goal_colour, cv::MARKER_CROSS, 14, 2); });
  char tolerance[64];
  std::snprintf(tolerance, sizeof tolerance, "goal tolerance (%.2f m radius)",
                s.limits.goal_tolerance_m);
  if (!dribble)
    entry(1, 1, tolerance,
          [&](cv::Point p) { cv::circle(img, p, 7, goal_colour, 1, cv::LINE_AA); });
  entry(2, 0, "obstacle post",
        [&](cv::Point p) { cv::circle(img, p, 6, post_colour, cv::FILLED, cv::LINE_AA); });
  entry(2, 1, "goalpost (slalom marker)",
        [&](cv::Point p) { cv::circle(img, p, 6, goalpost_colour, cv::FILLED, cv::LINE_AA); });
  if (dribble) {
    entry(0, 3, "ball (truth, at the log rate)",
          [&](cv::Point p) { cv::circle(img, p, 4, ball_colour, 1, cv::LINE_AA); });
    char ball_tol[64];
    std::snprintf(ball_tol, sizeof ball_tol, "ball goal tolerance (%.2f m radius)",
                  s.limits.ball_goal_tolerance_m);
    entry(1, 3, ball_tol, [&](cv::Point p) {
      dashedPolyline(img, {p + cv::Point(-10, 0), p + cv::Point(10, 0)}, ball_colour, 1, 6, 4);
    });
  }
  char scale[64];
  std::snprintf(scale, sizeof scale, "grid 0.5 m; 1 m = %.0f px", f.px_per_m);
  entry(1, 2, scale, [](cv::Point) {});
  writePng(img, file);
}

}  // namespace

std::string poseLogCsv(const std::vector<PoseSample>& poses, bool with_ball) {
  std::string out = "t_s,x_m,y_m,heading_rad,odom_x_m,odom_y_m,odom_heading_rad";
  out += with_ball ? ",ball_x_m,ball_y_m\n" : "\n";
  char line[256];
  for (const PoseSample& p : poses) {
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", p.t_s, p.truth.x_m,
                  p.truth.y_m, p.truth.heading_rad, p.odometry.x_m, p.odometry.y_m,
                  p.odometry.heading_rad);
    out += line;
    if (with_ball) {
      const Eigen::Vector2d b = p.ball_m.value_or(Eigen::Vector2d(NAN, NAN));
      std::snprintf(line, sizeof line, ",%.4f,%.4f", b.x(), b.y());
      out += line;
    }
    out += '\n';
  }
  return out;
}

std::string resultJson(const EpisodeResult& r) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["start"] = r.start;
  j["planner"] = r.planner;
  j["seed"] = r.seed;
  j["outcome"] = r.stopped ? "interrupted" : toString(r.outcome);
  j["interrupted"] = r.stopped;
  j["time_to_goal_s"] = r.time_to_goal_s ? nlohmann::json(*r.time_to_goal_s) : nlohmann::json();
  j["path_length_m"] = r.path_length_m;
  j["min_clearance_m"] = r.min_clearance_m;
  j["mean_clearance_m"] =
      std::isfinite(r.mean_clearance_m) ? nlohmann::json(r.mean_clearance_m) : nlohmann::json();
  j["time_stuck_s"] = r.time_stuck_s;
  j["contacts"] = r.contacts;
  j["behaviour"] = r.behaviour;
  if (r.ball_to_goal_m) {
    j["ball_to_goal_m"] = *r.ball_to_goal_m;
    j["ball_post_contacts"] = r.ball_post_contacts;
  }
  j["sim_time_s"] = r.sim_time_s;
  j["camera_frames"] = r.camera_frames;
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : r.contact_log) {
    contacts.push_back({{"t_s", c.time_s},
                        {"kind", toString(c.kind)},
                        {"other", c.other},
                        {"x_m", c.point_m.x()},
                        {"y_m", c.point_m.y()}});
  }
  j["contact_log"] = contacts;
  return j.dump(2) + "\n";
}

void writeCameraPng(const hal::CameraFrame& frame, const std::filesystem::path& file) {
  const std::vector<std::uint8_t> rgb = hal::yuyvToRgb(frame);
  cv::Mat img(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(img, bgr, cv::COLOR_RGB2BGR);
  writePng(bgr, file);
}

void writeEpisodeOutputs(const Scenario& scenario, const EpisodeResult& r,
                         const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  core::writeFileAtomically(dir / "pose_log.csv",
                            poseLogCsv(r.poses, r.ball_to_goal_m.has_value()));
  writePathPlot(scenario, r, dir / "path.png");
  core::writeFileAtomically(dir / "result.json", resultJson(r));
  if (!r.frames.empty()) {
    std::filesystem::create_directories(dir / "frames");
    for (const hal::CameraFrame& f : r.frames) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05llu_%07.3fs.png",
                    static_cast<unsigned long long>(f.sequence), f.stamp_s);
      writeCameraPng(f, dir / "frames" / name);
    }
  }
}

}  // namespace turf::scenarios
