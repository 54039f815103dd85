#include <Eigen/Geometry>
#include <sstream>

#include "sim/skill_options.h"

namespace shelfplan {

std::string ExecutionLog::to_csv() const {
  std::ostringstream os;
  os.precision(9);
  const long nq = rows.empty() ? 0 : rows.front().q.size();
  os << "t,phase,obj_x,obj_y,obj_z,obj_qw,obj_qx,obj_qy,obj_qz,tcp_x,tcp_y,tcp_z,tcp_qw,tcp_qx,"
        "tcp_qy,tcp_qz,target_x,target_y,target_z,fx,fy,fz,mx,my,mz,hand_object_force,"
        "robot_shelf_force";
  for (long i = 0; i < nq; ++i) os << ",q" << i;
  for (long i = 0; i < nq; ++i) os << ",tau" << i;
  os << ",cartesian,n_f";
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) os << ",T" << i << j;
  for (int i = 0; i < 6; ++i) os << ",eta" << i;
  for (const char* w : {"cmd", "meas"})
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) os << ",wrench_" << w << "_" << c;
  os << "\n";
  for (const LogRow& r : rows) {
    const Eigen::Quaterniond qo(r.object.linear()), qt(r.tcp.linear());
    os << r.t << "," << r.phase;
    for (int i = 0; i < 3; ++i) os << "," << r.object.translation()[i];
    os << "," << qo.w() << "," << qo.x() << "," << qo.y() << "," << qo.z();
    for (int i = 0; i < 3; ++i) os << "," << r.tcp.translation()[i];
    os << "," << qt.w() << "," << qt.x() << "," << qt.y() << "," << qt.z();
    for (int i = 0; i < 3; ++i) os << "," << r.target.translation()[i];
    for (int i = 0; i < 6; ++i) os << "," << r.ft[i];
    os << "," << r.hand_object_force << "," << r.robot_shelf_force;
    for (long i = 0; i < nq; ++i) os << "," << r.q[i];
    for (long i = 0; i < nq; ++i) os << "," << (i < r.tau.size() ? r.tau[i] : 0.0);
    os << "," << (r.cartesian ? 1 : 0) << "," << r.n_f;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) os << "," << r.T(i, j);
    for (int i = 0; i < 6; ++i) os << "," << r.eta[i];
    for (int i = 0; i < 6; ++i) os << "," << r.wrench_commanded[i];
    for (int i = 0; i < 6; ++i) os << "," << r.wrench_measured[i];
    os << "\n";
  }
  return os.str();
}

}  // namespace shelfplan
