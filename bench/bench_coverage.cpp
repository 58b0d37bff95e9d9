// Coverage engine on the example house, beside a brute-force baseline that evaluates the
// SPEC §3 definition by ray casting at every grid point (same run, so the ratio can be read).
//   ./build/bench/bench_coverage
#include <benchmark/benchmark.h>

#include <cmath>

#include "buildings/buildings.hpp"
#include "sappo/coverage/coverage.hpp"
#include "sappo/geometry/io.hpp"

namespace {

using namespace sappo;

struct House {
  coverage::Scene scene;
  std::vector<geometry::Beacon> beacons;
};

const House& house() {
  static const House h = [] {
    auto plan = geometry::load_floorplan(SAPPO_EXAMPLES "/house.json");
    auto beacons = geometry::load_beacons(SAPPO_EXAMPLES "/house.beacons.json", *plan.value);
    return House{coverage::Scene(*plan.value), *beacons.value};
  }();
  return h;
}

void BM_SceneBuild(benchmark::State& state) {
  auto plan = geometry::load_floorplan(SAPPO_EXAMPLES "/house.json");
  for (auto _ : state) {
    coverage::Scene scene(*plan.value);
    benchmark::DoNotOptimize(scene);
  }
}
BENCHMARK(BM_SceneBuild)->Unit(benchmark::kMillisecond);

// Exact covered-k areas of every room: beacon regions (visibility, sector, shadows) and
// the per-room k-levels.
void BM_ExactCoverage(benchmark::State& state) {
  const House& h = house();
  for (auto _ : state) {
    auto exact = coverage::exact_coverage(h.scene, h.beacons);
    double total = 0;
    for (const auto& levels : exact.room_levels) total += levels[1].area();
    benchmark::DoNotOptimize(total);
  }
}
BENCHMARK(BM_ExactCoverage)->Unit(benchmark::kMillisecond);

// The same under each hearing model (Arg 0: sector, 1: beam): the beam's polar profile is
// computed once per distinct link and shared, so its cost per beacon is the polygon work.
void BM_ExactCoverageByModel(benchmark::State& state) {
  auto plan = geometry::load_floorplan(SAPPO_EXAMPLES "/house.json");
  geometry::FloorPlan fp = *plan.value;
  fp.system.hearing_model = state.range(0) ? geometry::HearingModel::beam : geometry::HearingModel::sector;
  const coverage::Scene scene(fp);
  const auto beacons = *geometry::load_beacons(SAPPO_EXAMPLES "/house.beacons.json", fp).value;
  for (auto _ : state) {
    auto exact = coverage::exact_coverage(scene, beacons);
    benchmark::DoNotOptimize(exact);
  }
  state.SetLabel(std::string(geometry::to_string(fp.system.hearing_model)));
}
BENCHMARK(BM_ExactCoverageByModel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// HDOP, ambiguity and localizable share on the 2 cm grid, with the room summary.
void BM_GridMetrics2cm(benchmark::State& state) {
  const House& h = house();
  const auto exact = coverage::exact_coverage(h.scene, h.beacons);
  for (auto _ : state) {
    auto grid = coverage::coverage_grid(h.scene, h.beacons, exact.beacon_regions, 0.02);
    auto report = coverage::summarize(h.scene, exact, grid, h.beacons);
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_GridMetrics2cm)->Unit(benchmark::kMillisecond);

void BM_FullEvaluate2cm(benchmark::State& state) {
  const House& h = house();
  for (auto _ : state) {
    auto report = coverage::evaluate(h.scene, h.beacons);
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_FullEvaluate2cm)->Unit(benchmark::kMillisecond);

// Baseline: for every 2 cm cell in a room, ask every beacon by ray casting whether it hears
// the cell centre, then HDOP where two or more do: the grid figures without exact regions.
void BM_BruteForceRayCasting2cm(benchmark::State& state) {
  const House& h = house();
  const auto exact = coverage::exact_coverage(h.scene, h.beacons);
  const auto frame = coverage::coverage_grid(h.scene, {}, {}, 0.02);
  const double ze = h.scene.system().emitter_height_m;
  for (auto _ : state) {
    std::size_t heard2 = 0;
    double hdop_sum = 0;
    for (int j = 0; j < frame.grid.ny; ++j) {
      for (int i = 0; i < frame.grid.nx; ++i) {
        if (frame.at(frame.grid.index(i, j)).room < 0) continue;
        const geometry::Vec2 p = frame.grid.centre(i, j);
        double a = 0, b = 0, c = 0;
        int n = 0;
        for (const auto& beacon : h.beacons) {
          if (!h.scene.hears(beacon, p)) continue;
          const double dx = p.x - beacon.x, dy = p.y - beacon.y, dz = beacon.z - ze;
          const double s2 = dx * dx + dy * dy + dz * dz;
          a += dx * dx / s2;
          b += dx * dy / s2;
          c += dy * dy / s2;
          ++n;
        }
        if (n >= 2) {
          ++heard2;
          hdop_sum += std::sqrt((a + c) / (a * c - b * b));
        }
      }
    }
    benchmark::DoNotOptimize(heard2);
    benchmark::DoNotOptimize(hdop_sum);
  }
}
BENCHMARK(BM_BruteForceRayCasting2cm)->Unit(benchmark::kMillisecond);

// Coverage of one room against its number of vertices (tests/buildings: a zigzag south wall),
// three beacons on the plain walls: the time should grow no faster than the vertices.
void BM_CoverageVertices(benchmark::State& state) {
  const auto plan =
      geometry::parse_floorplan(buildings::many_vertices(static_cast<int>(state.range(0))).dump(), "v.json");
  if (!plan.ok()) throw std::runtime_error(plan.error->str());
  std::vector<geometry::Beacon> beacons;
  for (const auto& [x, yaw] : {std::pair{0.0, 315.0}, {10.0, 225.0}, {5.0, 270.0}}) {
    geometry::Beacon b;
    b.id = "B" + std::to_string(beacons.size());
    b.room = "zigzag";
    b.x = x;
    b.y = 6.0;
    b.z = plan.value->system.beacon_height_m;
    b.yaw_deg = yaw;
    beacons.push_back(b);
  }
  for (auto _ : state) {
    const coverage::Scene scene(*plan.value);
    benchmark::DoNotOptimize(coverage::evaluate(scene, beacons));
  }
  state.counters["vertices"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_CoverageVertices)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// A 1 m room at (1000, 1000) beside a 4 × 3 m one: the grid follows the rooms (peak memory
// by command: /usr/bin/time -v ./build/sappo coverage far.json --beacons ...).
void BM_FarApartGrid(benchmark::State& state) {
  const auto plan = geometry::parse_floorplan(buildings::far_apart(1000.0).dump(), "far.json");
  if (!plan.ok()) throw std::runtime_error(plan.error->str());
  const coverage::Scene scene(*plan.value);
  for (auto _ : state) benchmark::DoNotOptimize(coverage::evaluate(scene, {}));
}
BENCHMARK(BM_FarApartGrid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
