// An emulated servo bus served on a new pseudo-terminal by a thread of its own: what
// `turf servo-emulator --pty` does, as an object for in-process use (the agent-through-the-bus
// episode mode, `turf hw run` tests). The host opens slavePath() with SerialPort like a real port.
// Reference: docs/hardware.md ("Try it without a robot").
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "turf/hal/dynamixel/emulator.hpp"
#include "turf/hal/dynamixel/posix_serial.hpp"

namespace turf::hal::dynamixel {

/// A ServoBusEmulator answering on a pty from a server thread until destroyed.
/// The emulator is thread-safe; everything else is for the owning thread.
class PtyEmulator {
 public:
  /// Creates the pty and starts serving `servos` (+ a CM-730 when config.cm730).
  static Result<std::unique_ptr<PtyEmulator>> start(EmulatorConfig config,
                                                    const std::vector<EmulatedServo>& servos);
  /// 20 servos with IDs 1..20 of the protocol's model (MX-28 for 1.0, XM430-W350 for 2.0), and
  /// a CM-730 for protocol 1.0: the DARwIn-OP (or an OP3-like robot) on a pty.
  static Result<std::unique_ptr<PtyEmulator>> humanoid(Protocol protocol, int baud_bps);
  /// Stops the server thread and closes the pty.
  ~PtyEmulator();
  PtyEmulator(const PtyEmulator&) = delete;
  PtyEmulator& operator=(const PtyEmulator&) = delete;

  /// Path of the slave side ("/dev/pts/7").
  const std::string& path() const { return master_->slavePath(); }
  /// The emulated bus (thread-safe).
  ServoBusEmulator& emulator() { return emulator_; }
  /// First server error, empty while healthy. Call after the server stopped (destructor) or
  /// when the host sees no replies.
  std::string error() const;

 private:
  PtyEmulator(EmulatorConfig config, const std::vector<EmulatedServo>& servos);

  SteadyClock clock_;
  ServoBusEmulator emulator_;
  std::unique_ptr<PtyMaster> master_;
  std::unique_ptr<EmulatorServer> server_;
  std::atomic<bool> stop_{false};
  mutable std::mutex error_mutex_;
  std::string error_;
  std::thread thread_;
};

}  // namespace turf::hal::dynamixel
