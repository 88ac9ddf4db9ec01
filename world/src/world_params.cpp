// Declarations of the world specs' parameters (see world_params.hpp).
#include "turf/world/world_params.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace turf::world {

const core::ParamSchema<FieldSpec>& fieldParamSchema() {
  static const core::ParamSchema<FieldSpec> s = [] {
    using F = FieldSpec;
    core::ParamSchema<F> p;
    p.degrees("heading_deg", &F::heading_rad, -360, 360, "rotation of the long axis from +x")
        .real("length_m", &F::length_m, "m", 1.0, 30.0, "touchline length (between goal lines)")
        .real("width_m", &F::width_m, "m", 1.0, 20.0, "goal line length")
        .real("border_m", &F::border_m, "m", 0.0, 5.0, "carpet beyond the lines on every side")
        .real("line_width_m", &F::line_width_m, "m", 0.01, 0.2, "white line width")
        .real("centre_circle_diameter_m", &F::centre_circle_diameter_m, "m", 0.1, 10.0,
              "centre circle diameter")
        .real("goal_width_m", &F::goal_width_m, "m", 0.5, 10.0, "inner width of a soccer goal")
        .real("goal_height_m", &F::goal_height_m, "m", 0.2, 3.0, "crossbar height")
        .real("goal_area_length_m", &F::goal_area_length_m, "m", 0.1, 5.0, "goal area depth")
        .real("goal_area_width_m", &F::goal_area_width_m, "m", 0.5, 15.0, "goal area width")
        .flag("soccer_goals", &F::soccer_goals, "draw the two soccer goals at the field ends")
        .flag("penalty_marks", &F::penalty_marks, "draw the two penalty marks")
        .real("penalty_mark_distance_m", &F::penalty_mark_distance_m, "m", 0.1, 10.0,
              "penalty mark distance from its goal line")
        .constraint("field: the goal width must fit the field width",
                    [](const F& f) { return f.goal_width_m < f.width_m; })
        .constraint("field: the centre circle must fit the field", [](const F& f) {
          return f.centre_circle_diameter_m < std::min(f.length_m, f.width_m);
        });
    return p;
  }();
  return s;
}

const core::ParamSchema<PostSpec>& postParamSchema() {
  static const core::ParamSchema<PostSpec> s = [] {
    core::ParamSchema<PostSpec> p;
    p.real("radius_m", &PostSpec::radius_m, "m", 0.01, 1.0, "cylinder radius")
        .real("height_m", &PostSpec::height_m, "m", 0.05, 3.0, "cylinder height");
    return p;
  }();
  return s;
}

const core::ParamSchema<BallSpec>& ballSpecParamSchema() {
  static const core::ParamSchema<BallSpec> s = [] {
    core::ParamSchema<BallSpec> p;
    p.flag("present", &BallSpec::present, "false: no ball in this world")
        .real("radius_m", &BallSpec::radius_m, "m", 0.02, 0.5, "ball radius")
        .real("mass_kg", &BallSpec::mass_kg, "kg", 0.01, 2.0, "ball mass");
    return p;
  }();
  return s;
}

const core::ParamSchema<DynamicsSpec>& dynamicsParamSchema() {
  static const core::ParamSchema<DynamicsSpec> s = [] {
    using D = DynamicsSpec;
    core::ParamSchema<D> p;
    p.real("physics_rate_hz", &D::physics_rate_hz, "Hz", 100.0, 10000.0,
           "Bullet and servo loop rate (a whole multiple of the control rate)")
        .real("foot_friction", &D::foot_friction, "", 0.0, 5.0, "Coulomb coefficient sole-carpet")
        .real("body_friction", &D::body_friction, "", 0.0, 5.0,
              "Coulomb coefficient of every other link")
        .real("servo_p_gain", &D::servo_p_gain, "", 0.0, 254.0,
              "Dynamixel P register of every servo (MX-28 default 32)")
        .real("servo_d_gain", &D::servo_d_gain, "", 0.0, 254.0, "Dynamixel D register")
        .real("torque_limit_nm", &D::torque_limit_nm, "N m", 0.01, 20.0, "stall torque")
        .real("motor_lag_s", &D::motor_lag_s, "s", 0.0, 0.1, "first-order lag of the motor torque")
        .real("deadband_rad", &D::deadband_rad, "rad", 0.0, 0.1, "position error the servo ignores")
        .real("coulomb_friction_nm", &D::coulomb_friction_nm, "N m", 0.0, 1.0,
              "gearbox Coulomb friction per joint")
        .real("mass_scale", &D::mass_scale, "", 0.01, 10.0,
              "multiplies every link mass and inertia")
        .real("out_of_world_m", &D::out_of_world_m, "m", 0.1, 1e4,
              "a torso farther than this from the origin is a physics error");
    return p;
  }();
  return s;
}

