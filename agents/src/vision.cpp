// Vision pipeline wiring. The torso's pose over the ground comes from proprioception: the
// lower sole (the stance foot) is taken as flat on the ground, as the seed derived body height
// and tilt from the walk; the camera pose then follows from the head joints.
#include "turf/agents/vision.hpp"

namespace turf::agents {
namespace {

perception::ColorTable loadTable(const std::string& path) {
  if (path.empty())
    throw core::ConfigError(
        "agent.vision: no colour table given (set agent.vision.lut in the scenario)");
  return perception::ColorTable::load(path);
}

}  // namespace

VisionPipeline::VisionPipeline(const VisionConfig& config, const hal::BodyDimensions& body)
    : config_(config),
      kin_(body),
      lut_(loadTable(config.lut_path)),
      grid_(config.grid),
      tracker_(config.obstacles) {}

void VisionPipeline::process(const hal::CameraFrame& frame,
                             const std::array<double, hal::kJointCount>& joints) {
  out_.stamp_s = frame.stamp_s;
  perception::classify(lut_, frame, out_.label_a, out_.label_b);
  perception::freeSpace(out_.label_b, config_.method, config_.free_space, out_.contour);

  const hal::Pose3 left =
      kin_.soleInTorso(hal::Side::Left, hal::Kinematics::legFromJoints(hal::Side::Left, joints));
  const hal::Pose3 right =
      kin_.soleInTorso(hal::Side::Right, hal::Kinematics::legFromJoints(hal::Side::Right, joints));
  const hal::Pose3& stance = left.translation().z() < right.translation().z() ? left : right;
  const perception::CameraModel camera = perception::cameraModel(
      kin_, joints[hal::index(hal::JointId::HeadPan)], joints[hal::index(hal::JointId::HeadTilt)],
      perception::torsoInBodyFromStance(stance), frame.intrinsics);

  out_.horizon_left_px = perception::horizonRow(camera, 0.0);
  out_.horizon_right_px = perception::horizonRow(camera, frame.width - 1.0);
  perception::applyHorizon(out_.contour, camera, config_.projection);
  perception::project(out_.contour, camera, config_.projection, out_.scan);
  grid_.integrate(out_.scan, frame.stamp_s);
  tracker_.update(grid_);
  out_.ball = perception::findBall(out_.label_a, out_.label_b, camera, config_.ball);
}

}  // namespace turf::agents

namespace turf::agents {

const core::ParamSchema<VisionConfig>& visionParamSchema() {
  static const core::ParamSchema<VisionConfig> s = [] {
    using perception::FreeSpaceMethod;
    core::ParamSchema<VisionConfig> p;
    p.flag("enabled", &VisionConfig::enabled, "run the camera pipeline and the local map")
        .choice("method", &VisionConfig::method,
                {{"histogram", FreeSpaceMethod::Histogram},
                 {"clustering", FreeSpaceMethod::Clustering}},
                "free-space contour method (paper sec. IV)")
        .group("free_space", &VisionConfig::free_space, perception::freeSpaceParamSchema())
        .group("projection", &VisionConfig::projection, perception::projectionParamSchema())
        .group("grid", &VisionConfig::grid, perception::occupancyGridParamSchema())
        .group("obstacles", &VisionConfig::obstacles, perception::obstacleParamSchema())
        .group("ball", &VisionConfig::ball, perception::ballParamSchema());
    return p;
  }();
  return s;
}

}  // namespace turf::agents
