// Dribbling (see dribble.hpp).
#include "turf/agents/dribble.hpp"

#include <algorithm>
#include <cmath>

namespace turf::agents {
namespace {

/// Signed distance of `p` to the left of the line through `origin` along unit `u`.
double leftOf(const Eigen::Vector2d& p, const Eigen::Vector2d& origin, const Eigen::Vector2d& u) {
  const Eigen::Vector2d d = p - origin;
  return u.x() * d.y() - u.y() * d.x();
}

double clampAbs(double v, double limit) {
  return std::clamp(v, -limit, limit);
}

}  // namespace

planning::VelocityCommand stepOnto(const hal::Pose2& me, const Eigen::Vector2d& point,
                                   double heading_rad, const planning::MotionLimits& limits) {
  const Eigen::Vector2d b = me.inverse().apply(point);
  const double gain = 1.0 / limits.step_period_s / 2.0;  // half the error per step
  planning::VelocityCommand c;
  c.vx_m_s = std::clamp(gain * b.x(), -limits.max_backward_m_s, limits.max_forward_m_s);
  c.vy_m_s = clampAbs(gain * b.y(), limits.max_lateral_m_s);
  c.omega_rad_s = clampAbs(limits.heading_gain * hal::wrapAngle(heading_rad - me.heading_rad),
                           limits.max_turn_rad_s);
  return c;
}

Eigen::Vector2d travelDirection(const std::vector<Eigen::Vector2d>& path,
                                const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                double lookahead_m) {
  Eigen::Vector2d aim = target;
  double walked = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double seg = (path[i] - path[i - 1]).norm();
    if (walked + seg >= lookahead_m) {
      aim = path[i - 1] + (path[i] - path[i - 1]) * ((lookahead_m - walked) / std::max(seg, 1e-9));
      break;
    }
    walked += seg;
    aim = path[i];
  }
  Eigen::Vector2d u = aim - ball;
  if (u.norm() < 1e-6) u = target - ball;
  if (u.norm() < 1e-6) u = Eigen::Vector2d(1.0, 0.0);
  return u.normalized();
}

DribbleDecision decideDribble(const DribbleParams& p, const hal::Pose2& me,
                              const Eigen::Vector2d& ball, const Eigen::Vector2d& travel,
                              const Eigen::Vector2d& target, const planning::MotionLimits& limits,
                              bool was_dribbling) {
  DribbleDecision d;
  const Eigen::Vector2d u = travel.normalized();
  const double travel_heading = std::atan2(u.y(), u.x());
  d.look_at_in_field = ball + 0.25 * u;
  if ((ball - target).norm() < p.done_m) {
    d.phase = "done";
    d.direct = true;
    d.look_at_in_field = ball;
    return d;
  }
  const Eigen::Vector2d rel = me.position() - ball;
  const double along = rel.dot(u);  // negative: behind the ball
  const double across = leftOf(me.position(), ball, u);
  const double heading_error = hal::wrapAngle(travel_heading - me.heading_rad);
  const Eigen::Vector2d ball_in_body = me.inverse().apply(ball);

  // the ball rolls away from the foot roughly along the line from the torso through the ball:
  // to move it along the line of travel the robot must stand on that line, behind the ball
  const bool keep = was_dribbling && ball_in_body.x() > 0.0 && ball_in_body.norm() < p.lost_m &&
                    std::abs(across) < p.keep_m && std::abs(heading_error) < p.keep_heading_rad;
  const bool lined_up = along < 0.0 && along > -(p.behind_ball_m + 0.10) &&
                        std::abs(across) < p.line_up_m &&
                        std::abs(heading_error) < p.line_up_heading_rad;
  if (keep || lined_up) {
    d.phase = "dribble";
    d.direct = true;
    // slow when turning or off the line; step back onto the line; face the line of travel
    const double facing = std::max(0.0, std::cos(heading_error));
    const double on_line = std::clamp(1.0 - std::abs(across) / p.keep_m, 0.0, 1.0);
    d.command.vx_m_s = std::min(p.speed_m_s, limits.max_forward_m_s) * facing * facing * on_line;
    const Eigen::Vector2d n(-u.y(), u.x());
    const Eigen::Vector2d back_to_line = -p.lateral_gain * across * n;  // field frame, m/s
    const double c = std::cos(me.heading_rad), sn = std::sin(me.heading_rad);
    d.command.vx_m_s += c * back_to_line.x() + sn * back_to_line.y();
    d.command.vx_m_s =
        std::clamp(d.command.vx_m_s, -limits.max_backward_m_s, limits.max_forward_m_s);
    d.command.vy_m_s =
        clampAbs(-sn * back_to_line.x() + c * back_to_line.y(), limits.max_lateral_m_s);
    d.command.omega_rad_s = clampAbs(limits.heading_gain * heading_error, limits.max_turn_rad_s);
    return d;
  }

  const Eigen::Vector2d behind = ball - p.behind_ball_m * u;
  if (along > -0.10 && std::abs(across) < p.side_offset_m) {
    // on the target's side of the ball (or beside it): pass it on the robot's own side first
    const double side = across >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d n(-u.y(), u.x());
    d.phase = "pass";
    d.target_in_field = ball - 0.15 * u + side * p.side_offset_m * n;
    d.look_at_in_field = ball;
    return d;
  }
  if ((me.position() - behind).norm() < p.align_radius_m) {
    d.phase = "align";
    d.direct = true;
    d.command = stepOnto(me, behind, travel_heading, limits);
    return d;
  }
  d.phase = "approach";
  d.target_in_field = behind;
  d.look_at_in_field = ball;
  return d;
}

