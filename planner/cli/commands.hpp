// The command registry: each cli/<name>_command.cpp adds one subcommand to the app and
// registers itself, so adding a command touches no other file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

#include "common.hpp"

namespace sappo::cli {

// Runs the command if it was selected: returns its exit code, or -1 when not selected.
using Runner = std::function<int()>;
using CommandFactory = Runner (*)(CLI::App& app, const GlobalOptions& global);

struct CommandEntry {
  int order;  // position in `sappo --help`
  CommandFactory add;
};

bool register_command(int order, CommandFactory add);
std::vector<CommandEntry> registered_commands();  // sorted by order

}  // namespace sappo::cli

// In a command's .cpp, at namespace scope: SAPPO_REGISTER_COMMAND(20, add_plan_command);
#define SAPPO_REGISTER_COMMAND(order, factory) \
  static const bool sappo_registered_##factory = ::sappo::cli::register_command(order, &factory)
