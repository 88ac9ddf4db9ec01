// One runner for N robots (issue 8 item 2): a lockstep loop that owns the agents, ticks them,
// moves the backend on one control period (simulation: one World::step; hardware: wait for the
// next period), lets the referee judge the step from ground truth when there is one, and keeps
// the logs (8 Hz poses of every robot, kept camera frames). The robots come from an injected
// Backend: the in-process simulated robots (SimBackend here), the serial-bus bridge or real
// hardware (apps/). No wall clock inside the loop: the wall time is only measured around it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "turf/agents/agent.hpp"
#include "turf/scenarios/movers.hpp"
#include "turf/world/world.hpp"

namespace turf::scenarios {

/// Where the agents' robots are and what moves time on.
class Backend {
 public:
  virtual ~Backend() = default;
  /// Number of robots.
  virtual int robotCount() const = 0;
  /// The hal::Robot agent `i` drives (owned by the backend).
  virtual hal::Robot& robot(int i) = 0;
  /// One control period after every agent ticked: steps the world, or waits for the clock.
  virtual void advance() = 0;
  /// Time since the start, s (simulation time, or the hardware clock).
  virtual double timeS() const = 0;
  /// The simulated world (ground truth for the referee and the logs); null on hardware.
  virtual const world::World* world() const { return nullptr; }
  /// The same world for a referee's placements (ball, robots); null on hardware.
  virtual world::World* mutableWorld() { return nullptr; }
};

/// Run control (issue 14: the monitor's pause, single step, resume and speed): asked by the loop
/// before every tick. It may block (paused) or pace the loop against its own injected clock; the
/// loop itself never sleeps or reads a wall clock. Called on the loop's thread.
class RunControl {
 public:
  virtual ~RunControl() = default;
  /// Before the tick at backend time `time_s`: returns when that tick may run; false ends the
  /// run (as a stop request).
  virtual bool beforeTick(double time_s) = 0;
};

class Runner;

/// What an application plugs into a run besides its robots (the monitor, a recorder); all
/// empty by default, which costs nothing.
struct RunHooks {
  RunControl* control = nullptr;  ///< asked before every tick (not owned); null: free running
  /// Per agent (by index; shorter is fine): a telemetry listener attached before the run (not
  /// owned; null entries leave that agent without one).
  std::vector<agents::TelemetryListener*> telemetry;
  /// Called after every tick, after the runner's own observer (ground truth for a monitor).
  std::function<void(const Runner&)> on_tick;
};

/// A robot a referee put somewhere (kick-off, after a goal): the runner tells its agent, as a
/// robot handler's placement is told to a real robot.
struct Placement {
  int robot = -1;   ///< world robot index
  hal::Pose2 pose;  ///< where it stands now, scenario frame
};

/// The rules of a run, judged from ground truth after every step (architecture.md: agents never
/// read them). A judge may act as a referee on the world (place the ball, knock a robot down,
/// reset to kick-off) and reports robots it placed.
class Judge {
 public:
  virtual ~Judge() = default;
  /// Takes the robots' initial truth (once, before the first step).
  virtual void begin(world::World& world) = 0;
  /// Judges the step that just ended; appends the robots it placed to `placed`.
  virtual void observe(world::World& world, std::vector<Placement>& placed) = 0;
  /// The run's time is over at `time_s`.
  virtual void timeoutAt(double time_s) = 0;
  /// True when the run is decided (every robot judged, or the match over).
  virtual bool finished() const = 0;
};

/// The in-process simulated robots of a World built for this run.
class SimBackend final : public Backend {
 public:
  /// Builds the world of `spec` with `seed`.
  SimBackend(const world::WorldSpec& spec, std::uint64_t seed) : world_(spec, seed) {}
  /// The world's robot count.
  int robotCount() const override { return world_.robotCount(); }
  /// The world's simulated robot `i`.
  hal::Robot& robot(int i) override { return world_.robot(i); }
  /// One World::step().
  void advance() override { world_.step(); }
  /// Simulation time.
  double timeS() const override { return world_.time(); }
  /// The world.
  const world::World* world() const override { return &world_; }
  /// The world, mutable (for renders of frames, truth and a referee's placements).
  world::World* mutableWorld() override { return &world_; }

