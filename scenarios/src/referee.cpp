// The referee (see referee.hpp). Order of the rules for a robot after a step, as the paper's
// experiment judges an attempt: reached, then collision (when episodes stop on collision), then
// fell, then stuck; timeout when time runs out.
#include "turf/scenarios/referee.hpp"

#include <limits>
#include <ostream>

namespace turf::scenarios {

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::Reached:
      return "reached";
    case Outcome::Collision:
      return "collision";
    case Outcome::Stuck:
      return "stuck";
    case Outcome::Fell:
      return "fell";
    case Outcome::Timeout:
      return "timeout";
    case Outcome::PhysicsError:
      return "physics_error";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, Outcome o) {
  return os << toString(o);
}

const char* toString(world::ContactKind k) {
  switch (k) {
    case world::ContactKind::RobotPost:
      return "robot_post";
    case world::ContactKind::RobotGoalpost:
      return "robot_goalpost";
    case world::ContactKind::RobotRobot:
      return "robot_robot";
    case world::ContactKind::RobotBall:
      return "robot_ball";
    case world::ContactKind::BallPost:
      return "ball_post";
    case world::ContactKind::RobotGoal:
      return "robot_goal";
    case world::ContactKind::BallGoal:
      return "ball_goal";
  }
  return "?";
}

bool isCollision(world::ContactKind k) {
  return k == world::ContactKind::RobotPost || k == world::ContactKind::RobotRobot ||
         k == world::ContactKind::RobotGoalpost || k == world::ContactKind::RobotGoal;
}

Referee::Referee(const EpisodeLimits& limits, std::vector<RobotTask> tasks)
    : limits_(limits), tasks_(std::move(tasks)) {
  records_.resize(tasks_.size());
  for (auto& r : records_) r.min_clearance_m = std::numeric_limits<double>::infinity();
  progress_.assign(tasks_.size(),
                   planning::StuckDetector({limits_.stuck.progress_m, limits_.stuck.window_s}));
}

void Referee::observe(world::World& world, std::vector<Placement>&) {
  observe(static_cast<const world::World&>(world));
}

void Referee::begin(world::World& world) {
  last_truth_.clear();
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    last_truth_.push_back(world.truth(static_cast<int>(i)).base);
  last_time_s_.assign(tasks_.size(), world.time());
  clearance_sum_m_s_.assign(tasks_.size(), 0.0);
  clearance_time_s_.assign(tasks_.size(), 0.0);
}

void Referee::updateMeanClearance(std::size_t i, double t, double clearance_m) {
  if (last_time_s_.size() != tasks_.size()) {  // observed without begin(): start the clock now
    last_time_s_.assign(tasks_.size(), t);
    clearance_sum_m_s_.assign(tasks_.size(), 0.0);
    clearance_time_s_.assign(tasks_.size(), 0.0);
  }
  const double dt = t - last_time_s_[i];
  last_time_s_[i] = t;
  if (dt > 0.0) {
    clearance_sum_m_s_[i] += clearance_m * dt;
    clearance_time_s_[i] += dt;
  }
  records_[i].mean_clearance_m =
      clearance_time_s_[i] > 0.0 ? clearance_sum_m_s_[i] / clearance_time_s_[i] : clearance_m;
}

void Referee::decide(int i, Outcome o, double t) {
  RobotRecord& r = records_[static_cast<std::size_t>(i)];
  if (r.outcome) return;
  r.outcome = o;
  r.ended_s = t;
  if (o == Outcome::Reached) r.time_to_goal_s = t;
}

void Referee::observe(const world::World& world) {
  const double t = world.time();
  const int n = static_cast<int>(tasks_.size());
  std::vector<bool> collided(tasks_.size(), false);
  for (const world::ContactEvent& c : world.newContacts()) {
    const bool robot_robot = c.kind == world::ContactKind::RobotRobot;
    bool involved = false;
    for (int i : {c.robot, robot_robot ? c.other : -1}) {
      if (i < 0 || i >= n) continue;
      involved = true;
      RobotRecord& r = records_[static_cast<std::size_t>(i)];
      if (r.outcome) continue;  // a decided robot's log is closed
      r.contact_log.push_back(c);
      if (isCollision(c.kind)) {
        ++r.contacts;
        collided[static_cast<std::size_t>(i)] = true;
      }
    }
    if (!involved) {
      other_contacts_.push_back(c);
      if (c.kind == world::ContactKind::BallPost)
        for (int i = 0; i < n; ++i)
          if (tasks_[static_cast<std::size_t>(i)].ball_to_goal &&
              !records_[static_cast<std::size_t>(i)].outcome)
            ++records_[static_cast<std::size_t>(i)].ball_post_contacts;
    }
  }
  for (int i = 0; i < n; ++i) {
    RobotRecord& r = records_[static_cast<std::size_t>(i)];
    if (r.outcome) continue;
    const world::RobotTruth truth = world.truth(i);
    r.path_length_m +=
        (truth.base.position() - last_truth_[static_cast<std::size_t>(i)].position()).norm();
    last_truth_[static_cast<std::size_t>(i)] = truth.base;
    const double clearance_m = world.clearanceToPosts(i);
    r.min_clearance_m = std::min(r.min_clearance_m, clearance_m);
    updateMeanClearance(static_cast<std::size_t>(i), t, clearance_m);
    const RobotTask& task = tasks_[static_cast<std::size_t>(i)];
    const auto& goal = task.goal_m;
    bool arrived = false;
    double distance = 0.0;
    if (goal && task.ball_to_goal) {
      distance = (world.ballPosition().head<2>() - *goal).norm();
      r.ball_to_goal_m = distance;
      arrived = distance <= limits_.ball_goal_tolerance_m &&
                world.ballVelocity().norm() < limits_.ball_rest_m_s;
    } else if (goal) {
      distance = (truth.base.position() - *goal).norm();
      arrived = distance <= limits_.goal_tolerance_m;
    }
    if (truth.physics_error) {
      decide(i, Outcome::PhysicsError, t);
    } else if (arrived) {
      decide(i, Outcome::Reached, t);
    } else if (collided[static_cast<std::size_t>(i)] && limits_.stop_on_collision) {
      decide(i, Outcome::Collision, t);
    } else if (truth.fallen) {
      decide(i, Outcome::Fell, t);
    } else if (goal && limits_.stuck.enabled &&
               progress_[static_cast<std::size_t>(i)].update(t, distance)) {
      decide(i, Outcome::Stuck, t);
    }
  }
}

void Referee::timeoutAt(double time_s) {
  for (std::size_t i = 0; i < records_.size(); ++i)
    decide(static_cast<int>(i), Outcome::Timeout, time_s);
}

bool Referee::finished() const {
  for (const auto& r : records_)
    if (!r.outcome) return false;
  return !records_.empty();
}

}  // namespace turf::scenarios
