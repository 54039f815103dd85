#include "sim/world.h"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "sim/panda.h"

namespace shelfplan {
namespace {

// What a collision object is, stored in its user index (the user index 2 holds the model link).
enum Kind : int {
  kShelf = 1,
  kObject = 2,
  kRobot = 3,
  kHand = 4,
  kLeftFinger = 5,
  kRightFinger = 6
};

bool is_robot(int k) { return k >= kRobot; }
bool is_gripper(int k) { return k >= kHand; }
bool is_finger(int k) { return k == kLeftFinger || k == kRightFinger; }

// Pairwise coefficients instead of Bullet's product: object-shelf friction is the object's
// (ObjectSpec::friction), finger-object the finger pads', anything else the smaller one.
btScalar combined_friction(const btCollisionObject* a, const btCollisionObject* b) {
  const int ka = a->getUserIndex(), kb = b->getUserIndex();
  if (ka == kObject && kb == kShelf) return a->getFriction();
  if (kb == kObject && ka == kShelf) return b->getFriction();
  if (is_finger(ka) && kb == kObject) return a->getFriction();
  if (is_finger(kb) && ka == kObject) return b->getFriction();
  return std::min(a->getFriction(), b->getFriction());
}
btScalar combined_rolling(const btCollisionObject* a, const btCollisionObject* b) {
  const int ka = a->getUserIndex(), kb = b->getUserIndex();
  if (ka == kObject && kb == kShelf) return a->getRollingFriction();
  if (kb == kObject && ka == kShelf) return b->getRollingFriction();
  return 0;
}
btScalar combined_spinning(const btCollisionObject* a, const btCollisionObject* b) {
  const int ka = a->getUserIndex(), kb = b->getUserIndex();
  if (ka == kObject && kb == kShelf) return a->getSpinningFriction();
  if (kb == kObject && ka == kShelf) return b->getSpinningFriction();
  if (is_finger(ka) && kb == kObject) return a->getSpinningFriction();
  if (is_finger(kb) && ka == kObject) return b->getSpinningFriction();
  return 0;
}
btScalar combined_restitution(const btCollisionObject*, const btCollisionObject*) { return 0; }

void install_material_callbacks() {
  // Bullet's hooks are process-wide; ours are stateless (they read the objects' own values),
  // so every world can share them.
  static std::once_flag once;
  std::call_once(once, [] {
    gCalculateCombinedFrictionCallback = &combined_friction;
    gCalculateCombinedRollingFrictionCallback = &combined_rolling;
    gCalculateCombinedSpinningFrictionCallback = &combined_spinning;
    gCalculateCombinedRestitutionCallback = &combined_restitution;
  });
}

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btMatrix3x3 bt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}
btTransform bt(const Pose& T) {
  return btTransform(bt(Eigen::Matrix3d(T.linear())), bt(Eigen::Vector3d(T.translation())));
}
Pose eig(const btTransform& t) {
  Pose T = Pose::Identity();
  const btMatrix3x3& B = t.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = B[r][c];
  T.translation() = eig(t.getOrigin());
  return T;
}
Pose translation(const Eigen::Vector3d& p) {
  Pose T = Pose::Identity();
  T.translation() = p;
  return T;
}

}  // namespace

bool WorldState::operator==(const WorldState& o) const {
  return time == o.time && steps == o.steps && q.size() == o.q.size() && q == o.q &&
         qd.size() == o.qd.size() && qd == o.qd && object_pose.matrix() == o.object_pose.matrix() &&
         object_linear_velocity == o.object_linear_velocity &&
         object_angular_velocity == o.object_angular_velocity && ft_filtered == o.ft_filtered;
}

struct World::Impl {
  WorldSpec spec;
  WorldOptions opt;
  RobotModel model;
  int tcp = -1;

  // Evolving state (mirrors Bullet after every step).
  double time = 0;
  uint64_t steps = 0;
  Eigen::VectorXd q, qd, tau;
  Vector6d ft_raw = Vector6d::Zero(), ft_filtered = Vector6d::Zero();
  ContactSummary contacts;

  // Bullet objects, rebuilt by build().
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::unique_ptr<btRigidBody> object;
  std::unique_ptr<btMultiBody> robot;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<int> dof_bt_link;  // Bullet link index of each dof
  // Finger drive lock (World::set_finger_lock): a setting, not state; rebuilt with the world.
  double finger_lock_force = 0;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> finger_locks;

  btCollisionShape* own(btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  }

