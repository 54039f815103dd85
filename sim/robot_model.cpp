#include "sim/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <fstream>
#include <functional>
#include <sstream>

#include "geometry/input_error.h"

namespace shelfplan {
namespace {

Pose to_pose(const urdf::Pose& p) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

CollisionShape to_shape(const urdf::Collision& c, const std::string& file,
                        const std::string& link) {
  CollisionShape s;
  s.origin = to_pose(c.origin);
  if (!c.geometry) throw InputError(file, 0, 0, link, "collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.type = CollisionShape::Type::kBox;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.type = CollisionShape::Type::kCylinder;
      s.size = Eigen::Vector3d(y.radius, y.radius, y.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& p = static_cast<const urdf::Sphere&>(*c.geometry);
      s.type = CollisionShape::Type::kSphere;
      s.size = Eigen::Vector3d::Constant(p.radius);
      break;
    }
    default:
      throw InputError(file, 0, 0, link, "only box, cylinder and sphere collisions are supported");
  }
  return s;
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "", "cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return from_urdf_string(ss.str(), path);
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& name) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  if (!urdf_model) throw InputError(name, 0, 0, "", "not a valid URDF document");
  RobotModel model;
  // Depth-first from the root: parents come before children, and the dof order follows the
  // kinematic chain (panda: joint1..7, then the two fingers).
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& l, int parent) {
        RobotLink link;
        link.name = l->name;
        link.parent = parent;
        if (l->parent_joint) {
          const urdf::Joint& j = *l->parent_joint;
          link.joint_name = j.name;
          link.joint_origin = to_pose(j.parent_to_joint_origin_transform);
          link.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
          switch (j.type) {
            case urdf::Joint::FIXED:
              link.joint_type = JointType::kFixed;
              break;
            case urdf::Joint::REVOLUTE:
              link.joint_type = JointType::kRevolute;
              break;
            case urdf::Joint::PRISMATIC:
              link.joint_type = JointType::kPrismatic;
              break;
            default:
              throw InputError(name, 0, 0, j.name,
                               "only fixed, revolute and prismatic joints are supported");
          }
          if (link.joint_type != JointType::kFixed) {
            if (link.axis.norm() < 1e-9) throw InputError(name, 0, 0, j.name, "zero joint axis");
            link.axis.normalize();
            if (!j.limits) throw InputError(name, 0, 0, j.name, "a moving joint needs <limit>");
            link.lower = j.limits->lower;
            link.upper = j.limits->upper;
            link.effort = j.limits->effort;
            link.velocity = j.limits->velocity;
            if (!(link.lower < link.upper))
              throw InputError(name, 0, 0, j.name, "limit lower must be below upper");
            link.dof = model.num_dofs_++;
          }
        }
        if (l->inertial) {
          const urdf::Inertial& in = *l->inertial;
          const Pose o = to_pose(in.origin);
          link.mass = in.mass;
          link.com = o.translation();
          Eigen::Matrix3d I;
          I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
          link.inertia = o.linear() * I * o.linear().transpose();
        }
        for (const auto& c : l->collision_array)
          if (c) link.collisions.push_back(to_shape(*c, name, l->name));
        const int index = static_cast<int>(model.links_.size());
        if (link.dof >= 0) model.dof_links_.push_back(index);
        model.links_.push_back(std::move(link));
        for (const auto& child : l->child_links) visit(child, index);
      };
  visit(urdf_model->getRoot(), -1);
  return model;
}

int RobotModel::link_index(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

Eigen::VectorXd RobotModel::lower_limits() const {
  Eigen::VectorXd v(num_dofs_);
  for (int d = 0; d < num_dofs_; ++d) v[d] = link(dof_link(d)).lower;
  return v;
}
Eigen::VectorXd RobotModel::upper_limits() const {
  Eigen::VectorXd v(num_dofs_);
  for (int d = 0; d < num_dofs_; ++d) v[d] = link(dof_link(d)).upper;
  return v;
}
Eigen::VectorXd RobotModel::effort_limits() const {
  Eigen::VectorXd v(num_dofs_);
  for (int d = 0; d < num_dofs_; ++d) v[d] = link(dof_link(d)).effort;
  return v;
}
Eigen::VectorXd RobotModel::velocity_limits() const {
  Eigen::VectorXd v(num_dofs_);
  for (int d = 0; d < num_dofs_; ++d) v[d] = link(dof_link(d)).velocity;
  return v;
}

namespace {
// Child frame in the parent frame for joint value qi.
Pose joint_transform(const RobotLink& l, double qi) {
  switch (l.joint_type) {
    case JointType::kRevolute: {
      Pose m = Pose::Identity();
      m.linear() = Eigen::AngleAxisd(qi, l.axis).toRotationMatrix();
      return l.joint_origin * m;
    }
    case JointType::kPrismatic: {
      Pose m = Pose::Identity();
      m.translation() = qi * l.axis;
      return l.joint_origin * m;
    }
    case JointType::kFixed:
      break;
  }
  return l.joint_origin;
}
}  // namespace

std::vector<Pose> RobotModel::forward_kinematics(const Pose& base, const Eigen::VectorXd& q) const {
  std::vector<Pose> T(links_.size());
  for (size_t i = 0; i < links_.size(); ++i) {
    const RobotLink& l = links_[i];
    if (l.parent < 0) {
      T[i] = base;
      continue;
    }
    const double qi = l.dof >= 0 ? q[l.dof] : 0.0;
    T[i] = T[static_cast<size_t>(l.parent)] * joint_transform(l, qi);
  }
  return T;
}

Pose RobotModel::link_pose(const Pose& base, const Eigen::VectorXd& q, int link_id) const {
  // Walk the chain root-first so only the links on the path are composed.
  std::vector<int> chain;
  for (int i = link_id; i >= 0; i = links_[static_cast<size_t>(i)].parent) chain.push_back(i);
  Pose T = base;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const RobotLink& l = links_[static_cast<size_t>(*it)];
    if (l.parent < 0) continue;
    T = T * joint_transform(l, l.dof >= 0 ? q[l.dof] : 0.0);
  }
  return T;
}

