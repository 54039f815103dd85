#pragma once
// The scenes the sim tests and `shelfplan bench-sim` share, defined once so the benchmark times
// exactly what the tests check: the default full shelf, the Panda at the task default base
// (engine/task_problem.h: (-0.60, 0, -0.40)) and a box to push, slide or pivot.
#include "sim/hfvc_skill.h"
#include "sim/world.h"

namespace shelfplan {

// Shelf and robot base only (the object is WorldSpec's default).
WorldSpec standard_world_spec();

// A 6 x 10 x 8 cm, 0.3 kg box (friction 0.4) on the floor 8 cm in front of the centre, at
// `y` across the shelf.
WorldSpec push_box_world_spec(double y = 0.0);

// A front push of the box of push_box_world_spec on its -x face, `dx` into the shelf and `dy`
// sideways.
HfvcParameter front_push_parameter(const WorldSpec& spec, double dx, double dy = 0.0);

}  // namespace shelfplan
