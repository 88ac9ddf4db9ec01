// Shared flag handling of the `turf` subcommands (see cli_util.hpp).
#include "cli_util.hpp"

#include <fstream>
#include <sstream>

namespace turf::cli {

std::string scenarioArgText(const std::string& path) {
  if (path.empty()) return scenarios::defaultScenarioText();
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

scenarios::Scenario loadScenarioArg(const std::string& path) {
  return path.empty() ? scenarios::defaultScenario() : scenarios::loadScenario(path);
}

double numberFlag(const std::string& text, const std::string& flag, double min, double max,
                  const std::string& unit) {
  double v = 0.0;
  if (!core::parse::real(text, v))
    throw core::ConfigError(flag + ": expected a finite number, got '" + text + "'");
  if (!(v >= min && v <= max))
    throw core::ConfigError(flag + ": " + text + " is out of range [" + core::formatNumber(min) +
                            ", " + core::formatNumber(max) + "]" +
                            (unit.empty() ? "" : " " + unit));
  return v;
}

double durationFlag(const std::string& text) {
  scenarios::EpisodeLimits limits;
  scenarios::episodeParamSchema().set(limits, {"duration_s", text, "--duration", ""});
  return limits.duration_s;
}

scenarios::AgentOverrides agentOverrides(const std::string& planner,
                                         const std::vector<std::string>& planner_params,
                                         const std::string& lut) {
  scenarios::AgentOverrides o;
  if (!planner.empty()) o.planner = planner;
  o.planner_params = scenarios::parseKeyValues(planner_params, "--planner-param");
  if (!lut.empty()) o.lut_path = lut;
  o.default_lut_path = apps::defaultLutPath();
  return o;
}

void applyBehaviourFlag(const scenarios::Scenario& scenario, const std::string& text,
                        scenarios::AgentOverrides& overrides) {
  if (text.empty()) return;
  overrides.behaviour = scenarios::parseBehaviour(text);
  if (!overrides.behaviour)
    throw core::ConfigError("--behaviour: unknown behaviour '" + text +
                            "' (known: navigate, dribble)");
  scenarios::effectiveBehaviour(scenario, overrides);
}

void applyFidelityFlag(scenarios::Scenario& scenario, const std::string& text) {
  if (text.empty()) return;
  const std::optional<world::Fidelity> tier = scenarios::parseFidelity(text);
  if (!tier)
    throw core::ConfigError("--fidelity: unknown tier '" + text + "' (known: kinematic, dynamic)");
  scenarios::forceFidelity(scenario, *tier);
}

void applyCameraFlag(scenarios::Scenario& scenario, const std::string& text) {
  if (text.empty()) return;
  const std::optional<world::CameraRealismSpec> camera = scenarios::parseCameraPreset(text);
  if (!camera)
    throw core::ConfigError("--camera: unknown camera '" + text + "' (known: ideal, realistic)");
  scenario.world.camera = *camera;
}

void addMonitorFlags(CLI::App* cmd, apps::MonitorFlags& f) {
  cmd->add_option_function<std::vector<std::string>>(
         "--monitor",
         [&f](const std::vector<std::string>& v) {
           f.monitor = true;
           f.address_port = v.empty() ? "" : v.front();
         },
         "Serve the live monitor (docs/monitor.md) on ADDR:PORT; default 127.0.0.1:0 (loopback, "
         "any free port; the URL is printed). Another address only when given")
      ->expected(0, 1);
  cmd->add_flag("--monitor-exit", f.monitor_exit,
                "With --monitor: exit when the run ends (default: keep serving until Ctrl-C)");
  cmd->add_flag("--monitor-paused", f.paused, "With --monitor: start paused");
  cmd->add_option("--monitor-speed", f.speed,
                  "With --monitor: x real time, 0 = as fast as possible (the page can change it)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--monitor-dir", f.table_dir,
                  "With --monitor: directory the page may save colour tables into");
  cmd->add_option("--record", f.record,
                  "Record telemetry, camera frames and ground truth to FILE.mcap (opens in "
                  "Foxglove; turf replay FILE.mcap re-runs its perception)");
}

}  // namespace turf::cli
