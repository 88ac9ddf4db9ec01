// One episode: the runner's single-robot case. Builds the world from a scenario with the robot
// at a named start, wires the agent (wiring.hpp), runs it with the referee and returns robot 0's
// judgement, metrics and logs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "turf/scenarios/referee.hpp"
#include "turf/scenarios/runner.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/scenarios/wiring.hpp"

namespace turf::scenarios {

/// Makes the backend of an episode from the world it must simulate and the seed.
using BackendFactory =
    std::function<std::unique_ptr<Backend>(const world::WorldSpec& spec, std::uint64_t seed)>;

/// Options of one run.
struct EpisodeOptions {
  std::string start;                 ///< named start; empty = scenario default
  std::uint64_t seed = 1;            ///< episode seed (every random stream derives from it)
  AgentOverrides overrides;          ///< planner, parameters, colour table
  std::optional<double> duration_s;  ///< overrides the scenario's timeout
  double frame_interval_s = 0.0;     ///< > 0: keep a camera frame every this many s
  std::function<bool()> stop;        ///< polled every tick (e.g. a signal arrived)
  BackendFactory backend;            ///< empty: in-process simulated robots (SimBackend)
  /// Called with the backend after the run, before it is destroyed (e.g. to read bus figures).
  std::function<void(const Backend&)> after_run;
  RunHooks hooks;  ///< monitor / recorder: run control, telemetry listeners, tick observer
};

/// Everything an episode produced (robot 0).
struct EpisodeResult {
  std::string scenario;                  ///< scenario name
  std::string start;                     ///< start used
  std::string planner;                   ///< planner used
  std::uint64_t seed = 0;                ///< seed used
  Outcome outcome = Outcome::Timeout;    ///< how it ended
  double sim_time_s = 0.0;               ///< simulated time at the end
  std::optional<double> time_to_goal_s;  ///< when reached
  double path_length_m = 0.0;            ///< true path length of the torso on the ground
  double min_clearance_m = 0.0;          ///< smallest clearance to any obstacle post
  int contacts = 0;                      ///< collisions begun (robot with post/robot/goalpost)
  std::string behaviour = "navigate";    ///< the task run ("navigate", "dribble")
  int ball_post_contacts = 0;            ///< dribbling: ball-post contacts (apart from contacts)
  std::optional<double> ball_to_goal_m;  ///< dribbling: the ball's final distance to the goal
  std::vector<world::ContactEvent> contact_log;  ///< the robot's contact events
  std::vector<PoseSample> poses;                 ///< pose log at the scenario's rate
  std::vector<hal::CameraFrame> frames;          ///< kept frames (frame_interval_s > 0)
  std::vector<Eigen::Vector2d> last_path_odom;   ///< the planner's last path (scenario frame)
  /// Planned paths of path planners (scenario frame, in the robot's odometry), as they changed.
  std::vector<std::vector<Eigen::Vector2d>> planned_paths;
  long camera_frames = 0;      ///< frames the agent received
  bool stopped = false;        ///< interrupted by the stop request
  double wall_time_s = 0.0;    ///< wall time of the loop (measured, not used in it)
  double render_time_s = 0.0;  ///< part of wall time spent advancing the backend
  /// Time-averaged clearance of the footprint to the nearest obstacle post until the outcome
  /// was decided (referee, ground truth), m; +infinity when there is no obstacle post.
  double mean_clearance_m = 0.0;
  double time_stuck_s = 0.0;  ///< seconds without progress on the true pose log (timeStuck())
  /// Wall time of each planning decision the agent made (AgentTelemetry::replan_wall_s), s;
  /// measured, so not reproducible: never part of a deterministic output.
  std::vector<double> replan_wall_s;
};

/// When the robot counts as making no progress (timeStuck()).
struct StuckTimeParams {
  double window_s = 2.0;   ///< length of a window, s
  double radius_m = 0.10;  ///< the torso stayed within this distance of where the window began
};

/// Seconds the robot made no progress, from a pose log's true torso positions: the total length
/// of the union of every complete window [t_i, t_i + window_s] (t_i a sample's time; complete:
/// the log reaches its end) in which every logged position stays within radius_m of the one at
/// t_i. Standing, shuffling or turning on the spot counts; walking slower than about
/// radius_m / window_s (0.05 m/s by default, a sixth of the walk's top speed) counts too. A stop
/// shorter than window_s, or one cut short by the end of the log, does not. Needs truth in the
/// log (a hardware run without truth logs zeros: everything counts as stuck).
double timeStuck(const std::vector<PoseSample>& poses, const StuckTimeParams& params = {});

/// The world of an episode: the scenario's layout with one robot at `start`, standing in the
/// walk's crouch.
world::WorldSpec episodeWorld(const Scenario& scenario, const hal::Pose2& start);

/// Runs one episode headless. Throws ConfigError for an unknown start or a bad override, and
/// std::runtime_error when the robot fails.
EpisodeResult runEpisode(const Scenario& scenario, const EpisodeOptions& options);

/// One-line summary: outcome, time to goal, path length, min clearance, contacts.
std::string resultLine(const EpisodeResult& r);

}  // namespace turf::scenarios
