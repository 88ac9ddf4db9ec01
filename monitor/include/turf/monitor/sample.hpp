// What the monitor and the recorder keep of one agent tick (a copy of the parts of
// agents::TickTelemetry they show), and the images made from it: the camera frame as JPEG/PNG
// (OpenCV imencode), the label image in the class palette, the local grid resampled in the body
// frame. Shared by the live monitor (server.hpp) and the MCAP recorder (recorder.hpp).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "turf/agents/telemetry.hpp"
#include "turf/agents/vision.hpp"
#include "turf/hal/pose2.hpp"

namespace turf::monitor {

/// The local grid resampled on a body-frame raster: cell (ix, iy) is at x = x0 + (ix + 0.5) c,
/// y = y0 + (iy + 0.5) c; value = occupancy probability x 255.
struct GridRaster {
  int columns = 0;                 ///< cells along x (forward)
  int rows = 0;                    ///< cells along y (left)
  double cell_m = 0.02;            ///< cell edge
  double x0_m = 0.0;               ///< body-frame x of the raster's corner
  double y0_m = 0.0;               ///< body-frame y of the raster's corner
  std::vector<std::uint8_t> data;  ///< rows * columns, row-major (row = y index)
};

/// Resamples the grid over its window (backward..forward, -side..side) at its cell size.
GridRaster rasterGrid(const perception::OccupancyGrid& grid);

/// One tick of one robot as kept by the monitor; frames and vision only on camera ticks.
struct RobotSample {
  int robot = 0;                                       ///< agent index
  double time_s = 0.0;                                 ///< robot time
  nlohmann::json vars;                                 ///< the variables (telemetryJson())
  std::shared_ptr<const hal::CameraFrame> frame;       ///< the frame of this tick, if any
  std::shared_ptr<const agents::VisionOutput> vision;  ///< its vision output, if any
  std::shared_ptr<const GridRaster> grid;              ///< the grid (kept on camera ticks)
  std::vector<Eigen::Vector2d> path_in_field;          ///< planned path, field frame
  hal::Pose2 belief_in_field;                          ///< believed pose, field frame
};

/// The agent's variables of a tick as a turf.AgentTelemetry JSON object (foxglove.hpp):
/// odometry (start frame), command, head, plan status, path (start frame), obstacles (body
/// frame), ball, contour rows and states of the tick's frame, stage timings in ms, counters.
nlohmann::json telemetryJson(const agents::TickTelemetry& tick, int robot);

/// The tick copied for the monitor (with `with_images`: frame, vision output and grid when the
/// tick had a frame). `start_in_field` maps the beliefs into the field frame.
RobotSample sampleOf(const agents::TickTelemetry& tick, int robot, const hal::Pose2& start_in_field,
                     bool with_images);

/// JPEG (quality 0-100) of a YUYV frame, converted to colour.
std::string encodeJpeg(const hal::CameraFrame& frame, int quality = 80);
/// PNG of a YUYV frame, converted to colour.
std::string encodePng(const hal::CameraFrame& frame);
/// PNG of a label image in the class palette (green field, white lines, orange ball, dark
/// obstacles, yellow goal, magenta robots, grey unclassified).
std::string encodeLabels(const perception::LabelImage& labels);
/// PNG of a grid raster (grey: probability; white free, black occupied), row 0 = first row.
std::string encodeGrid(const GridRaster& grid);

}  // namespace turf::monitor
