// `turf experiment EXPERIMENT.yaml --out DIR [--jobs K]`: planner A/B over paired seeds from an
// experiment file (arms x scenarios x starts x seeds), or the shortcut `turf experiment
// SCENARIO --planners a,b --seeds 1-10`. Episodes run in K worker processes; each finished
// episode is appended to DIR/episodes.csv at once; Ctrl-C stops cleanly (exit 130) and the same
// command resumes; a different experiment in the same DIR is refused. Prints a progress bar on a
// terminal (one line per episode otherwise) and the summary table at the end.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/apps/experiment_plan.hpp"
#include "turf/apps/experiment_report.hpp"
#include "turf/apps/experiment_run.hpp"
#include "turf/core/atomic_file.hpp"
#include "turf/hal/dynamixel/stop_signal.hpp"

namespace turf::cli {
namespace {

struct ExperimentArgs {
  std::string file;
  std::vector<std::string> planners;
  std::vector<std::string> starts;
  std::string seeds;
  std::string out;
  std::string duration;
  std::string fidelity;
  int jobs = 0;
  int shards = 0;  // 0: not sharded
  int shard = -1;  // this task's shard
  bool merge = false;
  bool slurm = false;
  bool submit = false;
  std::vector<std::string> params;
};

/// The plan of the flag shortcut: one arm per planner on one scenario.
apps::ExperimentPlan planFromFlags(const ExperimentArgs& a) {
  apps::ExperimentPlan plan;
  apps::PlanScenario ps;
  ps.scenario = loadScenarioArg(a.file);
  ps.text = scenarioArgText(a.file);
  ps.label = ps.scenario.name;
  plan.name = ps.label;
  plan.scenarios.push_back(std::move(ps));
  const scenarios::AgentOverrides o = agentOverrides("", a.params, "");
  plan.default_lut_path = o.default_lut_path;
  const std::vector<std::string> planners =
      a.planners.empty() ? std::vector<std::string>{"go_to_goal"} : a.planners;
  for (const std::string& p : planners) {
    for (const apps::ExperimentArm& arm : plan.arms)
      if (arm.name == p) throw core::ConfigError("--planners: '" + p + "' is listed twice");
    apps::ExperimentArm arm;  // the scenario's behaviour
    arm.name = p;
    arm.planner = p;
    arm.planner_params = o.planner_params;
    plan.arms.push_back(std::move(arm));
  }
  plan.seeds = scenarios::parseSeedList(a.seeds.empty() ? "1-5" : a.seeds, "--seeds");
  return plan;
}

std::string clock(double s) {
  if (!(s >= 0) || s > 1e7) return "--:--";
  char b[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  return b;
}

/// Progress output: a redrawn bar on a terminal, plain lines otherwise.
struct ProgressPrinter {
  bool tty = ::isatty(STDERR_FILENO) != 0;
  void operator()(const apps::ExperimentProgress& p) const {
    const std::size_t done = p.resumed + p.ran;
    const double rate = p.elapsed_s > 0 ? p.ran / p.elapsed_s : 0.0;
    const double left = rate > 0 ? (p.total - done) / rate : -1.0;
    if (!p.last_error.empty())
      std::fprintf(stderr, "%sturf: episode failed: %s\n", tty ? "\r\033[K" : "",
                   p.last_error.c_str());
    if (tty) {
      const int width = 30;
      const int fill = p.total ? static_cast<int>(width * done / p.total) : width;
      std::string bar(static_cast<std::size_t>(fill), '#');
      bar.resize(width, '.');
      std::fprintf(stderr,
                   "\r\033[K[%s] %zu/%zu done (%zu resumed), %zu not reached, %zu errors, "
                   "%zu running, %.2f ep/s, %s left",
                   bar.c_str(), done, p.total, p.resumed, p.not_reached, p.errors, p.running, rate,
                   clock(left).c_str());
      std::fflush(stderr);
    } else if (p.last) {
      const apps::EpisodeRow& r = *p.last;
      std::printf(
          "[%zu/%zu] %s %s %s seed=%llu %s time_to_goal_s=%s path_length_m=%.3f "
          "min_clearance_m=%.3f contacts=%d (%.2f ep/s, %s left)\n",
          done, p.total, r.arm.c_str(), r.scenario.c_str(), r.start.c_str(),
          static_cast<unsigned long long>(r.seed), r.outcome.c_str(),
          r.time_to_goal_s ? std::to_string(*r.time_to_goal_s).substr(0, 6).c_str() : "-",
          r.path_length_m, r.min_clearance_m, r.contacts, rate, clock(left).c_str());
      std::fflush(stdout);
    }
  }
};

/// Single-quotes `s` for a POSIX shell.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string absolute(const std::string& p) {
  return std::filesystem::absolute(p).lexically_normal().string();
}

/// `--slurm`: writes OUT/slurm/array.sbatch (one task per shard) and OUT/slurm/merge.sbatch;
/// with `--submit`, submits the array and the merge as a job that waits for it (afterok).
void writeSlurm(const ExperimentArgs& a, const apps::ExperimentPlan& plan, const std::string& out) {
  if (a.file.empty() || !apps::isExperimentFile(a.file))
    throw core::ConfigError("--slurm: needs an experiment file (a YAML with arms:)");
  const int shards = a.shards > 0 ? a.shards : 4;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::string common = shellQuote(self) + " experiment " + shellQuote(absolute(a.file)) +
                       " --out " + shellQuote(absolute(out));
  if (!a.seeds.empty()) common += " --seeds " + shellQuote(a.seeds);
  if (!a.starts.empty()) {
    std::string st;
    for (const std::string& x : a.starts) st += (st.empty() ? "" : ",") + x;
    common += " --starts " + shellQuote(st);
  }
  if (!a.duration.empty()) common += " --duration " + shellQuote(a.duration);
  if (!a.fidelity.empty()) common += " --fidelity " + shellQuote(a.fidelity);
  const int cpus = a.jobs > 0 ? a.jobs : 1;
  const std::string dir = absolute(out) + "/slurm";
  std::ostringstream arr;
  arr << "#!/bin/bash\n"
      << "# turf experiment '" << plan.name << "' (fingerprint " << apps::planFingerprint(plan)
      << "): " << shards << " shards, one array task each\n"
      << "#SBATCH --job-name=turf-" << plan.name << "\n"
      << "#SBATCH --array=0-" << shards - 1 << "\n"
      << "#SBATCH --cpus-per-task=" << cpus << "\n"
      << "#SBATCH --mem=1G\n"
      << "#SBATCH --output=" << dir << "/task_%A_%a.out\n"
      << "set -euo pipefail\n"
      << "exec " << common << " --shards " << shards << " --shard \"$SLURM_ARRAY_TASK_ID\" --jobs "
      << cpus << "\n";
  std::ostringstream mer;
  mer << "#!/bin/bash\n"
      << "# merges the shards of turf experiment '" << plan.name << "' into its outputs\n"
      << "#SBATCH --job-name=turf-" << plan.name << "-merge\n"
      << "#SBATCH --mem=1G\n"
      << "#SBATCH --output=" << dir << "/merge_%j.out\n"
      << "set -euo pipefail\n"
      << "exec " << shellQuote(self) << " experiment merge " << shellQuote(absolute(out)) << "\n";
  core::writeFileAtomically(dir + "/array.sbatch", arr.str());
  core::writeFileAtomically(dir + "/merge.sbatch", mer.str());
  std::fprintf(stderr,
               "turf: wrote %s/array.sbatch (%d tasks) and %s/merge.sbatch\n"
               "  submit: id=$(sbatch --parsable %s/array.sbatch) && sbatch "
               "--dependency=afterok:$id %s/merge.sbatch\n",
               dir.c_str(), shards, dir.c_str(), dir.c_str(), dir.c_str());
  if (!a.submit) return;
  const auto submit = [](const std::string& cmd) {
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) throw std::runtime_error("--submit: cannot run sbatch");
    char buf[128] = {};
    const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
    if (::pclose(p) != 0 || !got) throw std::runtime_error("--submit: sbatch failed: " + cmd);
    std::string id = buf;
    return id.substr(0, id.find_first_of(";\n"));
  };
  const std::string id = submit("sbatch --parsable " + shellQuote(dir + "/array.sbatch"));
  const std::string merge_id = submit("sbatch --parsable --dependency=afterok:" + id + " " +
                                      shellQuote(dir + "/merge.sbatch"));
  std::fprintf(stderr, "turf: submitted array job %s and merge job %s (afterok)\n", id.c_str(),
               merge_id.c_str());
}

/// The file in DIR from which `turf experiment merge DIR` rebuilds the experiment.
constexpr const char* kArgsFile = "experiment.args";

/// DIR/experiment.args: the arguments that decide the plan (the file as an absolute path), one
/// `key=value` a line, and the plan's fingerprint.
std::string argsText(const ExperimentArgs& a, const apps::ExperimentPlan& plan) {
  std::ostringstream os;
  os << "# turf experiment arguments; `turf experiment merge DIR` rebuilds the experiment from\n"
        "# them and refuses when the result's fingerprint is not the one below\n";
  os << "fingerprint=" << apps::planFingerprint(plan) << "\n";
  os << "file=" << (a.file.empty() ? "" : absolute(a.file)) << "\n";
  for (const std::string& p : a.planners) os << "planner=" << p << "\n";
  for (const std::string& p : a.params) os << "planner-param=" << p << "\n";
  for (const std::string& st : a.starts) os << "start=" << st << "\n";
  if (!a.seeds.empty()) os << "seeds=" << a.seeds << "\n";
  if (!a.duration.empty()) os << "duration=" << a.duration << "\n";
  if (!a.fidelity.empty()) os << "fidelity=" << a.fidelity << "\n";
  return os.str();
}

/// Reads DIR/experiment.args into `a` (ConfigError naming file:line when malformed); returns the
/// recorded fingerprint.
std::string readArgs(const std::filesystem::path& file, ExperimentArgs& a) {
  std::ifstream in(file);
  if (!in)
    throw core::ConfigError(file.string() +
                            ": missing (the shards were run by an older turf?); merge with "
                            "`turf experiment FILE --out DIR --merge` instead");
  std::string line, fingerprint;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t eq = line.find('=');
    const std::string key = line.substr(0, eq),
                      value = eq == std::string::npos ? "" : line.substr(eq + 1);
    if (eq == std::string::npos) {
      throw core::ConfigError(file.string() + ":" + std::to_string(no) + ": expected key=value");
    } else if (key == "fingerprint") {
      fingerprint = value;
    } else if (key == "file") {
      a.file = value;
    } else if (key == "planner") {
      a.planners.push_back(value);
    } else if (key == "planner-param") {
      a.params.push_back(value);
    } else if (key == "start") {
      a.starts.push_back(value);
    } else if (key == "seeds") {
      a.seeds = value;
    } else if (key == "duration") {
      a.duration = value;
    } else if (key == "fidelity") {
      a.fidelity = value;
    } else {
      throw core::ConfigError(file.string() + ":" + std::to_string(no) + ": unknown key '" + key +
                              "'");
    }
  }
  if (fingerprint.empty()) throw core::ConfigError(file.string() + ": no fingerprint= line");
  return fingerprint;
}

