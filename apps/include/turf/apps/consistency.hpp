// Sim-to-real consistency (issue 12 item 5): the same case run ideal (every realism switch off),
// with each realism switch alone, with all of them on, and through the emulated serial bus, for
// every named start and seed, headless. Each condition is one arm of an experiment plan (the
// same worker-process pool, results directory and resume as `turf experiment`), so the outcome
// statistics are the experiment report's (summariseCells: Wilson 95% intervals). Path metrics
// compare each episode's true path with the ideal one of the same start and seed (DTW mean,
// discrete Frechet, Hausdorff, final-position error; medians over seeds). Paired seeds: the
// realism streams are separate from every other random stream, so a condition differs from the
// ideal episode of its seed by its switch only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "turf/apps/experiment_plan.hpp"
#include "turf/apps/experiment_report.hpp"
#include "turf/apps/experiment_run.hpp"

namespace turf::apps {

/// One realism switch: a name and what turns it on or off in a scenario.
struct RealismSwitch {
  std::string name;  ///< condition name in reports ("foot_error", ...)
  std::string what;  ///< one line for the report
  /// Sets the switch on (its realistic values) or off (ideal) in the scenario.
  std::function<void(scenarios::Scenario&, bool on)> set;
};

/// Every realism switch, in report order: THE table (apps/src/consistency.cpp). Adding a
/// switch is one entry there.
const std::vector<RealismSwitch>& realismSwitches();

/// Condition names besides the switches: every switch off, all on, ideal through the bus.
inline constexpr const char* kIdealCondition = "ideal";
inline constexpr const char* kAllOnCondition = "all_on";    ///< every switch on
inline constexpr const char* kViaBusCondition = "via_bus";  ///< ideal through the serial bus

/// What to run.
struct ConsistencySpec {
  std::string planner;               ///< the planner of every condition
  std::vector<std::uint64_t> seeds;  ///< seeds (the same for every condition)
  std::vector<std::string> starts;   ///< named starts; empty: all of the scenario's
  std::optional<double> duration_s;  ///< overrides the scenario's timeout
  std::string default_lut_path;      ///< colour table when the scenario names none
};

/// The plan: one arm per condition (ideal, each switch, all_on, via_bus) over one scenario.
/// `text` is the scenario file's bytes (part of the fingerprint). Checked (ConfigError).
ExperimentPlan consistencyPlan(const scenarios::Scenario& scenario, const std::string& text,
                               const ConsistencySpec& spec);

/// Medians over seeds of a condition's path against the ideal path of the same start and seed.
struct PathAgreement {
  int pairs = 0;               ///< seeds with both paths
  double dtw_mean_m = NAN;     ///< median DTW mean distance
  double frechet_m = NAN;      ///< median discrete Frechet distance
  double hausdorff_m = NAN;    ///< median Hausdorff distance
  double final_error_m = NAN;  ///< median distance between the two paths' last points
};

/// One (condition, start) row of the report.
struct ConsistencyRow {
  GroupSummary outcomes;  ///< outcome counts and the reach rate's Wilson interval
  PathAgreement paths;    ///< against the ideal condition (zero distances for ideal itself)
  /// Reach rate within the ideal condition's Wilson 95% interval of the same start.
  bool within_ideal = true;
};

/// Rows per condition (arm order) and start; path files are read from `dir`.
std::vector<ConsistencyRow> consistencyRows(const ExperimentPlan& plan,
                                            const std::vector<EpisodeRow>& rows,
                                            const std::filesystem::path& dir);
/// consistency.md: per start a table of conditions and one sentence on whether the ideal result
/// holds under realism.
std::string consistencyMarkdown(const ExperimentPlan& plan, const std::vector<ConsistencyRow>& r);
/// consistency.json: the same figures.
std::string consistencyJson(const ExperimentPlan& plan, const std::vector<ConsistencyRow>& r);
/// Writes consistency.md, consistency.json and paths_SCENARIO_START.png (ideal vs all_on true
/// paths, the first few seeds) into `dir`.
void writeConsistencyReports(const ExperimentPlan& plan, const RunReport& report,
                             const std::filesystem::path& dir);

}  // namespace turf::apps
