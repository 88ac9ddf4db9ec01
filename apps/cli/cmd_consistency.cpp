// `turf consistency SCENARIO --planner P --seeds 1-20 [--out DIR] [--jobs N]`: the same case
// ideal, with each realism switch alone, with all on and through the serial bus, for every named
// start and seed; writes DIR/consistency.md and consistency.json (apps/consistency.hpp).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/apps/consistency.hpp"
#include "turf/apps/data_paths.hpp"
#include "turf/core/atomic_file.hpp"
#include "turf/hal/dynamixel/stop_signal.hpp"

namespace turf::cli {
namespace {

struct ConsistencyArgs {
  std::string file;
  std::string planner = "potential_field";
  std::string seeds = "1-20";
  std::vector<std::string> starts;
  std::string duration;
  std::string out;
  int jobs = 0;
};

void run(const ConsistencyArgs& a) {
  const scenarios::Scenario scenario = loadScenarioArg(a.file);
  apps::ConsistencySpec spec;
  spec.planner = a.planner;
  spec.seeds = scenarios::parseSeedList(a.seeds, "--seeds");
  spec.starts = a.starts;
  if (!a.duration.empty()) spec.duration_s = durationFlag(a.duration);
  spec.default_lut_path = apps::defaultLutPath();
  const apps::ExperimentPlan plan = apps::consistencyPlan(scenario, scenarioArgText(a.file), spec);
  const std::string out = a.out.empty() ? "out/" + plan.name : a.out;
  core::requireWritableDirectory(out, "--out");

  hal::dynamixel::StopSignal stop;
  apps::RunOptions opts;
  opts.dir = out;
  opts.jobs = a.jobs > 0 ? a.jobs : apps::defaultJobs();
  opts.stop = [&stop] { return stop.requested(); };
  opts.progress = [](const apps::ExperimentProgress& p) {
    if (!p.last_error.empty())
      std::fprintf(stderr, "turf: episode failed: %s\n", p.last_error.c_str());
    if (!p.last) return;
    std::printf("[%zu/%zu] %s %s seed=%llu %s\n", p.resumed + p.ran, p.total, p.last->arm.c_str(),
                p.last->start.c_str(), static_cast<unsigned long long>(p.last->seed),
                p.last->outcome.c_str());
    std::fflush(stdout);
  };
  std::fprintf(stderr,
               "turf: consistency of '%s' with %s: %zu conditions x %zu starts x %zu seeds, %d "
               "workers, results in %s\n",
               scenario.name.c_str(), a.planner.c_str(), plan.arms.size(),
               apps::planStarts(plan, 0).size(), plan.seeds.size(), opts.jobs, out.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  const apps::RunReport report = apps::runPlan(plan, opts);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  apps::writeConsistencyReports(plan, report, out);
  std::fprintf(stderr,
               "turf: %zu/%zu episodes (%zu resumed, %zu run now in %.1f s); wrote "
               "%s/consistency.md, consistency.json, paths_*.png\n",
               report.rows.size(), report.total, report.resumed, report.ran, wall_s, out.c_str());
  if (report.interrupted) throw Interrupted{stop.signalNumber() ? stop.signalNumber() : 2};
  if (!report.errors.empty())
    throw std::runtime_error(std::to_string(report.errors.size()) + " episodes failed (first: " +
                             report.errors.front() + "); run the same command again to retry them");
}

}  // namespace

void addConsistencyCommand(CLI::App& app) {
  auto args = std::make_shared<ConsistencyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "consistency",
      "Sim-to-real consistency: the same case ideal, with each realism switch alone (walk foot "
      "error, turn slip, camera latency, servo delay; camera shading, noise, exposure, lens, "
      "motion blur), all on, and through the serial bus, for "
      "every start and seed; reach rates with Wilson 95% intervals and path metrics against the "
      "ideal run of the same seed into DIR/consistency.md and consistency.json.\nExample: turf "
      "consistency scenarios/slalom.yaml --planner potential_field --seeds 1-20 --jobs 2");
  cmd->add_option("scenario", args->file, "Scenario file (YAML). Default: the embedded slalom");
  cmd->add_option("--planner", args->planner, "Planner of every condition")->capture_default_str();
  cmd->add_option("--seeds", args->seeds, "Seeds, e.g. 1-20 or 1,4,9")->capture_default_str();
  cmd->add_option("--start", args->starts, "Named start, repeatable (default: all of them)");
  cmd->add_option("--duration", args->duration,
                  "Timeout in simulated seconds, 0.1..3600 (overrides the scenario's)");
  cmd->add_option("--out", args->out,
                  "Results directory (default out/consistency_NAME); rerunning resumes");
  cmd->add_option("--jobs", args->jobs, "Worker processes (default: one per CPU)");
  cmd->callback([args] { run(*args); });
}

}  // namespace turf::cli
