#include <algorithm>
#include <cmath>
#include <limits>

#include "sappo/coverage/coverage.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::coverage {

bool CoverageOptions::IsValid(geometry::FieldError* error) const {
  if (!(cell_m >= 0.001 && cell_m <= 1.0)) {
    if (error) *error = geometry::FieldError{"cell_m", "must be in [0.001, 1] m, got " + geometry::general(cell_m)};
    return false;
  }
  return true;
}

ExactCoverage exact_coverage(const Scene& scene, std::span<const Beacon> beacons) {
  ExactCoverage out;
  out.beacon_regions.reserve(beacons.size());
  for (const auto& b : beacons) out.beacon_regions.push_back(scene.covered_region(b));
  out.room_levels.resize(scene.room_count());
  for (std::size_t r = 0; r < scene.room_count(); ++r) {
    const Region& nav = scene.navigable(r);
    if (nav.empty()) continue;
    const Box nb = nav.bounds();
    std::vector<Region> relevant;
    for (const auto& region : out.beacon_regions) {
      if (!region.empty() && geometry::overlaps(region.bounds(), nb)) {
        relevant.push_back(intersection(region, nav));
      }
    }
    for (int k = 1; k <= 3; ++k) {
      out.room_levels[r][static_cast<std::size_t>(k - 1)] = Region::at_least(relevant, k);
    }
  }
  return out;
}

// coverage_grid: coverage_grid.cpp.

PointCoverage coverage_at(const Scene& scene, std::span<const Beacon> beacons, Vec2 p) {
  auto navigable = [&](Vec2 q) {
    for (std::size_t r = 0; r < scene.room_count(); ++r) {
      if (scene.navigable(r).contains(q)) return true;
    }
    return false;
  };
  std::vector<int> hearing;
  for (std::size_t b = 0; b < beacons.size(); ++b) {
    if (scene.hears(beacons[b], p)) hearing.push_back(static_cast<int>(b));
  }
  const int n = static_cast<int>(hearing.size());
  const bool p_navigable = n >= 2 && navigable(p);
  return judge_point(p, p_navigable, beacons, hearing.data(), n, scene.system().emitter_height_m,
                     scene.system().hdop_max, [&](Vec2 mirror) {
                       if (!navigable(mirror)) return false;
                       for (int b : hearing) {
                         if (!scene.hears(beacons[static_cast<std::size_t>(b)], mirror)) return false;
                       }
                       return true;
                     });
}

double percentile(std::vector<double>& values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const std::size_t k = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

std::vector<std::uint8_t> counted_rooms(const geometry::FloorPlan& plan, std::span<const Beacon> beacons,
                                        bool include_outdoor) {
  std::vector<std::uint8_t> counted(plan.rooms.size(), 1);
  if (include_outdoor) return counted;
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const auto& room = plan.rooms[r];
    counted[r] = !room.outdoor ||
                 std::any_of(beacons.begin(), beacons.end(), [&](const Beacon& b) { return b.room == room.id; });
  }
  return counted;
}

HouseCoverage house_totals(std::span<const RoomCoverage> rooms, const std::vector<std::uint8_t>& counted) {
  HouseCoverage h;
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    if (r < counted.size() && !counted[r]) continue;
    const RoomCoverage& rc = rooms[r];
    h.area_m2 += rc.area_m2;
    h.navigable_m2 += rc.navigable_m2;
    for (std::size_t k = 0; k < 3; ++k) h.covered_m2[k] += rc.covered_m2[k];
    h.ambiguous_m2 += rc.ambiguous_m2;
    h.localizable_m2 += rc.localizable_m2;
  }
  if (h.navigable_m2 > 0) h.localizable_fraction = h.localizable_m2 / h.navigable_m2;
  return h;
}

CoverageReport summarize(const Scene& scene, const ExactCoverage& exact, const CoverageGrid& g,
                         std::span<const Beacon> beacons, bool include_outdoor) {
  CoverageReport report;
  report.name = scene.plan().name;
  report.hearing_model = scene.system().hearing_model;
  report.beacons = beacons.size();
  report.cell_m = g.grid.cell;
  const double sigma = range_sigma_m(scene.system());
  std::vector<std::size_t> nav_cells(scene.room_count(), 0), amb_cells(scene.room_count(), 0),
      loc_cells(scene.room_count(), 0);
  std::vector<std::vector<double>> hdops(scene.room_count());
  for (const RoomCells& rc : g.rooms) {
    const std::size_t r = rc.room;
    for (std::size_t cell = 0; cell < rc.grid.size(); ++cell) {
      if (!rc.mine.test(cell) || !rc.navigable.test(cell)) continue;
      ++nav_cells[r];
      amb_cells[r] += rc.ambiguous[cell];
      if (rc.localizable[cell]) {
        ++loc_cells[r];
        hdops[r].push_back(static_cast<double>(rc.hdop[cell]));
      }
    }
  }
  for (std::size_t r = 0; r < scene.room_count(); ++r) {
    const auto& room = scene.plan().rooms[r];
    RoomCoverage rc;
    rc.id = room.id;
    rc.name = room.name;
    rc.area_m2 = scene.room_region(r).area();
    rc.navigable_m2 = scene.navigable(r).area();
    for (std::size_t k = 0; k < 3; ++k) rc.covered_m2[k] = exact.room_levels[r][k].area();
    rc.cells = nav_cells[r];
    if (nav_cells[r] > 0) {
      const double n = static_cast<double>(nav_cells[r]);
      rc.localizable_fraction = static_cast<double>(loc_cells[r]) / n;
      rc.localizable_m2 = rc.localizable_fraction * rc.navigable_m2;
      rc.ambiguous_m2 = static_cast<double>(amb_cells[r]) / n * rc.navigable_m2;
    }
    auto& values = hdops[r];
    if (!values.empty()) {
      rc.hdop.valid = rc.expected_error_m.valid = true;
      rc.hdop.max = *std::max_element(values.begin(), values.end());
      rc.hdop.p50 = percentile(values, 50.0);
      rc.hdop.p95 = percentile(values, 95.0);
      rc.expected_error_m.p50 = rc.hdop.p50 * sigma;
      rc.expected_error_m.p95 = rc.hdop.p95 * sigma;
      rc.expected_error_m.max = rc.hdop.max * sigma;
    }
    report.rooms.push_back(std::move(rc));
  }
  const auto counted = counted_rooms(scene.plan(), beacons, include_outdoor);
  for (std::size_t r = 0; r < counted.size(); ++r) {
    if (!counted[r]) report.left_out.push_back(report.rooms[r].id);
  }
  report.house = house_totals(report.rooms, counted);
  report.every_room = house_totals(report.rooms, {});
  return report;
}

CoverageReport evaluate(const Scene& scene, std::span<const Beacon> beacons, const CoverageOptions& options) {
  const ExactCoverage exact = exact_coverage(scene, beacons);
  const CoverageGrid grid = coverage_grid(scene, beacons, exact.beacon_regions, options.cell_m);
  return summarize(scene, exact, grid, beacons, options.include_outdoor);
}

}  // namespace sappo::coverage
