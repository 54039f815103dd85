#include "engine/task_problem.h"
#include "optim/solver_registry.h"

namespace shelfplan {

TaskLoadOptions default_task_load_options() { return {solver_names()}; }

}  // namespace shelfplan
