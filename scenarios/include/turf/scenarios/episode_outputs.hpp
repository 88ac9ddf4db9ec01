// Episode outputs: the 8 Hz pose log (CSV), a path plot over the layout in the style of the
// paper's Figs. 11-13 (PNG), result.json, and kept camera frames (PNG). Every file is written
// atomically (core/atomic_file.hpp): complete or absent, never half-written.
#pragma once

#include <filesystem>
#include <string>

#include "turf/hal/types.hpp"
#include "turf/scenarios/episode.hpp"

namespace turf::scenarios {

/// Saves a YUYV camera frame as an RGB PNG.
void writeCameraPng(const hal::CameraFrame& frame, const std::filesystem::path& file);

/// The pose log as CSV text (`t_s,x_m,y_m,heading_rad,odom_x_m,odom_y_m,odom_heading_rad`, and
/// `ball_x_m,ball_y_m` with `with_ball`, as for dribbling episodes).
std::string poseLogCsv(const std::vector<PoseSample>& poses, bool with_ball = false);

/// result.json text: outcome and metrics only, so that it is the same for the same scenario and
/// seed, byte for byte (wall-clock figures are printed, not stored).
std::string resultJson(const EpisodeResult& r);

/// Writes pose_log.csv, path.png, result.json and frames/*.png (when kept) into `dir`.
void writeEpisodeOutputs(const Scenario& scenario, const EpisodeResult& r,
                         const std::filesystem::path& dir);

}  // namespace turf::scenarios
