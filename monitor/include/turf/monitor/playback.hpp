// Pause, single step, resume and speed of a monitored run (issue 14 item 2). The run loop asks
// waitTurn() before every tick (through scenarios::RunControl, wired in apps/): paused, it blocks
// until a step or resume; at a speed > 0 it paces simulated time against an injected clock
// (real time x speed); at speed 0 it runs as fast as it can. Thread-safe: the server's threads
// command it while the loop waits in it.
#pragma once

#include <condition_variable>
#include <mutex>

namespace turf::monitor {

/// A wall clock the pacing waits on; injected so tests never sleep.
class Clock {
 public:
  virtual ~Clock() = default;
  /// Seconds on a monotonic clock.
  virtual double nowS() = 0;
  /// Returns at `t_s` (nowS() scale) or when woken; may return early (the caller re-checks).
  virtual void waitUntil(double t_s, std::unique_lock<std::mutex>& lock,
                         std::condition_variable& wake) = 0;
};

/// std::chrono::steady_clock and a timed condition-variable wait.
class SteadyClock final : public Clock {
 public:
  /// Steady-clock seconds.
  double nowS() override;
  /// wake.wait_until(t_s).
  void waitUntil(double t_s, std::unique_lock<std::mutex>& lock,
                 std::condition_variable& wake) override;
};

/// What the page shows of the run control.
struct PlaybackState {
  bool paused = false;      ///< waiting for step or resume
  double speed = 0.0;       ///< x real time; 0 = as fast as possible
  double sim_time_s = 0.0;  ///< time of the last tick let through
  long ticks = 0;           ///< ticks let through
  long pending_steps = 0;   ///< steps granted while paused, not yet run
  bool quit = false;        ///< the run was asked to end
};

/// The run control. Thread-safe.
class Playback {
 public:
  /// Control on `clock` (not owned; outlives it), starting paused or not, at `speed`.
  explicit Playback(Clock& clock, bool paused = false, double speed = 0.0);

  /// Before the tick at `sim_time_s`: blocks while paused (until a step or resume), paces at
  /// the speed. Returns false once quit() was called.
  bool waitTurn(double sim_time_s);
  /// True when waitTurn() would let the next tick through without waiting for a command.
  bool ready() const;
  /// Pauses before the next tick.
  void pause();
  /// Resumes.
  void resume();
  /// While paused: lets `ticks` more ticks through (>= 1).
  void step(long ticks = 1);
  /// Sets the speed (x real time, 0 = unpaced; clamped to 0..100).
  void setSpeed(double speed);
  /// Ends the run: waitTurn() returns false from now on.
  void quit();
  /// The current state.
  PlaybackState state() const;

 private:
  Clock& clock_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  PlaybackState s_;
  bool anchored_ = false;  // pacing anchor valid
  double anchor_wall_s_ = 0.0, anchor_sim_s_ = 0.0;
};

}  // namespace turf::monitor
