// The one judge (issue 8 item 3): rules over ground truth and the world's contact events, for N
// robots, used by every runner (turf run, experiment, perception-eval, matches). Per robot:
// reached (true position within the goal tolerance), collision (a robot link touched a post,
// goalpost, soccer goal or another robot), fell, stuck (no progress toward the goal within a
// window, judged on truth with planning::StuckDetector) and timeout; with the metrics of the
// episode (time to goal, true path length, minimum and time-averaged clearance to obstacle posts,
// contacts).
// Agents never read it.
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "turf/planning/stuck_detector.hpp"
#include "turf/scenarios/runner.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/world/world.hpp"

namespace turf::scenarios {

/// How a robot's episode ended.
enum class Outcome {
  Reached,       ///< within the goal tolerance
  Collision,     ///< touched a post, goalpost, goal or robot
  Stuck,         ///< no progress within the stuck window
  Fell,          ///< the torso tipped over
  Timeout,       ///< time ran out
  PhysicsError,  ///< the physics blew up (NaN or a body left the world); the run ends
};

/// Printable outcome name ("reached", "collision", "stuck", "fell", "timeout", "physics_error").
const char* toString(Outcome o);
/// Writes toString(o) (so test failures print "collision", not bytes).
std::ostream& operator<<(std::ostream& os, Outcome o);
/// Printable contact kind ("robot_post", "robot_robot", ...).
const char* toString(world::ContactKind k);
/// True for contacts that count as a robot's collision (robot with post, goalpost, soccer goal
/// or robot; not with the ball).
bool isCollision(world::ContactKind k);

/// What one robot is asked to do. A robot without a goal is watched (metrics, contacts, falls)
/// but never "reaches" or gets "stuck".
struct RobotTask {
  std::optional<Eigen::Vector2d> goal_m;  ///< goal in the scenario frame
  /// Dribbling: the ball, not the robot, must reach the goal (within the limits'
  /// ball_goal_tolerance_m, at rest); progress (stuck) is judged on the ball too.
  bool ball_to_goal = false;
};

/// The judgement and metrics of one robot.
struct RobotRecord {
  std::optional<Outcome> outcome;                ///< set once decided
  double ended_s = 0.0;                          ///< simulation time of the decision
  std::optional<double> time_to_goal_s;          ///< when reached
  double path_length_m = 0.0;                    ///< true path of the torso on the ground
  double min_clearance_m = 0.0;                  ///< smallest footprint clearance to obstacle posts
  int contacts = 0;                              ///< collisions begun (isCollision kinds)
  std::vector<world::ContactEvent> contact_log;  ///< every contact event involving the robot
  /// Dribbling: ball-post contacts begun while the robot's episode ran (posts and goalposts;
  /// counted apart from the robot's own collisions, as the SPL 2021 obstacle challenge does).
  int ball_post_contacts = 0;
  double ball_to_goal_m = 0.0;  ///< dribbling: the ball's distance to the goal at the end
  /// Time-averaged footprint clearance to obstacle posts over the judged steps (each step's
  /// clearance weighted by the step's duration), m; +infinity when there is no obstacle post.
  double mean_clearance_m = 0.0;
};

/// The referee of navigation episodes. Not thread-safe; one per run.
class Referee final : public Judge {
 public:
  /// Judges robots 0..tasks.size()-1 by `limits` (robots after them, e.g. movers, are only
  /// the others in contacts).
  Referee(const EpisodeLimits& limits, std::vector<RobotTask> tasks);

  /// Takes the robots' initial truth (call once, before the first step).
  void begin(world::World& world) override;
  /// Judges the step that just ended: truth, new contacts, outcomes. Places nothing.
  void observe(world::World& world, std::vector<Placement>& placed) override;
  /// Judges the step that just ended, read-only.
  void observe(const world::World& world);
  /// Ends every undecided robot with Timeout at `time_s`.
  void timeoutAt(double time_s) override;
  /// True when every robot has an outcome.
  bool finished() const override;
  /// Per-robot judgements and metrics.
  const std::vector<RobotRecord>& records() const { return records_; }
  /// Contact events of the run that involve no robot (ball with posts or goals).
  const std::vector<world::ContactEvent>& otherContacts() const { return other_contacts_; }

 private:
  void decide(int i, Outcome o, double t);
  void updateMeanClearance(std::size_t i, double t, double clearance_m);

  EpisodeLimits limits_;
  std::vector<RobotTask> tasks_;
  std::vector<RobotRecord> records_;
  std::vector<planning::StuckDetector> progress_;
  std::vector<hal::Pose2> last_truth_;
  std::vector<double> last_time_s_;        // time of each robot's last judged step
  std::vector<double> clearance_sum_m_s_;  // integral of clearance over judged time
  std::vector<double> clearance_time_s_;   // judged time
  std::vector<world::ContactEvent> other_contacts_;
};

}  // namespace turf::scenarios
