// The mapping from a home's level to a floor plan (internal header), in three steps that share
// one context: rooms (rooms.cpp), doors and windows (openings.cpp), furniture, partition walls,
// outlets and beacons (furniture.cpp). docs/spec.md §13 states every rule.
#pragma once

#include <string>
#include <vector>

#include "model.hpp"
#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/sweethome/home.hpp"

namespace sappo::sweethome::detail {

using geometry::Region;
using geometry::Ring;

// Pieces of rooms smaller than this are slivers left by overlaps, not rooms (§13).
inline constexpr double kSliver_m2 = 0.25;

struct Context {
  explicit Context(const Home& h) : home(h) {}
  const Home& home;
  const Level* level = nullptr;  // null: a home without levels, everything is taken
  geometry::FloorPlan plan;
  std::vector<Region> regions;  // one per plan room, the same polygon
  ImportSummary summary;
  std::vector<geometry::Beacon> beacons;

  // Whether an element with this `level` attribute is on the imported level. An element
  // without one, in a home with levels, is on the lowest level (Sweet Home 3D's reading).
  bool on_level(const std::string& element_level) const;
  void leave_out(const Where& where, const std::string& why) { summary.left_out.push_back(where.text() + ": " + why); }
  // The floor plan's own limits (geometry/limits.hpp), checked as the mapping grows the plan, so
  // that going over names the element of the home that did it rather than a floor plan path.
  std::size_t vertices = 0;  // of every polygon so far
  void add_polygon(const Where& where, std::size_t n);
  void check_count(const Where& where, std::size_t n, std::size_t limit, const std::string& what) const;
  // Index of the plan room containing p (boundary included), or -1.
  int room_at(geometry::Vec2 p) const;
};

// The level to import (§13): by name or id, else the one with most room floor area.
const Level* choose_level(const Home& home, const ImportOptions& options);

// The footprint of a wall in floor plan coordinates (arcs as chords a few centimetres long).
Ring wall_footprint(const Wall& wall, const std::string& source);

void map_rooms(Context& ctx);
void map_doors_and_windows(Context& ctx);
void map_furniture(Context& ctx);

}  // namespace sappo::sweethome::detail
