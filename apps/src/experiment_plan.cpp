// Experiment plans (see header). Fingerprint: 64-bit FNV-1a (Fowler, Noll, Vo), offset basis
// 14695981039346656037, prime 1099511628211.
#include "turf/apps/experiment_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "turf/scenarios/wiring.hpp"
#include "turf/scenarios/yaml_reader.hpp"

namespace turf::apps {
namespace {

using scenarios::ConfigError;
using scenarios::Reader;

constexpr std::size_t kMaxExperimentBytes = 256 << 10;
constexpr std::size_t kMaxArms = 64;
constexpr std::size_t kMaxPlanScenarios = 1000;

/// Reads a scenario file's bytes (size-limited) so they can enter the fingerprint.
std::string readScenarioText(const std::string& path, const std::string& origin) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(origin + ": scenario file '" + path + "' not found");
  if (std::filesystem::file_size(path, ec) > scenarios::kMaxScenarioBytes)
    throw ConfigError(origin + ": scenario file '" + path + "' is larger than 256 KiB");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw ConfigError(origin + ": cannot read scenario file '" + path + "'");
  return ss.str();
}

bool validName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

/// Refuses the first key not in `known` before anything else is read, so a misspelt key is
/// reported as such rather than as the missing key it was meant to be.
void refuseUnknown(const Reader& r, const std::set<std::string>& known) {
  for (const auto& kv : r.node()) {
    const std::string k = kv.first.Scalar();
    if (known.count(k)) continue;
    std::string list;
    for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError(r.where(kv.first) + ": unknown key '" + r.pathOf(k) + "' (known: " + list +
                      ")");
  }
}

/// SplitMix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA
/// 2014): a portable stream, mapped to doubles by hand (std distributions differ by library).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
};

/// What a `layouts:` entry asks for.
struct LayoutSpec {
  std::string base;        // scenario file giving goal, starts, field, goalposts, agent
  int count = 10;          // layouts
  std::uint64_t seed = 1;  // generator seed
  int posts = 10;          // obstacle posts per layout
  double radius_lo_m = 0.1, radius_hi_m = 0.1;  // post radius range
  double min_gap_m = 0.3;   // surface-to-surface gap between posts (and goalposts)
  double keep_out_m = 0.5;  // no post centre this close to a start or the goal
  double x_lo_m = 0.5, x_hi_m = 2.5, y_lo_m = -1.5, y_hi_m = 1.5;  // region of post centres
  double robot_radius_m = 0.15;                                    // inflation of the path check
  bool path_check = true;  // every start must reach the goal on a 0.05 m grid
};

/// True when a path of 8-connected 0.05 m cells, each at least robot_radius_m clear of every
/// post, joins `from` to `to` (breadth-first search over the box around posts, starts and goal).
bool pathExists(const std::vector<world::PostSpec>& posts, const Eigen::Vector2d& from,
                const Eigen::Vector2d& to, double robot_radius_m) {
  constexpr double cell = 0.05;
  double x0 = std::min(from.x(), to.x()) - 1.0, x1 = std::max(from.x(), to.x()) + 1.0;
  double y0 = std::min(from.y(), to.y()) - 1.0, y1 = std::max(from.y(), to.y()) + 1.0;
  for (const auto& p : posts) {
    x0 = std::min(x0, p.position_m.x() - 1.0);
    x1 = std::max(x1, p.position_m.x() + 1.0);
    y0 = std::min(y0, p.position_m.y() - 1.0);
    y1 = std::max(y1, p.position_m.y() + 1.0);
  }
  const int nx = static_cast<int>(std::ceil((x1 - x0) / cell)) + 1;
  const int ny = static_cast<int>(std::ceil((y1 - y0) / cell)) + 1;
  const auto free = [&](int i, int j) {
    const Eigen::Vector2d c(x0 + i * cell, y0 + j * cell);
    for (const auto& p : posts)
      if ((c - p.position_m).norm() < p.radius_m + robot_radius_m) return false;
    return true;
  };
  const auto cellOf = [&](const Eigen::Vector2d& q) {
    return std::make_pair(static_cast<int>(std::lround((q.x() - x0) / cell)),
                          static_cast<int>(std::lround((q.y() - y0) / cell)));
  };
  const auto [si, sj] = cellOf(from);
  const auto [gi, gj] = cellOf(to);
  std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
  std::vector<std::pair<int, int>> queue{{si, sj}};
  seen[static_cast<std::size_t>(sj) * nx + si] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto [i, j] = queue[q];
    if (std::abs(i - gi) <= 1 && std::abs(j - gj) <= 1) return true;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
        char& s = seen[static_cast<std::size_t>(b) * nx + a];
        if (s || !free(a, b)) continue;
        s = 1;
        queue.emplace_back(a, b);
      }
    }
  }
  return false;
}

