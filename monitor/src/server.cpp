// The live monitor's server (see server.hpp). cpp-httplib 0.11.4 (Debian): blocking sockets on a
// worker pool, server-sent events through a chunked content provider (its example ssesvr.cc
// shows the pattern), limits set through the runtime setters.
#include "turf/monitor/server.hpp"

#include <httplib.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "turf/agents/agent.hpp"
#include "turf/monitor/foxglove.hpp"
#include "turf/perception/label_image.hpp"
#include "web_assets.hpp"

namespace turf::monitor {
namespace {

using nlohmann::json;
constexpr std::size_t kMaxBody = 512 * 1024;  // a table (256 KiB) and slack

double wallS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A 4xx/5xx answer with a JSON error body.
void fail(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(json{{"error", message}}.dump(), "application/json");
}

/// Raised by handlers for a bad request; caught in one place.
struct BadRequest {
  int status;
  std::string message;
};

json parseBody(const httplib::Request& req) {
  json j = json::parse(req.body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw BadRequest{400, "body is not a JSON object"};
  return j;
}

template <typename T>
T field(const json& j, const char* name, std::optional<T> fallback = std::nullopt) {
  if (!j.contains(name)) {
    if (fallback) return *fallback;
    throw BadRequest{400, std::string("missing field '") + name + "'"};
  }
  try {
    return j.at(name).get<T>();
  } catch (const json::exception&) {
    throw BadRequest{400, std::string("field '") + name + "' has the wrong type"};
  }
}

json poseJson(const hal::Pose2& p) {
  return {p.x_m, p.y_m, p.heading_rad};
}
json pointsJson(const std::vector<Eigen::Vector2d>& v) {
  json a = json::array();
  for (const auto& q : v) a.push_back({q.x(), q.y()});
  return a;
}
void appendTrail(std::vector<Eigen::Vector2d>& trail, const Eigen::Vector2d& p) {
  if (!trail.empty() && (trail.back() - p).norm() < 0.02) return;
  if (trail.size() >= 4000) trail.erase(trail.begin(), trail.begin() + 2000);
  trail.push_back(p);
}

}  // namespace

/// One robot's link: telemetry in (latest sample), colour table out (training, uploads).
class Monitor::Link final : public agents::TelemetryListener {
 public:
  Link(Monitor& m, int robot) : m_(m), robot_(robot) {}

  void onTick(const agents::TickTelemetry& t) override {
    if (!trainer_ready_.load(std::memory_order_acquire) && t.colour_table) {
      std::lock_guard<std::mutex> lock(mutex_);
      trainer_ = std::make_unique<TableTrainer>(*t.colour_table);
      trainer_ready_.store(true, std::memory_order_release);
    }
    const bool selected = m_.selected_.load(std::memory_order_relaxed) == robot_;
    if (!t.frame && !selected) return;
    if (!t.frame && (t.beliefs.ticks % 10) != 0) return;  // beliefs for the field view, 10 Hz
    m_.onSample(sampleOf(t, robot_, m_.robots_[robot_].start_in_field, selected && t.frame));
  }

  std::shared_ptr<const perception::ColorTable> takeColorTable() override {
    if (!pending_flag_.load(std::memory_order_acquire)) return nullptr;
    std::lock_guard<std::mutex> lock(mutex_);
    pending_flag_ = false;
    return std::exchange(pending_, nullptr);
  }

  /// Runs f(trainer) under the lock and hands the resulting table to the agent.
  template <typename F>
  auto train(F&& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!trainer_)
      throw BadRequest{409, "robot has no colour table yet (vision off or not started)"};
    auto r = f(*trainer_);
    pending_ = trainer_->shared();
    pending_flag_ = true;
    ++table_version_;
    return r;
  }
  /// The table in use (or about to be).
  std::shared_ptr<const perception::ColorTable> table() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!trainer_) throw BadRequest{409, "robot has no colour table yet"};
    return trainer_->shared();
  }
  json trainState() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!trainer_) return nullptr;
    return {{"clicks", trainer_->clicks()},
            {"undo", trainer_->undoDepth()},
            {"version", table_version_}};
  }

 private:
  Monitor& m_;
  int robot_;
  std::mutex mutex_;
  std::unique_ptr<TableTrainer> trainer_;
  std::atomic<bool> trainer_ready_{false};
  std::shared_ptr<const perception::ColorTable> pending_;
  std::atomic<bool> pending_flag_{false};
  long table_version_ = 0;
};

