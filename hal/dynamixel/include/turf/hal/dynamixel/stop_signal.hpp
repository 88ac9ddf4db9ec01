// Safe SIGINT/SIGTERM handling: the handler only stores the signal number in a lock-free atomic
// and writes one byte to a self-pipe (both async-signal-safe); the owner's loop polls
// requested() (or the pipe's fd) and then makes the robot safe from normal code. This is the one
// piece of process-wide state in the HAL: signal dispositions are process-wide by nature.
#pragma once

namespace turf::hal::dynamixel {

/// While at least one StopSignal exists, SIGINT and SIGTERM set a stop request instead of
/// killing the process. Thread-safe; instances may nest (the last one restores the handlers).
class StopSignal {
 public:
  /// Installs the handlers (first instance only).
  StopSignal();
  /// Restores the previous handlers (last instance only).
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  /// True once SIGINT/SIGTERM arrived (while an instance existed) or request() was called here.
  bool requested() const;
  /// The signal received (0 when none, or only request() was called).
  int signalNumber() const;
  /// Readable end of the self-pipe (becomes readable when a signal arrives), for poll loops.
  int fd() const;
  /// Requests a stop as a signal would, for this instance only (tests, UI buttons).
  void request() { local_ = true; }

 private:
  bool local_ = false;
};

}  // namespace turf::hal::dynamixel
