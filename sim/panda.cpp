#include "sim/panda.h"
#include "shelfplan/source_dir.h"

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
  // From the default base (-0.60, 0, -0.40): TCP at (-0.25, 0, 0.30) in the shelf frame, in
  // front of the opening, fingers pointing into the shelf tilted 17 deg down; the IK solution
  // farthest from every joint limit (0.36 rad) among 200 seeds.
  q << 0.844108, -1.39816, -0.209734, -2.45591, -1.02133, 2.09973, -0.0768785, 0.0, 0.0;
  return q;
}

}  // namespace shelfplan
