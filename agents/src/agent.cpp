// Agent tick (architecture.md, "Data flow of one agent tick"): read -> odometry -> vision ->
// plan -> walk -> write. Control at the robot's read rate (100 Hz in simulation); vision
// runs whenever the robot delivers a camera frame (30 Hz).
#include "turf/agents/agent.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "turf/agents/balance.hpp"
#include "turf/agents/fall_detector.hpp"
#include "turf/agents/joint_commands.hpp"
#include "turf/agents/motion_supervisor.hpp"
#include "turf/planning/ompl_planners.hpp"

namespace turf::agents {
namespace {
/// Dribbling: a blocked approach point nearer than this is stepped onto without the planner.
constexpr double kDribbleStepOnto_m = 0.5;
}  // namespace

planning::MotionLimits motionLimits(const AgentConfig& config) {
  const WalkParams& w = config.walk;
  planning::MotionLimits l;
  l.step_period_s = w.step_period_s;
  l.max_forward_m_s = std::min(w.max_step.x_m / w.step_period_s, config.max_forward_m_s);
  l.max_backward_m_s = -w.min_step.x_m / w.step_period_s;
  l.max_lateral_m_s = std::min(w.max_step.y_m, -w.min_step.y_m) / w.step_period_s;
  l.max_turn_rad_s = std::min(w.max_step.a_rad, -w.min_step.a_rad) / w.step_period_s;
  return l;
}

const planning::PlannerRegistry& plannerRegistry() {
  static const planning::PlannerRegistry registry = [] {
    planning::PlannerRegistry r = planning::basePlanners();
    planning::addOmplPlanners(r);
    return r;
  }();
  return registry;
}

const core::ParamSchema<AgentConfig>& agentParamSchema() {
  static const core::ParamSchema<AgentConfig> s = [] {
    core::ParamSchema<AgentConfig> p;
    p.choice("yaw_source", &AgentConfig::yaw_source,
             {{"imu", YawSource::Imu}, {"walk", YawSource::Walk}},
             "odometry heading from the IMU (the seed) or from the walk")
        .real("max_forward_m_s", &AgentConfig::max_forward_m_s, "m/s", 0.0, 0.6,
              "cap on the planners' forward speed (the walk's own limit applies too)")
        .real("robot_radius_m", &AgentConfig::robot_radius_m, "m", 0.05, 0.5,
              "body radius path planners inflate obstacles by")
        .real("odometry_scale_x", &AgentConfig::odometry_scale_x, "", 0.1, 2.0,
              "the walk's forward displacement is multiplied by this in odometry (calibration)")
        .real("odometry_scale_y", &AgentConfig::odometry_scale_y, "", 0.1, 2.0,
              "the walk's sideways displacement is multiplied by this in odometry (calibration)")
        .group("head", &AgentConfig::head, headParamSchema())
        .group("walk", &AgentConfig::walk, walkParamSchema())
        .group("vision", &AgentConfig::vision, visionParamSchema())
        .group("follower", &AgentConfig::follower, planning::pathFollowerParamSchema())
        .group("roles", &AgentConfig::roles, roleParamSchema())
        .group("dribble", &AgentConfig::dribble, dribbleParamSchema())
        .group("balance", &AgentConfig::balance, balanceParamSchema())
        .group("fall", &AgentConfig::fall, fallParamSchema())
        .group("game", &AgentConfig::game, gameRuleParamSchema());
    return p;
  }();
  return s;
}

namespace {

planning::PlannerContext plannerContext(const AgentConfig& config) {
  planning::PlannerContext c;
  c.limits = motionLimits(config);
  c.seed = config.seed;
  c.robot_radius_m = config.robot_radius_m;
  return c;
}

}  // namespace

Agent::Agent(const AgentConfig& config, hal::Robot& robot)
    : config_(config),
      robot_(robot),
      walk_(config.model.body, config.walk),
      head_(config.head),
      limits_(motionLimits(config)),
      planner_(
          plannerRegistry().make(config.planner, plannerContext(config), config.planner_params)),
      follower_(config.follower) {
  if (config.vision.enabled) {
    vision_ = std::make_unique<VisionPipeline>(config.vision, config.model.body);
  }
  if (config.role == Role::Dribbler) {
    // the ball's planner: the same planner and parameters, its own random stream
    planning::PlannerContext ball = plannerContext(config);
    ball.seed = config.seed ^ 0x9e3779b97f4a7c15ULL;
    ball.robot_radius_m = config.robot_radius_m + config.dribble.path_margin_m;
    ball_planner_ = plannerRegistry().make(config.planner, ball, config.planner_params);
  }
  if (config.balance.enabled || config.fall.enabled) {
    motion_ =
        std::make_unique<MotionSupervisor>(config.model, config.walk, config.balance, config.fall);
  }
}

Agent::~Agent() = default;

hal::Status Agent::start() {
  return robot_.activate();
}

void Agent::relocalize(const hal::Pose2& pose_in_start) {
  telemetry_.odometry = pose_in_start;
  // the IMU keeps integrating: re-base its heading so that it reads the placed heading now
  if (last_imu_yaw_) imu_yaw_at_start_ = hal::wrapAngle(*last_imu_yaw_ - pose_in_start.heading_rad);
  if (vision_) vision_->resetMap();
}

void Agent::stop() {
  robot_.deactivate();
}

hal::Pose2 Agent::updateOdometry(const hal::Sensors& sensors) {
  // Translation from the walk, expressed in the walk's previous heading; heading from the IMU
  // when configured (as the seed did), else from the walk.
  const hal::Pose2 walk_now = walk_.odometry();
  hal::Pose2 delta = last_walk_odometry_.inverse() * walk_now;
  last_walk_odometry_ = walk_now;
  delta.x_m *= config_.odometry_scale_x;  // a robot's calibration: steps land short or long
  delta.y_m *= config_.odometry_scale_y;
  const hal::Pose2 before = telemetry_.odometry;
  hal::Pose2& odom = telemetry_.odometry;
  odom = odom * delta;
  if (config_.yaw_source == YawSource::Imu && sensors.imu.valid) {
    if (!imu_yaw_at_start_) imu_yaw_at_start_ = sensors.imu.yaw_rad;
    last_imu_yaw_ = sensors.imu.yaw_rad;
    odom.heading_rad = hal::wrapAngle(sensors.imu.yaw_rad - *imu_yaw_at_start_);
  }
  return before.inverse() * odom;
}

hal::Commands Agent::composeCommands(const WalkOutput& legs, const HeadTarget& head,
                                     double time_s) const {
  return walkCommands(legs, head, config_.model, time_s);
}

hal::Pose2 Agent::poseInField() const {
  return config_.start_in_field * telemetry_.odometry;
}

void Agent::updateBallBelief(double dt_s) {
  BallBelief& b = telemetry_.ball;
  b.age_s += dt_s;
  if (vision_ && telemetry_.ball_seen && vision_->last().stamp_s == telemetry_.time_s) {
    const auto& seen = vision_->last().ball;
    if (seen && seen->on_ground) {
      b.known = true;
      b.age_s = 0.0;
      b.in_field = poseInField().apply(seen->position_in_body);
    }
  }
  if (b.age_s > config_.roles.ball_forget_s) b.known = false;
}

void Agent::lookAtBall(double time_s, HeadTarget& head, bool search) const {
  if (search || !telemetry_.ball.known) {
    // sweep the head; (the body turns on the spot, see tick())
    head.pan_rad = 1.3 * std::sin(2.0 * 3.14159265358979 * time_s / 4.0);
    head.tilt_rad = 0.25;
    return;
  }
  lookAt(telemetry_.ball.in_field, head);
}

void Agent::lookAt(const Eigen::Vector2d& point_in_field, HeadTarget& head) const {
  // pan to its bearing, tilt so the camera (about 0.45 m up, leaning with the torso) points at it
  const Eigen::Vector2d b = poseInField().inverse().apply(point_in_field);
  const double distance = std::max(0.15, b.norm());
  head.pan_rad = std::clamp(std::atan2(b.y(), b.x()), -1.4, 1.4);
  head.tilt_rad =
      std::clamp(std::atan2(0.45, distance) - config_.walk.stance.body_tilt_rad, -0.5, 1.0);
}

Eigen::Vector2d Agent::ballTravel(const perception::GridSnapshotPtr& map, double time_s) {
  // the chosen planner, run from the ball toward the goal over the agent's own grid
  const Eigen::Vector2d ball = config_.start_in_field.inverse().apply(telemetry_.ball.in_field);
  planning::PlanRequest request;
  request.robot_in_odom = hal::Pose2{
      ball.x(), ball.y(), std::atan2(ball_travel_in_odom_.y(), ball_travel_in_odom_.x())};
  request.goal_in_odom = config_.goal_in_start;
  request.time_s = time_s;
  request.map = map;
  const auto p0 = std::chrono::steady_clock::now();
  const planning::PlanResult plan = ball_planner_->plan(request);
  const double ball_plan_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
  telemetry_.plan_wall_s += ball_plan_s;
  tick_plan_s_ += ball_plan_s;
  if (plan.status == planning::PlanStatus::GoalReached) {
    ball_travel_in_odom_ = travelDirection({}, ball, config_.goal_in_start, 0.0);
  } else if (plan.status == planning::PlanStatus::Ok) {
    if (plan.path_odom.size() >= 2) {
      ball_travel_in_odom_ =
          travelDirection(plan.path_odom, ball, config_.goal_in_start, config_.dribble.lookahead_m);
    } else if (plan.command) {
      // a reactive planner: where its command would carry the ball in half a second
      const planning::VelocityCommand& c = *plan.command;
      const double heading = request.robot_in_odom.heading_rad + 0.5 * c.omega_rad_s +
                             std::atan2(c.vy_m_s, std::max(c.vx_m_s, 1e-3));
      ball_travel_in_odom_ = Eigen::Vector2d(std::cos(heading), std::sin(heading));
    }
  }  // no path, start or goal occupied, timeout: keep the last line of travel
  return ballTravelInField();
}

Eigen::Vector2d Agent::ballTravelInField() const {
  return hal::Pose2{0.0, 0.0, config_.start_in_field.heading_rad}.apply(ball_travel_in_odom_);
}

Eigen::Vector2d Agent::dribbleGoal(double time_s, HeadTarget& head, bool& hold,
                                   const perception::GridSnapshotPtr& map,
                                   std::optional<planning::VelocityCommand>& direct) {
  const hal::Pose2 me = poseInField();
  const BallBelief& ball = telemetry_.ball;
  if (!ball.known || ball.age_s > config_.roles.ball_lost_s) {
    telemetry_.play_phase = "search";
    hold = true;
    lookAtBall(time_s, head, true);
    return telemetry_.odometry.position();
  }
  const Eigen::Vector2d travel = ballTravel(map, time_s);
  const Eigen::Vector2d target = config_.start_in_field.apply(config_.goal_in_start);
  const DribbleDecision d = decideDribble(config_.dribble, me, ball.in_field, travel, target,
                                          limits_, telemetry_.play_phase == "dribble");
  telemetry_.play_phase = d.phase;
  lookAt(d.look_at_in_field, head);
  if (d.direct) {
    direct = d.command;
    return telemetry_.odometry.position();
  }
  return config_.start_in_field.inverse().apply(d.target_in_field);
}

Eigen::Vector2d Agent::playGoal(double time_s, HeadTarget& head, bool& hold, double keep_away_m) {
  const hal::Pose2 me = poseInField();
  PlayDecision d = decidePlay(config_.role, config_.roles, config_.field, me, telemetry_.ball);
  if (keep_away_m > 0.0 && telemetry_.ball.known && !d.search_ball) {
    // the other team's set play or kick-off: stay out of the circle around the ball
    const Eigen::Vector2d t =
        keepAwayTarget(d.target_in_field, telemetry_.ball.in_field, me.position(),
                       keep_away_m + config_.game.keep_away_margin_m, config_.field.attacks);
    if ((t - d.target_in_field).norm() > 1e-9) {
      d.target_in_field = t;
      d.phase = "keep_away";
      d.stand_still = false;
    }
  }
  telemetry_.play_phase = d.phase;
  hold = d.stand_still;
  lookAtBall(time_s, head, d.search_ball);
  return config_.start_in_field.inverse().apply(d.target_in_field);
}

void Agent::applyMotionSupervisor(const hal::Sensors& sensors, const WalkOutput& legs, double dt_s,
                                  hal::Commands& commands) {
  motion_->apply(sensors, legs, dt_s, commands);
  telemetry_.falls = motion_->counts().falls;
  telemetry_.get_ups = motion_->counts().get_ups;
  telemetry_.walking = motion_->walking();
}

hal::Status Agent::tick() {
  const auto t0 = std::chrono::steady_clock::now();
  const hal::Sensors sensors = robot_.read();
  tick_plan_s_ = 0.0;
  double vision_s = 0.0;
  const double dt_s = last_time_s_ ? std::clamp(sensors.time_s - *last_time_s_, 0.0, 0.05) : 0.0;
  last_time_s_ = sensors.time_s;
  telemetry_.time_s = sensors.time_s;
  ++telemetry_.ticks;

  // Odometry first: the sensors show the motion the walk commanded up to the previous tick,
  // so walk translation and IMU heading refer to the same instant.
  const hal::Pose2 moved = updateOdometry(sensors);
  if (vision_) vision_->applyOdometry(moved);

  if (sensors.camera) {
    last_frame_ = sensors.camera;
    ++telemetry_.frames;
    if (vision_ && listener_) {
      // a retrained table (monitor) takes effect with this frame
      if (auto table = listener_->takeColorTable()) vision_->setColorTable(*table);
    }
    if (vision_) {
      std::array<double, hal::kJointCount> q{};
      for (int i = 0; i < hal::kJointCount; ++i) q[i] = sensors.joints[i].position_rad;
      const auto v0 = std::chrono::steady_clock::now();
      vision_->process(*sensors.camera, q);
      vision_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - v0).count();
      telemetry_.vision_wall_s += vision_s;
      telemetry_.obstacles = static_cast<int>(vision_->obstacles().size());
      telemetry_.ball_seen = vision_->last().ball.has_value();
    }
  }

