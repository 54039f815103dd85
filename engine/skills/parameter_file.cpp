#include "engine/skills/parameter_file.h"

#include "geometry/contact_grid.h"

namespace shelfplan {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json pose(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vec(T.translation())}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

}  // namespace

nlohmann::json parameter_json(const SkillParameter& p, int index) {
  nlohmann::json j = {
      {"index", index},   {"skill", to_string(p.kind)},       {"type", to_string(p.type)},
      {"label", p.label}, {"subgoal_index", p.subgoal_index}, {"subgoal", pose(p.subgoal)}};
  if (p.kind == SkillKind::kHfvc) {
    j["contact"] = {{"index", p.contact_index},
                    {"point", vec(p.hfvc.contact_point)},
                    {"normal", vec(p.hfvc.contact_normal)},
                    {"world_point", vec(p.contact_world)},
                    {"world_normal", vec(p.normal_world)}};
  } else if (p.pick_place.grasp) {
    const Grasp& g = *p.pick_place.grasp;
    j["grasp"] = {{"index", p.grasp_index},
                  {"label", g.label},
                  {"object_T_tcp", pose(g.object_T_tcp)},
                  {"approach", vec(g.approach)},
                  {"closing", vec(g.closing)},
                  {"width", g.width},
                  {"depth", g.depth}};
  }
  return j;
}

nlohmann::json parameter_file_json(const ParameterSet& set, const SkillContext& ctx,
                                   const std::string& task_name) {
  nlohmann::json by_type = nlohmann::json::object(), filtered = nlohmann::json::object();
  for (const auto& [t, n] : set.by_type) by_type[to_string(t)] = n;
  for (const auto& [r, n] : set.filtered) filtered[to_string(r)] = n;
  nlohmann::json subgoals = nlohmann::json::array();
  for (size_t i = 0; i < set.subgoals.size(); ++i) {
    const SubgoalPose& s = set.subgoals[i];
    subgoals.push_back({{"index", i},
                        {"skill", to_string(s.kind)},
                        {"label", s.label},
                        {"changes_stable_pose", s.changes_stable_pose},
                        {"parameters", s.parameters},
                        {"pose", pose(s.pose)}});
  }
  nlohmann::json params = nlohmann::json::array();
  for (size_t i = 0; i < set.parameters.size(); ++i)
    params.push_back(parameter_json(set.parameters[i], static_cast<int>(i)));
  return {
      {"format", "shelfplan-parameters"},
      {"version", 1},
      {"task", task_name},
      {"perceived",
       {{"primitive", {{"type", to_string(ctx.primitive.type)}, {"size", vec(ctx.primitive.size)}}},
        {"pose", pose(ctx.object_pose)}}},
      {"counts",
       {{"status", to_string(set.status)},
        {"hfvc", set.count(SkillKind::kHfvc)},
        {"pick_place", set.count(SkillKind::kPickPlace)},
        {"by_type", by_type},
        {"filtered", filtered},
        {"hfvc_subgoals", {set.hfvc_subgoal_candidates, set.hfvc_subgoals_kept}},
        {"contacts", {set.contact_candidates, set.contacts_kept}},
        {"grasps", {set.grasp_candidates, set.grasps_kept}},
        {"placements", {set.placement_candidates, set.placements_kept}},
        {"ik_calls", set.ik_calls},
        {"time_s", set.time_s}}},
      {"subgoals", subgoals},
      {"parameters", params}};
}

}  // namespace shelfplan