LayoutSpec readLayoutSpec(Reader& r) {
  refuseUnknown(r, {"base", "count", "seed", "posts", "radius_m", "min_gap_m", "keep_out_m",
                    "region_x_m", "region_y_m", "robot_radius_m", "path_check"});
  LayoutSpec l;
  l.base = r.required<std::string>("base");
  l.count = r.optional<int>("count", l.count);
  if (l.count < 1 || l.count > 1000) r.fail("must be 1..1000", "count");
  if (r.has("seed")) {
    const YAML::Node n = r.take("seed");
    l.seed = scenarios::parseSeed(n.IsScalar() ? n.Scalar() : "?", r.where(n));
  }
  l.posts = r.optional<int>("posts", l.posts);
  if (l.posts < 0 || l.posts > 200) r.fail("must be 0..200", "posts");
  if (r.has("radius_m")) {
    const auto v = r.numbers("radius_m", 2);
    l.radius_lo_m = v[0];
    l.radius_hi_m = v[1];
    if (!(l.radius_lo_m >= 0.02 && l.radius_hi_m <= 1.0 && l.radius_lo_m <= l.radius_hi_m))
      r.fail("must be [lo, hi] with 0.02 <= lo <= hi <= 1.0", "radius_m");
  }
  l.min_gap_m = r.inRange("min_gap_m", r.optional<double>("min_gap_m", l.min_gap_m), 0.0, 5.0);
  l.keep_out_m = r.inRange("keep_out_m", r.optional<double>("keep_out_m", l.keep_out_m), 0.0, 5.0);
  if (r.has("region_x_m")) {
    const auto v = r.numbers("region_x_m", 2);
    l.x_lo_m = v[0];
    l.x_hi_m = v[1];
    if (!(l.x_lo_m < l.x_hi_m)) r.fail("must be [lo, hi] with lo < hi", "region_x_m");
  }
  if (r.has("region_y_m")) {
    const auto v = r.numbers("region_y_m", 2);
    l.y_lo_m = v[0];
    l.y_hi_m = v[1];
    if (!(l.y_lo_m < l.y_hi_m)) r.fail("must be [lo, hi] with lo < hi", "region_y_m");
  }
  l.robot_radius_m =
      r.inRange("robot_radius_m", r.optional<double>("robot_radius_m", l.robot_radius_m), 0.0, 1.0);
  l.path_check = r.optional<bool>("path_check", l.path_check);
  r.finish();
  return l;
}

