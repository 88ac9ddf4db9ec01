// The planner plugin interface (after nav2_core's GlobalPlanner/Controller split and OMPL's
// const validity checks, reduced to what a walking humanoid needs): given the robot's pose, the
// goal and an immutable snapshot of what the robot has mapped, return a path and/or a velocity
// for the walk within a budget. Planners that return only a path are driven by a PathFollower
// (path_follower.hpp). Planners are built by name (planner_registry.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "turf/hal/pose2.hpp"
#include "turf/perception/grid_snapshot.hpp"

namespace turf::planning {

/// Body-frame velocity for the walk engine: x forward, y left, in m/s and rad/s.
struct VelocityCommand {
  double vx_m_s = 0.0;       ///< forward
  double vy_m_s = 0.0;       ///< left
  double omega_rad_s = 0.0;  ///< counter-clockwise turn rate
};

/// Named outcome of one planning call (nav2's NoValidPathCouldBeFound, StartOccupied, ...).
enum class PlanStatus {
  Ok,             ///< a command and/or a path was produced
  GoalReached,    ///< the goal is within tolerance: stand still
  NoPath,         ///< no collision-free way found
  StartOccupied,  ///< the robot's own cell is occupied
  GoalOccupied,   ///< the goal lies in an occupied cell
  Timeout,        ///< the planning budget ran out before a path was found
};

/// Printable name of a status ("ok", "goal_reached", "no_path", ...).
const char* toString(PlanStatus s);

/// The walk's speed limits, derived from the walk's per-step limits and step period (see
/// agents::motionLimits); the defaults equal those of the default walk.
struct MotionLimits {
  double max_forward_m_s = 0.32;   ///< 0.08 m/step at 0.25 s/step
  double max_backward_m_s = 0.12;  ///< 0.03 m/step
  double max_lateral_m_s = 0.12;   ///< 0.03 m/step
  double max_turn_rad_s = 1.6;     ///< 0.4 rad/step
  double step_period_s = 0.25;     ///< converts per-step gains to per-second ones
  double goal_tolerance_m = 0.15;  ///< planners stop within this distance of the goal
  double heading_gain = 0.8;       ///< turn rate per rad of goal bearing (the seed's 0.2 per step)
};

/// How much a planning call may spend. Deterministic planners count iterations; the wall-time
/// limit is a safety net (a run that hits it is not reproducible and says so in its status).
struct PlanBudget {
  double max_time_s = 0.05;            ///< wall time per call
  std::int64_t max_iterations = 5000;  ///< planner iterations per call
  std::function<bool()> cancel;        ///< optional: returns true to stop at once
};

/// Everything a planner may read. All poses in the agent's odometry frame.
struct PlanRequest {
  hal::Pose2 robot_in_odom;                ///< where the robot believes it is
  Eigen::Vector2d goal_in_odom{0.0, 0.0};  ///< where it must go
  perception::GridSnapshotPtr map;         ///< frozen local map (null: none)
  double time_s = 0.0;                     ///< robot clock
  PlanBudget budget;                       ///< what this call may spend
};

/// What a planner returns.
struct PlanResult {
  PlanStatus status = PlanStatus::Ok;      ///< outcome
  std::optional<VelocityCommand> command;  ///< velocity to walk with (empty: follow the path)
  std::vector<Eigen::Vector2d> path_odom;  ///< planned path, robot first (may be empty)
  /// A new plan was made in this call: a path planner accepted a new path; a reactive planner
  /// (no search, e.g. the potential field) computed its command afresh (every call short of
  /// the goal).
  bool replanned = false;
  double planning_time_s = 0.0;  ///< wall time of the search (0 when none ran)
};

/// A swappable planner. Implementations keep their own state between calls; one owner, not
/// thread-safe (the map it reads is).
class Planner {
 public:
  virtual ~Planner() = default;
  /// One planning step.
  virtual PlanResult plan(const PlanRequest& request) = 0;
  /// Registry name ("go_to_goal", "potential_field", "ompl_rrtconnect", ...).
  virtual std::string name() const = 0;
};

/// The goal in the robot's body frame (x forward, y left), from a request's odometry poses.
Eigen::Vector2d goalInBody(const PlanRequest& request);

/// True when the goal lies within the limits' goal tolerance (the planner should stand still).
bool withinGoalTolerance(const Eigen::Vector2d& goal_in_body, const MotionLimits& limits);

/// Velocity toward a goal bearing with the limits applied: forward speed falls as the bearing
/// grows, turn rate proportional to bearing. Shared by reactive planners.
VelocityCommand steerToward(const Eigen::Vector2d& goal_in_body, const MotionLimits& limits);

}  // namespace turf::planning
