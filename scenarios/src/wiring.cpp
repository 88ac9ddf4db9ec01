// Agent wiring, starts and command-line values (see wiring.hpp).
#include "turf/scenarios/wiring.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace turf::scenarios {
namespace {

/// The shipped table for a scenario's camera: the default one for an ideal camera; under camera
/// realism the lighting-robust table shipped beside it (sim_lighting.lut, trained across the
/// lighting range; perception/data/README.md) when it is there.
std::string shippedTableFor(const Scenario& scenario, const std::string& default_lut_path) {
  if (scenario.world.camera.ideal() || default_lut_path.empty()) return default_lut_path;
  std::error_code ec;
  const std::filesystem::path lighting =
      std::filesystem::path(default_lut_path).parent_path() / kLightingTableFile;
  return std::filesystem::is_regular_file(lighting, ec) ? lighting.string() : default_lut_path;
}

}  // namespace

std::string startName(const Scenario& scenario, const std::string& name) {
  return name.empty() ? scenario.default_start : name;
}

hal::Pose2 findStart(const Scenario& scenario, const std::string& name) {
  const std::string start = startName(scenario, name);
  const auto it = scenario.starts.find(start);
  if (it != scenario.starts.end()) return it->second;
  std::string known;
  for (const auto& [n, pose] : scenario.starts) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  throw ConfigError(scenario.source + ": no start named '" + start + "' (known: " + known + ")");
}

Behaviour effectiveBehaviour(const Scenario& scenario, const AgentOverrides& o) {
  const Behaviour b = o.behaviour.value_or(scenario.behaviour);
  if (b == Behaviour::Dribble && !scenario.world.ball.present)
    throw ConfigError(scenario.source + ": behaviour 'dribble' needs a ball, and the scenario " +
                      "has none (add 'ball:' and a 'ball' per start)");
  if (b == Behaviour::Dribble && scenario.match)
    throw ConfigError(scenario.source + ": a match's robots play their roles; behaviour " +
                      "'dribble' is for a task scenario");
  return b;
}

agents::AgentConfig makeAgentConfig(const Scenario& scenario, const hal::Pose2& start,
                                    const AgentOverrides& o, std::uint64_t seed,
                                    std::optional<world::Fidelity> tier) {
  agents::AgentConfig c = scenario.agent;
  c.model = scenario.world.model;
  c.seed = seed;
  if (o.planner && *o.planner != c.planner) {
    c.planner = *o.planner;
    c.planner_params.clear();
  }
  const planning::PlannerEntry& entry = agents::plannerRegistry().require(c.planner, "--planner");
  for (const core::ParamText& t : o.planner_params) c.planner_params.push_back(t);
  entry.check(c.planner_params);
  if (o.vision_enabled) c.vision.enabled = *o.vision_enabled;
  if (o.lut_path) c.vision.lut_path = *o.lut_path;
  if (c.vision.lut_path.empty()) c.vision.lut_path = shippedTableFor(scenario, o.default_lut_path);
  if (c.vision.enabled && c.vision.lut_path.empty())
    throw ConfigError(scenario.source +
                      ": no colour table: set agent.vision.lut, or give --lut, or install turf "
                      "with its data (share/turf/sim_default.lut)");
  c.goal_in_start = start.inverse().apply(scenario.goal_m);
  if (!scenario.match && effectiveBehaviour(scenario, o) == Behaviour::Dribble) {
    c.role = agents::Role::Dribbler;
    c.start_in_field = start;  // the dribbler's field frame is the scenario frame
  }
  if (tier.value_or(scenario.fidelity) == world::Fidelity::Dynamic) {
    c.balance.enabled = true;
    c.fall.enabled = true;
    c.max_forward_m_s = std::min(c.max_forward_m_s, kDynamicMaxForward_m_s);
    c.odometry_scale_x *= kDynamicOdometryScaleX;  // the tier's calibration times the robot's own
    c.odometry_scale_y *= kDynamicOdometryScaleY;
  }
  return c;
}

void forceFidelity(Scenario& scenario, world::Fidelity tier) {
  scenario.fidelity = tier;
  if (scenario.match)
    for (MatchRobot& r : scenario.match->robots) r.fidelity = tier;
}

std::vector<core::ParamText> parseKeyValues(const std::vector<std::string>& items,
                                            const std::string& flag) {
  std::vector<core::ParamText> out;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(flag + ": expected KEY=VALUE, got '" + item + "'");
    const std::string key = item.substr(0, eq);
    out.push_back({key, item.substr(eq + 1), flag, key});
  }
  return out;
}

std::uint64_t parseSeed(const std::string& text, const std::string& origin) {
  std::uint64_t v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto r = std::from_chars(first, last, v);
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || r.ec != std::errc() || r.ptr != last || v > 0x7fff'ffff'ffff'ffffULL)
    throw ConfigError(origin + ": seed '" + text +
                      "' is not an integer in [0, 9223372036854775807]");
  return v;
}

std::vector<std::uint64_t> parseSeedList(const std::string& text, const std::string& origin) {
  constexpr std::size_t kMaxSeeds = 100000;
  std::vector<std::uint64_t> seeds;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const auto dash = part.find('-', 1);
    if (dash == std::string::npos) {
      seeds.push_back(parseSeed(part, origin));
    } else {
      const std::uint64_t a = parseSeed(part.substr(0, dash), origin);
      const std::uint64_t b = parseSeed(part.substr(dash + 1), origin);
      if (b < a) throw ConfigError(origin + ": range '" + part + "' runs backwards");
      if (b - a >= kMaxSeeds)
        throw ConfigError(origin + ": range '" + part + "' has more than " +
                          std::to_string(kMaxSeeds) + " seeds");
      for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
    }
    if (seeds.size() > kMaxSeeds)
      throw ConfigError(origin + ": more than " + std::to_string(kMaxSeeds) + " seeds");
  }
  if (seeds.empty()) throw ConfigError(origin + ": no seeds in '" + text + "' (use e.g. 1-10,20)");
  return seeds;
}

}  // namespace turf::scenarios
