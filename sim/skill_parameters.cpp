#include "sim/skill_parameters.h"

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

}  // namespace shelfplan
