// World: glue of the humanoid bodies (kinematic humanoid.hpp or physical
// dynamic_humanoid.hpp, both a body.hpp Body), their HAL faces (sim_robot.hpp), the Bullet
// world (physics.hpp) and the OSMesa cameras (renderer.hpp). One step = one control tick:
// kinematic servos and posing -> Bullet substeps (dynamic robots' servos at each) -> IMUs ->
// contact begin events -> the camera frames that are due (frame k of a camera at rate f is due
// in the first tick whose time t satisfies floor(t f) >= k), all cameras of that tick rendered
// together.
#include "turf/world/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "camera_effects.hpp"
#include "dynamic_humanoid.hpp"
#include "footprint.hpp"
#include "humanoid.hpp"
#include "mesh.hpp"
#include "physics.hpp"
#include "renderer.hpp"
#include "rng.hpp"
#include "scene.hpp"
#include "sim_robot.hpp"
#include "turf/hal/yuyv.hpp"
#include "turf/world/world_params.hpp"
#include "yuyv_packer.hpp"

namespace turf::world {
namespace {

using detail::Humanoid;
using detail::Vertex;

constexpr Rgb kLimbRgb{85, 85, 90};
constexpr Rgb kHeadRgb{70, 70, 75};
constexpr double kFallenTilt_rad = 60.0 * std::numbers::pi / 180.0;
constexpr double kFallenHeight_m = 0.12;
constexpr int kBallSlices = 12;
constexpr int kBallStacks = 8;

/// Vertex ranges of one robot in the dynamic array; its head is [head_first, end).
struct RobotRange {
  int first = 0;
  int head_first = 0;
  int end = 0;
};

/// Link draw order: every link but the head, then the head (so it can be skipped).
std::array<hal::Link, hal::kLinkCount> linkDrawOrder() {
  std::array<hal::Link, hal::kLinkCount> order{};
  int n = 0;
  for (int l = 0; l < hal::kLinkCount; ++l) {
    if (static_cast<hal::Link>(l) != hal::Link::Head) order[n++] = static_cast<hal::Link>(l);
  }
  order[n] = hal::Link::Head;
  return order;
}

/// Throws std::invalid_argument naming the field unless lo <= value <= hi (open ends when
/// the flags say so).
void checkRange(const char* field, double value, double lo, double hi, bool lo_open = false) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    throw std::invalid_argument(std::string("turf::world: dynamics.") + field + " = " +
                                std::to_string(value) + " is out of range " +
                                (lo_open ? "(" : "[") + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
}

void validate(const DynamicsSpec& d) {
  checkRange("physics_rate_hz", d.physics_rate_hz, 100.0, 10000.0);
  checkRange("foot_friction", d.foot_friction, 0.0, 5.0);
  checkRange("body_friction", d.body_friction, 0.0, 5.0);
  checkRange("servo_p_gain", d.servo_p_gain, 0.0, 254.0);
  checkRange("servo_d_gain", d.servo_d_gain, 0.0, 254.0);
  checkRange("torque_limit_nm", d.torque_limit_nm, 0.0, 20.0, true);
  checkRange("motor_lag_s", d.motor_lag_s, 0.0, 0.1);
  checkRange("deadband_rad", d.deadband_rad, 0.0, 0.1);
  checkRange("coulomb_friction_nm", d.coulomb_friction_nm, 0.0, 1.0);
  checkRange("mass_scale", d.mass_scale, 0.0, 10.0, true);
  checkRange("out_of_world_m", d.out_of_world_m, 0.0, 1e4, true);
}

/// Bullet substeps per control tick: the spec's substeps, or the dynamics rate when a robot
/// is physical (then it must divide into whole substeps).
int substepsPerTick(const WorldSpec& spec) {
  const bool dynamic = std::any_of(spec.robots.begin(), spec.robots.end(), [](const RobotSpec& r) {
    return r.fidelity == Fidelity::Dynamic;
  });
  if (!dynamic) return spec.physics.substeps;
  const double n = spec.dynamics.physics_rate_hz * spec.physics.control_dt_s;
  if (std::abs(n - std::round(n)) > 1e-6 || std::round(n) < 1) {
    throw std::invalid_argument(
        "turf::world: dynamics.physics_rate_hz = " + std::to_string(spec.dynamics.physics_rate_hz) +
        " is not a whole multiple of the control rate 1 / physics.control_dt_s");
  }
  return static_cast<int>(std::round(n));
}

/// Floor of the frame clock at tick `tick` (small epsilon against 0.1 * 30 = 2.9999...).
long long frameClock(std::uint64_t tick, double dt_s, double rate_hz) {
  return static_cast<long long>(std::floor(static_cast<double>(tick) * dt_s * rate_hz + 1e-9));
}

}  // namespace

struct World::Impl {
  WorldSpec spec;
  std::uint64_t seed = 0;
  std::vector<detail::StaticSolid> solids;
  detail::LinkExtents extents{};
  std::vector<std::unique_ptr<detail::Body>> bodies;
  std::vector<Humanoid*> kinematic;               // by robot; null for a dynamic robot
  std::vector<detail::DynamicHumanoid*> dynamic;  // by robot; null for a kinematic robot
  int substeps = 1;
  std::vector<std::unique_ptr<detail::SimRobot>> robots;
  std::unique_ptr<detail::Physics> physics;
  std::unique_ptr<detail::Renderer> renderer;
  std::vector<Vertex> ground_mesh, solid_mesh, dynamic_mesh;
  std::vector<RobotRange> ranges;
  std::uint64_t dynamic_tick = ~0ULL;  // tick the dynamic mesh was built for
  std::uint64_t tick = 0;
  std::vector<detail::Touch> touching;
  std::vector<ContactEvent> events;
  std::vector<double> penetration_m;  // by robot, after the last step
  std::vector<bool> blocked;          // by robot: the last step was undone
  /// Vertical cylinders robots cannot walk into: centre, radius, top height.
  struct Pillar {
    Eigen::Vector2d centre;
    double radius_m;
    double top_m;
  };
  std::vector<Pillar> pillars;
  std::vector<std::uint8_t> rgb_scratch;
  detail::YuyvPacker yuyv_packer;
  WorldStageTimes stage_times;
  const detail::Lighting* lighting = &detail::idealLighting();
  /// Camera realism per robot; empty for an ideal camera (the frames are then exactly the
  /// renders in YUYV).
  std::vector<std::unique_ptr<detail::CameraEffects>> effects;

