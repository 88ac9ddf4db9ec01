// Run control (see playback.hpp).
#include "turf/monitor/playback.hpp"

#include <algorithm>
#include <chrono>

namespace turf::monitor {

double SteadyClock::nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void SteadyClock::waitUntil(double t_s, std::unique_lock<std::mutex>& lock,
                            std::condition_variable& wake) {
  const auto when = std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(t_s)));
  wake.wait_until(lock, when);
}

Playback::Playback(Clock& clock, bool paused, double speed) : clock_(clock) {
  s_.paused = paused;
  s_.speed = std::clamp(speed, 0.0, 100.0);
}

bool Playback::waitTurn(double sim_time_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    if (s_.quit) return false;
    if (s_.paused && s_.pending_steps == 0) {
      anchored_ = false;
      wake_.wait(lock);
      continue;
    }
    if (s_.speed > 0.0 && !s_.paused) {
      const double now = clock_.nowS();
      if (!anchored_) {
        anchored_ = true;
        anchor_wall_s_ = now;
        anchor_sim_s_ = sim_time_s;
      }
      const double due = anchor_wall_s_ + (sim_time_s - anchor_sim_s_) / s_.speed;
      if (now + 1e-6 < due) {
        clock_.waitUntil(due, lock, wake_);
        continue;  // re-check: paused, quit or speed may have changed meanwhile
      }
    }
    break;
  }
  if (s_.paused && s_.pending_steps > 0) --s_.pending_steps;
  s_.sim_time_s = sim_time_s;
  ++s_.ticks;
  return true;
}

bool Playback::ready() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return s_.quit || !s_.paused || s_.pending_steps > 0;
}

void Playback::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  s_.paused = true;
  s_.pending_steps = 0;
}

void Playback::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s_.paused = false;
    s_.pending_steps = 0;
    anchored_ = false;
  }
  wake_.notify_all();
}

void Playback::step(long ticks) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!s_.paused) return;
    s_.pending_steps += std::max(1L, ticks);
  }
  wake_.notify_all();
}

void Playback::setSpeed(double speed) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s_.speed = std::clamp(speed, 0.0, 100.0);
    anchored_ = false;
  }
  wake_.notify_all();
}

void Playback::quit() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s_.quit = true;
  }
  wake_.notify_all();
}

PlaybackState Playback::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return s_;
}

}  // namespace turf::monitor
