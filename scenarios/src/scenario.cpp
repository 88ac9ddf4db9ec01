// Scenario loading: YAML -> Scenario with strict checks. Scalars of every section go through
// the declared parameter schemas of the structs they fill (world_params.hpp, agent.hpp,
// episodeParamSchema below), so keys, units and ranges are written once, beside the structs.
// Lists (positions, colours) and cross-section checks (positions on the carpet, caps on
// counts, the planner and its parameters, the colour table file) are done here.
#include "turf/scenarios/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "turf/scenarios/yaml_reader.hpp"
#include "turf/world/world_params.hpp"

namespace turf::scenarios {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector2d readPoint(Reader& r, const std::string& key) {
  const auto v = r.numbers(key, 2);
  return {v[0], v[1]};
}

world::Rgb readColour(Reader& r, const std::string& key, const world::Rgb& fallback) {
  if (!r.has(key)) {
    r.accept(key);
    return fallback;
  }
  const auto v = r.numbers(key, 3);
  world::Rgb c{};
  for (int i = 0; i < 3; ++i) c[i] = static_cast<std::uint8_t>(r.inRange(key, v[i], 0, 255));
  return c;
}

/// A position that must lie on the carpet (field lines plus border).
Eigen::Vector2d readPlacedPoint(Reader& r, const std::string& key, const world::FieldSpec& f) {
  const Eigen::Vector2d p = readPoint(r, key);
  if (!onCarpet(f, p)) {
    r.fail("position (" + core::formatNumber(p.x()) + ", " + core::formatNumber(p.y()) +
               ") m is off the field: it must lie within the " + core::formatNumber(f.length_m) +
               " x " + core::formatNumber(f.width_m) + " m field plus its " +
               core::formatNumber(f.border_m) + " m border",
           key);
  }
  return p;
}

hal::Pose2 readStart(const YAML::Node& n, const std::string& file, const std::string& path,
                     const world::FieldSpec& field, std::optional<Eigen::Vector2d>* ball) {
  Reader r(n, file, path);
  hal::Pose2 p;
  const auto at = readPlacedPoint(r, "at", field);
  p.x_m = at.x();
  p.y_m = at.y();
  p.heading_rad =
      r.inRange("heading_deg", r.optional<double>("heading_deg", 0.0), -360, 360) * kDeg;
  if (ball && r.has("ball")) *ball = readPlacedPoint(r, "ball", field);
  if (ball) r.accept("ball");
  r.finish();
  return p;
}

void readField(Reader r, world::FieldSpec& f) {
  if (r.has("centre")) f.centre_m = readPoint(r, "centre");
  r.accept("centre");
  f.carpet_rgb = readColour(r, "carpet_rgb", f.carpet_rgb);
  f.line_rgb = readColour(r, "line_rgb", f.line_rgb);
  readParams(r, world::fieldParamSchema(), f, {"centre", "carpet_rgb", "line_rgb"});
  if (std::abs(f.centre_m.x()) > 100.0 || std::abs(f.centre_m.y()) > 100.0)
    r.fail("the field centre must lie within 100 m of the origin", "centre");
}

world::PostSpec readPostDefaults(Reader& parent, const std::string& key,
                                 const world::PostSpec& base) {
  world::PostSpec p = base;
  if (!parent.has(key)) {
    parent.accept(key);
    return p;
  }
  Reader r = parent.child(key);
  p.rgb = readColour(r, "rgb", p.rgb);
  readParams(r, world::postParamSchema(), p, {"rgb"});
  return p;
}

std::vector<world::PostSpec> readPosts(Reader& parent, const std::string& key,
                                       const world::PostSpec& defaults,
                                       const world::FieldSpec& field, std::size_t already) {
  std::vector<world::PostSpec> posts;
  const std::vector<YAML::Node> items = parent.sequence(key);
  if (already + items.size() > kMaxPosts)
    parent.fail("too many posts: " + std::to_string(already + items.size()) +
                    " (posts + goalposts may be at most " + std::to_string(kMaxPosts) + ")",
                key);
  int i = 0;
  for (const YAML::Node& n : items) {
    Reader r(n, parent.file(), parent.pathOf(key) + "[" + std::to_string(i++) + "]");
    world::PostSpec p = defaults;
    p.position_m = readPlacedPoint(r, "at", field);
    p.rgb = readColour(r, "rgb", p.rgb);
    readParams(r, world::postParamSchema(), p, {"at", "rgb"});
    posts.push_back(p);
  }
  return posts;
}

void readBall(Reader r, world::BallSpec& b, const world::FieldSpec& field) {
  b.present = true;
  if (r.has("at")) b.position_m = readPlacedPoint(r, "at", field);
  r.accept("at");
  b.rgb = readColour(r, "rgb", b.rgb);
  readParams(r, world::ballSpecParamSchema(), b, {"at", "rgb"});
}

void readVisionTable(Reader& agent, agents::VisionConfig& v, const std::string& scenario_file) {
  if (!agent.has("vision")) return;
  const YAML::Node vision = agent.node()["vision"];
  if (!vision.IsMap() || !vision["lut"].IsDefined()) return;
  Reader r(vision, agent.file(), agent.pathOf("vision"));
  const std::string lut = r.optional<std::string>("lut", "");
  if (lut.empty()) r.fail("must name a colour table file", "lut");
  // relative paths are relative to the scenario file
  const std::filesystem::path p(lut);
  v.lut_path =
      p.is_absolute() ? lut : (std::filesystem::path(scenario_file).parent_path() / p).string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(v.lut_path, ec))
    r.fail("colour table '" + v.lut_path + "' does not exist or is not a file", "lut");
  const auto size = std::filesystem::file_size(v.lut_path, ec);
  if (ec || size != perception::ColorTable::kSize)
    r.fail("colour table '" + v.lut_path + "' has " +
               (ec ? std::string("no") : std::to_string(size)) + " bytes; a table has exactly " +
               std::to_string(perception::ColorTable::kSize),
           "lut");
}