  HeadTarget head = head_.update(sensors.time_s);
  Eigen::Vector2d goal = config_.goal_in_start;
  bool hold = false;
  if (config_.role != Role::None) updateBallBelief(dt_s);
  perception::GridSnapshotPtr snapshot;  // the grid frozen once per tick, when a planner needs it
  const auto map = [&]() -> const perception::GridSnapshotPtr& {
    if (!snapshot && vision_)
      snapshot = std::make_shared<const perception::GridSnapshot>(vision_->grid());
    return snapshot;
  };
  std::optional<planning::VelocityCommand> direct;  // dribbling drives some phases itself
  // the game state, when there is one, decides whether it plays, stands or takes its position
  const GameDirective directive =
      game_ ? gameDirective(*game_, config_.team_number, config_.player_number, config_.game)
            : GameDirective{};
  telemetry_.game_action = directive.action;
  telemetry_.game_reason = game_ ? directive.reason : std::string();
  std::optional<double> face_heading_rad;  // READY: its position's heading
  bool at_spot = false;                    // READY: at its position
  if (directive.action == GameAction::Play) {
    if (config_.role == Role::Dribbler)
      goal = dribbleGoal(sensors.time_s, head, hold, map(), direct);
    else if (config_.role != Role::None)
      goal = playGoal(sensors.time_s, head, hold, directive.keep_away_m);
  } else {
    if (config_.role != Role::None) lookAtBall(sensors.time_s, head, false);
    telemetry_.play_phase = directive.reason;
    if (directive.action == GameAction::WalkToKickOff) {
      // a navigation task (no role) takes the pose it was placed at as its position
      const hal::Pose2 spot =
          config_.role == Role::None
              ? config_.start_in_field
              : legalKickOffPosition(config_.role, config_.field, config_.game,
                                     config_.start_in_field.position(), directive.own_kick_off);
      goal = config_.start_in_field.inverse().apply(spot.position());
      face_heading_rad = spot.heading_rad;
      at_spot =
          (poseInField().position() - spot.position()).norm() < config_.game.ready_tolerance_m;
    }
  }

