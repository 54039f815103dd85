// shelfplan: the command line. Subcommands live one per file in this folder.
#include <iostream>

#include "engine/cli/command.h"
#include "engine/cli/option_checks.h"
#include "engine/cli/output.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {

std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}

namespace {

void add_common_options(CLI::App& sub, CommonOptions& o) {
  add_output_file(sub, "--json", o.json_path, "Write the machine-readable result to FILE");
  sub.add_option("--seed", o.seed, "Random seed (the same seed gives the same result)")
      ->check(unsigned_integer());
  sub.add_option(
         "--solver", o.solver,
         "Optimisation backend (see `shelfplan solvers`); default: the problem's, else ipopt")
      ->check(known_solver());
  sub.add_flag("--quiet,-q", o.quiet, "No progress output on stderr");
}

int run_main(int argc, char** argv) {
  CLI::App app{"shelfplan: planning contact-rich manipulation of boxes and cylinders on a shelf",
               "shelfplan"};
  app.set_version_flag("--version", std::string("shelfplan ") + SHELFPLAN_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 the run completed but the task failed, 2 bad input, 3 internal "
      "error.\nRun `shelfplan <subcommand> --help` for a subcommand's options.");

  CommonOptions common;
  std::vector<std::pair<CLI::App*, std::unique_ptr<Command>>> commands;
  for (const CommandInfo& info : command_registry()) {
    CLI::App* sub = app.add_subcommand(info.name, info.description);
    auto cmd = info.make();
    add_common_options(*sub, common);
    cmd->configure(*sub);
    commands.emplace_back(sub, std::move(cmd));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  for (auto& [sub, cmd] : commands) {
    if (!sub->parsed()) continue;
    common.seed_given = sub->count("--seed") > 0;
    try {
      // Every declared output is checked before the command reads or writes anything.
      check_numeric_results(*sub);
      output_plan(*sub).validate();
      return cmd->run(common);
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << std::endl;
      return kExitBadInput;
    }
  }
  return kExitBadInput;
}

}  // namespace
}  // namespace shelfplan::cli

int main(int argc, char** argv) {
  try {
    return shelfplan::cli::run_main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << std::endl;
    return shelfplan::cli::kExitInternal;
  }
}
