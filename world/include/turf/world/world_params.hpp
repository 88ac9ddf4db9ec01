// Declared parameters of the world's plain specs (issue 8 item 6): keys, units, ranges and docs
// for the scalar fields of the field, posts, ball and physics. Lists (positions, colours) are
// read by the scenario loader itself.
#pragma once

#include <optional>
#include <string>

#include "turf/core/params.hpp"
#include "turf/world/world_spec.hpp"

namespace turf::world {

/// Scalars of `field:` (length_m, width_m, border_m, line_width_m, heading_deg, soccer_goals...).
const core::ParamSchema<FieldSpec>& fieldParamSchema();
/// Scalars of a post or goalpost (radius_m, height_m).
const core::ParamSchema<PostSpec>& postParamSchema();
/// Scalars of `ball:` (present, radius_m, mass_kg).
const core::ParamSchema<BallSpec>& ballSpecParamSchema();
/// `dynamics:` (the dynamic tier's physical parameters; ranges as World checks them).
const core::ParamSchema<DynamicsSpec>& dynamicsParamSchema();
/// Throw std::invalid_argument naming "<section>.<key>" (camera, walk_realism, latency) for the
/// first field outside its declared range: World's constructor checks its spec with these, so
/// the ranges are the schemas' below, written once.
void checkRanges(const CameraRealismSpec& camera);
void checkRanges(const WalkRealismSpec& walk);  ///< see checkRanges(const CameraRealismSpec&)
void checkRanges(const LatencySpec& latency);   ///< see checkRanges(const CameraRealismSpec&)

/// `camera:` (the head-camera realism switches; ranges as World checks them).
const core::ParamSchema<CameraRealismSpec>& cameraRealismParamSchema();
/// `physics:` (control_dt_s, substeps, noise, servo speed scale).
const core::ParamSchema<PhysicsSpec>& physicsParamSchema();

/// `walk_realism:` (foot placement errors, step scale bias, turn slip of kinematic robots).
const core::ParamSchema<WalkRealismSpec>& walkRealismParamSchema();
/// `latency:` (camera frame delivery delay in ticks, servo command delay in s).
const core::ParamSchema<LatencySpec>& latencyParamSchema();

/// Named walk realism: "ideal" (all zero) or "realistic" (docs/walk_realism.md gives the
/// sources); empty for any other name.
std::optional<WalkRealismSpec> walkRealismPreset(const std::string& name);
/// Named latency: "none" (all zero) or "realistic" (3 camera ticks, 8 ms servo delay; sources in
/// docs/walk_realism.md); empty for any other name.
std::optional<LatencySpec> latencyPreset(const std::string& name);

}  // namespace turf::world
