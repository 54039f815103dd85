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
  // Bullet's default pools (4096 manifolds and algorithms) cost ~7 MB of memset per checker,
  // which made building one take longer than planning with it; a static check needs few.
  static btDefaultCollisionConstructionInfo small_pools() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 64;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
    return info;
  }
  btDefaultCollisionConfiguration config{small_pools()};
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
  int tcp = -1;
  std::vector<size_t> gripper;  // indices into links: hand and fingers

  // Closest pair of one link object against the environment (object optional).
  void test(LinkObject& l, const Pose& T, double margin, bool include_object,
            CollisionReport* report) {
    l.obj->setWorldTransform(to_bt(T));
    ClosestCallback cb;
    cb.m_closestDistanceThreshold = margin;
    cb.m_collisionFilterGroup = kRobotGroup;
    cb.m_collisionFilterMask = kEnvGroup;
    world.contactTest(l.obj.get(), cb);
    if (cb.other == nullptr) return;
    if (!include_object && cb.other == object) {
      // The object is the closest thing but is ignored: look at the shelf alone.
      ClosestCallback shelf_only;
      shelf_only.m_closestDistanceThreshold = margin;
      for (auto& e : env) {
        if (e.get() == object) continue;
        world.contactPairTest(l.obj.get(), e.get(), shelf_only);
      }
      cb = shelf_only;
      if (cb.other == nullptr) return;
    }
    if (cb.min_distance < margin && cb.min_distance < report->distance) {
      report->collides = true;
      report->distance = cb.min_distance;
      report->robot_link = model->link(l.link).name;
      report->other = cb.other == object ? "object" : "shelf";
    }
  }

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
  const int hand = model.link_index(panda::kHandLink);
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
    if (i == left || i == right || i == hand) m.gripper.push_back(m.links.size() - 1);
  }
  m.tcp = model.link_index(panda::kTcpLink);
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
    m.test(l, T[static_cast<size_t>(l.link)], margin, include_object, &report);
  }
  if (!report.collides) report.distance = 0;
  return report;
}

CollisionReport CollisionChecker::check_gripper(const Pose& tcp, double fingers, double margin,
                                                bool include_object, double finger_margin) const {
  Impl& m = *impl_;
  // Hand and finger poses relative to the TCP do not depend on the arm's joints.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.model->num_dofs());
  q[panda::kFingerDof0] = q[panda::kFingerDof1] = fingers;
  const std::vector<Pose> T = m.model->forward_kinematics(Pose::Identity(), q);
  const Pose world_T_root = tcp * T[static_cast<size_t>(m.tcp)].inverse();
  CollisionReport report;
  report.distance = 1e9;
  for (size_t i : m.gripper) {
    auto& l = m.links[i];
    const double mg = l.finger && finger_margin >= 0 ? finger_margin : margin;
    m.test(l, world_T_root * T[static_cast<size_t>(l.link)], mg, include_object, &report);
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
