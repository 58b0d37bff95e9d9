// The coverage grid's size checked before anything is allocated (exit 2 with the room, its
// area, the cells it needs and the limit), shared by the commands that build grids.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "common.hpp"
#include "sappo/coverage/coverage.hpp"

namespace sappo::cli {

// `remedy` says what the user can change (e.g. "use a coarser --cell").
inline void check_grid_size(const geometry::FloorPlan& plan, const std::optional<coverage::GridLimitError>& too_big,
                            double cell_m, const std::string& remedy) {
  if (!too_big) return;
  const auto& room = plan.rooms[too_big->room];
  char text[512];
  std::snprintf(text, sizeof text,
                "room \"%s\" (%.0f m²) needs %.3g grid cells of %g m (%.3g with the rooms before it), more "
                "than the limit of %zu cells over all rooms; %s",
                room.id.c_str(), too_big->area_m2, too_big->room_cells, cell_m, too_big->total_cells,
                too_big->limit, remedy.c_str());
  const std::string file = plan.source.empty() ? "floor plan" : plan.source;
  throw UsageError(file + ": rooms[" + std::to_string(too_big->room) + "]: " + text);
}

inline void check_grid_size(const coverage::Scene& scene, double cell_m, const std::string& remedy) {
  check_grid_size(scene.plan(), coverage::check_grid_cells(scene, cell_m), cell_m, remedy);
}

// Before the scene is built (the planner's grids are per room).
inline void check_grid_size(const geometry::FloorPlan& plan, double cell_m, const std::string& remedy) {
  check_grid_size(plan, coverage::check_grid_cells(plan, cell_m), cell_m, remedy);
}

}  // namespace sappo::cli