/// Records the arguments in OUT for `merge DIR`, unless OUT holds another experiment's results
/// (then the run refuses OUT itself and the record stays that experiment's).
void recordArgs(const ExperimentArgs& a, const apps::ExperimentPlan& plan, const std::string& out) {
  std::ifstream fp_in(std::filesystem::path(out) / "experiment.fingerprint");
  std::string fp;
  if (fp_in && std::getline(fp_in, fp) && fp != apps::planFingerprint(plan)) return;
  core::writeFileAtomically(std::filesystem::path(out) / kArgsFile, argsText(a, plan));
}

/// The plan the arguments describe (an experiment file, or the scenario shortcut), checked.
apps::ExperimentPlan buildPlan(const ExperimentArgs& a) {
  const bool from_file = !a.file.empty() && apps::isExperimentFile(a.file);
  apps::ExperimentPlan plan;
  if (from_file) {
    if (!a.planners.empty())
      throw core::ConfigError("--planners: the experiment file " + a.file + " sets the arms");
    if (!a.params.empty())
      throw core::ConfigError("--planner-param: set planner_params in the arms of " + a.file);
    plan = apps::loadExperimentPlan(a.file, apps::defaultLutPath());
    if (!a.seeds.empty()) plan.seeds = scenarios::parseSeedList(a.seeds, "--seeds");
  } else {
    plan = planFromFlags(a);
  }
  if (!a.starts.empty()) plan.starts = a.starts;
  if (!a.duration.empty()) plan.duration_s = durationFlag(a.duration);
  if (!a.fidelity.empty()) {
    for (apps::PlanScenario& ps : plan.scenarios) applyFidelityFlag(ps.scenario, a.fidelity);
    plan.fidelity = a.fidelity;
  }
  apps::checkPlan(plan);
  return plan;
}

