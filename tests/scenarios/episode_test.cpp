// Integration: headless slalom episodes through the whole stack (world, HAL, agent, walk).
#include "turf/scenarios/episode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "../support/test_data.hpp"
#include "turf/scenarios/episode_outputs.hpp"
#include "turf/scenarios/yaml_reader.hpp"

namespace turf::scenarios {
namespace {

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

EpisodeOptions withTable() {
  EpisodeOptions o;
  o.overrides.default_lut_path = testing::defaultLutPath();
  return o;
}

std::filesystem::path tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("turf_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(Episode, ShortSlalomRunAdvancesAndWritesOutputs) {
  const Scenario s = defaultScenario();
  EpisodeOptions o = withTable();
  o.start = "left";
  o.duration_s = 3.0;
  o.frame_interval_s = 1.0;
  const EpisodeResult r = runEpisode(s, o);
  EXPECT_EQ(r.outcome, Outcome::Timeout);
  ASSERT_FALSE(r.poses.empty());
  EXPECT_GT(r.poses.back().truth.x_m, 0.3);  // walked forward because its legs moved
  EXPECT_NEAR(r.poses.back().truth.y_m, 0.8, 0.15);
  EXPECT_GT(r.path_length_m, 0.3);
  EXPECT_GE(r.camera_frames, 85);  // 30 Hz for 3 s
  EXPECT_GE(r.frames.size(), 2u);

  const auto dir = tempDir("short");
  writeEpisodeOutputs(s, r, dir);
  const std::string log = readFile(dir / "pose_log.csv");
  EXPECT_EQ(log.rfind("t_s,x_m,y_m,heading_rad,odom_x_m,odom_y_m,odom_heading_rad\n", 0), 0u);
  const long rows = std::count(log.begin(), log.end(), '\n') - 1;
  EXPECT_NEAR(rows, 3.0 * 8 + 1, 2);  // 8 Hz
  EXPECT_GT(std::filesystem::file_size(dir / "path.png"), 1000u);
  EXPECT_TRUE(std::filesystem::exists(dir / "result.json"));
  EXPECT_FALSE(std::filesystem::is_empty(dir / "frames"));
}

TEST(Episode, GoToGoalFromCentreHitsThePostAtOnePointSix) {
  EpisodeOptions o = withTable();
  o.start = "center";
  const EpisodeResult r = runEpisode(defaultScenario(), o);
  EXPECT_EQ(r.outcome, Outcome::Collision) << resultLine(r);
  EXPECT_GE(r.contacts, 1);
  ASSERT_FALSE(r.contact_log.empty());
  EXPECT_EQ(r.contact_log.front().kind, world::ContactKind::RobotPost);
  // The post at (1.6, 0): contact point within its radius plus a margin.
  EXPECT_NEAR(r.contact_log.front().point_m.x(), 1.5, 0.15);
  EXPECT_LT(r.min_clearance_m, 0.01);
}

TEST(Episode, SameSeedGivesTheSamePoseLogByteForByte) {
  const Scenario s = defaultScenario();
  EpisodeOptions o = withTable();
  o.start = "right";
  o.seed = 42;
  o.duration_s = 2.0;
  const auto a = tempDir("det_a");
  const auto b = tempDir("det_b");
  writeEpisodeOutputs(s, runEpisode(s, o), a);
  writeEpisodeOutputs(s, runEpisode(s, o), b);
  EXPECT_EQ(readFile(a / "pose_log.csv"), readFile(b / "pose_log.csv"));
  EXPECT_FALSE(readFile(a / "pose_log.csv").empty());
}

/// A pose log at 8 Hz: x(t) from `x_of_t`, y = 0, heading from `heading_of_t`.
std::vector<PoseSample> poseLog(double duration_s, const std::function<double(double)>& x_of_t,
                                const std::function<double(double)>& heading_of_t = {}) {
  std::vector<PoseSample> log;
  for (int k = 0; k * 0.125 <= duration_s + 1e-9; ++k) {
    PoseSample p;
    p.t_s = k * 0.125;
    p.truth.x_m = x_of_t(p.t_s);
    p.truth.heading_rad = heading_of_t ? heading_of_t(p.t_s) : 0.0;
    log.push_back(p);
  }
  return log;
}

TEST(Episode, TimeStuckIsTheUnionOfStillWindows) {
  // 1 m/s (samples 0.125 m apart, beyond the 0.1 m radius), a 3 s stop from t = 2 to 5, moving
  // again: exactly the stop counts
  const auto stop3 = [](double t) { return t < 2.0 ? t : t < 5.0 ? 2.0 : 2.0 + (t - 5.0); };
  EXPECT_NEAR(timeStuck(poseLog(7.0, stop3)), 3.0, 1e-9);
  // a 1.5 s stop is shorter than the 2 s window: no time stuck
  const auto stop15 = [](double t) { return t < 2.0 ? t : t < 3.5 ? 2.0 : 2.0 + (t - 3.5); };
  EXPECT_DOUBLE_EQ(timeStuck(poseLog(6.0, stop15)), 0.0);
  // never moving: the whole log; turning on the spot does not count as progress
  EXPECT_NEAR(timeStuck(poseLog(4.0, [](double) { return 0.5; })), 4.0, 1e-9);
  EXPECT_NEAR(timeStuck(poseLog(
                  4.0, [](double) { return 0.5; }, [](double t) { return t; })),
              4.0, 1e-9);
  // walking steadily at 0.1 m/s (0.2 m per 2 s window, twice the radius) is progress
  EXPECT_DOUBLE_EQ(timeStuck(poseLog(6.0, [](double t) { return 0.1 * t; })), 0.0);
  // a stop cut short by the end of the log (1 s) is not a complete window
  EXPECT_DOUBLE_EQ(timeStuck(poseLog(3.0, [](double t) { return std::min(t, 2.0); })), 0.0);
  // shorter windows and a wider radius are the caller's choice
  EXPECT_NEAR(timeStuck(poseLog(6.0, stop15), {1.0, 0.10}), 1.5, 1e-9);
  EXPECT_TRUE(timeStuck({}) == 0.0);
}

TEST(Episode, MeanClearanceIsTheTimeAverageOfTheJudgedClearance) {
  // the runner's own loop with the referee, watched tick by tick through the public world
  const Scenario s = defaultScenario();
  const hal::Pose2 start = findStart(s, "left");
  AgentOverrides o;
  o.default_lut_path = testing::defaultLutPath();
  o.planner = "go_to_goal";
  SimBackend backend(episodeWorld(s, start), 1);
  EpisodeLimits limits = s.limits;
  limits.duration_s = 2.0;
  Referee referee(limits, {RobotTask{s.goal_m}});
  RunOptions ro;
  ro.duration_s = limits.duration_s;
  ro.starts = {start};
  ro.mover_walk = s.agent.walk;
  Runner runner(backend, {makeAgentConfig(s, start, o, 1)}, ro, &referee);
  double sum_m = 0.0, lo_m = 1e9, hi_m = -1e9;
  int ticks = 0;
  runner.onTick([&](const Runner& r) {
    const double c = r.backend().world()->clearanceToPosts(0);
    sum_m += c;
    lo_m = std::min(lo_m, c);
    hi_m = std::max(hi_m, c);
    ++ticks;
  });
  const RunResult run = runner.run();
  const RobotRecord& rec = referee.records().at(0);
  ASSERT_EQ(rec.outcome, Outcome::Timeout);  // judged on every tick of the run
  ASSERT_GT(ticks, 100);
  EXPECT_GT(hi_m - lo_m, 0.01);                            // the clearance changed while it walked
  EXPECT_NEAR(rec.mean_clearance_m, sum_m / ticks, 1e-9);  // equal steps: the plain average
  EXPECT_DOUBLE_EQ(rec.min_clearance_m, lo_m);
  EXPECT_GT(rec.mean_clearance_m, rec.min_clearance_m);
  // a go-to-goal agent decides afresh on every tick: one replan time per tick
  EXPECT_EQ(static_cast<long>(run.robots.at(0).telemetry.replan_wall_s.size()), ticks);
}

TEST(Episode, ResultCarriesMeanClearanceTimeStuckAndReplanTimes) {
  EpisodeOptions o = withTable();
  o.start = "center";
  o.overrides.planner = "potential_field";
  o.duration_s = 3.0;
  const EpisodeResult r = runEpisode(defaultScenario(), o);
  EXPECT_GE(r.mean_clearance_m, r.min_clearance_m);
  EXPECT_LT(r.mean_clearance_m, 5.0);
  EXPECT_DOUBLE_EQ(r.time_stuck_s, timeStuck(r.poses));
  ASSERT_FALSE(r.replan_wall_s.empty());
  for (const double s : r.replan_wall_s) EXPECT_GT(s, 0.0);
}

TEST(Episode, UnknownStartIsAConfigError) {
  EpisodeOptions o = withTable();
  o.start = "nowhere";
  EXPECT_THROW(runEpisode(defaultScenario(), o), ConfigError);
}

}  // namespace
}  // namespace turf::scenarios