CameraRealismSpec realisticCamera() {
  CameraRealismSpec c;
  c.shading = true;
  c.noise_std = 3.0;
  c.exposure_std = 0.15;
  c.white_balance_std = 0.05;
  c.exposure_drift_std = 0.08;
  c.exposure_drift_period_s = 8.0;
  c.distortion_k1 = -0.12;
  c.distortion_k2 = 0.02;
  c.vignetting = 0.3;
  c.motion_blur_exposure_s = 1.0 / 60.0;
  return c;
}

const core::ParamSchema<CameraRealismSpec>& cameraRealismParamSchema() {
  static const core::ParamSchema<CameraRealismSpec> s = [] {
    using C = CameraRealismSpec;
    core::ParamSchema<C> p;
    p.flag("shading", &C::shading, "three lights and low ambient: posts and robots show gradients")
        .real("noise_std", &C::noise_std, "levels", 0.0, 20.0,
              "per-pixel sensor noise, standard deviation in 8-bit levels")
        .real("exposure_std", &C::exposure_std, "", 0.0, 0.5,
              "per-episode exposure error, standard deviation of the log gain")
        .real("white_balance_std", &C::white_balance_std, "", 0.0, 0.3,
              "per-episode red and blue gain error, standard deviation")
        .real("exposure_drift_std", &C::exposure_drift_std, "", 0.0, 0.3,
              "slow auto-exposure wander, standard deviation of the log gain")
        .real("exposure_drift_period_s", &C::exposure_drift_period_s, "s", 0.1, 1000.0,
              "correlation time of the auto-exposure wander")
        .real("distortion_k1", &C::distortion_k1, "", -0.4, 0.4,
              "radial lens distortion k1 (negative: barrel), undistorted by perception")
        .real("distortion_k2", &C::distortion_k2, "", -0.2, 0.2, "radial lens distortion k2")
        .real("vignetting", &C::vignetting, "", 0.0, 0.6,
              "fraction of brightness lost in the image corners")
        .real("motion_blur_exposure_s", &C::motion_blur_exposure_s, "s", 0.0, 0.05,
              "exposure time that smears the image while the camera turns (0: no blur)");
    return p;
  }();
  return s;
}

const core::ParamSchema<PhysicsSpec>& physicsParamSchema() {
  static const core::ParamSchema<PhysicsSpec> s = [] {
    using P = PhysicsSpec;
    core::ParamSchema<P> p;
    p.real("control_dt_s", &P::control_dt_s, "s", 0.001, 0.05,
           "one world step = one agent tick (0.01: 100 Hz)")
        .integer("substeps", &P::substeps, "", 1, 20, "Bullet fixed substeps per control tick")
        .real("servo_max_speed_scale", &P::servo_max_speed_scale, "", 0.1, 10.0,
              "scales the MX-28 no-load speed limit")
        .real("joint_noise_rad", &P::joint_noise_rad, "rad", 0.0, 0.1,
              "encoder noise (standard deviation) on reported joint positions")
        .real("gyro_noise_rad_s", &P::gyro_noise_rad_s, "rad/s", 0.0, 1.0,
              "IMU gyro noise (standard deviation)")
        .flag("solid_bodies", &P::solid_bodies,
              "kinematic robots are blocked by posts, goals and other robots")
        .real("block_penetration_m", &P::block_penetration_m, "m", 0.0, 0.1,
              "overlap tolerated before a step is blocked")
        .real("body_radius_m", &P::body_radius_m, "m", 0.03, 0.3,
              "robot-robot overlap is judged between discs of this radius");
    return p;
  }();
  return s;
}