Jacobian RobotModel::jacobian(const Pose& base, const Eigen::VectorXd& q, int link_id,
                              const Eigen::Vector3d& point_in_link) const {
  const std::vector<Pose> T = forward_kinematics(base, q);
  const Eigen::Vector3d p = T[static_cast<size_t>(link_id)] * point_in_link;
  Jacobian J = Jacobian::Zero(6, num_dofs_);
  for (int i = link_id; i >= 0; i = links_[static_cast<size_t>(i)].parent) {
    const RobotLink& l = links_[static_cast<size_t>(i)];
    if (l.dof < 0) continue;
    const Pose& Ti = T[static_cast<size_t>(i)];
    const Eigen::Vector3d a = Ti.linear() * l.axis;
    if (l.joint_type == JointType::kRevolute) {
      J.block<3, 1>(0, l.dof) = a.cross(p - Ti.translation());
      J.block<3, 1>(3, l.dof) = a;
    } else {
      J.block<3, 1>(0, l.dof) = a;
    }
  }
  return J;
}

Jacobian RobotModel::body_jacobian(const Pose& base, const Eigen::VectorXd& q, int link_id) const {
  Jacobian J = jacobian(base, q, link_id);
  const Eigen::Matrix3d Rt = link_pose(base, q, link_id).linear().transpose();
  J.topRows<3>() = Rt * J.topRows<3>();
  J.bottomRows<3>() = Rt * J.bottomRows<3>();
  return J;
}

Eigen::VectorXd RobotModel::inverse_dynamics(const Pose& base, const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                             const Eigen::Vector3d& gravity) const {
  // Newton-Euler with every vector in world coordinates. Gravity enters as an upward
  // acceleration of the fixed root.
  const size_t n = links_.size();
  const std::vector<Pose> T = forward_kinematics(base, q);
  std::vector<Eigen::Vector3d> w(n), dw(n), a_origin(n), axis(n), f(n), m(n);
  for (size_t i = 0; i < n; ++i) {
    const RobotLink& l = links_[i];
    const Eigen::Vector3d o = T[i].translation();
    axis[i] = T[i].linear() * l.axis;
    if (l.parent < 0) {
      w[i].setZero();
      dw[i].setZero();
      a_origin[i] = -gravity;
    } else {
      const size_t p = static_cast<size_t>(l.parent);
      const Eigen::Vector3d r = o - T[p].translation();
      w[i] = w[p];
      dw[i] = dw[p];
      a_origin[i] = a_origin[p] + dw[p].cross(r) + w[p].cross(w[p].cross(r));
      if (l.dof >= 0) {
        const double v = qd[l.dof], acc = qdd[l.dof];
        if (l.joint_type == JointType::kRevolute) {
          w[i] += axis[i] * v;
          dw[i] += axis[i] * acc + w[p].cross(axis[i] * v);
        } else {
          a_origin[i] += axis[i] * acc + 2.0 * w[p].cross(axis[i] * v);
        }
      }
    }
    const Eigen::Vector3d c = T[i] * l.com - o;
    const Eigen::Vector3d a_com = a_origin[i] + dw[i].cross(c) + w[i].cross(w[i].cross(c));
    const Eigen::Matrix3d Iw = T[i].linear() * l.inertia * T[i].linear().transpose();
    f[i] = l.mass * a_com;
    m[i] = Iw * dw[i] + w[i].cross(Iw * w[i]) + c.cross(f[i]);  // about the link origin
  }
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(num_dofs_);
  for (size_t k = n; k-- > 0;) {
    const RobotLink& l = links_[k];
    if (l.dof >= 0)
      tau[l.dof] = l.joint_type == JointType::kRevolute ? axis[k].dot(m[k]) : axis[k].dot(f[k]);
    if (l.parent >= 0) {
      const size_t p = static_cast<size_t>(l.parent);
      const Eigen::Vector3d r = T[k].translation() - T[p].translation();
      f[p] += f[k];
      m[p] += m[k] + r.cross(f[k]);
    }
  }
  return tau;
}

Eigen::MatrixXd RobotModel::mass_matrix(const Pose& base, const Eigen::VectorXd& q) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(num_dofs_);
  Eigen::MatrixXd M(num_dofs_, num_dofs_);
  for (int j = 0; j < num_dofs_; ++j)
    M.col(j) = inverse_dynamics(base, q, zero, Eigen::VectorXd::Unit(num_dofs_, j),
                                Eigen::Vector3d::Zero());
  return M;
}

}  // namespace shelfplan
