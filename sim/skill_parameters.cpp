#include "sim/skill_parameters.h"

#include <cmath>

#include "geometry/scene_yaml.h"
#include "geometry/yaml_fields.h"

namespace shelfplan {

std::vector<HfvcParameter> load_hfvc_parameters(const std::string& path, const Pose& start) {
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
    c.finish();
    if (m.has("subgoal") == m.has("subgoal_offset"))
      m.fail_here("give exactly one of subgoal and subgoal_offset");
    if (m.has("subgoal")) {
      p.subgoal = read_pose(m.map("subgoal"));
    } else {
      const Pose d = read_pose(m.map("subgoal_offset"));
      p.subgoal = start;
      p.subgoal.linear() = d.linear() * start.linear();
      p.subgoal.translation() = start.translation() + d.translation();
    }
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
