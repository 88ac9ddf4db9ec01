// Experiment files, forked workers, nothing lost and resume (issue 11): strict parsing with
// file:line:key errors, fingerprints, McNemar's exact p, and an interrupted-then-resumed run
// whose episodes.csv equals an uninterrupted run's byte for byte whatever the worker count.
#include "turf/apps/experiment_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "../support/test_data.hpp"
#include "turf/apps/experiment_plan.hpp"
#include "turf/apps/experiment_report.hpp"
#include "turf/scenarios/yaml_reader.hpp"

namespace turf::apps {
namespace {

namespace fs = std::filesystem;
using scenarios::ConfigError;

/// runPlan() forks its workers from the calling process. Mesa's llvmpipe keeps its rasterizer
/// threads in a process-wide screen, and a child forked after the parent rendered waits forever
/// for threads it does not have. The `turf` program never renders in the parent; this binary's
/// other tests do, so the whole binary renders on the calling thread (set before any test runs;
/// the images are the same, tested by the byte comparisons of episode outputs).
class SingleThreadedMesa : public ::testing::Environment {
 public:
  void SetUp() override { ::setenv("LP_NUM_THREADS", "0", 0); }
};
const ::testing::Environment* const kSingleThreadedMesa =
    ::testing::AddGlobalTestEnvironment(new SingleThreadedMesa);

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path tempDir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("turf_test_expt_" + name);
  fs::remove_all(dir);
  return dir;
}

/// Experiment text as if it were the file scenarios/NAME (so slalom.yaml resolves).
ExperimentPlan parse(const std::string& text) {
  return parseExperimentPlan(text, std::string(TURF_SOURCE_DIR) + "/scenarios/test_ab.yaml",
                             testing::defaultLutPath());
}

const char* kSmall =
    "name: tiny\n"
    "scenarios: [slalom.yaml]\n"
    "starts: [left]\n"
    "seeds: \"1-3\"\n"
    "duration_s: 1.5\n"
    "arms:\n"
    "  - {name: g, planner: go_to_goal}\n"
    "  - {name: pf, planner: potential_field, planner_params: {repulsion_range_m: 0.3}}\n";

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentPlan, ParsesArmsScenariosStartsSeeds) {
  const ExperimentPlan p = parse(kSmall);
  EXPECT_EQ(p.name, "tiny");
  ASSERT_EQ(p.arms.size(), 2u);
  EXPECT_EQ(p.arms[1].name, "pf");
  EXPECT_EQ(p.arms[1].planner, "potential_field");
  ASSERT_EQ(p.arms[1].planner_params.size(), 1u);
  EXPECT_EQ(p.arms[1].planner_params[0].key, "repulsion_range_m");
  EXPECT_EQ(p.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_TRUE(p.duration_s);
  EXPECT_DOUBLE_EQ(*p.duration_s, 1.5);
  const auto eps = planEpisodes(p);
  ASSERT_EQ(eps.size(), 6u);
  EXPECT_EQ(eps[3].arm, 1u);  // canonical order: arm, scenario, start, seed
  EXPECT_EQ(eps[3].seed, 1u);
}

TEST(ExperimentPlan, ShippedAbSlalomLoads) {
  const ExperimentPlan p = loadExperimentPlan(
      std::string(TURF_SOURCE_DIR) + "/scenarios/ab_slalom.yaml", testing::defaultLutPath());
  EXPECT_GE(p.arms.size(), 3u);
  EXPECT_EQ(planEpisodes(p).size(), p.arms.size() * 3 * 50);
  EXPECT_TRUE(isExperimentFile(std::string(TURF_SOURCE_DIR) + "/scenarios/ab_slalom.yaml"));
  EXPECT_FALSE(isExperimentFile(std::string(TURF_SOURCE_DIR) + "/scenarios/slalom.yaml"));
}

TEST(ExperimentPlan, ArmsMayRunABehaviour) {
  const ExperimentPlan p = loadExperimentPlan(
      std::string(TURF_SOURCE_DIR) + "/scenarios/ab_dribble.yaml", testing::defaultLutPath());
  ASSERT_EQ(p.arms.size(), 3u);
  for (const ExperimentArm& a : p.arms) {
    ASSERT_TRUE(a.behaviour.has_value()) << a.name;
    EXPECT_EQ(*a.behaviour, scenarios::Behaviour::Dribble);
  }
  EXPECT_EQ(planEpisodes(p).size(), 180u);  // 3 arms x 3 starts x 20 seeds
  // the behaviour is part of what the fingerprint hashes
  EXPECT_NE(resolvedPlanText(p).find("behaviour dribble"), std::string::npos);
  // an unknown behaviour, and dribbling on a scenario without a ball, are refused
  const std::string bad = std::string(kSmall).replace(
      std::string(kSmall).find("planner: go_to_goal}"), 20, "planner: go_to_goal, behaviour: fly}");
  EXPECT_NE(errorOf(bad).find("unknown behaviour 'fly'"), std::string::npos) << errorOf(bad);
  const std::string no_ball =
      std::string(kSmall).replace(std::string(kSmall).find("planner: go_to_goal}"), 20,
                                  "planner: go_to_goal, behaviour: dribble}");
  EXPECT_NE(errorOf(no_ball).find("needs a ball"), std::string::npos) << errorOf(no_ball);
}

TEST(ExperimentPlan, ShippedSpeedBenchmarkIsThreeHundredEpisodes) {
  const ExperimentPlan p = loadExperimentPlan(
      std::string(TURF_SOURCE_DIR) + "/scenarios/ab_speed.yaml", testing::defaultLutPath());
  ASSERT_EQ(p.arms.size(), 2u);
  EXPECT_EQ(p.arms[1].planner, "ompl_bitstar");
  EXPECT_EQ(planEpisodes(p).size(), 300u);  // 2 arms x 3 starts x 50 seeds
}

TEST(ExperimentPlan, RefusesUnknownKeysWithFileLineAndKey) {
  std::string e = errorOf(std::string(kSmall) + "sedes: 4\n");
  EXPECT_NE(e.find("test_ab.yaml:9:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'sedes'"), std::string::npos) << e;
  e = errorOf("scenarios: [slalom.yaml]\nseeds: 1\narms:\n  - {name: a, planer: go_to_goal}\n");
  EXPECT_NE(e.find("test_ab.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'arms[0].planer'"), std::string::npos) << e;
  e = errorOf("scenarios: [slalom.yaml]\nseeds: 1\narms:\n  - {planner: go_to_goal, nmae: x}\n");
  EXPECT_NE(e.find("unknown key 'arms[0].nmae'"), std::string::npos) << e;
  e = errorOf("scenarios: [slalom.yaml]\nseeds: 1\narms:\n  - {planner: no_such_planner}\n");
  EXPECT_NE(e.find("no_such_planner"), std::string::npos) << e;
  e = errorOf(
      "scenarios: [slalom.yaml]\nseeds: 1\narms:\n  - planner: potential_field\n"
      "    planner_params: {repulsion_rang_m: 0.3}\n");
  EXPECT_NE(e.find("repulsion_rang_m"), std::string::npos) << e;
  e = errorOf(
      "scenarios: [slalom.yaml]\nstarts: [nowhere]\nseeds: 1\narms: [{planner: go_to_goal}]\n");
  EXPECT_NE(e.find("nowhere"), std::string::npos) << e;
  e = errorOf("scenarios: [missing.yaml]\nseeds: 1\narms: [{planner: go_to_goal}]\n");
  EXPECT_NE(e.find("missing.yaml"), std::string::npos) << e;
  e = errorOf(
      "scenarios: [slalom.yaml]\nseeds: 1\narms: [{planner: go_to_goal}, {planner: go_to_goal}]\n");
  EXPECT_NE(e.find("duplicate arm name"), std::string::npos) << e;
}

const char* kLayouts =
    "scenarios:\n"
    "  - layouts: {base: slalom.yaml, count: 5, seed: 3, posts: 8, radius_m: [0.08, 0.12],\n"
    "              min_gap_m: 0.3, keep_out_m: 0.6, region_x_m: [0.5, 2.6],\n"
    "              region_y_m: [-1.5, 1.5], robot_radius_m: 0.15, path_check: true}\n"
    "seeds: 1\n"
    "arms: [{planner: go_to_goal}]\n";

TEST(ExperimentPlan, GeneratedLayoutsKeepGapsKeepOutAndAreRepeatable) {
  const ExperimentPlan p = parse(kLayouts);
  ASSERT_EQ(p.scenarios.size(), 5u);
  EXPECT_EQ(p.scenarios[0].label, "slalom_L000");
  EXPECT_EQ(planEpisodes(p).size(), 5u * 3);  // every start of the base scenario
  // the episodes.csv row names the layout (a file's row leaves it empty)
  const PlannedEpisode third_layout = planEpisodes(p).at(7);  // layout 2, its second start
  scenarios::EpisodeResult r;
  const EpisodeRow row = makeEpisodeRow(p, third_layout, r);
  EXPECT_EQ(row.layout, "L002");
  EXPECT_EQ(row.scenario, "slalom_L002");
  EXPECT_EQ(parseEpisodeRow(row.line, "test").layout, "L002");
  for (const PlanScenario& ps : p.scenarios) {
    std::vector<world::PostSpec> obstacles;
    for (const auto& q : ps.scenario.world.posts)
      if (!q.is_goalpost) obstacles.push_back(q);
    ASSERT_EQ(obstacles.size(), 8u);
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const auto& a = obstacles[i];
      EXPECT_GE(a.radius_m, 0.08);
      EXPECT_LE(a.radius_m, 0.12);
      EXPECT_GE((a.position_m - ps.scenario.goal_m).norm(), 0.6);
      for (const auto& [n, st] : ps.scenario.starts)
        EXPECT_GE((a.position_m - st.position()).norm(), 0.6);
      for (std::size_t j = i + 1; j < obstacles.size(); ++j)
        EXPECT_GE(
            (a.position_m - obstacles[j].position_m).norm() - a.radius_m - obstacles[j].radius_m,
            0.3 - 1e-9);
    }
  }
  EXPECT_EQ(planFingerprint(p), planFingerprint(parse(kLayouts)));  // same seed, same layouts
  EXPECT_NE(p.scenarios[0].text, p.scenarios[1].text);
  // a layout that cannot be drawn (posts cannot fit with that gap) is refused, not looped on
  std::string bad = kLayouts;
  bad.replace(bad.find("posts: 8"), 8, "posts: 90");
  const std::string e = errorOf(bad);
  EXPECT_NE(e.find("could not be drawn"), std::string::npos) << e;
  std::string typo = kLayouts;
  typo.replace(typo.find("min_gap_m"), 9, "min_gpa_m");
  EXPECT_NE(errorOf(typo).find("unknown key 'scenarios[0].layouts.min_gpa_m'"), std::string::npos)
      << errorOf(typo);
}

