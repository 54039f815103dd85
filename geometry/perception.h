#pragma once
// Perception on a fused, labelled-free point cloud (the reference's appendix A): environment
// segmentation by an oriented box of the whole scene, the object as the largest cluster of the
// remaining points, cuboid and cylinder fits (normal clusters / rotated-OBB test, refined by
// Ceres), the better fit as the object, snapped to the shelf planes it rests on or touches,
// and the environment planes for the HFVC contacts.
#include <string>
#include <vector>

#include "geometry/depth_camera.h"
#include "geometry/environment_segmentation.h"
#include "geometry/primitive_fit.h"

namespace shelfplan {

struct PerceptionOptions {
  EnvironmentOptions environment;
  FitOptions fit;
  double object_voxel = 0.003;      // m, voxel averaging of the object points
  size_t max_normal_points = 800;   // object points given to the normal estimation and scoring
  unsigned normal_neighbours = 12;  // k of the normal estimation
  NormalMethod normal_method = NormalMethod::kPca;
  double cluster_distance = 0.012;  // m, Euclidean clustering of object candidates
  int min_object_points = 30;
  // A face (cuboid) or cap / side (cylinder) within this distance of a shelf plane and
  // parallel to it within snap_max_angle_deg is moved onto the plane: the points nearest
  // to a plane are labelled environment, so the fit stops short of it.
  // Objects rest on the floor, so the floor is always snapped to; walls only on request (an
  // object 5 mm from a wall looks the same as one touching it whose last 4 mm were labelled
  // wall, and snapping would move the first one by 5 mm).
  double snap_distance = 0.008;
  bool snap_walls = false;
  double snap_max_angle_deg = 10;
  // The cylinder is chosen when its trimmed RMS is below this factor times the cuboid's.
  double cylinder_preference = 1.0;
  bool allow_cuboid = true, allow_cylinder = true;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

enum class PerceptionStatus { kOk, kNoEnvironment, kNoObject, kFitFailed };
const char* to_string(PerceptionStatus s);

struct PerceptionResult {
  PerceptionStatus status = PerceptionStatus::kOk;
  std::string message;
  // The chosen primitive and its pose (object frame canonical: see canonicalise_fit).
  Primitive primitive;
  Pose pose = Pose::Identity();
  PrimitiveFit cuboid, cylinder;  // both fits, for inspection
  std::vector<EnvironmentPlane> planes;
  OrientedBox scene_box;
  std::vector<SegmentLabel> labels;  // per input point: shelf part, object, clutter
  int object_points = 0;             // after clustering, before voxel averaging
  double noise_sigma = 0;            // m, depth noise measured on the shelf planes
  double segment_time_s = 0, fit_time_s = 0, total_time_s = 0;  // wall clock
  double segment_cpu_s = 0, fit_cpu_s = 0;                      // this thread's CPU time
};

PerceptionResult perceive(const LabelledCloud& cloud, const PerceptionOptions& options = {});

// The shelf planes found, as HFVC environment contacts use them (normals into free space).
std::vector<Plane> environment_planes(const PerceptionResult& result);

}  // namespace shelfplan