const core::ParamSchema<DribbleParams>& dribbleParamSchema() {
  static const core::ParamSchema<DribbleParams> s = [] {
    core::ParamSchema<DribbleParams> p;
    p.real("behind_ball_m", &DribbleParams::behind_ball_m, "m", 0.10, 1.0,
           "approach point behind the ball (torso centre to ball centre)")
        .real("side_offset_m", &DribbleParams::side_offset_m, "m", 0.15, 1.0,
              "passing point beside the ball when the robot is on the target's side")
        .real("align_radius_m", &DribbleParams::align_radius_m, "m", 0.02, 0.5,
              "within this of the approach point: step onto it and turn")
        .real("line_up_m", &DribbleParams::line_up_m, "m", 0.01, 0.3,
              "lined up: ball within this of the line of travel")
        .degrees("line_up_heading_deg", &DribbleParams::line_up_heading_rad, 1, 90,
                 "lined up: heading within this of the line of travel")
        .real("keep_m", &DribbleParams::keep_m, "m", 0.02, 0.5,
              "dribbling ends when the robot is this far off the line of travel")
        .degrees("keep_heading_deg", &DribbleParams::keep_heading_rad, 1, 120,
                 "dribbling ends when the heading error exceeds this")
        .real("lost_m", &DribbleParams::lost_m, "m", 0.2, 3.0,
              "dribbling ends when the ball is this far away")
        .real("speed_m_s", &DribbleParams::speed_m_s, "m/s", 0.02, 0.6,
              "forward speed while dribbling")
        .real("lateral_gain", &DribbleParams::lateral_gain, "1/s", 0.0, 10.0,
              "dribbling: step back onto the line of travel, per m off it")
        .real("done_m", &DribbleParams::done_m, "m", 0.02, 1.0,
              "stand still when the ball is this close to the target")
        .real("lookahead_m", &DribbleParams::lookahead_m, "m", 0.05, 2.0,
              "line of travel toward the planned path's point this far ahead")
        .real("path_margin_m", &DribbleParams::path_margin_m, "m", 0.0, 0.5,
              "the ball's path keeps the robot's radius plus this from obstacles");
    return p;
  }();
  return s;
}

}  // namespace turf::agents
