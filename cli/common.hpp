// Shared pieces of the `sappo` commands: errors that map to exit codes, input loading with
// messages on stderr, and the built-in example house.
#pragma once

#include <stdexcept>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "outputs.hpp"  // OutputSet: every command writes through it

namespace sappo::cli {

// Bad input or usage: the message goes to stderr and the tool exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Global flags every command sees.
struct GlobalOptions {
  bool quiet = false;
  std::string level;  // --level: the level of a Sweet Home 3D home to import
};

// Makes the global flags known to the loaders below (main calls it once after parsing).
void set_global_options(const GlobalOptions& global);

// The value of a library's Result: its warnings on stderr, its error the user's (exit 2).
template <class T>
T take(geometry::Result<T>&& loaded) {
  for (const auto& w : loaded.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
  if (!loaded.ok()) throw UsageError(loaded.error->str());
  return std::move(*loaded.value);
}

// Loads a floor plan, or the built-in example house when `path` is empty. Warnings go to
// stderr; an error throws UsageError with the file, JSON path and rule. A Sweet Home 3D home
// (.sh3d, .sh3x, Home.xml) is imported on the fly (--level chooses its level), with the import's
// summary on stderr: every command taking a FLOORPLAN takes a home through here.
geometry::FloorPlan load_floorplan_or_builtin(const std::string& path);
std::vector<geometry::Beacon> load_beacons_or_builtin(const std::string& path, const geometry::FloorPlan& plan);
// FLOORPLAN and --beacons together, or neither (the built-in house with its example beacons):
// the pair `command` (coverage, render) works on. One without the other is a usage error,
// except for a home holding sappo beacons (an exported plan), whose beacons are used.
std::pair<geometry::FloorPlan, std::vector<geometry::Beacon>> load_house_and_beacons(const std::string& command,
                                                                                     const std::string& floorplan_path,
                                                                                     const std::string& beacons_path);
// What `plan` works on: the floor plan (or the built-in house) and the beacons already on the
// wall that --keep names: a sappo-beacons file placed in that floor plan, or a home holding
// sappo beacons (an earlier plan exported into it; FLOORPLAN itself may be it). A home given as
// FLOORPLAN whose sappo beacons --keep does not name gets a note on stderr that they are not kept.
struct PlanInputs {
  geometry::FloorPlan floorplan;
  std::vector<geometry::Beacon> keep;
};
PlanInputs load_plan_inputs(const std::string& floorplan_path, const std::string& keep_path);
// Loads a sappo-plan file the same way.
geometry::PlanFile load_plan_file(const std::string& path);
// What the firmware, simulate and verify commands work on: a sappo-plan file, or (when
// `beacons_path` is given) a sappo-floorplan file with a sappo-beacons file placed in it, or a
// home with the sappo beacons an export put into it (or with --beacons).
geometry::PlanFile load_plan_or_beacons(const std::string& path, const std::string& beacons_path);

// The grid of `cell_m` over the rooms of `plan` stays within limits::kMaxGridCells, counted on
// the rooms' own extents before any grid is made; `what` names what set the cell (a flag and
// its value, or the floor plan when the grid is the tool's own).
void check_grid_cells(const geometry::FloorPlan& plan, double cell_m, const std::string& what);

// Progress on stderr, shown only when stderr is a terminal and --quiet is not given.
class Progress {
 public:
  Progress(const GlobalOptions& global, std::string what);
  ~Progress();
  void update(double fraction, const std::string& detail);
  void done();

 private:
  bool enabled_;
  std::string what_;
  bool drawn_ = false;
};

// Name the built-in example uses in messages.
inline constexpr const char* kBuiltinHouse = "(built-in example house)";
inline constexpr const char* kBuiltinBeacons = "(built-in example beacons)";

}  // namespace sappo::cli