/// The layouts of a spec: the base scenario with its obstacle posts replaced by `posts` random
/// ones (goalposts kept), each layout drawn again (up to 200 times) until it keeps the gaps and
/// the keep-out and, with path_check, every start reaches the goal.
std::vector<PlanScenario> generateLayouts(const LayoutSpec& l, const std::string& base_file,
                                          const std::string& base_text,
                                          const scenarios::Scenario& base,
                                          const std::string& origin) {
  world::PostSpec templ;
  std::vector<world::PostSpec> keep;
  bool have_templ = false;
  for (const auto& p : base.world.posts) {
    if (p.is_goalpost) {
      keep.push_back(p);
    } else if (!have_templ) {
      templ = p;
      have_templ = true;
    }
  }
  std::vector<PlanScenario> out;
  SplitMix64 rng{l.seed};
  for (int k = 0; k < l.count; ++k) {
    bool ok = false;
    std::vector<world::PostSpec> posts;
    for (int attempt = 0; attempt < 200 && !ok; ++attempt) {
      posts = keep;
      for (int n = 0, tries = 0; n < l.posts && tries < 2000; ++tries) {
        world::PostSpec p = templ;
        p.is_goalpost = false;
        p.radius_m = l.radius_lo_m == l.radius_hi_m ? l.radius_lo_m
                                                    : rng.uniform(l.radius_lo_m, l.radius_hi_m);
        p.position_m = {rng.uniform(l.x_lo_m, l.x_hi_m), rng.uniform(l.y_lo_m, l.y_hi_m)};
        bool fits = scenarios::onCarpet(base.world.field, p.position_m) &&
                    (p.position_m - base.goal_m).norm() >= l.keep_out_m;
        for (const auto& [name, st] : base.starts)
          fits = fits && (p.position_m - st.position()).norm() >= l.keep_out_m;
        for (const auto& q : posts)
          fits =
              fits && (p.position_m - q.position_m).norm() - p.radius_m - q.radius_m >= l.min_gap_m;
        if (!fits) continue;
        posts.push_back(p);
        ++n;
      }
      if (static_cast<int>(posts.size() - keep.size()) < l.posts) continue;
      ok = true;
      if (l.path_check)
        for (const auto& [name, st] : base.starts)
          ok = ok && pathExists(posts, st.position(), base.goal_m, l.robot_radius_m);
    }
    if (!ok)
      throw ConfigError(origin + ": layout " + std::to_string(k) +
                        " could not be drawn within 200 attempts (fewer posts, a smaller gap or "
                        "keep-out, or a larger region)");
    PlanScenario ps;
    ps.scenario = base;
    ps.scenario.world.posts = posts;
    char label[32];
    std::snprintf(label, sizeof label, "_L%03d", k);
    ps.label = base.name + label;
    ps.layout = k;
    ps.scenario.name = ps.label;
    std::ostringstream text;
    text << base_text << (base_text.empty() || base_text.back() == '\n' ? "" : "\n")
         << "# generated layout " << k << " of " << base_file << " (seed " << l.seed
         << "): obstacle posts replaced by\n";
    for (const auto& p : posts) {
      if (p.is_goalpost) continue;
      char line[96];
      std::snprintf(line, sizeof line, "#   {at: [%.4f, %.4f], radius_m: %.4f}\n", p.position_m.x(),
                    p.position_m.y(), p.radius_m);
      text << line;
    }
    ps.text = text.str();
    out.push_back(std::move(ps));
  }
  return out;
}

}  // namespace

bool isExperimentFile(const std::string& path) {
  try {
    const YAML::Node root = scenarios::loadYamlFile(path, kMaxExperimentBytes);
    return root.IsMap() && root["arms"].IsDefined();
  } catch (...) {
    return false;
  }
}

ExperimentPlan loadExperimentPlan(const std::string& path, const std::string& default_lut_path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path + ": experiment file not found");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseExperimentPlan(ss.str(), path, default_lut_path);
}

