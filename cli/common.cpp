#include "common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <system_error>

#include "commands.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::embedded {
const char* example_house();
const char* example_house_beacons();
}  // namespace sappo::embedded

namespace sappo::cli {
namespace {

template <class T>
T take(geometry::Result<T>&& loaded) {
  for (const auto& w : loaded.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
  if (!loaded.ok()) throw UsageError(loaded.error->str());
  return std::move(*loaded.value);
}

}  // namespace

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

void write_outputs(const std::string& dir,
                   const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    throw UsageError(dir + ": cannot create the output directory" +
                     (ec ? " (" + ec.message() + ")" : std::string()));
  }
  const std::string tag = ".sappo-tmp-" + std::to_string(::getpid());
  std::vector<std::pair<fs::path, fs::path>> staged;
  auto discard = [&] {
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, ec);
  };
  for (const auto& [name, bytes] : files) {
    const fs::path final_path = fs::path(dir) / name;
    fs::create_directories(final_path.parent_path(), ec);
    const fs::path tmp = final_path.string() + tag;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      discard();
      throw UsageError(final_path.string() + ": cannot be written");
    }
    staged.emplace_back(tmp, final_path);
  }
  for (const auto& [tmp, final_path] : staged) {
    fs::rename(tmp, final_path, ec);
    if (ec) {
      discard();
      throw UsageError(final_path.string() + ": cannot be written (" + ec.message() + ")");
    }
  }
}

void check_output_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw UsageError("-o: an output directory is required");
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) throw UsageError(dir + ": exists and is not a directory");
    if (::access(p.c_str(), W_OK) != 0) throw UsageError(dir + ": directory is not writable");
    return;
  }
  // The nearest existing ancestor must be a writable directory for create_directories.
  for (fs::path up = p.parent_path(); !up.empty(); up = up.parent_path()) {
    if (fs::exists(up, ec)) {
      if (!fs::is_directory(up, ec)) throw UsageError(dir + ": cannot be created: " + up.string() + " is not a directory");
      if (::access(up.c_str(), W_OK) != 0) throw UsageError(dir + ": cannot be created in " + up.string() + " (not writable)");
      return;
    }
    if (up == up.parent_path()) break;
  }
  throw UsageError(dir + ": cannot be created");
}

void write_output_file(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.filename().empty()) throw UsageError(path + ": not a file name");
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(parent)) throw UsageError(path + ": directory " + parent.string() + " does not exist");
  write_outputs(parent.string(), {{p.filename().string(), bytes}});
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
  return take(geometry::load_floorplan(path));
}

std::vector<geometry::Beacon> load_beacons_or_builtin(const std::string& path,
                                                      const geometry::FloorPlan& plan) {
  if (path.empty()) {
    return take(geometry::parse_beacons(embedded::example_house_beacons(), kBuiltinBeacons, plan));
  }
  return take(geometry::load_beacons(path, plan));
}

std::pair<geometry::FloorPlan, std::vector<geometry::Beacon>> load_house_and_beacons(
    const std::string& command, const std::string& floorplan_path, const std::string& beacons_path) {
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

geometry::PlanFile load_plan_file(const std::string& path) { return take(geometry::load_plan(path)); }

geometry::PlanFile load_plan_or_beacons(const std::string& path, const std::string& beacons_path) {
  if (beacons_path.empty()) return load_plan_file(path);
  geometry::PlanFile plan;
  plan.floorplan = take(geometry::load_floorplan(path));
  plan.beacons = take(geometry::load_beacons(beacons_path, plan.floorplan));
  plan.floorplan_file = path;
  return plan;
}

}  // namespace sappo::cli
