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
#include <unordered_map>
#include <vector>

#include "sappo/coverage/grid.hpp"
#include "sappo/coverage/localizable.hpp"
#include "sappo/coverage/scene.hpp"

namespace sappo::coverage {

struct CoverageOptions {
  double cell_m = 0.02;  // grid for HDOP, ambiguity and the localizable share
  // Count outdoor rooms without beacons of their own in the house's share (SPEC §18).
  bool include_outdoor = false;
  bool IsValid(geometry::FieldError* error) const;
};

// Exact regions: where each beacon hears the robot, and per room the navigable points that
// k ≥ 1, 2, 3 beacons hear.
struct ExactCoverage {
  std::vector<Region> beacon_regions;
  std::vector<std::array<Region, 3>> room_levels;
};

ExactCoverage exact_coverage(const Scene& scene, std::span<const Beacon> beacons);

// One room's per-cell figures, on the room's own part of the house's lattice (its box).
struct RoomCells {
  std::size_t room = 0;
  GridSpec grid;
  CellMask mine;                    // centre in this room (the first room that claims it)
  CellMask navigable;               // centre navigable, in this room or a neighbour whose box meets it
  std::vector<std::uint8_t> count;  // k(p), saturating at 255
  std::vector<float> hdop;          // +inf where k < 2 or the geometry is singular
  std::vector<std::uint8_t> ambiguous;
  std::vector<std::uint8_t> localizable;
};

// Per-cell figures, stored room by room: memory follows the rooms' areas, not the house's
// bounding box. `grid` addresses cells of the whole house (and stores nothing); at() reads one.
struct CoverageGrid {
  GridSpec grid;
  std::vector<RoomCells> rooms;  // one per room, in room order

  struct Cell {
    int room = -1;  // −1 outside every room (then count 0, hdop +inf)
    bool navigable = false;
    std::uint8_t count = 0;
    float hdop = std::numeric_limits<float>::infinity();
    bool ambiguous = false;
    bool localizable = false;
  };
  Cell at(std::size_t cell) const;  // an index of `grid`

  // The rooms whose parts may hold lattice cell (i, j) (counted from grid's origin), or null.
  const std::vector<std::uint32_t>* candidates(int i, int j) const;
  void build_index();  // after filling `rooms`

 private:
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> buckets_;
};

// At most this many grid cells over all rooms (about 7 bytes each, plus a bit per beacon that
// reaches the room): a backstop a little above the input limit the tool checks first
// (geometry::limits::kMaxGridCells, 50 million cells, 20 000 m² at the default 2 cm), which
// counts each room's box without this grid's margin.
constexpr std::size_t kMaxGridCells = 60'000'000;

// The room that takes the grid past the limit, with what it needs.
struct GridLimitError {
  std::size_t room = 0;
  double area_m2 = 0.0;
  double room_cells = 0.0;   // this room's part of the grid
  double total_cells = 0.0;  // all rooms up to and including it
  std::size_t limit = kMaxGridCells;
};
std::optional<GridLimitError> check_grid_cells(const Scene& scene, double cell_m, std::size_t limit = kMaxGridCells);
// The same from the rooms' polygons, before a scene is built.
std::optional<GridLimitError> check_grid_cells(const geometry::FloorPlan& plan, double cell_m,
                                               std::size_t limit = kMaxGridCells);

// `only_room` restricts the work to one room's cells (the planner's checks): then the cost
// follows that room and what its beacons reach. Throws std::length_error past kMaxGridCells
// (callers check first with check_grid_cells).
CoverageGrid coverage_grid(const Scene& scene, std::span<const Beacon> beacons, std::span<const Region> beacon_regions,
                           double cell_m, std::optional<std::size_t> only_room = std::nullopt);

// SPEC §18's serving: beacon b serves room r when some cell of r localizable on `grid` is one
// that b hears. Per beacon, the ids of the rooms it serves, in floor plan order.
std::vector<std::vector<std::string>> served_rooms(const Scene& scene, const ExactCoverage& exact,
                                                   const CoverageGrid& grid);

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
  Percentiles hdop;              // over localizable cells
  Percentiles expected_error_m;  // HDOP · c · σ_t over localizable cells
  std::size_t cells = 0;         // navigable grid cells behind the grid figures
};

// A room's circulation corridor (SPEC §18, --cover routes): its area and the share of it that
// is localizable, on the report's grid.
struct CorridorCoverage {
  double area_m2 = 0.0;
  double localizable_m2 = 0.0;
  double localizable_fraction = 0.0;
  std::size_t cells = 0;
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
  geometry::HearingModel hearing_model = geometry::HearingModel::sector;  // which rule heard
  double cell_m = 0.0;
  std::vector<RoomCoverage> rooms;
  HouseCoverage house;                // over the rooms the house's share counts (SPEC §18)
  std::vector<std::string> left_out;  // ids of the rooms it does not: outdoor, no beacon of their own
  HouseCoverage every_room;           // the same totals over every room
  // With --cover routes: per room (in room order) and over the rooms counted.
  std::vector<CorridorCoverage> corridors;
  CorridorCoverage house_corridor;
};

// Fills report.corridors and report.house_corridor: each room's corridor region (one per
// room, in room order), its cells on `grid` (centre inside), and how many are localizable.
void add_corridors(CoverageReport& report, const CoverageGrid& grid, std::span<const Region> corridors);

// SPEC §18's one rule for the house's share, used by every report, plan and map: every room
// counts but an outdoor one (a terrace, a balcony) with no beacon of its own, unless outdoor
// rooms are included. One flag per room, in floor plan order.
std::vector<std::uint8_t> counted_rooms(const geometry::FloorPlan& plan, std::span<const Beacon> beacons,
                                        bool include_outdoor);
// The house's totals over the rooms flagged.
HouseCoverage house_totals(std::span<const RoomCoverage> rooms, const std::vector<std::uint8_t>& counted);

// Room figures from an exact coverage and a grid over it; the house's share by counted_rooms.
CoverageReport summarize(const Scene& scene, const ExactCoverage& exact, const CoverageGrid& grid,
                         std::span<const Beacon> beacons, bool include_outdoor = false);

CoverageReport evaluate(const Scene& scene, std::span<const Beacon> beacons, const CoverageOptions& options = {});

// SPEC §7 JSON (stable key order) and a readable table.
std::string to_json(const CoverageReport& report);
std::string to_text(const CoverageReport& report);

// SPEC §3 evaluated exactly at one point, hearing by ray casting (Scene::hears): what the grid
// says of a cell's centre, without the cell. For points near the edge of a region.
PointCoverage coverage_at(const Scene& scene, std::span<const Beacon> beacons, Vec2 p);

// Nearest-rank percentile of unsorted values (p in [0, 100]); values are reordered.
double percentile(std::vector<double>& values, double p);

}  // namespace sappo::coverage
