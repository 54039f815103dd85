#pragma once
// What `shelfplan solve` prints and writes: the task header, the summary, the JSON record (the
// format `shelfplan eval` reads back) and the PNG panels of the plan.
#include <nlohmann/json.hpp>
#include <string>

#include "engine/planner/replanning_loop.h"
#include "engine/task_problem.h"

namespace shelfplan::cli {

void print_task_header(const TaskProblem& task, const std::string& method);
void print_solve_summary(const TaskProblem& task, const SolveResult& r);
nlohmann::json solve_json(const TaskProblem& task, const std::string& method, const SolveResult& r);
// Panels like the reference's figures 14-15: the start with the goal outline, each executed
// action mid-way with its subgoal outline, the reached pose with the goal outline; each as
// NN_*.png plus all stacked in plan.png. Returns "" or why writing failed.
std::string write_plan_pngs(const TaskProblem& task, const SolveResult& r,
                            const std::string& directory);

}  // namespace shelfplan::cli
