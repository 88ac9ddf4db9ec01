// The agent's vision pipeline (paper sec. III-VI), one call per camera frame:
// classify(LUT) -> label A, B -> freeSpace(histogram | clustering) -> applyHorizon ->
// project(head + body kinematics, z = 0) -> grid.integrate; plus ball detection and discrete
// obstacles from the grid. Odometry moves the grid every tick. State: the grid and the tracker.
#pragma once

#include <optional>
#include <string>

#include "turf/core/params.hpp"
#include "turf/hal/kinematics.hpp"
#include "turf/perception/ball.hpp"
#include "turf/perception/color_table.hpp"
#include "turf/perception/free_space.hpp"
#include "turf/perception/ground_projection.hpp"
#include "turf/perception/label_image.hpp"
#include "turf/perception/obstacles.hpp"
#include "turf/perception/occupancy_grid.hpp"

namespace turf::agents {

/// Vision settings.
struct VisionConfig {
  bool enabled = true;   ///< false: no camera processing at all
  std::string lut_path;  ///< colour table file; empty = the default table
  perception::FreeSpaceMethod method = perception::FreeSpaceMethod::Clustering;  ///< contour
  perception::FreeSpaceParams free_space;   ///< contour thresholds
  perception::ProjectionParams projection;  ///< horizon and range limits
  perception::OccupancyGridParams grid;     ///< grid constants
  perception::ObstacleParams obstacles;     ///< obstacle clustering
  perception::BallParams ball;              ///< ball detection
};

/// The declared vision parameters (YAML `agent.vision`, except `lut`, a file path the scenario
/// loader resolves): enabled, method and the groups free_space, projection, grid, obstacles, ball.
const core::ParamSchema<VisionConfig>& visionParamSchema();

/// What the last frame produced, for telemetry and the monitor.
struct VisionOutput {
  perception::LabelImage label_a;                 ///< one label per pixel (320x240)
  perception::LabelImage label_b;                 ///< 4x4 OR (80x60)
  perception::Contour contour;                    ///< per-column verdicts after the horizon
  perception::GroundScan scan;                    ///< projected boundary points and free rays
  std::optional<perception::BallDetection> ball;  ///< the ball, if seen
  double stamp_s = 0.0;                           ///< frame time
  /// Image row of the horizon at the frame's first and last column, px (+inf: none in view).
  double horizon_left_px = 0.0;
  double horizon_right_px = 0.0;  ///< see horizon_left_px
};

/// Vision and local map of one agent. Not thread-safe.
class VisionPipeline {
 public:
  /// Loads the colour table (throws perception::ColorTableError naming the file; a
  /// core::ConfigError when vision is enabled with no table given).
  VisionPipeline(const VisionConfig& config, const hal::BodyDimensions& body);

  /// Processes one frame taken with the given joint positions (by JointId index).
  void process(const hal::CameraFrame& frame, const std::array<double, hal::kJointCount>& joints);
  /// Moves the map by the robot's motion: new body pose in the previous body frame.
  void applyOdometry(const hal::Pose2& delta) { grid_.applyOdometry(delta); }
  /// Forgets the local map and the tracks (after the robot was carried somewhere else).
  void resetMap() {
    grid_.reset();
    tracker_.reset();
  }

  /// The local occupancy grid.
  const perception::OccupancyGrid& grid() const { return grid_; }
  /// Tracked obstacles of the last frame.
  const std::vector<perception::Obstacle>& obstacles() const { return tracker_.obstacles(); }
  /// Intermediate results of the last frame.
  const VisionOutput& last() const { return out_; }
  /// Settings in use.
  const VisionConfig& config() const { return config_; }
  /// The colour table in use.
  const perception::ColorTable& colorTable() const { return lut_; }
  /// Uses `table` from the next frame on (a retrained table from the monitor).
  void setColorTable(const perception::ColorTable& table) { lut_ = table; }

 private:
  VisionConfig config_;
  hal::Kinematics kin_;
  perception::ColorTable lut_;
  perception::OccupancyGrid grid_;
  perception::ObstacleTracker tracker_;
  VisionOutput out_;
};

}  // namespace turf::agents
