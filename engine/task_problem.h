#pragma once
// A task: move the object from its start placement to its goal placement on the shelf.
// Schema and an annotated example: problems/README.md, problems/tasks/demo.yaml.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/scene.h"

namespace shelfplan {

struct PlannerSettings {
  int max_depth = 3;                       // search depth (skills per plan)
  int max_expansions = 10;                 // nodes expanded per planning call
  double budget_s = 30.0;                  // wall-clock budget per planning call
  int max_replans = 10;                    // execute-perceive-replan rounds before giving up
  double goal_position_tolerance = 0.015;  // m
  double goal_rotation_tolerance = 10.0 * M_PI / 180.0;  // rad
};

struct RobotSettings {
  // Pose of the Franka's base in the shelf frame; by default in front of the open side,
  // facing into the shelf, mounted 0.40 m below the shelf floor: from there the extended hand
  // reaches the whole floor pointing forward at 0.1-0.3 m height, tilted down near the floor
  // (sim/ reachability scan, docs/sim.md).
  Eigen::Vector3d base_position{-0.60, 0.0, -0.40};
  double base_yaw = 0.0;
};

struct TaskProblem {
  std::string file;  // where it was read from
  std::string name;
  std::string description;        // optional free text
  std::vector<std::string> tags;  // optional, e.g. the suite's scenario tags ("wall->middle")
  Shelf shelf;
  ObjectSpec object;
  Placement start_placement, goal_placement;
  Pose start, goal;  // computed from the placements
  PlannerSettings planner;
  RobotSettings robot;
  std::string solver = "ipopt";
  uint64_t seed = 0;
  double perception_noise = 0.001;  // m, std of the depth noise of the virtual cameras
};

struct TaskLoadOptions {
  // Accepted values of `solver`; the default options list the registered backends.
  std::vector<std::string> known_solvers;
};
// The solver registry's names (kept apart so the loader itself needs no solver backends).
TaskLoadOptions default_task_load_options();

// Throws InputError (file:line:column: field: message) for anything malformed or physically
// impossible; never returns a half-filled problem.
TaskProblem load_task_problem(const std::string& path,
                              const TaskLoadOptions& options = default_task_load_options());
TaskProblem parse_task_problem(const std::string& yaml_text, const std::string& name,
                               const TaskLoadOptions& options = default_task_load_options());

}  // namespace shelfplan