const core::ParamSchema<WalkRealismSpec>& walkRealismParamSchema() {
  static const core::ParamSchema<WalkRealismSpec> s = [] {
    using W = WalkRealismSpec;
    core::ParamSchema<W> p;
    p.real("foot_length_std_m", &W::foot_length_std_m, "m", 0.0, 0.05,
           "per-step error of the step length (std dev)")
        .real("foot_width_std_m", &W::foot_width_std_m, "m", 0.0, 0.05,
              "per-step error of the step width (std dev)")
        .degrees("foot_turn_std_deg", &W::foot_turn_std_rad, 0.0, 20.0,
                 "per-step error of the step's turn (std dev)")
        .real("step_scale_std", &W::step_scale_std, "", 0.0, 0.5,
              "per-episode scale of every step length: N(1, this), drawn once per robot")
        .real("turn_slip", &W::turn_slip, "", 0.0, 1.0,
              "fraction of the turn lost on a turn in place (less on steps that also walk)")
        .real("turn_slip_std", &W::turn_slip_std, "", 0.0, 0.5,
              "per-step noise of that fraction (std dev)");
    return p;
  }();
  return s;
}

const core::ParamSchema<LatencySpec>& latencyParamSchema() {
  static const core::ParamSchema<LatencySpec> s = [] {
    using L = LatencySpec;
    core::ParamSchema<L> p;
    p.integer("camera_ticks", &L::camera_ticks, "ticks", 0, 100,
              "a camera frame reaches the agent this many control ticks after its exposure")
        .real("servo_delay_s", &L::servo_delay_s, "s", 0.0, 1.0,
              "written joint targets reach the servos this much later (whole control ticks)");
    return p;
  }();
  return s;
}

std::optional<WalkRealismSpec> walkRealismPreset(const std::string& name) {
  if (name == "ideal") return WalkRealismSpec{};
  if (name != "realistic") return std::nullopt;
  // Sources (docs/walk_realism.md): turn_slip from UPenn's Webots yaw odometry factor 1.38
  // (reference/upennalizers-code.md: a turn achieves about 1 / 1.38 = 0.72 of the odometry's);
  // the step scale bias stands for the seed paper's Fig. 13 "odometry ... does not match ... in
  // scale" (no number given); the per-step errors are chosen magnitudes (6 % of a full 0.08 m
  // step, 3 mm, 1.5 deg), not fitted to measurements.
  WalkRealismSpec w;
  w.foot_length_std_m = 0.005;
  w.foot_width_std_m = 0.003;
  w.foot_turn_std_rad = 1.5 * std::numbers::pi / 180.0;
  w.step_scale_std = 0.05;
  w.turn_slip = 0.25;
  w.turn_slip_std = 0.05;
  return w;
}

std::optional<LatencySpec> latencyPreset(const std::string& name) {
  if (name == "none") return LatencySpec{};
  if (name != "realistic") return std::nullopt;
  // a 30 fps frame's exposure and transfer (one frame period, 33 ms = 3 ticks at 100 Hz); one
  // ROBOTIS 8 ms bus cycle from command to wire (reference/hal-dynamixel.md), rounded to 1 tick
  LatencySpec l;
  l.camera_ticks = 3;
  l.servo_delay_s = 0.008;
  return l;
}

namespace {

template <class S>
void checkBySchema(const core::ParamSchema<S>& schema, const S& value, const char* section) {
  try {
    schema.check(value, "turf::world", section);
  } catch (const core::ConfigError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace

void checkRanges(const CameraRealismSpec& camera) {
  checkBySchema(cameraRealismParamSchema(), camera, "camera");
}
void checkRanges(const WalkRealismSpec& walk) {
  checkBySchema(walkRealismParamSchema(), walk, "walk_realism");
}
void checkRanges(const LatencySpec& latency) {
  checkBySchema(latencyParamSchema(), latency, "latency");
}

}  // namespace turf::world
