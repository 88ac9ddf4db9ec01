// Reports of an experiment (issue 11 item 5), computed from the episode rows alone (so a resumed
// or merged directory reports the same): per arm and per (arm, scenario, start) the reach rate
// with a Wilson 95% interval, outcome counts, medians with percentile-bootstrap 95% intervals;
// paired comparisons of every two arms over the episodes both ran (same scenario, start and seed)
// with McNemar's exact test; a paths plot per (scenario, start) with every arm's true paths
// overlaid; OMPL's benchmark log format (one "experiment" per log, every arm a "planner", every
// episode a "run") for ompl_benchmark_statistics and Planner Arena.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "turf/apps/experiment_plan.hpp"
#include "turf/apps/experiment_run.hpp"
#include "turf/scenarios/trajectory_compare.hpp"

namespace turf::apps {

/// Resamples of every bootstrap interval in the reports.
inline constexpr int kBootstrapResamples = 2000;
/// Seed of every bootstrap interval in the reports (the same resampling for every group, so
/// the reports are the same bytes for the same rows).
inline constexpr std::uint64_t kBootstrapSeed = 11;

/// A sample median with a percentile-bootstrap interval.
struct MedianInterval {
  int n = 0;            ///< values
  double median = NAN;  ///< sample median (NaN when n = 0)
  double low = NAN;     ///< lower end of the interval (NaN when n = 0)
  double high = NAN;    ///< upper end of the interval (NaN when n = 0)
};

/// Percentile bootstrap interval of the median (Efron & Tibshirani 1993, ch. 13): `resamples`
/// resamples of `values` with replacement, drawn with SplitMix64 from `seed` (so the same on
/// every machine and library), each one's median; the interval is their (1 - level) / 2 and
/// (1 + level) / 2 quantiles (linear interpolation between order statistics). Deterministic
/// for a seed; one value gives [v, v]; none gives NaN. Throws std::invalid_argument for
/// resamples < 1 or level outside (0, 1).
MedianInterval bootstrapMedian(const std::vector<double>& values, std::uint64_t seed,
                               int resamples = kBootstrapResamples, double level = 0.95);

/// Summary of a group of episodes (one arm, or one arm on one scenario and start). Medians come
/// with percentile-bootstrap 95% intervals (kBootstrapResamples, kBootstrapSeed).
struct GroupSummary {
  std::string arm;                           ///< arm name
  std::string planner;                       ///< planner name
  std::string scenario;                      ///< scenario label ("" when pooled over scenarios)
  std::string start;                         ///< start ("" when pooled over starts)
  int episodes = 0;                          ///< episodes in the group
  int reached = 0;                           ///< of them reached
  std::map<std::string, int> outcomes;       ///< count per outcome name
  double reach_low = 0.0, reach_high = 0.0;  ///< Wilson 95% interval of the reach rate
  MedianInterval time_to_goal_s;             ///< over reached episodes
  MedianInterval min_clearance_m;            ///< over all episodes
  MedianInterval mean_clearance_m;           ///< over episodes with an obstacle post
  MedianInterval path_length_m;              ///< over all episodes
  MedianInterval time_stuck_s;               ///< over all episodes
  double mean_barn_score = 0.0;              ///< over all episodes
  /// Median over the episodes of each one's median replan wall time, ms (NaN when none
  /// replanned). Wall clock: differs between runs of the same rows' episodes.
  double replan_wall_median_ms = NAN;
  double replan_wall_max_ms = NAN;  ///< largest replan wall time of any episode, ms (wall clock)
};

/// Paired comparison of two arms over the episodes both ran.
struct PairedComparison {
  std::string arm_a, arm_b;  ///< the arms
  int pairs = 0;             ///< episodes paired on (scenario, start, seed)
  int both = 0;              ///< both reached
  int only_a = 0;            ///< A reached, B did not (McNemar's b)
  int only_b = 0;            ///< B reached, A did not (McNemar's c)
  int neither = 0;           ///< neither reached
  double p_value = 1.0;      ///< McNemar exact two-sided p
  int time_pairs = 0;        ///< pairs where both reached (Wilcoxon's sample, zeros included)
  double median_time_diff_s = 0.0;  ///< median of time A - time B over time_pairs (NaN if none)
  double wilcoxon_p = 1.0;          ///< Wilcoxon signed-rank two-sided p on those differences
};

/// Wilcoxon signed-rank test of paired differences.
struct WilcoxonResult {
  int nonzero = 0;       ///< differences left after dropping zeros (|d| < 1e-9)
  double w_plus = 0.0;   ///< sum of the ranks of the positive differences
  double p_value = 1.0;  ///< two-sided p: exact for nonzero <= 25, else normal with ties
};

/// Wilcoxon signed-rank test (zeros dropped, tied |d| get mean ranks): the exact null
/// distribution over all sign flips for up to 25 differences, otherwise the normal
/// approximation with tie correction and continuity correction.
WilcoxonResult wilcoxonSignedRank(const std::vector<double>& differences);

/// McNemar's exact two-sided p for b and c discordant pairs: min(1, 2 P(X <= min(b, c))),
/// X ~ Binomial(b + c, 1/2); 1 when there are none.
double mcnemarExactP(int b, int c);

/// Per-arm summaries (pooled over scenarios and starts), in the plan's arm order.
std::vector<GroupSummary> summariseArms(const ExperimentPlan& plan,
                                        const std::vector<EpisodeRow>& rows);
/// Per (arm, scenario, start) summaries, in canonical order.
std::vector<GroupSummary> summariseCells(const ExperimentPlan& plan,
                                         const std::vector<EpisodeRow>& rows);
/// Every pair of arms (in plan order), compared on their common episodes.
std::vector<PairedComparison> compareArms(const ExperimentPlan& plan,
                                          const std::vector<EpisodeRow>& rows);

/// summary.md text.
std::string summaryMarkdown(const ExperimentPlan& plan, const RunReport& report);
/// summary.json text.
std::string summaryJson(const ExperimentPlan& plan, const RunReport& report);

/// OMPL benchmark log of `rows` as one experiment named `experiment`; `host` and `date` fill the
/// "Running on" and "Starting at" lines.
std::string omplBenchmarkLog(const ExperimentPlan& plan, const std::vector<EpisodeRow>& rows,
                             const std::string& experiment, const std::string& host,
                             const std::string& date);

/// The true path an episode saved at `file` (episodePathFile: a header, then x,y per line);
/// empty when the file is missing.
std::vector<scenarios::PlanarPoint> readEpisodePath(const std::filesystem::path& file);

/// Writes dir/paths_LABEL_START.png: the true paths (read from episodePathFile(dir, row)) of
/// every row of scenario `s` and `start`, one colour per arm of `plan`, over the scenario's
/// posts and goal; an x marks an episode that did not reach the goal.
void writePathsPlot(const ExperimentPlan& plan, std::size_t s, const std::string& start,
                    const std::vector<EpisodeRow>& rows, const std::filesystem::path& dir);
/// Scenarios (in plan order) that get a paths plot and a per-start OMPL log.
inline constexpr std::size_t kMaxPlottedScenarios = 12;

/// Writes summary.md, summary.json, boxplots.png (time to goal, minimum and mean clearance per
/// arm),
/// ompl_benchmark.log (all episodes), ompl/SCENARIO_START.log
/// and paths_SCENARIO_START.png (per start of the first kMaxPlottedScenarios scenarios).
void writeReports(const ExperimentPlan& plan, const RunReport& report,
                  const std::filesystem::path& dir);

}  // namespace turf::apps
