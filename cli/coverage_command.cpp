#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sappo/coverage/routes.hpp"
#include "sappo/geometry/limits.hpp"
#include "flags.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/coverage/coverage.hpp"

namespace sappo::cli {

namespace {

Runner add_coverage_command(CLI::App& app, const GlobalOptions& /*global*/) {
  struct Args {
    std::string floorplan;
    std::string beacons;
    bool json = false;
    std::string model;
    std::string cover = "area";
    coverage::CoverageOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("coverage",
                         "Where the robot can be localized with a given beacon set: exact areas heard by 1, 2, 3 "
                         "beacons per room, HDOP, mirror ambiguity, localizable share. Without FLOORPLAN: the "
                         "built-in example house with its example beacons.");
  cmd->add_option("FLOORPLAN", args->floorplan, "sappo-floorplan v1 JSON file");
  cmd->add_option("--beacons", args->beacons, "sappo-beacons v1 JSON file");
  cmd->add_flag("--json", args->json, "print the JSON report instead of a table");
  add_model_flag(cmd, args->model);
  cmd->add_option("--cover", args->cover,
                  "routes: also each room's circulation corridor and the share of it localizable (SPEC §18)")
      ->capture_default_str();
  auto flags = std::make_shared<BoundFlags>(cmd);
  flags->add("--cell", args->options.cell_m, "cell_m", "grid cell for HDOP-derived figures, metres");
  return [cmd, args, flags]() -> int {
    if (!cmd->parsed()) return -1;
    const coverage::CoverageOptions& options = args->options;
    check_options(options, *flags);
    auto [plan, beacons] = load_house_and_beacons("coverage", args->floorplan, args->beacons);
    apply_model(plan.system, args->model);
    check_grid_cells(plan, options.cell_m, flags->flag_of("cell_m") + " " + geometry::general(options.cell_m));
    if (args->cover != "area" && args->cover != "routes") {
      throw UsageError("--cover: must be area or routes, got '" + geometry::printable(args->cover) + "'");
    }
    const std::string source = args->floorplan.empty() ? std::string(kBuiltinHouse) : args->floorplan;
    const coverage::Scene scene(std::move(plan));
    const auto exact = coverage::exact_coverage(scene, beacons);
    const auto grid = coverage::coverage_grid(scene, beacons, exact.beacon_regions, options.cell_m);
    auto report = coverage::summarize(scene, exact, grid, beacons, options.include_outdoor);
    if (args->cover == "routes") {
      auto routes = coverage::circulation_routes(scene);
      if (!routes.ok()) {
        geometry::Diagnostic d = *routes.error;
        d.file = source;
        throw UsageError(d.str());
      }
      std::vector<geometry::Region> corridors;
      for (const auto& r : *routes.value) corridors.push_back(r.corridor);
      coverage::add_corridors(report, grid, corridors);
    }
    std::cout << (args->json ? coverage::to_json(report) : coverage::to_text(report));
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(10, add_coverage_command);

}  // namespace sappo::cli
