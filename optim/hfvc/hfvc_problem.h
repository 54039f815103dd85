#pragma once
// HFVC problem files (problems/hfvc/*.yaml; schema and an annotated example in
// problems/README.md, section "HFVC problems").
#include <string>

#include "geometry/yaml_fields.h"
#include "optim/hfvc/hfvc_synthesis.h"

namespace shelfplan {

struct HfvcProblemFile {
  std::string file;
  std::string description;
  std::string object_name;  // catalogue name, or "cuboid" / "cylinder"
  HfvcProblem problem;
  HfvcOptions options;  // cone model, solver and any `options:` overrides applied
};

// Throws InputError (file:line:column: field: message) for anything malformed: unknown keys,
// wrong types, out-of-range numbers, a hand point off the object's surface, a normal that is not
// the surface's, poses outside the shelf, an unknown solver.
HfvcProblemFile load_hfvc_problem(const std::string& path);
HfvcProblemFile parse_hfvc_problem(const std::string& yaml_text, const std::string& name);

}  // namespace shelfplan