  Impl(const WorldSpec& s, std::uint64_t world_seed) : spec(s), seed(world_seed) {
    if (spec.robots.empty()) throw std::invalid_argument("turf::world: a world needs a robot");
    if (!(spec.physics.control_dt_s > 0.0))
      throw std::invalid_argument("turf::world: control_dt_s must be > 0");
    validate(spec.dynamics);
    checkRanges(spec.camera);
    checkRanges(spec.walk_realism);
    checkRanges(spec.latency);
    if (spec.camera.shading) lighting = &detail::realisticLighting();
    substeps = substepsPerTick(spec);
    solids = detail::staticSolids(spec);
    const hal::Kinematics kin(spec.model.body);
    for (int l = 0; l < hal::kLinkCount; ++l)
      extents[l] = kin.linkHalfExtents(static_cast<hal::Link>(l));
    std::vector<hal::LinkPoses> links;
    for (int i = 0; i < static_cast<int>(spec.robots.size()); ++i) {
      const RobotSpec& r = spec.robots[i];
      if (r.fidelity == Fidelity::Dynamic) {
        auto body = std::make_unique<detail::DynamicHumanoid>(spec.model, r, spec.dynamics,
                                                              spec.physics.servo_max_speed_scale);
        dynamic.push_back(body.get());
        kinematic.push_back(nullptr);
        bodies.push_back(std::move(body));
      } else {
        auto body = std::make_unique<Humanoid>(spec.model, r.start, r.stand);
        if (spec.walk_realism.enabled()) body->setWalkRealism(spec.walk_realism, seed, i);
        kinematic.push_back(body.get());
        dynamic.push_back(nullptr);
        bodies.push_back(std::move(body));
      }
      robots.push_back(std::make_unique<detail::SimRobot>(r.name, spec.model, *bodies.back(),
                                                          spec.physics, seed, i, spec.latency));
      links.push_back(bodies.back()->linksInWorld());
    }
    physics = std::make_unique<detail::Physics>(spec, solids, extents, links, dynamic);
    renderer =
        std::make_unique<detail::Renderer>(spec.model.camera.width, spec.model.camera.height);
    detail::buildGround(spec.field, ground_mesh, *lighting);
    detail::buildSolids(solids, solid_mesh, *lighting);
    if (!spec.camera.ideal()) {
      for (int i = 0; i < static_cast<int>(spec.robots.size()); ++i) {
        effects.push_back(std::make_unique<detail::CameraEffects>(
            spec.camera, spec.model.camera,
            detail::streamSeed(seed, i, detail::RngPurpose::CameraRealism)));
      }
    }
    for (const detail::StaticSolid& sol : solids) {
      if (sol.shape != detail::StaticSolid::Shape::Cylinder) continue;
      if (sol.pose.linear().col(2).z() < 0.99) continue;  // a crossbar, not a post
      pillars.push_back({sol.pose.translation().head<2>(), sol.radius_m,
                         sol.pose.translation().z() + sol.half_length_m});
    }
    penetration_m.assign(bodies.size(), 0.0);
    blocked.assign(bodies.size(), false);
    // touching starts empty: contacts present at the start are reported by the first step.
  }

