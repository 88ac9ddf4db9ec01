// A scenario: the world layout, named starts, the task (goal), the agent's settings and the
// episode's limits. Loaded strictly from YAML (see README "Scenario format"): unknown or
// duplicate keys, wrong types, values out of their declared ranges, positions off the field and
// oversized files are refused before anything runs, with file:line:col and the key path.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "turf/agents/agent.hpp"
#include "turf/core/error.hpp"
#include "turf/core/params.hpp"
#include "turf/scenarios/match.hpp"
#include "turf/scenarios/movers.hpp"
#include "turf/world/world_spec.hpp"

namespace turf::scenarios {

/// The configuration error of every turf command (core's type, under the library's name).
using ConfigError = core::ConfigError;

/// Limits of what a scenario file may ask for (README, "Scenario format").
inline constexpr std::size_t kMaxScenarioBytes = 256 << 10;  ///< 256 KiB of YAML
inline constexpr std::size_t kMaxPosts = 500;                ///< posts + goalposts
inline constexpr std::size_t kMaxRobots = 22;                ///< humanoids (two teams of 11)
inline constexpr std::size_t kMaxStarts = 100;               ///< named starts
inline constexpr std::size_t kMaxMovers = 20;                ///< scripted movers

/// When a robot is judged stuck (on ground truth, paper sec. VII.B's impasse).
struct StuckLimits {
  bool enabled = true;      ///< judge stuck at all
  double progress_m = 0.1;  ///< less progress toward the goal than this...
  double window_s = 5.0;    ///< ...within this window
};

/// What the robot of a (non-match) scenario is asked to do (`behaviour:`).
enum class Behaviour {
  Navigate,  ///< walk to the goal (the paper's task)
  Dribble,   ///< bring the ball to the goal (issue 10): reached when the ball rests there
};

/// "navigate" or "dribble" as a behaviour; empty for any other text.
std::optional<Behaviour> parseBehaviour(const std::string& text);
/// The scenario word of a behaviour ("navigate", "dribble").
const char* toString(Behaviour b);

/// How an episode is judged.
struct EpisodeLimits {
  double duration_s = 60.0;        ///< timeout
  double goal_tolerance_m = 0.25;  ///< reached when the true position is this close to the goal
  bool stop_on_collision = true;   ///< a robot's episode ends at its first collision
  double pose_log_rate_hz = 8.0;   ///< pose log rate (the paper's 8 Hz)
  StuckLimits stuck;               ///< stuck judging
  /// Dribbling: reached when the ball rests (below ball_rest_m_s) this close to the goal.
  double ball_goal_tolerance_m = 0.3;
  double ball_rest_m_s = 0.05;  ///< see ball_goal_tolerance_m
};

/// The declared parameters of `episode:` (and of the --duration flag).
const core::ParamSchema<EpisodeLimits>& episodeParamSchema();

/// Everything a scenario file describes.
struct Scenario {
  std::string name;                          ///< scenario name
  std::string description;                   ///< one line
  std::string source;                        ///< file it came from (or "<embedded ...>")
  world::WorldSpec world;                    ///< layout; robots are placed per episode
  std::map<std::string, hal::Pose2> starts;  ///< named start poses
  std::string default_start;                 ///< start used when none is given
  /// Where the ball lies for a start that names one (`starts.NAME.ball`), scenario frame.
  std::map<std::string, Eigen::Vector2d> start_balls;
  Behaviour behaviour = Behaviour::Navigate;  ///< the robot's task (`behaviour:`)
  Eigen::Vector2d goal_m{3.0, 0.0};           ///< goal in the scenario frame
  agents::AgentConfig agent;                  ///< agent settings (goal and table filled per run)
  EpisodeLimits limits;                       ///< judging
  /// Fidelity tier of the scenario's agents (`fidelity:`; a match robot may set its own).
  world::Fidelity fidelity = world::Fidelity::Kinematic;
  std::vector<MoverSpec> movers;   ///< scripted movers (after the agents in the world)
  std::optional<MatchSpec> match;  ///< a match: teams, robots with roles, rules
  int gc_team_number = 0;          ///< `gamecontroller.team_number` (1..254; 0 = not given): the
                                   ///< robot's team for `turf hw run --gamecontroller`
  int gc_player_number = 0;        ///< `gamecontroller.player_number` (1..20; 0 = not given)
};

/// Loads and validates a scenario file; throws core::ConfigError naming file:line:col and key.
Scenario loadScenario(const std::string& path);
/// Parses scenario text (`name` is used in messages and resolves relative paths).
Scenario parseScenario(const std::string& text, const std::string& name);
/// The embedded default scenario (scenarios/slalom.yaml compiled in).
Scenario defaultScenario();
/// Text of the embedded default scenario.
const std::string& defaultScenarioText();

/// A camera realism preset by name: "ideal" (all off) or "realistic" (world::realisticCamera());
/// empty for any other text.
std::optional<world::CameraRealismSpec> parseCameraPreset(const std::string& name);

/// "kinematic" or "dynamic" as a tier; empty for any other text.
std::optional<world::Fidelity> parseFidelity(const std::string& text);
/// The scenario word of a tier ("kinematic", "dynamic").
const char* toString(world::Fidelity f);

/// True when a scenario-frame point lies on the field's carpet (the lines plus the border).
bool onCarpet(const world::FieldSpec& field, const Eigen::Vector2d& point_m);

}  // namespace turf::scenarios