struct Monitor::Server {
  httplib::Server http;
};

Monitor::Monitor(const MonitorOptions& options, Playback& playback,
                 std::vector<MonitorRobot> robots)
    : options_(options), playback_(playback), robots_(std::move(robots)) {
  const std::size_t n = robots_.size();
  for (std::size_t i = 0; i < n; ++i) links_.push_back(std::make_unique<Link>(*this, int(i)));
  latest_.resize(n);
  sample_id_.assign(n, 0);
  cached_images_.resize(n);
  cached_id_.assign(n, 0);
  truth_trail_.resize(n);
  belief_trail_.resize(n);
  beliefs_.resize(n);
  paths_.resize(n);
  for (std::size_t i = 0; i < n; ++i) beliefs_[i] = robots_[i].start_in_field;
}

Monitor::~Monitor() {
  stop();
}

agents::TelemetryListener* Monitor::listener(int robot) {
  return links_.at(static_cast<std::size_t>(robot)).get();
}

std::string Monitor::url() const {
  return "http://" + options_.address + ":" + std::to_string(port_) + "/";
}

bool Monitor::wantsField() {
  const double now = wallS();
  if (now < next_field_wall_s_.load(std::memory_order_relaxed)) return false;
  next_field_wall_s_.store(now + 0.05, std::memory_order_relaxed);
  return true;
}

void Monitor::publishField(const FieldView& view) {
  auto f = std::make_shared<const FieldView>(view);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < f->truth.size() && i < truth_trail_.size(); ++i)
      appendTrail(truth_trail_[i], f->truth[i].position());
    field_ = std::move(f);
    ++version_;
  }
  changed_.notify_all();
}

void Monitor::onSample(RobotSample sample) {
  const std::size_t r = static_cast<std::size_t>(sample.robot);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    beliefs_[r] = sample.belief_in_field;
    appendTrail(belief_trail_[r], sample.belief_in_field.position());
    paths_[r] = sample.path_in_field;
    if (sample.frame) {
      latest_[r] = std::make_shared<const RobotSample>(std::move(sample));
      ++sample_id_[r];
      ++stats_.samples;
    } else if (!latest_[r] || !latest_[r]->frame) {
      latest_[r] = std::make_shared<const RobotSample>(std::move(sample));
      ++sample_id_[r];
    }
    ++version_;
  }
  changed_.notify_all();
}

MonitorStats Monitor::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

std::string Monitor::stateJson() const {
  const PlaybackState p = playback_.state();
  json robots = json::array();
  for (std::size_t i = 0; i < robots_.size(); ++i)
    robots.push_back({{"index", i}, {"name", robots_[i].name}, {"agent", robots_[i].agent}});
  const MonitorStats s = stats();
  const double span = s.last_update_s - s.first_update_s;
  return json{{"robots", robots},
              {"selected", selected_.load()},
              {"playback",
               {{"paused", p.paused},
                {"speed", p.speed},
                {"sim_time_s", p.sim_time_s},
                {"ticks", p.ticks},
                {"pending_steps", p.pending_steps}}},
              {"monitor",
               {{"updates_sent", s.updates_sent},
                {"updates_per_s", span > 0 ? (s.updates_sent - 1) / span : 0.0},
                {"samples", s.samples}}},
              {"save_dir", !options_.table_dir.empty()}}
      .dump();
}

