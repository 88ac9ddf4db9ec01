// `turf match`: a match run headless (issue 9 item 6). Builds the world of a match scenario
// (team robots with their markers at their kick-off poses, then the movers), wires every team
// robot as an agent with its role, runs the runner with the match referee and keeps what the
// outputs need: the score, the events, per-robot statistics and one 8 Hz pose log of everyone.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "turf/scenarios/match_rules.hpp"
#include "turf/scenarios/runner.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/scenarios/wiring.hpp"

namespace turf::scenarios {

/// What a game-control link did, for the match summary.
struct GameLinkStats {
  std::string mode;                    ///< "broadcast" (the referee's state sent) or "external"
  std::string revision;                ///< "v19" or "v12"
  std::string address;                 ///< where packets went / where they were read
  std::uint64_t packets_sent = 0;      ///< game-state packets sent
  std::uint64_t packets_received = 0;  ///< game-state packets accepted (external)
  std::uint64_t packets_dropped = 0;   ///< game-state datagrams dropped (external)
  std::uint64_t status_received = 0;   ///< status packets accepted (robots answering)
  std::uint64_t status_dropped = 0;    ///< status datagrams dropped
  std::uint64_t outages = 0;           ///< times packets stopped (external; the last state held)
  double max_exchange_wall_s = 0.0;    ///< longest exchange() (measured: a flood must not stall)
};

/// A game-control link plugged into a match: apps/ provides the GameController one over UDP
/// (broadcast of the referee's state, or external game control). Not thread-safe.
class MatchGameLink {
 public:
  virtual ~MatchGameLink() = default;
  /// Called before every tick at simulation time `t_s` with the game state in force: sends it
  /// when a packet is due, reads what arrived. With external game control, returns the newest
  /// received state (nullopt: nothing new, the last one holds).
  virtual std::optional<agents::GameState> exchange(double t_s, const agents::GameState& state) = 0;
  /// The match is over at `t_s` with `state` (FINISHED): sends it once more at once.
  virtual void finish(double t_s, const agents::GameState& state) {
    (void)t_s;
    (void)state;
  }
  /// Counters so far.
  virtual GameLinkStats stats() const = 0;
};

/// Options of one match.
struct MatchOptions {
  std::uint64_t seed = 1;              ///< match seed
  std::optional<double> duration_s;    ///< overrides match.rules.duration_s (playing time; with
                                       ///< external game control, the simulated time)
  std::optional<int> halves;           ///< overrides match.rules.halves
  MatchGameLink* game_link = nullptr;  ///< GameController link (not owned), or none
  bool external_game_state = false;    ///< the game state comes from game_link, not the referee
  AgentOverrides overrides;            ///< planner, parameters, colour table (every agent)
  int threads = 1;                     ///< agents ticked in parallel (results do not change)
  std::function<bool()> stop;          ///< polled every tick (a signal arrived)
  RunHooks hooks;  ///< monitor / recorder: run control, telemetry listeners, tick observer
};

/// One robot of the outputs.
struct MatchRobotInfo {
  std::string name;            ///< its name
  int team = -1;               ///< team index; -1 for a mover
  std::string role;            ///< "striker", ..., or the mover's script
  world::Rgb colour{0, 0, 0};  ///< its marker colour
  int team_number = 0;         ///< GameController team number (0 for a mover)
  int player = 0;              ///< GameController player number (0 for a mover)
};

/// What a match produced.
struct MatchResult {
  std::string scenario;                                  ///< scenario name
  std::uint64_t seed = 0;                                ///< seed used
  std::array<std::string, 2> teams;                      ///< team names
  std::array<int, 2> score{0, 0};                        ///< goals per team
  std::vector<MatchRobotInfo> robots;                    ///< team robots, then movers (world order)
  std::vector<MatchRobotStats> stats;                    ///< per robot
  std::vector<MatchEvent> events;                        ///< in time order
  std::vector<std::vector<PoseSample>> poses;            ///< per robot, 8 Hz
  std::vector<std::pair<double, Eigen::Vector2d>> ball;  ///< (t_s, ball in the field frame), 8 Hz
  double sim_time_s = 0.0;                               ///< time at the end
  bool stopped = false;                                  ///< interrupted by the stop request
  double wall_time_s = 0.0;                ///< wall time of the loop (measured, not used in it)
  agents::GameState final_game;            ///< the game state at the end
  bool external_game_state = false;        ///< the game state came from a GameController
  std::optional<GameLinkStats> game_link;  ///< the GameController link, when there was one
};

/// The world of a match scenario: team robots at their kick-off poses wearing their team's
/// marker, then the movers.
world::WorldSpec matchWorld(const Scenario& scenario);

/// The agents of a match's team robots (world order), with roles, field knowledge and their
/// kick-off poses as placements. Throws ConfigError.
std::vector<agents::AgentConfig> matchAgents(const Scenario& scenario,
                                             const AgentOverrides& overrides, std::uint64_t seed);

/// The match as run: the scenario's with the options' duration and halves.
MatchSpec matchSpec(const Scenario& scenario, const MatchOptions& options);

/// The runner options of a match (a bound on the simulated time, pose log rate, starts, movers,
/// threads, stop). The referee ends the match when the playing time is over; the bound only
/// matters when it cannot (external game control: the duration is then the simulated time).
RunOptions matchRunOptions(const Scenario& scenario, const MatchOptions& options);

/// Runs a match. Throws ConfigError when the scenario has no match or an override is bad.
MatchResult runMatch(const Scenario& scenario, const MatchOptions& options);

/// "cyan 2 : 1 magenta" and the per-team contacts, fouls and falls.
std::string matchLine(const MatchResult& r);

/// Writes summary.json, events.csv, pose_log.csv and match.png into `dir` (atomically).
void writeMatchOutputs(const Scenario& scenario, const MatchResult& r,
                       const std::filesystem::path& dir);

}  // namespace turf::scenarios
