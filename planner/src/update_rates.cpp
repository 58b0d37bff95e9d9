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
  std::vector<coverage::CellMask> masks;
  for (const auto& r : plan.exact.beacon_regions) masks.push_back(coverage::rasterize(r, g.grid));
  std::vector<std::vector<double>> cycles(plan.floorplan.rooms.size());
  for (int j = 0; j < g.grid.ny; ++j) {
    for (int i = 0; i < g.grid.nx; ++i) {
      const std::size_t cell = g.grid.index(i, j);
      if (g.room[cell] < 0 || !g.navigable[cell] || !g.localizable[cell]) continue;
      const Vec2 p = g.grid.centre(i, j);
      double farthest = 0.0;
      int heard = 0;
      for (std::size_t b = 0; b < masks.size(); ++b) {
        if (!masks[b].test(cell)) continue;
        const auto& bc = plan.beacons[b];
        const double dz = bc.z - sys.emitter_height_m;
        farthest = std::max(farthest, std::hypot(geometry::distance(p, bc.position()), dz));
        ++heard;
      }
      cycles[static_cast<std::size_t>(g.room[cell])].push_back(farthest / c + heard * kReplySlot_ms * 1e-3);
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
