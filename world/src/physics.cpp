// Bullet world set-up, kinematic link driving over substeps and contact queries.
#include "physics.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <set>

namespace turf::world::detail {
namespace {

/// What a collision object is (stored in its user index; user index 2/3 = a/b below).
enum class Body : int { Ground = 1, Solid = 2, Ball = 3, Link = 4 };

/// Broadphase group of the ground plane: the ball collides with it, nothing else does,
/// and contact queries skip it.
constexpr int kGroundGroup = 64;

btVector3 toBt(const Eigen::Vector3d& v) { return {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())}; }
Eigen::Vector3d fromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform toBt(const hal::Pose3& p) {
  const Eigen::Matrix3d r = p.linear();
  const btMatrix3x3 m(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)),
                      btScalar(r(1, 1)), btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)),
                      btScalar(r(2, 2)));
  return btTransform(m, toBt(p.translation()));
}

/// Pose between a and b: linear in translation, slerp in rotation (alpha in [0, 1]).
hal::Pose3 interpolate(const hal::Pose3& a, const hal::Pose3& b, double alpha) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  hal::Pose3 p = hal::Pose3::Identity();
  p.linear() = qa.slerp(alpha, qb).toRotationMatrix();
  p.translation() = (1.0 - alpha) * a.translation() + alpha * b.translation();
  return p;
}

void tag(btCollisionObject& o, Body kind, int a, int b) {
  o.setUserIndex(static_cast<int>(kind));
  o.setUserIndex2(a);
  o.setUserIndex3(b);
}

/// Collects touching pairs reported by contactTest of one query object.
struct TouchCollector : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* self = nullptr;
  std::vector<std::pair<const btCollisionObject*, Eigen::Vector3d>> hits;

  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper* w1, int, int) override {
    if (cp.getDistance() > btScalar(Physics::kTouchDistance_m)) return 0;
    const btCollisionObject* o0 = w0->getCollisionObject();
    const btCollisionObject* other = o0 == self ? w1->getCollisionObject() : o0;
    const Eigen::Vector3d point =
        0.5 * (fromBt(cp.getPositionWorldOnA()) + fromBt(cp.getPositionWorldOnB()));
    hits.emplace_back(other, point);
    return 0;
  }
};

}  // namespace

