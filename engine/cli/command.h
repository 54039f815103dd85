#pragma once
// The frame every `shelfplan` subcommand plugs into. A subcommand is one .cpp file in this
// folder that defines a Command subclass and registers it with SHELFPLAN_REGISTER_COMMAND;
// the frame adds the common options, parses, maps errors to exit codes and runs it.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shelfplan::cli {

// Exit codes shared by all subcommands (documented in the README).
enum ExitCode : int {
  kExitOk = 0,          // success
  kExitTaskFailed = 1,  // the run completed but the task failed (no plan, goal not reached, ...)
  kExitBadInput = 2,    // bad command line or input file; nothing was written
  kExitInternal = 3,    // a bug: an unexpected exception
};

// Options every subcommand accepts.
struct CommonOptions {
  std::string json_path;  // --json FILE: machine-readable result
  uint64_t seed = 0;      // --seed
  bool seed_given = false;
  std::string solver;  // --solver NAME ("" = the problem file's choice, else the default)
  bool quiet = false;  // --quiet: no progress on stderr
};

class Command {
 public:
  virtual ~Command() = default;
  // Adds this command's own arguments and options.
  virtual void configure(CLI::App& app) = 0;
  // Runs after a successful parse; returns an ExitCode. May throw InputError (exit 2).
  virtual int run(const CommonOptions& common) = 0;
};

struct CommandInfo {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Command>()> make;
};

std::vector<CommandInfo>& command_registry();

struct CommandRegistration {
  explicit CommandRegistration(CommandInfo info) { command_registry().push_back(std::move(info)); }
};

#define SHELFPLAN_REGISTER_COMMAND(Type, name, description)           \
  static const ::shelfplan::cli::CommandRegistration kRegister##Type{ \
      {name, description, [] { return std::make_unique<Type>(); }}};

}  // namespace shelfplan::cli
