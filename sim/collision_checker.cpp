#include "sim/collision_checker.h"

#include <btBulletCollisionCommon.h>

#include <cmath>

#include "sim/panda.h"

namespace shelfplan {
namespace {

constexpr int kEnvGroup = 1 << 6, kRobotGroup = 1 << 7;

btTransform to_bt(const Pose& T) {
  const Eigen::Matrix3d& R = T.linear();
  return btTransform(
      btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
      btVector3(T.translation().x(), T.translation().y(), T.translation().z()));
}

struct ClosestCallback : btCollisionWorld::ContactResultCallback {
  double min_distance = 1e9;
  const btCollisionObject* other = nullptr;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    if (cp.getDistance() < min_distance) {
      min_distance = cp.getDistance();
      other = b->getCollisionObject();
      (void)a;
    }
    return 0;
  }
};

}  // namespace

struct CollisionChecker::Impl {
  const RobotModel* model = nullptr;
  Pose base;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> env;
  btCollisionObject* object = nullptr;
  struct LinkObject {
    int link;
    bool finger;
    std::unique_ptr<btCollisionObject> obj;
  };
  std::vector<LinkObject> links;

  btCollisionShape* own(btCollisionShape* s) {
    s->setMargin(0.0);
    shapes.emplace_back(s);
    return s;
  }
  btCollisionShape* make(const CollisionShape& c) {
    switch (c.type) {
      case CollisionShape::Type::kBox:
        return own(new btBoxShape(btVector3(c.size.x() / 2, c.size.y() / 2, c.size.z() / 2)));
      case CollisionShape::Type::kCylinder:
        return own(new btCylinderShapeZ(btVector3(c.size.x(), c.size.x(), c.size.z() / 2)));
      case CollisionShape::Type::kSphere: {
        auto* s = new btSphereShape(c.size.x());
        shapes.emplace_back(s);
        return s;
      }
    }
    return nullptr;
  }
  ~Impl() {
    for (auto& l : links) world.removeCollisionObject(l.obj.get());
    for (auto& e : env) world.removeCollisionObject(e.get());
  }
};

CollisionChecker::CollisionChecker(const RobotModel& model, const Pose& robot_base,
                                   const Shelf& shelf, const ObjectSpec& object,
                                   const Pose& object_pose)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.model = &model;
  m.base = robot_base;
  // Box-box pairs default to an intersection-only algorithm that ignores the distance
  // threshold; GJK (the general convex pair) reports separations below the margin too.
  m.dispatcher.registerCollisionCreateFunc(
      BOX_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
      m.config.getCollisionAlgorithmCreateFunc(CONVEX_SHAPE_PROXYTYPE, CONVEX_SHAPE_PROXYTYPE));
  for (const ShelfSlab& s : shelf.slabs()) {
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(m.make({CollisionShape::Type::kBox, s.size, Pose::Identity()}));
    Pose T = Pose::Identity();
    T.translation() = s.center;
    o->setWorldTransform(to_bt(T));
    o->setUserIndex(1);
    m.world.addCollisionObject(o.get(), kEnvGroup, kRobotGroup);
    m.env.push_back(std::move(o));
  }
  {
    const Primitive& p = object.primitive;
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(p.type == PrimitiveType::kCylinder
                             ? m.make({CollisionShape::Type::kCylinder,
                                       {p.radius(), p.radius(), p.height()},
                                       Pose::Identity()})
                             : m.make({CollisionShape::Type::kBox, p.size, Pose::Identity()}));
    o->setWorldTransform(to_bt(object_pose));
    o->setUserIndex(2);
    m.world.addCollisionObject(o.get(), kEnvGroup, kRobotGroup);
    m.object = o.get();
    m.env.push_back(std::move(o));
  }
  const int left = model.link_index(panda::kLeftFingerLink);
  const int right = model.link_index(panda::kRightFingerLink);
  for (int i = 0; i < model.num_links(); ++i) {
    const RobotLink& l = model.link(i);
    if (l.collisions.empty()) continue;
    auto* compound = new btCompoundShape();
    m.shapes.emplace_back(compound);
    for (const CollisionShape& c : l.collisions)
      compound->addChildShape(to_bt(c.origin), m.make(c));
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(compound);
    m.world.addCollisionObject(o.get(), kRobotGroup, kEnvGroup);
    m.links.push_back({i, i == left || i == right, std::move(o)});
  }
}

CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::set_object_pose(const Pose& pose) {
  impl_->object->setWorldTransform(to_bt(pose));
}

CollisionReport CollisionChecker::check(const Eigen::VectorXd& q, double margin,
                                        bool include_object, bool include_fingers) const {
  Impl& m = *impl_;
  const std::vector<Pose> T = m.model->forward_kinematics(m.base, q);
  CollisionReport report;
  report.distance = 1e9;
  for (auto& l : m.links) {
    if (l.finger && !include_fingers) continue;
    l.obj->setWorldTransform(to_bt(T[static_cast<size_t>(l.link)]));
    ClosestCallback cb;
    cb.m_closestDistanceThreshold = margin;
    cb.m_collisionFilterGroup = kRobotGroup;
    cb.m_collisionFilterMask = kEnvGroup;
    m.world.contactTest(l.obj.get(), cb);
    if (cb.other == nullptr) continue;
    if (!include_object && cb.other == m.object) {
      // The object is the closest thing but is ignored: look at the shelf alone.
      ClosestCallback shelf_only;
      shelf_only.m_closestDistanceThreshold = margin;
      for (auto& e : m.env) {
        if (e.get() == m.object) continue;
        m.world.contactPairTest(l.obj.get(), e.get(), shelf_only);
      }
      cb = shelf_only;
      if (cb.other == nullptr) continue;
    }
    if (cb.min_distance < margin && cb.min_distance < report.distance) {
      report.collides = true;
      report.distance = cb.min_distance;
      report.robot_link = m.model->link(l.link).name;
      report.other = cb.other == m.object ? "object" : "shelf";
    }
  }
  if (!report.collides) report.distance = 0;
  return report;
}

CollisionReport CollisionChecker::check_segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                                double margin, bool include_object,
                                                double max_step) const {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(span / max_step)));
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    CollisionReport r = check(a + s * (b - a), margin, include_object);
    if (r.collides) return r;
  }
  return {};
}

}  // namespace shelfplan