/// Joins OUT's shards into OUT/episodes.csv and writes the reports (`--merge`, `merge DIR`).
void mergeInto(const apps::ExperimentPlan& plan, const std::string& out) {
  const apps::RunReport report = apps::mergeShards(plan, out);
  apps::writeReports(plan, report, out);
  const std::string md = apps::summaryMarkdown(plan, report);
  std::printf("%s", md.substr(md.find("## Per arm")).c_str());
  std::fprintf(stderr, "turf: merged %zu/%zu episodes into %s/episodes.csv and the reports\n",
               report.rows.size(), report.total, out.c_str());
  if (!report.complete())
    throw std::runtime_error(std::to_string(report.total - report.rows.size()) +
                             " episodes are missing; rerun the failed shards, then merge again");
}

/// True when `dir` has a shard_K_of_N directory.
bool hasShards(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    int k = 0, n = 0;
    char tail = 0;
    if (e.is_directory(ec) &&
        std::sscanf(e.path().filename().c_str(), "shard_%d_of_%d%c", &k, &n, &tail) == 2)
      return true;
  }
  return false;
}

/// `turf experiment merge DIR`: the experiment is rebuilt from DIR/experiment.args.
void mergeDirectory(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw core::ConfigError("merge: '" + dir + "' is not a directory");
  if (!hasShards(dir))
    throw core::ConfigError("merge: " + dir +
                            " has no shard_K_of_N directories (run the shards first: turf "
                            "experiment FILE --out " +
                            dir + " --shards N --shard K, or --slurm)");
  ExperimentArgs a;
  const std::filesystem::path args_file = std::filesystem::path(dir) / kArgsFile;
  const std::string recorded = readArgs(args_file, a);
  const apps::ExperimentPlan plan = buildPlan(a);
  const std::string now = apps::planFingerprint(plan);
  if (now != recorded)
    throw core::ConfigError(args_file.string() + ": the experiment it names now has fingerprint " +
                            now + ", but the shards ran " + recorded + " (" +
                            (a.file.empty() ? std::string("the embedded scenario") : a.file) +
                            " or its scenarios changed since); restore them, or merge with "
                            "`turf experiment FILE --out DIR --merge`");
  mergeInto(plan, dir);
}

