#pragma once
// HFVC problem files (problems/hfvc/*.yaml; schema and an annotated example in
// problems/README.md, section "HFVC problems").
#include <string>
#include <vector>

#include "geometry/yaml_fields.h"
#include "optim/hfvc/hfvc_synthesis.h"

namespace shelfplan {

std::vector<std::string> registered_solver_names();  // solver_names() of the registry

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
// `solver:` must be one of `known_solvers` or "auto"; the default is the registry's names
// (hfvc_problem_solvers.cpp, kept apart so the reader itself needs no solver backends: the
// fuzz target links only the reader).
HfvcProblemFile load_hfvc_problem(
    const std::string& path,
    const std::vector<std::string>& known_solvers = registered_solver_names());
HfvcProblemFile parse_hfvc_problem(
    const std::string& yaml_text, const std::string& name,
    const std::vector<std::string>& known_solvers = registered_solver_names());

}  // namespace shelfplan
