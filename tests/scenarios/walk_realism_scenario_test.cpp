// The walk_realism: and latency: sections (issue 12 item 3): presets and maps load into the
// world spec, bad values are refused with file, line and key, and through a whole episode the
// agent's odometry drifts from the truth with realism on and follows it with realism off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "../support/test_data.hpp"
#include "turf/scenarios/episode.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/world/world_params.hpp"

namespace turf::scenarios {
namespace {

const std::string kMinimal = "name: t\ngoal: [3, 0]\nstarts:\n  a: {at: [0, 0]}\n";

std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "bad.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(WalkRealismScenario, OffByDefaultPresetsAndMapsLoad) {
  const Scenario plain = parseScenario(kMinimal, "t.yaml");
  EXPECT_FALSE(plain.world.walk_realism.enabled());
  EXPECT_EQ(plain.world.latency.camera_ticks, 0);
  EXPECT_EQ(plain.world.latency.servo_delay_s, 0.0);

  const Scenario preset =
      parseScenario(kMinimal + "walk_realism: realistic\nlatency: realistic\n", "t.yaml");
  EXPECT_EQ(preset.world.walk_realism.turn_slip, world::walkRealismPreset("realistic")->turn_slip);
  EXPECT_GT(preset.world.walk_realism.foot_length_std_m, 0.0);
  EXPECT_EQ(preset.world.latency.camera_ticks, 3);

  const Scenario map =
      parseScenario(kMinimal +
                        "walk_realism: {preset: realistic, turn_slip: 0.5, foot_turn_std_deg: 2}\n"
                        "latency: {servo_delay_s: 0.02}\n",
                    "t.yaml");
  EXPECT_EQ(map.world.walk_realism.turn_slip, 0.5);
  EXPECT_NEAR(map.world.walk_realism.foot_turn_std_rad, 2.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_EQ(map.world.walk_realism.foot_length_std_m,
            world::walkRealismPreset("realistic")->foot_length_std_m);
  EXPECT_EQ(map.world.latency.camera_ticks, 0);
  EXPECT_EQ(map.world.latency.servo_delay_s, 0.02);
}

TEST(WalkRealismScenario, BadValuesAreRefusedWithLineAndKey) {
  const std::string range = errorOf(kMinimal + "walk_realism: {foot_width_std_m: 0.2}\n");
  EXPECT_NE(range.find("bad.yaml:5:"), std::string::npos) << range;
  EXPECT_NE(range.find("walk_realism.foot_width_std_m"), std::string::npos) << range;
  const std::string unknown = errorOf(kMinimal + "walk_realism: {slip: 0.2}\n");
  EXPECT_NE(unknown.find("unknown key 'walk_realism.slip'"), std::string::npos) << unknown;
  const std::string name = errorOf(kMinimal + "latency: {preset: slow}\n");
  EXPECT_NE(name.find("latency.preset"), std::string::npos) << name;
  const std::string negative = errorOf(kMinimal + "latency: {servo_delay_s: -1}\n");
  EXPECT_NE(negative.find("latency.servo_delay_s"), std::string::npos) << negative;
  const std::string ticks = errorOf(kMinimal + "latency: {camera_ticks: 1.5}\n");
  EXPECT_NE(ticks.find("latency.camera_ticks"), std::string::npos) << ticks;
}

/// Largest distance between the true and the odometry track of a short episode.
double maxDrift(const Scenario& s, std::uint64_t seed) {
  EpisodeOptions o;
  o.seed = seed;
  o.duration_s = 8.0;
  o.overrides.planner = "go_to_goal";
  o.overrides.default_lut_path = testing::defaultLutPath();
  const EpisodeResult r = runEpisode(s, o);
  double worst = 0.0;
  for (const PoseSample& p : r.poses)
    worst = std::max(worst, (p.truth.position() - p.odometry.position()).norm());
  return worst;
}

TEST(WalkRealismScenario, OdometryDriftsFromTheTruthOnlyWithRealismOn) {
  const std::string dir = std::string(TURF_SOURCE_DIR) + "/scenarios/";
  const Scenario ideal = loadScenario(dir + "slalom.yaml");
  const Scenario realistic = loadScenario(dir + "slalom_realistic.yaml");
  EXPECT_TRUE(realistic.world.walk_realism.enabled());
  EXPECT_LT(maxDrift(ideal, 3), 0.01);
  EXPECT_GT(maxDrift(realistic, 3), 0.02);
}

}  // namespace
}  // namespace turf::scenarios
