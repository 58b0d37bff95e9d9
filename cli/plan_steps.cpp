#include "plan_steps.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "flags.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/planner/report.hpp"

namespace sappo::cli::plan_steps {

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

// The planner's options from the flags, checked: the defaults are the library's.
planner::PlannerOptions options_from(const planner::PlannerOptions& flagged, const std::string& cover,
                                     std::optional<double> target, const std::string& arcs,
                                     const geometry::FloorPlan& plan, const BoundFlags& flags) {
  planner::PlannerOptions options = flagged;
  if (cover == "routes") {
    options.cover = planner::PlannerOptions::Cover::routes;
  } else if (cover != "area") {
    throw UsageError("--cover: must be area or routes, got '" + geometry::printable(cover) + "'");
  }
  options.target = target.value_or(plan.system.target_fraction);
  options.arcs = parse_arcs(arcs);
  check_options(options, flags);
  return options;
}

// --compare-models: the same plan under the other hearing model, the two compared, and what
// to print of it after the summary.
OtherModel compare_with_other_model(const planner::PlanResult& result, const geometry::FloorPlan& plan,
                                    const planner::PlannerOptions& options) {
  geometry::FloorPlan other_plan = plan;
  other_plan.system.hearing_model = geometry::other_model(plan.system.hearing_model);
  const auto started = std::chrono::steady_clock::now();
  const auto other = planner::plan_house(other_plan, options);
  OtherModel out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.comparison = planner::compare_models(result, other);
  for (const auto& r : out.comparison.rooms)
    out.beacons += r.beacons[static_cast<std::size_t>(geometry::other_model(result.floorplan.system.hearing_model))];
  return out;
}

void check_planned(const planner::PlanResult& result, const planner::PlannerOptions& options,
                   const std::string& source) {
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
}

// The table and the line `plan` prints on stderr: per room, then the house.
void print_summary(const planner::PlanResult& result, double seconds) {
  const auto& house = result.house;
  const std::string model(geometry::to_string(result.floorplan.system.hearing_model));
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

namespace {

std::string in(const std::string& out_dir, const char* name) {
  return (std::filesystem::path(out_dir) / name).string();
}

}  // namespace

Staged stage_maps_and_firmware(OutputSet& out, const std::string& out_dir, const planner::PlanResult& result,
                               render::PlanMapOptions map_options, const planner::PlannerOptions& options,
                               const std::string& source) {
  Staged staged;
  const coverage::Scene scene(result.floorplan);
  for (const auto& room : result.routes) {
    for (const auto& route : room.routes) map_options.routes.push_back(route.points);
  }
  for (const auto& point : result.house_plan.curve) {
    map_options.curve.push_back({point.beacons, point.localizable_fraction, point.localizable_m2});
  }
  map_options.target = options.target;
  const std::string maps_dir = in(out_dir, "maps");
  const auto maps = render::render_plan_maps(scene, result.beacons, result.exact, result.grid, map_options);
  for (const auto& note : maps.notes) std::cerr << "sappo: note: " << maps_dir << "/" << note << "\n";
  for (const auto& name : maps.left_out) {
    std::error_code ec;
    if (std::filesystem::exists(maps_dir + "/" + name, ec)) {
      std::cerr << "sappo: note: " << maps_dir << "/" << name << " is from an earlier run, not this plan\n";
    }
  }
  if (maps.ok()) {
    for (auto& [name, bytes] : maps.named_bytes()) out.add(maps_dir + "/" + name, std::move(bytes));
    staged.maps = maps.files.size() / 2;
  } else if (maps.failure == render::RenderedMap::Failure::backend) {
    staged.internal = maps.error;
  }
  if (!maps.ok()) staged.missing.push_back("maps/ (" + maps.error + ")");
  firmware_config::FirmwareOptions firmware;
  firmware.tool_version = SAPPO_VERSION;
  firmware.plan_label = out_dir + "/plan.json";
  const auto headers = firmware_config::generate_firmware(planner::plan_file(result, source, SAPPO_VERSION), firmware);
  for (const auto& w : headers.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
  if (headers.ok()) {
    for (const auto& [name, text] : *headers.value) out.add(in(out_dir, "firmware") + "/" + name, text);
    staged.firmware = headers.value->size();
  } else {
    staged.missing.push_back("firmware/ (" + headers.error->str() + ")");
  }
  return staged;
}

void commit(OutputSet& out, const Staged& staged, const std::string& out_dir, bool quiet) {
  try {
    out.commit();
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()) + (quiet ? "; the plan" : "; the plan summarised above") +
                     " is not saved: the same command (same --seed) plans it again once the files can be written");
  }
  if (!staged.missing.empty()) {
    std::string what;
    for (const auto& m : staged.missing) {
      what += (what.empty() ? "" : "; ") + m;
      std::error_code ec;
      if (std::filesystem::exists(in(out_dir, m.substr(0, m.find('/')).c_str()), ec))
        what += ", the files already there are from an earlier run";
    }
    const std::string message = out_dir + ": wrote plan.json, report.md, beacons.json" +
                                (staged.maps ? std::string(" and maps/") : std::string()) +
                                (staged.firmware ? std::string(" and firmware/") : std::string()) +
                                "; not written: " + what;
    if (!staged.internal.empty()) throw std::runtime_error(message);
    throw UsageError(message);
  }
  if (!quiet) {
    std::fprintf(stderr,
                 "wrote %s/: plan.json, report.md, beacons.json, %zu maps in maps/, %zu firmware files in firmware/\n",
                 out_dir.c_str(), staged.maps, staged.firmware);
  }
}

}  // namespace sappo::cli::plan_steps
