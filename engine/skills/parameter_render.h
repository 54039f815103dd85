#pragma once
// Pictures of a parameter set over the scene it was generated for (`shelfplan params --png`):
// the shelf and the perceived object shaded by sim/frame_renderer (two views through the open
// front, the arm stowed out of sight), with overlays:
//  - hfvc_contacts.png: the contact grid, kept points green, pre-contact collides red,
//    unreachable orange, each with a short line along its outward normal;
//  - hfvc_subgoals.png: kept subgoal outlines green (toppled ones cyan), dropped ones red;
//  - pick_place.png: kept placement outlines blue, dropped ones red.
#include <string>
#include <vector>

#include "engine/skills/skill_parameter.h"
#include "geometry/image_io.h"

namespace shelfplan {

struct ParameterImageOptions {
  int width = 480, height = 360;  // per view
  double normal_length = 0.02;    // m, normal line at each contact point
};

struct ParameterImages {
  WriteStatus status;
  std::vector<std::string> files;
};

// Writes the images for the skills present in `set` into `directory` (which must exist).
ParameterImages write_parameter_images(const SkillContext& context, const ParameterSet& set,
                                       const std::string& directory,
                                       const ParameterImageOptions& options = {});

}  // namespace shelfplan