std::string Monitor::updateJson(int robot, std::uint64_t& last_sample_id) {
  std::shared_ptr<const RobotSample> sample;
  std::shared_ptr<const FieldView> field;
  std::uint64_t id = 0;
  json field_robots = json::array();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sample = latest_[static_cast<std::size_t>(robot)];
    id = sample_id_[static_cast<std::size_t>(robot)];
    field = field_;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      json r = {{"name", robots_[i].name},
                {"agent", robots_[i].agent},
                {"truth_trail", pointsJson(truth_trail_[i])}};
      if (field && i < field->truth.size()) r["truth"] = poseJson(field->truth[i]);
      if (robots_[i].agent) {
        r["belief"] = poseJson(beliefs_[i]);
        r["belief_trail"] = pointsJson(belief_trail_[i]);
        r["path"] = pointsJson(paths_[i]);
      }
      field_robots.push_back(std::move(r));
    }
  }
  json u;
  u["robot"] = robot;
  u["state"] = json::parse(stateJson());
  json f = {{"robots", std::move(field_robots)}};
  if (field) {
    f["time_s"] = field->time_s;
    f["length_m"] = field->length_m;
    f["width_m"] = field->width_m;
    f["centre"] = {field->centre_m.x(), field->centre_m.y()};
    json posts = json::array();
    for (const auto& p : field->posts) posts.push_back({p.x(), p.y(), p.z()});
    f["posts"] = std::move(posts);
    if (field->ball) f["ball"] = {field->ball->x(), field->ball->y()};
  }
  u["field"] = std::move(f);
  u["train"] = links_[static_cast<std::size_t>(robot)]->trainState();
  if (sample) {
    u["t"] = sample->time_s;
    u["vars"] = sample->vars;
    u["sample"] = id;
  }
  if (sample && sample->frame && id != last_sample_id) {
    // images of a new sample: encoded once per sample, shared by every client
    std::string images;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (cached_id_[static_cast<std::size_t>(robot)] == id)
        images = cached_images_[static_cast<std::size_t>(robot)];
    }
    if (images.empty()) {
      const double e0 = wallS();
      json im;
      im["camera"] = base64Encode(encodeJpeg(*sample->frame));
      im["width"] = sample->frame->width;
      im["height"] = sample->frame->height;
      if (sample->vision) {
        const agents::VisionOutput& v = *sample->vision;
        im["labels"] = base64Encode(encodeLabels(v.label_a));
        im["label_scale"] = v.label_a.scale_px;
        im["contour"] = {{"rows", v.contour.boundary_row},
                         {"scale", v.contour.scale_px * v.label_a.scale_px},
                         {"states", json::array()}};
        for (auto s : v.contour.state) im["contour"]["states"].push_back(int(s));
        const auto finite = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
        im["horizon"] = {finite(v.horizon_left_px), finite(v.horizon_right_px)};
        json pts = json::array();
        for (const auto& p : v.scan.hitPoints()) pts.push_back({p.x(), p.y()});
        im["points"] = std::move(pts);
      }
      if (sample->grid) {
        const GridRaster& g = *sample->grid;
        im["grid"] = {
            {"data", base64Encode({reinterpret_cast<const char*>(g.data.data()), g.data.size()})},
            {"columns", g.columns},
            {"rows", g.rows},
            {"cell_m", g.cell_m},
            {"x0_m", g.x0_m},
            {"y0_m", g.y0_m}};
      }
      images = im.dump();
      std::lock_guard<std::mutex> lock(mutex_);
      cached_images_[static_cast<std::size_t>(robot)] = images;
      cached_id_[static_cast<std::size_t>(robot)] = id;
      stats_.encode_s += wallS() - e0;
    }
    u["images"] = json::parse(images);
    last_sample_id = id;
  }
  return u.dump();
}

