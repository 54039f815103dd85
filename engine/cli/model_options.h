#pragma once
// Command-line options for the precondition network's sizes (optim/precondition/model_options.h).
#include <CLI/CLI.hpp>

#include "optim/precondition/model_options.h"

namespace shelfplan::cli {

inline void add_size_options(CLI::App& app, precondition::ModelSizes* s) {
  const auto range = CLI::Range(1, 4096);
  app.add_option("--object-points", s->object_points, "Object points per example")->check(range);
  app.add_option("--environment-points", s->environment_points, "Environment points per example")
      ->check(range);
  app.add_option("--centers", s->centers, "Set-abstraction centres (farthest-point sampling)")
      ->check(range);
  app.add_option("--neighbours", s->neighbours, "Points grouped per centre (kNN)")->check(range);
  app.add_option("--point-width", s->point_width, "Per-point layer width")->check(range);
  app.add_option("--group-width", s->group_width, "Grouped layer width")->check(range);
  app.add_option("--center-width", s->center_width, "Per-centre layer width")->check(range);
  app.add_option("--global-width", s->global_width, "Global feature width")->check(range);
  app.add_option("--head-width", s->head_width, "Head MLP width")->check(CLI::Range(2, 4096));
  app.add_option("--param-to-head", s->param_to_head,
                 "Also feed the parameter to the head MLP (1) or only to the object points (0)");
  app.add_option("--joint-cloud", s->joint_cloud,
                 "Group the object's points with the environment's in the object branch (1; full "
                 "and no-params) or the object's alone (0, default)");
}

}  // namespace shelfplan::cli