  if (directive.action == GameAction::Stand) {
    telemetry_.command = {};
    telemetry_.path_odom.clear();
    telemetry_.goal_reached = false;
  } else if (direct) {
    telemetry_.command = *direct;
    telemetry_.path_odom.clear();
    telemetry_.goal_reached = false;
  } else {
    planning::PlanRequest request;
    request.robot_in_odom = telemetry_.odometry;
    request.goal_in_odom = goal;
    request.time_s = sensors.time_s;
    request.map = map();
    const auto p0 = std::chrono::steady_clock::now();
    const planning::PlanResult plan = planner_->plan(request);
    const double plan_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
    telemetry_.plan_wall_s += plan_s;
    tick_plan_s_ += plan_s;
    if (plan.replanned || plan.planning_time_s > 0.0) telemetry_.replan_wall_s.push_back(plan_s);
    telemetry_.plan_status = plan.status;
    telemetry_.goal_reached = plan.status == planning::PlanStatus::GoalReached;
    telemetry_.path_odom = plan.path_odom;
    // a planner that gives only a path is driven by the follower; no command and no path: stop
    telemetry_.command = telemetry_.goal_reached ? planning::VelocityCommand{}
                         : plan.command
                             ? *plan.command
                             : follower_.follow(telemetry_.odometry, plan.path_odom, limits_);
    if (config_.role == Role::Dribbler && plan.status != planning::PlanStatus::Ok &&
        plan.status != planning::PlanStatus::GoalReached &&
        (goal - telemetry_.odometry.position()).norm() < kDribbleStepOnto_m) {
      // a point beside the ball near a post lies in the inflation: step onto it directly
      const Eigen::Vector2d travel = ballTravelInField();
      telemetry_.command = stepOnto(poseInField(), config_.start_in_field.apply(goal),
                                    std::atan2(travel.y(), travel.x()), limits_);
    }
  }
  const auto turnTo = [&](double heading_rad) {
    telemetry_.command = {};
    telemetry_.command.omega_rad_s =
        std::clamp(limits_.heading_gain * hal::wrapAngle(heading_rad - poseInField().heading_rad),
                   -limits_.max_turn_rad_s, limits_.max_turn_rad_s);
  };
  if (directive.action == GameAction::WalkToKickOff) {
    if (at_spot || telemetry_.goal_reached) turnTo(*face_heading_rad);
  } else if (directive.action == GameAction::Play && config_.role != Role::None) {
    if (hold && telemetry_.play_phase == "search") {
      telemetry_.command = {};
      if (config_.role != Role::Goalkeeper) telemetry_.command.omega_rad_s = 0.5;  // look around
    } else if (telemetry_.goal_reached && config_.role == Role::Striker &&
               telemetry_.play_phase != "keep_away") {
      // at the approach point: turn to face the opponent goal, so that it lines up
      turnTo(std::atan2(
          -poseInField().position().y(),
          config_.field.attacks * 0.5 * config_.field.length_m - poseInField().position().x()));
    }
  }
  if (motion_ && !motion_->walking()) telemetry_.command = {};  // fallen or getting up
  walk_.setVelocity(telemetry_.command.vx_m_s, telemetry_.command.vy_m_s,
                    telemetry_.command.omega_rad_s);

