// How long `sappo firmware` (and `sappo plan`'s firmware/) takes to split a large house into
// radio zones (docs/firmware.md §4.1): the hearing of every beacon over every room's floor,
// the greedy grouping and the channels. The house of issue 22: a grid of 3 × 3 m rooms with a
// door in every inner wall and three beacons per room (as tests/plans.hpp's grid_plan).
//   ./build/bench/bench_firmware_zones
#include <benchmark/benchmark.h>

#include <string>

#include "sappo/firmware_config/deployment.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace {

using namespace sappo;

geometry::PlanFile grid(int cols, int rows) {
  std::string rooms, openings, beacons;
  auto name = [](int c, int r) { return "\"r" + std::to_string(c) + "_" + std::to_string(r) + "\""; };
  auto num = [](double v) { return std::to_string(v); };
  int n = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = 3.0 * c, y = 3.0 * r;
      rooms += std::string(rooms.empty() ? "" : ",") + "{\"id\":" + name(c, r) + ",\"polygon\":[[" + num(x) + "," +
               num(y) + "],[" + num(x + 3) + "," + num(y) + "],[" + num(x + 3) + "," + num(y + 3) + "],[" + num(x) +
               "," + num(y + 3) + "]]}";
      auto door = [&](int c2, int r2, double ax, double ay, double bx, double by) {
        openings += std::string(openings.empty() ? "" : ",") + "{\"id\":\"d" + std::to_string(openings.size()) +
                    "\",\"rooms\":[" + name(c, r) + "," + name(c2, r2) + "],\"segment\":[[" + num(ax) + "," + num(ay) +
                    "],[" + num(bx) + "," + num(by) + "]]}";
      };
      if (c + 1 < cols) door(c + 1, r, x + 3, y + 1.05, x + 3, y + 1.95);
      if (r + 1 < rows) door(c, r + 1, x + 1.05, y + 3, x + 1.95, y + 3);
      const double at[3][3] = {{x + 0.6, y, 90}, {x + 3, y + 2.4, 180}, {x + 2.4, y + 3, 270}};
      for (const auto& b : at) {
        beacons += std::string(beacons.empty() ? "" : ",") + "{\"id\":\"B" + std::to_string(++n) +
                   "\",\"room\":" + name(c, r) + ",\"x\":" + num(b[0]) + ",\"y\":" + num(b[1]) +
                   ",\"yaw_deg\":" + num(b[2]) + ",\"arc_deg\":180,\"power\":\"battery\"}";
      }
    }
  }
  geometry::PlanFile plan;
  auto fp = geometry::parse_floorplan("{\"format\":\"sappo-floorplan\",\"version\":1,\"name\":\"grid\",\"rooms\":[" +
                                          rooms + "],\"openings\":[" + openings + "]}",
                                      "grid.json");
  plan.floorplan = *fp.value;
  plan.beacons = *geometry::parse_beacons("{\"format\":\"sappo-beacons\",\"version\":1,\"beacons\":[" + beacons + "]}",
                                          "grid.beacons.json", plan.floorplan)
                      .value;
  return plan;
}

// state.range(0) columns of 10 rooms: 3 × 10 × columns beacons.
void BM_RadioZones_Grid(benchmark::State& state) {
  const auto plan = grid(static_cast<int>(state.range(0)), 10);
  std::size_t zones = 0;
  for (auto _ : state) {
    auto z = firmware_config::radio_zones(plan);
    zones = z.value ? z.value->size() : 0;
    benchmark::DoNotOptimize(zones);
  }
  state.counters["beacons"] = static_cast<double>(plan.beacons.size());
  state.counters["zones"] = static_cast<double>(zones);
}

}  // namespace

BENCHMARK(BM_RadioZones_Grid)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
