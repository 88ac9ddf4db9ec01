// One way to wire an agent (issue 8 item 4): every command (run, experiment, perception-eval,
// hw run, match) builds its agents' configurations here, from the scenario, the robot's start
// and the command's overrides, so an override behaves the same everywhere and a bad one is
// refused the same way (core::ConfigError, exit 2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "turf/agents/agent.hpp"
#include "turf/core/params.hpp"
#include "turf/scenarios/scenario.hpp"

namespace turf::scenarios {

/// File name of the lighting-robust shipped colour table (beside the default one).
inline constexpr const char* kLightingTableFile = "sim_lighting.lut";

/// What a command may change in every agent of a run.
struct AgentOverrides {
  /// Replaces the scenario's planner; the scenario's planner_params are dropped when the name
  /// differs (they belong to the other planner).
  std::optional<std::string> planner;
  /// Planner parameters applied after the scenario's (e.g. from --planner-param), in order.
  std::vector<core::ParamText> planner_params;
  /// Colour table to use instead of the scenario's.
  std::optional<std::string> lut_path;
  /// Colour table when neither the scenario nor the overrides name one (the application finds
  /// the shipped table next to the program; see apps/data_paths.hpp). Under camera realism
  /// (a scenario camera that is not ideal) the agent takes kLightingTableFile from the same
  /// directory instead, when it is there.
  std::string default_lut_path;
  /// Forces vision on or off.
  std::optional<bool> vision_enabled;
  /// Replaces the scenario's behaviour (an experiment arm's `behaviour`, `--behaviour`).
  std::optional<Behaviour> behaviour;
};

/// The behaviour an agent of `scenario` runs with `overrides`. Throws ConfigError when it is
/// dribbling and the scenario has no ball.
Behaviour effectiveBehaviour(const Scenario& scenario, const AgentOverrides& overrides);

/// The named start of `scenario` ("" = its default). Throws ConfigError naming the scenario
/// file and the known starts.
hal::Pose2 findStart(const Scenario& scenario, const std::string& name);
/// The name findStart() resolves "" to.
std::string startName(const Scenario& scenario, const std::string& name);

/// Forward speed cap of an agent on a physical (dynamic-tier) robot, m/s: above about
/// 0.25 m/s the swing hip needs more than the MX-28's 5.8 rad/s (docs/dynamics.md).
inline constexpr double kDynamicMaxForward_m_s = 0.2;
/// Odometry calibration of a physical robot: achieved over commanded displacement of the walk
/// under physics, forward and sideways (BM_DynamicWalkTrials, 20 seeds, 1 kHz: 0.80 and 0.69).
inline constexpr double kDynamicOdometryScaleX = 0.80;
inline constexpr double kDynamicOdometryScaleY = 0.69;  ///< see kDynamicOdometryScaleX

/// The agent of a robot starting at `start` (scenario frame) in `scenario`, with the overrides
/// applied and checked (planner name and parameters, colour table present), the goal given in
/// the start frame, the planner seeded with `seed`. On a robot of the dynamic tier (`tier`, by
/// default the scenario's) the agent runs as on a real robot: balance feedback and fall
/// handling on, forward speed capped at kDynamicMaxForward_m_s, odometry calibrated with
/// kDynamicOdometryScaleX/Y (times the scenario's own `agent.odometry_scale_x/y`, 1 by
/// default). Throws ConfigError.
agents::AgentConfig makeAgentConfig(const Scenario& scenario, const hal::Pose2& start,
                                    const AgentOverrides& overrides, std::uint64_t seed,
                                    std::optional<world::Fidelity> tier = std::nullopt);

/// Makes every robot of `scenario` (its agents and, in a match, each robot's own setting) use
/// `tier` (the --fidelity flag).
void forceFidelity(Scenario& scenario, world::Fidelity tier);

/// Parses command-line KEY=VALUE items into parameter texts with origin `flag` (values are
/// checked later by the planner's schema). Throws ConfigError for an item without '='.
std::vector<core::ParamText> parseKeyValues(const std::vector<std::string>& items,
                                            const std::string& flag);

/// Parses a seed written on the command line or in a file: a decimal integer in
/// [0, 2^63 - 1]. Throws ConfigError naming `origin` otherwise.
std::uint64_t parseSeed(const std::string& text, const std::string& origin);
/// Parses a seed list such as "1-10,20,33" (at most 100,000 seeds); throws ConfigError.
std::vector<std::uint64_t> parseSeedList(const std::string& text, const std::string& origin);

}  // namespace turf::scenarios
