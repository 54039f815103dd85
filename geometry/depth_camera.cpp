#include "geometry/depth_camera.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {

CameraIntrinsics CameraIntrinsics::from_fov(int width, int height, double hfov) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Eigen::Vector3d Camera::pixel_ray(double u, double v) const {
  const Eigen::Vector3d d((u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy,
                          1.0);
  return pose.linear() * d;
}

Camera look_at(const std::string& name, const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
               const CameraIntrinsics& intrinsics) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());  // image right
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitY().cross(z);
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Camera c;
  c.name = name;
  c.intrinsics = intrinsics;
  c.pose = Pose::Identity();
  c.pose.linear().col(0) = x;
  c.pose.linear().col(1) = y;
  c.pose.linear().col(2) = z;
  c.pose.translation() = eye;
  return c;
}

std::vector<Camera> default_cameras(const Shelf& shelf, const CameraIntrinsics& intrinsics) {
  const double D = shelf.depth(), W = shelf.width(), H = shelf.height();
  // In front of the open side (x = -D/2), inside the width so that no camera sees the outer
  // faces of the side walls, below the top slab so that the top wall's underside is seen.
  const double front = -D / 2 - 0.45;
  const double eye_z = 0.85 * H;
  std::vector<Camera> cams;
  cams.push_back(
      look_at("center", {front - 0.05, 0, eye_z + 0.05}, {0.05 * D, 0, 0.1 * H}, intrinsics));
  cams.push_back(
      look_at("left", {front + 0.05, 0.4 * W, eye_z}, {0.1 * D, -0.15 * W, 0.15 * H}, intrinsics));
  cams.push_back(
      look_at("right", {front + 0.05, -0.4 * W, eye_z}, {0.1 * D, 0.15 * W, 0.15 * H}, intrinsics));
  return cams;
}

std::vector<Eigen::Vector3f> Camera::pixel_rays() const {
  const int w = intrinsics.width, h = intrinsics.height;
  std::vector<Eigen::Vector3f> dirs(static_cast<size_t>(w) * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      dirs[static_cast<size_t>(v) * w + u] = pixel_ray(u, v).cast<float>();
  return dirs;
}

DepthImage render_depth(const RaycastScene& scene, const Camera& camera, const DepthNoise& noise,
                        std::mt19937_64& rng) {
  const std::vector<Eigen::Vector3f> dirs = camera.pixel_rays();
  std::vector<float> t;
  std::vector<uint8_t> labels;
  std::vector<Eigen::Vector3f> normals;
  // Cast to max_depth along the axis; rays off-axis are longer in t only through the
  // direction's length, and t is the depth.
  scene.cast_bundle(camera.center(), dirs, static_cast<float>(camera.min_depth),
                    static_cast<float>(camera.max_depth), &t, &labels, &normals);
  DepthImage img;
  img.camera = camera;
  img.depth = std::move(t);
  img.label = std::move(labels);
  if (!noise.enabled) return img;
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double c0 = std::cos(noise.dropout_start_deg * M_PI / 180);
  const double a0 = noise.dropout_start_deg * M_PI / 180, a1 = noise.dropout_end_deg * M_PI / 180;
  for (size_t k = 0; k < img.depth.size(); ++k) {
    if (img.depth[k] <= 0) continue;
    const Eigen::Vector3f d = dirs[k].normalized();
    const double cos_inc = std::abs(static_cast<double>(d.dot(normals[k])));
    if (cos_inc < c0) {
      const double angle = std::acos(std::min(1.0, cos_inc));
      const double p = std::clamp((angle - a0) / std::max(a1 - a0, 1e-9), 0.0, 1.0);
      if (uni(rng) < p) {
        img.depth[k] = 0;
        img.label[k] = static_cast<uint8_t>(SegmentLabel::kNone);
        continue;
      }
    }
    const double z = img.depth[k];
    const double s = noise.sigma + noise.sigma_quadratic * z * z;
    const double zn = z + s * gauss(rng);
    if (!(zn >= camera.min_depth && zn <= camera.max_depth)) {  // also drops NaN
      img.depth[k] = 0;
      img.label[k] = static_cast<uint8_t>(SegmentLabel::kNone);
    } else {
      img.depth[k] = static_cast<float>(zn);
    }
  }
  return img;
}

LabelledCloud fuse_depth_images(const std::vector<DepthImage>& images, int stride) {
  LabelledCloud cloud;
  stride = std::max(1, stride);
  size_t total = 0;
  for (const auto& img : images)
    for (float z : img.depth) total += z > 0;  // false for NaN, as below
  cloud.points.reserve(total);
  cloud.truth.reserve(total);
  cloud.camera_index.reserve(total);
  for (size_t ci = 0; ci < images.size(); ++ci) {
    const DepthImage& img = images[ci];
    const Camera& cam = img.camera;
    const CameraIntrinsics& k = cam.intrinsics;
    const Eigen::Matrix3d R = cam.pose.linear();
    const Eigen::Vector3d c = cam.center();
    cloud.camera_centers.push_back(c);
    for (int v = 0; v < img.height(); v += stride) {
      // Ray of pixel (u, v) = R * ((u - cx)/fx, (v - cy)/fy, 1), linear in u along a row.
      const Eigen::Vector3d row = R.col(1) * ((v - k.cy) / k.fy) + R.col(2);
      const Eigen::Vector3d du = R.col(0) / k.fx;
      const float* depth = img.depth.data() + static_cast<size_t>(v) * img.width();
      const uint8_t* label = img.label.data() + static_cast<size_t>(v) * img.width();
      for (int u = 0; u < img.width(); u += stride) {
        const double z = depth[u];
        if (!(z > 0)) continue;  // no return (0) or not a number: not a point
        cloud.points.push_back(c + z * (row + (u - k.cx) * du));
        cloud.truth.push_back(static_cast<SegmentLabel>(label[u]));
        cloud.camera_index.push_back(static_cast<int>(ci));
      }
    }
  }
  return cloud;
}

std::vector<std::vector<uint8_t>> cloud_labels_to_images(const std::vector<DepthImage>& images,
                                                         const std::vector<SegmentLabel>& labels) {
  std::vector<std::vector<uint8_t>> out;
  size_t k = 0;
  for (const auto& img : images) {
    out.emplace_back(img.depth.size(), static_cast<uint8_t>(SegmentLabel::kNone));
    for (size_t i = 0; i < img.depth.size(); ++i)
      if (img.depth[i] > 0 && k < labels.size()) out.back()[i] = static_cast<uint8_t>(labels[k++]);
  }
  return out;
}

}  // namespace shelfplan
