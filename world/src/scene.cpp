// KidSize field geometry: lines centred on their nominal coordinates; goal areas and penalty
// marks at each end; soccer goals as two posts on the goal line plus a crossbar.
#include "scene.hpp"

#include <cmath>
#include <numbers>

namespace turf::world::detail {
namespace {

using Eigen::Vector3d;

hal::Pose3 planarPose(double x_m, double y_m, double yaw_rad) {
  hal::Pose3 p = hal::Pose3::Identity();
  p.translation() = Vector3d(x_m, y_m, 0.0);
  p.linear() = Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

/// A straight line of width w from (x0, y0) to (x1, y1) in the field frame.
void line(MeshBuilder& mb, const hal::Pose3& field, double x0, double y0, double x1, double y1,
          double w, const Material& m) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const double yaw = std::atan2(y1 - y0, x1 - x0);
  const hal::Pose3 centre = field * planarPose(0.5 * (x0 + x1), 0.5 * (y0 + y1), yaw);
  mb.groundRect(centre, 0.5 * len + 0.5 * w, 0.5 * w, m);
}

void addPosts(const WorldSpec& spec, std::vector<StaticSolid>& out) {
  for (int i = 0; i < static_cast<int>(spec.posts.size()); ++i) {
    const PostSpec& p = spec.posts[i];
    StaticSolid s;
    s.pose.translation() = Vector3d(p.position_m.x(), p.position_m.y(), 0.5 * p.height_m);
    s.radius_m = p.radius_m;
    s.half_length_m = 0.5 * p.height_m;
    s.material = {p.rgb, p.is_goalpost ? TruthLabel::Goalpost : TruthLabel::Obstacle};
    s.kind = SolidKind::Post;
    s.index = i;
    out.push_back(s);
  }
}

void addSoccerGoals(const FieldSpec& f, std::vector<StaticSolid>& out) {
  const hal::Pose3 field = fieldInScenario(f);
  const Material white{f.line_rgb, TruthLabel::Line};
  const double r = f.goal_post_radius_m;
  const double half_span = 0.5 * f.goal_width_m + r;  // post axes
  for (int g = 0; g < 2; ++g) {
    const double x = (g == 0 ? -0.5 : 0.5) * f.length_m;
    for (double side : {-1.0, 1.0}) {
      StaticSolid post;
      post.pose = field * planarPose(x, side * half_span, 0.0);
      post.pose.translation().z() = 0.5 * f.goal_height_m;
      post.radius_m = r;
      post.half_length_m = 0.5 * f.goal_height_m;
      post.material = white;
      post.kind = SolidKind::SoccerGoal;
      post.index = g;
      out.push_back(post);
    }
    StaticSolid bar;
    bar.pose = field * planarPose(x, 0.0, 0.0);
    bar.pose.translation().z() = f.goal_height_m - r;
    bar.pose.linear() =
        bar.pose.linear() *
        Eigen::AngleAxisd(0.5 * std::numbers::pi, Vector3d::UnitX()).toRotationMatrix();
    bar.radius_m = r;
    bar.half_length_m = half_span;
    bar.material = white;
    bar.kind = SolidKind::SoccerGoal;
    bar.index = g;
    out.push_back(bar);
  }
}

void addGoalEnd(MeshBuilder& mb, const hal::Pose3& field, const FieldSpec& f, double sign,
                const Material& white) {
  const double w = f.line_width_m;
  const double gx = sign * 0.5 * f.length_m;
  const double ax = gx - sign * f.goal_area_length_m;
  const double ay = 0.5 * f.goal_area_width_m;
  line(mb, field, ax, -ay, ax, ay, w, white);
  line(mb, field, gx, -ay, ax, -ay, w, white);
  line(mb, field, gx, ay, ax, ay, w, white);
  if (f.penalty_marks) {
    const double px = gx - sign * f.penalty_mark_distance_m;
    line(mb, field, px - 0.05, 0.0, px + 0.05, 0.0, w, white);
    line(mb, field, px, -0.05, px, 0.05, w, white);
  }
}

}  // namespace

hal::Pose3 fieldInScenario(const FieldSpec& field) {
  return planarPose(field.centre_m.x(), field.centre_m.y(), field.heading_rad);
}

std::vector<StaticSolid> staticSolids(const WorldSpec& spec) {
  std::vector<StaticSolid> out;
  addPosts(spec, out);
  if (spec.field.soccer_goals) addSoccerGoals(spec.field, out);
  return out;
}

void buildGround(const FieldSpec& f, std::vector<Vertex>& out, const Lighting& lighting) {
  MeshBuilder mb(out, lighting);
  const hal::Pose3 field = fieldInScenario(f);
  const Material carpet{f.carpet_rgb, TruthLabel::Field};
  const Material white{f.line_rgb, TruthLabel::Line};
  mb.groundRect(field, 0.5 * f.length_m + f.border_m, 0.5 * f.width_m + f.border_m, carpet);
  const double hl = 0.5 * f.length_m, hw = 0.5 * f.width_m, w = f.line_width_m;
  line(mb, field, -hl, -hw, hl, -hw, w, white);  // touchlines
  line(mb, field, -hl, hw, hl, hw, w, white);
  line(mb, field, -hl, -hw, -hl, hw, w, white);  // goal lines
  line(mb, field, hl, -hw, hl, hw, w, white);
  line(mb, field, 0.0, -hw, 0.0, hw, w, white);  // halfway line
  const double rc = 0.5 * f.centre_circle_diameter_m;
  mb.groundRing(field, rc - 0.5 * w, rc + 0.5 * w, 48, white);
  addGoalEnd(mb, field, f, -1.0, white);
  addGoalEnd(mb, field, f, 1.0, white);
}

void buildSolids(const std::vector<StaticSolid>& solids, std::vector<Vertex>& out,
                 const Lighting& lighting) {
  MeshBuilder mb(out, lighting);
  for (const StaticSolid& s : solids) {
    if (s.shape == StaticSolid::Shape::Cylinder) {
      mb.cylinder(s.pose, s.radius_m, s.half_length_m, kCylinderSegments, s.material);
    } else {
      mb.box(s.pose, s.half_m, s.material);
    }
  }
}

}  // namespace turf::world::detail
