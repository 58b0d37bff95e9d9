// Each command adds its subcommand to the app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

#include "common.hpp"

namespace sappo::cli {

using Runner = std::function<int()>;

// Adds `coverage`; the returned runner executes it after parsing.
Runner add_coverage_command(CLI::App& app, const GlobalOptions& global);

}  // namespace sappo::cli
