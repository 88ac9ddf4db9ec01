// runEpisode: the runner with one robot, its referee and the scenario's limits.
#include "turf/scenarios/episode.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace turf::scenarios {

world::WorldSpec episodeWorld(const Scenario& scenario, const hal::Pose2& start) {
  world::WorldSpec spec = scenario.world;
  world::RobotSpec robot;
  robot.start = start;
  // start in the walk's own crouch so the first command does not jump the body
  robot.stand = scenario.agent.walk.stance;
  robot.fidelity = scenario.fidelity;
  spec.robots = {robot};
  for (const MoverSpec& m : scenario.movers) {
    world::RobotSpec rs;
    rs.name = m.name;
    rs.start = m.start;
    rs.stand = scenario.agent.walk.stance;
    rs.marker_rgb = m.marker_rgb;
    spec.robots.push_back(rs);
  }
  return spec;
}

EpisodeResult runEpisode(const Scenario& scenario, const EpisodeOptions& options) {
  const std::string start = startName(scenario, options.start);
  const hal::Pose2 start_pose = findStart(scenario, start);
  const agents::AgentConfig config =
      makeAgentConfig(scenario, start_pose, options.overrides, options.seed);
  world::WorldSpec spec = episodeWorld(scenario, start_pose);
  if (const auto ball = scenario.start_balls.find(start); ball != scenario.start_balls.end())
    spec.ball.position_m = ball->second;
  const bool dribble = effectiveBehaviour(scenario, options.overrides) == Behaviour::Dribble;
  std::unique_ptr<Backend> backend = options.backend
                                         ? options.backend(spec, options.seed)
                                         : std::make_unique<SimBackend>(spec, options.seed);

  EpisodeLimits limits = scenario.limits;
  if (options.duration_s) limits.duration_s = *options.duration_s;
  Referee referee(limits, {RobotTask{scenario.goal_m, dribble}});
  RunOptions ro;
  ro.duration_s = limits.duration_s;
  ro.pose_log_rate_hz = limits.pose_log_rate_hz;
  ro.frame_interval_s = options.frame_interval_s;
  ro.starts = {start_pose};
  ro.movers = scenario.movers;
  ro.seed = options.seed;
  ro.mover_walk = scenario.agent.walk;
  ro.stop = options.stop;
  ro.hooks = options.hooks;
  Runner runner(*backend, {config}, ro, &referee);
  const RunResult run = runner.run();
  if (options.after_run) options.after_run(*backend);
  if (run.failure) throw std::runtime_error(*run.failure);

  const RobotRun& robot = run.robots.at(0);
  const RobotRecord& record = referee.records().at(0);
  EpisodeResult r;
  r.scenario = scenario.name;
  r.start = start;
  r.planner = config.planner;
  r.seed = options.seed;
  r.outcome = record.outcome.value_or(Outcome::Timeout);
  r.sim_time_s = run.sim_time_s;
  r.time_to_goal_s = record.time_to_goal_s;
  r.path_length_m = record.path_length_m;
  r.min_clearance_m = record.min_clearance_m;
  r.contacts = record.contacts;
  r.contact_log = record.contact_log;
  r.behaviour = toString(dribble ? Behaviour::Dribble : Behaviour::Navigate);
  r.ball_post_contacts = record.ball_post_contacts;
  if (dribble) r.ball_to_goal_m = record.ball_to_goal_m;
  r.poses = robot.poses;
  r.planned_paths = robot.planned_paths;
  r.frames = robot.frames;
  for (const Eigen::Vector2d& p : robot.telemetry.path_odom)
    r.last_path_odom.push_back(start_pose.apply(p));
  r.camera_frames = robot.telemetry.frames;
  r.stopped = run.stopped;
  r.wall_time_s = run.wall_time_s;
  r.render_time_s = run.advance_wall_s;
  r.mean_clearance_m = record.mean_clearance_m;
  r.time_stuck_s = timeStuck(r.poses);
  r.replan_wall_s = robot.telemetry.replan_wall_s;
  return r;
}

double timeStuck(const std::vector<PoseSample>& poses, const StuckTimeParams& params) {
  constexpr double kEps_s = 1e-9;
  double total_s = 0.0;
  double covered_until_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double t0 = poses[i].t_s;
    const Eigen::Vector2d p0 = poses[i].truth.position();
    std::size_t j = i;
    bool still = true;
    while (j + 1 < poses.size() && poses[j + 1].t_s <= t0 + params.window_s + kEps_s) {
      ++j;
      if ((poses[j].truth.position() - p0).norm() > params.radius_m) {
        still = false;
        break;
      }
    }
    const double end_s = poses[j].t_s;
    if (!still || end_s < t0 + params.window_s - kEps_s) continue;  // moved, or incomplete
    total_s += end_s - std::max(t0, covered_until_s);
    covered_until_s = end_s;
  }
  return total_s;
}

std::string resultLine(const EpisodeResult& r) {
  char buf[512];
  char ttg[32] = "-";
  if (r.time_to_goal_s) std::snprintf(ttg, sizeof ttg, "%.2f", *r.time_to_goal_s);
  std::snprintf(buf, sizeof buf,
                "outcome=%s time_to_goal_s=%s path_length_m=%.3f min_clearance_m=%.3f "
                "contacts=%d sim_time_s=%.2f start=%s seed=%llu planner=%s",
                r.stopped ? "interrupted" : toString(r.outcome), ttg, r.path_length_m,
                r.min_clearance_m, r.contacts, r.sim_time_s, r.start.c_str(),
                static_cast<unsigned long long>(r.seed), r.planner.c_str());
  std::string line = buf;
  if (r.ball_to_goal_m) {
    std::snprintf(buf, sizeof buf, " behaviour=dribble ball_to_goal_m=%.3f ball_post_contacts=%d",
                  *r.ball_to_goal_m, r.ball_post_contacts);
    line += buf;
  }
  return line;
}

}  // namespace turf::scenarios
