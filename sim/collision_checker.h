#pragma once
// Static collision checks of robot configurations against the shelf and the object (Bullet's
// narrow phase on the URDF's collision shapes, no dynamics), for IK and joint-space paths.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "geometry/pose.h"
#include "geometry/scene.h"
#include "geometry/shelf.h"
#include "sim/robot_model.h"

namespace shelfplan {

struct CollisionReport {
  bool collides = false;
  std::string robot_link;  // first offending link
  std::string other;       // "shelf" or "object"
  double distance = 0;     // signed distance of that pair (m, negative = penetration)
};

class CollisionChecker {
 public:
  // `object_pose` places the object; set include_object = false to ignore it.
  CollisionChecker(const RobotModel& model, const Pose& robot_base, const Shelf& shelf,
                   const ObjectSpec& object, const Pose& object_pose);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  void set_object_pose(const Pose& pose);
  // True when some robot link is closer than `margin` to the shelf (or to the object when
  // include_object). Fingers can be left out (e.g. for a grasp, whose pads touch on purpose).
  CollisionReport check(const Eigen::VectorXd& q, double margin, bool include_object,
                        bool include_fingers = true) const;
  // The hand and fingers alone (no arm, no IK) with the TCP at `tcp` and each finger opened by
  // `fingers` m: a cheap first test of a candidate hand pose before solving IK for it. The
  // fingers are checked with `finger_margin` (< 0: the same margin as the hand).
  CollisionReport check_gripper(const Pose& tcp, double fingers, double margin, bool include_object,
                                double finger_margin = -1) const;
  // Checks the straight joint-space segment a -> b at steps of at most `max_step` rad.
  CollisionReport check_segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double margin,
                                bool include_object, double max_step = 0.02) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shelfplan
