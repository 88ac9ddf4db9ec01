// Monitor samples, telemetry JSON and images (see sample.hpp).
#include "turf/monitor/sample.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "turf/agents/agent.hpp"
#include "turf/monitor/foxglove.hpp"

namespace turf::monitor {
namespace {

std::string encode(const char* ext, const cv::Mat& image, const std::vector<int>& params) {
  std::vector<std::uint8_t> buf;
  cv::imencode(ext, image, buf, params);
  return std::string(buf.begin(), buf.end());
}

cv::Mat toBgr(const hal::CameraFrame& f) {
  const cv::Mat yuyv(f.height, f.width, CV_8UC2, const_cast<std::uint8_t*>(f.yuyv.data()));
  cv::Mat bgr;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  return bgr;
}

}  // namespace

GridRaster rasterGrid(const perception::OccupancyGrid& grid) {
  const perception::OccupancyGridParams& p = grid.params();
  GridRaster r;
  r.cell_m = p.cell_size_m;
  r.x0_m = -p.backward_m;
  r.y0_m = -p.side_m;
  r.columns = static_cast<int>(std::lround((p.forward_m + p.backward_m) / p.cell_size_m));
  r.rows = static_cast<int>(std::lround(2.0 * p.side_m / p.cell_size_m));
  r.data.resize(static_cast<std::size_t>(r.columns) * r.rows);
  for (int iy = 0; iy < r.rows; ++iy)
    for (int ix = 0; ix < r.columns; ++ix) {
      const Eigen::Vector2d q(r.x0_m + (ix + 0.5) * r.cell_m, r.y0_m + (iy + 0.5) * r.cell_m);
      r.data[static_cast<std::size_t>(iy) * r.columns + ix] =
          static_cast<std::uint8_t>(std::lround(255.0 * grid.probabilityAt(q)));
    }
  return r;
}

nlohmann::json telemetryJson(const agents::TickTelemetry& t, int robot) {
  const agents::AgentTelemetry& b = t.beliefs;
  nlohmann::json j;
  j["timestamp"] = foxTime(b.time_s);
  j["robot"] = robot;
  j["odometry"] = {
      {"x", b.odometry.x_m}, {"y", b.odometry.y_m}, {"heading", b.odometry.heading_rad}};
  j["command"] = {
      {"vx", b.command.vx_m_s}, {"vy", b.command.vy_m_s}, {"omega", b.command.omega_rad_s}};
  j["head"] = {{"pan_target", t.head.pan_target_rad},
               {"tilt_target", t.head.tilt_target_rad},
               {"pan", t.head.pan_measured_rad},
               {"tilt", t.head.tilt_measured_rad}};
  j["plan_status"] = planning::toString(b.plan_status);
  j["goal_reached"] = b.goal_reached;
  nlohmann::json path = nlohmann::json::array();
  for (const auto& q : b.path_odom) path.push_back({{"x", q.x()}, {"y", q.y()}});
  j["path"] = std::move(path);
  nlohmann::json obstacles = nlohmann::json::array();
  if (t.obstacles)
    for (const auto& o : *t.obstacles)
      obstacles.push_back(
          {{"x", o.centre_in_body.x()}, {"y", o.centre_in_body.y()}, {"r", o.radius_m}});
  j["obstacles"] = std::move(obstacles);
  j["ball_seen"] = b.ball_seen;
  nlohmann::json rows = nlohmann::json::array(), states = nlohmann::json::array();
  if (t.vision) {
    for (auto r : t.vision->contour.boundary_row) rows.push_back(r);
    for (auto s : t.vision->contour.state) states.push_back(static_cast<int>(s));
  }
  j["contour"] = std::move(rows);
  j["contour_state"] = std::move(states);
  j["frame_sequence"] = t.frame ? static_cast<long long>(t.frame->sequence) : -1LL;
  j["timings_ms"] = {{"vision", 1e3 * t.timings.vision_s},
                     {"plan", 1e3 * t.timings.plan_s},
                     {"total", 1e3 * t.timings.total_s}};
  j["ticks"] = b.ticks;
  j["frames"] = b.frames;
  j["steps"] = b.steps;
  j["play_phase"] = b.play_phase;
  return j;
}

RobotSample sampleOf(const agents::TickTelemetry& t, int robot, const hal::Pose2& start_in_field,
                     bool with_images) {
  RobotSample s;
  s.robot = robot;
  s.time_s = t.beliefs.time_s;
  s.vars = telemetryJson(t, robot);
  s.belief_in_field = start_in_field * t.beliefs.odometry;
  for (const auto& q : t.beliefs.path_odom) s.path_in_field.push_back(start_in_field.apply(q));
  if (with_images && t.frame) {
    s.frame = std::make_shared<const hal::CameraFrame>(*t.frame);
    if (t.vision) s.vision = std::make_shared<const agents::VisionOutput>(*t.vision);
    if (t.grid) s.grid = std::make_shared<const GridRaster>(rasterGrid(*t.grid));
  }
  return s;
}

std::string encodeJpeg(const hal::CameraFrame& frame, int quality) {
  return encode(".jpg", toBgr(frame), {cv::IMWRITE_JPEG_QUALITY, quality});
}

std::string encodePng(const hal::CameraFrame& frame) {
  return encode(".png", toBgr(frame), {cv::IMWRITE_PNG_COMPRESSION, 1});
}

std::string encodeLabels(const perception::LabelImage& l) {
  namespace c = perception::color;
  cv::Mat img(l.height, l.width, CV_8UC3);
  for (int r = 0; r < l.height; ++r)
    for (int col = 0; col < l.width; ++col) {
      const std::uint8_t v = l.at(col, r);
      cv::Vec3b bgr(128, 128, 128);  // unclassified
      if (v & c::kObstacle)
        bgr = {40, 40, 40};
      else if (v & c::kOrange)
        bgr = {0, 140, 255};
      else if (v & c::kGoal)
        bgr = {0, 220, 230};
      else if (v & c::kRobot)
        bgr = {200, 0, 200};
      else if (v & c::kWhite)
        bgr = {255, 255, 255};
      else if (v & c::kGreen)
        bgr = {40, 160, 40};
      img.at<cv::Vec3b>(r, col) = bgr;
    }
  return encode(".png", img, {cv::IMWRITE_PNG_COMPRESSION, 1});
}

std::string encodeGrid(const GridRaster& g) {
  cv::Mat img(g.rows, g.columns, CV_8UC1);
  for (int r = 0; r < g.rows; ++r)
    for (int col = 0; col < g.columns; ++col)
      img.at<std::uint8_t>(r, col) =
          static_cast<std::uint8_t>(255 - g.data[static_cast<std::size_t>(r) * g.columns + col]);
  return encode(".png", img, {cv::IMWRITE_PNG_COMPRESSION, 1});
}

}  // namespace turf::monitor