void Monitor::start() {
  server_ = std::make_unique<Server>();
  httplib::Server& s = server_->http;
  const int threads = std::max(4, options_.threads);
  s.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<size_t>(threads)); };
  s.set_payload_max_length(kMaxBody);
  s.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (req.method != "GET" && req.method != "POST") {
      fail(res, 405, "method " + req.method + " not allowed (GET or POST)");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.has_header("Transfer-Encoding") || req.get_header_value_count("Content-Length") > 1) {
      fail(res, 411, "send a body with a single Content-Length (no chunked uploads)");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.has_header("Content-Length") &&
        std::strtoull(req.get_header_value("Content-Length").c_str(), nullptr, 10) > kMaxBody) {
      fail(res, 413, "body over " + std::to_string(kMaxBody) + " bytes");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) {
      const std::string what = res.status == 413 ? "body too large" : "no such resource";
      res.set_content(json{{"error", what}}.dump(), "application/json");
    }
  });
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const BadRequest& b) {
          fail(res, b.status, b.message);
        } catch (const std::invalid_argument& e) {
          fail(res, 400, e.what());
        } catch (const std::exception& e) {
          fail(res, 500, e.what());
        } catch (...) {
          fail(res, 500, "internal error");
        }
      });

  for (const WebAsset& a : webAssets()) {
    const std::string path = std::string("/") + (a.name == std::string("index.html") ? "" : a.name);
    s.Get(path, [a](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(a.data, a.type);
    });
  }

  const auto robotOf = [this](int r) {
    if (r < 0 || r >= static_cast<int>(robots_.size()))
      throw BadRequest{404, "unknown robot " + std::to_string(r) + " (0.." +
                                std::to_string(robots_.size() - 1) + ")"};
    if (!robots_[static_cast<std::size_t>(r)].agent)
      throw BadRequest{404, "robot " + std::to_string(r) + " is a mover (no agent)"};
    return r;
  };
  const auto robotParam = [robotOf](const httplib::Request& req) {
    if (!req.has_param("robot")) return robotOf(0);
    const std::string v = req.get_param_value("robot");
    try {
      std::size_t used = 0;
      const int r = std::stoi(v, &used);
      if (used != v.size()) throw std::invalid_argument(v);
      return robotOf(r);
    } catch (const std::logic_error&) {
      throw BadRequest{400, "robot must be an integer, got '" + v + "'"};
    }
  };

  s.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(stateJson(), "application/json");
  });

  s.Get("/api/stream", [this, robotParam](const httplib::Request& req, httplib::Response& res) {
    const int robot = robotParam(req);
    selected_.store(robot);
    res.set_header("Cache-Control", "no-store");
    auto last_version = std::make_shared<std::uint64_t>(~0ULL);
    auto last_sample = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider("text/event-stream", [this, robot, last_version, last_sample](
                                                              size_t, httplib::DataSink& sink) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait_for(lock, std::chrono::milliseconds(500),
                          [&] { return stopping_.load() || version_ != *last_version; });
        if (stopping_.load()) return false;
        if (version_ == *last_version) {
          lock.unlock();
          return sink.write(": keep-alive\n\n", 14);
        }
        *last_version = version_;
      }
      const std::string msg = "data: " + updateJson(robot, *last_sample) + "\n\n";
      if (!sink.write(msg.data(), msg.size())) return false;
      std::lock_guard<std::mutex> lock(mutex_);
      const double now = wallS();
      if (stats_.updates_sent == 0) stats_.first_update_s = now;
      stats_.last_update_s = now;
      ++stats_.updates_sent;
      stats_.bytes_sent += static_cast<long>(msg.size());
      return true;
    });
  });

  s.Post("/api/control", [this](const httplib::Request& req, httplib::Response& res) {
    const json j = parseBody(req);
    const std::string action = field<std::string>(j, "action");
    if (action == "pause") {
      playback_.pause();
    } else if (action == "resume") {
      playback_.resume();
    } else if (action == "step") {
      const long ticks = field<long>(j, "ticks", 1L);
      if (ticks < 1 || ticks > 100000) throw BadRequest{400, "ticks must be 1..100000"};
      playback_.step(ticks);
    } else if (action == "speed") {
      const double speed = field<double>(j, "speed");
      if (!(speed >= 0.0 && speed <= 100.0)) throw BadRequest{400, "speed must be 0..100"};
      playback_.setSpeed(speed);
    } else {
      throw BadRequest{400, "unknown action '" + action + "' (pause, resume, step, speed)"};
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++version_;
    }
    changed_.notify_all();
    res.set_content(stateJson(), "application/json");
  });

  s.Post("/api/train", [this, robotOf](const httplib::Request& req, httplib::Response& res) {
    const json j = parseBody(req);
    const int robot = robotOf(field<int>(j, "robot"));
    TrainClick c;
    c.col = field<int>(j, "col");
    c.row = field<int>(j, "row");
    c.threshold = field<int>(j, "threshold", 14);
    if (c.threshold < 0 || c.threshold > 128) throw BadRequest{400, "threshold must be 0..128"};
    const std::string cls = field<std::string>(j, "class");
    c.class_bit = perception::color::bitFromName(cls);
    if (c.class_bit == 0) throw BadRequest{400, "unknown class '" + cls + "'"};
    c.positive = field<bool>(j, "positive", true);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto& sample = latest_[static_cast<std::size_t>(robot)];
      if (!sample || !sample->frame)
        throw BadRequest{409, "no camera frame of robot " + std::to_string(robot) +
                                  " yet (open its stream first)"};
      c.frame = sample->frame;
    }
    if (c.col < 0 || c.row < 0 || c.col >= c.frame->width || c.row >= c.frame->height)
      throw BadRequest{400, "pixel outside the " + std::to_string(c.frame->width) + "x" +
                                std::to_string(c.frame->height) + " frame"};
    const int pixels =
        links_[static_cast<std::size_t>(robot)]->train([&](TableTrainer& t) { return t.click(c); });
    res.set_content(json{{"region_pixels", pixels},
                         {"train", links_[static_cast<std::size_t>(robot)]->trainState()}}
                        .dump(),
                    "application/json");
  });

  s.Post("/api/undo", [this, robotOf](const httplib::Request& req, httplib::Response& res) {
    const json j = parseBody(req);
    const int robot = robotOf(field<int>(j, "robot"));
    const bool undone =
        links_[static_cast<std::size_t>(robot)]->train([](TableTrainer& t) { return t.undo(); });
    res.set_content(
        json{{"undone", undone}, {"train", links_[static_cast<std::size_t>(robot)]->trainState()}}
            .dump(),
        "application/json");
  });

  s.Get("/api/table", [this, robotParam](const httplib::Request& req, httplib::Response& res) {
    const int robot = robotParam(req);
    const auto table = links_[static_cast<std::size_t>(robot)]->table();
    res.set_header("Content-Disposition",
                   "attachment; filename=\"robot" + std::to_string(robot) + ".lut\"");
    res.set_content(
        std::string(reinterpret_cast<const char*>(table->data()), perception::ColorTable::kSize),
        "application/octet-stream");
  });

  // A table upload is read through a content reader: a plain handler would let the library parse
  // a body sent as application/x-www-form-urlencoded (curl's default for --data-binary) as a
  // form, which the Debian build caps at 8 KiB (413) before the handler runs.
  s.Post("/api/table", [this, robotParam](const httplib::Request& req, httplib::Response& res,
                                          const httplib::ContentReader& reader) {
    const int robot = robotParam(req);
    std::string body;
    reader([&body](const char* data, std::size_t length) {
      body.append(data, length);
      return body.size() <= kMaxBody;
    });
    if (body.size() != perception::ColorTable::kSize)
      throw BadRequest{422, "a colour table is exactly " +
                                std::to_string(perception::ColorTable::kSize) + " bytes, got " +
                                std::to_string(body.size())};
    const perception::ColorTable t = perception::ColorTable::fromBytes(
        {reinterpret_cast<const std::uint8_t*>(body.data()), body.size()}, "upload");
    links_[static_cast<std::size_t>(robot)]->train([&](TableTrainer& tr) {
      tr.load(t);
      return 0;
    });
    res.set_content(
        json{{"loaded", true}, {"train", links_[static_cast<std::size_t>(robot)]->trainState()}}
            .dump(),
        "application/json");
  });

  s.Post("/api/table/save", [this, robotOf](const httplib::Request& req, httplib::Response& res) {
    const json j = parseBody(req);
    const int robot = robotOf(field<int>(j, "robot"));
    const std::string name = field<std::string>(j, "name");
    if (options_.table_dir.empty())
      throw BadRequest{403,
                       "saving on the server is off (start with --monitor-dir DIR); "
                       "use the download instead"};
    const bool plain = !name.empty() && name.size() <= 100 &&
                       name.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                           "0123456789._-") == std::string::npos &&
                       name.front() != '.';
    if (!plain) throw BadRequest{400, "name must be a plain file name ([A-Za-z0-9._-], no path)"};
    const std::string path = (std::filesystem::path(options_.table_dir) / name).string();
    links_[static_cast<std::size_t>(robot)]->table()->save(path);
    res.set_content(json{{"saved", path}}.dump(), "application/json");
  });

  const int port = options_.port == 0
                       ? s.bind_to_any_port(options_.address)
                       : (s.bind_to_port(options_.address, options_.port) ? options_.port : -1);
  if (port <= 0)
    throw std::runtime_error("monitor: cannot listen on " + options_.address + ":" +
                             std::to_string(options_.port));
  port_ = port;
  thread_ = std::thread([this] { server_->http.listen_after_bind(); });
}

void Monitor::stop() {
  if (stopping_.exchange(true)) return;
  changed_.notify_all();
  if (server_) server_->http.stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace turf::monitor
