#pragma once
// A robot's kinematic tree read from URDF (urdfdom), with shelfplan's own kinematics and
// dynamics in Eigen: forward kinematics, geometric Jacobians and recursive Newton-Euler inverse
// dynamics. The Bullet simulation is built from the same description (sim/world.cpp), so the
// compensation terms computed here are exact for the simulated arm. No Bullet types here.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace shelfplan {

enum class JointType { kFixed, kRevolute, kPrismatic };

struct CollisionShape {
  enum class Type { kBox, kCylinder, kSphere };
  Type type = Type::kBox;
  // Box: full edge lengths. Cylinder: (radius, radius, length) with the axis along z.
  // Sphere: (radius, radius, radius).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Pose origin = Pose::Identity();  // in the link frame
};

struct RobotLink {
  std::string name;
  int parent = -1;  // index of the parent link, -1 for the root
  std::string joint_name;
  JointType joint_type = JointType::kFixed;
  Pose joint_origin = Pose::Identity();             // child frame in the parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // joint axis in the child frame
  int dof = -1;                                     // index into q, -1 for fixed joints
  double lower = 0, upper = 0, effort = 0, velocity = 0;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, link-frame axes
  std::vector<CollisionShape> collisions;
};

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class RobotModel {
 public:
  // Throws InputError when the file cannot be read or describes something unsupported
  // (joints other than fixed/revolute/prismatic, meshes, rotated inertial frames).
  static RobotModel from_urdf_file(const std::string& path);
  static RobotModel from_urdf_string(const std::string& xml, const std::string& name);

  int num_links() const { return static_cast<int>(links_.size()); }
  int num_dofs() const { return num_dofs_; }
  const RobotLink& link(int i) const { return links_[static_cast<size_t>(i)]; }
  const std::vector<RobotLink>& links() const { return links_; }
  // -1 when there is no such link.
  int link_index(const std::string& name) const;
  // The link that dof `d` moves.
  int dof_link(int d) const { return dof_links_[static_cast<size_t>(d)]; }

  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
  Eigen::VectorXd effort_limits() const;
  Eigen::VectorXd velocity_limits() const;

  // World poses of every link frame; `base` is the world pose of the root link.
  std::vector<Pose> forward_kinematics(const Pose& base, const Eigen::VectorXd& q) const;
  Pose link_pose(const Pose& base, const Eigen::VectorXd& q, int link) const;

  // Geometric Jacobian of the point `point_in_link` of `link`: world-frame [v; w] of that point
  // = J * qd (6 x num_dofs).
  Jacobian jacobian(const Pose& base, const Eigen::VectorXd& q, int link,
                    const Eigen::Vector3d& point_in_link = Eigen::Vector3d::Zero()) const;
  // Body Jacobian of the link frame: [v; w] expressed in the link frame.
  Jacobian body_jacobian(const Pose& base, const Eigen::VectorXd& q, int link) const;

  // Joint forces for accelerations qdd at (q, qd) under `gravity` (world frame, e.g. (0,0,-9.81)):
  // tau = M(q) qdd + C(q, qd) qd + g(q), by recursive Newton-Euler.
  Eigen::VectorXd inverse_dynamics(const Pose& base, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                   const Eigen::Vector3d& gravity) const;
  // Joint-space inertia matrix, column by column from inverse_dynamics.
  Eigen::MatrixXd mass_matrix(const Pose& base, const Eigen::VectorXd& q) const;

 private:
  std::vector<RobotLink> links_;  // parents before children
  std::vector<int> dof_links_;
  int num_dofs_ = 0;
};

}  // namespace shelfplan
