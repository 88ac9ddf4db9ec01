// MCAP recordings of runs (see recorder.hpp).
#include "turf/monitor/recorder.hpp"

#include "turf/agents/agent.hpp"
#include "turf/monitor/foxglove.hpp"
#include "turf/monitor/sample.hpp"

namespace turf::monitor {
namespace {

using nlohmann::json;

json lineStrip(const std::vector<Eigen::Vector2d>& pts, const json& colour, double z) {
  json p = json::array();
  for (const auto& q : pts) p.push_back({{"x", q.x()}, {"y", q.y()}, {"z", z}});
  return {{"type", 0},
          {"pose", foxPose(0, 0, 0)},
          {"thickness", 0.02},
          {"scale_invariant", false},
          {"points", p},
          {"color", colour},
          {"colors", json::array()},
          {"indices", json::array()}};
}

json entity(double t_s, const std::string& frame, const std::string& id) {
  json e = {{"timestamp", foxTime(t_s)},
            {"frame_id", frame},
            {"id", id},
            {"lifetime", {{"sec", 0}, {"nsec", 0}}},
            {"frame_locked", false},
            {"metadata", json::array()}};
  for (const char* k :
       {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"})
    e[k] = json::array();
  return e;
}

json cylinder(double x, double y, double r, double h, const json& colour) {
  return {{"pose", foxPose(x, y, 0, 0.5 * h)},
          {"size", {{"x", 2 * r}, {"y", 2 * r}, {"z", h}}},
          {"bottom_scale", 1.0},
          {"top_scale", 1.0},
          {"color", colour}};
}

json transform(double t_s, const std::string& child, const hal::Pose2& p) {
  const json pose = foxPose(p.x_m, p.y_m, p.heading_rad);
  return {{"timestamp", foxTime(t_s)},
          {"parent_frame_id", "field"},
          {"child_frame_id", child},
          {"translation", pose["position"]},
          {"rotation", pose["orientation"]}};
}

}  // namespace

class Recorder::Link final : public agents::TelemetryListener {
 public:
  Link(Recorder& r, int robot) : r_(r), robot_(robot) {}
  void onTick(const agents::TickTelemetry& t) override { r_.onTick(robot_, t); }

 private:
  Recorder& r_;
  int robot_;
};

Recorder::Recorder(const std::string& path, std::vector<MonitorRobot> robots, const McapMap& run)
    : writer_(path, "turf recorder (monitor/src/mcap.cpp)"), robots_(std::move(robots)) {
  writer_.addMetadata("turf.run", run);
  std::map<std::string, std::uint16_t> schema;
  for (const char* n : {kCompressedImage, kRawImage, kGrid, kSceneUpdate, kFrameTransform, kLog,
                        kAgentTelemetry, kProprioception})
    schema[n] = writer_.addSchema(n, "jsonschema", jsonSchema(n));
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    links_.push_back(std::make_unique<Link>(*this, static_cast<int>(i)));
    const std::string p = "/robot" + std::to_string(i);
    const McapMap meta{{"robot", robots_[i].name}};
    Channels c{};
    if (robots_[i].agent) {
      c.camera = writer_.addChannel(schema[kCompressedImage], p + "/camera", "json", meta);
      c.raw = writer_.addChannel(schema[kRawImage], p + "/camera_raw", "json", meta);
      c.proprio = writer_.addChannel(schema[kProprioception], p + "/proprioception", "json", meta);
      c.labels = writer_.addChannel(schema[kCompressedImage], p + "/labels", "json", meta);
      c.telemetry = writer_.addChannel(schema[kAgentTelemetry], p + "/telemetry", "json", meta);
      c.grid = writer_.addChannel(schema[kGrid], p + "/grid", "json", meta);
      c.scene = writer_.addChannel(schema[kSceneUpdate], p + "/scene", "json", meta);
    }
    channels_.push_back(c);
  }
  frames_.assign(robots_.size(), 0);
  tf_ = writer_.addChannel(schema[kFrameTransform], "/tf", "json");
  truth_ = writer_.addChannel(schema[kSceneUpdate], "/truth/scene", "json");
  log_ = writer_.addChannel(schema[kLog], "/log", "json");
}

Recorder::~Recorder() {
  try {
    close();
  } catch (const McapError&) {
    // nothing to report to from a destructor
  }
}

agents::TelemetryListener* Recorder::listener(int robot) {
  return links_.at(static_cast<std::size_t>(robot)).get();
}

std::uint64_t Recorder::messageCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return writer_.messageCount();
}

void Recorder::onTick(int robot, const agents::TickTelemetry& t) {
  const double ts = t.beliefs.time_s;
  const std::uint64_t ns = toNs(ts);
  const std::string frame_id = "robot" + std::to_string(robot);
  const json telemetry = telemetryJson(t, robot);
  // encoding happens outside the lock (agents may tick on several threads)
  std::string camera, raw, proprio, labels, grid, scene, tf;
  const bool framed = t.frame != nullptr;
  long frame_no = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (framed) frame_no = frames_[static_cast<std::size_t>(robot)]++;
  }
  if (framed) {
    const hal::CameraFrame& f = *t.frame;
    camera = json{{"timestamp", foxTime(f.stamp_s)},
                  {"frame_id", frame_id + "/camera"},
                  {"format", "jpeg"},
                  {"data", base64Encode(encodeJpeg(f))}}
                 .dump();
    raw =
        json{{"timestamp", foxTime(f.stamp_s)},
             {"frame_id", frame_id + "/camera"},
             {"width", f.width},
             {"height", f.height},
             {"encoding", "yuyv"},
             {"step", f.strideBytes()},
             {"data", base64Encode({reinterpret_cast<const char*>(f.yuyv.data()), f.yuyv.size()})}}
            .dump();
    json joints = json::array();
    for (const auto& j : t.sensors.joints) joints.push_back(j.position_rad);
    const hal::ImuSample& imu = t.sensors.imu;
    proprio =
        json{{"timestamp", foxTime(ts)},
             {"frame_sequence", f.sequence},
             {"joints", joints},
             {"imu",
              {{"roll", imu.roll_rad},
               {"pitch", imu.pitch_rad},
               {"yaw", imu.yaw_rad},
               {"gyro",
                {{"x", imu.gyro_rad_s.x()}, {"y", imu.gyro_rad_s.y()}, {"z", imu.gyro_rad_s.z()}}},
               {"accel",
                {{"x", imu.accel_m_s2.x()}, {"y", imu.accel_m_s2.y()}, {"z", imu.accel_m_s2.z()}}},
               {"valid", imu.valid}}},
             {"intrinsics",
              {{"fx", f.intrinsics.fx_px},
               {"fy", f.intrinsics.fy_px},
               {"cx", f.intrinsics.cx_px},
               {"cy", f.intrinsics.cy_px}}}}
            .dump();
    if (t.vision)
      labels = json{{"timestamp", foxTime(f.stamp_s)},
                    {"frame_id", frame_id + "/camera"},
                    {"format", "png"},
                    {"data", base64Encode(encodeLabels(t.vision->label_a))}}
                   .dump();
    if (t.grid && frame_no % 3 == 0) {
      const GridRaster g = rasterGrid(*t.grid);
      grid = json{{"timestamp", foxTime(ts)},
                  {"frame_id", frame_id + "/belief"},
                  {"pose", foxPose(g.x0_m, g.y0_m, 0.0)},
                  {"column_count", g.columns},
                  {"cell_size", {{"x", g.cell_m}, {"y", g.cell_m}}},
                  {"row_stride", g.columns},
                  {"cell_stride", 1},
                  {"fields", json::array({{{"name", "occupancy"}, {"offset", 0}, {"type", 1}}})},
                  {"data",
                   base64Encode({reinterpret_cast<const char*>(g.data.data()), g.data.size()})}}
                 .dump();
    }
    const hal::Pose2 start = robots_[static_cast<std::size_t>(robot)].start_in_field;
    json e = entity(ts, "field", frame_id + "/plan");
    std::vector<Eigen::Vector2d> path;
    for (const auto& q : t.beliefs.path_odom) path.push_back(start.apply(q));
    if (path.size() >= 2) e["lines"].push_back(lineStrip(path, foxColor(0.1, 0.4, 1.0), 0.01));
    const hal::Pose2 me = start * t.beliefs.odometry;
    if (t.obstacles)
      for (const auto& o : *t.obstacles) {
        const Eigen::Vector2d c = me.apply(o.centre_in_body);
        e["cylinders"].push_back(
            cylinder(c.x(), c.y(), o.radius_m, 0.3, foxColor(1, 0.3, 0.1, 0.5)));
      }
    scene = json{{"deletions", json::array()}, {"entities", json::array({e})}}.dump();
    tf = transform(ts, frame_id + "/belief", me).dump();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const Channels& c = channels_[static_cast<std::size_t>(robot)];
  writer_.write(c.telemetry, ns, telemetry.dump());
  if (!framed) return;
  writer_.write(c.camera, ns, camera);
  writer_.write(c.raw, ns, raw);
  writer_.write(c.proprio, ns, proprio);
  if (!labels.empty()) writer_.write(c.labels, ns, labels);
  if (!grid.empty()) writer_.write(c.grid, ns, grid);
  writer_.write(c.scene, ns, scene);
  writer_.write(tf_, ns, tf);
}

bool Recorder::wantsTruth(double time_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return time_s + 1e-9 >= next_truth_s_;
}

void Recorder::recordTruth(const FieldView& v) {
  json e = entity(v.time_s, "field", "truth");
  for (const auto& p : v.posts)
    e["cylinders"].push_back(cylinder(p.x(), p.y(), p.z(), 0.6, foxColor(0.15, 0.15, 0.15)));
  if (v.ball)
    e["spheres"].push_back({{"pose", foxPose(v.ball->x(), v.ball->y(), 0, 0.05)},
                            {"size", {{"x", 0.1}, {"y", 0.1}, {"z", 0.1}}},
                            {"color", foxColor(1.0, 0.55, 0.0)}});
  std::vector<std::string> tfs;
  for (std::size_t i = 0; i < v.truth.size() && i < robots_.size(); ++i) {
    const hal::Pose2& p = v.truth[i];
    e["cubes"].push_back(
        {{"pose", foxPose(p.x_m, p.y_m, p.heading_rad, 0.15)},
         {"size", {{"x", 0.12}, {"y", 0.2}, {"z", 0.3}}},
         {"color", robots_[i].agent ? foxColor(0.1, 0.8, 0.2) : foxColor(0.8, 0.2, 0.8)}});
    tfs.push_back(transform(v.time_s, "robot" + std::to_string(i) + "/truth", p).dump());
  }
  const std::string scene =
      json{{"deletions", json::array()}, {"entities", json::array({e})}}.dump();
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t ns = toNs(v.time_s);
  writer_.write(truth_, ns, scene);
  for (const auto& t : tfs) writer_.write(tf_, ns, t);
  next_truth_s_ = v.time_s + 0.1;
}

void Recorder::log(double time_s, int level, const std::string& message) {
  const std::string m = json{
      {"timestamp", foxTime(time_s)},
      {"level", level},
      {"message", message},
      {"name", "turf"},
      {"file", ""},
      {"line", 0}}.dump();
  std::lock_guard<std::mutex> lock(mutex_);
  writer_.write(log_, toNs(time_s), m);
}

void Recorder::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  writer_.close();
}

}  // namespace turf::monitor