  btCollisionShape* make_shape(const CollisionShape& c) {
    btCollisionShape* s = nullptr;
    switch (c.type) {
      case CollisionShape::Type::kBox:
        s = new btBoxShape(bt(Eigen::Vector3d(0.5 * c.size)));
        break;
      case CollisionShape::Type::kCylinder:
        s = new btCylinderShapeZ(btVector3(c.size.x(), c.size.x(), 0.5 * c.size.z()));
        break;
      case CollisionShape::Type::kSphere:
        s = new btSphereShape(c.size.x());
        break;
    }
    if (c.type != CollisionShape::Type::kSphere) s->setMargin(opt.collision_margin);
    return own(s);
  }

  void teardown() {
    if (world) {
      for (auto& l : limits) world->removeMultiBodyConstraint(l.get());
      for (auto& m : finger_locks) world->removeMultiBodyConstraint(m.get());
      for (auto& c : colliders) world->removeCollisionObject(c.get());
      if (robot) world->removeMultiBody(robot.get());
      if (object) world->removeRigidBody(object.get());
      for (auto& s : statics) world->removeRigidBody(s.get());
    }
    limits.clear();
    finger_locks.clear();
    colliders.clear();
    robot.reset();
    object.reset();
    statics.clear();
    world.reset();
    solver.reset();
    broadphase.reset();
    dispatcher.reset();
    config.reset();
    shapes.clear();
  }

  void build(const WorldState& s) {
    teardown();
    install_material_callbacks();
    // Small pools: the default 4096 manifolds and algorithms cost ~7 MB of memset per build
    // (every restore rebuilds); a full pool falls back to the heap, so results do not change.
    btDefaultCollisionConstructionInfo pools;
    pools.m_defaultMaxPersistentManifoldPoolSize = 256;
    pools.m_defaultMaxCollisionAlgorithmPoolSize = 256;
    config = std::make_unique<btDefaultCollisionConfiguration>(pools);
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<btMultiBodyConstraintSolver>();
    world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                       solver.get(), config.get());
    world->setGravity(bt(opt.gravity));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = opt.solver_iterations;
    info.m_erp = opt.erp;
    info.m_erp2 = opt.erp;
    info.m_leastSquaresResidualThreshold = opt.solver_residual_threshold;
    info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD | SOLVER_USE_2_FRICTION_DIRECTIONS;