void readPlanner(Reader& r, agents::AgentConfig& a) {
  a.planner = r.optional<std::string>("planner", a.planner);
  const planning::PlannerEntry& entry =
      agents::plannerRegistry().require(a.planner, r.whereOf("planner"));
  a.planner_params.clear();
  if (r.has("planner_params")) {
    Reader pp = r.child("planner_params");
    a.planner_params = paramTexts(pp);
    entry.check(a.planner_params);
  }
  r.accept("planner_params");
}

void readAgent(Reader r, agents::AgentConfig& a) {
  readPlanner(r, a);
  readVisionTable(r, a.vision, r.file());
  readParams(r, agents::agentParamSchema(), a, {"planner", "planner_params", "vision.lut"});
}

world::Rgb teamColour(Reader& r, const std::string& key, const world::Rgb& fallback) {
  if (!r.has(key)) {
    r.accept(key);
    return fallback;
  }
  const YAML::Node n = r.node()[key];
  if (n.IsScalar()) {
    r.accept(key);
    const std::string name = n.Scalar();
    if (name == "cyan") return {20, 170, 200};
    if (name == "magenta") return {200, 40, 160};
    r.fail("unknown colour '" + name + "' (known: cyan, magenta, or [r, g, b])", key);
  }
  return readColour(r, key, fallback);
}

std::vector<Eigen::Vector2d> readPoints(Reader& r, const std::string& key,
                                        const world::FieldSpec& field) {
  std::vector<Eigen::Vector2d> out;
  int i = 0;
  for (const YAML::Node& n : r.sequence(key)) {
    const std::string path = r.pathOf(key) + "[" + std::to_string(i++) + "]";
    if (!n.IsSequence() || n.size() != 2)
      throw ConfigError(r.where(n) + ": key '" + path + "': expected a point [x, y]");
    double xy[2];
    for (int k = 0; k < 2; ++k) {
      if (!n[k].IsScalar() || !core::parse::real(n[k].Scalar(), xy[k]))
        throw ConfigError(r.where(n[k]) + ": key '" + path + "': expected a number");
    }
    const Eigen::Vector2d p(xy[0], xy[1]);
    if (!onCarpet(field, p))
      throw ConfigError(r.where(n) + ": key '" + path + "': point off the field");
    out.push_back(p);
  }
  return out;
}

