// Running an experiment plan into a results directory (issue 11 items 3 and 4): every episode
// runs in its own forked worker process (at most `jobs` at once), so no state leaks from one
// episode into the next and results do not depend on the number of workers or on what ran
// before. Each finished episode is appended to DIR/episodes.csv and fsync'ed the moment it
// ends; its true path goes to DIR/paths/. A stop request (Ctrl-C) stops the workers and keeps
// what finished. Running the same plan again with the same DIR runs only the missing episodes;
// a different plan (another fingerprint) is refused. When a run ends, episodes.csv is rewritten
// (atomically) in the plan's canonical order, so a complete directory's episodes.csv has the
// same rows in the same order whatever the worker count, interruptions and resumes, and the same
// bytes in every column but the two wall-clock ones at the end of each row (replan times: see
// kEpisodeCsvReproducibleColumns).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "turf/apps/experiment_plan.hpp"
#include "turf/scenarios/episode.hpp"

namespace turf::apps {

/// One finished episode as stored in episodes.csv.
struct EpisodeRow {
  std::string arm;                       ///< arm name
  std::string planner;                   ///< planner name
  std::string scenario;                  ///< scenario label
  std::string start;                     ///< named start
  std::uint64_t seed = 0;                ///< episode seed
  std::string outcome;                   ///< reached, collision, stuck, fell, timeout, ...
  std::optional<double> time_to_goal_s;  ///< when reached
  double path_length_m = 0.0;            ///< true torso path length on the ground
  double min_clearance_m = 0.0;          ///< smallest clearance to any post
  int contacts = 0;                      ///< collisions begun
  double sim_time_s = 0.0;               ///< simulated time at the end
  long camera_frames = 0;                ///< frames the agent received
  double barn_score = 0.0;               ///< BARN-style score (see barnScore())
  /// Time-averaged clearance to the nearest obstacle post (empty: the layout has none), m.
  std::optional<double> mean_clearance_m;
  double time_stuck_s = 0.0;             ///< seconds without progress (scenarios::timeStuck())
  int replans = 0;                       ///< planning decisions the agent made (reproducible)
  std::string behaviour = "navigate";    ///< the task run ("navigate", "dribble")
  std::optional<double> ball_to_goal_m;  ///< dribbling: the ball's final distance to the goal
  int ball_post_contacts = 0;            ///< dribbling: ball-post contacts (apart from contacts)
  std::string layout;  ///< a generated layout's name ("L000", ...); empty for a scenario file
  /// Median and largest wall time of one planning decision, ms (empty when none). Wall-clock
  /// measurements: the only columns of episodes.csv that differ between two runs.
  std::optional<double> replan_wall_median_ms;
  std::optional<double> replan_wall_max_ms;  ///< see replan_wall_median_ms
  std::string line;                          ///< the CSV line as written (no newline)
};

/// Columns of an episodes.csv line.
inline constexpr std::size_t kEpisodeCsvColumns = 22;
/// The leading columns that are reproducible (the same bytes whatever the worker count,
/// resumes, shards or machine load); the ones after them (replan_wall_median_ms,
/// replan_wall_max_ms) are wall-clock measurements.
inline constexpr std::size_t kEpisodeCsvReproducibleColumns = 20;
/// The reproducible part of an episodes.csv line: its first kEpisodeCsvReproducibleColumns
/// columns (no trailing comma). Equal for every run of the same episode.
std::string reproducibleColumns(const std::string& line);

/// Reference walking speed of the BARN-style score, m/s (the walk's top forward speed in
/// kinematic fidelity is about this; BARN's own 2 m/s would floor every score at 0.125).
inline constexpr double kBarnReferenceSpeed_m_s = 0.3;

/// BARN-style score: reached ? OT / clip(t, 2 OT, 8 OT) : 0, with OT = straight start-goal
/// distance / kBarnReferenceSpeed_m_s (the straight line is a lower bound of any path's length).
double barnScore(bool reached, double time_to_goal_s, double straight_distance_m);

/// Header line of episodes.csv (no newline): arm, planner, scenario, start, seed, outcome,
/// time_to_goal_s, path_length_m, min_clearance_m, mean_clearance_m, contacts, time_stuck_s,
/// sim_time_s, camera_frames, barn_score, replans, behaviour, ball_to_goal_m, ball_post_contacts,
/// layout, replan_wall_median_ms, replan_wall_max_ms.
const std::string& episodesCsvHeader();
/// An EpisodeRow from a finished episode (fills `line` too).
EpisodeRow makeEpisodeRow(const ExperimentPlan& plan, const PlannedEpisode& e,
                          const scenarios::EpisodeResult& r);
/// Parses one episodes.csv line; throws ConfigError naming `origin` when malformed.
EpisodeRow parseEpisodeRow(const std::string& line, const std::string& origin);

/// Progress of a run, reported after every finished episode and about once a second.
struct ExperimentProgress {
  std::size_t total = 0;             ///< episodes in the plan
  std::size_t resumed = 0;           ///< found finished in DIR at the start
  std::size_t ran = 0;               ///< finished by this run
  std::size_t not_reached = 0;       ///< finished (this run or before) without reaching the goal
  std::size_t errors = 0;            ///< episodes whose worker failed (not recorded; rerun retries)
  std::size_t running = 0;           ///< workers running now
  double elapsed_s = 0.0;            ///< wall time of this run
  const EpisodeRow* last = nullptr;  ///< the episode that just finished (null on a tick)
  std::string last_error;            ///< message of the error that just happened
};

/// How to run.
struct RunOptions {
  std::filesystem::path dir;  ///< results directory (created)
  int jobs = 1;               ///< worker processes at once (>= 1)
  /// Polled between and during episodes (parent and workers); true stops the run.
  std::function<bool()> stop;
  /// Called with progress (in the parent process).
  std::function<void(const ExperimentProgress&)> progress;
  /// Sharding (a job array): run only the episodes whose canonical index i has
  /// i % shard_count == shard_index. 1 shard = everything.
  int shard_count = 1;
  int shard_index = 0;  ///< in [0, shard_count)
  /// Where per-episode path files go (empty: `dir`); shards of one experiment share one.
  std::filesystem::path paths_dir;
};

/// What a run left in DIR.
struct RunReport {
  std::vector<EpisodeRow> rows;     ///< every finished episode, canonical order
  std::size_t total = 0;            ///< episodes in the plan
  std::size_t resumed = 0;          ///< finished before this run
  std::size_t ran = 0;              ///< finished by this run
  std::vector<std::string> errors;  ///< one message per failed episode
  bool interrupted = false;         ///< the stop request ended the run
  /// True when every episode of the plan is in episodes.csv.
  bool complete() const { return rows.size() == total; }
};

/// One worker per online CPU (at least 1).
int defaultJobs();

/// Runs the plan's missing episodes into options.dir (see the file comment). Throws ConfigError
/// when DIR holds another experiment or an unreadable episodes.csv. Call it from a process that
/// has not rendered yet, or with LP_NUM_THREADS=0 set before its first render: Mesa's llvmpipe
/// keeps rasterizer threads in a process-wide screen that a forked worker would wait on forever.
RunReport runPlan(const ExperimentPlan& plan, const RunOptions& options);

/// The directory of shard `k` of `n` under an experiment's results directory (`shard_K_of_N`).
std::filesystem::path shardDirectory(const std::filesystem::path& dir, int k, int n);

/// Joins the shards found under `dir` (shard_*_of_N, all of one N) into dir/episodes.csv in
/// canonical order, as a single run's (reproducible columns equal byte for byte). Throws
/// ConfigError when `dir` has no shards, a shard holds another experiment or an older
/// episodes.csv format, the shards disagree on N, or an episode appears twice with different
/// reproducible columns (the first place's row is kept when only the wall-clock columns
/// differ). The report says how many episodes are missing (complete() false when some are).
RunReport mergeShards(const ExperimentPlan& plan, const std::filesystem::path& dir);

/// File of an episode's true path (x_m,y_m per pose sample) under `dir`.
std::filesystem::path episodePathFile(const std::filesystem::path& dir, const EpisodeRow& row);

}  // namespace turf::apps