void run(const ExperimentArgs& a) {
  const apps::ExperimentPlan plan = buildPlan(a);
  const std::string out = a.out.empty() ? "out/" + plan.name : a.out;
  core::requireWritableDirectory(out, "--out");
  if ((a.shards > 0) != (a.shard >= 0) && !a.slurm)
    throw core::ConfigError("--shards and --shard go together (a job array task)");
  if (a.shard >= 0 && a.shard >= a.shards)
    throw core::ConfigError("--shard: " + std::to_string(a.shard) + " is not below --shards " +
                            std::to_string(a.shards));
  recordArgs(a, plan, out);
  if (a.slurm) {
    writeSlurm(a, plan, out);
    return;
  }
  if (a.merge) {
    mergeInto(plan, out);
    return;
  }

  hal::dynamixel::StopSignal stop;
  apps::RunOptions opts;
  opts.dir = out;
  if (a.shards > 0) {
    opts.shard_count = a.shards;
    opts.shard_index = a.shard;
    opts.dir = apps::shardDirectory(out, a.shard, a.shards);
    opts.paths_dir = out;
  }
  opts.jobs = a.jobs > 0 ? a.jobs : apps::defaultJobs();
  opts.stop = [&stop] { return stop.requested(); };
  const ProgressPrinter printer;
  opts.progress = [&printer](const apps::ExperimentProgress& p) { printer(p); };
  std::fprintf(stderr,
               "turf: experiment '%s' (fingerprint %s): %zu arms, %zu scenarios, %zu seeds, "
               "%d workers, results in %s\n",
               plan.name.c_str(), apps::planFingerprint(plan).c_str(), plan.arms.size(),
               plan.scenarios.size(), plan.seeds.size(), opts.jobs, out.c_str());
  const apps::RunReport report = apps::runPlan(plan, opts);
  if (printer.tty) std::fprintf(stderr, "\n");
  if (a.shards > 0) {
    std::fprintf(stderr, "turf: shard %d of %d: %zu/%zu episodes in %s/episodes.csv\n", a.shard,
                 a.shards, report.rows.size(), report.total, opts.dir.c_str());
    if (report.interrupted) throw Interrupted{stop.signalNumber() ? stop.signalNumber() : 2};
    if (!report.errors.empty())
      throw std::runtime_error(std::to_string(report.errors.size()) + " episodes failed");
    return;
  }
  apps::writeReports(plan, report, out);
  const std::string md = apps::summaryMarkdown(plan, report);
  std::printf("\n%s", md.substr(md.find("## Per arm")).c_str());
  std::fprintf(stderr,
               "turf: %zu/%zu episodes in %s/episodes.csv (%zu resumed, %zu run now); wrote "
               "summary.md, summary.json, ompl_benchmark.log, paths_*.png\n",
               report.rows.size(), report.total, out.c_str(), report.resumed, report.ran);
  if (report.interrupted) throw Interrupted{stop.signalNumber() ? stop.signalNumber() : 2};
  if (!report.errors.empty())
    throw std::runtime_error(std::to_string(report.errors.size()) + " episodes failed (first: " +
                             report.errors.front() + "); run the same command again to retry them");
}

}  // namespace

