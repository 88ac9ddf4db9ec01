// The runner (see runner.hpp). Lockstep: agents tick (in parallel when asked: each agent owns
// its robot, camera pipeline, grid and planner, and reads nothing the others write, so the
// result does not depend on the number of threads), then the movers, then the backend
// advances, then the judge judges; the same order as the seed's simulator loop.
#include "turf/scenarios/runner.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace turf::scenarios {

/// Worker threads that run one tick's agents; the caller's thread takes a share too.
struct Runner::Pool {
  explicit Pool(int extra_threads) {
    for (int k = 0; k < extra_threads; ++k) workers.emplace_back([this, k] { work(k + 1); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      quit = true;
      ++generation;
    }
    wake.notify_all();
    for (auto& t : workers) t.join();
  }

  /// Runs job(i) for i in [0, n), spread over the caller and the workers; returns when done.
  void run(int n, const std::function<void(int)>& fn) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      job = &fn;
      count = n;
      pending = static_cast<int>(workers.size());
      ++generation;
    }
    wake.notify_all();
    share(0);
    std::unique_lock<std::mutex> lock(mutex);
    done.wait(lock, [this] { return pending == 0; });
    job = nullptr;
  }

 private:
  /// Thread `slot` of `size()` runs jobs slot, slot + size, ... (a fixed split: deterministic).
  void share(int slot) {
    const int stride = static_cast<int>(workers.size()) + 1;
    for (int i = slot; i < count; i += stride) (*job)(i);
  }
  void work(int slot) {
    std::uint64_t seen = 0;
    while (true) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return generation != seen; });
        seen = generation;
        if (quit) return;
      }
      share(slot);
      {
        std::lock_guard<std::mutex> lock(mutex);
        --pending;
      }
      done.notify_one();
    }
  }

  std::vector<std::thread> workers;
  std::mutex mutex;
  std::condition_variable wake, done;
  const std::function<void(int)>* job = nullptr;
  int count = 0;
  int pending = 0;
  std::uint64_t generation = 0;
  bool quit = false;
};

Runner::Runner(Backend& backend, const std::vector<agents::AgentConfig>& configs,
               RunOptions options, Judge* judge)
    : backend_(backend), options_(std::move(options)), judge_(judge) {
  const std::size_t robots = configs.size() + options_.movers.size();
  if (static_cast<int>(robots) > backend_.robotCount())
    throw std::invalid_argument("runner: more agents and movers than robots");
  if (!options_.movers.empty() && backend_.world() == nullptr)
    throw std::invalid_argument("runner: movers need a simulated world");
  for (std::size_t i = 0; i < configs.size(); ++i)
    agents_.push_back(
        std::make_unique<agents::Agent>(configs[i], backend_.robot(static_cast<int>(i))));
  for (std::size_t m = 0; m < options_.movers.size(); ++m) {
    const int index = static_cast<int>(configs.size() + m);
    movers_.push_back(std::make_unique<MoverController>(
        options_.movers[m], options_.mover_walk, backend_.world()->spec().model,
        backend_.robot(index), options_.seed + 1000003ULL * (m + 1)));
  }
  for (std::size_t i = 0; i < agents_.size() && i < options_.hooks.telemetry.size(); ++i)
    agents_[i]->setTelemetryListener(options_.hooks.telemetry[i]);
  options_.starts.resize(configs.size());
  next_frame_t_.assign(configs.size(), 0.0);
  last_frame_count_.assign(configs.size(), 0);
  const int extra = std::min<int>(options_.threads, static_cast<int>(configs.size())) - 1;
  if (extra > 0) pool_ = std::make_unique<Pool>(extra);
}

Runner::~Runner() = default;

void Runner::logPoses(RunResult& r, double t) {
  if (t + 1e-9 < next_log_t_) return;
  const world::World* w = backend_.world();
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    PoseSample p;
    p.t_s = t;
    if (w) p.truth = w->truth(static_cast<int>(i)).base;
    if (w && w->spec().ball.present) p.ball_m = w->ballPosition().head<2>();
    p.odometry =
        i < agents_.size() ? options_.starts[i] * agents_[i]->telemetry().odometry : p.truth;
    r.robots[i].poses.push_back(p);
    if (i < agents_.size()) {
      // the planned path, kept when it changed by more than a replan's trimming
      const auto& path = agents_[i]->telemetry().path_odom;
      auto& kept = r.robots[i].planned_paths;
      if (path.size() >= 3 && kept.size() < RobotRun::kMaxPlannedPaths) {
        std::vector<Eigen::Vector2d> in_start;
        for (const auto& q : path) in_start.push_back(options_.starts[i].apply(q));
        if (kept.empty() || (kept.back().back() - in_start.back()).norm() > 1e-6 ||
            kept.back().size() != in_start.size() ||
            (kept.back()[kept.back().size() / 2] - in_start[in_start.size() / 2]).norm() > 0.05)
          kept.push_back(std::move(in_start));
      }
    }
  }
  next_log_t_ += 1.0 / options_.pose_log_rate_hz;
}

