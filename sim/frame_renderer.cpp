#include "sim/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/collision.h"
#include "geometry/primitive_outline.h"
#include "geometry/raycast_scene.h"

namespace shelfplan {
namespace {

constexpr uint8_t kBackground[3] = {28, 30, 38};
constexpr uint8_t kSubgoal[3] = {60, 230, 90};
constexpr uint8_t kForce[3] = {255, 235, 40};

// The robot's collision shapes at configuration q, as ray-casting solids.
std::vector<CollisionSolid> robot_solids(const RobotModel& model, const Pose& base,
                                         const Eigen::VectorXd& q) {
  const std::vector<Pose> links = model.forward_kinematics(base, q);
  std::vector<CollisionSolid> out;
  for (int i = 0; i < model.num_links(); ++i) {
    const RobotLink& l = model.link(i);
    for (const CollisionShape& c : l.collisions) {
      const Pose T = links[static_cast<size_t>(i)] * c.origin;
      switch (c.type) {
        case CollisionShape::Type::kBox:
          out.push_back(CollisionSolid::box(l.name, T, c.size));
          break;
        case CollisionShape::Type::kCylinder:
          out.push_back(CollisionSolid::cylinder(l.name, T, c.size.x(), c.size.z()));
          break;
        case CollisionShape::Type::kSphere:  // a capsule without a segment
          out.push_back(CollisionSolid::capsule(l.name, T, c.size.x(), 0.0));
          break;
      }
    }
  }
  return out;
}

struct Canvas {
  int width, height, x0;  // x0: this view's column offset in the frame
  std::vector<uint8_t>* rgb;
  int frame_width;
  void put(int u, int v, const uint8_t c[3]) const {
    if (u < 0 || v < 0 || u >= width || v >= height) return;
    uint8_t* p = rgb->data() + 3 * (static_cast<size_t>(v) * frame_width + x0 + u);
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  // A 2-pixel-wide line (Bresenham, doubled downwards and rightwards).
  void line(Eigen::Vector2d a, Eigen::Vector2d b, const uint8_t c[3]) const {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len)));
    if (n > 4 * (width + height)) return;  // a projection blown up near the camera plane
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
      put(u, v, c), put(u + 1, v, c), put(u, v + 1, c);
    }
  }
};

// Pixel coordinates of a world point; false behind the camera.
bool project(const Camera& cam, const Eigen::Vector3d& p_w, Eigen::Vector2d* uv) {
  const Eigen::Vector3d p = cam.pose.inverse() * p_w;
  if (p.z() < 0.02) return false;
  *uv << cam.intrinsics.fx * p.x() / p.z() + cam.intrinsics.cx,
      cam.intrinsics.fy * p.y() / p.z() + cam.intrinsics.cy;
  return true;
}

void draw_segment(const Canvas& cv, const Camera& cam, const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b, const uint8_t c[3]) {
  Eigen::Vector2d ua, ub;
  if (project(cam, a, &ua) && project(cam, b, &ub)) cv.line(ua, ub, c);
}

// Outline of the primitive at `pose` (geometry/primitive_outline.h).
void draw_outline(const Canvas& cv, const Camera& cam, const Primitive& prim, const Pose& pose) {
  for (const auto& [from, to] : primitive_outline(prim, pose))
    draw_segment(cv, cam, from, to, kSubgoal);
}

void shade_view(const RaycastScene& scene, const Camera& cam, const Canvas& cv,
                int64_t* foreground) {
  const int w = cv.width, h = cv.height;
  const std::vector<Eigen::Vector3f> dirs = cam.pixel_rays();
  std::vector<float> t;
  std::vector<uint8_t> labels;
  std::vector<Eigen::Vector3f> normals;
  scene.cast_bundle(cam.center(), dirs, static_cast<float>(cam.min_depth),
                    static_cast<float>(cam.max_depth), &t, &labels, &normals);
  // A headlight (so every visible face is lit) plus a key light from above the front.
  const Eigen::Vector3f key = Eigen::Vector3f(-0.4f, -0.3f, 1.0f).normalized();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t k = static_cast<size_t>(v) * w + u;
      const auto label = static_cast<SegmentLabel>(labels[k]);
      if (label == SegmentLabel::kNone || t[k] <= 0) {
        cv.put(u, v, kBackground);
        continue;
      }
      uint8_t base[3];
      label_color(label, base);
      if (label == SegmentLabel::kRobot) base[0] = base[1] = base[2] = 200;
      const Eigen::Vector3f d = dirs[k].normalized();
      const float head = std::abs(normals[k].dot(d));
      const float light = 0.25f + 0.5f * head + 0.25f * std::max(0.0f, normals[k].dot(key));
      uint8_t c[3];
      for (int i = 0; i < 3; ++i)
        c[i] = static_cast<uint8_t>(std::clamp(light * static_cast<float>(base[i]), 0.0f, 255.0f));
      cv.put(u, v, c);
      ++*foreground;
    }
  }
}

}  // namespace

