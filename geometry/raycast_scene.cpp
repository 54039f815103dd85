#include "geometry/raycast_scene.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <stdexcept>

namespace shelfplan {

namespace {

// One device per process: creating an Embree device costs milliseconds. "threads=1" keeps
// BVH builds on the calling core (the machine is shared; scenes are tiny).
RTCDevice shared_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (!d) throw std::runtime_error("Embree: rtcNewDevice failed");
    return d;
  }();
  return device;
}

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside
  int add_vertex(const Eigen::Vector3d& v) {
    vertices.push_back(v.cast<float>());
    return static_cast<int>(vertices.size()) - 1;
  }
  void quad(int a, int b, int c, int d) {
    triangles.emplace_back(a, b, c);
    triangles.emplace_back(a, c, d);
  }
};

Mesh box_mesh(const Pose& pose, const Eigen::Vector3d& size) {
  Mesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    m.add_vertex(pose * Eigen::Vector3d((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                                        (i & 4 ? 1 : -1) * h.z()));
  // Vertex index bits: x = 1, y = 2, z = 4.
  m.quad(0, 2, 3, 1);  // z-
  m.quad(4, 5, 7, 6);  // z+
  m.quad(0, 1, 5, 4);  // y-
  m.quad(2, 6, 7, 3);  // y+
  m.quad(0, 4, 6, 2);  // x-
  m.quad(1, 3, 7, 5);  // x+
  return m;
}

Mesh cylinder_mesh(const Pose& pose, double r, double height, int n) {
  Mesh m;
  const double hz = 0.5 * height;
  const int bottom_c = m.add_vertex(pose * Eigen::Vector3d(0, 0, -hz));
  const int top_c = m.add_vertex(pose * Eigen::Vector3d(0, 0, hz));
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    m.add_vertex(pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -hz));
    m.add_vertex(pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), hz));
  }
  for (int k = 0; k < n; ++k) {
    const int b0 = 2 + 2 * k, t0 = b0 + 1, b1 = 2 + 2 * ((k + 1) % n), t1 = b1 + 1;
    m.quad(b0, b1, t1, t0);
    m.triangles.emplace_back(bottom_c, b1, b0);
    m.triangles.emplace_back(top_c, t0, t1);
  }
  return m;
}

Mesh capsule_mesh(const Pose& pose, double r, double length, int n) {
  // Latitude rings of two hemispheres, the upper shifted by +length/2 and the lower by
  // -length/2; consecutive rings are joined by quads (the equator pair forms the cylinder).
  Mesh m;
  const int half_rings = std::max(2, n / 4);
  std::vector<std::vector<int>> rings;
  for (int hemi = 0; hemi < 2; ++hemi) {
    for (int i = 0; i <= half_rings; ++i) {
      // Lower hemisphere from the south pole up, upper from the equator up.
      const double lat =
          hemi == 0 ? -M_PI / 2 + M_PI / 2 * i / half_rings : M_PI / 2 * i / half_rings;
      const double z = r * std::sin(lat) + (hemi == 0 ? -0.5 : 0.5) * length;
      const double rr = r * std::cos(lat);
      std::vector<int> ring;
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        ring.push_back(m.add_vertex(pose * Eigen::Vector3d(rr * std::cos(a), rr * std::sin(a), z)));
      }
      rings.push_back(ring);
    }
  }
  for (size_t i = 0; i + 1 < rings.size(); ++i)
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      m.quad(rings[i][k], rings[i][k1], rings[i + 1][k1], rings[i + 1][k]);
    }
  return m;
}

}  // namespace

struct RaycastScene::Impl {
  RaycastOptions options;
  RTCScene scene = nullptr;
  std::vector<SegmentLabel> labels;  // by geometry id
  bool committed = false;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }

  void add(const Mesh& m, SegmentLabel label) {
    if (committed) throw std::logic_error("RaycastScene: add after commit");
    RTCGeometry g = rtcNewGeometry(shared_device(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    for (size_t i = 0; i < m.vertices.size(); ++i)
      for (int c = 0; c < 3; ++c) v[3 * i + c] = m.vertices[i][c];
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
    for (size_t i = 0; i < m.triangles.size(); ++i)
      for (int c = 0; c < 3; ++c) idx[3 * i + c] = static_cast<unsigned>(m.triangles[i][c]);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    if (labels.size() <= id) labels.resize(id + 1, SegmentLabel::kNone);
    labels[id] = label;
  }
};

RaycastScene::RaycastScene(const RaycastOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->scene = rtcNewScene(shared_device());
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_LOW);
}
RaycastScene::~RaycastScene() = default;
RaycastScene::RaycastScene(RaycastScene&&) noexcept = default;
RaycastScene& RaycastScene::operator=(RaycastScene&&) noexcept = default;

