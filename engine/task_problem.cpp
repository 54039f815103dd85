#include "engine/task_problem.h"

#include <cstdio>

#include <cmath>

#include "geometry/scene_yaml.h"

namespace shelfplan {
namespace {

constexpr double kDeg = M_PI / 180.0;

PlannerSettings read_planner(const YamlMap& m) {
  PlannerSettings p;
  p.max_depth = m.integer_or("max_depth", p.max_depth, 1, 10);
  p.max_expansions = m.integer_or("max_expansions", p.max_expansions, 1, 10000);
  p.budget_s = m.number_or("budget_s", p.budget_s, Range::positive());
  p.max_replans = m.integer_or("max_replans", p.max_replans, 1, 1000);
  p.goal_position_tolerance =
      m.number_or("goal_position_tolerance", p.goal_position_tolerance, Range::positive());
  p.goal_rotation_tolerance =
      m.number_or("goal_rotation_tolerance_deg", p.goal_rotation_tolerance / kDeg, {0, 180, true}) *
      kDeg;
  m.finish();
  return p;
}

RobotSettings read_robot(const YamlMap& m) {
  RobotSettings r;
  if (m.has("base_position")) r.base_position = m.vec3("base_position", {-5, 5});
  r.base_yaw = m.number_or("base_yaw_deg", 0.0, {-360, 360}) * kDeg;
  m.finish();
  return r;
}

// The object must fit through the shelf in at least its resting pose.
void check_fits(const YamlMap& root, const TaskProblem& t) {
  for (const char* which : {"start", "goal"}) {
    const Pose& pose = std::string(which) == "start" ? t.start : t.goal;
    const std::string why = placement_violation(t.shelf, t.object.primitive, pose);
    if (!why.empty()) root.map(which).fail("position", why);
  }
}

// The object-shelf friction is one coefficient (the one Bullet and the HFVC synthesis use):
// shelf.friction, or object.friction when only the object gives one; both given must agree.
void resolve_friction(const YamlMap& root, TaskProblem* t) {
  const YamlMap shelf = root.map("shelf"), object = root.map("object");
  const bool on_shelf = shelf.has("friction"), on_object = object.has("friction");
  if (on_shelf && on_object && t->shelf.friction != t->object.friction) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%g differs from shelf.friction %g: the object-shelf friction is one "
                  "coefficient, give it once (shelf.friction)",
                  t->object.friction, t->shelf.friction);
    object.fail("friction", buf);
  }
  if (on_object && !on_shelf)
    t->shelf.friction = t->object.friction;
  else
    t->object.friction = t->shelf.friction;
}

TaskProblem from_document(const YamlDocument& doc, const TaskLoadOptions& options) {
  const YamlMap root(doc.root, doc.file, "");
  TaskProblem t;
  t.file = doc.file;
  t.name = root.string_or("name", doc.file);
  t.description = root.string_or("description", "");
  if (root.has("tags"))
    for (const YAML::Node& n : root.sequence("tags")) {
      if (!n.IsScalar() || n.Scalar().empty())
        fail_at(n, doc.file, "tags", "each tag must be a non-empty string");
      t.tags.push_back(n.Scalar());
    }
  t.shelf = read_shelf(root.map("shelf"));
  t.object = read_object(root.map("object"));
  resolve_friction(root, &t);
  t.start_placement = read_placement(root.map("start"), t.object.primitive);
  t.goal_placement = read_placement(root.map("goal"), t.object.primitive);
  t.start = placement_pose(t.object.primitive, t.start_placement);
  t.goal = placement_pose(t.object.primitive, t.goal_placement);
  if (root.has("planner")) t.planner = read_planner(root.map("planner"));
  if (root.has("robot")) t.robot = read_robot(root.map("robot"));
  t.solver = root.choice_or("solver", t.solver, options.known_solvers);
  t.seed = static_cast<uint64_t>(root.integer_or("seed", 0, 0, 2147483647));
  t.perception_noise = root.number_or("perception_noise", t.perception_noise, {0, 0.05});
  root.finish();
  check_fits(root, t);
  return t;
}

}  // namespace

TaskProblem load_task_problem(const std::string& path, const TaskLoadOptions& options) {
  return from_document(load_yaml_file(path), options);
}

TaskProblem parse_task_problem(const std::string& yaml_text, const std::string& name,
                               const TaskLoadOptions& options) {
  return from_document(load_yaml_string(yaml_text, name), options);
}

}  // namespace shelfplan