std::vector<Camera> default_frame_cameras(const Shelf& shelf, const Eigen::Vector3d& target,
                                          int width, int height) {
  const CameraIntrinsics in = CameraIntrinsics::from_fov(width, height, 50.0 * M_PI / 180);
  const double front = -shelf.depth() / 2;
  // Eyes 0.35 m in front of the opening and 70 % of the way up: the rays to the floor pass
  // under the top slab's front edge.
  const double z = 0.7 * shelf.height();
  const double y = 0.35 * shelf.width();
  const Eigen::Vector3d aim(target.x(), target.y(), std::max(0.0, target.z()));
  return {look_at("right", Eigen::Vector3d(front - 0.35, -y, z), aim, in),
          look_at("left", Eigen::Vector3d(front - 0.35, y, z), aim, in)};
}

FrameImage render_frame(const WorldSpec& spec, const RobotModel& model, const LogRow& row,
                        const Pose* subgoal, const std::vector<Camera>& cameras,
                        const FrameOptions& options) {
  FrameImage img;
  if (cameras.empty()) return img;
  const int w = cameras.front().intrinsics.width, h = cameras.front().intrinsics.height;
  img.width = w * static_cast<int>(cameras.size());
  img.height = h;
  img.rgb.assign(static_cast<size_t>(img.width) * h * 3, 0);
  const RaycastScene scene = make_shelf_scene(spec.shelf, &spec.object.primitive, &row.object,
                                              robot_solids(model, spec.robot_base, row.q));
  // The F/T reading is the wrench on the hand, in the TCP frame.
  const Eigen::Vector3d force = row.tcp.linear() * row.ft.head<3>();
  for (size_t i = 0; i < cameras.size(); ++i) {
    const Camera& cam = cameras[i];
    if (cam.intrinsics.width != w || cam.intrinsics.height != h) continue;
    const Canvas cv{w, h, static_cast<int>(i) * w, &img.rgb, img.width};
    shade_view(scene, cam, cv, &img.foreground_pixels);
    if (subgoal) draw_outline(cv, cam, spec.object.primitive, *subgoal);
    const Eigen::Vector3d p = row.tcp.translation();
    draw_segment(cv, cam, p, p + options.force_scale * force, kForce);
    // Force magnitude bar with a tick every newton.
    const double fn = force.norm();
    const int len = std::min(w - 8, static_cast<int>(options.force_bar_pixels_per_newton * fn));
    for (int u = 4; u < 4 + len; ++u)
      for (int v = h - 8; v < h - 4; ++v) cv.put(u, v, kForce);
    for (int n = 1; n * options.force_bar_pixels_per_newton < w - 8; ++n)
      for (int v = h - 10; v < h - 2; ++v)
        cv.put(4 + static_cast<int>(n * options.force_bar_pixels_per_newton), v, kBackground);
  }
  return img;
}

LogRow log_row_of(const World& w, const std::string& phase) {
  LogRow r;
  r.t = w.time();
  r.phase = phase;
  r.object = w.object_pose();
  r.tcp = w.tcp_pose();
  r.target = r.tcp;
  r.ft = w.ft_filtered();
  r.q = w.q();
  r.tau = Eigen::VectorXd::Zero(w.num_dofs());
  r.hand_object_force = w.contacts().hand_object_force;
  r.robot_shelf_force = w.contacts().robot_shelf_force;
  return r;
}

FrameWriteResult write_execution_frames(const WorldSpec& spec, const RobotModel& model,
                                        const ExecutionLog& log, const Pose* subgoal,
                                        const std::string& directory, const FrameOptions& options) {
  FrameWriteResult r;
  if (log.rows.empty()) {
    r.status = {false, "the execution log is empty (no log rows to render)"};
    return r;
  }
  const std::vector<Camera> cameras =
      options.cameras.empty() ? default_frame_cameras(spec.shelf, spec.object_pose.translation(),
                                                      options.width, options.height)
                              : options.cameras;
  double next = log.rows.front().t;
  for (size_t k = 0; k < log.rows.size(); ++k) {
    const LogRow& row = log.rows[k];
    // The last row is always drawn: it shows the reached pose.
    if (row.t + 1e-9 < next && k + 1 < log.rows.size()) continue;
    next = row.t + options.period_s;
    const FrameImage img = render_frame(spec, model, row, subgoal, cameras, options);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", r.files.size());
    const std::string path = directory + "/" + name;
    r.status = write_rgb_png(path, img.width, img.height, img.rgb);
    if (!r.status.ok) return r;
    r.files.push_back(path);
  }
  return r;
}

}  // namespace shelfplan
