// `turf consistency`'s plan and report (issue 12 item 5): one arm per condition, each switch of
// the one table turning on only its own terms, ideal turning off what a scenario file turned on;
// the verdict compares reach rates with the ideal's Wilson interval; path metrics are zero
// against itself and positive for a displaced path.
#include "turf/apps/consistency.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/test_data.hpp"
#include "turf/core/atomic_file.hpp"

namespace turf::apps {
namespace {

namespace fs = std::filesystem;

scenarios::Scenario realistic() {
  return scenarios::loadScenario(std::string(TURF_SOURCE_DIR) + "/scenarios/slalom_realistic.yaml");
}

ExperimentPlan plan(const std::vector<std::uint64_t>& seeds = {1, 2}) {
  ConsistencySpec spec;
  spec.planner = "potential_field";
  spec.seeds = seeds;
  spec.starts = {"left"};
  spec.default_lut_path = testing::defaultLutPath();
  return consistencyPlan(realistic(), "text", spec);
}

const ExperimentArm& arm(const ExperimentPlan& p, const std::string& name) {
  for (const ExperimentArm& a : p.arms)
    if (a.name == name) return a;
  throw std::runtime_error("no arm " + name);
}

TEST(Consistency, OneArmPerConditionInOrder) {
  const ExperimentPlan p = plan();
  std::vector<std::string> names;
  for (const ExperimentArm& a : p.arms) names.push_back(a.name);
  std::vector<std::string> want{kIdealCondition};
  for (const RealismSwitch& sw : realismSwitches()) want.push_back(sw.name);
  want.push_back(kAllOnCondition);
  want.push_back(kViaBusCondition);
  EXPECT_EQ(names, want);
  EXPECT_GE(realismSwitches().size(), 4u);
  EXPECT_TRUE(arm(p, kViaBusCondition).via_bus);
  EXPECT_FALSE(arm(p, kIdealCondition).via_bus);
  // the conditions are part of the fingerprint
  EXPECT_NE(resolvedPlanText(p).find("condition turn_slip"), std::string::npos);
}

TEST(Consistency, IdealTurnsOffWhatTheFileTurnedOnAndEachSwitchOnlyItsOwn) {
  const ExperimentPlan p = plan();
  scenarios::Scenario ideal = realistic();
  ASSERT_TRUE(ideal.world.walk_realism.enabled());
  arm(p, kIdealCondition).adjust(ideal);
  EXPECT_FALSE(ideal.world.walk_realism.enabled());
  EXPECT_EQ(ideal.world.latency.camera_ticks, 0);
  EXPECT_EQ(ideal.world.latency.servo_delay_s, 0.0);

  scenarios::Scenario slip = realistic();
  arm(p, "turn_slip").adjust(slip);
  EXPECT_GT(slip.world.walk_realism.turn_slip, 0.0);
  EXPECT_EQ(slip.world.walk_realism.foot_length_std_m, 0.0);
  EXPECT_EQ(slip.world.latency.camera_ticks, 0);

  scenarios::Scenario camera = realistic();
  arm(p, "camera_latency").adjust(camera);
  EXPECT_FALSE(camera.world.walk_realism.enabled());
  EXPECT_EQ(camera.world.latency.camera_ticks, 3);
  EXPECT_EQ(camera.world.latency.servo_delay_s, 0.0);

  scenarios::Scenario all =
      scenarios::loadScenario(std::string(TURF_SOURCE_DIR) + "/scenarios/slalom.yaml");  // all off
  arm(p, kAllOnCondition).adjust(all);
  EXPECT_GT(all.world.walk_realism.foot_length_std_m, 0.0);
  EXPECT_GT(all.world.walk_realism.turn_slip, 0.0);
  EXPECT_GT(all.world.latency.camera_ticks, 0);
  EXPECT_GT(all.world.latency.servo_delay_s, 0.0);
}

EpisodeRow row(const std::string& condition, std::uint64_t seed, const std::string& outcome) {
  EpisodeRow r;
  r.arm = condition;
  r.planner = "potential_field";
  r.scenario = "slalom_realistic";
  r.start = "left";
  r.seed = seed;
  r.outcome = outcome;
  return r;
}

TEST(Consistency, ReportRowsVerdictAndPathMetrics) {
  const std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const ExperimentPlan p = plan(seeds);
  const fs::path dir = fs::temp_directory_path() / "turf_consistency_test";
  fs::remove_all(dir);
  std::vector<EpisodeRow> rows;
  for (const ExperimentArm& a : p.arms) {
    for (std::uint64_t s : seeds) {
      // ideal reaches 10/10; all_on only 2/10; the others 9/10
      const bool reached = a.name == kAllOnCondition ? s <= 2 : a.name == kIdealCondition || s > 1;
      rows.push_back(row(a.name, s, reached ? "reached" : "collision"));
      // all_on's paths are the ideal's shifted 0.1 m sideways
      const double dy = a.name == kAllOnCondition ? 0.1 : 0.0;
      std::string text = "x_m,y_m\n";
      for (int k = 0; k <= 10; ++k)
        text += std::to_string(0.3 * k) + "," + std::to_string(0.8 + dy) + "\n";
      fs::create_directories(episodePathFile(dir, rows.back()).parent_path());
      core::writeFileAtomically(episodePathFile(dir, rows.back()), text);
    }
  }
  const std::vector<ConsistencyRow> r = consistencyRows(p, rows, dir);
  ASSERT_EQ(r.size(), p.arms.size());
  EXPECT_EQ(r[0].outcomes.arm, kIdealCondition);
  EXPECT_EQ(r[0].outcomes.reached, 10);
  EXPECT_TRUE(r[0].within_ideal);
  EXPECT_NEAR(r[0].paths.dtw_mean_m, 0.0, 1e-9);
  for (const ConsistencyRow& c : r) {
    if (c.outcomes.arm == kAllOnCondition) {
      EXPECT_FALSE(c.within_ideal);  // 2/10 against ideal's [0.72, 1]
      EXPECT_NEAR(c.paths.hausdorff_m, 0.1, 1e-6);
      EXPECT_NEAR(c.paths.final_error_m, 0.1, 1e-6);
      EXPECT_EQ(c.paths.pairs, 10);
    } else {
      EXPECT_TRUE(c.within_ideal) << c.outcomes.arm;  // 9/10 lies inside [0.72, 1]
    }
  }
  const std::string md = consistencyMarkdown(p, r);
  EXPECT_NE(md.find("Does not hold: with every realism switch on the robot reached the goal 2/10"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| all_on | 10 | 2 | 8 |"), std::string::npos) << md;
  EXPECT_NE(consistencyJson(p, r).find("\"within_ideal_interval\": false"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace turf::apps
