// The paper's potential field (sec. VII.A) over the occupancy grid. See the header.
#include "turf/planning/potential_field.hpp"

#include <algorithm>
#include <cmath>

#include "turf/perception/occupancy_grid.hpp"

namespace turf::planning {

FieldVector evaluateField(const Eigen::Vector2d& goal_in_body,
                          const perception::OccupancyGrid* grid,
                          const PotentialFieldParams& params) {
  FieldVector f;
  // attraction: unit vector along the goal bearing
  const double goal_distance = goal_in_body.norm();
  if (goal_distance > 1e-9)
    f.attraction_m_per_step = params.attraction_m_per_step * goal_in_body / goal_distance;
  if (grid == nullptr) return f;

  // repulsion: probability-weighted unit vectors from occupied cells to the robot
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  grid->forEachOccupiedWithin(Eigen::Vector2d::Zero(), params.repulsion_range_m,
                              grid->params().occupied_probability,
                              [&](const Eigen::Vector2d& cell_in_body, double p) {
                                const double d = cell_in_body.norm();
                                if (d < 1e-9) return;
                                sum -= p * cell_in_body / d;
                                ++count;
                              });
  f.repelling_cells = count;
  if (count == 0) return f;
  const double n = sum.norm();
  if (params.normalise_repulsion) {
    if (n > 1e-12) f.repulsion_m_per_step = params.repulsion_m_per_step * sum / n;
  } else {
    f.repulsion_m_per_step = params.repulsion_m_per_step * sum;
  }
  return f;
}

VelocityCommand fieldCommand(const FieldVector& field, double goal_bearing_rad,
                             const PotentialFieldParams& params, const MotionLimits& limits) {
  const Eigen::Vector2d v_m_s = field.total() / limits.step_period_s;
  VelocityCommand cmd;
  cmd.vx_m_s = std::clamp(v_m_s.x(), -limits.max_backward_m_s, limits.max_forward_m_s);
  cmd.vy_m_s = std::clamp(v_m_s.y(), -limits.max_lateral_m_s, limits.max_lateral_m_s);
  cmd.omega_rad_s =
      std::clamp(params.heading_gain_per_step * goal_bearing_rad / limits.step_period_s,
                 -limits.max_turn_rad_s, limits.max_turn_rad_s);
  return cmd;
}

PlanResult PotentialFieldPlanner::plan(const PlanRequest& request) {
  PlanResult result;
  const Eigen::Vector2d goal_in_body = goalInBody(request);
  if (withinGoalTolerance(goal_in_body, limits_)) {
    result.status = PlanStatus::GoalReached;
    result.command = VelocityCommand{};
    return result;
  }
  // an occupied robot cell is not reported as StartOccupied: the field itself pushes out of it
  const FieldVector field =
      evaluateField(goal_in_body, request.map ? &request.map->grid() : nullptr, params_);
  const double bearing = std::atan2(goal_in_body.y(), goal_in_body.x());
  result.command = fieldCommand(field, bearing, params_, limits_);
  result.replanned = true;  // a reactive planner decides afresh on every call
  // one-step look-ahead of the commanded direction, for display
  const Eigen::Vector2d step_in_body = field.total();
  result.path_odom = {request.robot_in_odom.position(), request.robot_in_odom.apply(step_in_body)};
  return result;
}

}  // namespace turf::planning

namespace turf::planning {

const core::ParamSchema<PotentialFieldParams>& potentialFieldParamSchema() {
  static const core::ParamSchema<PotentialFieldParams> s = [] {
    using P = PotentialFieldParams;
    core::ParamSchema<P> p;
    p.real("attraction_m_per_step", &P::attraction_m_per_step, "m/step", 0.0, 0.5,
           "goal pull per walk step (seed 0.04)")
        .real("repulsion_m_per_step", &P::repulsion_m_per_step, "m/step", 0.0, 0.5,
              "obstacle push per walk step (seed 0.07)")
        .real("repulsion_range_m", &P::repulsion_range_m, "m", 0.01, 2.0,
              "occupied cells within this distance of the torso centre repel (seed 0.15)")
        .flag("normalise_repulsion", &P::normalise_repulsion,
              "use only the direction of the weighted repulsion sum (seed)")
        .real("heading_gain_per_step", &P::heading_gain_per_step, "1/step", 0.0, 2.0,
              "turn per step = gain x goal bearing (seed 0.2)");
    return p;
  }();
  return s;
}

}  // namespace turf::planning
