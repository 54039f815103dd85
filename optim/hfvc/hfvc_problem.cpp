#include "optim/hfvc/hfvc_problem.h"

#include <algorithm>
#include <cmath>

#include "geometry/contact_grid.h"
#include "geometry/scene_yaml.h"

namespace shelfplan {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kSurfaceTolerance = 1e-3;  // m: how far a hand point may be from the surface
constexpr double kPoseTolerance = 2e-3;     // m: penetration of the shelf a pose may have

// A pose, or {placement: {position: [x, y], yaw_deg, stable_pose}} resting on the floor.
Pose read_object_pose(const YamlMap& m, const Primitive& primitive) {
  if (!m.has("placement")) return read_pose(m);
  const Placement pl = read_placement(m.map("placement"), primitive);
  m.finish();
  return placement_pose(primitive, pl);
}

HandContact read_hand(const YamlMap& m, const Primitive& primitive) {
  const bool grid = m.has("grid_point"), point = m.has("point");
  if (grid == point)
    m.fail_here("give exactly one of 'point' (with an optional 'normal') or 'grid_point'");
  HandContact h;
  if (grid) {
    const std::vector<SurfacePoint> g = contact_grid(primitive);
    const int k = m.integer_or("grid_point", 0, 0, static_cast<int>(g.size()) - 1);
    if (m.has("normal"))
      m.fail("normal", "a grid point brings its own normal; give point + normal instead");
    h.point = g[k].point;
    h.normal = g[k].normal;
  } else {
    h.point = m.vec3("point", {-5, 5});
    const double d = surface_signed_distance(primitive, h.point);
    if (std::abs(d) > kSurfaceTolerance)
      m.fail("point", "is " + std::to_string(d * 1e3) +
                          " mm from the object's surface (object frame, tolerance 1 mm)");
    const SurfacePoint s = closest_surface_point(primitive, h.point);
    h.normal = s.normal;
    if (m.has("normal")) {
      const Eigen::Vector3d n = m.vec3("normal", {-1e3, 1e3});
      if (n.norm() < 1e-9) m.fail("normal", "must not be zero");
      h.normal = n.normalized();
      if (h.normal.dot(s.normal) < 0.5)
        m.fail("normal",
               "must be the outward surface normal at the point (it is more than 60 "
               "degrees from the " +
                   s.face + " face's normal)");
    }
  }
  if (m.has("patch")) {
    const YamlMap p = m.map("patch");
    const double radius = p.number("radius", {1e-4, 0.05});
    const int count = p.integer_or("points", 4, 3, 16);
    p.finish();
    h = HandContact::patch_at(h.point, h.normal, radius, count);
  }
  m.finish();
  return h;
}

void read_options(const YamlMap& m, HfvcOptions* o) {
  o->force.desired_normal_force =
      m.number_or("desired_normal_force", o->force.desired_normal_force, {0, 100});
  o->max_hand_speed = m.number_or("max_hand_speed", o->max_hand_speed, Range::positive());
  o->max_hand_angular_speed =
      m.number_or("max_hand_angular_speed", o->max_hand_angular_speed, Range::positive());
  o->contacts.contact_tolerance =
      m.number_or("contact_tolerance", o->contacts.contact_tolerance, {0, 0.05});
  o->contacts.separation_tolerance =
      m.number_or("separation_tolerance", o->contacts.separation_tolerance, {0, 0.05});
  o->contacts.stick_tolerance =
      m.number_or("stick_tolerance", o->contacts.stick_tolerance, {0, 0.05});
  o->contacts.surface_grid = m.boolean_or("surface_grid", o->contacts.surface_grid);
  o->force.acceleration_half_angle =
      m.number_or("acceleration_half_angle_deg", o->force.acceleration_half_angle / kDeg, {0, 45}) *
      kDeg;
  o->force.quasi_static = m.boolean_or("quasi_static", o->force.quasi_static);
  o->parallel_tolerance =
      m.number_or("parallel_tolerance_deg", o->parallel_tolerance / kDeg, {0, 45}) * kDeg;
  // w² multiplies the angular rows of the velocity QP: far outside [1e-3, 1e3] m/rad its
  // square over- or underflows the QP's data (1e200 made P infinite).
  o->velocity.angular_weight =
      m.number_or("angular_weight", o->velocity.angular_weight, {1e-3, 1e3});
  o->force.max_acceleration =
      m.number_or("max_acceleration", o->force.max_acceleration, Range::positive());
  o->force.max_linear_acceleration =
      m.number_or("max_linear_acceleration", o->force.max_linear_acceleration, Range::positive());
  o->force.max_angular_acceleration =
      m.number_or("max_angular_acceleration", o->force.max_angular_acceleration, Range::positive());
  m.finish();
}

HfvcProblemFile from_document(const YamlDocument& doc,
                              const std::vector<std::string>& known_solvers) {
  const YamlMap root(doc.root, doc.file, "");
  HfvcProblemFile f;
  f.file = doc.file;
  HfvcProblem& p = f.problem;
  std::string stem = doc.file;
  if (const auto slash = stem.find_last_of('/'); slash != std::string::npos)
    stem = stem.substr(slash + 1);
  if (const auto dot = stem.rfind(".yaml"); dot != std::string::npos) stem = stem.substr(0, dot);
  p.name = root.string_or("name", stem);
  f.description = root.string_or("description", "");
  const ObjectSpec object = read_object(root.map("object"));
  f.object_name = object.name;
  p.primitive = object.primitive;
  p.mass = object.mass;
  p.shelf = read_shelf(root.map("shelf"));
  p.current = read_object_pose(root.map("current"), p.primitive);
  p.subgoal = read_object_pose(root.map("subgoal"), p.primitive);
  p.hand = read_hand(root.map("hand"), p.primitive);
  p.env_friction = object.friction;
  p.hand_friction = 0.5;
  if (root.has("friction")) {
    const YamlMap fr = root.map("friction");
    p.env_friction = fr.number_or("environment", p.env_friction, {0, 5});
    p.hand_friction = fr.number_or("hand", p.hand_friction, {0, 5});
    fr.finish();
  }
  if (root.has("cone")) {
    const YamlMap c = root.map("cone");
    const std::string model = c.choice_or("model", "pyramid", {"pyramid", "soc"});
    f.options.force.cone_model = model == "soc" ? ConeModel::kSecondOrder : ConeModel::kPyramid;
    f.options.force.pyramid_sides = c.integer_or("sides", f.options.force.pyramid_sides, 4, 64);
    if (model == "soc" && c.has("sides")) c.fail("sides", "only a pyramid has sides");
    c.finish();
  }
  if (root.has("solver")) {
    const std::string s = root.string("solver");
    if (s != "auto" &&
        std::find(known_solvers.begin(), known_solvers.end(), s) == known_solvers.end()) {
      std::string names;
      for (const std::string& n : known_solvers) names += (names.empty() ? "" : ", ") + n;
      root.fail("solver", "unknown solver '" + s + "' (known: " + names + ")");
    }
    f.options.solver = s;
  }
  if (root.has("options")) read_options(root.map("options"), &f.options);
  root.finish();
  for (const char* which : {"current", "subgoal"}) {
    const Pose& pose = std::string(which) == "current" ? p.current : p.subgoal;
    const std::string why = placement_violation(p.shelf, p.primitive, pose, kPoseTolerance);
    if (!why.empty()) root.map(which).fail("position", why);
  }
  // The synthesis would report `unreachable`; in a problem file it is a mistake of the file.
  const std::string blocked = hand_contact_obstruction(p.hand, p.current, p.shelf.planes(),
                                                       f.options.contacts.contact_tolerance);
  if (!blocked.empty()) root.map("hand").fail(p.hand.patch.empty() ? "point" : "patch", blocked);
  return f;
}

}  // namespace

HfvcProblemFile load_hfvc_problem(const std::string& path,
                                  const std::vector<std::string>& known_solvers) {
  return from_document(load_yaml_file(path), known_solvers);
}

HfvcProblemFile parse_hfvc_problem(const std::string& yaml_text, const std::string& name,
                                   const std::vector<std::string>& known_solvers) {
  return from_document(load_yaml_string(yaml_text, name), known_solvers);
}

}  // namespace shelfplan
