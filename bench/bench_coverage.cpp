// Coverage engine on the example house, beside a brute-force baseline that evaluates the
// SPEC §3 definition by ray casting at every grid point (same run, so the ratio can be read).
//   ./build/bench/bench_coverage
#include <benchmark/benchmark.h>

#include <cmath>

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
  fp.system.hearing_model = state.range(0) ? "beam" : "sector";
  const coverage::Scene scene(fp);
  const auto beacons = *geometry::load_beacons(SAPPO_EXAMPLES "/house.beacons.json", fp).value;
  for (auto _ : state) {
    auto exact = coverage::exact_coverage(scene, beacons);
    benchmark::DoNotOptimize(exact);
  }
  state.SetLabel(fp.system.hearing_model);
}
BENCHMARK(BM_ExactCoverageByModel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// HDOP, ambiguity and localizable share on the 2 cm grid, with the room summary.
void BM_GridMetrics2cm(benchmark::State& state) {
  const House& h = house();
  const auto exact = coverage::exact_coverage(h.scene, h.beacons);
  for (auto _ : state) {
    auto grid = coverage::coverage_grid(h.scene, h.beacons, exact.beacon_regions, 0.02);
    auto report = coverage::summarize(h.scene, exact, grid, h.beacons.size());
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
        if (frame.room[frame.grid.index(i, j)] < 0) continue;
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

}  // namespace

BENCHMARK_MAIN();
