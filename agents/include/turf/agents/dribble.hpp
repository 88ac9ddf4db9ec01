// Dribbling (issue 10 item 4): bring the ball to a target point with small pushes of the feet,
// around obstacles. The decision is built only on what the agent perceives (its own field pose
// and the ball as its camera saw it) and on the direction in which the ball should travel next,
// which the agent gets from its chosen planner run from the ball's position over its own grid,
// with obstacles inflated by the robot's radius (the robot walks where the ball went: the
// "robot-plus-ball" is planned as one body of the robot's width).
//
// Phases (the common "go behind the ball, align, walk through it" scheme of RoboCup humanoid
// dribbling, with a passing point so the ball is never pushed backward):
//  - approach: walk (with the planner) to a point behind the ball on the line of travel; when
//    the robot stands on the target's side of the ball, go first to a point beside the ball
//    on the robot's side, so it never pushes the ball the wrong way;
//  - align: close to the approach point, step directly onto it and turn to the line of travel;
//  - dribble: lined up behind the ball, walk slowly along the line of travel, turning to it and
//    stepping back onto the line through the ball (the ball rolls away from the foot roughly
//    along the line from the torso through its centre, so that line must be the line of
//    travel), slower the farther off it; the ball rolls ahead a little at each contact of the
//    kinematic feet;
//  - back to approach when the ball gets away (too far, too far to the side, or behind);
//  - done: the ball is within the done radius of the target: stand still.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "turf/agents/roles.hpp"
#include "turf/core/params.hpp"
#include "turf/hal/pose2.hpp"
#include "turf/planning/planner.hpp"

namespace turf::agents {

/// Parameters of dribbling (YAML `agent.dribble`). Distances from the torso centre to the ball
/// centre unless said otherwise.
struct DribbleParams {
  double behind_ball_m = 0.22;        ///< approach point this far behind the ball
  double side_offset_m = 0.35;        ///< passing point this far beside the ball
  double align_radius_m = 0.15;       ///< within this of the approach point: align directly
  double line_up_m = 0.05;            ///< lined up: ball within this of the line of travel
  double line_up_heading_rad = 0.30;  ///< and heading within this of it
  double keep_m = 0.08;               ///< dribbling ends when the robot is this far off the line
  double keep_heading_rad = 0.70;     ///< or the heading error grows beyond this
  double lost_m = 0.50;               ///< or the ball is this far away
  double speed_m_s = 0.12;            ///< forward speed while dribbling
  double lateral_gain = 2.0;          ///< step back onto the line: per m off it, 1/s
  double done_m = 0.15;               ///< the ball is there: stand still
  double lookahead_m = 0.30;          ///< line of travel toward the path point this far ahead
  /// The ball's path keeps the robot's radius plus this from obstacles (the robot walks behind
  /// the ball and a little off its line, arms swinging).
  double path_margin_m = 0.10;
};

/// The declared dribbling parameters (YAML `agent.dribble`).
const core::ParamSchema<DribbleParams>& dribbleParamSchema();

/// What dribbling wants this tick. Either a point for the agent's planner (approach) or a
/// velocity driven directly (align, dribble, done).
struct DribbleDecision {
  std::string phase;                       ///< "approach", "pass", "align", "dribble", "done"
  Eigen::Vector2d target_in_field{0, 0};   ///< approach and pass: the point to walk to
  bool direct = false;                     ///< true: drive `command`, skip the planner
  planning::VelocityCommand command;       ///< body-frame velocity when direct
  Eigen::Vector2d look_at_in_field{0, 0};  ///< where the head should look
};

/// The dribbling decision for a robot at `me` (field frame) with the ball believed at `ball`
/// (known and recent: search is the caller's), the ball to be moved along the unit direction
/// `travel` toward `target`, in the walk's `limits`. `was_dribbling`: the previous decision was
/// "dribble" (wider tolerances keep it going). Pure and thread-safe.
DribbleDecision decideDribble(const DribbleParams& params, const hal::Pose2& me,
                              const Eigen::Vector2d& ball, const Eigen::Vector2d& travel,
                              const Eigen::Vector2d& target, const planning::MotionLimits& limits,
                              bool was_dribbling);

/// A direct step onto `point` (field frame) while turning to `heading_rad`, within `limits`:
/// half the remaining error per step. For short moves where a planner cannot help (the point
/// lies inside an obstacle's inflation).
planning::VelocityCommand stepOnto(const hal::Pose2& me, const Eigen::Vector2d& point,
                                   double heading_rad, const planning::MotionLimits& limits);

/// The direction the ball should travel next along `path` (ball first), looking `lookahead_m`
/// along it; the straight line to `target` when the path is shorter than a point. Unit vector.
Eigen::Vector2d travelDirection(const std::vector<Eigen::Vector2d>& path,
                                const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                double lookahead_m);

}  // namespace turf::agents
