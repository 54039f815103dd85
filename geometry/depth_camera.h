#pragma once
// Virtual pinhole depth cameras: rendering depth images of a RaycastScene with a noise model,
// deprojection and fusion of several views into one labelled point cloud.
#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/raycast_scene.h"
#include "geometry/segment_label.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct CameraIntrinsics {
  int width = 320, height = 240;
  double fx = 260, fy = 260;      // focal lengths (pixels)
  double cx = 159.5, cy = 119.5;  // principal point (pixels, pixel centres at integers)
  static CameraIntrinsics from_fov(int width, int height, double horizontal_fov_rad);
};

// Optical frame: z forward along the viewing axis, x right and y down in the image.
struct Camera {
  std::string name = "camera";
  CameraIntrinsics intrinsics;
  Pose pose = Pose::Identity();             // camera (optical frame) to world
  double min_depth = 0.1, max_depth = 3.0;  // m, no return outside
  Eigen::Vector3d center() const { return pose.translation(); }
  // Unnormalised ray direction in the world frame whose z component in the camera frame is 1,
  // so the ray parameter equals the depth.
  Eigen::Vector3d pixel_ray(double u, double v) const;
  // pixel_ray of every pixel, row-major (index v * width + u), as RaycastScene::cast_bundle takes.
  std::vector<Eigen::Vector3f> pixel_rays() const;
};

// A camera at `eye` looking at `target`, with image "up" as close to world +z as possible.
Camera look_at(const std::string& name, const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
               const CameraIntrinsics& intrinsics = {});

// Three cameras in front of the open side (one centred and slightly above the shelf, one at
// each side) whose views together cover the floor, the walls and the object.
std::vector<Camera> default_cameras(const Shelf& shelf, const CameraIntrinsics& intrinsics = {});

// The largest depth-noise sigma the command line accepts (m): far beyond any real sensor, and
// perception has long stopped finding planes by then.
constexpr double kMaxDepthNoiseSigma = 0.1;

struct DepthNoise {
  bool enabled = true;
  double sigma = 0.001;          // m, Gaussian noise on the depth
  double sigma_quadratic = 0.0;  // m per m^2: sigma(z) = sigma + sigma_quadratic * z^2
  // Dropout at grazing incidence: no return with a probability that grows linearly from 0 at
  // `dropout_start_deg` to 1 at `dropout_end_deg` (angle between ray and surface normal).
  double dropout_start_deg = 75.0;
  double dropout_end_deg = 88.0;
  static DepthNoise none() {
    DepthNoise n;
    n.enabled = false;
    return n;
  }
};

struct DepthImage {
  Camera camera;
  std::vector<float> depth;    // row-major, metres; 0 = no return
  std::vector<uint8_t> label;  // ground-truth SegmentLabel of each pixel (kNone = no return)
  int width() const { return camera.intrinsics.width; }
  int height() const { return camera.intrinsics.height; }
  float at(int u, int v) const { return depth[static_cast<size_t>(v) * width() + u]; }
};

DepthImage render_depth(const RaycastScene& scene, const Camera& camera, const DepthNoise& noise,
                        std::mt19937_64& rng);

// The points of several views in the world frame, with ground-truth labels and the camera
// that saw each point (its centre gives the viewing ray).
struct LabelledCloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<SegmentLabel> truth;
  std::vector<int> camera_index;
  std::vector<Eigen::Vector3d> camera_centers;
  size_t size() const { return points.size(); }
};

// Deprojects every valid pixel of every image (stride: every stride-th pixel per row and
// column) into one cloud.
LabelledCloud fuse_depth_images(const std::vector<DepthImage>& images, int stride = 1);

// Per-pixel rasters of per-point labels of a cloud made by fuse_depth_images(images, 1) (the
// same pixel order), e.g. perception's segmentation; pixels without a point are kNone.
std::vector<std::vector<uint8_t>> cloud_labels_to_images(const std::vector<DepthImage>& images,
                                                         const std::vector<SegmentLabel>& labels);

}  // namespace shelfplan