struct Physics::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // removed from the world in ~Impl
  std::vector<StaticSolid> solids;
  btRigidBody* ball = nullptr;
  std::vector<std::array<btRigidBody*, hal::kLinkCount>> links;  // per robot
  std::vector<hal::LinkPoses> link_poses;                        // current, per robot
  std::set<Touch> ball_touches;  // ball contacts Bullet made during the substeps of a tick

  ~Impl() {
    for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) world.removeRigidBody(it->get());
  }

  btRigidBody* addBody(std::unique_ptr<btCollisionShape> shape, double mass_kg,
                       const btTransform& pose) {
    btVector3 inertia(0, 0, 0);
    if (mass_kg > 0.0) shape->calculateLocalInertia(btScalar(mass_kg), inertia);
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass_kg), nullptr, shape.get(), inertia);
    info.m_startWorldTransform = pose;
    shapes.push_back(std::move(shape));
    bodies.push_back(std::make_unique<btRigidBody>(info));
    return bodies.back().get();
  }

  void addGround() {
    btRigidBody* g =
        addBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), 0.0, btTransform::getIdentity());
    g->setFriction(0.8);
    g->setRestitution(0.3);
    tag(*g, Body::Ground, -1, -1);
    world.addRigidBody(g, kGroundGroup, btBroadphaseProxy::DefaultFilter);
  }

  void addSolids() {
    for (int i = 0; i < static_cast<int>(solids.size()); ++i) {
      const StaticSolid& s = solids[i];
      std::unique_ptr<btCollisionShape> shape;
      if (s.shape == StaticSolid::Shape::Cylinder) {
        shape = std::make_unique<btCylinderShapeZ>(
            btVector3(btScalar(s.radius_m), btScalar(s.radius_m), btScalar(s.half_length_m)));
      } else {
        shape = std::make_unique<btBoxShape>(toBt(s.half_m));
      }
      btRigidBody* b = addBody(std::move(shape), 0.0, toBt(s.pose));
      b->setFriction(0.5);
      b->setRestitution(0.3);
      tag(*b, Body::Solid, i, -1);
      world.addRigidBody(b);
    }
  }

  void addBall(const BallSpec& spec) {
    if (!spec.present) return;
    btTransform pose = btTransform::getIdentity();
    pose.setOrigin(btVector3(btScalar(spec.position_m.x()), btScalar(spec.position_m.y()),
                             btScalar(spec.radius_m)));
    ball = addBody(std::make_unique<btSphereShape>(btScalar(spec.radius_m)), spec.mass_kg, pose);
    ball->setFriction(0.6);
    ball->setRestitution(0.5);
    ball->setRollingFriction(0.003);  // carpet rolling resistance (lever arm, m)
    ball->setSpinningFriction(0.003);
    ball->setActivationState(DISABLE_DEACTIVATION);  // kinematic feet must always move it
    tag(*ball, Body::Ball, -1, -1);
    world.addRigidBody(ball);
  }

  void addRobot(int robot, const LinkExtents& extents, const hal::LinkPoses& poses) {
    std::array<btRigidBody*, hal::kLinkCount> ids{};
    for (int l = 0; l < hal::kLinkCount; ++l) {
      btRigidBody* b = addBody(std::make_unique<btBoxShape>(toBt(extents[l])), 0.0, toBt(poses[l]));
      b->setCollisionFlags(b->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      b->setActivationState(DISABLE_DEACTIVATION);
      b->setFriction(0.5);
      b->setRestitution(0.2);
      tag(*b, Body::Link, robot, l);
      world.addRigidBody(b);
      ids[l] = b;
    }
    links.push_back(ids);
    link_poses.push_back(poses);
  }

  /// Classifies a hit of robot `robot`'s link; false when it is not an event pair.
  bool linkTouch(int robot, const btCollisionObject& other, Touch& t) const {
    t.robot = robot;
    switch (static_cast<Body>(other.getUserIndex())) {
      case Body::Solid: {
        const StaticSolid& s = solids[other.getUserIndex2()];
        t.other = s.index;
        if (s.kind == SolidKind::SoccerGoal) {
          t.kind = ContactKind::RobotGoal;
        } else {
          t.kind = s.material.label == TruthLabel::Goalpost ? ContactKind::RobotGoalpost
                                                             : ContactKind::RobotPost;
        }
        return true;
      }
      case Body::Ball:
        t.kind = ContactKind::RobotBall;
        t.other = -1;
        return true;
      case Body::Link: {
        const int r = other.getUserIndex2();
        if (r == robot) return false;
        t.kind = ContactKind::RobotRobot;
        t.robot = std::min(robot, r);
        t.other = std::max(robot, r);
        return true;
      }
      default:
        return false;
    }
  }

  /// Classifies a hit of the ball; false when it is not an event pair.
  bool ballTouch(const btCollisionObject& other, Touch& t) const {
    if (static_cast<Body>(other.getUserIndex()) != Body::Solid) return false;
    const StaticSolid& s = solids[other.getUserIndex2()];
    t.kind = s.kind == SolidKind::SoccerGoal ? ContactKind::BallGoal : ContactKind::BallPost;
    t.robot = -1;
    t.other = s.index;
    return true;
  }

  /// Classifies a hit of the ball by anything (link or solid); false for non-event pairs.
  bool ballTouchAny(const btCollisionObject& other, Touch& t) const {
    if (static_cast<Body>(other.getUserIndex()) == Body::Link) {
      t.kind = ContactKind::RobotBall;
      t.robot = other.getUserIndex2();
      t.other = -1;
      return true;
    }
    return ballTouch(other, t);
  }

  /// Records the ball's contacts from Bullet's manifolds (a fast ball may leave a pushing
  /// foot within one tick, so the end-of-tick query alone would miss the touch).
  void collectBallManifolds() {
    if (!ball) return;
    const int n = dispatcher.getNumManifolds();
    for (int m = 0; m < n; ++m) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* a = pm->getBody0();
      const btCollisionObject* b = pm->getBody1();
      if (a != ball && b != ball) continue;
      const btCollisionObject* other = a == ball ? b : a;
      for (int c = 0; c < pm->getNumContacts(); ++c) {
        const btManifoldPoint& cp = pm->getContactPoint(c);
        if (cp.getDistance() > btScalar(Physics::kTouchDistance_m)) continue;
        Touch t;
        t.point_m = 0.5 * (fromBt(cp.getPositionWorldOnA()) + fromBt(cp.getPositionWorldOnB()));
        if (ballTouchAny(*other, t)) ball_touches.insert(t);
        break;
      }
    }
  }

  /// Runs contactTest for one object, skipping the ground.
  std::vector<std::pair<const btCollisionObject*, Eigen::Vector3d>> query(btCollisionObject* o) {
    TouchCollector c;
    c.self = o;
    c.m_collisionFilterMask = btBroadphaseProxy::AllFilter & ~kGroundGroup;
    world.contactTest(o, c);
    return std::move(c.hits);
  }
};

