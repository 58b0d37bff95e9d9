// Which rooms each beacon serves (SPEC §18), read off a coverage grid: the robot's wake lists
// and the plan's `serves` come from here.
#include "sappo/coverage/coverage.hpp"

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

}  // namespace sappo::coverage