  double time() const { return static_cast<double>(tick) * spec.physics.control_dt_s; }

  /// Rebuilds the ball and robot triangles in world coordinates (once per tick at most).
  void updateDynamicMesh() {
    if (dynamic_tick == tick) return;
    dynamic_tick = tick;
    dynamic_mesh.clear();
    detail::MeshBuilder mb(dynamic_mesh, *lighting);
    if (spec.ball.present) {
      mb.sphere(physics->ballPosition(), spec.ball.radius_m, kBallSlices, kBallStacks,
                {spec.ball.rgb, TruthLabel::Ball});
    }
    ranges.assign(bodies.size(), {});
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      ranges[i].first = static_cast<int>(dynamic_mesh.size());
      for (hal::Link l : linkDrawOrder()) {
        if (l == hal::Link::Head) ranges[i].head_first = static_cast<int>(dynamic_mesh.size());
        const Rgb rgb = l == hal::Link::Torso  ? spec.robots[i].marker_rgb
                        : l == hal::Link::Head ? kHeadRgb
                                               : kLimbRgb;
        mb.box(bodies[i]->linksInWorld()[static_cast<int>(l)], extents[static_cast<int>(l)],
               {rgb, TruthLabel::Robot});
      }
      ranges[i].end = static_cast<int>(dynamic_mesh.size());
    }
  }

  /// Robot i's camera view: everything but its own head.
  detail::DrawScene sceneFor(int i) {
    updateDynamicMesh();
    detail::DrawScene scene;
    scene.ground = &ground_mesh;
    scene.solids = &solid_mesh;
    scene.dynamic = &dynamic_mesh;
    const RobotRange& own = ranges[i];
    scene.dynamic_ranges = {{0, own.head_first},
                            {own.end, static_cast<int>(dynamic_mesh.size()) - own.end}};
    return scene;
  }

  /// Intrinsics robot i's camera is rendered with (wider than the image under a barrel lens).
  const hal::CameraIntrinsics& renderIntrinsics(int i) const {
    return effects.empty() ? spec.model.camera.intrinsics : effects[i]->renderIntrinsics();
  }

