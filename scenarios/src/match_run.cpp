// A match run and its outputs (see match_run.hpp).
#include "turf/scenarios/match_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "turf/core/atomic_file.hpp"

namespace turf::scenarios {
namespace {

const MatchSpec& requireMatch(const Scenario& s) {
  if (!s.match) throw ConfigError(s.source + ": not a match scenario (it has no 'match' section)");
  return *s.match;
}

agents::AgentConfig matchAgent(const Scenario& s, const MatchRobot& robot,
                               const AgentOverrides& overrides, std::uint64_t seed) {
  agents::AgentConfig c =
      makeAgentConfig(s, robot.kickoff, overrides, seed, robot.fidelity.value_or(s.fidelity));
  const MatchSpec& m = *s.match;
  c.role = robot.role;
  c.start_in_field = robot.kickoff;
  c.field.length_m = s.world.field.length_m;
  c.field.width_m = s.world.field.width_m;
  c.field.goal_width_m = s.world.field.goal_width_m;
  c.field.attacks = m.teams[static_cast<std::size_t>(robot.team)].attacks;
  c.game.centre_circle_diameter_m = s.world.field.centre_circle_diameter_m;
  c.team_number = m.teams[static_cast<std::size_t>(robot.team)].number;
  c.player_number = robot.player;
  return c;
}

}  // namespace

world::WorldSpec matchWorld(const Scenario& s) {
  const MatchSpec& m = requireMatch(s);
  world::WorldSpec spec = s.world;
  spec.robots.clear();
  for (const MatchRobot& r : m.robots) {
    world::RobotSpec rs;
    rs.name = r.name;
    rs.start = r.kickoff;
    rs.stand = s.agent.walk.stance;
    rs.marker_rgb = m.teams[static_cast<std::size_t>(r.team)].marker_rgb;
    rs.fidelity = r.fidelity.value_or(s.fidelity);
    spec.robots.push_back(rs);
  }
  for (const MoverSpec& mv : s.movers) {
    world::RobotSpec rs;
    rs.name = mv.name;
    rs.start = mv.start;
    rs.stand = s.agent.walk.stance;
    rs.marker_rgb = mv.marker_rgb;
    spec.robots.push_back(rs);
  }
  return spec;
}

std::vector<agents::AgentConfig> matchAgents(const Scenario& s, const AgentOverrides& overrides,
                                             std::uint64_t seed) {
  const MatchSpec& m = requireMatch(s);
  std::vector<agents::AgentConfig> configs;
  for (std::size_t i = 0; i < m.robots.size(); ++i)
    configs.push_back(matchAgent(s, m.robots[i], overrides, seed * 1000003ULL + i));
  return configs;
}

MatchSpec matchSpec(const Scenario& s, const MatchOptions& o) {
  MatchSpec m = requireMatch(s);
  if (o.duration_s) m.rules.duration_s = *o.duration_s;
  if (o.halves) m.rules.halves = std::clamp(*o.halves, 1, 2);
  return m;
}

RunOptions matchRunOptions(const Scenario& s, const MatchOptions& o) {
  const MatchSpec m = matchSpec(s, o);
  RunOptions ro;
  const MatchRules& ru = m.rules;
  // playing time, the phases around it, and slack for goals and set plays
  ro.duration_s = o.external_game_state
                      ? ru.duration_s
                      : 3.0 * ru.duration_s + ru.halves * (ru.initial_s + ru.ready_s + ru.set_s) +
                            ru.half_time_s + 120.0;
  ro.pose_log_rate_hz = s.limits.pose_log_rate_hz;
  for (const MatchRobot& r : m.robots) ro.starts.push_back(r.kickoff);
  ro.movers = s.movers;
  ro.seed = o.seed;
  ro.mover_walk = s.agent.walk;
  ro.threads = o.threads;
  ro.stop = o.stop;
  ro.hooks = o.hooks;
  return ro;
}

MatchResult runMatch(const Scenario& s, const MatchOptions& o) {
  const MatchSpec m = matchSpec(s, o);
  const std::vector<agents::AgentConfig> configs = matchAgents(s, o.overrides, o.seed);
  SimBackend backend(matchWorld(s), o.seed);
  const bool external = o.external_game_state && o.game_link;
  MatchJudge judge(m, s.world.field, static_cast<int>(s.movers.size()), !external);
  RunOptions ro = matchRunOptions(s, o);
  // the same game state reaches the agents whether or not packets are sent
  ro.game_state = [&](double t_s) -> const agents::GameState* {
    if (o.game_link) {
      std::optional<agents::GameState> got = o.game_link->exchange(t_s, judge.gameState());
      if (external && got) judge.setExternalGameState(*got, t_s);
    }
    return &judge.gameState();
  };
  Runner runner(backend, configs, ro, &judge);
  std::vector<std::pair<double, Eigen::Vector2d>> ball;
  double next_ball_t = 0.0;
  runner.onTick([&](const Runner& rn) {
    const world::World* w = rn.backend().world();
    if (!w || w->time() + 1e-9 < next_ball_t) return;
    ball.push_back({w->time(), w->ballPosition().head<2>()});
    next_ball_t += 1.0 / ro.pose_log_rate_hz;
  });
  const RunResult run = runner.run();
  if (run.failure) throw std::runtime_error(*run.failure);

  MatchResult r;
  r.scenario = s.name;
  r.seed = o.seed;
  r.teams = {m.teams[0].name, m.teams[1].name};
  r.score = judge.score();
  for (const MatchRobot& robot : m.robots)
    r.robots.push_back({robot.name, robot.team, agents::toString(robot.role),
                        m.teams[static_cast<std::size_t>(robot.team)].marker_rgb,
                        m.teams[static_cast<std::size_t>(robot.team)].number, robot.player});
  for (const MoverSpec& mv : s.movers)
    r.robots.push_back({mv.name, -1, toString(mv.kind), mv.marker_rgb, 0, 0});
  r.stats = judge.stats();
  r.events = judge.events();
  for (const RobotRun& rr : run.robots) r.poses.push_back(rr.poses);
  r.sim_time_s = run.sim_time_s;
  r.stopped = run.stopped;
  r.wall_time_s = run.wall_time_s;
  r.final_game = judge.gameState();
  if (o.game_link) o.game_link->finish(run.sim_time_s, judge.gameState());
  r.ball = std::move(ball);
  r.external_game_state = external;
  if (o.game_link) r.game_link = o.game_link->stats();
  return r;
}

std::string matchLine(const MatchResult& r) {
  int contacts = 0, fouls[2] = {0, 0}, falls = 0;
  for (std::size_t i = 0; i < r.stats.size(); ++i) {
    contacts += r.stats[i].contacts;
    falls += r.stats[i].falls;
    if (r.robots[i].team >= 0) fouls[r.robots[i].team] += r.stats[i].fouls_committed;
  }
  char buf[320];
  std::snprintf(
      buf, sizeof buf,
      "%s %d : %d %s  time_s=%.1f contacts=%d fouls=%d:%d falls=%d robots=%zu seed=%llu%s",
      r.teams[0].c_str(), r.score[0], r.score[1], r.teams[1].c_str(), r.sim_time_s, contacts / 2,
      fouls[0], fouls[1], falls, r.robots.size(), static_cast<unsigned long long>(r.seed),
      r.stopped ? " (interrupted)" : "");
  return buf;
}

namespace {

std::string eventsCsv(const MatchResult& r) {
  std::string out = "t_s,kind,team,robot,other,x_m,y_m,detail\n";
  char line[400];
  const auto name = [&](int i) {
    return i >= 0 && i < static_cast<int>(r.robots.size()) ? r.robots[i].name : std::string();
  };
  for (const MatchEvent& e : r.events) {
    std::snprintf(line, sizeof line, "%.2f,%s,%s,%s,%s,%.3f,%.3f,\"%s\"\n", e.t_s, e.kind.c_str(),
                  e.team >= 0 ? r.teams[e.team].c_str() : "", name(e.robot).c_str(),
                  name(e.other).c_str(), e.at_m.x(), e.at_m.y(), e.detail.c_str());
    out += line;
  }
  return out;
}

std::string poseCsv(const MatchResult& r) {
  std::string out = "t_s,robot,team,x_m,y_m,heading_rad,odom_x_m,odom_y_m,odom_heading_rad\n";
  char line[256];
  const std::size_t n = r.poses.empty() ? 0 : r.poses.front().size();
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < r.poses.size(); ++i) {
      if (k >= r.poses[i].size()) continue;
      const PoseSample& p = r.poses[i][k];
      std::snprintf(line, sizeof line, "%.3f,%s,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", p.t_s,
                    r.robots[i].name.c_str(),
                    r.robots[i].team >= 0 ? r.teams[r.robots[i].team].c_str() : "", p.truth.x_m,
                    p.truth.y_m, p.truth.heading_rad, p.odometry.x_m, p.odometry.y_m,
                    p.odometry.heading_rad);
      out += line;
    }
  }
  return out;
}

