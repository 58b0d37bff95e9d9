#include "sappo/planner/evaluator.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <functional>

namespace sappo::planner {
namespace {

std::size_t hash_of(const Beacon& b) {
  std::size_t h = 0;
  for (double v : {b.x, b.y, b.z, b.yaw_deg, b.arc_deg, b.range_m, b.tilt_deg, b.cone_deg}) {
    h = h * 1000003u ^ std::hash<std::uint64_t>{}(std::bit_cast<std::uint64_t>(v));
  }
  return h;
}

bool same_pose(const Beacon& a, const Beacon& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.yaw_deg == b.yaw_deg && a.arc_deg == b.arc_deg &&
         a.range_m == b.range_m && a.tilt_deg == b.tilt_deg && a.cone_deg == b.cone_deg;
}

}  // namespace

RoomEvaluator::RoomEvaluator(const coverage::Scene& scene, std::size_t room, double cell_m, Criterion criterion)
    : scene_(scene), room_(room), criterion_(criterion) {
  const auto& nav = scene.navigable(room);
  grid_ = coverage::grid_covering(scene.room_region(room).bounds(), cell_m);
  navigable_ = coverage::rasterize(nav, grid_);
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    if (navigable_.test(i)) nav_cells_.push_back(static_cast<std::uint32_t>(i));
  }
}

const coverage::CellMask& RoomEvaluator::mask_of(const Beacon& beacon) {
  auto& bucket = cache_[hash_of(beacon)];
  for (const auto& [b, mask] : bucket) {
    if (same_pose(b, beacon)) return mask;
  }
  bucket.emplace_back(beacon, coverage::rasterize(scene_.covered_region(beacon), grid_));
  return bucket.back().second;
}

std::vector<std::uint64_t> RoomEvaluator::heard_cells(const Beacon& beacon) {
  const auto& mask = mask_of(beacon);
  std::vector<std::uint64_t> bits((nav_cells_.size() + 63) / 64, 0);
  for (std::size_t i = 0; i < nav_cells_.size(); ++i) {
    if (mask.test(nav_cells_[i])) bits[i >> 6] |= std::uint64_t{1} << (i & 63);
  }
  return bits;
}

RoomScore RoomEvaluator::score(std::span<const Beacon> beacons) {
  ++evaluations_;
  RoomScore s;
  if (nav_cells_.empty()) return s;
  std::vector<const coverage::CellMask*> masks;
  masks.reserve(beacons.size());
  for (const auto& b : beacons) masks.push_back(&mask_of(b));
  const double ze = scene_.system().emitter_height_m;
  const double hdop_max = scene_.system().hdop_max;
  std::size_t good = 0;
  double quality = 0.0;
  std::vector<int> hearing(beacons.size());
  for (const std::uint32_t cell : nav_cells_) {
    int n = 0;
    for (std::size_t b = 0; b < masks.size(); ++b) {
      if (masks[b]->test(cell)) hearing[static_cast<std::size_t>(n++)] = static_cast<int>(b);
    }
    if (n < 2) continue;
    if (criterion_ == Criterion::covered_two) {
      ++good;
      quality += 1.0;
      continue;
    }
    const int i = static_cast<int>(cell % static_cast<std::uint32_t>(grid_.nx));
    const int j = static_cast<int>(cell / static_cast<std::uint32_t>(grid_.nx));
    // The engine's verdict (localizable.hpp), with the mirror looked up on this room's grid.
    const auto verdict = coverage::judge_point(grid_.centre(i, j), true, beacons, hearing.data(), n, ze, hdop_max,
                                               [&](coverage::Vec2 mirror) {
                                                 const auto m = grid_.cell_of(mirror);
                                                 if (!m || !navigable_.test(*m)) return false;
                                                 for (int k = 0; k < n; ++k) {
                                                   if (!masks[static_cast<std::size_t>(hearing[k])]->test(*m))
                                                     return false;
                                                 }
                                                 return true;
                                               });
    const double hdop = verdict.hdop;
    if (!std::isfinite(hdop) || verdict.ambiguous) continue;
    if (verdict.localizable) ++good;
    // Full credit at HDOP 1, falling to nothing at twice the limit.
    quality += std::clamp((2.0 * hdop_max - hdop) / (2.0 * hdop_max - 1.0), 0.0, 1.0);
  }
  const double cells = static_cast<double>(nav_cells_.size());
  s.fraction = static_cast<double>(good) / cells;
  s.quality = quality / cells;
  s.objective = s.fraction + s.quality / (2.0 * cells);
  return s;
}

}  // namespace sappo::planner
