// Time for the Dynamixel HAL, injected so tests run on virtual time (no sleeps) and production on
// the monotonic clock (as ROBOTIS's LinuxMotionTimer does with CLOCK_MONOTONIC).
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>

namespace turf::hal::dynamixel {

/// Time since an arbitrary clock origin, in nanoseconds.
using Nanos = std::chrono::nanoseconds;

/// Converts seconds to Nanos (rounded to the nearest nanosecond).
Nanos secondsToNanos(double seconds);
/// Converts Nanos to seconds.
double nanosToSeconds(Nanos t);

/// A monotonic clock that can also wait. Implementations must be thread-safe.
class Clock {
 public:
  virtual ~Clock() = default;
  /// Current time.
  virtual Nanos now() const = 0;
  /// Blocks (or, for virtual clocks, jumps) until now() >= t. Returns at once if t is past.
  virtual void sleepUntil(Nanos t) = 0;
};

/// The real monotonic clock (std::chrono::steady_clock). Thread-safe.
class SteadyClock final : public Clock {
 public:
  /// Current steady-clock time.
  Nanos now() const override;
  /// Sleeps the calling thread until t.
  void sleepUntil(Nanos t) override;
};

/// A virtual clock for tests: time moves only through advance() or sleepUntil(). Thread-safe.
class ManualClock final : public Clock {
 public:
  /// Starts at t0 (default 1 s, so that "0" never looks like a valid stamp by accident).
  explicit ManualClock(Nanos t0 = std::chrono::seconds(1)) : now_(t0) {}
  /// Current virtual time.
  Nanos now() const override;
  /// Jumps to t if t is in the future (never blocks).
  void sleepUntil(Nanos t) override;
  /// Moves time forward by dt (negative dt is ignored).
  void advance(Nanos dt);

 private:
  mutable std::mutex mutex_;
  Nanos now_;
};

}  // namespace turf::hal::dynamixel
