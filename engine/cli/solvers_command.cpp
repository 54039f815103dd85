// `shelfplan solvers`: the registered optimisation backends, their versions and capabilities.
#include <cstdio>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "optim/solver_json.h"
#include "optim/solver_registry.h"

namespace shelfplan::cli {
namespace {

class SolversCommand : public Command {
 public:
  void configure(CLI::App&) override {}

  int run(const CommonOptions& common) override {
    nlohmann::json list = nlohmann::json::array();
    std::printf("%-13s %-10s %-9s %s\n", "name", "version", "accuracy", "capabilities");
    for (const Solver* s : all_solvers()) {
      const SolverCapabilities caps = s->capabilities();
      std::printf("%-13s %-10s %-9.0e %s%s\n", s->name().c_str(), s->version().c_str(),
                  caps.accuracy, capabilities_summary(caps).c_str(),
                  s->available() ? "" : " (not available)");
      list.push_back(solver_to_json(*s));
    }
    std::printf("\ndefault: %s; `--solver auto` picks by problem type\n", kDefaultSolverName);
    if (!common.json_path.empty()) write_json_file(common.json_path, list);
    return kExitOk;
  }
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(SolversCommand, "solvers",
                           "List the optimisation backends (name, version, capabilities)")

}  // namespace shelfplan::cli