  /// Renders robot i's camera (its own head skipped) into rgb_scratch (top row first), with
  /// the camera realism of a saved frame (CameraEffects::preview) or the truth's lens remap.
  void renderInto(int i, detail::RenderMode mode) {
    if (effects.empty()) {
      renderer->render(sceneFor(i), bodies[i]->cameraInWorld(), spec.model.camera.intrinsics, mode,
                       rgb_scratch);
      return;
    }
    const hal::CameraSpec& cam = spec.model.camera;
    detail::DrawScene scene = sceneFor(i);
    const std::array<std::uint16_t, 3> gains = effects[i]->currentGains();
    scene.colour_gain_q8 = &gains;
    const std::uint8_t* rgba =
        renderer->renderRgba(scene, bodies[i]->cameraInWorld(), renderIntrinsics(i), mode);
    if (mode == detail::RenderMode::Shaded) {
      hal::CameraFrame frame;
      frame.width = cam.width;
      frame.height = cam.height;
      frame.yuyv = effects[i]->preview(rgba, yuyv_packer);
      rgb_scratch = hal::yuyvToRgb(frame);
      return;
    }
    detail::rgbFromRgbaBottomUp(effects[i]->remap(rgba).data(), cam.width, cam.height, rgb_scratch);
  }

  void renderDueCameras() {
    const double rate = spec.model.camera.frame_rate_hz;
    if (!(rate > 0.0)) return;
    const double dt = spec.physics.control_dt_s;
    if (frameClock(tick, dt, rate) <= frameClock(tick - 1, dt, rate)) return;
    const hal::CameraSpec& cam = spec.model.camera;
    for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
      if (!robots[i]->active()) continue;
      const hal::Pose3 camera = bodies[i]->cameraInWorld();
      detail::DrawScene scene = sceneFor(i);
      std::array<std::uint16_t, 3> gains{256, 256, 256};
      if (!effects.empty()) {
        gains = effects[i]->beginFrame(time());
        scene.colour_gain_q8 = &gains;
      }
      const std::uint8_t* rgba =
          renderer->renderRgba(scene, camera, renderIntrinsics(i), detail::RenderMode::Shaded);
      hal::CameraFrame frame;
      frame.width = cam.width;
      frame.height = cam.height;
      if (effects.empty()) {
        frame.yuyv = yuyv_packer.packRgbaBottomUp(rgba, cam.width, cam.height);
        frame.intrinsics = cam.intrinsics;
      } else {
        frame.yuyv = effects[i]->finishFrame(rgba, camera, yuyv_packer);
        frame.intrinsics = effects[i]->imageIntrinsics();
      }
      frame.stamp_s = time();
      robots[i]->deliverFrame(std::move(frame));
      ++stage_times.frames;
    }
  }

  /// Begin-only events: pairs touching now that did not touch after the previous tick.
  void updateContacts() {
    std::vector<detail::Touch> now = physics->touching();
    events.clear();
    for (const detail::Touch& t : now) {
      if (std::binary_search(touching.begin(), touching.end(), t)) continue;
      events.push_back({time(), t.kind, t.robot, t.other, t.point_m, t.force_n});
    }
    touching = std::move(now);
  }

  void step() {
    const auto t0 = std::chrono::steady_clock::now();
    const double dt = spec.physics.control_dt_s;
    ++tick;
    std::vector<hal::LinkPoses> links;
    std::vector<hal::Pose3> torso_before;
    links.reserve(bodies.size());
    torso_before.reserve(bodies.size());
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      torso_before.push_back(bodies[i]->torsoInWorld());
      robots[i]->beforeStep();
      if (kinematic[i]) kinematic[i]->step(dt, spec.physics.servo_max_speed_scale);
    }
    if (spec.physics.solid_bodies) blockPenetrations(torso_before);
    for (std::size_t i = 0; i < bodies.size(); ++i) links.push_back(bodies[i]->linksInWorld());
    physics->step(dt, substeps, links);
    for (std::size_t i = 0; i < bodies.size(); ++i)
      robots[i]->afterStep(time(), dt, torso_before[i]);
    updateContacts();
    const auto t1 = std::chrono::steady_clock::now();
    renderDueCameras();
    const auto t2 = std::chrono::steady_clock::now();
    stage_times.physics_s += std::chrono::duration<double>(t1 - t0).count();
    stage_times.render_s += std::chrono::duration<double>(t2 - t1).count();
  }

  /// Overlap of robot i with the pillars (its link footprints) and the other kinematic robots'
  /// discs (a physical robot is pushed by the contact physics instead, so it can be shoved).
  double penetrationOf(int i) const {
    double worst = 0.0;
    const detail::Body& body = *bodies[static_cast<std::size_t>(i)];
    for (int l = 0; l < hal::kLinkCount; ++l) {
      const hal::Pose3& pose = body.linksInWorld()[l];
      const double min_z = detail::boxMinZ(pose, extents[l]);
      std::vector<Eigen::Vector2d> hull;
      for (const Pillar& p : pillars) {
        if (min_z > p.top_m) continue;
        if (hull.empty()) hull = detail::boxFootprint(pose, extents[l]);
        worst = std::max(worst, p.radius_m - detail::signedDistanceToConvex(hull, p.centre));
      }
    }
    const Eigen::Vector2d me = body.torsoInWorld().translation().head<2>();
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      if (static_cast<int>(k) == i || kinematic[k] == nullptr) continue;
      const double d = (bodies[k]->torsoInWorld().translation().head<2>() - me).norm();
      worst = std::max(worst, 2.0 * spec.physics.body_radius_m - d);
    }
    return worst;
  }

  /// The solid-body rule: a kinematic robot whose step pushed it deeper into something than
  /// the tolerance, and deeper than before, keeps its ground pose (the feet slip).
  void blockPenetrations(const std::vector<hal::Pose3>& torso_before) {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      blocked[i] = false;
      Humanoid* k = kinematic[i];
      if (k == nullptr || k->down()) {
        penetration_m[i] = penetrationOf(static_cast<int>(i));
        continue;
      }
      const double now = penetrationOf(static_cast<int>(i));
      if (now > spec.physics.block_penetration_m && now > penetration_m[i] + 1e-9) {
        k->keepGroundPose(torso_before[i]);
        blocked[i] = true;
        penetration_m[i] = penetrationOf(static_cast<int>(i));
      } else {
        penetration_m[i] = now;
      }
    }
  }

  double clearance(int i) const {
    double best = std::numeric_limits<double>::infinity();
    const detail::Body& body = *bodies[i];
    for (int l = 0; l < hal::kLinkCount; ++l) {
      const hal::Pose3& pose = body.linksInWorld()[l];
      const auto hull = detail::boxFootprint(pose, extents[l]);
      const double min_z = detail::boxMinZ(pose, extents[l]);
      for (const PostSpec& p : spec.posts) {
        if (p.is_goalpost || min_z > p.height_m) continue;
        best = std::min(best, detail::signedDistanceToConvex(hull, p.position_m) - p.radius_m);
      }
    }
    return best;
  }
};

