#include "sim/label_bench.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "geometry/catalogue.h"
#include "sim/standard_scenes.h"

namespace shelfplan {
namespace {

constexpr double kDeg = M_PI / 180;

WorldSpec scene(const std::string& object, double friction, double x, double y, double yaw_deg = 0,
                const std::string& stable_pose = "z-") {
  WorldSpec spec = standard_world_spec();
  if (object == "push_box") {
    spec.object.name = object;
    spec.object.primitive = Primitive::cuboid(0.06, 0.10, 0.08);
    spec.object.mass = 0.3;
  } else {
    const CatalogueEntry e = *find_catalogue_entry(object);
    spec.object.name = object;
    spec.object.primitive = e.primitive;
    spec.object.mass = e.mass;
  }
  spec.object.friction = friction;
  spec.shelf.friction = friction;
  Placement pl;
  pl.position = {x, y};
  pl.yaw = yaw_deg * kDeg;
  pl.stable_pose = stable_pose;
  spec.object_pose = placement_pose(spec.object.primitive, pl);
  return spec;
}

// Contact at `point` (object frame) with outward `normal`; subgoal = start moved by `d` (world)
// and turned by `yaw_deg` about world z through the centroid.
HfvcParameter param(const WorldSpec& spec, const Eigen::Vector3d& point,
                    const Eigen::Vector3d& normal, const Eigen::Vector3d& d, double yaw_deg = 0) {
  HfvcParameter p;
  p.contact_point = point;
  p.contact_normal = normal;
  p.subgoal = spec.object_pose;
  p.subgoal.translation() += d;
  p.subgoal.linear() =
      Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      p.subgoal.linear();
  return p;
}

LabelCase make(const std::string& name, const std::string& type, bool success,
               const std::string& why, const WorldSpec& spec, const HfvcParameter& p) {
  LabelCase c;
  c.name = name;
  c.type = type;
  c.expect_success = success;
  c.why = why;
  c.spec = spec;
  c.parameter = p;
  c.parameter.label = name;
  return c;
}

}  // namespace

std::vector<LabelCase> label_bench_cases() {
  using V = Eigen::Vector3d;
  std::vector<LabelCase> out;
  // --- expected successes ---
  {
    const WorldSpec s = scene("push_box", 0.4, -0.08, 0.0);
    out.push_back(make("box-front-push-middle", "front-push", true,
                       "push a 0.3 kg box 5 cm in, contact at its front face's centre", s,
                       param(s, V(-0.03, 0, 0), V(-1, 0, 0), V(0.05, 0, 0))));
  }
  {
    const WorldSpec s = scene("push_box", 0.4, -0.08, -0.15);
    out.push_back(make("box-front-push-right", "front-push", true,
                       "the same push off-centre on the floor", s,
                       param(s, V(-0.03, 0, 0), V(-1, 0, 0), V(0.04, 0, 0))));
  }
  {
    const WorldSpec s = scene("push_box", 0.4, -0.08, -0.249);
    out.push_back(make("box-front-push-along-right-wall", "front-push", true,
                       "a push along the right wall (1 mm gap): the palm must turn its narrow "
                       "side to the wall",
                       s, param(s, V(-0.03, 0, 0), V(-1, 0, 0), V(0.05, 0, 0))));
  }
  {
    const WorldSpec s = scene("tomato_soup_can", 0.4, -0.08, 0.10);
    out.push_back(make("can-front-push", "front-push", true,
                       "push a standing soup can 4 cm in at mid height", s,
                       param(s, V(-0.033, 0, 0), V(-1, 0, 0), V(0.04, 0, 0))));
  }
  {
    const WorldSpec s = scene("push_box", 0.4, 0.0, 0.0);
    out.push_back(make("box-side-push", "side-push", true,
                       "push the box 5 cm to the right from its left face", s,
                       param(s, V(0, 0.05, 0), V(0, 1, 0), V(0, -0.05, 0))));
  }
  {
    const WorldSpec s = scene("tomato_soup_can", 0.4, 0.0, 0.05);
    out.push_back(make("can-side-push", "side-push", true,
                       "push a standing soup can 4 cm to the right", s,
                       param(s, V(0, 0.033, 0), V(0, 1, 0), V(0, -0.04, 0))));
  }
  {
    // 1 cm from the wall: at problems/tasks/demo.yaml's 1 mm the fingertips' touching edge
    // cannot reach the top face's centre line (1.5 cm from the wall) without the tilted tip
    // face entering the wall.
    WorldSpec s = scene("gelatin_box", 0.6, 0.05, 0.276, 90);
    out.push_back(make("gelatin-top-slide-along-wall", "top-slide", true,
                       "press the top behind the centre and drag 5 cm to the front along the "
                       "left wall (1 cm gap)",
                       s, param(s, V(0, -0.03, 0.0365), V(0, 0, 1), V(-0.05, 0, 0))));
  }
  {
    const WorldSpec s = scene("tuna_fish_can", 0.3, 0.0, 0.0);
    out.push_back(make("tuna-top-slide", "top-slide", true,
                       "drag a 3.3 cm flat can 6 cm to the left by its top (pads 1.0 > floor 0.3)",
                       s, param(s, V(0, 0, 0.0165), V(0, 0, 1), V(0, 0.06, 0))));
  }
  {
    const WorldSpec s = scene("potted_meat_can", 0.4, 0.0, 0.0);
    out.push_back(make("meat-top-slide-long-axis", "top-slide", true,
                       "drag along its 9.7 cm length: floor friction x height (0.4 x 8.2 cm) "
                       "stays below the half length, so it slides instead of tipping",
                       s, param(s, V(0, 0, 0.041), V(0, 0, 1), V(0, -0.05, 0))));
  }
  {
    const WorldSpec s = scene("push_box", 0.4, -0.08, 0.0);
    out.push_back(make("box-front-pivot", "front-pivot", true,
                       "push off-centre and turn the box 30 deg while moving it 5 cm in", s,
                       param(s, V(-0.03, -0.03, 0), V(-1, 0, 0), V(0.05, 0, 0), 30)));
  }
  {
    const WorldSpec s = scene("sugar_box", 0.5, -0.10, 0.0);
    HfvcParameter p = param(s, V(-0.019, 0, 0.06), V(-1, 0, 0), V(0, 0, 0));
    p.subgoal.translation() << 0.0065, 0.0, 0.019;
    p.subgoal.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    out.push_back(make("sugar-front-topple", "front-topple", true,
                       "push a standing 17.5 cm sugar box high on its front: it tips over its "
                       "back edge onto its back face (problems/hfvc/box_topple.yaml)",
                       s, p));
  }
  {
    const WorldSpec s = scene("foam_brick", 0.5, -0.05, 0.0);
    out.push_back(make("brick-front-push", "front-push", true,
                       "push a light 5 cm tall foam brick 4 cm in", s,
                       param(s, V(-0.025, 0, 0), V(-1, 0, 0), V(0.04, 0, 0))));
  }
  // --- expected failures ---
  {
    const WorldSpec s = scene("push_box", 0.4, 0.169, 0.0);
    out.push_back(make("box-push-into-back-wall", "front-push", false,
                       "the box stands 1 mm from the back wall: it cannot move 4 cm in", s,
                       param(s, V(-0.03, 0, 0), V(-1, 0, 0), V(0.04, 0, 0))));
  }
  {
    const WorldSpec s = scene("tomato_soup_can", 0.4, 0.166, -0.1);
    out.push_back(make("can-push-into-back-wall", "front-push", false,
                       "the can touches the back wall", s,
                       param(s, V(-0.033, 0, 0), V(-1, 0, 0), V(0.04, 0, 0))));
  }
  {
    const WorldSpec s = scene("push_box", 0.4, 0.0, 0.249);
    out.push_back(make("box-side-push-into-left-wall", "side-push", false,
                       "pushing the box towards the left wall it stands 1 mm from", s,
                       param(s, V(0, -0.05, 0), V(0, -1, 0), V(0, 0.05, 0))));
  }
  {
    const WorldSpec s = scene("push_box", 0.4, -0.05, 0.0);
    out.push_back(make("box-pull-with-a-push-contact", "front-push", false,
                       "a contact on the front face cannot pull the box towards the opening", s,
                       param(s, V(-0.03, 0, 0), V(-1, 0, 0), V(-0.05, 0, 0))));
  }
  {
    LabelCase c = out[6];  // the gelatin top slide ...
    c.name = "gelatin-top-slide-slippery-pads";
    c.parameter.label = c.name;
    c.expect_success = false;
    c.why = "... with pads of friction 0.05 (below the floor's 0.6): the hand slips over the top";
    c.world.finger_friction = 0.05;
    out.push_back(c);
  }
  {
    const WorldSpec s = scene("gelatin_box", 0.6, 0.05, 0.285, 90);
    out.push_back(make("gelatin-top-slide-off-the-wall", "top-slide", false,
                       "dragged across its 2.8 cm width, the 7.3 cm tall box tips (friction 0.6 "
                       "x height > half width)",
                       s, param(s, V(0, 0, 0.0365), V(0, 0, 1), V(0, -0.05, 0))));
  }
  return out;
}

LabelCaseResult run_label_case(const LabelCase& c, const SkillOptions& options, ExecutionLog* log) {
  World world(c.spec, c.world);
  LabelCaseResult r;
  r.outcome = execute_hfvc(world, c.parameter, options, log);
  r.half_way = r.outcome.add_to_subgoal <= 0.5 * r.outcome.add_start_to_subgoal;
  return r;
}

LabelBenchSummary summarize_label_bench(const std::vector<LabelCase>& cases,
                                        const std::vector<LabelCaseResult>& results) {
  LabelBenchSummary s;
  std::vector<double> cpu;
  for (size_t i = 0; i < cases.size() && i < results.size(); ++i) {
    const bool sat = results[i].outcome.preconditions_satisfied;
    if (cases[i].expect_success) {
      ++s.successes_expected;
      s.successes_satisfied += sat;
    } else {
      ++s.failures_expected;
      s.failures_satisfied += sat;
    }
    if (sat && !results[i].half_way) ++s.satisfied_without_half_way;
    cpu.push_back(results[i].outcome.cpu_time_s);
  }
  if (!cpu.empty()) {
    std::sort(cpu.begin(), cpu.end());
    s.median_cpu_s = cpu[cpu.size() / 2];
  }
  return s;
}

}  // namespace shelfplan
