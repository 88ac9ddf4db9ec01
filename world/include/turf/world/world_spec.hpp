// Plain description of a world, built by scenarios/ from a scenario file. Scenario frame:
// x forward from the first robot's start, y left, z up; metres, radians.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "turf/hal/pose2.hpp"
#include "turf/hal/robot_model.hpp"
#include "turf/hal/stance.hpp"

namespace turf::world {

/// 8-bit RGB colour.
using Rgb = std::array<std::uint8_t, 3>;

/// KidSize soccer field: green carpet with white lines, centred at `centre_m`.
struct FieldSpec {
  Eigen::Vector2d centre_m{0.0, 0.0};     ///< field centre in the scenario frame
  double heading_rad = 0.0;               ///< rotation of the field's long axis from +x
  double length_m = 9.0;                  ///< touchline length (between goal lines)
  double width_m = 6.0;                   ///< goal line length
  double border_m = 1.0;                  ///< carpet beyond the lines on every side
  double line_width_m = 0.05;             ///< white line width
  double centre_circle_diameter_m = 1.5;  ///< centre circle
  double goal_width_m = 2.6;              ///< inner distance between a goal's posts
  double goal_height_m = 1.2;             ///< crossbar height
  double goal_post_radius_m = 0.05;       ///< soccer goal post radius
  double goal_area_length_m = 1.0;        ///< goal area depth
  double goal_area_width_m = 3.0;         ///< goal area width
  bool soccer_goals = true;               ///< draw the two white soccer goals at the field ends
  bool penalty_marks = true;              ///< draw the two penalty mark crosses
  double penalty_mark_distance_m = 1.5;   ///< penalty mark distance from its goal line
  Rgb carpet_rgb{40, 140, 50};            ///< carpet colour
  Rgb line_rgb{240, 240, 240};            ///< line and soccer-goal colour
};

/// A static vertical cylinder (obstacle post or slalom goalpost).
struct PostSpec {
  Eigen::Vector2d position_m{0.0, 0.0};  ///< axis position on the ground
  double radius_m = 0.10;                ///< cylinder radius
  double height_m = 0.90;                ///< cylinder height
  Rgb rgb{25, 25, 30};                   ///< colour (dark for obstacles)
  bool is_goalpost = false;              ///< a target marker, not an obstacle for outcome checks
};

/// The ball (dynamic sphere).
struct BallSpec {
  bool present = true;                    ///< false: no ball in this world
  Eigen::Vector2d position_m{-1.0, 0.0};  ///< initial position on the ground
  double radius_m = 0.075;                ///< KidSize ball (size 1)
  double mass_kg = 0.15;                  ///< mass
  Rgb rgb{250, 120, 20};                  ///< orange
};

/// Posture a humanoid starts in: the walk's crouch, defined once in hal/stance.hpp, so a
/// walking agent's first command is the posture the robot already stands in.
using StandSpec = hal::Stance;

/// How a humanoid is simulated (architecture.md, "Fidelity tiers").
enum class Fidelity {
  Kinematic,  ///< servos at the speed limit, body posed by forward kinematics, stance sole planted
  Dynamic,    ///< a 20-joint multibody under Bullet physics, driven by MX-28 servo models
};

/// One humanoid.
struct RobotSpec {
  std::string name = "robot0";              ///< name used in logs
  hal::Pose2 start;                         ///< start pose of the torso's ground projection
  StandSpec stand;                          ///< initial posture
  Rgb marker_rgb{30, 60, 200};              ///< torso colour (team marker)
  Fidelity fidelity = Fidelity::Kinematic;  ///< kinematic puppet or physical multibody
};

/// Numeric settings of the simulation.
struct PhysicsSpec {
  double control_dt_s = 0.01;          ///< one world step = one agent tick (100 Hz)
  int substeps = 2;                    ///< Bullet fixed substeps per control tick
  double servo_max_speed_scale = 1.0;  ///< scales the MX-28 speed limit
  double joint_noise_rad = 0.0005;     ///< encoder noise (std dev) on reported positions
  double gyro_noise_rad_s = 0.002;     ///< IMU gyro noise (std dev)
  /// Kinematic bodies are solid: a step that would push a robot deeper than
  /// `block_penetration_m` into a post, a goal post or another kinematic robot does not happen (the
  /// feet slip, the torso keeps its ground pose). Off: robots pass through everything.
  bool solid_bodies = true;
  double block_penetration_m = 0.01;  ///< overlap tolerated before a step is blocked, m
  double body_radius_m = 0.09;        ///< robot-robot overlap: a disc of this radius per robot
};

/// Physical parameters of the dynamic tier (robots with Fidelity::Dynamic; ignored by
/// kinematic robots). Sources and derivations: docs/dynamics.md. World's constructor refuses a
/// value outside its range with std::invalid_argument naming the field ("dynamics.<field>").
struct DynamicsSpec {
  double physics_rate_hz = 1000.0;     ///< Bullet and servo loop rate, Hz, [100, 10000]; an integer
                                       ///< multiple of the control rate (1 / control_dt_s)
  double foot_friction = 1.0;          ///< Coulomb coefficient sole-carpet, [0, 5]
  double body_friction = 0.5;          ///< Coulomb coefficient of every other link, [0, 5]
  double servo_p_gain = 32.0;          ///< Dynamixel P register (MX-28 default 32), [0, 254]
  double servo_d_gain = 0.0;           ///< Dynamixel D register (default 0), [0, 254]
  double torque_limit_nm = 2.5;        ///< stall torque, N m (MX-28 at 12 V: 2.5), (0, 20]
  double motor_lag_s = 0.002;          ///< first-order lag of the motor torque, s, [0, 0.1]
  double deadband_rad = 0.0015;        ///< position error the servo ignores, rad (1 tick), [0, 0.1]
  double coulomb_friction_nm = 0.025;  ///< gearbox Coulomb friction per joint, N m, [0, 1]
  double mass_scale = 1.0;             ///< multiplies every link mass and inertia, (0, 10]
  double out_of_world_m = 50.0;        ///< a torso farther than this from the origin (or NaN)
                                       ///< is a physics error, m, (0, 1e4]
};

/// How far a rendered head camera is from an ideal one (issue 12 item 1). All off (the default,
/// a scenario's `camera: ideal`): one fixed light with high ambient, no noise, exact exposure, a
/// pinhole lens, no blur, so the image has the few flat colours of the scene. The world
/// constructor refuses a value outside its range with std::invalid_argument naming
/// "camera.<field>" (the scenario loader checks the same ranges first, with file:line).
struct CameraRealismSpec {
  bool shading = false;             ///< three lights and low ambient: gradients on posts, robots
  double noise_std = 0.0;           ///< per-pixel sensor noise, std dev in 8-bit levels, [0, 20]
  double exposure_std = 0.0;        ///< per-episode exposure error, std dev of log gain, [0, 0.5]
  double white_balance_std = 0.0;   ///< per-episode red / blue gain error, std dev, [0, 0.3]
  double exposure_drift_std = 0.0;  ///< slow auto-exposure wander, std dev of log gain, [0, 0.3]
  double exposure_drift_period_s = 8.0;  ///< correlation time of that wander, s, [0.1, 1000]
  double distortion_k1 = 0.0;  ///< radial lens distortion k1 (negative: barrel), [-0.4, 0.4]
  double distortion_k2 = 0.0;  ///< radial lens distortion k2, [-0.2, 0.2]
  double vignetting = 0.0;     ///< brightness lost in the image corners, fraction, [0, 0.6]
  double motion_blur_exposure_s = 0.0;  ///< exposure time smearing the image while the head or
                                        ///< body turns, s, [0, 0.05] (0: no blur)
  /// True when every switch is off (an ideal camera).
  bool ideal() const {
    return !shading && noise_std == 0.0 && exposure_std == 0.0 && white_balance_std == 0.0 &&
           exposure_drift_std == 0.0 && distortion_k1 == 0.0 && distortion_k2 == 0.0 &&
           vignetting == 0.0 && motion_blur_exposure_s == 0.0;
  }
};

/// The `camera: realistic` preset: a DARwIn-OP-class webcam (Logitech C905 class, 320x240 at
/// 30 fps) under hall lighting. The values are documented choices, not a calibration of one
/// camera (README "Scenario format", docs/realism.md): noise 3 levels, exposure +-15 % per
/// episode with an 8 %-wander over 8 s, white balance +-5 %, barrel distortion k1 = -0.12,
/// k2 = 0.02, 30 % corner vignetting, 1/60 s exposure for motion blur, three lights.
CameraRealismSpec realisticCamera();

/// Walk realism of kinematic robots (issue 12 item 3; docs/walk_realism.md). Each step's newly
/// planted sole lands off the place the legs put it: its pose relative to the previous stance
/// sole (dx forward, dy left, dyaw) becomes (scale * dx + e_x, dy + e_y, dyaw * (1 - w * slip) +
/// e_yaw), with e_* zero-mean Gaussian per step, `scale` ~ N(1, step_scale_std) drawn once per
/// robot and episode, slip = turn_slip + N(0, turn_slip_std) clamped to [0, 1] per step, and
/// w in [0, 1] the step's turn share (1 for a turn in place, 0 for a straight step). All zero
/// (the default): no draw is made and the body moves exactly as its legs say. Ignored by
/// dynamic robots (physics decides where their feet go). World's constructor refuses a value
/// outside its range with std::invalid_argument naming "walk_realism.<field>".
struct WalkRealismSpec {
  double foot_length_std_m = 0.0;  ///< per-step error of the step length, m, [0, 0.05]
  double foot_width_std_m = 0.0;   ///< per-step error of the step width, m, [0, 0.05]
  double foot_turn_std_rad = 0.0;  ///< per-step error of the step's turn, rad, [0, 20 deg]
  double step_scale_std = 0.0;     ///< per-episode step-length scale bias (std dev), [0, 0.5]
  double turn_slip = 0.0;          ///< fraction of the turn lost on a pure turning step, [0, 1]
  double turn_slip_std = 0.0;      ///< per-step noise of that fraction (std dev), [0, 0.5]
  /// True when any term is on.
  bool enabled() const {
    return foot_length_std_m > 0.0 || foot_width_std_m > 0.0 || foot_turn_std_rad > 0.0 ||
           step_scale_std > 0.0 || turn_slip > 0.0 || turn_slip_std > 0.0;
  }
};

/// Delays between the simulated robot and its agent (issue 12 item 3), for kinematic and dynamic
/// robots alike. A camera frame keeps the stamp of its exposure (the tick it was rendered in)
/// and is handed to read() `camera_ticks` control ticks later; a write()'s joint targets reach
/// the servos `servo_delay_s` later (rounded to whole control ticks). Zero: no delay. World's
/// constructor refuses a value outside its range naming "latency.<field>".
struct LatencySpec {
  int camera_ticks = 0;        ///< frame delivery delay, control ticks, [0, 100]
  double servo_delay_s = 0.0;  ///< command-to-servo delay, s, [0, 1]
};

/// Everything a World is built from.
struct WorldSpec {
  FieldSpec field;                               ///< the carpet and its lines
  std::vector<PostSpec> posts;                   ///< obstacles and goalposts
  BallSpec ball;                                 ///< the ball
  std::vector<RobotSpec> robots;                 ///< humanoids, at least one
  PhysicsSpec physics;                           ///< step sizes and noise
  DynamicsSpec dynamics;                         ///< physical parameters of dynamic robots
  CameraRealismSpec camera;                      ///< head-camera realism (all off: ideal)
  WalkRealismSpec walk_realism;                  ///< foot placement errors and turn slip
  LatencySpec latency;                           ///< camera and servo delays
  hal::RobotModel model = hal::darwinOpModel();  ///< the robot model of every humanoid
};

}  // namespace turf::world
