// Declared parameters of the world's plain specs (issue 8 item 6): keys, units, ranges and docs
// for the scalar fields of the field, posts, ball and physics. Lists (positions, colours) are
// read by the scenario loader itself.
#pragma once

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
/// `camera:` (the head-camera realism switches; ranges as World checks them).
const core::ParamSchema<CameraRealismSpec>& cameraRealismParamSchema();
/// `physics:` (control_dt_s, substeps, noise, servo speed scale).
const core::ParamSchema<PhysicsSpec>& physicsParamSchema();

}  // namespace turf::world
