// turf: the command line. Each subcommand lives in its own cmd_*.cpp.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"turf: humanoid obstacle-avoidance sandbox"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