void Runner::keepFrames(RunResult& r, double t) {
  if (options_.frame_interval_s <= 0) return;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const agents::Agent& a = *agents_[i];
    if (a.telemetry().frames != last_frame_count_[i] && t + 1e-9 >= next_frame_t_[i] &&
        a.lastFrame()) {
      r.robots[i].frames.push_back(*a.lastFrame());
      next_frame_t_[i] = t + options_.frame_interval_s;
    }
    last_frame_count_[i] = a.telemetry().frames;
  }
}

std::optional<std::string> Runner::tickAgents() {
  std::vector<hal::Status> wrote(agents_.size());
  if (pool_) {
    pool_->run(static_cast<int>(agents_.size()), [&](int i) {
      wrote[static_cast<std::size_t>(i)] = agents_[static_cast<std::size_t>(i)]->tick();
    });
  } else {
    for (std::size_t i = 0; i < agents_.size(); ++i) wrote[i] = agents_[i]->tick();
  }
  for (std::size_t i = 0; i < wrote.size(); ++i)
    if (!wrote[i].ok) return "robot " + std::to_string(i) + ": " + wrote[i].message;
  return std::nullopt;
}

std::optional<std::string> Runner::tickMovers() {
  const world::World* w = backend_.world();
  for (std::size_t m = 0; m < movers_.size(); ++m) {
    const int self = static_cast<int>(agents_.size() + m);
    const hal::Status s = movers_[m]->tick(*w, self);
    if (!s.ok) return "mover " + movers_[m]->spec().name + ": " + s.message;
  }
  return std::nullopt;
}

void Runner::applyPlacements(const std::vector<Placement>& placed) {
  for (const Placement& p : placed) {
    if (p.robot < 0 || p.robot >= static_cast<int>(agents_.size())) continue;
    const std::size_t i = static_cast<std::size_t>(p.robot);
    agents_[i]->relocalize(options_.starts[i].inverse() * p.pose);
  }
}

RunResult Runner::run() {
  RunResult r;
  r.robots.resize(agents_.size() + movers_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const hal::Status up = agents_[i]->start();
    if (!up.ok) {
      for (std::size_t k = 0; k < i; ++k) agents_[k]->stop();
      throw std::runtime_error("robot " + std::to_string(i) + " failed to activate: " + up.message);
    }
  }
  for (auto& m : movers_) m->start();
  world::World* world = backend_.mutableWorld();
  if (judge_ && world) judge_->begin(*world);
  const auto wall_start = std::chrono::steady_clock::now();
  std::chrono::duration<double> in_advance{0}, in_agents{0}, in_judge{0};
  std::vector<Placement> placed;
  while (true) {
    if ((options_.stop && options_.stop()) ||
        (options_.hooks.control && !options_.hooks.control->beforeTick(backend_.timeS()))) {
      r.stopped = true;
      break;
    }
    const auto g0 = std::chrono::steady_clock::now();
    if (options_.game_state)
      if (const agents::GameState* g = options_.game_state(backend_.timeS()))
        for (auto& a : agents_) a->setGameState(*g);
    r.failure = tickAgents();
    if (!r.failure) r.failure = tickMovers();
    in_agents += std::chrono::steady_clock::now() - g0;
    if (r.failure) break;
    // log belief and truth of the same instant: the state the agents have just sensed
    logPoses(r, backend_.timeS());
    const auto a0 = std::chrono::steady_clock::now();
    backend_.advance();
    in_advance += std::chrono::steady_clock::now() - a0;
    const double t = backend_.timeS();
    keepFrames(r, t);
    if (judge_ && world) {
      const auto j0 = std::chrono::steady_clock::now();
      placed.clear();
      judge_->observe(*world, placed);
      applyPlacements(placed);
      in_judge += std::chrono::steady_clock::now() - j0;
    }
    if (observer_) observer_(*this);
    if (options_.hooks.on_tick) options_.hooks.on_tick(*this);
    if (judge_ && judge_->finished()) break;
    if (t >= options_.duration_s - 1e-9) {
      if (judge_) judge_->timeoutAt(t);
      break;
    }
  }
  for (auto& a : agents_) a->stop();
  for (auto& m : movers_) m->stop();
  r.sim_time_s = backend_.timeS();
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.advance_wall_s = in_advance.count();
  r.agents_wall_s = in_agents.count();
  r.judge_wall_s = in_judge.count();
  for (std::size_t i = 0; i < agents_.size(); ++i) r.robots[i].telemetry = agents_[i]->telemetry();
  return r;
}

}  // namespace turf::scenarios
