#include "sim/panda.h"

namespace shelfplan {

std::string default_panda_urdf_path() {
  return std::string(SHELFPLAN_SOURCE_DIR) + "/sim/urdf/panda.urdf";
}

const RobotModel& panda_model() {
  static const RobotModel model = RobotModel::from_urdf_file(default_panda_urdf_path());
  return model;
}

Eigen::VectorXd panda_ready_posture() {
  Eigen::VectorXd q(panda::kDofs);
  // Elbow up, forearm level, hand horizontal with the fingers pointing along +x.
  q << 0.0, -0.3, 0.0, -2.2, 0.0, 3.47, 0.785, 0.0, 0.0;
  return q;
}

}  // namespace shelfplan