void addExperimentCommand(CLI::App& app) {
  auto args = std::make_shared<ExperimentArgs>();
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      "Planner A/B over paired seeds: an experiment file (arms x scenarios x starts x seeds) or "
      "a scenario with --planners. Episodes run in --jobs worker processes; each finished one "
      "is appended to DIR/episodes.csv; Ctrl-C stops cleanly and the same command resumes. "
      "Writes summary.md/json (Wilson 95% intervals, bootstrap 95% intervals of medians, "
      "McNemar and Wilcoxon paired tests), paths_*.png, boxplots.png, ompl_benchmark.log.\n"
      "Examples: turf experiment scenarios/ab_slalom.yaml --out out/ab\n"
      "  turf experiment merge out/ab   (after --shards N --shard K runs into out/ab)\n"
      "  turf experiment scenarios/slalom.yaml --planners go_to_goal,potential_field --seeds "
      "1-10 --out out/ab2");
  cmd->add_option("file", args->file,
                  "Experiment file (YAML with arms:) or scenario file (default: the embedded "
                  "slalom)");
  cmd->add_option("--planners", args->planners,
                  "Scenario shortcut: planner names, comma separated (default go_to_goal)")
      ->delimiter(',');
  cmd->add_option("--starts", args->starts, "Starts, comma separated (default: all)")
      ->delimiter(',');
  cmd->add_option("--seeds", args->seeds, "Seeds, e.g. 1-10,20 (default 1-5, or the file's)");
  cmd->add_option("--duration", args->duration, "Timeout per episode, 0.1..3600 s");
  cmd->add_option("--fidelity", args->fidelity, kFidelityHelp);
  cmd->add_option("--planner-param", args->params,
                  "Scenario shortcut: planner parameter KEY=VALUE, repeatable; every arm must "
                  "have the key");
  cmd->add_option("--out", args->out, "Results directory (default out/NAME); reused to resume");
  cmd->add_option("--jobs", args->jobs, "Worker processes (default: one per CPU)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--shards", args->shards,
                  "Split the episodes into N shards (episode i goes to shard i mod N); with "
                  "--shard K this run does shard K into OUT/shard_K_of_N")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--shard", args->shard, "This task's shard, 0..N-1 (see --shards)")
      ->check(CLI::Range(0, 99999));
  cmd->add_flag("--merge", args->merge,
                "Join OUT/shard_*_of_N into OUT/episodes.csv and write the reports (the same as "
                "`turf experiment merge OUT`, with the experiment given again)");
  cmd->add_flag("--slurm", args->slurm,
                "Write OUT/slurm/array.sbatch (one array task per shard, --shards N, default 4, "
                "--jobs CPUs per task) and OUT/slurm/merge.sbatch instead of running");
  cmd->add_flag("--submit", args->submit, "With --slurm: submit the array and the merge (afterok)");
  auto merge_dir = std::make_shared<std::string>();
  CLI::App* merge = cmd->add_subcommand(
      "merge",
      "Join DIR/shard_*_of_N (from --shards/--shard or --slurm) into DIR/episodes.csv and write "
      "every report, as a single run would; the experiment is rebuilt from DIR/experiment.args "
      "and refused if its file changed since.\nExample: turf experiment merge out/ab");
  merge->add_option("dir", *merge_dir, "Results directory (the --out of the shards)")->required();
  cmd->callback([args, merge, merge_dir] {
    if (merge->parsed()) {
      mergeDirectory(*merge_dir);
    } else {
      run(*args);
    }
  });
}

}  // namespace turf::cli
