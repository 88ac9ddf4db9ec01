// Monitor and recorder wiring (see monitoring.hpp).
#include "turf/apps/monitoring.hpp"

#include <chrono>
#include <cstdio>

#include "turf/core/error.hpp"
#include "turf/world/world.hpp"

namespace turf::apps {

monitor::MonitorOptions parseMonitorAddress(const std::string& text) {
  monitor::MonitorOptions o;
  if (text.empty()) return o;
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  if (!host.empty()) o.address = host;
  try {
    std::size_t used = 0;
    o.port = std::stoi(port, &used);
    if (used != port.size() || o.port < 0 || o.port > 65535) throw std::invalid_argument(port);
  } catch (const std::logic_error&) {
    throw core::ConfigError("--monitor: '" + text +
                            "' is not ADDR:PORT (e.g. 127.0.0.1:8080; port 0 picks one)");
  }
  return o;
}

/// The runner's run control: the monitor's playback.
class Monitoring::Control final : public scenarios::RunControl {
 public:
  explicit Control(monitor::Playback& p) : p_(p) {}
  bool beforeTick(double time_s) override { return p_.waitTurn(time_s); }

 private:
  monitor::Playback& p_;
};

namespace {
double wallS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Monitoring::Monitoring(const MonitorFlags& flags, std::vector<monitor::MonitorRobot> robots,
                       const monitor::McapMap& run, std::function<bool()> stop)
    : flags_(flags), robots_(std::move(robots)), stop_(std::move(stop)) {
  if (flags_.monitor) {
    monitor::MonitorOptions o = parseMonitorAddress(flags_.address_port);
    o.table_dir = flags_.table_dir;
    playback_ = std::make_unique<monitor::Playback>(clock_, flags_.paused, flags_.speed);
    monitor_ = std::make_unique<monitor::Monitor>(o, *playback_, robots_);
    try {
      monitor_->start();
    } catch (const std::runtime_error& e) {
      throw core::ConfigError(std::string("--monitor: ") + e.what());
    }
    std::fprintf(stderr, "turf: monitor at %s%s\n", monitor_->url().c_str(),
                 flags_.paused ? " (paused: press resume on the page)" : "");
    control_ = std::make_unique<Control>(*playback_);
    // a stop request (Ctrl-C) must also end a paused wait
    watcher_ = std::thread([this] {
      while (!done_.load()) {
        if (stop_ && stop_()) {
          playback_->quit();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }
  if (!flags_.record.empty()) {
    try {
      recorder_ = std::make_unique<monitor::Recorder>(flags_.record, robots_, run);
    } catch (const monitor::McapError& e) {
      throw core::ConfigError(std::string("--record: ") + e.what());
    }
    recorder_->log(0.0, 2, "turf run started");
  }
  wall_start_s_ = wallS();
}

Monitoring::~Monitoring() {
  done_ = true;
  if (playback_) playback_->quit();
  if (watcher_.joinable()) watcher_.join();
  if (monitor_) monitor_->stop();
}

scenarios::RunHooks Monitoring::hooks() {
  scenarios::RunHooks h;
  if (off()) return h;
  h.control = control_.get();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (!robots_[i].agent) continue;
    auto f = std::make_unique<agents::TelemetryFanout>();
    if (monitor_) f->add(monitor_->listener(static_cast<int>(i)));
    if (recorder_) f->add(recorder_->listener(static_cast<int>(i)));
    h.telemetry.resize(i + 1, nullptr);
    h.telemetry[i] = f.get();
    fanouts_.push_back(std::move(f));
  }
  h.on_tick = [this](const scenarios::Runner& r) { onTick(r); };
  return h;
}

void Monitoring::onTick(const scenarios::Runner& runner) {
  const world::World* w = runner.backend().world();
  const double t = runner.backend().timeS();
  const bool want_monitor = monitor_ && monitor_->wantsField();
  const bool want_record = recorder_ && w && recorder_->wantsTruth(t);
  if (!want_monitor && !want_record) return;
  monitor::FieldView v;
  v.time_s = t;
  if (w) {
    const world::WorldSpec& s = w->spec();
    v.length_m = s.field.length_m;
    v.width_m = s.field.width_m;
    v.centre_m = s.field.centre_m;
    for (const auto& p : s.posts)
      v.posts.push_back({p.position_m.x(), p.position_m.y(), p.radius_m});
    for (int i = 0; i < w->robotCount() && i < static_cast<int>(robots_.size()); ++i)
      v.truth.push_back(w->truth(i).base);
    if (s.ball.present) v.ball = w->ballPosition().head<2>();
  }
  if (want_monitor) monitor_->publishField(v);
  if (want_record) recorder_->recordTruth(v);
}

void Monitoring::finish(double time_s, const std::string& summary) {
  if (recorder_) {
    recorder_->log(time_s, 2, summary);
    const std::uint64_t n = recorder_->messageCount();
    recorder_->close();
    std::fprintf(stderr, "turf: recorded %llu messages to %s\n", static_cast<unsigned long long>(n),
                 flags_.record.c_str());
  }
  if (!monitor_) return;
  const monitor::MonitorStats s = monitor_->stats();
  const double span = s.last_update_s - s.first_update_s;
  std::fprintf(stderr,
               "turf: monitor sent %ld updates (%.1f per s while a page was open), %.1f MB, "
               "%.2f ms encoding per camera update\n",
               s.updates_sent, span > 0 ? (s.updates_sent - 1) / span : 0.0, 1e-6 * s.bytes_sent,
               s.samples > 0 ? 1e3 * s.encode_s / std::max<long>(1, s.updates_sent) : 0.0);
  if (!flags_.monitor_exit && !(stop_ && stop_())) {
    std::fprintf(stderr, "turf: run over; monitor still serving at %s (Ctrl-C to exit)\n",
                 monitor_->url().c_str());
    while (!(stop_ && stop_())) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  done_ = true;
  monitor_->stop();
}

}  // namespace turf::apps
