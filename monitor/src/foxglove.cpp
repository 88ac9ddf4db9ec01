// Foxglove JSON schemas and helpers (see foxglove.hpp). The schemas are built here from the
// published field lists, not copied; each lists every field of its type.
#include "turf/monitor/foxglove.hpp"

#include <cmath>
#include <stdexcept>

namespace turf::monitor {
namespace {

using nlohmann::json;

json num() {
  return {{"type", "number"}};
}
json integer() {
  return {{"type", "integer"}};
}
json boolean() {
  return {{"type", "boolean"}};
}
json text() {
  return {{"type", "string"}};
}
json bytes() {
  return {{"type", "string"}, {"contentEncoding", "base64"}};
}
json object(json properties, const std::string& title = "") {
  json o = {{"type", "object"}, {"properties", std::move(properties)}};
  if (!title.empty()) o["title"] = title;
  return o;
}
json array(json items) {
  return {{"type", "array"}, {"items", std::move(items)}};
}
json enumOf(std::initializer_list<std::pair<const char*, int>> values) {
  json one = json::array();
  for (const auto& [t, v] : values) one.push_back({{"title", t}, {"const", v}});
  return {{"type", "integer"}, {"oneOf", one}};
}
json time() {
  return object({{"sec", integer()}, {"nsec", integer()}});
}
json vec3() {
  return object({{"x", num()}, {"y", num()}, {"z", num()}});
}
json quat() {
  return object({{"x", num()}, {"y", num()}, {"z", num()}, {"w", num()}});
}
json pose() {
  return object({{"position", vec3()}, {"orientation", quat()}});
}
json color() {
  return object({{"r", num()}, {"g", num()}, {"b", num()}, {"a", num()}});
}

json sceneEntity() {
  const json colors = array(color());
  const json points = array(vec3());
  return object(
      {{"timestamp", time()},
       {"frame_id", text()},
       {"id", text()},
       {"lifetime", time()},
       {"frame_locked", boolean()},
       {"metadata", array(object({{"key", text()}, {"value", text()}}))},
       {"arrows", array(object({{"pose", pose()},
                                {"shaft_length", num()},
                                {"shaft_diameter", num()},
                                {"head_length", num()},
                                {"head_diameter", num()},
                                {"color", color()}}))},
       {"cubes", array(object({{"pose", pose()}, {"size", vec3()}, {"color", color()}}))},
       {"spheres", array(object({{"pose", pose()}, {"size", vec3()}, {"color", color()}}))},
       {"cylinders", array(object({{"pose", pose()},
                                   {"size", vec3()},
                                   {"bottom_scale", num()},
                                   {"top_scale", num()},
                                   {"color", color()}}))},
       {"lines",
        array(object({{"type", enumOf({{"LINE_STRIP", 0}, {"LINE_LOOP", 1}, {"LINE_LIST", 2}})},
                      {"pose", pose()},
                      {"thickness", num()},
                      {"scale_invariant", boolean()},
                      {"points", points},
                      {"color", color()},
                      {"colors", colors},
                      {"indices", array(integer())}}))},
       {"triangles", array(object({{"pose", pose()},
                                   {"points", points},
                                   {"color", color()},
                                   {"colors", colors},
                                   {"indices", array(integer())}}))},
       {"texts", array(object({{"pose", pose()},
                               {"billboard", boolean()},
                               {"font_size", num()},
                               {"scale_invariant", boolean()},
                               {"color", color()},
                               {"text", text()}}))},
       {"models", array(object({{"pose", pose()},
                                {"scale", vec3()},
                                {"color", color()},
                                {"override_color", boolean()},
                                {"url", text()},
                                {"media_type", text()},
                                {"data", bytes()}}))}});
}

json schemaOf(std::string_view name) {
  const std::string n(name);
  if (name == kCompressedImage)
    return object(
        {{"timestamp", time()}, {"frame_id", text()}, {"data", bytes()}, {"format", text()}}, n);
  if (name == kRawImage)
    return object({{"timestamp", time()},
                   {"frame_id", text()},
                   {"width", integer()},
                   {"height", integer()},
                   {"encoding", text()},
                   {"step", integer()},
                   {"data", bytes()}},
                  n);
  if (name == kGrid) {
    const json field = object({{"name", text()},
                               {"offset", integer()},
                               {"type", enumOf({{"UINT8", 1},
                                                {"INT8", 2},
                                                {"UINT16", 3},
                                                {"INT16", 4},
                                                {"UINT32", 5},
                                                {"INT32", 6},
                                                {"FLOAT32", 7},
                                                {"FLOAT64", 8}})}});
    return object({{"timestamp", time()},
                   {"frame_id", text()},
                   {"pose", pose()},
                   {"column_count", integer()},
                   {"cell_size", object({{"x", num()}, {"y", num()}})},
                   {"row_stride", integer()},
                   {"cell_stride", integer()},
                   {"fields", array(field)},
                   {"data", bytes()}},
                  n);
  }
  if (name == kSceneUpdate)
    return object({{"deletions", array(object({{"timestamp", time()},
                                               {"type", enumOf({{"MATCHING_ID", 0}, {"ALL", 1}})},
                                               {"id", text()}}))},
                   {"entities", array(sceneEntity())}},
                  n);
  if (name == kFrameTransform)
    return object({{"timestamp", time()},
                   {"parent_frame_id", text()},
                   {"child_frame_id", text()},
                   {"translation", vec3()},
                   {"rotation", quat()}},
                  n);
  if (name == kLog)
    return object({{"timestamp", time()},
                   {"level", enumOf({{"UNKNOWN", 0},
                                     {"DEBUG", 1},
                                     {"INFO", 2},
                                     {"WARNING", 3},
                                     {"ERROR", 4},
                                     {"FATAL", 5}})},
                   {"message", text()},
                   {"name", text()},
                   {"file", text()},
                   {"line", integer()}},
                  n);
  if (name == kAgentTelemetry) {
    const json p2 = object({{"x", num()}, {"y", num()}, {"heading", num()}});
    return object(
        {{"timestamp", time()},
         {"robot", integer()},
         {"odometry", p2},
         {"command", object({{"vx", num()}, {"vy", num()}, {"omega", num()}})},
         {"head",
          object({{"pan_target", num()}, {"tilt_target", num()}, {"pan", num()}, {"tilt", num()}})},
         {"plan_status", text()},
         {"goal_reached", boolean()},
         {"path", array(object({{"x", num()}, {"y", num()}}))},
         {"obstacles", array(object({{"x", num()}, {"y", num()}, {"r", num()}}))},
         {"ball_seen", boolean()},
         {"contour", array(integer())},
         {"contour_state", array(integer())},
         {"frame_sequence", integer()},
         {"timings_ms", object({{"vision", num()}, {"plan", num()}, {"total", num()}})},
         {"ticks", integer()},
         {"frames", integer()},
         {"steps", integer()},
         {"play_phase", text()}},
        n);
  }
  if (name == kProprioception)
    return object(
        {{"timestamp", time()},
         {"frame_sequence", integer()},
         {"joints", array(num())},
         {"imu", object({{"roll", num()},
                         {"pitch", num()},
                         {"yaw", num()},
                         {"gyro", vec3()},
                         {"accel", vec3()},
                         {"valid", boolean()}})},
         {"intrinsics", object({{"fx", num()}, {"fy", num()}, {"cx", num()}, {"cy", num()}})}},
        n);
  throw std::invalid_argument("no schema named " + n);
}

constexpr const char* kB64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

}  // namespace

std::string jsonSchema(std::string_view name) {
  json s = schemaOf(name);
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  return s.dump();
}

std::string base64Encode(std::string_view in) {
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(std::uint8_t(in[i])) << 16) |
                            (std::uint32_t(std::uint8_t(in[i + 1])) << 8) | std::uint8_t(in[i + 2]);
    out += kB64[v >> 18];
    out += kB64[(v >> 12) & 63];
    out += kB64[(v >> 6) & 63];
    out += kB64[v & 63];
  }
  if (i < in.size()) {
    std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) v |= std::uint32_t(std::uint8_t(in[i + 1])) << 8;
    out += kB64[v >> 18];
    out += kB64[(v >> 12) & 63];
    out += i + 1 < in.size() ? kB64[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string base64Decode(std::string_view in) {
  if (in.size() % 4 != 0) throw std::invalid_argument("base64: length not a multiple of 4");
  std::string out;
  out.reserve(in.size() / 4 * 3);
  const auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  for (std::size_t i = 0; i < in.size(); i += 4) {
    int v[4];
    int pad = 0;
    for (int k = 0; k < 4; ++k) {
      if (in[i + k] == '=' && i + 4 == in.size() && k >= 2) {
        v[k] = 0;
        ++pad;
      } else if ((v[k] = value(in[i + k])) < 0 || pad) {
        throw std::invalid_argument("base64: bad character");
      }
    }
    const std::uint32_t w = (v[0] << 18) | (v[1] << 12) | (v[2] << 6) | v[3];
    out += static_cast<char>(w >> 16);
    if (pad < 2) out += static_cast<char>((w >> 8) & 0xFF);
    if (pad < 1) out += static_cast<char>(w & 0xFF);
  }
  return out;
}

nlohmann::json foxTime(double t_s) {
  const std::uint64_t ns = toNs(t_s);
  return {{"sec", ns / 1000000000ULL}, {"nsec", ns % 1000000000ULL}};
}

double fromFoxTime(const nlohmann::json& t) {
  return t.at("sec").get<double>() + 1e-9 * t.at("nsec").get<double>();
}

std::uint64_t toNs(double t_s) {
  return t_s <= 0 ? 0 : static_cast<std::uint64_t>(std::llround(t_s * 1e9));
}

nlohmann::json foxPose(double x_m, double y_m, double heading_rad, double z_m) {
  return {{"position", {{"x", x_m}, {"y", y_m}, {"z", z_m}}},
          {"orientation",
           {{"x", 0.0},
            {"y", 0.0},
            {"z", std::sin(0.5 * heading_rad)},
            {"w", std::cos(0.5 * heading_rad)}}}};
}

nlohmann::json foxColor(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

}  // namespace turf::monitor
