// The coverage engine against SPEC §3 evaluated point by point.
//
// The engine builds exact regions (CGAL visibility, obstacle shadows, Clipper booleans) and
// rasterises them for the grid figures. The reference here samples a jittered fine grid and
// asks, at every sample, the definition itself: inside the room, at robot_radius_m from its
// walls (worked out here from the openings, not by geometry::room_walls) and obstacles,
// heard by Scene::hears (ray casting), HDOP and the mirror image computed here again.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene_generator.hpp"

namespace sappo::test {

struct DifferentialOptions {
  double cell_m = 0.025;  // reference sample spacing; each sample jittered within its cell
  // An exact area agrees when within area_relative of itself or area_absolute_m2, whichever
  // is larger (the bar). The reference's own error: about 0.3·cell²·sqrt(perimeter/cell),
  // 0.007 m² for a 40 m boundary at 2.5 cm, so a real disagreement stands out.
  double area_relative = 0.015;
  double area_absolute_m2 = 0.05;
  // The grid's localizable share (2 cm cells) against the samples' share.
  double share_tolerance = 0.02;
  // Samples this close to an exact region's edge may go either way (arcs are chords at most
  // 0.09 mm inside the true circle at 9 m; offsets' arcs 0.01 mm).
  double boundary_band_m = 1e-3;
  // Shares are compared only where the room has this much navigable area.
  double min_share_area_m2 = 0.5;
};

struct RoomComparison {
  std::string room;
  double navigable_exact = 0.0, navigable_reference = 0.0;
  double covered_exact[3] = {0, 0, 0}, covered_reference[3] = {0, 0, 0};
  double share_grid = 0.0, share_reference = 0.0;
};

struct DifferentialResult {
  std::vector<RoomComparison> rooms;
  std::vector<std::string> problems;  // empty when the engine agrees with the definition
  long samples = 0;
  long region_mismatches = 0;  // samples farther than the band from an edge, judged differently
  bool ok() const { return problems.empty(); }
};

DifferentialResult compare_with_definition(const GeneratedScene& scene, const DifferentialOptions& options = {});

}  // namespace sappo::test
