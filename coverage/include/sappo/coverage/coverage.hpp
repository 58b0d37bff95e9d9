// Coverage of a floor plan by a set of beacons (SPEC §3, §7): the seed's Annex II method,
// done exactly for areas and on a fine grid for HDOP-derived figures.
#pragma once

#include "sappo/geometry/result.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sappo/coverage/grid.hpp"
#include "sappo/coverage/localizable.hpp"
#include "sappo/coverage/scene.hpp"

namespace sappo::coverage {

struct CoverageOptions {
  double cell_m = 0.02;  // grid for HDOP, ambiguity and the localizable share
  bool IsValid(geometry::FieldError* error) const;
};

// Exact regions: where each beacon hears the robot, and per room the navigable points that
// k ≥ 1, 2, 3 beacons hear.
struct ExactCoverage {
  std::vector<Region> beacon_regions;
  std::vector<std::array<Region, 3>> room_levels;
};

ExactCoverage exact_coverage(const Scene& scene, std::span<const Beacon> beacons);

// Per-cell figures. Cells outside every room have room −1 and count 0.
struct CoverageGrid {
  GridSpec grid;
  std::vector<std::int16_t> room;
  std::vector<std::uint8_t> navigable;
  std::vector<std::uint8_t> count;   // k(p), saturating at 255
  std::vector<float> hdop;           // +inf where k < 2 or the geometry is singular
  std::vector<std::uint8_t> ambiguous;
  std::vector<std::uint8_t> localizable;
};

// `only_room` restricts the work to one room's cells (the planner's inner loop).
CoverageGrid coverage_grid(const Scene& scene, std::span<const Beacon> beacons,
                           std::span<const Region> beacon_regions, double cell_m,
                           std::optional<std::size_t> only_room = std::nullopt);

struct Percentiles {
  bool valid = false;  // false when no cell qualifies
  double p50 = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

struct RoomCoverage {
  std::string id;
  std::string name;
  double area_m2 = 0.0;
  double navigable_m2 = 0.0;
  std::array<double, 3> covered_m2{};  // exact: navigable area heard by ≥ 1, 2, 3 beacons
  double ambiguous_m2 = 0.0;           // grid share × exact navigable area
  double localizable_m2 = 0.0;         // grid share × exact navigable area
  double localizable_fraction = 0.0;
  Percentiles hdop;                    // over localizable cells
  Percentiles expected_error_m;        // HDOP · c · σ_t over localizable cells
  std::size_t cells = 0;               // navigable grid cells behind the grid figures
};

struct HouseCoverage {
  double area_m2 = 0.0;
  double navigable_m2 = 0.0;
  std::array<double, 3> covered_m2{};
  double ambiguous_m2 = 0.0;
  double localizable_m2 = 0.0;
  double localizable_fraction = 0.0;
};

struct CoverageReport {
  std::string name;
  std::size_t beacons = 0;
  std::string hearing_model = "sector";  // which rule heard: SPEC §3's sector or §14's beam
  double cell_m = 0.0;
  std::vector<RoomCoverage> rooms;
  HouseCoverage house;
};

// Room figures from an exact coverage and a grid over it.
CoverageReport summarize(const Scene& scene, const ExactCoverage& exact, const CoverageGrid& grid,
                         std::size_t beacon_count);

CoverageReport evaluate(const Scene& scene, std::span<const Beacon> beacons,
                        const CoverageOptions& options = {});

// SPEC §7 JSON (stable key order) and a readable table.
std::string to_json(const CoverageReport& report);
std::string to_text(const CoverageReport& report);

// SPEC §3 evaluated exactly at one point, hearing by ray casting (Scene::hears): what the grid
// says of a cell's centre, without the cell. For points near the edge of a region.
PointCoverage coverage_at(const Scene& scene, std::span<const Beacon> beacons, Vec2 p);

// Nearest-rank percentile of unsorted values (p in [0, 100]); values are reordered.
double percentile(std::vector<double>& values, double p);

}  // namespace sappo::coverage
