// Dribbling as a task (issue 10 item 4): the scenario's `behaviour` and per-start ball, the
// referee judging the ball (at rest within ball_goal_tolerance_m) and counting ball-post contacts
// apart from the robot's, and the shipped slalom_dribble.yaml through the whole stack.
#include <gtest/gtest.h>

#include <string>

#include "../support/test_data.hpp"
#include "turf/scenarios/episode.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/scenarios/wiring.hpp"

namespace turf::scenarios {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "d.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// An open course with one post and the ball placed per start.
std::string course(const std::string& ball_at, const std::string& extra = "") {
  return "name: d\ngoal: [3.0, 0.0]\nstarts: {a: {at: [0, 0], ball: " + ball_at +
         "}}\nposts:\n  - {at: [1.0, 0.6]}\nball: {at: [0.3, 0.0]}\n"
         "episode: {duration_s: 1.0}\n" +
         extra;
}

EpisodeOptions options() {
  EpisodeOptions o;
  o.overrides.default_lut_path = testing::defaultLutPath();
  return o;
}

TEST(DribbleScenario, BehaviourAndPerStartBallAreRead) {
  const Scenario s = parseScenario(course("[0.5, 0.1]", "behaviour: dribble\n"), "d.yaml");
  EXPECT_EQ(s.behaviour, Behaviour::Dribble);
  ASSERT_EQ(s.start_balls.count("a"), 1u);
  EXPECT_DOUBLE_EQ(s.start_balls.at("a").x(), 0.5);
  EXPECT_DOUBLE_EQ(s.start_balls.at("a").y(), 0.1);
  EXPECT_EQ(parseScenario(course("[0.5, 0.1]"), "d.yaml").behaviour, Behaviour::Navigate);
  const agents::AgentConfig c = makeAgentConfig(s, s.starts.at("a"), options().overrides, 1);
  EXPECT_EQ(c.role, agents::Role::Dribbler);
}

TEST(DribbleScenario, BadBehavioursAndBallsAreRefusedWithTheKey) {
  EXPECT_NE(errorOf(course("[0.5, 0]", "behaviour: juggle\n")).find("unknown behaviour 'juggle'"),
            std::string::npos);
  EXPECT_NE(errorOf(course("[0.5, 0]", "behaviour: juggle\n")).find("behaviour"),
            std::string::npos);
  // a start that places a ball in a scenario without one
  const std::string no_ball =
      "name: d\ngoal: [3, 0]\nstarts: {a: {at: [0, 0], ball: [0.3, 0]}}\nball: {present: false}\n";
  EXPECT_NE(errorOf(no_ball).find("has none"), std::string::npos);
  const std::string dribble_no_ball =
      "name: d\ngoal: [3, 0]\nstarts: {a: {at: [0, 0]}}\nbehaviour: dribble\n";
  EXPECT_NE(errorOf(dribble_no_ball).find("dribbling needs a ball"), std::string::npos);
  // the ball off the carpet is refused like any position
  EXPECT_NE(errorOf(course("[40, 0]")).find("starts.a"), std::string::npos);
  // an override asking a ball-less scenario to dribble
  AgentOverrides o = options().overrides;
  EXPECT_NO_THROW(makeAgentConfig(defaultScenario(), {}, o, 1));
  o.behaviour = Behaviour::Dribble;
  try {
    makeAgentConfig(defaultScenario(), {}, o, 1);
    ADD_FAILURE() << "dribbling without a ball was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a ball"), std::string::npos) << e.what();
  }
}

TEST(DribbleScenario, TheRefereeJudgesTheBallNotTheRobot) {
  // the ball already rests within 0.3 m of the goal; the robot is 3 m away
  const Scenario s = parseScenario(course("[2.85, 0.1]", "behaviour: dribble\n"), "d.yaml");
  const EpisodeResult dribble = runEpisode(s, options());
  EXPECT_EQ(dribble.outcome, Outcome::Reached);
  ASSERT_TRUE(dribble.ball_to_goal_m.has_value());
  EXPECT_NEAR(*dribble.ball_to_goal_m, 0.180, 0.01);
  EXPECT_EQ(dribble.behaviour, "dribble");
  // the same world as a navigation task: the robot itself has not arrived
  EpisodeOptions o = options();
  o.overrides.behaviour = Behaviour::Navigate;
  const EpisodeResult navigate = runEpisode(s, o);
  EXPECT_EQ(navigate.outcome, Outcome::Timeout);
  EXPECT_FALSE(navigate.ball_to_goal_m.has_value());
}

TEST(DribbleScenario, BallPostContactsAreCountedApartFromTheRobots) {
  // the ball starts touching the post at (1.0, 0.6) (0.1 + 0.075 m apart, less 5 mm)
  const Scenario s = parseScenario(course("[1.0, 0.43]", "behaviour: dribble\n"), "d.yaml");
  const EpisodeResult r = runEpisode(s, options());
  EXPECT_GE(r.ball_post_contacts, 1);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_NE(r.outcome, Outcome::Collision);
}

TEST(DribbleScenario, TheShippedSlalomDribbleBringsTheBallToTheGoal) {
  const Scenario s = loadScenario(std::string(TURF_SOURCE_DIR) + "/scenarios/slalom_dribble.yaml");
  EpisodeOptions o = options();
  o.start = "center";
  o.seed = 1;
  const EpisodeResult r = runEpisode(s, o);
  EXPECT_EQ(r.outcome, Outcome::Reached);
  ASSERT_TRUE(r.ball_to_goal_m.has_value());
  EXPECT_LE(*r.ball_to_goal_m, s.limits.ball_goal_tolerance_m);
  EXPECT_EQ(r.contacts, 0);
  // the ball was moved by the robot from 0.3 m ahead of the start: its track ends near the goal
  ASSERT_FALSE(r.poses.empty());
  ASSERT_TRUE(r.poses.front().ball_m.has_value());
  EXPECT_NEAR(r.poses.front().ball_m->x(), 0.3, 0.02);
  EXPECT_GT(r.poses.back().ball_m->x(), 2.6);
}

}  // namespace
}  // namespace turf::scenarios
