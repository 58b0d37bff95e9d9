// Map rendering on the example house: what `sappo render` and `sappo plan` spend per picture,
// PNG encoding included, beside the coverage computation that feeds it (same run, so the
// ratio can be read) and the one-off cost of an OSMesa context.
//   ./build/bench/bench_render
#include <benchmark/benchmark.h>

#include "sappo/coverage/coverage.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/render/maps.hpp"

namespace {

using namespace sappo;

struct House {
  coverage::Scene scene;
  std::vector<geometry::Beacon> beacons;
  coverage::ExactCoverage exact;
  coverage::CoverageGrid grid;
};

const House& house() {
  static const House h = [] {
    auto plan = geometry::load_floorplan(SAPPO_EXAMPLES "/house.json");
    auto beacons = geometry::load_beacons(SAPPO_EXAMPLES "/house.beacons.json", *plan.value);
    coverage::Scene scene(*plan.value);
    auto exact = coverage::exact_coverage(scene, *beacons.value);
    auto grid = coverage::coverage_grid(scene, *beacons.value, exact.beacon_regions, 0.02);
    return House{scene, *beacons.value, std::move(exact), std::move(grid)};
  }();
  return h;
}

render::MapRenderer& renderer() {
  static render::MapRenderer r;
  return r;
}

void render_once(benchmark::State& state, const render::MapOptions& options) {
  const House& h = house();
  const auto map = renderer().render(h.scene, h.beacons, h.exact, h.grid, options);
  if (!map.ok()) state.SkipWithError(map.error.c_str());
  benchmark::DoNotOptimize(map.png.data());
  state.counters["png_kB"] = static_cast<double>(map.png.size()) / 1000.0;
  state.counters["pixels"] = static_cast<double>(map.image.width) * map.image.height;
}

void top_view(benchmark::State& state, render::Layer layer) {
  render::MapOptions options;
  options.layer = layer;
  options.px_per_m = 50.0;
  render_once(state, options);  // the context and fonts are made outside the timing
  for (auto _ : state) render_once(state, options);
}

void BM_TopViewCount50(benchmark::State& state) { top_view(state, render::Layer::count); }
BENCHMARK(BM_TopViewCount50)->Unit(benchmark::kMillisecond);

void BM_TopViewError50(benchmark::State& state) { top_view(state, render::Layer::error); }
BENCHMARK(BM_TopViewError50)->Unit(benchmark::kMillisecond);

void BM_View3D1280x960(benchmark::State& state) {
  render::MapOptions options;
  options.view = render::View::perspective;
  options.width = 1280;
  options.height = 960;
  render_once(state, options);
  for (auto _ : state) render_once(state, options);
}
BENCHMARK(BM_View3D1280x960)->Unit(benchmark::kMillisecond);

// A fresh renderer each time: OSMesa context (LLVM start-up), fonts, then one top view.
void BM_ColdTopViewCount50(benchmark::State& state) {
  const House& h = house();
  render::MapOptions options;
  for (auto _ : state) {
    const auto map = render::render_map(h.scene, h.beacons, h.exact, h.grid, options);
    benchmark::DoNotOptimize(map.png.data());
  }
}
BENCHMARK(BM_ColdTopViewCount50)->Unit(benchmark::kMillisecond)->Iterations(3);

// Context: PNG encoding alone, and the coverage grid the maps are drawn from.
void BM_EncodePngTopView(benchmark::State& state) {
  const House& h = house();
  render::MapOptions options;
  const auto map = renderer().render(h.scene, h.beacons, h.exact, h.grid, options);
  for (auto _ : state) benchmark::DoNotOptimize(render::encode_png(map.image).data());
}
BENCHMARK(BM_EncodePngTopView)->Unit(benchmark::kMillisecond);

void BM_CoverageGrid2cm(benchmark::State& state) {
  const House& h = house();
  for (auto _ : state) {
    auto grid = coverage::coverage_grid(h.scene, h.beacons, h.exact.beacon_regions, 0.02);
    benchmark::DoNotOptimize(grid.rooms.data());
  }
}
BENCHMARK(BM_CoverageGrid2cm)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
