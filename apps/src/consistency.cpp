// Sim-to-real consistency (see header). Outcome statistics: summariseCells() of the experiment
// report (Wilson score interval: E. B. Wilson, "Probable inference...", JASA 22, 1927). Path
// metrics: the trajectory comparison library (scenarios/trajectory_compare.hpp) on the true paths
// the experiment runner stores per episode.
#include "turf/apps/consistency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "turf/core/atomic_file.hpp"
#include "turf/scenarios/trajectory_compare.hpp"
#include "turf/world/world_params.hpp"

namespace turf::apps {
namespace {

namespace fs = std::filesystem;
using scenarios::Scenario;

const world::WalkRealismSpec& realisticWalk() {
  static const world::WalkRealismSpec w = *world::walkRealismPreset("realistic");
  return w;
}

const world::LatencySpec& realisticLatency() {
  static const world::LatencySpec l = *world::latencyPreset("realistic");
  return l;
}

/// On: the scenario's own value when it sets one, else the realistic preset's. Off: zero.
template <class T>
void toggle(T& value, const T& realistic, bool on) {
  value = on ? (value > T{} ? value : realistic) : T{};
}

}  // namespace

const std::vector<RealismSwitch>& realismSwitches() {
  // THE switch table: name, what it is, how it is turned on or off (one entry per switch).
  static const std::vector<RealismSwitch> table = {
      {"foot_error", "feet land off (length, width, turn) + per-episode step scale",
       [](Scenario& s, bool on) {
         world::WalkRealismSpec& w = s.world.walk_realism;
         const world::WalkRealismSpec& r = realisticWalk();
         toggle(w.foot_length_std_m, r.foot_length_std_m, on);
         toggle(w.foot_width_std_m, r.foot_width_std_m, on);
         toggle(w.foot_turn_std_rad, r.foot_turn_std_rad, on);
         toggle(w.step_scale_std, r.step_scale_std, on);
       }},
      {"turn_slip", "turns in place slip on the carpet",
       [](Scenario& s, bool on) {
         toggle(s.world.walk_realism.turn_slip, realisticWalk().turn_slip, on);
         toggle(s.world.walk_realism.turn_slip_std, realisticWalk().turn_slip_std, on);
       }},
      {"camera_latency", "camera frames arrive late",
       [](Scenario& s, bool on) {
         toggle(s.world.latency.camera_ticks, realisticLatency().camera_ticks, on);
       }},
      {"servo_delay", "servo commands take effect late",
       [](Scenario& s, bool on) {
         toggle(s.world.latency.servo_delay_s, realisticLatency().servo_delay_s, on);
       }},
      {"shading", "three lights: posts and robots show gradients",
       [](Scenario& s, bool on) { s.world.camera.shading = on; }},
      {"camera_noise", "sensor noise",
       [](Scenario& s, bool on) {
         toggle(s.world.camera.noise_std, world::realisticCamera().noise_std, on);
       }},
      {"exposure", "per-episode exposure and white-balance errors, auto-exposure wander",
       [](Scenario& s, bool on) {
         world::CameraRealismSpec& c = s.world.camera;
         const world::CameraRealismSpec r = world::realisticCamera();
         toggle(c.exposure_std, r.exposure_std, on);
         toggle(c.white_balance_std, r.white_balance_std, on);
         toggle(c.exposure_drift_std, r.exposure_drift_std, on);
       }},
      {"lens", "radial lens distortion (undistorted by perception) and vignetting",
       [](Scenario& s, bool on) {
         world::CameraRealismSpec& c = s.world.camera;
         const world::CameraRealismSpec r = world::realisticCamera();
         toggle(c.distortion_k1, r.distortion_k1, on);
         toggle(c.distortion_k2, r.distortion_k2, on);
         toggle(c.vignetting, r.vignetting, on);
       }},
      {"motion_blur", "the image smears while the camera turns",
       [](Scenario& s, bool on) {
         toggle(s.world.camera.motion_blur_exposure_s,
                world::realisticCamera().motion_blur_exposure_s, on);
       }},
  };
  return table;
}

namespace {

/// Every switch set to `on`, then the one named `only` (if any) on.
std::function<void(Scenario&)> conditionAdjust(bool all_on, const std::string& only) {
  return [all_on, only](Scenario& s) {
    for (const RealismSwitch& sw : realismSwitches()) sw.set(s, all_on || sw.name == only);
  };
}

/// The realism settings a condition leaves in `scenario`, as "key=value ..." (part of the plan's
/// fingerprint, so changed presets do not resume into old results).
std::string realismText(const Scenario& scenario) {
  std::string out;
  const auto& w = world::walkRealismParamSchema();
  for (const std::string& k : w.keys())
    out += " " + k + "=" + w.get(scenario.world.walk_realism, k);
  const auto& l = world::latencyParamSchema();
  for (const std::string& k : l.keys()) out += " " + k + "=" + l.get(scenario.world.latency, k);
  const auto& c = world::cameraRealismParamSchema();
  for (const std::string& k : c.keys()) out += " " + k + "=" + c.get(scenario.world.camera, k);
  return out;
}

ExperimentArm conditionArm(const std::string& name, const std::string& planner,
                           std::function<void(Scenario&)> adjust, bool via_bus,
                           const Scenario& scenario) {
  Scenario adjusted = scenario;
  adjust(adjusted);
  ExperimentArm a;
  a.name = name;
  a.planner = planner;
  a.condition = name + realismText(adjusted);
  a.adjust = std::move(adjust);
  a.via_bus = via_bus;
  return a;
}

using Path = std::vector<scenarios::PlanarPoint>;

double median(const std::vector<double>& v) {
  return bootstrapMedian(v, kBootstrapSeed).median;  // the experiment report's median
}

PathAgreement agreement(const std::vector<std::pair<Path, Path>>& pairs) {
  PathAgreement a;
  std::vector<double> dtw, frechet, hausdorff, final_error;
  for (const auto& [ideal, other] : pairs) {
    if (ideal.empty() || other.empty()) continue;
    ++a.pairs;
    dtw.push_back(scenarios::dtwDistance(ideal, other).meanM());
    frechet.push_back(scenarios::discreteFrechetDistance(ideal, other));
    hausdorff.push_back(scenarios::hausdorffDistance(ideal, other));
    final_error.push_back(
        std::hypot(ideal.back().x_m - other.back().x_m, ideal.back().y_m - other.back().y_m));
  }
  a.dtw_mean_m = median(dtw);
  a.frechet_m = median(frechet);
  a.hausdorff_m = median(hausdorff);
  a.final_error_m = median(final_error);
  return a;
}

std::string num(double v, const char* f = "%.3f") {
  if (std::isnan(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

nlohmann::json orNull(double v) {
  return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

int outcome(const GroupSummary& g, const std::string& name) {
  const auto it = g.outcomes.find(name);
  return it == g.outcomes.end() ? 0 : it->second;
}

double rate(const GroupSummary& g) {
  return g.episodes ? static_cast<double>(g.reached) / g.episodes : NAN;
}

std::string rateText(const GroupSummary& g) {
  return std::to_string(g.reached) + "/" + std::to_string(g.episodes) + " [" +
         num(g.reach_low, "%.2f") + ", " + num(g.reach_high, "%.2f") + "]";
}

const ConsistencyRow* find(const std::vector<ConsistencyRow>& rows, const std::string& condition,
                           const std::string& start) {
  for (const ConsistencyRow& r : rows)
    if (r.outcomes.arm == condition && r.outcomes.start == start) return &r;
  return nullptr;
}

/// The one-sentence answer for a start.
std::string verdict(const std::vector<ConsistencyRow>& rows, const std::string& start) {
  const ConsistencyRow* ideal = find(rows, kIdealCondition, start);
  const ConsistencyRow* all = find(rows, kAllOnCondition, start);
  if (!ideal || !all) return "No answer: the ideal or the all-on condition is missing.";
  std::vector<std::string> outside;
  for (const ConsistencyRow& r : rows)
    if (r.outcomes.start == start && !r.within_ideal) outside.push_back(r.outcomes.arm);
  std::string s = all->within_ideal ? "Holds" : "Does not hold";
  s += ": with every realism switch on the robot reached the goal " +
       std::to_string(all->outcomes.reached) + "/" + std::to_string(all->outcomes.episodes) +
       " times, " + (all->within_ideal ? "inside" : "outside") +
       " the ideal's Wilson 95% interval [" + num(ideal->outcomes.reach_low, "%.2f") + ", " +
       num(ideal->outcomes.reach_high, "%.2f") + "] (ideal " +
       std::to_string(ideal->outcomes.reached) + "/" + std::to_string(ideal->outcomes.episodes) +
       "), its true paths a median " + num(all->paths.dtw_mean_m, "%.2f") +
       " m (DTW mean) from the ideal ones";
  if (outside.empty()) return s + "; every condition stays inside.";
  s += "; outside: ";
  for (std::size_t i = 0; i < outside.size(); ++i) s += (i ? ", " : "") + outside[i];
  return s + ".";
}

}  // namespace

ExperimentPlan consistencyPlan(const Scenario& scenario, const std::string& text,
                               const ConsistencySpec& spec) {
  ExperimentPlan plan;
  PlanScenario ps;
  ps.scenario = scenario;
  ps.text = text;
  ps.label = scenario.name;
  plan.name = "consistency_" + scenario.name;
  plan.scenarios.push_back(std::move(ps));
  plan.arms.push_back(
      conditionArm(kIdealCondition, spec.planner, conditionAdjust(false, ""), false, scenario));
  for (const RealismSwitch& sw : realismSwitches())
    plan.arms.push_back(
        conditionArm(sw.name, spec.planner, conditionAdjust(false, sw.name), false, scenario));
  plan.arms.push_back(
      conditionArm(kAllOnCondition, spec.planner, conditionAdjust(true, ""), false, scenario));
  plan.arms.push_back(
      conditionArm(kViaBusCondition, spec.planner, conditionAdjust(false, ""), true, scenario));
  plan.starts = spec.starts;
  plan.seeds = spec.seeds;
  plan.duration_s = spec.duration_s;
  plan.default_lut_path = spec.default_lut_path;
  checkPlan(plan);
  return plan;
}

std::vector<ConsistencyRow> consistencyRows(const ExperimentPlan& plan,
                                            const std::vector<EpisodeRow>& rows,
                                            const fs::path& dir) {
  std::map<std::tuple<std::string, std::string, std::uint64_t>, const EpisodeRow*> by_key;
  for (const EpisodeRow& r : rows) by_key[{r.arm, r.start, r.seed}] = &r;
  std::vector<ConsistencyRow> out;
  for (const GroupSummary& g : summariseCells(plan, rows)) {
    ConsistencyRow row;
    row.outcomes = g;
    std::vector<std::pair<Path, Path>> pairs;
    for (const std::uint64_t seed : plan.seeds) {
      const auto ideal = by_key.find({kIdealCondition, g.start, seed});
      const auto other = by_key.find({g.arm, g.start, seed});
      if (ideal == by_key.end() || other == by_key.end()) continue;
      pairs.emplace_back(readEpisodePath(episodePathFile(dir, *ideal->second)),
                         readEpisodePath(episodePathFile(dir, *other->second)));
    }
    row.paths = agreement(pairs);
    out.push_back(std::move(row));
  }
  for (ConsistencyRow& r : out) {
    const ConsistencyRow* ideal = find(out, kIdealCondition, r.outcomes.start);
    const double p = rate(r.outcomes);
    r.within_ideal = ideal && !std::isnan(p) && p >= ideal->outcomes.reach_low - 1e-12 &&
                     p <= ideal->outcomes.reach_high + 1e-12;
  }
  return out;
}

std::string consistencyMarkdown(const ExperimentPlan& plan,
                                const std::vector<ConsistencyRow>& rows) {
  std::ostringstream os;
  const std::string planner = plan.arms.empty() ? "" : plan.arms.front().planner;
  os << "# Sim-to-real consistency: " << plan.scenarios.front().label << ", planner " << planner
     << ", " << plan.seeds.size() << " seeds\n\n";
  os << "Conditions: `ideal` (every realism switch off)";
  for (const RealismSwitch& sw : realismSwitches())
    os << ", `" << sw.name << "` (" << sw.what << ")";
  os << ", `all_on` (every switch), `via_bus` (ideal, servos through the emulated Dynamixel bus "
        "on a pty). Reach rates with Wilson 95% intervals; path metrics are medians over seeds of "
        "each episode's true path against the ideal episode of the same seed, m.\n";
  std::vector<std::string> starts;
  for (const ConsistencyRow& r : rows)
    if (std::find(starts.begin(), starts.end(), r.outcomes.start) == starts.end())
      starts.push_back(r.outcomes.start);
  for (const std::string& start : starts) {
    os << "\n## Start `" << start << "`\n\n" << verdict(rows, start) << "\n\n";
    os << "| condition | n | reached | collision | stuck | timeout | other | reach rate (Wilson "
          "95%) | within ideal | DTW mean | Frechet | Hausdorff | final error |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ConsistencyRow& r : rows) {
      if (r.outcomes.start != start) continue;
      const GroupSummary& g = r.outcomes;
      const int known = outcome(g, "reached") + outcome(g, "collision") + outcome(g, "stuck") +
                        outcome(g, "timeout");
      os << "| " << g.arm << " | " << g.episodes << " | " << g.reached << " | "
         << outcome(g, "collision") << " | " << outcome(g, "stuck") << " | "
         << outcome(g, "timeout") << " | " << g.episodes - known << " | " << rateText(g) << " | "
         << (r.within_ideal ? "yes" : "**no**") << " | " << num(r.paths.dtw_mean_m) << " | "
         << num(r.paths.frechet_m) << " | " << num(r.paths.hausdorff_m) << " | "
         << num(r.paths.final_error_m) << " |\n";
    }
    os << "\nFigure: `paths_" << plan.scenarios.front().label << "_" << start
       << ".png` (true paths, ideal vs all_on).\n";
  }
  return os.str();
}

std::string consistencyJson(const ExperimentPlan& plan, const std::vector<ConsistencyRow>& rows) {
  nlohmann::json j;
  j["scenario"] = plan.scenarios.front().label;
  j["planner"] = plan.arms.empty() ? "" : plan.arms.front().planner;
  j["seeds"] = plan.seeds;
  j["fingerprint"] = planFingerprint(plan);
  nlohmann::json list = nlohmann::json::array();
  for (const ConsistencyRow& r : rows) {
    const GroupSummary& g = r.outcomes;
    nlohmann::json c;
    c["condition"] = g.arm;
    c["start"] = g.start;
    c["episodes"] = g.episodes;
    c["outcomes"] = g.outcomes;
    c["reach_rate"] = orNull(rate(g));
    c["reach_rate_wilson95"] = {g.reach_low, g.reach_high};
    c["within_ideal_interval"] = r.within_ideal;
    c["path_pairs"] = r.paths.pairs;
    c["median_dtw_mean_m"] = orNull(r.paths.dtw_mean_m);
    c["median_frechet_m"] = orNull(r.paths.frechet_m);
    c["median_hausdorff_m"] = orNull(r.paths.hausdorff_m);
    c["median_final_error_m"] = orNull(r.paths.final_error_m);
    list.push_back(c);
  }
  j["rows"] = list;
  nlohmann::json verdicts;
  for (const ConsistencyRow& r : rows)
    if (r.outcomes.arm == kIdealCondition)
      verdicts[r.outcomes.start] = verdict(rows, r.outcomes.start);
  j["verdicts"] = verdicts;
  return j.dump(2) + "\n";
}

void writeConsistencyReports(const ExperimentPlan& plan, const RunReport& report,
                             const fs::path& dir) {
  const std::vector<ConsistencyRow> rows = consistencyRows(plan, report.rows, dir);
  core::writeFileAtomically(dir / "consistency.md", consistencyMarkdown(plan, rows));
  core::writeFileAtomically(dir / "consistency.json", consistencyJson(plan, rows));
  // one overlay per start: the true paths of the ideal and the all-on condition, first seeds
  constexpr std::size_t kPlottedSeeds = 5;
  ExperimentPlan two = plan;
  two.arms.clear();
  for (const ExperimentArm& a : plan.arms)
    if (a.name == kIdealCondition || a.name == kAllOnCondition) two.arms.push_back(a);
  const std::size_t shown = std::min(kPlottedSeeds, plan.seeds.size());
  two.name = "ideal vs all_on, " + std::to_string(shown) + " seeds";
  std::vector<EpisodeRow> plotted;
  for (const EpisodeRow& r : report.rows) {
    const bool first = std::find(plan.seeds.begin(), plan.seeds.begin() + shown, r.seed) !=
                       plan.seeds.begin() + shown;
    if (first && (r.arm == kIdealCondition || r.arm == kAllOnCondition)) plotted.push_back(r);
  }
  for (const std::string& start : planStarts(plan, 0)) writePathsPlot(two, 0, start, plotted, dir);
}

}  // namespace turf::apps
