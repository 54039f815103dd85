#include "optim/hfvc/hfvc_problem.h"
#include "optim/solver_registry.h"

namespace shelfplan {

std::vector<std::string> registered_solver_names() { return solver_names(); }

}  // namespace shelfplan