ExperimentPlan parseExperimentPlan(const std::string& text, const std::string& name,
                                   const std::string& default_lut_path) {
  const YAML::Node root = scenarios::loadYamlText(text, name, kMaxExperimentBytes);
  Reader top(root, name, "");
  refuseUnknown(top, {"name", "description", "scenarios", "starts", "seeds", "duration_s",
                      "fidelity", "arms"});
  ExperimentPlan plan;
  plan.source = name;
  plan.default_lut_path = default_lut_path;
  plan.name = top.optional<std::string>("name", std::filesystem::path(name).stem().string());
  if (!validName(plan.name))
    top.fail("'name' must be 1-64 letters, digits, '_', '-' or '.'", "name");
  top.optional<std::string>("description", "");

  // fidelity and duration first: they change how scenarios are read and checked
  if (top.has("fidelity")) {
    const std::string f = top.required<std::string>("fidelity");
    if (!scenarios::parseFidelity(f))
      top.fail("unknown fidelity '" + f + "' (known: kinematic, dynamic)", "fidelity");
    plan.fidelity = f;
  }
  if (top.has("duration_s")) {
    const YAML::Node n = top.take("duration_s");
    scenarios::EpisodeLimits limits;
    scenarios::episodeParamSchema().set(
        limits,
        {"duration_s", n.IsScalar() ? n.Scalar() : std::string("?"), top.where(n), "duration_s"});
    plan.duration_s = limits.duration_s;
  }

  const std::filesystem::path base = std::filesystem::path(name).parent_path();
  const std::vector<YAML::Node> scen = top.sequence("scenarios");
  if (scen.empty())
    top.fail("needs at least one entry in 'scenarios' (scenario files)", "scenarios");
  if (scen.size() > kMaxPlanScenarios) top.fail("more than 1000 scenarios", "scenarios");
  std::set<std::string> labels;
  const auto add = [&](PlanScenario ps, const YAML::Node& n) {
    if (plan.fidelity)
      scenarios::forceFidelity(ps.scenario, *scenarios::parseFidelity(*plan.fidelity));
    if (!labels.insert(ps.label).second)
      throw ConfigError(top.where(n) + ": two scenarios share the name '" + ps.label + "'");
    plan.scenarios.push_back(std::move(ps));
  };
  for (std::size_t i = 0; i < scen.size(); ++i) {
    const YAML::Node& n = scen[i];
    if (n.IsMap()) {
      Reader entry(n, name, "scenarios[" + std::to_string(i) + "]");
      refuseUnknown(entry, {"layouts"});
      Reader lr = entry.child("layouts");
      const LayoutSpec spec = readLayoutSpec(lr);
      const std::string file = (base / spec.base).lexically_normal().string();
      const std::string base_text = readScenarioText(file, lr.whereOf("base"));
      const scenarios::Scenario sc = scenarios::parseScenario(base_text, file);
      for (PlanScenario& ps : generateLayouts(spec, file, base_text, sc, lr.where(lr.node())))
        add(std::move(ps), n);
      if (plan.scenarios.size() > kMaxPlanScenarios)
        top.fail("more than 1000 scenarios", "scenarios");
      continue;
    }
    if (!n.IsScalar())
      throw ConfigError(top.where(n) +
                        ": 'scenarios' entries must be file names or {layouts: ...}");
    const std::string file = (base / n.Scalar()).lexically_normal().string();
    PlanScenario ps;
    ps.text = readScenarioText(file, top.where(n));
    ps.scenario = scenarios::parseScenario(ps.text, file);
    ps.label = ps.scenario.name;
    add(std::move(ps), n);
  }

  for (const YAML::Node& n : top.sequence("starts")) {
    if (!n.IsScalar()) throw ConfigError(top.where(n) + ": 'starts' entries must be start names");
    plan.starts.push_back(n.Scalar());
  }

  if (!top.has("seeds")) top.fail("needs 'seeds' (e.g. \"1-50\" or a list)", "seeds");
  {
    const YAML::Node n = top.take("seeds");
    if (n.IsScalar()) {
      plan.seeds = scenarios::parseSeedList(n.Scalar(), top.where(n) + ": 'seeds'");
    } else if (n.IsSequence()) {
      for (const YAML::Node& s : n) {
        if (!s.IsScalar()) throw ConfigError(top.where(s) + ": 'seeds' entries must be integers");
        plan.seeds.push_back(scenarios::parseSeed(s.Scalar(), top.where(s) + ": 'seeds'"));
      }
      if (plan.seeds.empty()) top.fail("'seeds' is empty", "seeds");
    } else {
      top.fail("'seeds' must be a seed list such as \"1-50\" or a list of integers", "seeds");
    }
    std::set<std::uint64_t> unique(plan.seeds.begin(), plan.seeds.end());
    if (unique.size() != plan.seeds.size()) top.fail("'seeds' lists a seed twice", "seeds");
  }

  const std::vector<YAML::Node> arms = top.sequence("arms");
  if (arms.empty()) top.fail("needs at least one arm", "arms");
  if (arms.size() > kMaxArms) top.fail("more than 64 arms", "arms");
  std::set<std::string> arm_names;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    Reader a(arms[i], name, "arms[" + std::to_string(i) + "]");
    refuseUnknown(a, {"name", "planner", "planner_params", "behaviour"});
    ExperimentArm arm;
    arm.planner = a.required<std::string>("planner");
    arm.name = a.optional<std::string>("name", arm.planner);
    if (!validName(arm.name))
      a.fail("arm names must be 1-64 letters, digits, '_', '-' or '.'", "name");
    if (!arm_names.insert(arm.name).second) a.fail("duplicate arm name '" + arm.name + "'", "name");
    if (a.has("planner_params")) {
      Reader p = a.child("planner_params");
      arm.planner_params = scenarios::paramTexts(p);
      for (const std::string& k : p.keys()) p.accept(k);
    }
    if (a.has("behaviour")) {
      const std::string b = a.required<std::string>("behaviour");
      arm.behaviour = scenarios::parseBehaviour(b);
      if (!arm.behaviour)
        a.fail("unknown behaviour '" + b + "' (known: navigate, dribble)", "behaviour");
    }
    a.finish();
    plan.arms.push_back(std::move(arm));
  }
  top.finish();
  checkPlan(plan);
  return plan;
}

