// Foxglove message types as JSON (issue 14 item 4): the JSON Schemas turf writes into its MCAP
// recordings, in our own words after the published field lists (foxglove/schemas
// schemas/jsonschema/*.json; field tables in shared/reference/logs-and-monitor.md sec. 2).
// Foxglove recognises a message by the schema *name* ("foxglove.Grid", ...); the schema text
// lists every field of the type so Foxglove's JSON schema parser accepts it. Plus two turf types
// of our own: turf.AgentTelemetry (the agent's variables) and turf.Proprioception (joints, IMU
// and camera intrinsics of a frame, what `turf replay` needs beside the image).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace turf::monitor {

/// The schema names turf writes.
inline constexpr const char* kCompressedImage = "foxglove.CompressedImage";
inline constexpr const char* kRawImage = "foxglove.RawImage";              ///< see kCompressedImage
inline constexpr const char* kGrid = "foxglove.Grid";                      ///< see kCompressedImage
inline constexpr const char* kSceneUpdate = "foxglove.SceneUpdate";        ///< see kCompressedImage
inline constexpr const char* kFrameTransform = "foxglove.FrameTransform";  ///< see above
inline constexpr const char* kLog = "foxglove.Log";                        ///< see above
inline constexpr const char* kAgentTelemetry = "turf.AgentTelemetry";      ///< turf's own
inline constexpr const char* kProprioception = "turf.Proprioception";      ///< turf's own

/// JSON Schema text (draft 2020-12 style, "type": "object" with properties) of a schema name
/// above; throws std::invalid_argument for any other name.
std::string jsonSchema(std::string_view name);

/// Base64 (RFC 4648, with padding) of bytes.
std::string base64Encode(std::string_view bytes);
/// Bytes of a base64 text; throws std::invalid_argument for a malformed one.
std::string base64Decode(std::string_view text);

/// Foxglove `time` {sec, nsec} of a time in s (>= 0).
nlohmann::json foxTime(double t_s);
/// Seconds of a Foxglove `time`.
double fromFoxTime(const nlohmann::json& t);
/// Nanoseconds of a time in s (>= 0), for MCAP log times.
std::uint64_t toNs(double t_s);
/// Foxglove Pose of a planar pose (x, y, heading) at height z.
nlohmann::json foxPose(double x_m, double y_m, double heading_rad, double z_m = 0.0);
/// Foxglove Color.
nlohmann::json foxColor(double r, double g, double b, double a = 1.0);

}  // namespace turf::monitor
