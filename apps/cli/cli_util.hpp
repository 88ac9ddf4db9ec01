// Shared pieces of the `turf` subcommands: flag values checked strictly (finite, in the range
// the scenario format declares, seeds as integers in range), the scenario argument, and the
// interruption a signal causes (exit 130 for SIGINT, 143 for SIGTERM after the outputs are
// written).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "turf/apps/data_paths.hpp"
#include "turf/apps/monitoring.hpp"
#include "turf/core/error.hpp"
#include "turf/core/params.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/scenarios/wiring.hpp"

namespace turf::cli {

/// Thrown by a command that stopped because of SIGINT/SIGTERM after saving what it had; main()
/// exits with 128 + signal.
struct Interrupted {
  int signal = 2;  ///< the signal number (SIGINT 2, SIGTERM 15)
};

/// The scenario named on the command line, or the embedded default when `path` is empty.
scenarios::Scenario loadScenarioArg(const std::string& path);

/// The bytes of the scenario named on the command line (the embedded default's text when
/// `path` is empty): what an experiment plan fingerprints.
std::string scenarioArgText(const std::string& path);

/// A finite number in [min, max] given to `flag`; throws core::ConfigError naming the flag.
double numberFlag(const std::string& text, const std::string& flag, double min, double max,
                  const std::string& unit);

/// The --duration flag, checked against the scenario format's own range for episode.duration_s.
double durationFlag(const std::string& text);

/// Overrides common to the commands that run agents (planner, parameters, table, default table).
scenarios::AgentOverrides agentOverrides(const std::string& planner,
                                         const std::vector<std::string>& planner_params,
                                         const std::string& lut);

/// Help text of the --behaviour flag.
inline constexpr const char* kBehaviourHelp =
    "The robot's task: navigate (walk to the goal) or dribble (bring the ball to the goal; the "
    "scenario needs a ball). Default: the scenario's";

/// Applies a --behaviour value ("" = keep the scenario's) to `overrides`; throws
/// core::ConfigError for an unknown behaviour or dribbling without a ball.
void applyBehaviourFlag(const scenarios::Scenario& scenario, const std::string& text,
                        scenarios::AgentOverrides& overrides);

/// Help text of the --fidelity flag.
inline constexpr const char* kFidelityHelp =
    "Fidelity tier of every robot: kinematic (posed by kinematics, fast) or dynamic (Bullet "
    "multibody with MX-28 servo models, balance and falls; docs/dynamics.md). Default: the "
    "scenario's";

/// Applies a --fidelity value ("" = keep the scenario's); throws core::ConfigError otherwise.
void applyFidelityFlag(scenarios::Scenario& scenario, const std::string& text);

/// Help text of the --camera flag.
inline constexpr const char* kCameraHelp =
    "Head-camera realism of every robot: ideal (flat colours, no noise, pinhole) or realistic "
    "(shading, noise, exposure and white-balance errors, lens distortion, vignetting, motion "
    "blur; README \"Scenario format\", camera:). Default: the scenario's";

/// Applies a --camera value ("" = keep the scenario's); throws core::ConfigError otherwise.
void applyCameraFlag(scenarios::Scenario& scenario, const std::string& text);

/// Adds --monitor [ADDR:PORT], --monitor-exit, --monitor-paused, --monitor-speed,
/// --monitor-dir and --record FILE.mcap to `cmd`, filling `flags` when parsed.
void addMonitorFlags(CLI::App* cmd, apps::MonitorFlags& flags);

}  // namespace turf::cli
