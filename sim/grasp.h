#pragma once
// Antipodal parallel-jaw grasps of a primitive, in the object frame.
//
// A grasp puts the two finger pads on opposite, parallel surfaces: for a cuboid a pair of
// opposite faces whose distance fits the open hand; for a cylinder two lines across the
// diameter (the pads are flat, so they touch the curved side along lines parallel to the axis,
// or the rim faces when the hand comes along the axis). The grasp is given as the TCP pose in
// the object frame (sim/panda.h: z out of the fingertips = the approach direction, y along the
// finger opening = the closing axis), so a grasp applied to an object pose T_O puts the TCP at
// T_O * object_T_tcp.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"

namespace shelfplan {

struct Grasp {
  std::string label;                                     // e.g. "x-pinch, approach -z, roll 0"
  Pose object_T_tcp = Pose::Identity();                  // TCP pose in the object frame
  Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();  // object frame: TCP z, hand moves along it
  Eigen::Vector3d closing = Eigen::Vector3d::UnitX();    // object frame: TCP y, across the pads
  double width = 0;  // m, object width between the pads (opening when closed on it)
  // m, fingertips past the surface where the pads' centre line enters the object
  double depth = 0;
};

struct GraspOptions {
  double max_width = 0.075;  // m, widest object the open hand takes (SkillOptions::max_grasp_width)
  double min_width = 0.005;  // m
  // Fingertip insertion past the surface the hand meets. Deep enough for a firm patch, shallow
  // enough that the tips stay clear of the floor below a standing object.
  double depth = 0.05;          // m
  double tip_clearance = 0.01;  // m kept between the fingertips and the object's far side
  double cylinder_side_overshoot =
      0.01;  // m, tips past the cylinder axis (pads reach the widest chord)
  // Cuboids: approach directions in the plane normal to the closing axis, every this many
  // radians starting at the face normals (pi/2: face normals only). Tilted approaches matter:
  // the long fingers put a straight-down hand near the arm's reach inside the shelf, and a
  // sideways tilt brings the wrist closer to the robot.
  double cuboid_approach_step = M_PI / 6;
  int cylinder_axial_angles = 8;  // closing directions in [0, pi) for grasps along the axis
  int cylinder_side_angles = 8;   // approach directions around the axis for side grasps
  // Cylinder grasps across the diameter with the approach tilted from the axis by these angles
  // (rad), towards either side, for each axial closing direction. A can standing against a
  // wall has no straight-down grasp: the wrist (link 7, 9 cm across) meets the wall above it;
  // tilted away from the wall it does not. Empty: axial and side grasps only (before
  // 2026-12-24). 45 deg besides 30: two more suite tasks solved by no-pc, none lost
  // (docs/planning.md).
  std::vector<double> cylinder_tilts{M_PI / 6, M_PI / 4};
  double tilted_tip_past_centre =
      0.005;  // m: tilted grasps' fingertips at least this past the centre
  // Offsets of the grasp centre along the free axis, as fractions of the free half-length that
  // the pads can use (0 = centred).
  std::vector<double> lateral_offsets{0.0};
  double pad_width = 0.02;  // m, finger pad extent along the TCP x axis (sim/panda.h)

  // Every field: engine/skills caches grasps per primitive and options.
  friend bool operator==(const GraspOptions&, const GraspOptions&) = default;
};

// Every antipodal grasp of `primitive` that fits the hand, both rolls (closing axis +/-) of
// each. Deterministic order: cuboid closing axes x, y, z, approach angles from the first other
// axis's - direction; cylinder axial then side grasps; offsets; rolls. Throws InputError when
// the options are inconsistent.
std::vector<Grasp> antipodal_grasps(const Primitive& primitive, const GraspOptions& options = {});

// The grasp with this approach and closing axis (object frame, need not be unit; must be
// orthogonal), `depth` past the first surface and `offset` (m) along the free axis. Fails
// (returns false, `why` says why) when the pads would not be antipodal on the primitive or the
// width does not fit.
bool make_grasp(const Primitive& primitive, const Eigen::Vector3d& approach,
                const Eigen::Vector3d& closing, double depth, double offset,
                const GraspOptions& options, Grasp* grasp, std::string* why);

}  // namespace shelfplan