MoverSpec readMover(const YAML::Node& n, const std::string& file, const std::string& path,
                    const world::FieldSpec& field) {
  Reader r(n, file, path);
  MoverSpec m;
  m.name = r.required<std::string>("name");
  const Eigen::Vector2d at = readPlacedPoint(r, "at", field);
  m.start = {at.x(), at.y(),
             r.inRange("heading_deg", r.optional<double>("heading_deg", 0.0), -360, 360) * kDeg};
  m.waypoints = readPoints(r, "waypoints", field);
  if (r.has("area")) {
    const std::vector<Eigen::Vector2d> area = readPoints(r, "area", field);
    if (area.size() != 2) r.fail("expected two corners [[x0, y0], [x1, y1]]", "area");
    m.area_min = area[0].cwiseMin(area[1]);
    m.area_max = area[0].cwiseMax(area[1]);
  }
  r.accept("area");
  m.target = r.optional<std::string>("target", "");
  m.marker_rgb = teamColour(r, "marker_rgb", m.marker_rgb);
  readParams(r, moverParamSchema(), m,
             {"name", "at", "heading_deg", "waypoints", "area", "target", "marker_rgb"});
  if (m.kind == MoverKind::Patrol && m.waypoints.empty())
    r.fail("a patrol needs waypoints", "waypoints");
  if (m.kind == MoverKind::Blocker && m.target.empty())
    r.fail("a blocker needs the name of the robot it blocks", "target");
  if (m.kind == MoverKind::RandomWalk && !r.has("area"))
    r.fail("a random walk needs an area [[x0, y0], [x1, y1]]", "area");
  return m;
}

void readMatch(Reader r, MatchSpec& m, const world::FieldSpec& field) {
  int t = 0;
  for (const YAML::Node& n : r.sequence("teams")) {
    Reader tr(n, r.file(), "match.teams[" + std::to_string(t) + "]");
    TeamSpec team;
    team.name = tr.required<std::string>("name");
    team.marker_rgb =
        teamColour(tr, "colour", t == 0 ? world::Rgb{20, 170, 200} : world::Rgb{200, 40, 160});
    const std::string attacks = tr.optional<std::string>("attacks", t == 0 ? "+x" : "-x");
    if (attacks != "+x" && attacks != "-x")
      tr.fail("must be '+x' or '-x' (the goal the team attacks)", "attacks");
    team.attacks = attacks == "+x" ? 1 : -1;
    // the GameController's team number (0 and 255 are not team numbers on the wire)
    team.number = static_cast<int>(tr.inRange("number", tr.optional<int>("number", t + 1), 1, 254));
    tr.finish();
    m.teams.push_back(team);
    ++t;
  }
  if (m.teams.size() != 2) r.fail("a match needs exactly two teams", "teams");
  if (m.teams[0].name == m.teams[1].name) r.fail("the two teams need different names", "teams");
  if (m.teams[0].number == m.teams[1].number)
    r.fail("the two teams need different numbers (match.teams[].number)", "teams");
  if (m.teams[0].attacks == m.teams[1].attacks)
    r.fail("the two teams must attack opposite goals", "teams");
  const std::string kickoff = r.optional<std::string>("kickoff_team", m.teams[0].name);
  m.kickoff_team = kickoff == m.teams[0].name ? 0 : kickoff == m.teams[1].name ? 1 : -1;
  if (m.kickoff_team < 0) r.fail("names no team of the match", "kickoff_team");
  if (r.has("rules")) {
    Reader rules = r.child("rules");
    readParams(rules, matchRulesParamSchema(), m.rules);
  }
  r.accept("rules");
  r.finish();
  (void)field;
}

