// The command registry: each cli/<name>_command.cpp adds one subcommand to the app and
// registers itself, so adding a command touches no other file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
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

// The PLAN argument and --beacons of the commands that work on a deployment (firmware,
// simulate, verify); load them with load_plan_or_beacons().
inline void add_plan_or_beacons(CLI::App* cmd, std::string* plan, std::string* beacons) {
  cmd->add_option("PLAN", *plan, "sappo-plan v1 file (plan.json); with --beacons, a sappo-floorplan v1 file")
      ->required();
  cmd->add_option("--beacons", *beacons, "sappo-beacons v1 file: beacons placed by hand, instead of a plan's");
}

}  // namespace sappo::cli

// In a command's .cpp, at namespace scope: SAPPO_REGISTER_COMMAND(20, add_plan_command);
#define SAPPO_REGISTER_COMMAND(order, factory) \
  static const bool sappo_registered_##factory = ::sappo::cli::register_command(order, &factory)
