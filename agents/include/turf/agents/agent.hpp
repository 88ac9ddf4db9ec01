// The agent: one tick reads the HAL, decides, and writes the HAL. It sees only hal::Robot,
// never the world; the goal is given in the frame of its start pose (the task, not truth).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "turf/agents/balance.hpp"
#include "turf/agents/dribble.hpp"
#include "turf/agents/fall_detector.hpp"
#include "turf/agents/game_state.hpp"
#include "turf/agents/head_control.hpp"
#include "turf/agents/roles.hpp"
#include "turf/agents/telemetry.hpp"
#include "turf/agents/vision.hpp"
#include "turf/agents/walk_engine.hpp"
#include "turf/core/params.hpp"
#include "turf/hal/robot.hpp"
#include "turf/perception/grid_snapshot.hpp"
#include "turf/planning/path_follower.hpp"
#include "turf/planning/planner.hpp"
#include "turf/planning/planner_registry.hpp"

namespace turf::agents {

/// Where the agent's heading estimate comes from.
enum class YawSource { Imu, Walk };

/// Everything an agent is configured with.
struct AgentConfig {
  hal::RobotModel model = hal::darwinOpModel();  ///< the robot it runs on
  WalkParams walk;                               ///< walk engine (the one source of its speeds)
  HeadParams head;                               ///< head behaviour
  double max_forward_m_s = 0.32;       ///< cap on the planners' forward speed (<= the walk's own)
  std::string planner = "go_to_goal";  ///< planner registry name
  std::vector<core::ParamText> planner_params;  ///< that planner's parameters, as given
  planning::PathFollowerParams follower;        ///< turns planned paths into walk commands
  Eigen::Vector2d goal_in_start{3.0, 0.0};      ///< goal in the start-pose frame, m
  YawSource yaw_source = YawSource::Imu;        ///< odometry heading from the IMU (seed) or walk
  /// Odometry calibration: the walk's commanded forward and sideways displacement per tick is
  /// multiplied by these (a real robot's steps land short; measured per robot or tier).
  double odometry_scale_x = 1.0;
  double odometry_scale_y = 1.0;  ///< see odometry_scale_x
  VisionConfig vision;            ///< camera pipeline and local map
  std::uint64_t seed = 1;         ///< seed of the planner's random streams
  double robot_radius_m = 0.10;   ///< body radius planners inflate obstacles by, m
  Role role = Role::None;         ///< None: walk to goal_in_start; else play
  RoleParams roles;               ///< parameters of the roles
  DribbleParams dribble;          ///< parameters of dribbling (Role::Dribbler)
  FieldKnowledge field;           ///< the field as the rules give it (roles only)
  hal::Pose2 start_in_field;      ///< where it was placed, field frame (roles only)
  BalanceParams balance;          ///< IMU feedback on the walk (physical robots; off: no effect)
  FallParams fall;        ///< fall detection, limp, get-up (physical robots; off: no effect)
  GameRuleParams game;    ///< distances of the game's rules (kick-off positions, set plays)
  int team_number = 0;    ///< its team's number in the game state (setGameState)
  int player_number = 0;  ///< its player number in its team, 1..20 (setGameState)
};

/// The agent's declared parameters (YAML `agent`): yaw_source, max_forward_m_s,
/// robot_radius_m and the groups head, walk, vision, follower. `planner`, `planner_params` and
/// `vision.lut` are read by the scenario loader (a name, the planner's own schema, a path).
const core::ParamSchema<AgentConfig>& agentParamSchema();

/// The walk's speed limits for the planners: per-step limits over the step period, forward
/// speed capped by config.max_forward_m_s.
planning::MotionLimits motionLimits(const AgentConfig& config);

/// Every planner an agent can run, by name (the planning library's and, when built, OMPL's).
/// Immutable; thread-safe.
const planning::PlannerRegistry& plannerRegistry();

/// What the agent exposes for logs and the monitor (its own beliefs, not ground truth).
struct AgentTelemetry {
  double time_s = 0.0;                     ///< robot time of the last tick
  hal::Pose2 odometry;                     ///< believed pose in the start frame
  planning::VelocityCommand command;       ///< last walk command
  std::vector<Eigen::Vector2d> path_odom;  ///< last planned path (odometry frame)
  planning::PlanStatus plan_status = planning::PlanStatus::Ok;  ///< last planner status
  long ticks = 0;                                               ///< ticks run
  long frames = 0;                                              ///< camera frames received
  long steps = 0;                                               ///< walk steps taken
  long ik_failures = 0;        ///< ticks with an unreachable foot target
  bool goal_reached = false;   ///< planner said the goal is reached
  int obstacles = 0;           ///< obstacles tracked in the local map
  bool ball_seen = false;      ///< the last frame showed the ball
  BallBelief ball;             ///< where it believes the ball is (field frame; roles only)
  double vision_wall_s = 0.0;  ///< wall time spent in the camera pipeline so far (measured only)
  double plan_wall_s = 0.0;    ///< wall time spent planning so far (measured only)
  std::string play_phase;      ///< what its role is doing ("approach", "push", "search", ...)
  long falls = 0;              ///< falls the agent detected from its IMU (config.fall)
  long get_ups = 0;            ///< get-ups that ended upright
  bool walking = true;         ///< false while limp, getting up or blending back into the walk
  GameAction game_action = GameAction::Play;  ///< what the game state makes it do
  std::string game_reason;  ///< why ("ready", "set", "penalised", ...); empty without a state
  /// Wall time of each planning decision, s (measured only): the Planner::plan() call of every
  /// tick in which the planner searched (PlanResult::planning_time_s > 0) or made a new plan
  /// (PlanResult::replanned: path planners' accepted searches, reactive planners' every call).
  std::vector<double> replan_wall_s;
};

/// An agent driving one robot. Not thread-safe; many agents may live in one process.
class MotionSupervisor;

class Agent {
 public:
  /// An agent for `robot` (not owned; must outlive the agent). Throws core::ConfigError for an
  /// unknown planner, a bad parameter or an unusable colour table.
  Agent(const AgentConfig& config, hal::Robot& robot);
  ~Agent();