std::string summaryJson(const MatchResult& r) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["teams"] = {r.teams[0], r.teams[1]};
  j["score"] = {r.score[0], r.score[1]};
  j["sim_time_s"] = std::round(r.sim_time_s * 100.0) / 100.0;
  j["interrupted"] = r.stopped;
  nlohmann::json robots = nlohmann::json::array();
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const MatchRobotStats& st = r.stats[i];
    const auto round3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };
    robots.push_back({{"name", r.robots[i].name},
                      {"team", r.robots[i].team >= 0 ? r.teams[r.robots[i].team] : ""},
                      {"role", r.robots[i].role},
                      {"distance_m", round3(st.distance_m)},
                      {"contacts", st.contacts},
                      {"fouls_committed", st.fouls_committed},
                      {"fouls_suffered", st.fouls_suffered},
                      {"falls", st.falls},
                      {"time_stuck_s", round3(st.time_stuck_s)},
                      {"time_with_ball_s", round3(st.time_with_ball_s)},
                      {"team_number", r.robots[i].team_number},
                      {"player", r.robots[i].player},
                      {"penalties", st.penalties},
                      {"time_penalised_s", round3(st.time_penalised_s)}});
  }
  j["robots"] = robots;
  std::map<std::string, int> counts;
  for (const MatchEvent& e : r.events) ++counts[e.kind];
  j["event_counts"] = counts;
  // the game state: who drove it, where it ended, and every change in time order
  nlohmann::json game;
  game["source"] = r.external_game_state ? "gamecontroller" : "referee";
  game["final_state"] = agents::toString(r.final_game.phase);
  game["first_half"] = r.final_game.first_half;
  game["team_numbers"] = {r.final_game.teams[0].team_number, r.final_game.teams[1].team_number};
  nlohmann::json changes = nlohmann::json::array();
  static const char* kGameKinds[] = {"state",        "period",  "set_play",    "set_play_stage",
                                     "set_play_end", "penalty", "unpenalised", "stopped",
                                     "resumed",      "placed",  "half_time",   "kickoff"};
  for (const MatchEvent& e : r.events) {
    if (std::find(std::begin(kGameKinds), std::end(kGameKinds), e.kind) == std::end(kGameKinds))
      continue;
    nlohmann::json c = {{"t_s", std::round(e.t_s * 100.0) / 100.0}, {"kind", e.kind}};
    if (e.team >= 0) c["team"] = r.teams[static_cast<std::size_t>(e.team)];
    if (e.robot >= 0 && e.robot < static_cast<int>(r.robots.size()))
      c["robot"] = r.robots[static_cast<std::size_t>(e.robot)].name;
    if (!e.detail.empty()) c["detail"] = e.detail;
    changes.push_back(c);
  }
  game["changes"] = changes;
  if (r.game_link) {
    const GameLinkStats& g = *r.game_link;
    game["gamecontroller"] = {{"mode", g.mode},
                              {"revision", g.revision},
                              {"address", g.address},
                              {"packets_sent", g.packets_sent},
                              {"packets_received", g.packets_received},
                              {"packets_dropped", g.packets_dropped},
                              {"status_received", g.status_received},
                              {"status_dropped", g.status_dropped},
                              {"outages", g.outages},
                              {"max_exchange_wall_s", g.max_exchange_wall_s}};
  }
  j["game"] = game;
  return j.dump(2) + "\n";
}

