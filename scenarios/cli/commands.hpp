// Registration functions of the `turf` subcommands, one per cmd_*.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace turf::cli {

/// `turf run`: one episode headless.
void addRunCommand(CLI::App& app);

}  // namespace turf::cli