    // Shelf slabs: static boxes.
    for (const ShelfSlab& slab : spec.shelf.slabs()) {
      btCollisionShape* shape =
          make_shape({CollisionShape::Type::kBox, slab.size, Pose::Identity()});
      btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, shape);
      ci.m_startWorldTransform = bt(translation(slab.center));
      auto body = std::make_unique<btRigidBody>(ci);
      body->setFriction(spec.shelf.friction);
      body->setUserIndex(kShelf);
      world->addRigidBody(body.get());
      statics.push_back(std::move(body));
    }

    // The object.
    const Primitive& prim = spec.object.primitive;
    const bool cylinder = prim.type == PrimitiveType::kCylinder;
    btCollisionShape* oshape =
        cylinder ? make_shape({CollisionShape::Type::kCylinder,
                               {prim.radius(), prim.radius(), prim.height()},
                               Pose::Identity()})
                 : make_shape({CollisionShape::Type::kBox, prim.size, Pose::Identity()});
    btVector3 inertia(0, 0, 0);
    oshape->calculateLocalInertia(spec.object.mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo oci(spec.object.mass, nullptr, oshape, inertia);
    oci.m_startWorldTransform = bt(s.object_pose);
    object = std::make_unique<btRigidBody>(oci);
    object->setFriction(spec.object.friction);
    if (cylinder) {
      object->setRollingFriction(opt.cylinder_rolling_friction);
      object->setSpinningFriction(opt.cylinder_spinning_friction);
    }
    object->setUserIndex(kObject);
    object->setActivationState(DISABLE_DEACTIVATION);
    object->setLinearVelocity(bt(s.object_linear_velocity));
    object->setAngularVelocity(bt(s.object_angular_velocity));
    world->addRigidBody(object.get());

    build_robot(s);
  }

  void build_robot(const WorldState& s) {
    // Bullet link frames sit at each link's centre of mass with the URDF link's orientation
    // (our URDF has diagonal inertias in link axes). Massless leaf links (the TCP frame) are
    // frames only and are left out of Bullet.
    const int n = model.num_links();
    std::vector<int> bt_index(static_cast<size_t>(n), -2);  // -1 = base, -2 = not in Bullet
    int count = 0;
    for (int i = 1; i < n; ++i) {
      const RobotLink& l = model.link(i);
      if (l.mass <= 0) {
        if (l.dof >= 0) throw std::runtime_error("massless moving link " + l.name);
        continue;
      }
      bt_index[static_cast<size_t>(i)] = count++;
    }
    bt_index[0] = -1;
    for (int i = 1; i < n; ++i)
      if (bt_index[static_cast<size_t>(i)] >= 0 &&
          bt_index[static_cast<size_t>(model.link(i).parent)] == -2)
        throw std::runtime_error("link " + model.link(i).name + " hangs off a massless link");
    auto diag = [&](const RobotLink& l) {
      const Eigen::Matrix3d& I = l.inertia;
      if ((I - Eigen::Matrix3d(I.diagonal().asDiagonal())).cwiseAbs().maxCoeff() > 1e-12)
        throw std::runtime_error("link " + l.name + ": Bullet needs a diagonal inertia");
      return bt(Eigen::Vector3d(I.diagonal()));
    };
    const RobotLink& root = model.link(0);
    robot = std::make_unique<btMultiBody>(count, root.mass, diag(root), true, false);
    robot->setBaseWorldTransform(bt(spec.robot_base * translation(root.com)));
    dof_bt_link.assign(static_cast<size_t>(model.num_dofs()), -1);
    for (int i = 1; i < n; ++i) {
      const int b = bt_index[static_cast<size_t>(i)];
      if (b < 0) continue;
      const RobotLink& l = model.link(i);
      const RobotLink& p = model.link(l.parent);
      const int pb = bt_index[static_cast<size_t>(l.parent)];
      const Eigen::Matrix3d R = l.joint_origin.linear();
      const btQuaternion parent_to_this = [&] {
        btQuaternion qq;
        bt(Eigen::Matrix3d(R.transpose())).getRotation(qq);
        return qq;
      }();
      const btVector3 parent_com_to_pivot =
          bt(Eigen::Vector3d(l.joint_origin.translation() - p.com));
      const btVector3 pivot_to_com = bt(l.com);
      switch (l.joint_type) {
        case JointType::kRevolute:
          robot->setupRevolute(b, l.mass, diag(l), pb, parent_to_this, bt(l.axis),
                               parent_com_to_pivot, pivot_to_com, true);
          break;
        case JointType::kPrismatic:
          robot->setupPrismatic(b, l.mass, diag(l), pb, parent_to_this, bt(l.axis),
                                parent_com_to_pivot, pivot_to_com, true);
          break;
        case JointType::kFixed:
          robot->setupFixed(b, l.mass, diag(l), pb, parent_to_this, parent_com_to_pivot,
                            pivot_to_com);
          break;
      }
      if (l.dof >= 0) dof_bt_link[static_cast<size_t>(l.dof)] = b;
    }
    robot->finalizeMultiDof();
    robot->setLinearDamping(0);
    robot->setAngularDamping(0);
    robot->setHasSelfCollision(false);
    robot->setCanSleep(false);
    robot->setUseGyroTerm(true);
    robot->setMaxCoordinateVelocity(1000);
    for (int d = 0; d < model.num_dofs(); ++d) {
      robot->setJointPos(dof_bt_link[static_cast<size_t>(d)], s.q[d]);
      robot->setJointVel(dof_bt_link[static_cast<size_t>(d)], s.qd[d]);
    }
    world->addMultiBody(robot.get());

    // Colliders: a compound of the link's shapes, placed relative to the COM frame.
    const int hand = model.link_index(panda::kHandLink);
    const int left = model.link_index(panda::kLeftFingerLink);
    const int right = model.link_index(panda::kRightFingerLink);
    for (int i = 0; i < n; ++i) {
      const int b = bt_index[static_cast<size_t>(i)];
      const RobotLink& l = model.link(i);
      if (b == -2 || l.collisions.empty()) continue;
      auto* compound = static_cast<btCompoundShape*>(own(new btCompoundShape()));
      for (const CollisionShape& c : l.collisions)
        compound->addChildShape(bt(translation(-l.com) * c.origin), make_shape(c));
      auto col = std::make_unique<btMultiBodyLinkCollider>(robot.get(), b);
      col->setCollisionShape(compound);
      const int kind = i == hand    ? kHand
                       : i == left  ? kLeftFinger
                       : i == right ? kRightFinger
                                    : kRobot;
      col->setUserIndex(kind);
      col->setUserIndex2(i);
      col->setFriction(is_finger(kind) ? opt.finger_friction : opt.robot_friction);
      if (is_finger(kind)) col->setSpinningFriction(opt.finger_spinning_friction);
      world->addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter,
                                btBroadphaseProxy::AllFilter);
      if (b == -1)
        robot->setBaseCollider(col.get());
      else
        robot->getLink(b).m_collider = col.get();
      colliders.push_back(std::move(col));
    }
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_v;
    robot->forwardKinematics(scratch_q, scratch_v);
    robot->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);

    for (int d = 0; d < model.num_dofs(); ++d) {
      const RobotLink& l = model.link(model.dof_link(d));
      auto c = std::make_unique<btMultiBodyJointLimitConstraint>(
          robot.get(), dof_bt_link[static_cast<size_t>(d)], l.lower, l.upper);
      world->addMultiBodyConstraint(c.get());
      limits.push_back(std::move(c));
    }
    apply_finger_lock();
  }

  // A velocity motor at zero on each finger joint, bounded by the drive's force: an implicit
  // constraint, so a locked finger neither springs nor chatters under a contact's impulses.
  void apply_finger_lock() {
    for (auto& m : finger_locks) world->removeMultiBodyConstraint(m.get());
    finger_locks.clear();
    if (finger_lock_force <= 0) return;
    for (int d = panda::kFingerDof0; d < model.num_dofs(); ++d) {
      auto m = std::make_unique<btMultiBodyJointMotor>(
          robot.get(), dof_bt_link[static_cast<size_t>(d)], 0, finger_lock_force * opt.dt);
      world->addMultiBodyConstraint(m.get());
      finger_locks.push_back(std::move(m));
    }
  }

  WorldState state() const {
    WorldState s;
    s.time = time;
    s.steps = steps;
    s.q = q;
    s.qd = qd;
    s.object_pose = eig(object->getWorldTransform());
    s.object_linear_velocity = eig(object->getLinearVelocity());
    s.object_angular_velocity = eig(object->getAngularVelocity());
    s.ft_filtered = ft_filtered;
    return s;
  }

  void set_state(const WorldState& s) {
    time = s.time;
    steps = s.steps;
    q = s.q;
    qd = s.qd;
    ft_filtered = s.ft_filtered;
    ft_raw.setZero();
    contacts = {};
    tau = Eigen::VectorXd::Zero(model.num_dofs());
    build(s);
  }

  void read_contacts() {
    const Pose T_tcp = model.link_pose(spec.robot_base, q, tcp);
    const Eigen::Vector3d p_tcp = T_tcp.translation();
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
    ContactSummary cs;
    const double inv_dt = 1.0 / opt.dt;
    const int nm = dispatcher->getNumManifolds();
    for (int k = 0; k < nm; ++k) {
      const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(k);
      const int k0 = man->getBody0()->getUserIndex(), k1 = man->getBody1()->getUserIndex();
      for (int c = 0; c < man->getNumContacts(); ++c) {
        const btManifoldPoint& pt = man->getContactPoint(c);
        const double fn = pt.getAppliedImpulse() * inv_dt;
        // Impulse on body 0 (body 1 gets the opposite).
        const Eigen::Vector3d F0 = (eig(pt.m_normalWorldOnB) * pt.getAppliedImpulse() +
                                    eig(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                                    eig(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2) *
                                   inv_dt;
        auto on_robot = [&](bool robot_is_0) {
          const int kr = robot_is_0 ? k0 : k1, ko = robot_is_0 ? k1 : k0;
          const Eigen::Vector3d F = robot_is_0 ? F0 : Eigen::Vector3d(-F0);
          const Eigen::Vector3d p =
              eig(robot_is_0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
          if (is_gripper(kr)) {
            f += F;
            m += (p - p_tcp).cross(F);
          }
          if (ko == kShelf) {
            const double depth = std::max(0.0, -static_cast<double>(pt.getDistance()));
            if (fn > cs.robot_shelf_force || depth > cs.robot_shelf_depth) {
              const int li = (robot_is_0 ? man->getBody0() : man->getBody1())->getUserIndex2();
              cs.robot_shelf_link = model.link(li).name;
            }
            cs.robot_shelf_force = std::max(cs.robot_shelf_force, fn);
            cs.robot_shelf_depth = std::max(cs.robot_shelf_depth, depth);
          } else if (ko == kObject) {
            if (is_gripper(kr)) {
              cs.hand_object_force += fn;
              // Where the hand touches, on the object's surface.
              cs.hand_object_point +=
                  fn * eig(robot_is_0 ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
            } else
              cs.arm_object_force += fn;
            if (kr == kLeftFinger) cs.left_finger_object_force += fn;
            if (kr == kRightFinger) cs.right_finger_object_force += fn;
          }
        };
        if (is_robot(k0) && !is_robot(k1))
          on_robot(true);
        else if (is_robot(k1) && !is_robot(k0))
          on_robot(false);
        else if ((k0 == kObject && k1 == kShelf) || (k1 == kObject && k0 == kShelf)) {
          cs.object_shelf_force += fn;
          if (pt.getDistance() < 1e-3) ++cs.object_shelf_points;
        }
      }
    }
    if (cs.hand_object_force > 0) cs.hand_object_point /= cs.hand_object_force;
    const Eigen::Matrix3d Rt = T_tcp.linear().transpose();
    ft_raw.head<3>() = Rt * f;
    ft_raw.tail<3>() = Rt * m;
    const double rc = 1.0 / (2 * M_PI * opt.ft_cutoff_hz);
    const double alpha = opt.dt / (opt.dt + rc);
    ft_filtered += alpha * (ft_raw - ft_filtered);
    contacts = cs;
  }

  void step() {
    for (int d = 0; d < model.num_dofs(); ++d)
      robot->addJointTorque(dof_bt_link[static_cast<size_t>(d)], tau[d]);
    world->stepSimulation(opt.dt, 0, opt.dt);
    for (int d = 0; d < model.num_dofs(); ++d) {
      q[d] = robot->getJointPos(dof_bt_link[static_cast<size_t>(d)]);
      qd[d] = robot->getJointVel(dof_bt_link[static_cast<size_t>(d)]);
    }
    tau.setZero();
    ++steps;
    time = static_cast<double>(steps) * opt.dt;
    read_contacts();
  }
};

World::World(const WorldSpec& spec, const WorldOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.spec = spec;
  w.opt = options;
  w.model =
      options.urdf_path.empty() ? panda_model() : RobotModel::from_urdf_file(options.urdf_path);
  w.tcp = w.model.link_index(panda::kTcpLink);
  if (w.tcp < 0) throw std::runtime_error("robot model has no link panda_tcp");
  WorldState s;
  s.q = spec.q.size() ? spec.q : panda_ready_posture();
  if (s.q.size() != w.model.num_dofs())
    throw std::invalid_argument("WorldSpec::q has the wrong size");
  s.qd = Eigen::VectorXd::Zero(w.model.num_dofs());
  s.object_pose = spec.object_pose;
  w.set_state(s);
}

World::~World() {
  if (impl_) impl_->teardown();
}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const RobotModel& World::model() const { return impl_->model; }
const WorldSpec& World::spec() const { return impl_->spec; }
const WorldOptions& World::options() const { return impl_->opt; }
int World::num_dofs() const { return impl_->model.num_dofs(); }
int World::tcp_link() const { return impl_->tcp; }

void World::set_joint_torques(const Eigen::VectorXd& tau) {
  if (tau.size() != impl_->model.num_dofs()) throw std::invalid_argument("torque vector size");
  impl_->tau = tau;
}
void World::step() { impl_->step(); }
double World::time() const { return impl_->time; }
uint64_t World::steps() const { return impl_->steps; }
const Eigen::VectorXd& World::q() const { return impl_->q; }
const Eigen::VectorXd& World::qd() const { return impl_->qd; }
Pose World::link_pose(int link) const {
  return impl_->model.link_pose(impl_->spec.robot_base, impl_->q, link);
}
Pose World::tcp_pose() const { return link_pose(impl_->tcp); }
Vector6d World::tcp_twist() const {
  return impl_->model.body_jacobian(impl_->spec.robot_base, impl_->q, impl_->tcp) * impl_->qd;
}
Pose World::object_pose() const { return eig(impl_->object->getWorldTransform()); }
Eigen::Vector3d World::object_linear_velocity() const {
  return eig(impl_->object->getLinearVelocity());
}
Eigen::Vector3d World::object_angular_velocity() const {
  return eig(impl_->object->getAngularVelocity());
}
const Vector6d& World::ft_raw() const { return impl_->ft_raw; }
const Vector6d& World::ft_filtered() const { return impl_->ft_filtered; }
const ContactSummary& World::contacts() const { return impl_->contacts; }

WorldState World::save() {
  WorldState s = impl_->state();
  impl_->set_state(s);
  return s;
}
void World::restore(const WorldState& state) { impl_->set_state(state); }

void World::set_finger_lock(double max_force) {
  if (!(max_force >= 0)) throw std::invalid_argument("finger lock force must be >= 0");
  if (max_force == impl_->finger_lock_force) return;
  impl_->finger_lock_force = max_force;
  impl_->apply_finger_lock();
}
double World::finger_lock() const { return impl_->finger_lock_force; }

void World::set_robot_configuration(const Eigen::VectorXd& q) {
  WorldState s = impl_->state();
  s.q = q;
  s.qd = Eigen::VectorXd::Zero(q.size());
  impl_->set_state(s);
}

}  // namespace shelfplan
