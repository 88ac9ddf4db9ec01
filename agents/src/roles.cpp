// Roles and play (see roles.hpp).
#include "turf/agents/roles.hpp"

#include <algorithm>
#include <cmath>

namespace turf::agents {
namespace {

PlayDecision striker(const RoleParams& p, const FieldKnowledge& f, const hal::Pose2& me,
                     const BallBelief& ball) {
  PlayDecision d;
  const Eigen::Vector2d goal(f.attacks * 0.5 * f.length_m, 0.0);
  Eigen::Vector2d to_goal = goal - ball.in_field;
  if (to_goal.norm() < 1e-6) to_goal = Eigen::Vector2d(f.attacks, 0.0);
  to_goal.normalize();
  const Eigen::Vector2d behind = ball.in_field - p.behind_ball_m * to_goal;
  // lined up: near the line behind the ball, not past it, facing the goal
  const Eigen::Vector2d rel = me.position() - ball.in_field;
  const double along = rel.dot(to_goal);  // negative: behind the ball
  const double across = std::abs(rel.x() * to_goal.y() - rel.y() * to_goal.x());
  const double heading_error =
      std::abs(hal::wrapAngle(me.heading_rad - std::atan2(to_goal.y(), to_goal.x())));
  d.lined_up = along < 0.05 && along > -(p.behind_ball_m + 0.25) && across < p.line_up_m &&
               heading_error < p.line_up_heading_rad;
  if (d.lined_up) {
    d.target_in_field = ball.in_field + p.push_through_m * to_goal;
    d.phase = "push";
  } else {
    d.target_in_field = behind;
    d.phase = "approach";
  }
  return d;
}

PlayDecision defender(const RoleParams& p, const FieldKnowledge& f, const BallBelief& ball) {
  PlayDecision d;
  const Eigen::Vector2d own_goal(-f.attacks * 0.5 * f.length_m, 0.0);
  Eigen::Vector2d dir = ball.in_field - own_goal;
  const double distance = dir.norm();
  if (distance < 1e-6) dir = Eigen::Vector2d(f.attacks, 0.0);
  dir.normalize();
  d.target_in_field = own_goal + std::min(p.defender_distance_m, 0.8 * distance) * dir;
  d.phase = "cover";
  return d;
}

PlayDecision goalkeeper(const RoleParams& p, const FieldKnowledge& f, const BallBelief& ball) {
  PlayDecision d;
  const double x = -f.attacks * (0.5 * f.length_m - p.keeper_line_m);
  const double y = std::clamp(ball.in_field.y(), -p.keeper_span_m, p.keeper_span_m);
  d.target_in_field = {x, y};
  d.phase = "guard";
  return d;
}

}  // namespace

const char* toString(Role r) {
  switch (r) {
    case Role::None:
      return "none";
    case Role::Striker:
      return "striker";
    case Role::Defender:
      return "defender";
    case Role::Goalkeeper:
      return "goalkeeper";
    case Role::Dribbler:
      return "dribbler";
  }
  return "?";
}

PlayDecision decidePlay(Role role, const RoleParams& p, const FieldKnowledge& f,
                        const hal::Pose2& me, const BallBelief& ball) {
  if (!ball.known || ball.age_s > p.ball_lost_s) {
    PlayDecision d;
    d.search_ball = true;
    d.stand_still = true;
    d.target_in_field = me.position();
    d.phase = "search";
    // a goalkeeper keeps its post while searching
    if (role == Role::Goalkeeper) {
      d = goalkeeper(p, f, BallBelief{true, {0.0, 0.0}, 0.0});
      d.search_ball = true;
      d.phase = "search";
    }
    return d;
  }
  switch (role) {
    case Role::Striker:
      return striker(p, f, me, ball);
    case Role::Defender:
      return defender(p, f, ball);
    case Role::Goalkeeper:
      return goalkeeper(p, f, ball);
    case Role::None:
    case Role::Dribbler:  // the agent drives dribbling itself (dribble.hpp)
      break;
  }
  PlayDecision d;
  d.stand_still = true;
  d.target_in_field = me.position();
  return d;
}

const core::ParamSchema<RoleParams>& roleParamSchema() {
  static const core::ParamSchema<RoleParams> s = [] {
    core::ParamSchema<RoleParams> p;
    p.real("behind_ball_m", &RoleParams::behind_ball_m, "m", 0.05, 1.0,
           "striker: approach point behind the ball")
        .real("line_up_m", &RoleParams::line_up_m, "m", 0.02, 0.5,
              "striker: lined up within this of the approach line")
        .degrees("line_up_heading_deg", &RoleParams::line_up_heading_rad, 1, 90,
                 "striker: and facing the goal within this")
        .real("push_through_m", &RoleParams::push_through_m, "m", 0.05, 3.0,
              "striker: walk to this far beyond the ball")
        .real("defender_distance_m", &RoleParams::defender_distance_m, "m", 0.2, 5.0,
              "defender: distance out of its goal along the ball line")
        .real("keeper_line_m", &RoleParams::keeper_line_m, "m", 0.05, 2.0,
              "goalkeeper: distance in front of its goal line")
        .real("keeper_span_m", &RoleParams::keeper_span_m, "m", 0.0, 3.0,
              "goalkeeper: stays within this of the goal's centre line")
        .real("ball_lost_s", &RoleParams::ball_lost_s, "s", 0.1, 60.0,
              "search for the ball when unseen this long")
        .real("ball_forget_s", &RoleParams::ball_forget_s, "s", 0.1, 600.0,
              "drop the ball belief when unseen this long");
    return p;
  }();
  return s;
}

}  // namespace turf::agents
