#include "house_cells.hpp"

#include <algorithm>
#include <cmath>

namespace sappo::planner::detail {
namespace {

constexpr int kBucketCells = 64;

std::int64_t key(int i, int j) {
  return (static_cast<std::int64_t>(j) << 32) ^ static_cast<std::int64_t>(static_cast<std::uint32_t>(i));
}

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// A room's part of the lattice: its polygon's and its navigable region's box, as coverage_grid
// takes it (the navigable region reaches into thick-walled doorways).
geometry::Box room_box(const coverage::Scene& scene, std::size_t r) {
  geometry::Box box = scene.room_region(r).bounds();
  const Region& nav = scene.navigable(r);
  if (!nav.empty()) box.extend(nav.bounds());
  return box;
}

geometry::Box grid_box(const GridSpec& g) {
  if (g.size() == 0) return geometry::Box::none();
  return {{g.origin.x + g.i0 * g.cell, g.origin.y + g.j0 * g.cell},
          {g.origin.x + (g.i0 + g.nx) * g.cell, g.origin.y + (g.j0 + g.ny) * g.cell}};
}

}  // namespace

HouseCells::HouseCells(const coverage::Scene& scene, double cell_m) {
  lattice_ = coverage::grid_covering(scene.bounds(), cell_m);
  const std::size_t rooms = scene.room_count();
  std::vector<geometry::Box> boxes(rooms);
  for (std::size_t r = 0; r < rooms; ++r) boxes[r] = room_box(scene, r);
  parts_.resize(rooms);
  part_boxes_.resize(rooms);
  room_begin_.assign(rooms + 1, 0);
  // Pass 1: each room's own navigable cells, in room order, so that a room's ids are contiguous.
  std::vector<coverage::CellMask> navigable(rooms);
  for (std::size_t r = 0; r < rooms; ++r) {
    Part& part = parts_[r];
    part.grid = coverage::sub_grid(lattice_, boxes[r]);
    part_boxes_[r] = grid_box(part.grid);
    part.dense.assign(part.grid.size(), kNoCell);
    room_begin_[r] = static_cast<std::uint32_t>(centres_.size());
    if (part.grid.size() == 0) continue;
    coverage::CellMask mine = coverage::rasterize(scene.room_region(r), part.grid);
    navigable[r] = coverage::CellMask(part.grid.size());
    for (std::size_t q = 0; q < rooms; ++q) {
      if (!geometry::overlaps(boxes[q], part_boxes_[r])) continue;
      if (q < r && !scene.room_region(q).empty()) mine.subtract(coverage::rasterize(scene.room_region(q), part.grid));
      if (!scene.navigable(q).empty()) navigable[r].unite(coverage::rasterize(scene.navigable(q), part.grid));
    }
    for (int j = 0; j < part.grid.ny; ++j) {
      for (int i = 0; i < part.grid.nx; ++i) {
        const std::size_t local = part.grid.index(i, j);
        if (!mine.test(local) || !navigable[r].test(local)) continue;
        const auto id = static_cast<std::uint32_t>(centres_.size());
        part.dense[local] = id;
        centres_.push_back(part.grid.centre(i, j));
        room_of_.push_back(static_cast<std::int32_t>(r));
      }
    }
  }
  room_begin_[rooms] = static_cast<std::uint32_t>(centres_.size());
  // Pass 2: the navigable cells no room owns, and every part's view of its neighbours' cells
  // (a part's box may reach over a neighbour's floor: the same cell, the same id).
  for (std::size_t r = 0; r < rooms; ++r) {
    const GridSpec& g = parts_[r].grid;
    if (g.size() == 0) continue;
    for (int bj = floor_div(g.j0, kBucketCells); bj <= floor_div(g.j0 + g.ny - 1, kBucketCells); ++bj) {
      for (int bi = floor_div(g.i0, kBucketCells); bi <= floor_div(g.i0 + g.nx - 1, kBucketCells); ++bi) {
        buckets_[key(bi, bj)].push_back(static_cast<std::uint32_t>(r));
      }
    }
  }
  for (std::size_t r = 0; r < rooms; ++r) {
    Part& part = parts_[r];
    for (int j = 0; j < part.grid.ny; ++j) {
      for (int i = 0; i < part.grid.nx; ++i) {
        const std::size_t local = part.grid.index(i, j);
        if (part.dense[local] != kNoCell || !navigable[r].test(local)) continue;
        std::uint32_t id = find(part.grid.i0 + i, part.grid.j0 + j);
        if (id == kNoCell) {
          id = static_cast<std::uint32_t>(centres_.size());
          centres_.push_back(part.grid.centre(i, j));
          room_of_.push_back(-1);
        }
        part.dense[local] = id;
      }
    }
  }
}

std::uint32_t HouseCells::find(int i, int j) const {
  const auto it = buckets_.find(key(floor_div(i, kBucketCells), floor_div(j, kBucketCells)));
  if (it == buckets_.end()) return kNoCell;
  for (const std::uint32_t r : it->second) {
    const Part& part = parts_[r];
    const int li = i - part.grid.i0, lj = j - part.grid.j0;
    if (li < 0 || lj < 0 || li >= part.grid.nx || lj >= part.grid.ny) continue;
    const std::uint32_t id = part.dense[part.grid.index(li, lj)];
    if (id != kNoCell) return id;
  }
  return kNoCell;
}

std::uint32_t HouseCells::lookup(Vec2 p) const {
  const auto cell = lattice_.cell_of(p);
  if (!cell) return kNoCell;
  const int i = lattice_.i0 + static_cast<int>(*cell % static_cast<std::size_t>(lattice_.nx));
  const int j = lattice_.j0 + static_cast<int>(*cell / static_cast<std::size_t>(lattice_.nx));
  return find(i, j);
}

std::vector<std::uint32_t> HouseCells::cells_in(const Region& region) const {
  std::vector<std::uint32_t> out;
  if (region.empty()) return out;
  const geometry::Box bounds = region.bounds();
  for (std::size_t r = 0; r < parts_.size(); ++r) {
    const Part& part = parts_[r];
    if (part.grid.size() == 0 || !geometry::overlaps(bounds, part_boxes_[r])) continue;
    const GridSpec sub = coverage::sub_grid(part.grid, bounds);
    const coverage::CellMask mask = coverage::rasterize(region, sub);
    for (int j = 0; j < sub.ny; ++j) {
      for (int i = 0; i < sub.nx; ++i) {
        if (!mask.test(sub.index(i, j))) continue;
        const std::uint32_t id = part.dense[part.grid.index(sub.i0 - part.grid.i0 + i, sub.j0 - part.grid.j0 + j)];
        if (id != kNoCell) out.push_back(id);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace sappo::planner::detail
