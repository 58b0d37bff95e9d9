// A deployment plan file (`sappo-plan`, version 1, docs/spec.md §8): the floor plan it was made
// for, every beacon with all fields filled, and the planner's findings. A plan is
// self-contained: the firmware, simulation and verification commands need nothing else.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/io.hpp"

namespace sappo::geometry {

struct PlanFile {
  FloorPlan floorplan;
  std::vector<Beacon> beacons;
  std::string floorplan_file;  // where the floor plan was read from, for the record
  std::string tool_version;    // the sappo version that wrote the plan
  // The planner's findings as JSON text, kept as read ("{}"/"[]" when absent): settings,
  // the coverage report of docs/spec.md §7, the per-room results and the doorway crossings.
  std::string settings_json = "{}";
  std::string coverage_json = "{}";
  std::string rooms_json = "[]";
  std::string doorways_json = "[]";
  // A whole-house plan's record (SPEC §18: its mode, the evidence, the routes' settings) and its
  // curve of the best share per beacon count; empty when the plan has none.
  std::string house_json;
  std::string house_curve_json;
};

// Reads and validates a plan: the embedded floor plan by every floor plan rule (paths start
// with "floorplan."), the beacons by every beacon rule against it.
Result<PlanFile> load_plan(const std::string& path);
Result<PlanFile> parse_plan(std::string_view text, const std::string& source);

// Writes a plan document (stable key order, two-space indent).
std::string plan_to_json(const PlanFile& plan);

}  // namespace sappo::geometry
