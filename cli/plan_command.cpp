#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "flags.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/planner/planner.hpp"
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

// What the user set that leaves the planner nothing to place beacons for, said before any
// planning (otherwise the first thing to notice it is the firmware, naming a plan.json that
// is never written).
void check_nothing_to_plan(const geometry::FloorPlan& floorplan, const planner::PlannerOptions& options,
                           const std::string& source) {
  const geometry::FloorPlan planned = planner::planning_floorplan(floorplan, options);
  std::vector<std::size_t> rooms;
  for (std::size_t r = 0; r < planned.rooms.size(); ++r) {
    if (!planned.rooms[r].outdoor || options.include_outdoor) rooms.push_back(r);
  }
  if (rooms.empty()) {
    throw UsageError(source + ": every room is marked outdoor and --include-outdoor is not given: no room to plan");
  }
  const coverage::Scene scene(planned);
  // --cover routes: a station off the robot's floor is the floor plan's error, said now.
  if (options.cover == planner::PlannerOptions::Cover::routes) {
    const auto routes = coverage::circulation_routes(scene);
    if (!routes.ok()) {
      geometry::Diagnostic d = *routes.error;
      d.file = source;
      throw UsageError(d.str());
    }
  }
  std::string without_floor;
  std::size_t empty = 0;
  for (const std::size_t r : rooms) {
    if (scene.navigable(r).area() > 0.0) continue;
    ++empty;
    without_floor += (without_floor.empty() ? "" : ", ") + geometry::printable(planned.rooms[r].id);
  }
  const std::string radius = "system.robot_radius_m " + geometry::general(planned.system.robot_radius_m) + " m";
  if (empty == rooms.size()) {
    throw UsageError(source + ": " + radius + " leaves no floor the robot can reach in any room: no room to plan");
  }
  if (empty > 0) {
    std::cerr << "sappo: warning: " << source << ": " << radius << " leaves no floor the robot can reach in "
              << without_floor << ": no beacons there\n";
  }
}

// --px-per-m and --room-px-per-m when given: every map they size must fit in a picture.
void check_map_scales(const geometry::FloorPlan& plan, const render::PlanMapOptions& maps, bool house, bool rooms) {
  auto check = [](const geometry::Box& world, double wanted, const std::string& flag, const std::string& what) {
    const auto fits = render::fitting_px_per_m(world, wanted);
    if (fits && *fits >= wanted) return;
    const std::string size = render::map_size_text(world);
    throw UsageError(
        flag + " " + geometry::general(wanted) + ": " + what + " (" + size +
        ") does not fit in a picture at that scale; " +
        (fits ? "at most " + geometry::fixed(*fits, 1) + " px/m fits it, or leave the flag out to have it chosen"
              : "not even 5 px/m fits it; leave the flag out and the house maps are left out, the room maps drawn"));
  };
  if (house) {
    check(render::house_box(plan), maps.px_per_m, "--px-per-m", "the house");
  }
  if (rooms) {
    for (const auto& room : plan.rooms) {
      check(geometry::bounds_of(room.polygon), maps.room_px_per_m, "--room-px-per-m",
            "room " + geometry::printable(room.id));
    }
  }
}

// The table and the line `plan` prints on stderr: per room, then the house.
void print_summary(const planner::PlanResult& result, double seconds) {
  const auto& house = result.house;
  const std::string model = result.floorplan.system.hearing_model;
  std::string share = geometry::fixed(house.house.localizable_fraction * 100.0, 1) + "% localizable";
  if (!house.left_out.empty()) {
    share += " in the rooms planned (" + geometry::fixed(house.every_room.localizable_fraction * 100.0, 1) +
             "% counting the " + std::to_string(house.left_out.size()) + " outdoor room(s) left out; " + model +
             " model)";
  } else {
    share += " (" + model + " model)";
  }
  if (result.house_plan.enabled) {
    const auto& h = result.house_plan;
    std::fprintf(stderr, "%-12s %8s %10s %12s\n", "room", "beacons", "served by", "localizable");
    for (const auto& rp : result.rooms) {
      std::fprintf(stderr, "%-12s %8zu %10zu %11.1f%%%s\n", geometry::printable(rp.id).c_str(), rp.beacons.size(),
                   rp.served_by.size(), rp.fraction * 100.0, rp.target_met ? "" : "  target missed");
    }
    int mains = 0;
    for (const auto& b : result.beacons) mains += b.power == geometry::Power::mains;
    std::string what =
        std::to_string(result.beacons.size()) + " beacons for the whole house (" + std::to_string(mains) + " mains";
    if (h.kept > 0)
      what += ", " + std::to_string(h.kept) + " kept, " + std::to_string(result.beacons.size() - h.kept) + " new";
    if (h.budget > 0) what += ", budget " + std::to_string(h.budget);
    what += ")";
    if (!house.corridors.empty()) {
      share = geometry::fixed(house.house_corridor.localizable_fraction * 100.0, 1) + "% of the " +
              geometry::fixed(house.house_corridor.area_m2, 1) + " m² of circulation corridors localizable, " + share;
    }
    std::fprintf(stderr, "house: %s, %s; %zu candidate poses, %zu evaluations in %.1f s\n", what.c_str(), share.c_str(),
                 h.candidates, h.evaluations, seconds);
    return;
  }
  std::fprintf(stderr, "%-12s %8s %10s %12s %9s\n", "room", "beacons", "localizable", "evaluations", "seconds");
  std::size_t evaluations = 0;
  for (const auto& rp : result.rooms) {
    evaluations += rp.evaluations;
    std::fprintf(stderr, "%-12s %8zu %9.1f%% %12zu %9.2f%s\n", geometry::printable(rp.id).c_str(), rp.beacons.size(),
                 rp.fraction * 100.0, rp.evaluations, rp.seconds, rp.target_met ? "" : "  target missed");
  }
  std::fprintf(stderr, "house: %zu beacons, %s; %zu evaluations in %.1f s\n", result.beacons.size(), share.c_str(),
               evaluations, seconds);
}

