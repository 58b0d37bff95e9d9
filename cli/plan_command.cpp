#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "flags.hpp"
#include "grid_limit.hpp"
#include "sappo/planner/report.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/render/maps.hpp"

namespace sappo::cli {
namespace {

// "90,180" → {90, 180}.
std::vector<double> parse_arcs(const std::string& text) {
  std::vector<double> arcs;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw UsageError("--arcs: '" + item + "' is not a number");
    arcs.push_back(v);
  }
  if (arcs.empty()) throw UsageError("--arcs: give at least one arc, e.g. 90 or 90,180");
  return arcs;
}

Runner add_plan_command(CLI::App& app, const GlobalOptions& global) {
  // The flags write straight into the planner's options and power model: their defaults are
  // the library's.
  struct Args {
    std::string floorplan;
    std::string out;
    std::optional<double> target;  // unset: the floor plan's target_fraction
    std::string arcs = "90";
    planner::PlannerOptions options;
    planner::PowerModel power;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Place the fewest wall beacons per room that make the target share of it localizable; "
      "writes plan.json, report.md, beacons.json, coverage maps (maps/) and the firmware "
      "headers (firmware/) into DIR. Without FLOORPLAN: the built-in example house.");
  auto flags = std::make_shared<BoundFlags>(cmd);
  cmd->add_option("FLOORPLAN", args->floorplan, "sappo-floorplan v1 JSON file");
  cmd->add_option("-o,--out", args->out, "output directory (created if missing)")->required();
  cmd->add_option("--target", args->target,
                  "share of each room's navigable area to make localizable, in (0, 1] "
                  "(default: the floor plan's target_fraction, 0.95)");
  flags->name("target", "--target");
  flags->add("--max-per-room", args->options.max_per_room, "max_per_room", "most beacons per room");
  flags->add("--seed", args->options.seed, "seed", "seed of the search; a seed always gives the same plan");
  flags->add("--threads", args->options.threads, "threads", "rooms planned in parallel");
  cmd->add_option("--arcs", args->arcs, "arc variants allowed, degrees, e.g. 90 or 90,180")->capture_default_str();
  flags->name("arcs", "--arcs");
  flags->add_flag("--simplified", args->options.simplified, "simplified",
                  "the seed's simplified mode: beacon and emitter at one height, robot radius 0, "
                  "two-beacon coverage as the criterion");
  flags->add("--search-cell", args->options.search_cell_m, "search_cell_m", "grid the optimiser scores on, metres");
  flags->add_flag("--include-outdoor", args->options.include_outdoor, "include_outdoor",
                  "plan rooms marked outdoor (terraces, balconies) too");
  flags->add("--battery-mah", args->power.battery_mAh, "battery_mAh", "battery pack assumed for battery beacons");
  flags->add("--active-minutes", args->power.active_minutes_per_day, "active_minutes_per_day",
             "minutes a day a robot works within reach of a battery beacon");
  return [cmd, args, flags, &global]() -> int {
    if (!cmd->parsed()) return -1;
    const auto plan = load_floorplan_or_builtin(args->floorplan);
    planner::PlannerOptions options = args->options;
    options.target = args->target.value_or(plan.system.target_fraction);
    options.arcs = parse_arcs(args->arcs);
    check_options(options, *flags);
    const planner::PowerModel& power = args->power;
    check_options(power, *flags);

    check_output_dir(args->out);
    // The finer of the two grids the planner builds per room decides.
    check_grid_size(plan, std::min(options.search_cell_m, options.final_cell_m),
                    "split the room into parts (a room of this size is a hall to plan in pieces)");
    Progress bar(global, "planning");
    // Without a terminal (a log, CI, a pipe) the bar is not drawn: a line per room instead, so
    // that a long plan shows it is moving.
    const bool lines = !global.quiet && !::isatty(STDERR_FILENO);
    const auto started = std::chrono::steady_clock::now();
    const auto result = planner::plan_house(
        plan, options,
        [&](std::size_t done, std::size_t total, const std::string& room, int k) {
          bar.update(total ? static_cast<double>(done) / static_cast<double>(total) : 0.0,
                     std::to_string(done) + "/" + std::to_string(total) + " rooms, " + room + ": " +
                         std::to_string(k) + " beacons");
        },
        [&](std::size_t done, std::size_t total, const planner::RoomPlan& rp) {
          if (!lines) return;
          const auto& room = plan.rooms[rp.room];
          std::fprintf(stderr, "planned room %zu/%zu (%s): %zu beacons, %.1f %%\n", done, total,
                       (room.name.empty() ? room.id : room.name).c_str(), rp.beacons.size(), rp.fraction * 100.0);
          if (done == total) std::fprintf(stderr, "evaluating the whole house\n");
          std::fflush(stderr);
        });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const std::string source = args->floorplan.empty() ? kBuiltinHouse : args->floorplan;
    const auto outputs = planner::plan_outputs(result, source, SAPPO_VERSION, power);
    std::vector<std::pair<std::string, std::string>> files{{"plan.json", outputs.plan_json},
                                                          {"report.md", outputs.report_md},
                                                          {"beacons.json", outputs.beacons_json}};
    // The maps of the house and of every room (when the render stage is built), and the
    // firmware, in the same atomic write.
    std::size_t map_count = 0;
    bar.update(1.0, "drawing the maps");
    if (lines) std::fprintf(stderr, "drawing the maps and writing the firmware\n");
    const coverage::Scene scene(result.floorplan);
    const auto maps = render::render_plan_maps(scene, result.beacons, result.exact, result.grid);
    if (!maps.ok()) {
      if (maps.failure == render::RenderedMap::Failure::backend) throw std::runtime_error(maps.error);
      throw UsageError(maps.error);
    }
    for (auto& [name, bytes] : maps.named_bytes()) files.emplace_back("maps/" + name, std::move(bytes));
    map_count = maps.files.size() / 2;
    std::size_t firmware_count = 0;
    firmware_config::FirmwareOptions firmware;
    firmware.tool_version = SAPPO_VERSION;
    firmware.plan_label = args->out + "/plan.json";
    const auto headers = firmware_config::generate_firmware(planner::plan_file(result, source, SAPPO_VERSION), firmware);
    for (const auto& w : headers.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
    if (!headers.ok()) throw UsageError(headers.error->str());
    for (const auto& [name, text] : *headers.value) files.emplace_back("firmware/" + name, text);
    firmware_count = headers.value->size();
    bar.done();
    write_outputs(args->out, files);
    if (!global.quiet) {
      std::fprintf(stderr, "%-12s %8s %10s %12s %9s\n", "room", "beacons", "localizable", "evaluations",
                   "seconds");
      std::size_t evaluations = 0;
      for (const auto& rp : result.rooms) {
        evaluations += rp.evaluations;
        std::fprintf(stderr, "%-12s %8zu %9.1f%% %12zu %9.2f%s\n", rp.id.c_str(), rp.beacons.size(),
                     rp.fraction * 100.0, rp.evaluations, rp.seconds, rp.target_met ? "" : "  target missed");
      }
      std::fprintf(stderr, "house: %zu beacons, %.1f%% localizable; %zu evaluations in %.1f s\n",
                   result.beacons.size(), result.house.house.localizable_fraction * 100.0, evaluations,
                   seconds);
      std::fprintf(stderr, "wrote %s/: plan.json, report.md, beacons.json, %zu maps in maps/, %zu firmware files in firmware/\n",
                   args->out.c_str(), map_count, firmware_count);
    }
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(20, add_plan_command);

}  // namespace sappo::cli
