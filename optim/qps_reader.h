#pragma once
// QPS files (MPS with a quadratic objective section), the format of the Maros–Meszaros test
// set. Read as whitespace-separated fields (free MPS; names must not contain spaces).
//
// Sections: NAME, ROWS (N E L G; the first N row is the objective, further N rows are free rows
// and ignored), COLUMNS, RHS (an entry on the objective row is minus the objective constant),
// RANGES, BOUNDS (UP LO FX FR MI PL BV; BV is read as the bounds [0, 1] of its continuous
// relaxation; an UP bound < 0 on a variable whose lower bound is still the default 0 makes the
// lower bound −inf, the usual MPS rule), QUADOBJ (each off-diagonal entry once, either
// triangle; the objective is ½xᵀQx + cᵀx + constant), QMATRIX (the full matrix), ENDATA.
// Values of magnitude ≥ 1e30 are infinite. Integer markers and OBJSENSE MAX are rejected.
// Every error is an InputError with file:line and the section as the field.
#include <string>

#include "optim/quadratic_program.h"

namespace shelfplan {

QuadraticProgram read_qps_file(const std::string& path);
// `name` is the file name used in messages.
QuadraticProgram read_qps_string(const std::string& text, const std::string& name);

}  // namespace shelfplan
