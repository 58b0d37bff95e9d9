#include "common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <map>
#include <system_error>

#include "commands.hpp"
#include "sappo/sweethome/home.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::embedded {
const char* example_house();
const char* example_house_beacons();
}  // namespace sappo::embedded

namespace sappo::cli {
namespace {

GlobalOptions& globals() {
  static GlobalOptions options;
  return options;
}

// The one place a home becomes a floor plan for the commands: imported, summarised on stderr.
sweethome::ImportedHome import_home_file(const std::string& path) {
  sweethome::ImportOptions options;
  options.level = globals().level;
  auto home = take(sweethome::import_home(path, options));
  if (!globals().quiet) std::cerr << path << ": " << home.summary.text();
  return home;
}

// A home's own beacons, checked by the beacon rules against the floor plan imported with them.
std::vector<geometry::Beacon> home_beacons(const std::string& path, const sweethome::ImportedHome& home) {
  if (home.beacons.empty()) {
    throw UsageError(path +
                     ": holds no sappo beacons (pieces named \"... sappo beacon\"): give --beacons BEACONS, "
                     "or export a plan into it with sappo export");
  }
  return take(
      geometry::parse_beacons(geometry::beacons_to_json(home.beacons), path + " (its sappo beacons)", home.plan));
}

}  // namespace

void set_global_options(const GlobalOptions& global) { globals() = global; }

namespace {
std::map<int, CommandFactory>& registry() {
  static std::map<int, CommandFactory> commands;
  return commands;
}
}  // namespace

bool register_command(int order, CommandFactory add) {
  registry()[order] = add;
  return true;
}

std::vector<CommandEntry> registered_commands() {
  std::vector<CommandEntry> out;
  for (const auto& [order, add] : registry()) out.push_back({order, add});
  return out;
}

Progress::Progress(const GlobalOptions& global, std::string what)
    : enabled_(!global.quiet && ::isatty(STDERR_FILENO)), what_(std::move(what)) {}

Progress::~Progress() { done(); }

void Progress::update(double fraction, const std::string& detail) {
  if (!enabled_) return;
  const int width = 30;
  const int filled = std::clamp(static_cast<int>(fraction * width + 0.5), 0, width);
  std::fprintf(stderr, "\r%s [%s%s] %3d%% %-40.40s", what_.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), static_cast<int>(fraction * 100 + 0.5),
               geometry::printable(detail).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::done() {
  if (enabled_ && drawn_) {
    std::fprintf(stderr, "\n");
    drawn_ = false;
  }
}

void check_grid_cells(const geometry::FloorPlan& plan, double cell_m, const std::string& what) {
  double cells = 0.0;
  double widest = 0.0;
  std::string widest_room;
  for (const auto& room : plan.rooms) {
    const auto box = geometry::bounds_of(room.polygon);
    cells += (std::ceil((box.max.x - box.min.x) / cell_m) + 1.0) * (std::ceil((box.max.y - box.min.y) / cell_m) + 1.0);
    const double span = std::max(box.max.x - box.min.x, box.max.y - box.min.y);
    if (span > widest) {
      widest = span;
      widest_room = room.id;
    }
  }
  if (cells > geometry::limits::kMaxGridCells) {
    // A house drawn in millimetres is the usual way to get here.
    const std::string hint = widest > 1000.0 ? "; room '" + widest_room + "' spans " + geometry::general(widest, 4) +
                                                   " m: are the coordinates in metres?"
                                             : "";
    throw UsageError(what + ": the grid of " + geometry::general(cell_m * 100.0) + " cm cells over the rooms " +
                     geometry::limits::over_limit("cells", cells, geometry::limits::kMaxGridCells) + hint);
  }
}

geometry::FloorPlan load_floorplan_or_builtin(const std::string& path) {
  if (path.empty()) return take(geometry::parse_floorplan(embedded::example_house(), kBuiltinHouse));
  if (sweethome::is_home_file(path)) return import_home_file(path).plan;
  return take(geometry::load_floorplan(path));
}

std::vector<geometry::Beacon> load_beacons_or_builtin(const std::string& path, const geometry::FloorPlan& plan) {
  if (path.empty()) {
    return take(geometry::parse_beacons(embedded::example_house_beacons(), kBuiltinBeacons, plan));
  }
  return take(geometry::load_beacons(path, plan));
}

std::pair<geometry::FloorPlan, std::vector<geometry::Beacon>> load_house_and_beacons(const std::string& command,
                                                                                     const std::string& floorplan_path,
                                                                                     const std::string& beacons_path) {
  if (!floorplan_path.empty() && sweethome::is_home_file(floorplan_path)) {
    auto home = import_home_file(floorplan_path);
    auto beacons = beacons_path.empty() ? home_beacons(floorplan_path, home)
                                        : take(geometry::load_beacons(beacons_path, home.plan));
    return {std::move(home.plan), std::move(beacons)};
  }
  if (!floorplan_path.empty() && beacons_path.empty()) {
    throw UsageError(command + ": --beacons BEACONS is required with a floor plan");
  }
  if (floorplan_path.empty() && !beacons_path.empty()) {
    throw UsageError(command + ": --beacons needs the FLOORPLAN they belong to");
  }
  auto plan = load_floorplan_or_builtin(floorplan_path);
  auto beacons = load_beacons_or_builtin(beacons_path, plan);
  return {std::move(plan), std::move(beacons)};
}

PlanInputs load_plan_inputs(const std::string& floorplan_path, const std::string& keep_path) {
  PlanInputs in;
  std::optional<sweethome::ImportedHome> home;
  if (!floorplan_path.empty() && sweethome::is_home_file(floorplan_path)) {
    home = import_home_file(floorplan_path);
    in.floorplan = home->plan;
  } else {
    in.floorplan = load_floorplan_or_builtin(floorplan_path);
  }
  const std::string source = floorplan_path.empty() ? std::string(kBuiltinHouse) : floorplan_path;
  if (keep_path.empty()) {
    if (home && !home->beacons.empty() && !globals().quiet) {
      std::cerr << "sappo: note: " << floorplan_path << " holds " << home->beacons.size()
                << " sappo beacons of an earlier plan; they are not kept: --keep " << floorplan_path
                << " plans around them\n";
    }
    return in;
  }
  if (sweethome::is_home_file(keep_path)) {
    std::error_code ec;
    const bool same = home && std::filesystem::equivalent(keep_path, floorplan_path, ec);
    const sweethome::ImportedHome kept_home = same ? *home : import_home_file(keep_path);
    if (kept_home.beacons.empty()) {
      throw UsageError("--keep " + keep_path +
                       ": holds no sappo beacons (pieces named \"... sappo beacon\"): "
                       "give the home an earlier plan was exported into, or a sappo-beacons file");
    }
    // Placed by the rules in the floor plan being planned, not the one they came with.
    in.keep = take(geometry::parse_beacons(geometry::beacons_to_json(kept_home.beacons),
                                           keep_path + " (its sappo beacons, in " + source + ")", in.floorplan));
  } else {
    in.keep = take(geometry::load_beacons(keep_path, in.floorplan));
  }
  if (in.keep.empty())
    throw UsageError("--keep " + keep_path + ": holds no beacons; leave --keep out to plan from nothing");
  return in;
}

geometry::PlanFile load_plan_file(const std::string& path) { return take(geometry::load_plan(path)); }

geometry::PlanFile load_plan_or_beacons(const std::string& path, const std::string& beacons_path) {
  if (sweethome::is_home_file(path)) {
    auto home = import_home_file(path);
    geometry::PlanFile plan;
    plan.beacons =
        beacons_path.empty() ? home_beacons(path, home) : take(geometry::load_beacons(beacons_path, home.plan));
    plan.floorplan = std::move(home.plan);
    plan.floorplan_file = path;
    return plan;
  }
  if (beacons_path.empty()) return load_plan_file(path);
  geometry::PlanFile plan;
  plan.floorplan = take(geometry::load_floorplan(path));
  plan.beacons = take(geometry::load_beacons(beacons_path, plan.floorplan));
  plan.floorplan_file = path;
  return plan;
}

}  // namespace sappo::cli