cv::Scalar bgr(const world::Rgb& c) {
  return cv::Scalar(c[2], c[1], c[0]);
}

void writePlot(const Scenario& s, const MatchResult& r, const std::filesystem::path& file) {
  const world::FieldSpec& f = s.world.field;
  const double px_per_m = 80.0;
  const double half_l = 0.5 * f.length_m + f.border_m, half_w = 0.5 * f.width_m + f.border_m;
  const int margin = 60;
  const int w = static_cast<int>(2 * half_l * px_per_m) + 2 * margin;
  const int h = static_cast<int>(2 * half_w * px_per_m) + 2 * margin + 40;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(70, 140, 60));
  const auto px = [&](double x, double y) {
    return cv::Point(margin + static_cast<int>(std::lround((x + half_l) * px_per_m)),
                     margin + static_cast<int>(std::lround((half_w - y) * px_per_m)));
  };
  const cv::Scalar white(240, 240, 240);
  cv::rectangle(img, px(-0.5 * f.length_m, 0.5 * f.width_m), px(0.5 * f.length_m, -0.5 * f.width_m),
                white, 2);
  cv::line(img, px(0, 0.5 * f.width_m), px(0, -0.5 * f.width_m), white, 2);
  cv::circle(img, px(0, 0), static_cast<int>(0.5 * f.centre_circle_diameter_m * px_per_m), white,
             2);
  for (int end : {-1, 1})
    cv::line(img, px(end * 0.5 * f.length_m, 0.5 * f.goal_width_m),
             px(end * 0.5 * f.length_m, -0.5 * f.goal_width_m), cv::Scalar(255, 255, 255), 6);
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    const cv::Scalar c = bgr(r.robots[i].colour);
    for (std::size_t k = 1; k < r.poses[i].size(); ++k) {
      const auto& a = r.poses[i][k - 1].truth;
      const auto& b = r.poses[i][k].truth;
      if ((a.position() - b.position()).norm() > 0.5) continue;  // a placement, not a walk
      cv::line(img, px(a.x_m, a.y_m), px(b.x_m, b.y_m), c, 2, cv::LINE_AA);
    }
    if (!r.poses[i].empty())
      cv::circle(img, px(r.poses[i].front().truth.x_m, r.poses[i].front().truth.y_m), 5, c, -1);
  }
  for (const MatchEvent& e : r.events) {
    const cv::Point p = px(e.at_m.x(), e.at_m.y());
    if (e.kind == "goal") cv::drawMarker(img, p, cv::Scalar(0, 215, 255), cv::MARKER_STAR, 22, 2);
    if (e.kind == "foul")
      cv::drawMarker(img, p, cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 14, 2);
    if (e.kind == "fall")
      cv::drawMarker(img, p, cv::Scalar(0, 0, 0), cv::MARKER_TRIANGLE_DOWN, 14, 2);
    if (e.kind == "contact")
      cv::drawMarker(img, p, cv::Scalar(0, 140, 255), cv::MARKER_DIAMOND, 8, 1);
    if (e.kind == "out")
      cv::drawMarker(img, p, cv::Scalar(255, 255, 255), cv::MARKER_SQUARE, 10, 1);
  }
  char title[256];
  std::snprintf(title, sizeof title, "%s  seed %llu   %s %d : %d %s   %.0f s", r.scenario.c_str(),
                static_cast<unsigned long long>(r.seed), r.teams[0].c_str(), r.score[0], r.score[1],
                r.teams[1].c_str(), r.sim_time_s);
  cv::putText(img, title, {margin, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  cv::putText(img,
              "paths in team colours (dot: start); star goal, red x foul, triangle fall, "
              "diamond contact, square ball out; 1 m = 80 px",
              {margin, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  std::vector<std::uint8_t> png;
  cv::imencode(".png", img, png);
  core::writeFileAtomically(
      file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace

void writeMatchOutputs(const Scenario& s, const MatchResult& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  core::writeFileAtomically(dir / "summary.json", summaryJson(r));
  core::writeFileAtomically(dir / "events.csv", eventsCsv(r));
  core::writeFileAtomically(dir / "pose_log.csv", poseCsv(r));
  writePlot(s, r, dir / "match.png");
}

}  // namespace turf::scenarios
