// Roles and play (issue 9 item 5), built only on what the agent itself perceives: its own
// field pose (the placement it was told plus its odometry), the ball as its camera saw it (a
// belief with an age), and the field it knows (size, goals, which way its team attacks). Each
// role picks, every tick, a point for the planner to walk to (the planner still avoids what the
// grid shows) and where the head should look:
//  - striker: go to a point behind the ball on the line from the opponent goal through the
//    ball, then, lined up, walk through the ball toward the goal (a simple push; dribbling
//    improves it), re-approaching when the ball gets away;
//  - defender: stand on the line from its own goal to the ball, a set distance out of the goal;
//  - goalkeeper: stand on its goal line (a little in front), following the ball across the goal;
//  - all: look for the ball (head scan, then turn on the spot) when it has not been seen for a
//    while.
// Field frame: x toward the goal at the field's +x end, y left, origin at the centre spot.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "turf/core/params.hpp"
#include "turf/hal/pose2.hpp"

namespace turf::agents {

/// What an agent plays. None: the navigation task (walk to the configured goal). Dribbler: the
/// dribbling task (bring the ball to the configured goal, dribble.hpp).
enum class Role { None, Striker, Defender, Goalkeeper, Dribbler };

/// Printable name ("none", "striker", "defender", "goalkeeper", "dribbler").
const char* toString(Role r);

/// What an agent knows of the field (from the rules of the game, not from sensing).
struct FieldKnowledge {
  double length_m = 9.0;      ///< touchline length (between the goal lines)
  double width_m = 6.0;       ///< goal line length
  double goal_width_m = 2.6;  ///< inner width of a goal
  int attacks = +1;           ///< +1: the team attacks the goal at +x; -1: the one at -x
};

/// Parameters of the roles.
struct RoleParams {
  double behind_ball_m = 0.25;        ///< striker: approach point this far behind the ball
  double line_up_m = 0.12;            ///< striker: lined up when within this of the approach line
  double line_up_heading_rad = 0.45;  ///< striker: and facing the goal within this
  double push_through_m = 0.5;        ///< striker: then walk to this far beyond the ball
  double defender_distance_m = 1.5;   ///< defender: distance out of its goal along the ball line
  double keeper_line_m = 0.35;        ///< goalkeeper: distance in front of its goal line
  double keeper_span_m = 0.9;         ///< goalkeeper: stays within this of the goal's centre line
  double ball_lost_s = 2.5;           ///< the ball is searched for when unseen this long
  double ball_forget_s = 10.0;        ///< the belief is dropped when unseen this long
};

/// The declared role parameters (YAML `agent.roles`).
const core::ParamSchema<RoleParams>& roleParamSchema();

/// Where the agent believes the ball is.
struct BallBelief {
  bool known = false;                  ///< seen at least once and not forgotten
  Eigen::Vector2d in_field{0.0, 0.0};  ///< position, field frame, m
  double age_s = 0.0;                  ///< time since it was last seen, s
};

/// What a role wants this tick.
struct PlayDecision {
  Eigen::Vector2d target_in_field{0.0, 0.0};  ///< point for the planner, field frame
  bool stand_still = false;                   ///< stay where it is (a goalkeeper in place)
  bool search_ball = false;                   ///< the ball is lost: scan for it
  bool lined_up = false;                      ///< striker: pushing the ball now
  std::string phase;                          ///< what it is doing, for telemetry
};

/// The decision of `role` for a robot at `me` (field frame) with `ball` and `field`. Pure and
/// thread-safe.
PlayDecision decidePlay(Role role, const RoleParams& params, const FieldKnowledge& field,
                        const hal::Pose2& me, const BallBelief& ball);

}  // namespace turf::agents