std::array<double, hal::kJointCount> standingPosture(const hal::RobotModel& model,
                                                     const StandSpec& stand) {
  return Humanoid::standingPosture(hal::Kinematics(model.body), stand);
}

World::World(const WorldSpec& spec, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(spec, seed)) {}
World::~World() = default;

int World::robotCount() const {
  return static_cast<int>(impl_->robots.size());
}
hal::Robot& World::robot(int i) {
  return *impl_->robots.at(i);
}
void World::step() {
  impl_->step();
}
double World::time() const {
  return impl_->time();
}
Eigen::Vector3d World::ballPosition() const {
  return impl_->physics->ballPosition();
}
const std::vector<ContactEvent>& World::newContacts() const {
  return impl_->events;
}
double World::clearanceToPosts(int i) const {
  return impl_->clearance(i);
}
std::string World::rendererName() const {
  return impl_->renderer->name();
}
const WorldStageTimes& World::stageTimes() const {
  return impl_->stage_times;
}

const WorldSpec& World::spec() const {
  return impl_->spec;
}

Eigen::Vector3d World::ballVelocity() const {
  return impl_->physics->ballVelocity();
}

void World::placeBall(const Eigen::Vector2d& position_m) {
  impl_->physics->placeBall({position_m.x(), position_m.y(), impl_->spec.ball.radius_m});
  impl_->dynamic_tick = ~0ULL;  // the mesh shows the new position
}