void checkPlan(const ExperimentPlan& plan) {
  if (plan.arms.empty()) throw ConfigError("experiment: no arms");
  if (plan.scenarios.empty()) throw ConfigError("experiment: no scenarios");
  if (plan.seeds.empty()) throw ConfigError("experiment: no seeds");
  for (const PlanScenario& ps : plan.scenarios) {
    for (const std::string& st : plan.starts) scenarios::findStart(ps.scenario, st);
    for (const ExperimentArm& arm : plan.arms) {
      scenarios::AgentOverrides o;
      o.planner = arm.planner;
      o.planner_params = arm.planner_params;
      o.behaviour = arm.behaviour;
      o.default_lut_path = plan.default_lut_path;
      try {
        scenarios::makeAgentConfig(ps.scenario, ps.scenario.starts.begin()->second, o, 1);
      } catch (const ConfigError& e) {
        throw ConfigError("arm '" + arm.name + "' on scenario '" + ps.label + "': " + e.what());
      }
    }
  }
}

std::vector<std::string> planStarts(const ExperimentPlan& plan, std::size_t s) {
  if (!plan.starts.empty()) return plan.starts;
  std::vector<std::string> out;
  for (const auto& [n, pose] : plan.scenarios.at(s).scenario.starts) out.push_back(n);
  return out;
}

std::vector<PlannedEpisode> planEpisodes(const ExperimentPlan& plan) {
  std::vector<PlannedEpisode> out;
  for (std::size_t a = 0; a < plan.arms.size(); ++a) {
    for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
      for (const std::string& st : planStarts(plan, s)) {
        for (const std::uint64_t seed : plan.seeds) {
          PlannedEpisode e;
          e.index = out.size();
          e.arm = a;
          e.scenario = s;
          e.start = st;
          e.seed = seed;
          out.push_back(std::move(e));
        }
      }
    }
  }
  return out;
}

std::string resolvedPlanText(const ExperimentPlan& plan) {
  std::ostringstream os;
  os << "turf experiment plan v1\n";
  os << "name " << plan.name << "\n";
  for (const ExperimentArm& a : plan.arms) {
    os << "arm " << a.name << " planner " << a.planner;
    if (a.behaviour) os << " behaviour " << scenarios::toString(*a.behaviour);
    if (!a.condition.empty()) os << " condition " << a.condition;
    if (a.via_bus) os << " via_bus";
    os << "\n";
    for (const core::ParamText& p : a.planner_params)
      os << "  param " << p.key << " = " << p.value << "\n";
  }
  os << "starts";
  for (const std::string& s : plan.starts) os << " " << s;
  os << "\nseeds";
  for (const std::uint64_t s : plan.seeds) os << " " << s;
  char d[64];
  std::snprintf(d, sizeof d, "%.17g", plan.duration_s.value_or(-1.0));
  os << "\nduration_s " << (plan.duration_s ? d : "scenario") << "\n";
  os << "fidelity " << plan.fidelity.value_or("scenario") << "\n";
  for (const PlanScenario& ps : plan.scenarios) {
    os << "scenario " << ps.label << " bytes " << ps.text.size() << "\n" << ps.text;
    if (!ps.text.empty() && ps.text.back() != '\n') os << "\n";
  }
  return os.str();
}

std::string planFingerprint(const ExperimentPlan& plan) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : resolvedPlanText(plan)) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace turf::apps
