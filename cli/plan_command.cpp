// `sappo plan [FLOORPLAN] -o DIR`: the fewest beacons per room or for the house (docs/spec.md
// §8, §8b); the steps around the planner are in plan_steps.cpp.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "flags.hpp"
#include "plan_steps.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/planner/planner.hpp"
#include "sappo/planner/report.hpp"
#include "sappo/render/maps.hpp"

namespace sappo::cli {
namespace {

using namespace plan_steps;

// The flags write straight into the planner's options and power model: their defaults are
// the library's.
struct Args {
  std::string model;  // --model: empty keeps the floor plan's
  std::string floorplan;
  std::string out;
  std::string keep;  // --keep: beacons already on the wall
  std::string cover = "area";
  std::optional<double> target;  // unset: the floor plan's target_fraction
  std::string arcs = "90";
  bool compare_models = false;
  planner::PlannerOptions options;
  render::PlanMapOptions maps;
  planner::PowerModel power;
};

// The bound flags and the two map scales (whether the user gave them).
struct Flags {
  std::shared_ptr<BoundFlags> bound;
  CLI::Option* house_scale = nullptr;
  CLI::Option* room_scale = nullptr;
};

Flags add_flags(CLI::App* cmd, Args* args) {
  Flags out;
  auto flags = std::make_shared<BoundFlags>(cmd);
  cmd->add_option("FLOORPLAN", args->floorplan, "sappo-floorplan v1 JSON file");
  cmd->add_option("-o,--out", args->out, "output directory (created if missing)")->required();
  cmd->add_option("--target", args->target,
                  "share of each room's navigable area to make localizable, in (0, 1] "
                  "(default: the floor plan's target_fraction, 0.95)");
  flags->name("target", "--target");
  flags->add("--max-per-room", args->options.max_per_room, "max_per_room", "most beacons per room");
  flags->add("--seed", args->options.seed, "seed", "seed of the search; a seed always gives the same plan");
  flags->add("--threads", args->options.threads, "threads", "rooms planned in parallel (default: the machine's cores)");
  cmd->add_option("--arcs", args->arcs, "arc variants allowed, degrees, e.g. 90 or 90,180")->capture_default_str();
  flags->name("arcs", "--arcs");
  flags->add_flag("--simplified", args->options.simplified, "simplified",
                  "the seed's simplified mode: beacon and emitter at one height, robot radius 0, "
                  "two-beacon coverage as the criterion");
  flags->add("--search-cell", args->options.search_cell_m, "search_cell_m", "grid the optimiser scores on, metres");
  out.house_scale = flags->add("--px-per-m", args->maps.px_per_m, "px_per_m",
                               "scale of the house maps, pixels per metre (default: 50, or the largest that fits)");
  out.room_scale = flags->add("--room-px-per-m", args->maps.room_px_per_m, "room_px_per_m",
                              "scale of the room maps, pixels per metre (default: 100, or the largest that fits)");
  flags->add_flag("--house", args->options.house, "house",
                  "plan the whole house at once: a beacon serves every room it helps localize, and the "
                  "fewest beacons bring every room to the target counting all of them");
  flags->add("--budget", args->options.budget, "budget",
             "at most N beacons, placed for the most localizable floor (implies --house)");
  cmd->add_option("--keep", args->keep,
                  "beacons already on the wall, kept as they are: a sappo-beacons file, or a home an earlier "
                  "plan was exported into; the fewest new ones are added (implies --house)");
  cmd->add_option("--cover", args->cover,
                  "what the target applies to: each room's navigable floor (area), or its circulation "
                  "corridor between doorways, stations and its centre (routes)")
      ->capture_default_str();
  flags->name("cover", "--cover");
  flags->add_flag("--include-outdoor", args->options.include_outdoor, "include_outdoor",
                  "plan rooms marked outdoor (terraces, balconies) too");
  flags->add("--battery-mah", args->power.battery_mAh, "battery_mAh", "battery pack assumed for battery beacons");
  flags->add("--active-minutes", args->power.active_minutes_per_day, "active_minutes_per_day",
             "minutes a day a robot works within reach of a battery beacon");
  add_model_flag(cmd, args->model);
  cmd->add_flag("--compare-models", args->compare_models,
                "also plan under the other hearing model and add the comparison to report.md "
                "(beacons per room under each model, each plan judged by the other); about "
                "doubles the planning time");
  out.bound = flags;
  return out;
}

int run_plan(const Args& a, const Flags& f, const GlobalOptions& global) {
  const Args* args = &a;
  const BoundFlags* flags = f.bound.get();
  const CLI::Option* house_scale = f.house_scale;
  const CLI::Option* room_scale = f.room_scale;
  auto inputs = load_plan_inputs(args->floorplan, args->keep);
  auto& plan = inputs.floorplan;
  apply_model(plan.system, args->model);
  planner::PlannerOptions options = options_from(args->options, args->cover, args->target, args->arcs, plan, *flags);
  options.keep = std::move(inputs.keep);
  const planner::PowerModel& power = args->power;
  check_options(power, *flags);
  render::PlanMapOptions map_options = args->maps;
  map_options.include_outdoor = options.include_outdoor;
  check_options(map_options, *flags);
  // A scale the user set is kept: the maps it cannot draw are said now, before the planning.
  check_map_scales(plan, map_options, house_scale->count() > 0, room_scale->count() > 0);
  const std::string source = args->floorplan.empty() ? kBuiltinHouse : args->floorplan;
  // The final grid is the finer of the planner's two.
  check_grid_cells(plan, std::min(options.final_cell_m, options.search_cell_m), source);
  take(planner::check_plannable(plan, options, source));
  // plan.json, report.md and beacons.json are named now; maps/ and firmware/ get names from
  // the rooms and beacons, so no input may lie in them.
  const std::string out_dir = args->out;
  auto in_out = [&](const char* name) { return (std::filesystem::path(out_dir) / name).string(); };
  OutputSet out({args->floorplan, args->keep});
  out.expect_dir(out_dir).expect_file(in_out("plan.json")).expect_file(in_out("report.md"));
  out.expect_file(in_out("beacons.json")).expect_tree(in_out("maps")).expect_tree(in_out("firmware"));
  Progress bar(global, "planning");
  // Without a terminal (a log, CI, a pipe) the bar is not drawn: a line per room instead, so
  // that a long plan shows it is moving.
  const bool lines = !global.quiet && !::isatty(STDERR_FILENO);
  const auto started = std::chrono::steady_clock::now();
  const auto result = planner::plan_house(
      plan, options,
      [&](std::size_t done, std::size_t total, const std::string& room, int k) {
        bar.update(total ? static_cast<double>(done) / static_cast<double>(total) : 0.0,
                   std::to_string(done) + "/" + std::to_string(total) + " rooms, " + room + ": " + std::to_string(k) +
                       " beacons");
      },
      [&](std::size_t done, std::size_t total, const planner::RoomPlan& rp) {
        if (!lines) return;
        const auto& room = plan.rooms[rp.room];
        std::fprintf(stderr, "planned room %zu/%zu (%s): %zu beacons, %.1f %%\n", done, total,
                     (room.name.empty() ? room.id : room.name).c_str(), rp.beacons.size(), rp.fraction * 100.0);
        if (done == total) std::fprintf(stderr, "evaluating the whole house\n");
        std::fflush(stderr);
      });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  check_planned(result, options, source);
  std::optional<OtherModel> other;
  if (args->compare_models) {
    bar.update(1.0, "planning under the other model");
    other = compare_with_other_model(result, plan, options);
  }
  const auto outputs =
      planner::plan_outputs(result, source, SAPPO_VERSION, power, other ? &other->comparison : nullptr);
  out.add_in(
      out_dir,
      {{"plan.json", outputs.plan_json}, {"report.md", outputs.report_md}, {"beacons.json", outputs.beacons_json}});
  bar.update(1.0, "drawing the maps");
  if (lines) std::fprintf(stderr, "drawing the maps and writing the firmware\n");
  const Staged staged = stage_maps_and_firmware(out, out_dir, result, map_options, options, source);
  bar.done();
  // The summary comes before the files are written: if they cannot be, the user still sees
  // what the plan was.
  if (!global.quiet) print_summary(result, seconds);
  if (!global.quiet && other) {
    std::fprintf(stderr, "other model: %zu beacons, planned in %.1f s (comparison in report.md)\n", other->beacons,
                 other->seconds);
  }
  plan_steps::commit(out, staged, out_dir, global.quiet);
  return 0;
}

Runner add_plan_command(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<Args>();
  // Every core by default: users run `sappo plan` without the flag, and the plan does not
  // depend on the threads (docs/spec.md §8), only its time does.
  args->options.threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
  CLI::App* cmd =
      app.add_subcommand("plan",
                         "Place the fewest wall beacons per room that make the target share of it localizable; "
                         "writes plan.json, report.md, beacons.json, coverage maps (maps/) and the firmware "
                         "headers (firmware/) into DIR. Without FLOORPLAN: the built-in example house.");
  auto flags = std::make_shared<Flags>(add_flags(cmd, args.get()));
  return [cmd, args, flags, &global]() -> int {
    if (!cmd->parsed()) return -1;
    return run_plan(*args, *flags, global);
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(20, add_plan_command);

}  // namespace sappo::cli