Runner add_plan_command(CLI::App& app, const GlobalOptions& global) {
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
  auto args = std::make_shared<Args>();
  // Every core by default: users run `sappo plan` without the flag, and the plan does not
  // depend on the threads (docs/spec.md §8), only its time does.
  args->options.threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
  CLI::App* cmd =
      app.add_subcommand("plan",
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
  flags->add("--threads", args->options.threads, "threads", "rooms planned in parallel (default: the machine's cores)");
  cmd->add_option("--arcs", args->arcs, "arc variants allowed, degrees, e.g. 90 or 90,180")->capture_default_str();
  flags->name("arcs", "--arcs");
  flags->add_flag("--simplified", args->options.simplified, "simplified",
                  "the seed's simplified mode: beacon and emitter at one height, robot radius 0, "
                  "two-beacon coverage as the criterion");
  flags->add("--search-cell", args->options.search_cell_m, "search_cell_m", "grid the optimiser scores on, metres");
  CLI::Option* house_scale =
      flags->add("--px-per-m", args->maps.px_per_m, "px_per_m",
                 "scale of the house maps, pixels per metre (default: 50, or the largest that fits)");
  CLI::Option* room_scale =
      flags->add("--room-px-per-m", args->maps.room_px_per_m, "room_px_per_m",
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
  return [cmd, args, flags, house_scale, room_scale, &global]() -> int {
    if (!cmd->parsed()) return -1;
    auto inputs = load_plan_inputs(args->floorplan, args->keep);
    auto& plan = inputs.floorplan;
    apply_model(plan.system, args->model);
    planner::PlannerOptions options = args->options;
    options.keep = std::move(inputs.keep);
    if (args->cover == "routes") {
      options.cover = planner::PlannerOptions::Cover::routes;
    } else if (args->cover != "area") {
      throw UsageError("--cover: must be area or routes, got '" + geometry::printable(args->cover) + "'");
    }
    options.target = args->target.value_or(plan.system.target_fraction);
    options.arcs = parse_arcs(args->arcs);
    check_options(options, *flags);
    const planner::PowerModel& power = args->power;
    check_options(power, *flags);
    render::PlanMapOptions map_options = args->maps;
    map_options.include_outdoor = options.include_outdoor;
    check_options(map_options, *flags);
    // A scale the user set is kept: the maps it cannot draw are said now, before the planning.
    check_map_scales(plan, map_options, house_scale->count() > 0, room_scale->count() > 0);

    // The final grid is the finer of the planner's two.
    check_grid_cells(plan, std::min(options.final_cell_m, options.search_cell_m),
                     args->floorplan.empty() ? kBuiltinHouse : args->floorplan);
    check_nothing_to_plan(plan, options, args->floorplan.empty() ? kBuiltinHouse : args->floorplan);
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
    const std::string source = args->floorplan.empty() ? kBuiltinHouse : args->floorplan;
    const bool no_route = std::none_of(result.routes.begin(), result.routes.end(),
                                       [](const coverage::RoomRoutes& r) { return !r.routes.empty(); });
    if (result.beacons.empty() && options.cover == planner::PlannerOptions::Cover::routes && no_route) {
      throw UsageError(source +
                       ": no room has a circulation route (an open doorway the robot fits through, or a "
                       "station): nothing to cover with --cover routes; add `stations` or `routes`, or plan "
                       "the floor (--cover area)");
    }
    if (result.beacons.empty()) {
      throw UsageError(source +
                       ": no room has a wall stretch where a beacon may hang and localize "
                       "(openings, no_mount stretches and tall obstacles cover the walls): nothing planned");
    }
    std::optional<planner::ModelComparison> comparison;
    double other_seconds = 0.0;
    if (args->compare_models) {
      bar.update(1.0, "planning under the other model");
      geometry::FloorPlan other_plan = plan;
      other_plan.system.hearing_model = plan.system.hearing_model == "beam" ? "sector" : "beam";
      const auto other_started = std::chrono::steady_clock::now();
      const auto other = planner::plan_house(other_plan, options);
      other_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - other_started).count();
      comparison = planner::compare_models(result, other);
    }
    const auto outputs =
        planner::plan_outputs(result, source, SAPPO_VERSION, power, comparison ? &*comparison : nullptr);
    out.add_in(
        out_dir,
        {{"plan.json", outputs.plan_json}, {"report.md", outputs.report_md}, {"beacons.json", outputs.beacons_json}});
    // The maps and the firmware follow from the plan. One that cannot be made (the firmware's
    // refusal of more beacons than radio ids, a map that cannot be drawn) must not cost the
    // plan: the rest is written without it, and the message says what is missing and why.
    std::vector<std::string> missing;  // "maps/: why"
    std::string internal;              // a render backend failure: a bug, exit 1 after saving
    std::size_t map_count = 0;
    bar.update(1.0, "drawing the maps");
    if (lines) std::fprintf(stderr, "drawing the maps and writing the firmware\n");
    const coverage::Scene scene(result.floorplan);
    for (const auto& room : result.routes) {
      for (const auto& route : room.routes) map_options.routes.push_back(route.points);
    }
    for (const auto& point : result.house_plan.curve) {
      map_options.curve.push_back({point.beacons, point.localizable_fraction, point.localizable_m2});
    }
    map_options.target = options.target;
    const auto maps = render::render_plan_maps(scene, result.beacons, result.exact, result.grid, map_options);
    for (const auto& note : maps.notes) std::cerr << "sappo: note: " << in_out("maps") << "/" << note << "\n";
    for (const auto& name : maps.left_out) {
      std::error_code ec;
      if (std::filesystem::exists(in_out("maps") + "/" + name, ec)) {
        std::cerr << "sappo: note: " << in_out("maps") << "/" << name << " is from an earlier run, not this plan\n";
      }
    }
    if (maps.ok()) {
      for (auto& [name, bytes] : maps.named_bytes()) out.add(in_out("maps") + "/" + name, std::move(bytes));
      map_count = maps.files.size() / 2;
    } else if (maps.failure == render::RenderedMap::Failure::backend) {
      internal = maps.error;
    }
    if (!maps.ok()) missing.push_back("maps/ (" + maps.error + ")");
    std::size_t firmware_count = 0;
    firmware_config::FirmwareOptions firmware;
    firmware.tool_version = SAPPO_VERSION;
    firmware.plan_label = args->out + "/plan.json";
    const auto headers =
        firmware_config::generate_firmware(planner::plan_file(result, source, SAPPO_VERSION), firmware);
    for (const auto& w : headers.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
    if (headers.ok()) {
      for (const auto& [name, text] : *headers.value) out.add(in_out("firmware") + "/" + name, text);
      firmware_count = headers.value->size();
    } else {
      missing.push_back("firmware/ (" + headers.error->str() + ")");
    }
    bar.done();
    // The summary comes before the files are written: if they cannot be, the user still sees
    // what the plan was.
    if (!global.quiet) print_summary(result, seconds);
    if (!global.quiet) {
      if (comparison) {
        std::size_t other_count = 0;
        for (const auto& r : comparison->rooms)
          other_count += r.beacons[result.floorplan.system.hearing_model == "beam" ? 0 : 1];
        std::fprintf(stderr, "other model: %zu beacons, planned in %.1f s (comparison in report.md)\n", other_count,
                     other_seconds);
      }
    }
    try {
      out.commit();
    } catch (const UsageError& e) {
      throw UsageError(std::string(e.what()) + (global.quiet ? "; the plan" : "; the plan summarised above") +
                       " is not saved: the same command (same --seed) plans it again once the files can be written");
    }
    if (!missing.empty()) {
      std::string what;
      for (const auto& m : missing) {
        what += (what.empty() ? "" : "; ") + m;
        std::error_code ec;
        if (std::filesystem::exists(in_out(m.substr(0, m.find('/')).c_str()), ec))
          what += ", the files already there are from an earlier run";
      }
      const std::string message = out_dir + ": wrote plan.json, report.md, beacons.json" +
                                  (map_count ? std::string(" and maps/") : std::string()) +
                                  (firmware_count ? std::string(" and firmware/") : std::string()) +
                                  "; not written: " + what;
      if (!internal.empty()) throw std::runtime_error(message);
      throw UsageError(message);
    }
    if (!global.quiet) {
      std::fprintf(
          stderr, "wrote %s/: plan.json, report.md, beacons.json, %zu maps in maps/, %zu firmware files in firmware/\n",
          out_dir.c_str(), map_count, firmware_count);
    }
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(20, add_plan_command);

}  // namespace sappo::cli
