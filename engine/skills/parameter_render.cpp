#include "engine/skills/parameter_render.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/primitive_outline.h"
#include "geometry/raycast_scene.h"
#include "sim/frame_renderer.h"
#include "sim/panda.h"

namespace shelfplan {
namespace {

using Rgb = std::array<uint8_t, 3>;
constexpr Rgb kKept{60, 230, 90}, kToppled{60, 210, 230}, kCollides{235, 60, 50},
    kUnreachable{245, 160, 40}, kPlacement{90, 140, 255}, kObject{240, 240, 240};

struct Overlay {
  FrameImage* img;
  const std::vector<Camera>* cameras;
  int view_width;

  void put(int view, int u, int v, const Rgb& c) const {
    if (u < 0 || v < 0 || u >= view_width || v >= img->height) return;
    uint8_t* p =
        img->rgb.data() + 3 * (static_cast<size_t>(v) * img->width + view * view_width + u);
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  bool project(int view, const Eigen::Vector3d& w, Eigen::Vector2d* uv) const {
    const Camera& cam = (*cameras)[static_cast<size_t>(view)];
    const Eigen::Vector3d p = cam.pose.inverse() * w;
    if (p.z() < 0.02) return false;
    *uv << cam.intrinsics.fx * p.x() / p.z() + cam.intrinsics.cx,
        cam.intrinsics.fy * p.y() / p.z() + cam.intrinsics.cy;
    return true;
  }
  void segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgb& c) const {
    for (int view = 0; view < static_cast<int>(cameras->size()); ++view) {
      Eigen::Vector2d ua, ub;
      if (!project(view, a, &ua) || !project(view, b, &ub)) continue;
      const int n = std::max(1, static_cast<int>(std::ceil((ub - ua).norm())));
      if (n > 4 * (view_width + img->height)) continue;
      for (int k = 0; k <= n; ++k) {
        const Eigen::Vector2d p = ua + (ub - ua) * (static_cast<double>(k) / n);
        const int u = static_cast<int>(std::lround(p.x())),
                  v = static_cast<int>(std::lround(p.y()));
        put(view, u, v, c), put(view, u + 1, v, c), put(view, u, v + 1, c);
      }
    }
  }
  // A filled disc where the point is visible from the view's camera, a ring where the scene
  // hides it (e.g. points on the far side of the object).
  void dot(const Eigen::Vector3d& w, int radius, const Rgb& c, const RaycastScene* scene) const {
    for (int view = 0; view < static_cast<int>(cameras->size()); ++view) {
      Eigen::Vector2d uv;
      if (!project(view, w, &uv)) continue;
      bool visible = true;
      if (scene) {
        const Eigen::Vector3d eye = (*cameras)[static_cast<size_t>(view)].center();
        const Eigen::Vector3d d = w - eye;
        const RayHit hit = scene->cast(eye, d, 0, 1);
        visible = !hit.hit || hit.t > 1 - 0.002 / d.norm();
      }
      const int u0 = static_cast<int>(std::lround(uv.x())),
                v0 = static_cast<int>(std::lround(uv.y()));
      for (int dv = -radius; dv <= radius; ++dv)
        for (int du = -radius; du <= radius; ++du) {
          const int r2 = du * du + dv * dv;
          if (r2 <= radius * radius && (visible || r2 >= (radius - 1) * (radius - 1)))
            put(view, u0 + du, v0 + dv, c);
        }
    }
  }
  void outline(const Primitive& prim, const Pose& pose, const Rgb& c) const {
    for (const auto& [from, to] : primitive_outline(prim, pose)) segment(from, to, c);
  }
};

// The arm leaning back behind the cameras, so that it hides nothing in the shelf.
Eigen::VectorXd stowed_posture() {
  Eigen::VectorXd q = panda_ready_posture();
  q.head(panda::kArmDofs) << 0.0, -1.7, 0.0, -0.2, 0.0, 1.6, 0.785;
  return q;
}

// Two close views of the object through the open front, from the right and the left, above
// it and under the top slab, for the contact points.
std::vector<Camera> close_cameras(const SkillContext& ctx, int width, int height) {
  const CameraIntrinsics in = CameraIntrinsics::from_fov(width, height, 45.0 * M_PI / 180);
  const Eigen::Vector3d c = ctx.object_pose.translation();
  const double reach = 2.5 * ctx.primitive.size.maxCoeff() + 0.12;
  const double x = std::max(c.x() - reach, -ctx.shelf.depth() / 2 - 0.3);
  const double z = std::min(c.z() + 0.6 * reach, ctx.shelf.height() - 0.02);
  const double side = ctx.shelf.width() / 2 - 0.02;
  std::vector<Camera> out;
  for (const double dy : {-0.6 * reach, 0.6 * reach}) {
    const Eigen::Vector3d eye(x, std::clamp(c.y() + dy, -side, side), z);
    out.push_back(look_at(dy < 0 ? "right" : "left", eye, c, in));
  }
  return out;
}

}  // namespace

ParameterImages write_parameter_images(const SkillContext& ctx, const ParameterSet& set,
                                       const std::string& dir, const ParameterImageOptions& o) {
  ParameterImages out;
  const RobotModel& model = ctx.robot ? *ctx.robot : panda_model();
  WorldSpec spec;
  spec.shelf = ctx.shelf;
  spec.object.primitive = ctx.primitive;
  spec.object_pose = ctx.object_pose;
  spec.robot_base = ctx.robot_base;
  LogRow row;
  row.q = stowed_posture();
  row.object = ctx.object_pose;
  row.tcp = model.link_pose(ctx.robot_base, row.q, model.link_index(panda::kTcpLink));
  FrameOptions frame;
  const std::vector<Camera> cameras =
      default_frame_cameras(ctx.shelf, ctx.object_pose.translation(), o.width, o.height);
  const FrameImage base = render_frame(spec, model, row, nullptr, cameras, frame);

  auto write = [&](const std::string& name, FrameImage img) {
    const std::string path = dir + "/" + name;
    out.status = write_rgb_png(path, img.width, img.height, img.rgb);
    if (out.status.ok) out.files.push_back(path);
    return out.status.ok;
  };
  const bool hfvc = set.hfvc_subgoal_candidates > 0 || !set.contacts.empty();
  if (hfvc) {
    const std::vector<Camera> close = close_cameras(ctx, o.width, o.height);
    FrameImage img = render_frame(spec, model, row, nullptr, close, frame);
    const Overlay near{&img, &close, o.width};
    const RaycastScene scene = make_shelf_scene(ctx.shelf, &ctx.primitive, &ctx.object_pose);
    near.outline(ctx.primitive, ctx.object_pose, kObject);
    for (const CheckedContact& c : set.contacts) {
      const Rgb& col = c.kept                                          ? kKept
                       : c.reason == FilterReason::kPrecontactCollides ? kCollides
                                                                       : kUnreachable;
      near.segment(c.point, c.point + o.normal_length * c.normal, col);
      near.dot(c.point, 4, col, &scene);
    }
    if (!write("hfvc_contacts.png", img)) return out;
    img = base;
    const Overlay ov{&img, &cameras, o.width};
    for (const RejectedPose& r : set.rejected_poses)
      if (r.kind == SkillKind::kHfvc) ov.outline(ctx.primitive, r.pose, kCollides);
    for (const SubgoalPose& s : set.subgoals)
      if (s.kind == SkillKind::kHfvc)
        ov.outline(ctx.primitive, s.pose, s.changes_stable_pose ? kToppled : kKept);
    if (!write("hfvc_subgoals.png", img)) return out;
  }
  if (set.placement_candidates > 0) {
    FrameImage img = base;
    const Overlay ov{&img, &cameras, o.width};
    for (const RejectedPose& r : set.rejected_poses)
      if (r.kind == SkillKind::kPickPlace) ov.outline(ctx.primitive, r.pose, kCollides);
    for (const SubgoalPose& s : set.subgoals)
      if (s.kind == SkillKind::kPickPlace) ov.outline(ctx.primitive, s.pose, kPlacement);
    if (!write("pick_place.png", img)) return out;
  }
  return out;
}

}  // namespace shelfplan
