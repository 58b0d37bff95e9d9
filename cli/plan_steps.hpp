// The steps of `sappo plan` around the planner (plan_command.cpp runs them in order): the flags'
// checks, the maps and the firmware staged beside plan.json, the summary on stderr, and the
// commit that writes them or says what could not be made.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "flags.hpp"
#include "outputs.hpp"
#include "sappo/planner/planner.hpp"
#include "sappo/planner/report.hpp"
#include "sappo/render/maps.hpp"

namespace sappo::cli::plan_steps {

// "90,180" → {90, 180}; UsageError for anything else.
std::vector<double> parse_arcs(const std::string& text);

// --px-per-m and --room-px-per-m when given: every map they size must fit in a picture.
void check_map_scales(const geometry::FloorPlan& plan, const render::PlanMapOptions& maps, bool house, bool rooms);

// The planner's options from the flags (--cover, --target, --arcs and the bound ones), checked.
planner::PlannerOptions options_from(const planner::PlannerOptions& flagged, const std::string& cover,
                                     std::optional<double> target, const std::string& arcs,
                                     const geometry::FloorPlan& plan, const BoundFlags& flags);

// --compare-models: the same plan under the other hearing model, the two compared, and what
// to print of it after the summary.
struct OtherModel {
  planner::ModelComparison comparison;
  std::size_t beacons = 0;
  double seconds = 0.0;
};
OtherModel compare_with_other_model(const planner::PlanResult& result, const geometry::FloorPlan& plan,
                                    const planner::PlannerOptions& options);

// What the planner's result leaves to refuse: no beacon at all (no wall to hang one on, or no
// route to cover), said as the floor plan's error.
void check_planned(const planner::PlanResult& result, const planner::PlannerOptions& options,
                   const std::string& source);

// The table and the line `plan` prints on stderr: per room, then the house.
void print_summary(const planner::PlanResult& result, double seconds);

// The maps and the firmware, staged into `out` under DIR/maps and DIR/firmware. One that cannot
// be made (the firmware's refusal of more beacons than radio ids, a map that cannot be drawn)
// must not cost the plan: the rest is written without it, and `missing` says what and why.
struct Staged {
  std::size_t maps = 0, firmware = 0;
  std::vector<std::string> missing;  // "maps/ (why)"
  std::string internal;              // a render backend failure: a bug, exit 1 after saving
};
Staged stage_maps_and_firmware(OutputSet& out, const std::string& out_dir, const planner::PlanResult& result,
                               render::PlanMapOptions map_options, const planner::PlannerOptions& options,
                               const std::string& source);

// Writes everything staged; then, if something could not be made, says so (exit 2, or exit 1
// for a bug); else prints what was written unless quiet.
void commit(OutputSet& out, const Staged& staged, const std::string& out_dir, bool quiet);

}  // namespace sappo::cli::plan_steps
