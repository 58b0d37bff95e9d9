// The per-cell figures, room by room: each room's cells live on its own part of the house's
// lattice, so memory and time follow the rooms' areas, never the house's bounding box (a 1 m
// room a kilometre away costs what a 1 m room costs). Centres are those of the house grid,
// bit for bit, so the figures are those a dense house grid gives.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "sappo/coverage/coverage.hpp"

namespace sappo::coverage {
namespace {

// Buckets of the lookup from a house cell to the rooms whose part of the grid holds it.
constexpr int kBucketCells = 64;

std::int64_t bucket_key(int bi, int bj) {
  return (static_cast<std::int64_t>(bj) << 32) ^ static_cast<std::int64_t>(static_cast<std::uint32_t>(bi));
}

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The room's part of the house lattice: its region's and its navigable region's box (the
// navigable region reaches into thick-walled doorways, beyond the room's polygon).
Box room_box(const Scene& scene, std::size_t r) {
  Box box = scene.room_region(r).bounds();
  const Region& nav = scene.navigable(r);
  if (!nav.empty()) {
    const Box nb = nav.bounds();
    box.extend(nb.min);
    box.extend(nb.max);
  }
  return box;
}

// The squares a grid's cells cover.
Box grid_box(const GridSpec& g) {
  if (g.size() == 0) return Box::none();
  return {{g.origin.x + g.i0 * g.cell, g.origin.y + g.j0 * g.cell},
          {g.origin.x + (g.i0 + g.nx) * g.cell, g.origin.y + (g.j0 + g.ny) * g.cell}};
}

}  // namespace

GridSpec sub_grid(const GridSpec& lattice, const Box& box) {
  GridSpec g;
  g.origin = lattice.origin;
  g.cell = lattice.cell;
  if (box.empty() || lattice.size() == 0) return g;
  // Lattice cells whose square meets the box, within the lattice.
  const double fi0 = std::floor((box.min.x - lattice.origin.x) / lattice.cell) - lattice.i0;
  const double fj0 = std::floor((box.min.y - lattice.origin.y) / lattice.cell) - lattice.j0;
  const double fi1 = std::floor((box.max.x - lattice.origin.x) / lattice.cell) - lattice.i0 + 1;
  const double fj1 = std::floor((box.max.y - lattice.origin.y) / lattice.cell) - lattice.j0 + 1;
  const int i0 = static_cast<int>(std::clamp(fi0, 0.0, static_cast<double>(lattice.nx)));
  const int j0 = static_cast<int>(std::clamp(fj0, 0.0, static_cast<double>(lattice.ny)));
  const int i1 = static_cast<int>(std::clamp(fi1, 0.0, static_cast<double>(lattice.nx)));
  const int j1 = static_cast<int>(std::clamp(fj1, 0.0, static_cast<double>(lattice.ny)));
  if (i1 <= i0 || j1 <= j0) return g;
  g.i0 = lattice.i0 + i0;
  g.j0 = lattice.j0 + j0;
  g.nx = i1 - i0;
  g.ny = j1 - j0;
  return g;
}

namespace {

// Counted in doubles over each room's box, a cell of margin each side (a kilometre room at a
// millimetre overflows nothing): never less than the part the room's grid gets.
template <class BoxOf, class AreaOf>
std::optional<GridLimitError> check_cells(std::size_t rooms, BoxOf box_of, AreaOf area_of, double cell_m,
                                          std::size_t limit) {
  double total = 0.0;
  for (std::size_t r = 0; r < rooms; ++r) {
    const Box b = box_of(r);
    if (b.empty()) continue;
    const double here =
        (std::floor((b.max.x - b.min.x) / cell_m) + 2.0) * (std::floor((b.max.y - b.min.y) / cell_m) + 2.0);
    total += here;
    if (total > static_cast<double>(limit)) return GridLimitError{r, area_of(r), here, total, limit};
  }
  return std::nullopt;
}

}  // namespace

std::optional<GridLimitError> check_grid_cells(const Scene& scene, double cell_m, std::size_t limit) {
  return check_cells(
      scene.room_count(), [&](std::size_t r) { return room_box(scene, r); },
      [&](std::size_t r) { return scene.room_region(r).area(); }, cell_m, limit);
}

std::optional<GridLimitError> check_grid_cells(const geometry::FloorPlan& plan, double cell_m, std::size_t limit) {
  return check_cells(
      plan.rooms.size(), [&](std::size_t r) { return geometry::bounds_of(plan.rooms[r].polygon); },
      [&](std::size_t r) { return std::abs(geometry::signed_area(plan.rooms[r].polygon)); }, cell_m, limit);
}

void CoverageGrid::build_index() {
  buckets_.clear();
  for (std::size_t t = 0; t < rooms.size(); ++t) {
    const GridSpec& g = rooms[t].grid;
    if (g.size() == 0) continue;
    const int bi0 = floor_div(g.i0, kBucketCells), bi1 = floor_div(g.i0 + g.nx - 1, kBucketCells);
    const int bj0 = floor_div(g.j0, kBucketCells), bj1 = floor_div(g.j0 + g.ny - 1, kBucketCells);
    for (int bj = bj0; bj <= bj1; ++bj) {
      for (int bi = bi0; bi <= bi1; ++bi) buckets_[bucket_key(bi, bj)].push_back(static_cast<std::uint32_t>(t));
    }
  }
}

const std::vector<std::uint32_t>* CoverageGrid::candidates(int i, int j) const {
  const auto it = buckets_.find(bucket_key(floor_div(i, kBucketCells), floor_div(j, kBucketCells)));
  return it == buckets_.end() ? nullptr : &it->second;
}

CoverageGrid::Cell CoverageGrid::at(std::size_t cell) const {
  Cell out;
  if (grid.nx <= 0 || cell >= grid.size()) return out;
  const int i = grid.i0 + static_cast<int>(cell % static_cast<std::size_t>(grid.nx));
  const int j = grid.j0 + static_cast<int>(cell / static_cast<std::size_t>(grid.nx));
  const auto* list = candidates(i, j);
  if (!list) return out;
  for (const std::uint32_t t : *list) {
    const RoomCells& rc = rooms[t];
    const int li = i - rc.grid.i0, lj = j - rc.grid.j0;
    if (li < 0 || lj < 0 || li >= rc.grid.nx || lj >= rc.grid.ny) continue;
    const std::size_t k = rc.grid.index(li, lj);
    // Every room's part knows the house's navigable cells within it; only the owner the rest.
    out.navigable = out.navigable || rc.navigable.test(k);
    if (!rc.mine.test(k)) continue;
    out.room = static_cast<int>(rc.room);
    out.navigable = rc.navigable.test(k);
    out.count = rc.count[k];
    out.hdop = rc.hdop[k];
    out.ambiguous = rc.ambiguous[k] != 0;
    out.localizable = rc.localizable[k] != 0;
    return out;
  }
  return out;
}

CoverageGrid coverage_grid(const Scene& scene, std::span<const Beacon> beacons, std::span<const Region> beacon_regions,
                           double cell_m, std::optional<std::size_t> only_room) {
  if (const auto too_big = check_grid_cells(scene, cell_m)) {
    // The commands check first and say so (exit 2); reaching this is a caller's bug.
    throw std::length_error("coverage grid: " + std::to_string(too_big->total_cells) + " cells exceed the limit");
  }
  CoverageGrid g;
  g.grid = grid_covering(scene.bounds(), cell_m);
  const std::size_t rooms = scene.room_count();
  std::vector<Box> boxes(rooms);
  for (std::size_t r = 0; r < rooms; ++r) boxes[r] = room_box(scene, r);
  g.rooms.resize(rooms);
  // Which rooms to fill: all, or the one asked for. Its beacons' mirror images may fall in
  // other rooms they reach: those rooms' navigable cells are needed too.
  auto wanted = [&](std::size_t r) { return !only_room || *only_room == r; };
  Box reach = only_room ? boxes[*only_room] : Box::none();
  if (only_room) {
    for (const auto& region : beacon_regions) {
      if (!region.empty()) reach.extend(region.bounds());
    }
  }
  // A part's cells: its room's (less those of earlier rooms, which own a centre on a shared
  // edge) and the navigable ones of every room whose box meets the part.
  std::vector<std::uint8_t> filled(rooms, 0);
  auto fill = [&](std::size_t r) {
    RoomCells& rc = g.rooms[r];
    filled[r] = 1;
    const std::size_t cells = rc.grid.size();
    rc.navigable = CellMask(cells);
    if (!wanted(r)) {
      rc.mine = CellMask(cells);
    } else {
      rc.mine = rasterize(scene.room_region(r), rc.grid);
    }
    if (cells == 0) return;
    const Box part = grid_box(rc.grid);
    for (std::size_t q = 0; q < rooms; ++q) {
      // Any centre of this part inside room q lies in both boxes.
      if (!geometry::overlaps(boxes[q], part)) continue;
      if (wanted(r) && q < r && !scene.room_region(q).empty())
        rc.mine.subtract(rasterize(scene.room_region(q), rc.grid));
      if (!scene.navigable(q).empty()) rc.navigable.unite(rasterize(scene.navigable(q), rc.grid));
    }
  };
  for (std::size_t r = 0; r < rooms; ++r) {
    RoomCells& rc = g.rooms[r];
    rc.room = r;
    rc.grid.origin = g.grid.origin;
    rc.grid.cell = cell_m;
    const bool needed = wanted(r) || geometry::overlaps(boxes[r], reach);
    if (!needed) continue;
    rc.grid = sub_grid(g.grid, boxes[r]);
    if (!wanted(r)) continue;  // its navigable cells only if a mirror image falls there
    fill(r);
    const std::size_t cells = rc.grid.size();
    rc.count.assign(cells, 0);
    rc.hdop.assign(cells, std::numeric_limits<float>::infinity());
    rc.ambiguous.assign(cells, 0);
    rc.localizable.assign(cells, 0);
  }
  g.build_index();

  // Hearing masks per (room part, beacon), made when first needed: a mirror image may fall in
  // a neighbour's part. A beacon whose region misses a part's box hears none of its cells.
  // The regions' boxes once: a mirror image's check asks per cell, and a region of a room drawn
  // with thousands of walls takes as many steps to bound.
  std::map<std::pair<std::size_t, std::size_t>, CellMask> masks;
  std::vector<Box> region_boxes(beacon_regions.size());
  for (std::size_t b = 0; b < beacon_regions.size(); ++b) {
    if (!beacon_regions[b].empty()) region_boxes[b] = beacon_regions[b].bounds();
  }
  auto mask_of = [&](std::size_t part, std::size_t b) -> const CellMask* {
    const GridSpec& pg = g.rooms[part].grid;
    const Region& region = beacon_regions[b];
    if (region.empty() || pg.size() == 0 || !geometry::overlaps(region_boxes[b], grid_box(pg))) return nullptr;
    auto [it, fresh] = masks.try_emplace({part, b});
    if (fresh) it->second = rasterize(region, pg);
    return &it->second;
  };

  const double ze = scene.system().emitter_height_m;
  const double hdop_max = scene.system().hdop_max;
  std::vector<int> hearing(beacons.size());
  std::vector<const CellMask*> own(beacons.size());
  for (std::size_t r = 0; r < rooms; ++r) {
    RoomCells& rc = g.rooms[r];
    if (!wanted(r) || rc.grid.size() == 0) continue;
    masks.clear();  // the previous room's parts are done with
    std::vector<std::size_t> relevant;
    for (std::size_t b = 0; b < beacons.size(); ++b) {
      own[b] = mask_of(r, b);
      if (own[b]) relevant.push_back(b);
    }
    for (int j = 0; j < rc.grid.ny; ++j) {
      for (int i = 0; i < rc.grid.nx; ++i) {
        const std::size_t cell = rc.grid.index(i, j);
        if (!rc.mine.test(cell)) continue;
        if (only_room && !rc.navigable.test(cell)) continue;
        int n = 0;
        for (const std::size_t b : relevant) {
          if (own[b]->test(cell)) hearing[static_cast<std::size_t>(n++)] = static_cast<int>(b);
        }
        rc.count[cell] = static_cast<std::uint8_t>(std::min(n, 255));
        if (n < 2) continue;
        const auto verdict = judge_point(
            rc.grid.centre(i, j), rc.navigable.test(cell), beacons, hearing.data(), n, ze, hdop_max, [&](Vec2 mirror) {
              // The mirror's cell on the house lattice, in whichever room's part holds it.
              const auto m = g.grid.cell_of(mirror);
              if (!m) return false;
              const int mi = g.grid.i0 + static_cast<int>(*m % static_cast<std::size_t>(g.grid.nx));
              const int mj = g.grid.j0 + static_cast<int>(*m / static_cast<std::size_t>(g.grid.nx));
              const auto* list = g.candidates(mi, mj);
              if (!list) return false;
              for (const std::uint32_t t : *list) {
                const GridSpec& pg = g.rooms[t].grid;
                const int li = mi - pg.i0, lj = mj - pg.j0;
                if (li < 0 || lj < 0 || li >= pg.nx || lj >= pg.ny) continue;
                const std::size_t k = pg.index(li, lj);
                if (!filled[t]) fill(t);
                // Every part holding the cell knows whether it is navigable: the first decides.
                if (!g.rooms[t].navigable.test(k)) return false;
                for (int h = 0; h < n; ++h) {
                  const CellMask* mk = mask_of(t, static_cast<std::size_t>(hearing[static_cast<std::size_t>(h)]));
                  if (!mk || !mk->test(k)) return false;
                }
                return true;
              }
              return false;
            });
        rc.hdop[cell] = static_cast<float>(verdict.hdop);
        rc.ambiguous[cell] = verdict.ambiguous ? 1 : 0;
        rc.localizable[cell] = verdict.localizable ? 1 : 0;
      }
    }
  }
  // Parts no mirror image needed hold no cells of their own (only_room: that room is filled).
  for (std::size_t r = 0; r < rooms; ++r) {
    if (!filled[r]) {
      g.rooms[r].mine = CellMask(g.rooms[r].grid.size());
      g.rooms[r].navigable = CellMask(g.rooms[r].grid.size());
    }
  }
  return g;
}

}  // namespace sappo::coverage
