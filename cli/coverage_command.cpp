#include <iostream>
#include <memory>

#include "commands.hpp"
#include "flags.hpp"
#include "grid_limit.hpp"
#include "sappo/coverage/coverage.hpp"

namespace sappo::cli {

namespace {

Runner add_coverage_command(CLI::App& app, const GlobalOptions& /*global*/) {
  struct Args {
    std::string floorplan;
    std::string beacons;
    bool json = false;
    coverage::CoverageOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "coverage",
      "Where the robot can be localized with a given beacon set: exact areas heard by 1, 2, 3 "
      "beacons per room, HDOP, mirror ambiguity, localizable share. Without FLOORPLAN: the "
      "built-in example house with its example beacons.");
  cmd->add_option("FLOORPLAN", args->floorplan, "sappo-floorplan v1 JSON file");
  cmd->add_option("--beacons", args->beacons, "sappo-beacons v1 JSON file");
  cmd->add_flag("--json", args->json, "print the JSON report instead of a table");
  auto flags = std::make_shared<BoundFlags>(cmd);
  flags->add("--cell", args->options.cell_m, "cell_m", "grid cell for HDOP-derived figures, metres");
  return [cmd, args, flags]() -> int {
    if (!cmd->parsed()) return -1;
    const coverage::CoverageOptions& options = args->options;
    check_options(options, *flags);
    auto [plan, beacons] = load_house_and_beacons("coverage", args->floorplan, args->beacons);
    const coverage::Scene scene(std::move(plan));
    check_grid_size(scene, options.cell_m, "use a coarser --cell");
    const auto report = coverage::evaluate(scene, beacons, options);
    std::cout << (args->json ? coverage::to_json(report) : coverage::to_text(report));
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(10, add_coverage_command);

}  // namespace sappo::cli
