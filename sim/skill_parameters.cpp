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

}  // namespace shelfplan
