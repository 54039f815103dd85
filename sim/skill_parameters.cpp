#include "sim/skill_parameters.h"

#include <cmath>
#include <cstdio>

#include "geometry/scene_yaml.h"
#include "geometry/yaml_fields.h"

namespace shelfplan {
namespace {

// Why `point` with outward `normal` (object frame) is not a contact on the primitive's surface
// ("" when it is): the point within kSurfaceTolerance of the surface, the normal within
// kNormalTolerance of the outward normal of a face the point lies on (either face at an edge).
constexpr double kSurfaceTolerance = 0.002;             // m
constexpr double kNormalTolerance = 30.0 * M_PI / 180;  // rad

std::string contact_violation(const Primitive& prim, const Eigen::Vector3d& point,
                              const Eigen::Vector3d& normal) {
  const double cos_tol = std::cos(kNormalTolerance);
  std::vector<Eigen::Vector3d> faces;  // outward normals of the faces the point lies on
  double distance = 0;
  char buf[240];
  if (prim.type == PrimitiveType::kCuboid) {
    const Eigen::Vector3d h = prim.half_extents();
    const Eigen::Vector3d a = point.cwiseAbs();
    const Eigen::Vector3d out = (a - h).cwiseMax(0.0);
    distance = out.norm() > 0 ? out.norm() : (h - a).minCoeff();
    for (int i = 0; i < 3; ++i)
      if (std::abs(a[i] - h[i]) <= kSurfaceTolerance)
        faces.push_back(Eigen::Vector3d::Unit(i) * (point[i] < 0 ? -1.0 : 1.0));
  } else {
    const double r = point.head<2>().norm(), R = prim.radius(), H = 0.5 * prim.height();
    const double side =
        r > R || std::abs(point.z()) > H
            ? Eigen::Vector2d(std::max(r - R, 0.0), std::max(std::abs(point.z()) - H, 0.0)).norm()
            : std::min(R - r, H - std::abs(point.z()));
    distance = side;
    if (std::abs(r - R) <= kSurfaceTolerance && std::abs(point.z()) <= H + kSurfaceTolerance &&
        r > 0)
      faces.push_back(Eigen::Vector3d(point.x() / r, point.y() / r, 0));
    if (std::abs(std::abs(point.z()) - H) <= kSurfaceTolerance && r <= R + kSurfaceTolerance)
      faces.push_back(Eigen::Vector3d(0, 0, point.z() < 0 ? -1.0 : 1.0));
  }
  if (faces.empty()) {
    std::snprintf(buf, sizeof buf,
                  "[%.4f, %.4f, %.4f] is %.1f mm from the object's surface (at most %.0f mm)",
                  point.x(), point.y(), point.z(), 1000 * distance, 1000 * kSurfaceTolerance);
    return buf;
  }
  for (const Eigen::Vector3d& f : faces)
    if (f.dot(normal) >= cos_tol) return "";
  std::snprintf(buf, sizeof buf,
                "normal [%.3f, %.3f, %.3f] is more than %.0f deg from the outward surface normal "
                "[%.3f, %.3f, %.3f] at the point",
                normal.x(), normal.y(), normal.z(), kNormalTolerance * 180 / M_PI, faces[0].x(),
                faces[0].y(), faces[0].z());
  return buf;
}

// A subgoal may be tilted (topples) but the object there must be inside the shelf.
constexpr double kSubgoalTolerance = 0.001;  // m

}  // namespace

std::vector<HfvcParameter> load_hfvc_parameters(const std::string& path, const Pose& start,
                                                const Primitive& primitive, const Shelf& shelf) {
  const YamlDocument doc = load_yaml_file(path);
  const YamlMap root(doc.root, doc.file, "");
  std::vector<HfvcParameter> out;
  const std::vector<YAML::Node> items = root.sequence("hfvc");
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string field = "hfvc[" + std::to_string(i) + "]";
    if (!items[i].IsMap()) fail_at(items[i], doc.file, field, "must be a mapping");
    const YamlMap m(items[i], doc.file, field);
    HfvcParameter p;
    p.label = m.string_or("label", "hfvc-" + std::to_string(i));
    const YamlMap c = m.map("contact");
    p.contact_point = c.vec3("point", {-1, 1});
    p.contact_normal = c.vec3("normal", {-1, 1});
    if (p.contact_normal.norm() < 1e-6) c.fail("normal", "must not be zero");
    p.contact_normal.normalize();
    if (const std::string bad = contact_violation(primitive, p.contact_point, p.contact_normal);
        !bad.empty())
      c.fail_here("not a contact on the object's surface: " + bad);
    c.finish();
    if (m.has("subgoal") == m.has("subgoal_offset"))
      m.fail_here("give exactly one of subgoal and subgoal_offset");
    const std::string goal_key = m.has("subgoal") ? "subgoal" : "subgoal_offset";
    const YamlMap g = m.map(goal_key);
    if (goal_key == "subgoal") {
      p.subgoal = read_pose(g);
    } else {
      const Pose d = read_pose(g);
      p.subgoal = start;
      p.subgoal.linear() = d.linear() * start.linear();
      p.subgoal.translation() = start.translation() + d.translation();
    }
    if (const std::string bad = placement_violation(shelf, primitive, p.subgoal, kSubgoalTolerance);
        !bad.empty())
      g.fail_here("the subgoal is outside the shelf's free space: " + bad);
    m.finish();
    out.push_back(p);
  }
  root.finish();
  return out;
}