Physics::Physics(const WorldSpec& spec, const std::vector<StaticSolid>& solids,
                 const LinkExtents& extents, const std::vector<hal::LinkPoses>& initial_links)
    : impl_(std::make_unique<Impl>()) {
  impl_->world.setGravity(btVector3(0, 0, btScalar(-9.81)));
  impl_->solids = solids;
  impl_->addGround();
  impl_->addSolids();
  impl_->addBall(spec.ball);
  for (int r = 0; r < static_cast<int>(initial_links.size()); ++r) {
    impl_->addRobot(r, extents, initial_links[r]);
  }
}

Physics::~Physics() = default;

void Physics::step(double dt_s, int substeps, const std::vector<hal::LinkPoses>& links) {
  const int n = std::max(1, substeps);
  const double sub_dt_s = dt_s / n;
  impl_->ball_touches.clear();
  for (int k = 1; k <= n; ++k) {
    const double alpha = static_cast<double>(k) / n;
    for (std::size_t r = 0; r < impl_->links.size(); ++r) {
      for (int l = 0; l < hal::kLinkCount; ++l) {
        const hal::Pose3 p = interpolate(impl_->link_poses[r][l], links[r][l], alpha);
        impl_->links[r][l]->setWorldTransform(toBt(p));
      }
    }
    // maxSubSteps = 0: exactly one internal step of sub_dt_s (no time accumulator).
    impl_->world.stepSimulation(btScalar(sub_dt_s), 0, btScalar(sub_dt_s));
    impl_->collectBallManifolds();
  }
  impl_->link_poses = links;
}

std::vector<Touch> Physics::touching() const {
  std::set<Touch> found = impl_->ball_touches;  // keeps the first point seen per pair
  for (std::size_t r = 0; r < impl_->links.size(); ++r) {
    for (btRigidBody* link : impl_->links[r]) {
      for (const auto& [other, point] : impl_->query(link)) {
        Touch t;
        t.point_m = point;
        if (impl_->linkTouch(static_cast<int>(r), *other, t)) found.insert(t);
      }
    }
  }
  if (impl_->ball) {
    for (const auto& [other, point] : impl_->query(impl_->ball)) {
      Touch t;
      t.point_m = point;
      if (impl_->ballTouch(*other, t)) found.insert(t);
    }
  }
  return {found.begin(), found.end()};
}

Eigen::Vector3d Physics::ballPosition() const {
  if (!impl_->ball) return Eigen::Vector3d::Zero();
  return fromBt(impl_->ball->getWorldTransform().getOrigin());
}

}  // namespace turf::world::detail
