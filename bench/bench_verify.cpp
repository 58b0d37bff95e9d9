// `sappo verify` on a log of one million readings: the example house with its example beacons,
// a robot on a random walk at 0.3 m/s with every effect of the seed on (jitter, late
// detections, echoes, lost replies), one burst every 30 ms. Timed: reading the CSV, the replay
// through the localization core (each cycle exactly as the robot would run it), and the whole
// of what the command does after loading the plan (parse, replay, statistics against the
// truth, positions.csv). Target: a million readings in under 2 s.
//   ./build/bench/bench_verify
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "sappo/coverage/coverage.hpp"
#include "sappo/verification/simulate.hpp"
#include "sappo/verification/verify.hpp"
#include "sappo/geometry/io.hpp"

namespace {

using namespace sappo;
using namespace sappo::verification;

constexpr std::size_t kReadings = 1'000'000;

struct Workload {
  geometry::PlanFile plan;
  std::unique_ptr<coverage::Scene> scene;
  std::string csv;
  std::vector<LogRow> log;
  std::vector<PathPoint> truth;
};

const Workload& workload() {
  static const Workload w = [] {
    Workload out;
    auto house = geometry::load_floorplan(std::string(SAPPO_EXAMPLES) + "/house.json");
    if (!house.ok()) throw std::runtime_error(house.error->str());
    out.plan.floorplan = *house.value;
    auto beacons = geometry::load_beacons(std::string(SAPPO_EXAMPLES) + "/house.beacons.json", out.plan.floorplan);
    if (!beacons.ok()) throw std::runtime_error(beacons.error->str());
    out.plan.beacons = *beacons.value;
    out.scene = std::make_unique<coverage::Scene>(out.plan.floorplan);
    // About 2.5 readings per burst: walk long enough for a million, then cut at a cycle.
    double duration = 1.2e4;
    for (;;) {
      const auto sim =
          *simulate(*out.scene, out.plan, random_walk(*out.scene, 0.3, duration, 1), SimulationOptions{}).value;
      if (sim.log.size() >= kReadings) {
        std::size_t n = kReadings;
        while (n < sim.log.size() && sim.log[n].cycle == sim.log[n - 1].cycle) ++n;
        out.log.assign(sim.log.begin(), sim.log.begin() + static_cast<std::ptrdiff_t>(n));
        out.truth = sim.truth;
        break;
      }
      duration *= 1.5;
    }
    out.csv = log_to_csv(out.log, out.plan);
    return out;
  }();
  return w;
}

void BM_ParseLog(benchmark::State& state) {
  const auto& w = workload();
  for (auto _ : state) {
    auto log = parse_log(w.csv, "log.csv", w.plan);
    benchmark::DoNotOptimize(log.value->data());
  }
  state.counters["readings"] = static_cast<double>(w.log.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.log.size()));
}
BENCHMARK(BM_ParseLog)->Unit(benchmark::kMillisecond);

void BM_Replay(benchmark::State& state) {
  const auto& w = workload();
  VerifyOptions options;
  options.filter = static_cast<core::RangeFilter>(state.range(0));
  std::size_t fixes = 0;
  for (auto _ : state) {
    const auto out = *replay(w.plan, w.log, options).value;
    fixes = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["readings"] = static_cast<double>(w.log.size());
  state.counters["cycles"] = static_cast<double>(fixes);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.log.size()));
}
BENCHMARK(BM_Replay)
    ->ArgName("filter")
    ->Arg(static_cast<int>(core::RangeFilter::kNone))
    ->Arg(static_cast<int>(core::RangeFilter::kKalman))
    ->Arg(static_cast<int>(core::RangeFilter::kMotion))
    ->Unit(benchmark::kMillisecond);

// What `sappo verify --truth` does once the plan is loaded: parse, the plan's coverage grid
// (which says where the plan localizes), replay, statistics, positions.csv.
void BM_VerifyEndToEnd(benchmark::State& state) {
  const auto& w = workload();
  for (auto _ : state) {
    auto log = parse_log(w.csv, "log.csv", w.plan);
    const auto exact = coverage::exact_coverage(*w.scene, w.plan.beacons);
    const auto grid = coverage::coverage_grid(*w.scene, w.plan.beacons, exact.beacon_regions, 0.02);
    const auto fixes = *replay(w.plan, *log.value, VerifyOptions{}).value;
    const auto v = evaluate_fixes(w.plan, *w.scene, grid, fixes, &w.truth);
    const std::string csv = positions_csv(fixes, v);
    benchmark::DoNotOptimize(csv.data());
  }
  state.counters["readings"] = static_cast<double>(w.log.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.log.size()));
}
BENCHMARK(BM_VerifyEndToEnd)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