std::vector<PickPlaceParameter> load_pick_place_parameters(const std::string& path,
                                                           const Primitive& primitive,
                                                           const Shelf& shelf,
                                                           const GraspOptions& grasps) {
  const YamlDocument doc = load_yaml_file(path);
  const YamlMap root(doc.root, doc.file, "");
  std::vector<PickPlaceParameter> out;
  const std::vector<YAML::Node> items = root.sequence("pick_place");
  const std::vector<Grasp> enumerated = antipodal_grasps(primitive, grasps);
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string field = "pick_place[" + std::to_string(i) + "]";
    if (!items[i].IsMap()) fail_at(items[i], doc.file, field, "must be a mapping");
    const YamlMap m(items[i], doc.file, field);
    PickPlaceParameter p;
    p.label = m.string_or("label", "pick-place-" + std::to_string(i));
    if (m.has("grasp")) {
      const YamlMap g = m.map("grasp");
      if (g.has("index")) {
        const int k = g.integer_or("index", 0, 0, 1 << 20);
        if (k >= static_cast<int>(enumerated.size()))
          g.fail("index", "out of range: the object has " + std::to_string(enumerated.size()) +
                              " antipodal grasps that fit the hand");
        p.grasp = enumerated[static_cast<size_t>(k)];
      } else {
        const Eigen::Vector3d a = g.vec3("approach", {-1, 1});
        const Eigen::Vector3d c = g.vec3("closing", {-1, 1});
        const double depth = g.number_or("depth", grasps.depth, {0.002, 0.12});
        const double offset = g.number_or("offset", 0.0, {-1, 1});
        Grasp grasp;
        std::string why;
        if (!make_grasp(primitive, a, c, depth, offset, grasps, &grasp, &why))
          g.fail_here("not an antipodal grasp of the object: " + why);
        p.grasp = grasp;
      }
      g.finish();
    }
    const YamlMap pl = m.map("placement");
    p.placement = placement_pose(primitive, read_placement(pl, primitive));
    const std::string bad = placement_violation(shelf, primitive, p.placement);
    if (!bad.empty()) pl.fail_here("placement outside the shelf's free space: " + bad);
    m.finish();
    out.push_back(p);
  }
  root.finish();
  return out;
}

namespace {

constexpr const char* kGeneratedFormat = "shelfplan-parameters";

Eigen::Matrix3d rotation_of(const YamlMap& m, const std::string& key) {
  const std::vector<double> q = m.numbers(key, 4, {-1.0000001, 1.0000001});
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (std::abs(quat.norm() - 1.0) > 1e-3) m.fail(key, "must have unit norm [w, x, y, z]");
  return quat.normalized().toRotationMatrix();
}

// Keys written for people and other tools (counts, names), accepted and not needed here.
void skip(const YamlMap& m, const char* key) {
  if (m.has(key)) m.node(key);
}

Pose target_in(const Pose& target, const Eigen::Matrix3d& dR) {
  return make_pose(target.translation(), target.linear() * dR.transpose());
}

}  // namespace

