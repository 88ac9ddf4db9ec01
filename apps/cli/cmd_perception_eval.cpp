// `turf perception-eval [SCENARIO]`: a thin wrapper over apps::evaluatePerception (the
// evaluator library module, apps/perception_eval.hpp).
#include <cstdio>
#include <sstream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/apps/perception_eval.hpp"
#include "turf/core/atomic_file.hpp"
#include "turf/hal/dynamixel/stop_signal.hpp"

namespace turf::cli {
namespace {

struct EvalArgs {
  std::string scenario;
  std::string lut;
  std::string camera;
  std::vector<std::string> starts;
  std::string seed = "1";
  std::string duration = "20";
  std::string planner = "potential_field";
  std::vector<std::string> params;
  std::string out;
  int frame_stride = 2;
  std::string dump_dir;
  bool trace = false;
};

void evaluate(const EvalArgs& a) {
  scenarios::Scenario s = loadScenarioArg(a.scenario);
  applyCameraFlag(s, a.camera);
  apps::PerceptionEvalOptions o;
  o.starts = a.starts;
  o.seed = scenarios::parseSeed(a.seed, "--seed");
  o.duration_s = durationFlag(a.duration);
  o.planner = a.planner;
  o.overrides = agentOverrides(a.planner, a.params, a.lut);
  o.frame_stride = a.frame_stride;
  o.dump_dir = a.dump_dir;
  o.trace = a.trace;
  if (!a.dump_dir.empty()) core::requireWritableDirectory(a.dump_dir, "--dump");
  if (!a.out.empty()) {
    const std::filesystem::path out(a.out);
    core::requireWritableDirectory(out.has_parent_path() ? out.parent_path() : ".", "--out");
  }
  // the command line that reproduces the figures, for the report
  std::ostringstream command;
  command << "turf perception-eval" << (a.scenario.empty() ? "" : " " + a.scenario);
  if (!a.lut.empty()) command << " --lut " << a.lut;
  if (!a.camera.empty()) command << " --camera " << a.camera;
  for (const auto& st : a.starts) command << " --start " << st;
  command << " --seed " << o.seed << " --duration " << a.duration << " --planner " << a.planner
          << " --frame-stride " << a.frame_stride;
  for (const auto& p : a.params) command << " --planner-param " << p;

  hal::dynamixel::StopSignal stop;
  o.stop = [&stop] { return stop.requested(); };
  const apps::PerceptionEvalResult r = apps::evaluatePerception(s, o, command.str());
  std::printf("%s", r.report.c_str());
  if (!a.out.empty()) {
    core::writeFileAtomically(a.out, r.report);
    std::fprintf(stderr, "turf: wrote %s\n", a.out.c_str());
  }
  if (stop.requested()) throw Interrupted{stop.signalNumber() ? stop.signalNumber() : 2};
}

}  // namespace

void addPerceptionEvalCommands(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "perception-eval",
      "Walk a robot through a scenario and grade both contour methods, the ground projection "
      "and the grid against ground truth.\nExample: turf perception-eval scenarios/slalom.yaml "
      "--duration 30 --out out/perception-eval.md");
  cmd->add_option("scenario", a->scenario, "Scenario file. Default: the embedded slalom");
  cmd->add_option("--lut", a->lut, "Colour table (default: the scenario's, else the shipped one)");
  cmd->add_option("--camera", a->camera, kCameraHelp);
  cmd->add_option("--start", a->starts, "Named start(s); default: all");
  cmd->add_option("--seed", a->seed, "Seed (world and label noise)")->capture_default_str();
  cmd->add_option("--duration", a->duration, "Simulated seconds per start, 0.1..3600")
      ->capture_default_str();
  cmd->add_option("--planner", a->planner, "Planner that walks the robot")->capture_default_str();
  cmd->add_option("--planner-param", a->params, "Planner parameter KEY=VALUE, repeatable");
  cmd->add_option("--frame-stride", a->frame_stride, "Evaluate every n-th camera frame")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Also write the report (Markdown) to this file");
  cmd->add_option("--dump", a->dump_dir, "Directory for per-column extents (columns.csv)");
  cmd->add_flag("--trace", a->trace,
                "Print the walk twice a second: truth, odometry, command, "
                "the agent's contour and grid");
  cmd->callback([a] { evaluate(*a); });
}

}  // namespace turf::cli