 private:
  world::World world_;
};

/// One row of a pose log.
struct PoseSample {
  double t_s = 0.0;     ///< time
  hal::Pose2 truth;     ///< ground truth of the torso in the scenario frame (zero without one)
  hal::Pose2 odometry;  ///< the agent's belief mapped into the scenario frame via its start
  std::optional<Eigen::Vector2d> ball_m;  ///< the ball's true position (worlds with a ball)
};

/// What the runner kept of one robot (agents first, then movers).
struct RobotRun {
  std::vector<PoseSample> poses;         ///< pose log at the run's rate
  std::vector<hal::CameraFrame> frames;  ///< kept frames (frame_interval_s > 0)
  agents::AgentTelemetry telemetry;      ///< the agent's beliefs at the end (agents only)
  /// The planner's path (start frame) whenever it changed, sampled at the pose-log rate; at
  /// most kMaxPlannedPaths are kept (agents only).
  std::vector<std::vector<Eigen::Vector2d>> planned_paths;
  static constexpr std::size_t kMaxPlannedPaths = 200;  ///< cap on planned_paths
};

/// What a run produced.
struct RunResult {
  std::vector<RobotRun> robots;        ///< per robot, in backend order
  double sim_time_s = 0.0;             ///< time at the end
  bool stopped = false;                ///< ended by the stop request (a signal)
  std::optional<std::string> failure;  ///< a robot's read/write failed: its message
  double wall_time_s = 0.0;            ///< wall time of the loop (measured, not used in it)
  double advance_wall_s = 0.0;         ///< part of it spent in Backend::advance()
  double agents_wall_s = 0.0;          ///< part of it spent ticking agents and movers
  double judge_wall_s = 0.0;           ///< part of it spent judging
};

/// What the loop is told besides the agents.
struct RunOptions {
  double duration_s = 60.0;        ///< the run ends at this time (referee: timeout)
  double pose_log_rate_hz = 8.0;   ///< pose log rate
  double frame_interval_s = 0.0;   ///< > 0: keep a camera frame this often per robot
  std::vector<hal::Pose2> starts;  ///< each agent's start in the scenario frame
  std::vector<MoverSpec> movers;   ///< scripted movers on the robots after the agents
  std::uint64_t seed = 1;          ///< episode seed (movers' random walks)
  agents::WalkParams mover_walk;   ///< the walk the movers walk with
  int threads = 1;                 ///< agents ticked in parallel on this many threads
  std::function<bool()> stop;      ///< polled every tick; true ends the run (stopped)
  /// Polled before every tick with the backend's time: a non-null game state is given to every
  /// agent (Agent::setGameState) for that tick; null leaves them as they are.
  std::function<const agents::GameState*(double time_s)> game_state;
  RunHooks hooks;  ///< run control, telemetry listeners, a tick observer (monitor, recorder)
};

/// The loop. Not thread-safe; one per run.
class Runner {
 public:
  /// Agents for the backend's robots 0..configs.size()-1 and the options' movers on the robots
  /// after them, judged by `judge` when given. Throws core::ConfigError from an agent's
  /// configuration, std::invalid_argument when the backend has too few robots or movers are
  /// asked for without a simulated world.
  Runner(Backend& backend, const std::vector<agents::AgentConfig>& configs, RunOptions options,
         Judge* judge = nullptr);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  /// Called after every tick (agents ticked, backend advanced, judge judged).
  void onTick(std::function<void(const Runner&)> observer) { observer_ = std::move(observer); }
  /// Starts the robots, runs until the judge says the run is decided, the duration is over,
  /// the stop request comes or a robot fails; deactivates the robots. Throws
  /// std::runtime_error when a robot fails to activate.
  RunResult run();

  /// Agent `i`.
  const agents::Agent& agent(int i) const { return *agents_.at(static_cast<std::size_t>(i)); }
  /// Number of agents.
  int agentCount() const { return static_cast<int>(agents_.size()); }
  /// Mover `i` (world robot agentCount() + i).
  const MoverController& mover(int i) const { return *movers_.at(static_cast<std::size_t>(i)); }
  /// Number of movers.
  int moverCount() const { return static_cast<int>(movers_.size()); }
  /// The backend.
  Backend& backend() const { return backend_; }

 private:
  void logPoses(RunResult& r, double t);
  void keepFrames(RunResult& r, double t);
  std::optional<std::string> tickAgents();
  std::optional<std::string> tickMovers();
  void applyPlacements(const std::vector<Placement>& placed);

  struct Pool;
  Backend& backend_;
  RunOptions options_;
  Judge* judge_;
  std::vector<std::unique_ptr<agents::Agent>> agents_;
  std::vector<std::unique_ptr<MoverController>> movers_;
  std::unique_ptr<Pool> pool_;
  std::function<void(const Runner&)> observer_;
  double next_log_t_ = 0.0;
  std::vector<double> next_frame_t_;
  std::vector<long> last_frame_count_;
};

}  // namespace turf::scenarios
