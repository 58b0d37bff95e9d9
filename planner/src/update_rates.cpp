#include "sappo/planner/update_rates.hpp"

#include <algorithm>
#include <cmath>

namespace sappo::planner {
namespace {

using geometry::Vec2;

}  // namespace

std::vector<UpdateRate> update_rates(const PlanResult& plan) {
  const auto& g = plan.grid;
  const auto& sys = plan.floorplan.system;
  const double c = coverage::speed_of_sound(sys.temperature_c);
  std::vector<std::vector<double>> cycles(plan.floorplan.rooms.size());
  // Room by room, with the masks of the beacons whose regions reach the room's part.
  for (const auto& rc : g.rooms) {
    if (rc.grid.size() == 0 || rc.localizable.empty()) continue;
    const geometry::Box part{rc.grid.centre(0, 0), rc.grid.centre(rc.grid.nx - 1, rc.grid.ny - 1)};
    std::vector<std::pair<std::size_t, coverage::CellMask>> masks;
    for (std::size_t b = 0; b < plan.exact.beacon_regions.size(); ++b) {
      const auto& region = plan.exact.beacon_regions[b];
      if (region.empty() || !geometry::overlaps(region.bounds(), part)) continue;
      masks.emplace_back(b, coverage::rasterize(region, rc.grid));
    }
    for (int j = 0; j < rc.grid.ny; ++j) {
      for (int i = 0; i < rc.grid.nx; ++i) {
        const std::size_t cell = rc.grid.index(i, j);
        if (!rc.mine.test(cell) || !rc.navigable.test(cell) || !rc.localizable[cell]) continue;
        const Vec2 p = rc.grid.centre(i, j);
        double farthest = 0.0;
        int heard = 0;
        for (const auto& [b, mask] : masks) {
          if (!mask.test(cell)) continue;
          const auto& bc = plan.beacons[b];
          const double dz = bc.z - sys.emitter_height_m;
          farthest = std::max(farthest, std::hypot(geometry::distance(p, bc.position()), dz));
          ++heard;
        }
        cycles[rc.room].push_back(farthest / c + heard * kReplySlot_ms * 1e-3);
      }
    }
  }
  std::vector<UpdateRate> out(cycles.size());
  for (std::size_t r = 0; r < cycles.size(); ++r) {
    out[r].echo_wait_hz = 1000.0 / sys.min_cycle_ms;
    if (cycles[r].empty()) continue;
    out[r].confirm_worst_hz = 1.0 / *std::max_element(cycles[r].begin(), cycles[r].end());
    out[r].confirm_typical_hz = 1.0 / coverage::percentile(cycles[r], 50.0);
  }
  return out;
}

}  // namespace sappo::planner
