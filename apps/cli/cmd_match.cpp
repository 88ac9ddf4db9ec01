// `turf match SCENARIO [--seed N] [--duration S] [--out DIR] [--threads K]`: a match headless;
// prints the score and a one-line summary, writes summary.json, events.csv, pose_log.csv and
// match.png. `--gamecontroller v19|v12 [ADDR]` also broadcasts the referee's game state (UDP,
// 127.0.0.1:3838 unless ADDR is given, one packet per 0.5 s of simulated time) and reads status
// packets on 3939; `--external-gamecontroller` takes the game state from a GameController's
// packets on 3838 instead (paced to real time) and answers for each robot on 3939
// (apps/game_control.hpp).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/apps/game_control.hpp"
#include "turf/core/atomic_file.hpp"
#include "turf/hal/dynamixel/stop_signal.hpp"
#include "turf/scenarios/match_run.hpp"

namespace turf::cli {
namespace {

struct MatchArgs {
  apps::MonitorFlags monitor;
  std::string scenario;
  std::string seed = "1";
  std::string duration;
  std::string out;
  std::string planner;
  std::string lut;
  std::string fidelity;
  std::string camera;
  std::vector<std::string> params;
  int threads = 1;
  std::vector<std::string> gamecontroller;  // REV [ADDR]
  bool external = false;
  int gc_port = 3838;
  int status_port = 3939;
  int halves = 0;
  bool no_realtime = false;
};

namespace gc = hal::gamecontroller;

std::string traceCsv(const std::vector<std::pair<double, gc::GameControlData>>& trace) {
  std::string out =
      "t_s,packet,state,first_half,kicking_team,set_play,set_play_team,stopped,secs_remaining,"
      "secondary_time,score_0,score_1,penalised\n";
  char line[320];
  for (const auto& [t, d] : trace) {
    std::string pen;
    for (const gc::TeamInfo& team : d.teams)
      for (std::size_t i = 0; i < team.players.size(); ++i)
        if (team.players[i].penalised()) {
          if (!pen.empty()) pen += ' ';
          pen += std::to_string(team.team_number);
          pen += '/';
          pen += std::to_string(i + 1);
          pen += ':';
          pen += gc::penaltyName(team.players[i].penalty);
        }
    std::snprintf(line, sizeof line, "%.2f,%u,%s,%d,%u,%s,%u,%d,%d,%d,%u,%u,%s\n", t,
                  d.packet_number, std::string(gc::gameStateName(d.state)).c_str(), d.first_half,
                  d.kick_off_team, std::string(gc::setPlayName(d.set_play)).c_str(),
                  d.set_play_team, d.stopped, d.remaining_s, d.secondary_time_s, d.teams[0].score,
                  d.teams[1].score, pen.c_str());
    out += line;
  }
  return out;
}

void run(const MatchArgs& a) {
  if (a.scenario.empty()) throw core::ConfigError("turf match: name a match scenario");
  scenarios::Scenario s = scenarios::loadScenario(a.scenario);
  applyFidelityFlag(s, a.fidelity);
  applyCameraFlag(s, a.camera);
  if (!s.match) throw core::ConfigError(a.scenario + ": not a match scenario (no 'match' section)");
  scenarios::MatchOptions o;
  o.seed = scenarios::parseSeed(a.seed, "--seed");
  if (!a.duration.empty()) o.duration_s = numberFlag(a.duration, "--duration", 0.1, 7200, "s");
  o.overrides = agentOverrides(a.planner, a.params, a.lut);
  o.threads = a.threads;
  for (const auto& r : s.match->robots)  // every agent's configuration checks out first
    scenarios::makeAgentConfig(s, r.kickoff, o.overrides, o.seed, r.fidelity.value_or(s.fidelity));
  if (a.halves) o.halves = a.halves;
  hal::dynamixel::StopSignal stop;
  o.stop = [&stop] { return stop.requested(); };
  if (!a.out.empty()) core::requireWritableDirectory(a.out, "--out");

  // the GameController link, checked before anything runs
  if (!a.gamecontroller.empty() && a.external)
    throw core::ConfigError(
        "turf match: --gamecontroller and --external-gamecontroller exclude each other");
  gc::SteadyClock wall;
  std::unique_ptr<apps::MatchGameControl> link;
  if (!a.gamecontroller.empty() || a.external) {
    apps::MatchGameControlOptions go;
    go.external = a.external;
    if (!a.gamecontroller.empty()) {
      const auto rev = apps::parseRevision(a.gamecontroller[0]);
      if (!rev)
        throw core::ConfigError("--gamecontroller: unknown revision '" + a.gamecontroller[0] +
                                "' (known: v19 for the HSL 2026, v12 for the Humanoid League "
                                "up to 2025)");
      go.revision = *rev;
      const std::string addr = a.gamecontroller.size() > 1 ? a.gamecontroller[1] : "127.0.0.1";
      const auto ep = gc::Endpoint::parse(addr, static_cast<std::uint16_t>(a.gc_port));
      if (!ep)
        throw core::ConfigError("--gamecontroller: '" + addr +
                                "' is not an IPv4 address (e.g. 127.0.0.1 or 192.168.1.255)");
      go.destination = *ep;
    }
    go.game_state_port = static_cast<std::uint16_t>(a.gc_port);
    go.status_port = static_cast<std::uint16_t>(a.status_port);
    const scenarios::MatchSpec& m = *s.match;
    go.team_numbers = {static_cast<std::uint8_t>(m.teams[0].number),
                       static_cast<std::uint8_t>(m.teams[1].number)};
    go.players_per_team = m.rules.players_per_team;
    const int max_player = !a.external && go.revision == gc::Revision::V12 ? 11 : 20;
    for (const scenarios::MatchRobot& r : m.robots) {
      if (r.player > max_player)
        throw core::ConfigError(s.source + ": robot '" + r.name + "' has player number " +
                                std::to_string(r.player) + ", out of range for v12 (1.." +
                                std::to_string(max_player) + ")");
      go.robots.push_back(
          {static_cast<std::uint8_t>(m.teams[static_cast<std::size_t>(r.team)].number),
           static_cast<std::uint8_t>(r.player)});
    }
    go.pace_real_time = a.external && !a.no_realtime;
    auto opened = apps::MatchGameControl::open(wall, go);
    if (!opened) throw std::runtime_error(opened.error());
    link = std::move(opened.value());
    o.game_link = link.get();
    o.external_game_state = a.external;
    if (a.external)
      std::fprintf(stderr,
                   "turf: taking the game state from GameController packets on UDP %d "
                   "(status to port %d)\n",
                   a.gc_port, a.status_port);
    else
      std::fprintf(stderr, "turf: broadcasting the game state (%s) to %s, status on UDP %d\n",
                   apps::revisionName(go.revision).c_str(), go.destination.toString().c_str(),
                   a.status_port);
  }

  std::vector<monitor::MonitorRobot> robots;
  for (const auto& mr : s.match->robots) robots.push_back({mr.name, mr.kickoff, true});
  for (const auto& m : s.movers) robots.push_back({m.name, m.start, false});
  apps::Monitoring monitoring(
      a.monitor, robots,
      {{"command", "match"}, {"scenario", s.source}, {"seed", a.seed}, {"lut", a.lut}}, o.stop);
  o.hooks = monitoring.hooks();
  const scenarios::MatchResult r = scenarios::runMatch(s, o);
  std::printf("%s\n", scenarios::matchLine(r).c_str());
  std::fflush(stdout);
  std::fprintf(
      stderr, "turf: %.2f s simulated in %.2f s wall (real-time factor %.1f), %zu robots\n",
      r.sim_time_s, r.wall_time_s, r.sim_time_s / std::max(1e-9, r.wall_time_s), r.robots.size());
  if (!a.out.empty()) {
    scenarios::writeMatchOutputs(s, r, a.out);
    std::fprintf(stderr, "turf: wrote %s/{summary.json,events.csv,pose_log.csv,match.png}\n",
                 a.out.c_str());
    if (link) {
      core::writeFileAtomically(std::filesystem::path(a.out) / "gamecontroller.csv",
                                traceCsv(link->trace()));
      std::fprintf(stderr, "turf: wrote %s/gamecontroller.csv (%zu decoded packets)\n",
                   a.out.c_str(), link->trace().size());
    }
  }
  monitoring.finish(r.sim_time_s, scenarios::matchLine(r));
  if (r.stopped) throw Interrupted{stop.signalNumber() ? stop.signalNumber() : 2};
}

}  // namespace

void addMatchCommand(CLI::App& app) {
  auto a = std::make_shared<MatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "match",
      "Run a match headless: two teams of agents with roles (and scripted movers), judged by the "
      "match referee; prints the score and a summary.\nExample: turf match "
      "scenarios/match_3v3.yaml --seed 3 --out out/m3");
  cmd->add_option("scenario", a->scenario, "Match scenario file (YAML with a 'match' section)")
      ->required();
  cmd->add_option("--seed", a->seed, "Match seed, an integer in [0, 2^63-1]")
      ->capture_default_str();
  cmd->add_option("--duration", a->duration, "Playing time in s (overrides match.rules)");
  cmd->add_option("--out", a->out,
                  "Directory for summary.json, events.csv, pose_log.csv, match.png");
  cmd->add_option("--threads", a->threads,
                  "Agents ticked in parallel on this many threads (results are identical)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--planner", a->planner, "Planner of every agent (overrides the scenario's)");
  cmd->add_option("--planner-param", a->params, "Planner parameter KEY=VALUE, repeatable");
  cmd->add_option("--lut", a->lut, "Colour table file (overrides the scenario's)");
  cmd->add_option("--fidelity", a->fidelity, kFidelityHelp);
  cmd->add_option("--camera", a->camera, kCameraHelp);
  cmd->add_option("--halves", a->halves, "1 or 2 halves (overrides match.rules.halves)")
      ->check(CLI::Range(1, 2));
  cmd->add_option("--gamecontroller", a->gamecontroller,
                  "Act as the GameController: broadcast the referee's game state in revision "
                  "v19 (HSL 2026, 198 B) or v12 (HL <= 2025, 688 B) to ADDR (default 127.0.0.1), "
                  "one packet per 0.5 s of simulated time; read status packets")
      ->expected(1, 2);
  cmd->add_flag("--external-gamecontroller", a->external,
                "Take the game state from GameController packets (v19 or v12) instead of the "
                "referee (which still judges contacts and fouls); answer for each robot; paced "
                "to real time; --duration is then the simulated time");
  cmd->add_flag("--no-realtime", a->no_realtime,
                "With --external-gamecontroller: do not pace the match to real time");
  cmd->add_option("--gamecontroller-port", a->gc_port,
                  "UDP port of the game-state packets (3838; other values for tests)")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--status-port", a->status_port,
                  "UDP port of the status packets (3939; 0 = any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  addMonitorFlags(cmd, a->monitor);
  cmd->callback([a] { run(*a); });
}

}  // namespace turf::cli
