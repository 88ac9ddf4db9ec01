// In-process loopback transport for unit tests: two connected ends, bytes written at one end are
// read at the other. Runs on an injected (usually virtual) clock; never blocks the thread.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>

#include "turf/hal/dynamixel/transport.hpp"

namespace turf::hal::dynamixel {

class LoopbackPair;

/// One end of a LoopbackPair. Bytes may carry a delivery delay (to model wire and return time).
class LoopbackEnd final : public ByteTransport {
 public:
  /// Reads what is deliverable by the deadline; with a ManualClock this jumps virtual time to
  /// the delivery time of the first byte, or to the deadline on timeout.
  IoResult readSome(std::span<std::uint8_t> out, Nanos deadline) override;
  /// Queues data for the other end, deliverable at now() + delay() (never times out).
  IoResult writeAll(std::span<const std::uint8_t> data, Nanos deadline) override;
  /// Drops bytes already deliverable to this end.
  void flushInput() override;
  /// The pair's clock.
  Clock& clock() override;
  /// "loopback:a" or "loopback:b".
  std::string name() const override;
  /// Delivery delay added to bytes written from this end from now on.
  void setDelay(Nanos delay) { delay_ = delay; }
  /// Number of bytes waiting to be read at this end (deliverable or not).
  std::size_t pending() const;

 private:
  friend class LoopbackPair;
  struct Byte {
    std::uint8_t value;
    Nanos deliver_at;
  };
  LoopbackEnd(LoopbackPair& pair, int side) : pair_(pair), side_(side) {}
  LoopbackPair& pair_;
  int side_;
  Nanos delay_{0};
  std::deque<Byte> inbox_;
};

/// Two connected in-process ends sharing one clock. Not thread-safe.
class LoopbackPair {
 public:
  /// Creates the pair on the given clock (which must outlive the pair).
  explicit LoopbackPair(Clock& clock);
  /// End "a" (e.g. the host).
  LoopbackEnd& a() { return *a_; }
  /// End "b" (e.g. the device).
  LoopbackEnd& b() { return *b_; }
  /// The shared clock.
  Clock& clock() { return clock_; }

 private:
  friend class LoopbackEnd;
  Clock& clock_;
  std::unique_ptr<LoopbackEnd> a_;
  std::unique_ptr<LoopbackEnd> b_;
};

}  // namespace turf::hal::dynamixel