  const WalkOutput legs = walk_.update(dt_s);
  if (!legs.ik_ok) ++telemetry_.ik_failures;
  telemetry_.steps = walk_.stepCount();
  hal::Commands commands = composeCommands(legs, head, sensors.time_s);
  if (motion_) applyMotionSupervisor(sensors, legs, dt_s, commands);
  const hal::Status wrote = robot_.write(commands);
  if (listener_) publish(sensors, head, vision_s, t0);
  return wrote;
}

void Agent::publish(const hal::Sensors& sensors, const HeadTarget& head, double vision_s,
                    std::chrono::steady_clock::time_point t0) {
  const bool framed = sensors.camera.has_value();
  TickTelemetry view{telemetry_, sensors, nullptr, nullptr, nullptr, nullptr, nullptr, {}, {}};
  view.frame = framed ? &*sensors.camera : nullptr;
  view.vision = framed && vision_ ? &vision_->last() : nullptr;
  view.grid = vision_ ? &vision_->grid() : nullptr;
  view.obstacles = vision_ ? &vision_->obstacles() : nullptr;
  view.colour_table = vision_ ? &vision_->colorTable() : nullptr;
  view.head.pan_target_rad = head.pan_rad;
  view.head.tilt_target_rad = head.tilt_rad;
  view.head.pan_measured_rad = sensors.joints[hal::index(hal::JointId::HeadPan)].position_rad;
  view.head.tilt_measured_rad = sensors.joints[hal::index(hal::JointId::HeadTilt)].position_rad;
  view.timings.vision_s = vision_s;
  view.timings.plan_s = tick_plan_s_;
  view.timings.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++views_built_;
  listener_->onTick(view);
}

}  // namespace turf::agents
