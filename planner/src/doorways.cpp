#include "sappo/planner/doorways.hpp"

#include <algorithm>
#include <cmath>

#include "sappo/geometry/region.hpp"
#include "sappo/geometry/walls.hpp"

namespace sappo::planner {
namespace {

using geometry::Vec2;

}  // namespace

std::vector<DoorwayCrossing> doorway_crossings(const geometry::FloorPlan& plan, const coverage::CoverageGrid& grid) {
  std::vector<DoorwayCrossing> crossings;
  for (const auto& o : plan.openings) {
    if (o.closed) continue;
    const auto& first = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[0]))];
    const geometry::Segment far = geometry::opening_far_side(o, first);
    const Vec2 mid = 0.5 * (o.segment.a + o.segment.b);
    const Vec2 far_mid = 0.5 * (far.a + far.b);
    const Vec2 d = o.segment.b - o.segment.a;
    Vec2 out = (1.0 / geometry::norm(d)) * Vec2{d.y, -d.x};
    if (geometry::point_in_ring(first.polygon, mid + 0.01 * out)) out = -1.0 * out;
    DoorwayCrossing dc;
    dc.id = o.id;
    dc.rooms = o.rooms;
    const Vec2 from = mid - 0.6 * out, to = far_mid + 0.6 * out;
    const double len = geometry::distance(from, to);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / grid.grid.cell)));
    std::size_t good = 0;
    dc.min_heard = 1 << 20;
    for (int s = 0; s <= steps; ++s) {
      const Vec2 p = from + (static_cast<double>(s) / steps) * (to - from);
      const auto index = grid.grid.cell_of(p);
      if (!index) continue;
      const auto cell = grid.at(*index);
      if (!cell.navigable) continue;
      ++dc.samples;
      dc.min_heard = std::min<int>(dc.min_heard, cell.count);
      dc.max_heard = std::max<int>(dc.max_heard, cell.count);
      if (cell.localizable) {
        ++good;
        dc.worst_hdop = std::max(dc.worst_hdop, static_cast<double>(cell.hdop));
      }
    }
    if (dc.samples == 0) dc.min_heard = 0;
    dc.localizable_share = dc.samples ? static_cast<double>(good) / static_cast<double>(dc.samples) : 0.0;
    crossings.push_back(dc);
  }
  return crossings;
}

}  // namespace sappo::planner
