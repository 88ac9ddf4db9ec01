// An experiment plan (issue 11 item 1): arms (a name, a planner and its parameters) x scenarios
// x starts x seeds, the same seeds for every arm (common random numbers, so arms can be compared
// pairwise on the same episodes). Read strictly from an experiment file (a YAML mapping with an
// `arms:` key; unknown keys refused with file:line:col and key) or built from the command-line
// shortcut (`--planners a,b --seeds 1-10`). The plan expands into an ordered list of episodes
// and has a fingerprint of everything that decides their results, so a results directory can
// refuse to mix two different experiments.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "turf/core/params.hpp"
#include "turf/scenarios/scenario.hpp"

namespace turf::apps {

/// One arm: a named planner configuration.
struct ExperimentArm {
  std::string name;                             ///< unique arm name (a CSV column value)
  std::string planner;                          ///< planner registry name (any registered one)
  std::vector<core::ParamText> planner_params;  ///< applied on top of the scenario's
  /// The task it runs instead of the scenario's (`behaviour: navigate|dribble`); empty: the
  /// scenario's own.
  std::optional<scenarios::Behaviour> behaviour;
  /// A change of the scenario the arm runs (`turf consistency`'s conditions: the name and the
  /// settings it leaves), part of the fingerprint; empty: none. `adjust` must do what it says.
  std::string condition;
  /// Applied to a copy of the scenario before each of the arm's episodes (with `condition`).
  std::function<void(scenarios::Scenario&)> adjust;
  /// The arm's robots are driven through the emulated Dynamixel bus on a pty (`turf run
  /// --via-bus`, protocol 1.0) instead of in-process.
  bool via_bus = false;
};

/// One scenario of a plan, with the text it was parsed from (part of the fingerprint).
struct PlanScenario {
  std::string label;             ///< the name used in outputs (the scenario's `name:`)
  std::string text;              ///< the scenario file's bytes
  scenarios::Scenario scenario;  ///< parsed (fidelity already forced when the plan sets it)
  std::optional<int> layout;     ///< a generated layout's index (0, 1, ...); empty for a file
};

/// What an experiment runs.
struct ExperimentPlan {
  std::string name = "experiment";      ///< experiment name (OMPL log "Experiment" line)
  std::string source;                   ///< file it came from ("" for the flag shortcut)
  std::vector<ExperimentArm> arms;      ///< at least one
  std::vector<PlanScenario> scenarios;  ///< at least one
  std::vector<std::string> starts;      ///< named starts; empty: every start of each scenario
  std::vector<std::uint64_t> seeds;     ///< the same for every arm
  std::optional<double> duration_s;     ///< overrides each scenario's timeout
  std::optional<std::string> fidelity;  ///< "kinematic"/"dynamic" forced on every scenario
  std::string default_lut_path;         ///< colour table when a scenario names none
};

/// One episode of a plan (indices into the plan).
struct PlannedEpisode {
  std::size_t index = 0;     ///< position in the canonical (output) order
  std::size_t arm = 0;       ///< index into plan.arms
  std::size_t scenario = 0;  ///< index into plan.scenarios
  std::string start;         ///< named start
  std::uint64_t seed = 0;    ///< episode seed
};

/// True when `path` is a YAML file whose top level is a mapping with an `arms:` key (an
/// experiment file rather than a scenario). Never throws: false for anything unreadable.
bool isExperimentFile(const std::string& path);

/// Loads an experiment file strictly (ConfigError naming file:line:col and the key). Scenario
/// paths are relative to the experiment file. Every arm's planner and parameters and every start
/// are checked against every scenario before anything runs.
ExperimentPlan loadExperimentPlan(const std::string& path, const std::string& default_lut_path);
/// Parses experiment text; `name` is used in messages and to resolve relative scenario paths.
ExperimentPlan parseExperimentPlan(const std::string& text, const std::string& name,
                                   const std::string& default_lut_path);

/// Checks arms and starts against every scenario (ConfigError); loadExperimentPlan() calls it.
void checkPlan(const ExperimentPlan& plan);

/// Every episode in canonical order: arm, scenario, start, seed (each in declaration order).
std::vector<PlannedEpisode> planEpisodes(const ExperimentPlan& plan);

/// The starts an episode list uses for scenario `s` (the plan's, or all of the scenario's).
std::vector<std::string> planStarts(const ExperimentPlan& plan, std::size_t s);

/// Canonical text of everything that decides the episodes' results (arms, scenario texts,
/// starts, seeds, duration, fidelity); stored in the results directory for people to read.
std::string resolvedPlanText(const ExperimentPlan& plan);
/// 64-bit FNV-1a of resolvedPlanText() as 16 hex digits.
std::string planFingerprint(const ExperimentPlan& plan);

}  // namespace turf::apps
