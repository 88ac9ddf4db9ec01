// Registration functions of the `turf` subcommands, one per cmd_*.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace turf::cli {

/// `turf run`: one episode headless.
void addRunCommand(CLI::App& app);
/// `turf match`: a match headless (cmd_match.cpp).
void addMatchCommand(CLI::App& app);
/// `turf experiment`: planner A/B over seeds.
void addExperimentCommand(CLI::App& app);
/// `turf lut train|info|label`: colour tables (cmd_lut.cpp).
void addLutCommands(CLI::App& app);
/// `turf perception-eval`: perception graded against ground truth (cmd_perception_eval.cpp).
void addPerceptionEvalCommands(CLI::App& app);
/// `turf hw scan`, `turf hw run` and `turf servo-emulator` (cmd_hw.cpp).
void addHwCommands(CLI::App& app);
/// `turf params`: every declared parameter with unit, range, default and doc (cmd_params.cpp).
void addParamsCommand(CLI::App& app);
/// `turf consistency SCENARIO`: ideal vs realism switches vs serial bus (cmd_consistency.cpp).
void addConsistencyCommand(CLI::App& app);
/// `turf compare A B`: path metrics of two pose logs (cmd_compare.cpp).
void addCompareCommand(CLI::App& app);

/// `turf replay FILE.mcap`: a recording's camera and joints back through perception.
void addReplayCommand(CLI::App& app);

}  // namespace turf::cli