  /// Activates the robot. Must succeed before tick().
  hal::Status start();
  /// One control tick: read sensors, update odometry and vision, plan, walk, write targets.
  hal::Status tick();
  /// Deactivates the robot.
  void stop();
  /// The robot was carried to `pose_in_start` (a referee's or handler's placement, in the
  /// frame of the agent's start pose): the belief jumps there, the IMU heading is re-based and
  /// the local map, no longer valid, is cleared. Takes effect at once.
  void relocalize(const hal::Pose2& pose_in_start);
  /// The game state from now on (the referee's or the GameController's, converted). Without one
  /// the agent plays (or runs its task) as before; with one it obeys it (game_state.hpp): stands
  /// in INITIAL, SET, FINISHED, timeouts and while penalised, walks to its legal kick-off
  /// position in READY, plays in PLAYING and keeps its distance from the ball while the other
  /// team has a set play or the kick-off. Takes effect at the next tick.
  void setGameState(const GameState& state) { game_ = state; }
  /// Stops obeying a game state (back to playing as without one).
  void clearGameState() { game_.reset(); }
  /// The game state it obeys, if any.
  const std::optional<GameState>& gameState() const { return game_; }

  /// Current beliefs.
  const AgentTelemetry& telemetry() const { return telemetry_; }
  /// Attaches a listener for per-tick telemetry (not owned; null detaches). Without one the
  /// agent builds no telemetry view at all. Takes effect at the next tick; not thread-safe.
  void setTelemetryListener(TelemetryListener* listener) { listener_ = listener; }
  /// Telemetry views built so far (one per tick with a listener; 0 without one).
  long telemetryViewsBuilt() const { return views_built_; }
  /// The latest camera frame received, if any.
  const std::optional<hal::CameraFrame>& lastFrame() const { return last_frame_; }
  /// The vision pipeline (null when vision is disabled).
  const VisionPipeline* vision() const { return vision_.get(); }
  /// Configuration in use.
  const AgentConfig& config() const { return config_; }

 private:
  hal::Pose2 updateOdometry(const hal::Sensors& sensors);
  hal::Commands composeCommands(const WalkOutput& legs, const HeadTarget& head,
                                double time_s) const;
  void updateBallBelief(double dt_s);
  hal::Pose2 poseInField() const;
  Eigen::Vector2d playGoal(double time_s, HeadTarget& head, bool& hold, double keep_away_m);
  void lookAtBall(double time_s, HeadTarget& head, bool search) const;
  void lookAt(const Eigen::Vector2d& point_in_field, HeadTarget& head) const;
  Eigen::Vector2d ballTravel(const perception::GridSnapshotPtr& map, double time_s);
  Eigen::Vector2d ballTravelInField() const;
  Eigen::Vector2d dribbleGoal(double time_s, HeadTarget& head, bool& hold,
                              const perception::GridSnapshotPtr& map,
                              std::optional<planning::VelocityCommand>& direct);
  void applyMotionSupervisor(const hal::Sensors& sensors, const WalkOutput& legs, double dt_s,
                             hal::Commands& commands);
  void publish(const hal::Sensors& sensors, const HeadTarget& head, double vision_s,
               std::chrono::steady_clock::time_point t0);

  AgentConfig config_;
  hal::Robot& robot_;
  WalkEngine walk_;
  HeadControl head_;
  planning::MotionLimits limits_;
  std::unique_ptr<planning::Planner> planner_;
  std::unique_ptr<planning::Planner> ball_planner_;  // dribbling: plans the ball's way
  Eigen::Vector2d ball_travel_in_odom_{1.0, 0.0};    // dribbling: last line of travel
  planning::PathFollower follower_;
  std::unique_ptr<VisionPipeline> vision_;
  std::unique_ptr<MotionSupervisor> motion_;  // balance, falls, get-up; null when both are off
  AgentTelemetry telemetry_;
  std::optional<hal::CameraFrame> last_frame_;
  std::optional<double> last_time_s_;
  std::optional<double> imu_yaw_at_start_;
  std::optional<double> last_imu_yaw_;
  hal::Pose2 last_walk_odometry_;
  std::optional<GameState> game_;
  TelemetryListener* listener_ = nullptr;
  long views_built_ = 0;
  double tick_plan_s_ = 0.0;  // planning wall time of the current tick
};

}  // namespace turf::agents