void RaycastScene::add_box(const Pose& pose, const Eigen::Vector3d& size, SegmentLabel label) {
  impl_->add(box_mesh(pose, size), label);
}
void RaycastScene::add_cylinder(const Pose& pose, double radius, double height,
                                SegmentLabel label) {
  impl_->add(cylinder_mesh(pose, radius, height, impl_->options.cylinder_segments), label);
}
void RaycastScene::add_capsule(const Pose& pose, double radius, double segment_length,
                               SegmentLabel label) {
  impl_->add(capsule_mesh(pose, radius, segment_length, impl_->options.capsule_segments), label);
}
void RaycastScene::add_shape(const CollisionSolid& s, SegmentLabel label) {
  switch (s.kind) {
    case ShapeKind::kBox:
      add_box(s.pose, s.size, label);
      break;
    case ShapeKind::kCylinder:
      add_cylinder(s.pose, 0.5 * s.size.x(), s.size.z(), label);
      break;
    case ShapeKind::kCapsule:
      add_capsule(s.pose, 0.5 * s.size.x(), s.size.z(), label);
      break;
  }
}

void RaycastScene::commit() {
  rtcCommitScene(impl_->scene);
  impl_->committed = true;
}

RayHit RaycastScene::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min,
                          double t_max) const {
  if (!impl_->committed) throw std::logic_error("RaycastScene: cast before commit");
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(o.x());
  rh.ray.org_y = static_cast<float>(o.y());
  rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(d.x());
  rh.ray.dir_y = static_cast<float>(d.y());
  rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = static_cast<float>(t_min);
  rh.ray.tfar = static_cast<float>(std::min(t_max, 1e30));
  rh.ray.mask = ~0u;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.t = rh.ray.tfar;
  out.point = o + out.t * d;
  out.normal = Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
  if (out.normal.dot(d) > 0) out.normal = -out.normal;
  out.label = impl_->labels[rh.hit.geomID];
  return out;
}

void RaycastScene::cast_bundle(const Eigen::Vector3d& o, const std::vector<Eigen::Vector3f>& dirs,
                               float t_min, float t_max, std::vector<float>* t,
                               std::vector<uint8_t>* labels,
                               std::vector<Eigen::Vector3f>* normals) const {
  if (!impl_->committed) throw std::logic_error("RaycastScene: cast before commit");
  const size_t n = dirs.size();
  t->assign(n, 0.0f);
  labels->assign(n, static_cast<uint8_t>(SegmentLabel::kNone));
  normals->assign(n, Eigen::Vector3f::Zero());
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (size_t base = 0; base < n; base += 16) {
    for (int i = 0; i < 16; ++i) {
      const size_t k = base + i;
      valid[i] = k < n ? -1 : 0;
      const Eigen::Vector3f d = k < n ? dirs[k] : Eigen::Vector3f(0, 0, 1);
      rh.ray.org_x[i] = static_cast<float>(o.x());
      rh.ray.org_y[i] = static_cast<float>(o.y());
      rh.ray.org_z[i] = static_cast<float>(o.z());
      rh.ray.dir_x[i] = d.x();
      rh.ray.dir_y[i] = d.y();
      rh.ray.dir_z[i] = d.z();
      rh.ray.tnear[i] = t_min;
      rh.ray.tfar[i] = t_max;
      rh.ray.mask[i] = ~0u;
      rh.ray.flags[i] = 0;
      rh.ray.time[i] = 0;
      rh.ray.id[i] = static_cast<unsigned>(i);
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene, &ctx, &rh);
    for (int i = 0; i < 16; ++i) {
      const size_t k = base + i;
      if (k >= n || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
      (*t)[k] = rh.ray.tfar[i];
      (*labels)[k] = static_cast<uint8_t>(impl_->labels[rh.hit.geomID[i]]);
      Eigen::Vector3f ng(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
      ng.normalize();
      if (ng.dot(dirs[k]) > 0) ng = -ng;
      (*normals)[k] = ng;
    }
  }
}

RaycastScene make_shelf_scene(const Shelf& shelf, const Primitive* object, const Pose* object_pose,
                              const std::vector<CollisionSolid>& robot_shapes,
                              const RaycastOptions& options) {
  RaycastScene scene(options);
  for (const ShelfSlab& s : shelf.slabs()) {
    Pose p = Pose::Identity();
    p.translation() = s.center;
    scene.add_box(p, s.size, label_of_shelf_part(s.name));
  }
  if (object && object_pose)
    scene.add_shape(primitive_shape(*object, *object_pose), SegmentLabel::kObject);
  for (const auto& s : robot_shapes) scene.add_shape(s, SegmentLabel::kRobot);
  scene.commit();
  return scene;
}

}  // namespace shelfplan
