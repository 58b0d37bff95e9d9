// Which rooms each beacon serves (SPEC §18), read off a coverage grid: the robot's wake lists
// and the plan's `serves` come from here.
#include "sappo/coverage/coverage.hpp"

#include <algorithm>

namespace sappo::coverage {

std::vector<std::vector<std::string>> served_rooms(const Scene& scene, const ExactCoverage& exact,
                                                   const CoverageGrid& grid) {
  const std::size_t beacons = exact.beacon_regions.size();
  std::vector<std::vector<std::string>> out(beacons);
  std::vector<Box> boxes(beacons, Box::none());
  for (std::size_t b = 0; b < beacons; ++b) {
    if (!exact.beacon_regions[b].empty()) boxes[b] = exact.beacon_regions[b].bounds();
  }
  for (const RoomCells& rc : grid.rooms) {
    if (rc.grid.size() == 0 || rc.localizable.empty()) continue;
    const GridSpec& g = rc.grid;
    const Box part{{g.origin.x + g.i0 * g.cell, g.origin.y + g.j0 * g.cell},
                   {g.origin.x + (g.i0 + g.nx) * g.cell, g.origin.y + (g.j0 + g.ny) * g.cell}};
    for (std::size_t b = 0; b < beacons; ++b) {
      if (boxes[b].empty() || !geometry::overlaps(boxes[b], part)) continue;
      const CellMask heard = rasterize(exact.beacon_regions[b], g);
      for (std::size_t cell = 0; cell < g.size(); ++cell) {
        if (rc.localizable[cell] && rc.mine.test(cell) && rc.navigable.test(cell) && heard.test(cell)) {
          out[b].push_back(scene.plan().rooms[rc.room].id);
          break;
        }
      }
    }
  }
  return out;
}

void add_corridors(CoverageReport& report, const CoverageGrid& grid, std::span<const Region> corridors) {
  report.corridors.assign(report.rooms.size(), {});
  report.house_corridor = {};
  std::vector<std::uint8_t> left_out(report.rooms.size(), 0);
  for (std::size_t r = 0; r < report.rooms.size(); ++r) {
    left_out[r] =
        std::find(report.left_out.begin(), report.left_out.end(), report.rooms[r].id) != report.left_out.end();
  }
  for (const RoomCells& rc : grid.rooms) {
    const std::size_t r = rc.room;
    if (r >= corridors.size() || corridors[r].empty() || rc.localizable.empty()) continue;
    CorridorCoverage& c = report.corridors[r];
    c.area_m2 = corridors[r].area();
    const CellMask in = rasterize(corridors[r], rc.grid);
    std::size_t good = 0;
    for (std::size_t cell = 0; cell < rc.grid.size(); ++cell) {
      if (!in.test(cell) || !rc.mine.test(cell) || !rc.navigable.test(cell)) continue;
      ++c.cells;
      good += rc.localizable[cell] != 0;
    }
    if (c.cells) c.localizable_fraction = static_cast<double>(good) / static_cast<double>(c.cells);
    c.localizable_m2 = c.localizable_fraction * c.area_m2;
    if (left_out[r]) continue;
    report.house_corridor.area_m2 += c.area_m2;
    report.house_corridor.localizable_m2 += c.localizable_m2;
    report.house_corridor.cells += c.cells;
  }
  if (report.house_corridor.area_m2 > 0) {
    report.house_corridor.localizable_fraction = report.house_corridor.localizable_m2 / report.house_corridor.area_m2;
  }
}

}  // namespace sappo::coverage
