// runControlLoop (see control_loop.hpp): absolute-deadline scheduling, re-based after overruns.
#include "turf/hal/dynamixel/control_loop.hpp"

#include <algorithm>

namespace turf::hal::dynamixel {

ControlLoopStats runControlLoop(Clock& clock, const ControlLoopOptions& options,
                                const std::function<bool()>& stop,
                                const std::function<hal::Status()>& tick) {
  ControlLoopStats st;
  const Nanos period = secondsToNanos(options.period_s);
  const Nanos t0 = clock.now();
  const Nanos end = options.duration_s > 0 ? t0 + secondsToNanos(options.duration_s) : Nanos::max();
  double total_s = 0.0;
  Nanos next = t0;
  while (true) {
    if (stop && stop()) {
      st.stopped = true;
      break;
    }
    if (clock.now() >= end) break;
    const Nanos begin = clock.now();
    const hal::Status s = tick();
    const Nanos done = clock.now();
    if (!s.ok && stop && stop()) {  // the robot saw the stop request first (torque off)
      st.stopped = true;
      break;
    }
    if (!s.ok) {
      st.failed = true;
      st.message = s.message;
      break;
    }
    const double took_s = nanosToSeconds(done - begin);
    ++st.ticks;
    total_s += took_s;
    st.max_tick_s = std::max(st.max_tick_s, took_s);
    next += period;
    if (done > next) {  // overrun: start a new schedule now instead of bursting to catch up
      ++st.overruns;
      next = done;
    }
    clock.sleepUntil(std::min(next, end));
  }
  st.mean_tick_s = st.ticks > 0 ? total_s / static_cast<double>(st.ticks) : 0.0;
  st.elapsed_s = nanosToSeconds(clock.now() - t0);
  return st;
}

}  // namespace turf::hal::dynamixel
