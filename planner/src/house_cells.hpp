// The whole house's navigable cells on one lattice, numbered densely (internal header): what
// the house planner scores. Centres, ownership and navigability follow coverage_grid's rules
// bit for bit (the house lattice, a centre belongs to the first room that holds it, a cell is
// navigable when its centre is in any room's navigable region), so that a share counted here
// is the share the coverage report states on a grid of the same cell.
#pragma once

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "sappo/coverage/grid.hpp"
#include "sappo/coverage/scene.hpp"

namespace sappo::planner::detail {

using coverage::GridSpec;
using geometry::Region;
using geometry::Vec2;

inline constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();

class HouseCells {
 public:
  HouseCells(const coverage::Scene& scene, double cell_m);

  double cell_m() const { return lattice_.cell; }
  std::size_t size() const { return centres_.size(); }
  Vec2 centre(std::uint32_t c) const { return centres_[c]; }
  // The room that owns the cell, or −1 (navigable floor in a thick-walled doorway, beyond
  // every room's polygon: a mirror image may land there, but no room counts it).
  int room(std::uint32_t c) const { return room_of_[c]; }
  // A room's own navigable cells: contiguous ids, rooms in floor plan order.
  std::uint32_t room_begin(std::size_t r) const { return room_begin_[r]; }
  std::uint32_t room_end(std::size_t r) const { return room_begin_[r + 1]; }
  std::size_t room_count() const { return room_begin_.size() - 1; }
  // The navigable cell whose square holds p, or kNoCell.
  std::uint32_t lookup(Vec2 p) const;
  // The navigable cells whose centres a region holds, ascending.
  std::vector<std::uint32_t> cells_in(const Region& region) const;

 private:
  std::uint32_t find(int i, int j) const;  // lattice cell (i, j), counted from the origin

  struct Part {
    GridSpec grid;                     // the room's box on the lattice
    std::vector<std::uint32_t> dense;  // local index → cell id, or kNoCell
  };
  GridSpec lattice_;
  std::vector<Part> parts_;
  std::vector<geometry::Box> part_boxes_;
  // Lattice buckets of kBucketCells² cells → the parts whose grids meet them.
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> buckets_;
  std::vector<Vec2> centres_;
  std::vector<std::int32_t> room_of_;
  std::vector<std::uint32_t> room_begin_;
};

}  // namespace sappo::planner::detail