/// A section that is a preset name or a map of `schema` keys over an optional `preset:` (the
/// default spec when none is given): `camera:`, `walk_realism:`, `latency:`. `lookup` turns a
/// preset name into a spec (empty when unknown); `what` and `known` word the refusal.
template <class Spec, class Lookup>
void readPresetSection(Reader& r, const std::string& key, const core::ParamSchema<Spec>& schema,
                       Lookup lookup, const std::string& what, const std::string& known,
                       Spec& out) {
  if (!r.has(key)) return r.accept(key);
  const auto preset = [&](Reader& at, const std::string& k, const std::string& name) {
    const std::optional<Spec> p = lookup(name);
    if (!p) at.fail("unknown " + what + " '" + name + "' (known: " + known + ", or a map)", k);
    return *p;
  };
  if (r.node()[key].IsScalar()) {
    out = preset(r, key, r.required<std::string>(key));
    return;
  }
  Reader m = r.child(key);
  if (m.has("preset")) out = preset(m, "preset", m.required<std::string>("preset"));
  m.accept("preset");
  readParams(m, schema, out, {"preset"});
}

/// `camera:`, `walk_realism:` and `latency:` (issue 12's realism switches).
void readRealism(Reader& r, world::WorldSpec& w) {
  readPresetSection(r, "camera", world::cameraRealismParamSchema(), parseCameraPreset,
                    "camera preset", "ideal, realistic", w.camera);
  readPresetSection(r, "walk_realism", world::walkRealismParamSchema(), world::walkRealismPreset,
                    "walk realism", "ideal, realistic", w.walk_realism);
  readPresetSection(r, "latency", world::latencyParamSchema(), world::latencyPreset, "latency",
                    "none, realistic", w.latency);
}

/// `fidelity: kinematic | dynamic` (architecture.md, "Fidelity tiers").
world::Fidelity readFidelity(Reader& r) {
  const std::string text = r.optional<std::string>("fidelity", "kinematic");
  const std::optional<world::Fidelity> f = parseFidelity(text);
  if (!f) r.fail("unknown fidelity '" + text + "' (known: kinematic, dynamic)", "fidelity");
  return *f;
}

void readMatchRobots(Reader& r, MatchSpec& m, const world::FieldSpec& field) {
  int i = 0;
  std::vector<int> per_team(m.teams.size(), 0);
  for (const YAML::Node& n : r.sequence("robots")) {
    const std::string path = "robots[" + std::to_string(i++) + "]";
    Reader rr(n, r.file(), path);
    MatchRobot robot;
    robot.name = rr.required<std::string>("name");
    const std::string team = rr.required<std::string>("team");
    robot.team = -1;
    for (std::size_t k = 0; k < m.teams.size(); ++k)
      if (m.teams[k].name == team) robot.team = static_cast<int>(k);
    if (robot.team < 0)
      rr.fail(
          "unknown team '" + team + "' (known: " + m.teams[0].name + ", " + m.teams[1].name + ")",
          "team");
    const std::string role = rr.optional<std::string>("role", "striker");
    if (role == "striker") {
      robot.role = agents::Role::Striker;
    } else if (role == "defender") {
      robot.role = agents::Role::Defender;
    } else if (role == "goalkeeper") {
      robot.role = agents::Role::Goalkeeper;
    } else {
      rr.fail("unknown role '" + role + "' (known: striker, defender, goalkeeper)", "role");
    }
    if (rr.has("fidelity")) robot.fidelity = readFidelity(rr);
    rr.accept("fidelity");
    const Eigen::Vector2d at = readPlacedPoint(rr, "at", field);
    const double default_heading =
        m.teams[static_cast<std::size_t>(robot.team)].attacks > 0 ? 0.0 : 180.0;
    robot.kickoff = {
        at.x(), at.y(),
        rr.inRange("heading_deg", rr.optional<double>("heading_deg", default_heading), -360, 360) *
            kDeg};
    const int nth = per_team[static_cast<std::size_t>(robot.team)] + 1;
    robot.player = static_cast<int>(rr.inRange("player", rr.optional<int>("player", nth), 1, 20));
    for (const MatchRobot& other : m.robots)
      if (other.team == robot.team && other.player == robot.player)
        rr.fail("player number " + std::to_string(robot.player) + " of team '" + team +
                    "' is taken by '" + other.name + "'",
                "player");
    rr.finish();
    if (++per_team[static_cast<std::size_t>(robot.team)] > m.rules.players_per_team)
      rr.fail("team '" + team + "' may field at most " + std::to_string(m.rules.players_per_team) +
                  " robots (match.rules.players_per_team)",
              "team");
    for (const MatchRobot& other : m.robots)
      if (other.name == robot.name)
        rr.fail("a robot named '" + robot.name + "' exists already", "name");
    m.robots.push_back(robot);
  }
  if (m.robots.empty()) r.fail("a match needs robots", "robots");
  if (m.robots.size() > kMaxRobots)
    r.fail("at most " + std::to_string(kMaxRobots) + " robots", "robots");
}

