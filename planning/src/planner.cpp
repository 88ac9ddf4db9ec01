// Planner helpers shared by all planners, and the straight go-to-goal baseline.
#include "turf/planning/planner.hpp"

#include <algorithm>
#include <cmath>

#include "turf/planning/go_to_goal.hpp"

namespace turf::planning {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok:
      return "ok";
    case PlanStatus::GoalReached:
      return "goal_reached";
    case PlanStatus::NoPath:
      return "no_path";
    case PlanStatus::StartOccupied:
      return "start_occupied";
    case PlanStatus::GoalOccupied:
      return "goal_occupied";
    case PlanStatus::Timeout:
      return "timeout";
  }
  return "?";
}

VelocityCommand steerToward(const Eigen::Vector2d& goal_in_body, const MotionLimits& limits) {
  const double bearing = std::atan2(goal_in_body.y(), goal_in_body.x());
  const double distance = goal_in_body.norm();
  VelocityCommand cmd;
  cmd.omega_rad_s =
      std::clamp(limits.heading_gain * bearing, -limits.max_turn_rad_s, limits.max_turn_rad_s);
  // Walk forward only when roughly facing the goal; slow down close to it.
  const double facing = std::max(0.0, std::cos(bearing));
  const double approach = std::min(1.0, distance / 0.5);
  cmd.vx_m_s = limits.max_forward_m_s * facing * facing * approach;
  return cmd;
}

Eigen::Vector2d goalInBody(const PlanRequest& request) {
  return request.robot_in_odom.inverse().apply(request.goal_in_odom);
}

bool withinGoalTolerance(const Eigen::Vector2d& goal_in_body, const MotionLimits& limits) {
  return goal_in_body.norm() < limits.goal_tolerance_m;
}

PlanResult GoToGoalPlanner::plan(const PlanRequest& request) {
  PlanResult result;
  const Eigen::Vector2d goal_in_body = goalInBody(request);
  if (withinGoalTolerance(goal_in_body, limits_)) {
    result.status = PlanStatus::GoalReached;
    result.command = VelocityCommand{};
    return result;
  }
  result.command = steerToward(goal_in_body, limits_);
  result.replanned = true;  // a reactive planner decides afresh on every call
  result.path_odom = {request.robot_in_odom.position(), request.goal_in_odom};
  return result;
}

}  // namespace turf::planning