TEST(ExperimentPlan, FingerprintFollowsWhatDecidesResults) {
  const ExperimentPlan a = parse(kSmall);
  EXPECT_EQ(planFingerprint(a), planFingerprint(parse(kSmall)));
  ExperimentPlan b = a;
  b.seeds.push_back(4);
  EXPECT_NE(planFingerprint(a), planFingerprint(b));
  ExperimentPlan c = a;
  c.arms[1].planner_params[0].value = "0.25";
  EXPECT_NE(planFingerprint(a), planFingerprint(c));
  ExperimentPlan d = a;
  d.scenarios[0].text += "# edited\n";
  EXPECT_NE(planFingerprint(a), planFingerprint(d));
}

TEST(ExperimentReport, McNemarExactMatchesKnownValues) {
  EXPECT_NEAR(mcnemarExactP(6, 0), 0.03125, 1e-9);
  EXPECT_NEAR(mcnemarExactP(5, 0), 0.0625, 1e-9);
  EXPECT_NEAR(mcnemarExactP(9, 1), 0.021484375, 1e-9);
  EXPECT_NEAR(mcnemarExactP(2, 10), 0.0385742, 1e-6);
  EXPECT_DOUBLE_EQ(mcnemarExactP(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(3, 3), 1.0);
}

TEST(ExperimentReport, WilcoxonSignedRankMatchesHandCounts) {
  // all five positive: only 1 of 32 sign patterns is as extreme on each side
  EXPECT_NEAR(wilcoxonSignedRank({1, 2, 3, 4, 5}).p_value, 2.0 / 32, 1e-12);
  // rank 1 negative: W+ = 14; P(W+ >= 14) = 2/32
  const WilcoxonResult w = wilcoxonSignedRank({-1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(w.w_plus, 14.0);
  EXPECT_NEAR(w.p_value, 4.0 / 32, 1e-12);
  // zeros are dropped; ties share ranks (|d| = 2, 2 get rank 1.5 each)
  const WilcoxonResult t = wilcoxonSignedRank({0.0, 2.0, -2.0, 5.0});
  EXPECT_EQ(t.nonzero, 3);
  EXPECT_DOUBLE_EQ(t.w_plus, 4.5);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRank({}).p_value, 1.0);
  // large sample: normal approximation, a clear shift is significant, a symmetric one is not
  std::vector<double> shifted, symmetric;
  for (int i = 1; i <= 40; ++i) {
    shifted.push_back(i % 7 == 0 ? -0.1 * i : 0.1 * i);
    symmetric.push_back(i % 2 ? 0.1 * i : -0.1 * i);
  }
  EXPECT_LT(wilcoxonSignedRank(shifted).p_value, 0.001);
  EXPECT_GT(wilcoxonSignedRank(symmetric).p_value, 0.5);
}

TEST(ExperimentReport, BarnScoreIsClipped) {
  // straight 3 m at 0.3 m/s: OT = 10 s; times below 20 s score 0.5, above 80 s 0.125
  EXPECT_DOUBLE_EQ(barnScore(true, 5.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(barnScore(true, 40.0, 3.0), 0.25);
  EXPECT_DOUBLE_EQ(barnScore(true, 500.0, 3.0), 0.125);
  EXPECT_DOUBLE_EQ(barnScore(false, 5.0, 3.0), 0.0);
}

TEST(ExperimentReport, BootstrapIntervalOfTheMedian) {
  std::vector<double> v;
  for (int i = 1; i <= 41; ++i) v.push_back(static_cast<double>((i * 17) % 41));  // 0..40 shuffled
  const MedianInterval m = bootstrapMedian(v, 7);
  EXPECT_EQ(m.n, 41);
  EXPECT_DOUBLE_EQ(m.median, 20.0);
  EXPECT_LT(m.low, m.median);  // a spread sample gives an interval around its median
  EXPECT_GT(m.high, m.median);
  EXPECT_GT(m.low, 10.0);  // and not the whole range
  EXPECT_LT(m.high, 30.0);
  // deterministic for a seed; another seed resamples differently
  const MedianInterval again = bootstrapMedian(v, 7);
  EXPECT_EQ(again.low, m.low);
  EXPECT_EQ(again.high, m.high);
  // 2000 resamples make the interval nearly independent of the seed...
  const MedianInterval other = bootstrapMedian(v, 8);
  EXPECT_NEAR(other.low, m.low, 2.0);
  EXPECT_NEAR(other.high, m.high, 2.0);
  // ...but the seed is used: with 20 resamples of 40 distinct values two seeds differ
  std::vector<double> w;
  for (int i = 0; i < 40; ++i) w.push_back(std::sqrt(1.0 + i));
  const MedianInterval w7 = bootstrapMedian(w, 7, 20), w8 = bootstrapMedian(w, 8, 20);
  EXPECT_FALSE(w7.low == w8.low && w7.high == w8.high);
  // a narrower level gives a narrower interval
  const MedianInterval half = bootstrapMedian(v, 7, 2000, 0.5);
  EXPECT_GE(half.low, m.low);
  EXPECT_LE(half.high, m.high);
  EXPECT_LT(half.high - half.low, m.high - m.low);
  // the interval shrinks with n (about 1/sqrt(n)): the same uniform quantiles, 25 vs 400
  const auto uniform = [](int n) {
    std::vector<double> u;
    for (int i = 0; i < n; ++i) u.push_back((i + 0.5) / n);
    return u;
  };
  const MedianInterval small = bootstrapMedian(uniform(25), kBootstrapSeed);
  const MedianInterval large = bootstrapMedian(uniform(400), kBootstrapSeed);
  EXPECT_LT(large.high - large.low, 0.5 * (small.high - small.low));
  EXPECT_LT(large.low, 0.5);
  EXPECT_GT(large.high, 0.5);
  // degenerate samples
  const MedianInterval one = bootstrapMedian({3.5}, 1);
  EXPECT_DOUBLE_EQ(one.low, 3.5);
  EXPECT_DOUBLE_EQ(one.high, 3.5);
  EXPECT_TRUE(std::isnan(bootstrapMedian({}, 1).median));
  EXPECT_EQ(bootstrapMedian({}, 1).n, 0);
  EXPECT_THROW(bootstrapMedian(v, 1, 0), std::invalid_argument);
  EXPECT_THROW(bootstrapMedian(v, 1, 10, 1.0), std::invalid_argument);
}

TEST(ExperimentRun, EpisodeRowHasTheNewMetricsAndRoundTrips) {
  const ExperimentPlan plan = parse(kSmall);
  const PlannedEpisode e = planEpisodes(plan).at(4);  // arm pf, left, seed 2
  scenarios::EpisodeResult r;
  r.outcome = scenarios::Outcome::Stuck;
  r.path_length_m = 1.25;
  r.min_clearance_m = 0.05;
  r.mean_clearance_m = 0.31234;
  r.time_stuck_s = 5.125;
  r.sim_time_s = 14.0;
  r.replan_wall_s = {0.003, 0.001, 0.0025, 0.002};  // median 2.25 ms, max 3 ms
  const EpisodeRow row = makeEpisodeRow(plan, e, r);
  EXPECT_EQ(row.line,
            "pf,potential_field,slalom,left,2,stuck,,1.2500,0.0500,0.3123,0,5.125,14.000,0,0.0000,"
            "4,navigate,,0,,2.2500,3.0000");
  EXPECT_EQ(reproducibleColumns(row.line),
            "pf,potential_field,slalom,left,2,stuck,,1.2500,0.0500,0.3123,0,5.125,14.000,0,0.0000,"
            "4,navigate,,0,");
  const EpisodeRow back = parseEpisodeRow(row.line, "test");
  EXPECT_EQ(back.line, row.line);
  ASSERT_TRUE(back.mean_clearance_m.has_value());
  EXPECT_DOUBLE_EQ(*back.mean_clearance_m, 0.3123);
  EXPECT_DOUBLE_EQ(back.time_stuck_s, 5.125);
  EXPECT_EQ(back.replans, 4);
  EXPECT_DOUBLE_EQ(*back.replan_wall_median_ms, 2.25);
  EXPECT_DOUBLE_EQ(*back.replan_wall_max_ms, 3.0);
  // no obstacle post and no replan: empty cells, read back as absent
  r.mean_clearance_m = std::numeric_limits<double>::infinity();
  r.replan_wall_s.clear();
  const EpisodeRow bare = parseEpisodeRow(makeEpisodeRow(plan, e, r).line, "test");
  EXPECT_FALSE(bare.mean_clearance_m.has_value());
  EXPECT_EQ(bare.replans, 0);
  EXPECT_FALSE(bare.replan_wall_median_ms.has_value());
  EXPECT_FALSE(bare.replan_wall_max_ms.has_value());
  // a dribbling episode: the ball's distance and post contacts round-trip
  r.behaviour = "dribble";
  r.ball_to_goal_m = 0.2468;
  r.ball_post_contacts = 2;
  const EpisodeRow dribble = parseEpisodeRow(makeEpisodeRow(plan, e, r).line, "test");
  EXPECT_EQ(dribble.behaviour, "dribble");
  ASSERT_TRUE(dribble.ball_to_goal_m.has_value());
  EXPECT_DOUBLE_EQ(*dribble.ball_to_goal_m, 0.2468);
  EXPECT_EQ(dribble.ball_post_contacts, 2);
  // a row of the older 13-column format is refused
  EXPECT_THROW(
      parseEpisodeRow("g,go_to_goal,slalom,left,1,collision,,0.8,0.0,1,4.0,120,0.0", "old"),
      ConfigError);
}

TEST(ExperimentRun, InterruptedAndResumedEqualsUninterrupted) {
  const ExperimentPlan plan = parse(kSmall);
  // uninterrupted, two workers
  const fs::path full = tempDir("full");
  RunOptions o;
  o.dir = full;
  o.jobs = 2;
  const RunReport a = runPlan(plan, o);
  ASSERT_TRUE(a.errors.empty()) << a.errors.front();
  ASSERT_TRUE(a.complete());
  EXPECT_EQ(a.ran, 6u);
  writeReports(plan, a, full);
  EXPECT_TRUE(fs::exists(full / "summary.md"));
  EXPECT_TRUE(fs::exists(full / "summary.json"));
  EXPECT_GT(fs::file_size(full / "paths_slalom_left.png"), 1000u);
  EXPECT_GT(fs::file_size(full / "boxplots.png"), 1000u);
  const std::string log = readFile(full / "ompl_benchmark.log");
  EXPECT_EQ(log.rfind("turf version 0.1.0\nExperiment tiny\n", 0), 0u);
  EXPECT_NE(log.find("\n2 planners\ng\n"), std::string::npos);
  EXPECT_NE(readFile(full / "summary.md").find("McNemar"), std::string::npos);

  // one worker, stopped (injected, no signal) after two episodes were recorded
  const fs::path part = tempDir("part");
  std::size_t recorded = 0;
  RunOptions s;
  s.dir = part;
  s.jobs = 1;
  s.progress = [&](const ExperimentProgress& p) { recorded = p.resumed + p.ran; };
  s.stop = [&] { return recorded >= 2; };
  const RunReport b = runPlan(plan, s);
  EXPECT_TRUE(b.interrupted);
  EXPECT_EQ(b.rows.size(), 2u);
  // a torn last line (the process died mid-append) is dropped on resume
  {
    std::ofstream app(part / "episodes.csv", std::ios::app | std::ios::binary);
    app << "pf,potential_field,slalom,left,3,reac";
  }
  RunOptions r;
  r.dir = part;
  r.jobs = 2;
  const RunReport c = runPlan(plan, r);
  EXPECT_EQ(c.resumed, 2u);
  EXPECT_EQ(c.ran, 4u);
  ASSERT_TRUE(c.complete());
  // every row and every reproducible column equal; only the wall-clock columns may differ
  const auto reproducible = [](const std::string& text) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) out += reproducibleColumns(line) + "\n";
    return out;
  };
  EXPECT_EQ(reproducible(readFile(part / "episodes.csv")),
            reproducible(readFile(full / "episodes.csv")));
  EXPECT_EQ(readFile(part / "episodes.csv").rfind(episodesCsvHeader() + "\n", 0), 0u);

  // nothing left to run
  const RunReport d = runPlan(plan, r);
  EXPECT_EQ(d.ran, 0u);
  EXPECT_EQ(d.resumed, 6u);

  // a changed experiment in the same directory is refused
  ExperimentPlan other = plan;
  other.seeds.push_back(4);
  EXPECT_THROW(runPlan(other, r), ConfigError);

  // a directory of this experiment whose episodes.csv has an older format is refused, not mixed
  const fs::path old_dir = tempDir("old_format");
  fs::create_directories(old_dir);
  fs::copy_file(full / "experiment.fingerprint", old_dir / "experiment.fingerprint");
  {
    std::ofstream csv(old_dir / "episodes.csv", std::ios::binary);
    csv << "arm,planner,scenario,start,seed,outcome,time_to_goal_s,path_length_m,min_clearance_m,"
           "contacts,sim_time_s,camera_frames,barn_score\n";
  }
  RunOptions old_opts;
  old_opts.dir = old_dir;
  try {
    runPlan(plan, old_opts);
    ADD_FAILURE() << "an older episodes.csv was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not an episodes.csv of this turf version"),
              std::string::npos)
        << e.what();
  }

  // the summary has bootstrap intervals of the medians and says how they were made
  const std::string md = readFile(full / "summary.md");
  EXPECT_NE(md.find("percentile-bootstrap 95% intervals (2000 resamples, seed 11)"),
            std::string::npos);
  EXPECT_NE(md.find("median mean clearance m (95% CI)"), std::string::npos);
  const std::string json = readFile(full / "summary.json");
  EXPECT_NE(json.find("\"bootstrap95\""), std::string::npos);
  EXPECT_NE(json.find("\"median_mean_clearance_m\""), std::string::npos);
}

}  // namespace
}  // namespace turf::apps