/// Every two robots (agents and movers) must stand apart: their bodies may not overlap.
void checkSpacing(const Reader& r, const std::vector<std::pair<std::string, hal::Pose2>>& placed,
                  double body_radius_m) {
  for (std::size_t a = 0; a < placed.size(); ++a)
    for (std::size_t b = a + 1; b < placed.size(); ++b) {
      const double d = (placed[a].second.position() - placed[b].second.position()).norm();
      if (d < 2.0 * body_radius_m)
        throw ConfigError(r.file() + ": robots '" + placed[a].first + "' and '" + placed[b].first +
                          "' stand " + core::formatNumber(d) + " m apart; bodies need " +
                          core::formatNumber(2.0 * body_radius_m) + " m");
    }
}

Scenario parseRoot(const YAML::Node& root, const std::string& file) {
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(file + ": the file is empty");
  Reader r(root, file, "");
  Scenario s;
  s.source = file;
  s.name = r.required<std::string>("name");
  s.description = r.optional<std::string>("description", "");
  s.fidelity = readFidelity(r);

  // the field first: every position is checked against it
  if (r.has("field")) readField(r.child("field"), s.world.field);
  r.accept("field");
  const bool is_match = r.has("match");
  if (is_match) {
    s.match.emplace();
    readMatch(r.child("match"), *s.match, s.world.field);
    if (s.world.field.centre_m.norm() > 1e-9 || std::abs(s.world.field.heading_rad) > 1e-9)
      r.fail("a match uses the field frame: field.centre must be [0, 0] and heading 0", "field");
    readMatchRobots(r, *s.match, s.world.field);
  } else if (r.has("robots")) {
    r.fail("robots with teams and roles need a 'match' section", "robots");
  }
  r.accept("match");
  r.accept("robots");
  if (r.has("gamecontroller")) {  // the robot's numbers for a hardware run under a GameController
    Reader g = r.child("gamecontroller");
    s.gc_team_number =
        static_cast<int>(g.inRange("team_number", g.required<int>("team_number"), 1, 254));
    s.gc_player_number =
        static_cast<int>(g.inRange("player_number", g.required<int>("player_number"), 1, 20));
    g.finish();
  }
  r.accept("gamecontroller");
  if (is_match && !r.has("goal")) {
    r.accept("goal");
  } else {
    s.goal_m = readPlacedPoint(r, "goal", s.world.field);
  }
  if (is_match && !r.has("starts")) {
    r.accept("starts");
    r.accept("default_start");
    s.starts["kickoff"] = s.match->robots.front().kickoff;
    s.default_start = "kickoff";
  } else {
    Reader starts = r.child("starts");
    if (starts.keys().size() > kMaxStarts)
      r.fail("at most " + std::to_string(kMaxStarts) + " starts", "starts");
    for (const std::string& key : starts.keys()) {
      starts.accept(key);
      std::optional<Eigen::Vector2d> ball;
      s.starts[key] = readStart(starts.node()[key], file, "starts." + key, s.world.field, &ball);
      if (ball) s.start_balls[key] = *ball;
    }
    if (s.starts.empty()) r.fail("needs at least one start", "starts");
    s.default_start = r.optional<std::string>("default_start", s.starts.begin()->first);
    if (!s.starts.count(s.default_start)) r.fail("names no start in 'starts'", "default_start");
  }

  const world::PostSpec post_defaults = readPostDefaults(r, "post_defaults", world::PostSpec{});
  s.world.posts = readPosts(r, "posts", post_defaults, s.world.field, 0);
  world::PostSpec goal_base;
  goal_base.radius_m = 0.05;
  goal_base.rgb = {60, 200, 90};
  goal_base.is_goalpost = true;
  const world::PostSpec goal_defaults = readPostDefaults(r, "goalpost_defaults", goal_base);
  for (world::PostSpec& g :
       readPosts(r, "goalposts", goal_defaults, s.world.field, s.world.posts.size())) {
    g.is_goalpost = true;
    s.world.posts.push_back(g);
  }
  if (r.has("ball")) {
    readBall(r.child("ball"), s.world.ball, s.world.field);
  } else {
    s.world.ball.present = false;
  }
  r.accept("ball");
  if (!s.start_balls.empty() && !s.world.ball.present)
    r.fail("a start places the ball, but the scenario has none (add 'ball:')", "starts");
  if (r.has("behaviour")) {
    const std::string b = r.required<std::string>("behaviour");
    const auto parsed = parseBehaviour(b);
    if (!parsed) r.fail("unknown behaviour '" + b + "' (known: navigate, dribble)", "behaviour");
    if (is_match)
      r.fail("a match's robots play their roles; 'behaviour' is for tasks", "behaviour");
    if (*parsed == Behaviour::Dribble && !s.world.ball.present)
      r.fail("dribbling needs a ball (add 'ball:')", "behaviour");
    s.behaviour = *parsed;
  }
  r.accept("behaviour");
  if (r.has("episode")) {
    Reader e = r.child("episode");
    readParams(e, episodeParamSchema(), s.limits);
  }
  r.accept("episode");
  if (r.has("agent")) readAgent(r.child("agent"), s.agent);
  r.accept("agent");
  if (r.has("physics")) {
    Reader p = r.child("physics");
    readParams(p, world::physicsParamSchema(), s.world.physics);
  }
  r.accept("physics");
  if (r.has("dynamics")) {
    Reader d = r.child("dynamics");
    readParams(d, world::dynamicsParamSchema(), s.world.dynamics);
  }
  r.accept("dynamics");
  readRealism(r, s.world);
  const std::vector<YAML::Node> movers = r.sequence("movers");
  if (movers.size() > kMaxMovers)
    r.fail("at most " + std::to_string(kMaxMovers) + " movers", "movers");
  for (std::size_t i = 0; i < movers.size(); ++i)
    s.movers.push_back(
        readMover(movers[i], file, "movers[" + std::to_string(i) + "]", s.world.field));
  r.finish();
  // names the blockers refer to, and robots apart from each other
  std::vector<std::pair<std::string, hal::Pose2>> placed;
  if (s.match) {
    for (const MatchRobot& m : s.match->robots) placed.push_back({m.name, m.kickoff});
  } else {
    placed.push_back({"robot0", s.starts.at(s.default_start)});
  }
  for (const MoverSpec& m : s.movers) placed.push_back({m.name, m.start});
  for (MoverSpec& m : s.movers) {
    if (m.kind != MoverKind::Blocker) continue;
    for (std::size_t k = 0; k < placed.size(); ++k)
      if (placed[k].first == m.target) m.target_index = static_cast<int>(k);
    if (m.target_index < 0)
      throw ConfigError(file + ": mover '" + m.name + "' blocks '" + m.target +
                        "', which names no robot");
  }
  checkSpacing(r, placed, s.world.physics.body_radius_m);
  s.agent.model = s.world.model;
  return s;
}

}  // namespace

