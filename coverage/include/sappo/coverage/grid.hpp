// Regular grids over the floor plan and exact rasterisation of regions onto them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "sappo/geometry/region.hpp"

namespace sappo::coverage {

using geometry::Box;
using geometry::Vec2;

// Cell (i, j) covers [origin.x + (i0 + i)·cell, +cell) × [origin.y + (j0 + j)·cell, +cell) and
// is sampled at its centre. Origins are multiples of the cell size, so grids of one cell size
// line up; a part of a grid (sub_grid) keeps its origin and counts from (i0, j0), so that its
// centres are the whole grid's, bit for bit.
struct GridSpec {
  Vec2 origin;
  double cell = 0.02;
  int nx = 0;
  int ny = 0;
  int i0 = 0;
  int j0 = 0;

  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
  Vec2 centre(int i, int j) const { return {origin.x + ((i0 + i) + 0.5) * cell, origin.y + ((j0 + j) + 0.5) * cell}; }
  // The cell whose square contains p, if inside the grid.
  std::optional<std::size_t> cell_of(Vec2 p) const;
};

GridSpec grid_covering(const Box& box, double cell);

// The cells of `lattice` whose squares meet `box` (none outside the lattice).
GridSpec sub_grid(const GridSpec& lattice, const Box& box);

// One bit per grid cell.
class CellMask {
 public:
  CellMask() = default;
  explicit CellMask(std::size_t cells) : words_((cells + 63) / 64, 0) {}
  bool test(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  void set(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  void set_range(std::size_t begin, std::size_t end);  // [begin, end)
  // Cell by cell with a mask of the same grid.
  void unite(const CellMask& other) {
    for (std::size_t w = 0; w < words_.size() && w < other.words_.size(); ++w) words_[w] |= other.words_[w];
  }
  void subtract(const CellMask& other) {
    for (std::size_t w = 0; w < words_.size() && w < other.words_.size(); ++w) words_[w] &= ~other.words_[w];
  }
  std::size_t count() const;
  bool empty() const { return words_.empty(); }

 private:
  std::vector<std::uint64_t> words_;
};

// Cells whose centre lies inside the region (non-zero winding; a centre exactly on an edge
// is decided by the half-open scanline rule, so adjacent regions never both claim it).
CellMask rasterize(const geometry::Region& region, const GridSpec& grid);

}  // namespace sappo::coverage
