#pragma once
// The Franka Panda as shelfplan simulates it: where its URDF is, the names of the frames the
// skills use, and postures. The URDF (sim/urdf/panda.urdf) is the one source of geometry; other
// folders that need the gripper's shape (collision checks, rendering) read it from the model.
#include <Eigen/Core>
#include <string>

#include "sim/robot_model.h"

namespace shelfplan {

namespace panda {
constexpr int kArmDofs = 7;     // q[0..6]
constexpr int kFingerDof0 = 7;  // left finger, q[7]
constexpr int kFingerDof1 = 8;  // right finger, q[8]
constexpr int kDofs = 9;
constexpr double kFingerMax = 0.04;  // m per finger (opening of 0.08 m)
// Finger pads: each finger is a box of this size (x, y thickness, z length); the TCP is at the
// centre of the fingertips, kFingerLength from the finger joints.
constexpr double kFingerWidth = 0.02, kFingerThickness = 0.015, kFingerLength = 0.12;
inline const char* kTcpLink = "panda_tcp";
inline const char* kHandLink = "panda_hand";
inline const char* kLeftFingerLink = "panda_leftfinger";
inline const char* kRightFingerLink = "panda_rightfinger";
}  // namespace panda

// SHELFPLAN_SOURCE_DIR/sim/urdf/panda.urdf.
std::string default_panda_urdf_path();
// The model parsed once from the default URDF (thread-safe).
const RobotModel& panda_model();

// A neutral posture with the hand pointing forward (+x of the base) at about shelf height, and
// fingers closed: the start of every execution and the IK's posture reference.
Eigen::VectorXd panda_ready_posture();

}  // namespace shelfplan
