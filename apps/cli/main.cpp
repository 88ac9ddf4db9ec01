// turf: the command line. Each subcommand lives in its own cmd_*.cpp. Exit codes: 0 success;
// 2 unusable input (a bad flag, scenario, colour table: core::ConfigError or CLI11's parse
// errors), with a message naming the file, line and key or the flag; 1 a runtime fault;
// 128 + signal when SIGINT/SIGTERM stopped a run after it saved what it had. Never a crash.
#include <cstdio>
#include <exception>
#include <new>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/core/process_tuning.hpp"

int main(int argc, char** argv) {
  turf::core::tuneProcessForRendering();  // malloc and llvmpipe settings (core/process_tuning.hpp)
  CLI::App app{
      "turf: a humanoid obstacle-avoidance sandbox (Bullet world, OSMesa cameras, "
      "the seed paper's perception and planners, a Dynamixel HAL)"};
  app.require_subcommand(1);
  turf::cli::addRunCommand(app);
  turf::cli::addMatchCommand(app);
  turf::cli::addExperimentCommand(app);
  turf::cli::addLutCommands(app);
  turf::cli::addPerceptionEvalCommands(app);
  turf::cli::addHwCommands(app);
  turf::cli::addParamsCommand(app);
  turf::cli::addCompareCommand(app);
  turf::cli::addReplayCommand(app);
  turf::cli::addConsistencyCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is success; bad flags exit 2
  } catch (const turf::core::ConfigError& e) {
    std::fprintf(stderr, "turf: error: %s\n", e.what());
    return 2;
  } catch (const turf::cli::Interrupted& i) {
    std::fprintf(stderr, "turf: interrupted by signal %d; outputs written so far are complete\n",
                 i.signal);
    return 128 + i.signal;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "turf: failed: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "turf: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
