#pragma once
// The project's YAML QP files (problems/qp/*.yaml; schema in problems/README.md, section qp).
// The fields mirror QpData:
//
//   name: box_projection          # optional, default: the file's stem
//   description: "..."            # optional free text
//   P: [[1, 0], [0, 1]]           # optional (default 0), n×n list of rows, symmetric
//   q: [-2, -2]                   # required, defines n
//   r: 0                          # optional objective constant
//   A: [[1, 1]]                   # optional m×n; l and u then required (m entries each)
//   l: [-.inf]
//   u: [1]
//   lb: [0, 0]                    # optional variable bounds (n entries), default free
//   ub: [.inf, .inf]
//   cones:                        # optional ‖Gx + h‖ ≤ cᵀx + d
//     - {G: [[1, 0], [0, 1]], h: [0, 0], c: [0, 0], d: 1}
//   reference_objective: -1.75    # optional known optimum (bench-solvers compares to it)
//
// Bounds (l, u, lb, ub) may be .inf / -.inf; every other number must be finite.
#include <optional>
#include <string>

#include "optim/quadratic_program.h"

namespace shelfplan {

struct QpFile {
  QuadraticProgram qp;
  std::optional<double> reference_objective;
};

QpFile read_qp_yaml_file(const std::string& path);
QpFile read_qp_yaml_string(const std::string& text, const std::string& name);

// The YAML text of `qp` (numbers with 17 significant digits, so it reads back exactly); what
// other folders use to export their QPs for `shelfplan qp` and `bench-solvers`.
std::string qp_to_yaml(const QuadraticProgram& qp,
                       const std::optional<double>& reference_objective = std::nullopt,
                       const std::string& description = "");

}  // namespace shelfplan
