// PtyEmulator (see pty_emulator.hpp): EmulatorServer::serve on a thread over a PtyMaster.
#include "turf/hal/dynamixel/pty_emulator.hpp"

namespace turf::hal::dynamixel {

Result<std::unique_ptr<PtyEmulator>> PtyEmulator::start(EmulatorConfig config,
                                                        const std::vector<EmulatedServo>& servos) {
  using R = Result<std::unique_ptr<PtyEmulator>>;
  std::unique_ptr<PtyEmulator> self(new PtyEmulator(std::move(config), servos));
  auto master = PtyMaster::open(self->clock_);
  if (!master) return R::fail(master.error());
  self->master_ = std::move(master.value());
  self->server_ = std::make_unique<EmulatorServer>(self->emulator_, *self->master_);
  PtyEmulator* raw = self.get();
  self->thread_ = std::thread([raw] {
    auto r = raw->server_->serve([raw] { return raw->stop_.load(); }, Nanos::max());
    if (!r) {
      std::lock_guard lock(raw->error_mutex_);
      raw->error_ = r.error();
    }
  });
  return R::ok(std::move(self));
}

Result<std::unique_ptr<PtyEmulator>> PtyEmulator::humanoid(Protocol protocol, int baud_bps) {
  EmulatorConfig c;
  c.protocol = protocol;
  c.baud_bps = baud_bps;
  c.cm730 = protocol == Protocol::V1;
  std::vector<std::uint8_t> ids;
  for (int id = 1; id <= 20; ++id) ids.push_back(static_cast<std::uint8_t>(id));
  const ServoModel& model = protocol == Protocol::V1 ? mx28() : xm430W350();
  return start(c, ServoBusEmulator::uniform(ids, model));
}

PtyEmulator::PtyEmulator(EmulatorConfig config, const std::vector<EmulatedServo>& servos)
    : emulator_(std::move(config), servos) {}

PtyEmulator::~PtyEmulator() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::string PtyEmulator::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

}  // namespace turf::hal::dynamixel