HfvcParameter rebase_hfvc(const HfvcParameter& p, const Pose& from, const Pose& to) {
  const Pose M = to.inverse() * from;
  HfvcParameter out = p;
  out.contact_point = M * p.contact_point;
  out.contact_normal = M.linear() * p.contact_normal;
  out.subgoal = target_in(p.subgoal, M.linear());
  return out;
}

PickPlaceParameter rebase_pick_place(const PickPlaceParameter& p, const Pose& from,
                                     const Pose& to) {
  const Pose M = to.inverse() * from;
  PickPlaceParameter out = p;
  if (p.grasp) {
    Grasp g = *p.grasp;
    g.object_T_tcp = M * g.object_T_tcp;
    g.approach = M.linear() * g.approach;
    g.closing = M.linear() * g.closing;
    out.grasp = g;
  }
  out.placement = target_in(p.placement, M.linear());
  return out;
}

bool is_generated_parameter_file(const std::string& path) {
  const YamlDocument doc = load_yaml_file(path);
  return doc.root.IsMap() && doc.root["format"] && doc.root["format"].IsScalar() &&
         doc.root["format"].Scalar() == kGeneratedFormat;
}

std::vector<GeneratedParameter> load_generated_parameters(const std::string& path,
                                                          const Pose& start) {
  const YamlDocument doc = load_yaml_file(path);
  if (!doc.root.IsMap()) fail_at(doc.root, doc.file, "", "must be a mapping");
  const YamlMap root(doc.root, doc.file, "");
  if (root.choice("format", {kGeneratedFormat}).empty()) root.fail_here("no format");
  const int version = root.integer_or("version", 1, 1, 1);
  (void)version;
  skip(root, "task");      // informational
  skip(root, "counts");    // informational: what `params` printed
  skip(root, "subgoals");  // informational: the subgoal poses by index
  const YamlMap perceived = root.map("perceived");
  skip(perceived, "primitive");
  const Pose from = read_pose(perceived.map("pose"));
  perceived.finish();
  std::vector<GeneratedParameter> out;
  const std::vector<YAML::Node> items = root.sequence("parameters");
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string field = "parameters[" + std::to_string(i) + "]";
    if (!items[i].IsMap()) fail_at(items[i], doc.file, field, "must be a mapping");
    const YamlMap m(items[i], doc.file, field);
    GeneratedParameter g;
    g.index = m.integer_or("index", static_cast<int>(i), 0, 1 << 30);
    if (g.index != static_cast<int>(i))
      m.fail("index", "must equal the record's position " + std::to_string(i));
    g.skill = m.choice("skill", {"hfvc", "pick_place"});
    g.type = m.string("type");
    g.label = m.string_or("label", g.skill + "-" + std::to_string(i));
    g.subgoal_index = m.integer_or("subgoal_index", -1, -1, 1 << 30);
    const Pose subgoal = read_pose(m.map("subgoal"));
    if (g.skill == "hfvc") {
      HfvcParameter p;
      p.label = g.label;
      const YamlMap c = m.map("contact");
      skip(c, "index");
      skip(c, "face");
      skip(c, "world_point");
      skip(c, "world_normal");
      p.contact_point = c.vec3("point", {-1, 1});
      p.contact_normal = c.vec3("normal", {-1, 1});
      if (p.contact_normal.norm() < 1e-6) c.fail("normal", "must not be zero");
      p.contact_normal.normalize();
      c.finish();
      p.subgoal = subgoal;
      g.hfvc = rebase_hfvc(p, from, start);
    } else {
      PickPlaceParameter p;
      p.label = g.label;
      const YamlMap gm = m.map("grasp");
      Grasp grasp;
      skip(gm, "index");
      grasp.label = gm.string_or("label", "");
      const YamlMap t = gm.map("object_T_tcp");
      grasp.object_T_tcp = make_pose(t.vec3("position", {-1, 1}), rotation_of(t, "quaternion"));
      t.finish();
      grasp.approach = gm.vec3("approach", {-1.0000001, 1.0000001});
      grasp.closing = gm.vec3("closing", {-1.0000001, 1.0000001});
      grasp.width = gm.number("width", Range::closed(0, 0.2));
      grasp.depth = gm.number("depth", Range::closed(0, 0.2));
      gm.finish();
      p.grasp = grasp;
      p.placement = subgoal;
      g.pick_place = rebase_pick_place(p, from, start);
    }
    m.finish();
    out.push_back(std::move(g));
  }
  root.finish();
  return out;
}

}  // namespace shelfplan