std::optional<Behaviour> parseBehaviour(const std::string& text) {
  if (text == "navigate") return Behaviour::Navigate;
  if (text == "dribble") return Behaviour::Dribble;
  return std::nullopt;
}

const char* toString(Behaviour b) {
  return b == Behaviour::Dribble ? "dribble" : "navigate";
}

std::optional<world::Fidelity> parseFidelity(const std::string& text) {
  if (text == "kinematic") return world::Fidelity::Kinematic;
  if (text == "dynamic") return world::Fidelity::Dynamic;
  return std::nullopt;
}

const char* toString(world::Fidelity f) {
  return f == world::Fidelity::Dynamic ? "dynamic" : "kinematic";
}

std::optional<world::CameraRealismSpec> parseCameraPreset(const std::string& name) {
  if (name == "ideal") return world::CameraRealismSpec{};
  if (name == "realistic") return world::realisticCamera();
  return std::nullopt;
}

const core::ParamSchema<EpisodeLimits>& episodeParamSchema() {
  static const core::ParamSchema<EpisodeLimits> s = [] {
    core::ParamSchema<StuckLimits> stuck;
    stuck.flag("enabled", &StuckLimits::enabled, "judge 'stuck' at all")
        .real("progress_m", &StuckLimits::progress_m, "m", 0.0, 10.0,
              "stuck: less progress toward the goal than this...")
        .real("window_s", &StuckLimits::window_s, "s", 0.1, 600.0, "...within this window");
    core::ParamSchema<EpisodeLimits> p;
    p.real("duration_s", &EpisodeLimits::duration_s, "s", 0.1, 3600.0, "timeout")
        .real("goal_tolerance_m", &EpisodeLimits::goal_tolerance_m, "m", 0.01, 5.0,
              "reached when the true position is this close to the goal")
        .flag("stop_on_collision", &EpisodeLimits::stop_on_collision,
              "a robot's episode ends at its first collision")
        .real("pose_log_rate_hz", &EpisodeLimits::pose_log_rate_hz, "Hz", 0.1, 100.0,
              "pose log rate (the paper's 8 Hz)")
        .group("stuck", &EpisodeLimits::stuck, stuck)
        .real("ball_goal_tolerance_m", &EpisodeLimits::ball_goal_tolerance_m, "m", 0.01, 5.0,
              "dribbling: reached when the ball rests this close to the goal")
        .real("ball_rest_m_s", &EpisodeLimits::ball_rest_m_s, "m/s", 0.001, 2.0,
              "dribbling: the ball rests below this speed");
    return p;
  }();
  return s;
}

bool onCarpet(const world::FieldSpec& f, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d d = point_m - f.centre_m;
  const double c = std::cos(f.heading_rad), sn = std::sin(f.heading_rad);
  const double along = c * d.x() + sn * d.y(), across = -sn * d.x() + c * d.y();
  const double tolerance = 1e-9;
  return std::abs(along) <= 0.5 * f.length_m + f.border_m + tolerance &&
         std::abs(across) <= 0.5 * f.width_m + f.border_m + tolerance;
}

Scenario parseScenario(const std::string& text, const std::string& name) {
  return parseRoot(loadYamlText(text, name, kMaxScenarioBytes), name);
}

Scenario loadScenario(const std::string& path) {
  return parseRoot(loadYamlFile(path, kMaxScenarioBytes), path);
}

Scenario defaultScenario() {
  return parseScenario(defaultScenarioText(), "<embedded slalom.yaml>");
}

}  // namespace turf::scenarios