void World::placeRobot(int i, const hal::Pose2& pose) {
  if (Humanoid* k = impl_->kinematic.at(static_cast<std::size_t>(i))) {
    k->placeAt(pose);
    impl_->penetration_m[static_cast<std::size_t>(i)] = impl_->penetrationOf(i);
    impl_->dynamic_tick = ~0ULL;
  }
}

void World::knockDown(int i, double direction_rad, bool on_back) {
  if (Humanoid* k = impl_->kinematic.at(static_cast<std::size_t>(i))) {
    k->knockDown(direction_rad, on_back);
    impl_->dynamic_tick = ~0ULL;
  }
}

void World::standUp(int i) {
  if (Humanoid* k = impl_->kinematic.at(static_cast<std::size_t>(i))) {
    k->standUp();
    impl_->penetration_m[static_cast<std::size_t>(i)] = impl_->penetrationOf(i);
    impl_->dynamic_tick = ~0ULL;
  }
}

bool World::knockedDown(int i) const {
  const Humanoid* k = impl_->kinematic.at(static_cast<std::size_t>(i));
  return k != nullptr && k->down();
}

double World::penetration(int i) const {
  return impl_->penetrationOf(i);
}

bool World::robotsTouching(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  for (const detail::Touch& t : impl_->touching)
    if (t.kind == ContactKind::RobotRobot && t.robot == lo && t.other == hi) return true;
  return false;
}

bool World::blocked(int i) const {
  return impl_->blocked.at(static_cast<std::size_t>(i));
}

const std::optional<std::string>& World::physicsError() const {
  return impl_->physics->error();
}

double World::robotContactForce(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  for (const detail::Touch& t : impl_->touching) {
    if (t.kind == ContactKind::RobotRobot && t.robot == lo && t.other == hi) return t.force_n;
  }
  return 0.0;
}

RobotTruth World::truth(int i) const {
  const detail::Body& body = *impl_->bodies.at(i);
  RobotTruth t;
  t.torso = body.torsoInWorld();
  t.camera = body.cameraInWorld();
  const Eigen::Matrix3d r = t.torso.linear();
  t.base = {t.torso.translation().x(), t.torso.translation().y(), std::atan2(r(1, 0), r(0, 0))};
  const double tilt_rad = std::acos(std::clamp(r(2, 2), -1.0, 1.0));
  t.fallen = tilt_rad > kFallenTilt_rad || t.torso.translation().z() < kFallenHeight_m;
  t.physics_error = impl_->physics->error().has_value();
  return t;
}

RgbImage World::renderCamera(int i) {
  impl_->renderInto(i, detail::RenderMode::Shaded);
  return {impl_->spec.model.camera.width, impl_->spec.model.camera.height, impl_->rgb_scratch};
}

TruthImage World::renderTruth(int i) {
  impl_->renderInto(i, detail::RenderMode::Truth);
  TruthImage img{impl_->spec.model.camera.width, impl_->spec.model.camera.height, {}};
  img.labels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (std::size_t p = 0; p < img.labels.size(); ++p) {
    img.labels[p] = detail::labelFromRed(impl_->rgb_scratch[3 * p]);
  }
  return img;
}

}  // namespace turf::world
