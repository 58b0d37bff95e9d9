// The planner on the example house (the figure: < 30 s on 2 cores), and the
// measurement behind the choice of NLopt algorithms.
//   ./build/bench/bench_planner --benchmark_filter=House
//   ./build/bench/bench_planner --benchmark_filter=Algorithms
#include <benchmark/benchmark.h>

#include <chrono>
#include <iostream>

#include "sappo/geometry/io.hpp"
#include "buildings/buildings.hpp"
#include "sappo/planner/planner.hpp"

namespace {

using namespace sappo;

geometry::FloorPlan load(const char* name) {
  auto plan = geometry::load_floorplan(std::string(SAPPO_EXAMPLES) + "/" + name);
  if (!plan.ok()) throw std::runtime_error(plan.error->str());
  return *plan.value;
}

// The whole house on two threads, as `sappo plan --threads 2` runs it. Counters: objective
// evaluations and beacons placed; per-room times are printed once.
void BM_PlanHouse2Threads(benchmark::State& state) {
  const auto house = load("house.json");
  planner::PlannerOptions options;
  options.threads = 2;
  planner::PlanResult result;
  for (auto _ : state) {
    result = planner::plan_house(house, options);
    benchmark::DoNotOptimize(result);
  }
  std::size_t evaluations = 0;
  for (const auto& rp : result.rooms) {
    evaluations += rp.evaluations;
    std::cerr << "  " << rp.id << ": " << rp.beacons.size() << " beacons, " << rp.fraction * 100.0 << " % localizable, "
              << rp.evaluations << " evaluations, " << rp.seconds << " s\n";
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["beacons"] = static_cast<double>(result.beacons.size());
}
BENCHMARK(BM_PlanHouse2Threads)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The same house under each hearing model (SPEC §14's target: the beam at most twice the
// sector's time). Arg 0: sector, 1: beam. CPU time counts both threads' work, less exposed to
// a busy machine than wall time.
//   ./build/bench/bench_planner --benchmark_filter=Model
void BM_PlanHouseByModel(benchmark::State& state) {
  auto house = load("house.json");
  house.system.hearing_model = state.range(0) ? geometry::HearingModel::beam : geometry::HearingModel::sector;
  planner::PlannerOptions options;
  options.threads = 2;
  planner::PlanResult result;
  for (auto _ : state) {
    result = planner::plan_house(house, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["beacons"] = static_cast<double>(result.beacons.size());
  state.SetLabel(std::string(geometry::to_string(house.system.hearing_model)));
}
BENCHMARK(BM_PlanHouseByModel)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

// Algorithm pairs on the seed's room in the default model and on two rooms of the house.
// Counters: beacons needed, their share, evaluations; fewer beacons, then a higher share, win.
const char* kGlobal[] = {"GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES", "GN_DIRECT_L_RAND"};
const char* kLocal[] = {"LN_SBPLX", "LN_COBYLA", "LN_NELDERMEAD"};

void BM_Algorithms(benchmark::State& state) {
  const auto global = kGlobal[state.range(0)];
  const auto local = kLocal[state.range(1)];
  const auto seed_room = load("seed_room.json");
  const auto house = load("house.json");
  const coverage::Scene seed_scene(seed_room), house_scene(house);
  planner::PlannerOptions options;
  options.global_algorithm = global;
  options.local_algorithm = local;
  double beacons = 0, share = 0, evaluations = 0;
  for (auto _ : state) {
    beacons = share = evaluations = 0;
    for (auto [scene, room] : {std::pair{&seed_scene, std::size_t{0}}, std::pair{&house_scene, std::size_t{0}},
                               std::pair{&house_scene, std::size_t{5}}}) {
      const auto rp = planner::plan_room(*scene, room, options);
      beacons += static_cast<double>(rp.beacons.size());
      share += rp.fraction;
      evaluations += static_cast<double>(rp.evaluations);
    }
  }
  state.SetLabel(std::string(global) + " + " + local);
  state.counters["beacons"] = beacons;
  state.counters["share_sum"] = share;
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_Algorithms)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1, 2}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// Plan time against the number of rooms (tests/buildings: rooms of 3 × 3 m in rows of 20,
// doors to the east and north neighbours), two threads. Linear in rooms is the target: the
// time per room (counter) should stay flat, and the 200-room building (the 20 × 10)
// plan in under 5 minutes. The whole run, maps and firmware included, is measured by command:
//   ./build/bench/make_building grid 200 > b200.json && time ./build/sappo plan b200.json --threads 2 -o out
void BM_PlanGridBuilding(benchmark::State& state) {
  const int rooms = static_cast<int>(state.range(0));
  const auto parsed = geometry::parse_floorplan(buildings::grid_building(rooms).dump(), "grid.json");
  if (!parsed.ok()) throw std::runtime_error(parsed.error->str());
  planner::PlannerOptions options;
  options.threads = 2;
  planner::PlanResult result;
  for (auto _ : state) {
    result = planner::plan_house(*parsed.value, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["rooms"] = rooms;
  state.counters["beacons"] = static_cast<double>(result.beacons.size());
  state.counters["s_per_room"] = benchmark::Counter(
      static_cast<double>(rooms), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlanGridBuilding)
    ->Arg(1)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// plan --house against the per-room plan on the same run (SPEC §18: at most 3x its time), two
// threads: Arg 0 the example house, N > 0 the grid building of N rooms (10: a 10-room home;
// 200: the 20 x 10 building, under 10 minutes). Counters: both counts and times, and the ratio.
//   ./build/bench/bench_planner --benchmark_filter=WholeHouse
void BM_WholeHouseAgainstRooms(benchmark::State& state) {
  const int rooms = static_cast<int>(state.range(0));
  geometry::FloorPlan plan;
  if (rooms == 0) {
    plan = load("house.json");
  } else {
    const auto parsed = geometry::parse_floorplan(buildings::grid_building(rooms).dump(), "grid.json");
    if (!parsed.ok()) throw std::runtime_error(parsed.error->str());
    plan = *parsed.value;
  }
  planner::PlannerOptions per_room;
  per_room.threads = 2;
  planner::PlannerOptions house = per_room;
  house.house = true;
  double room_s = 0.0, house_s = 0.0;
  std::size_t room_beacons = 0, house_beacons = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    const auto a = planner::plan_house(plan, per_room);
    auto t1 = std::chrono::steady_clock::now();
    const auto b = planner::plan_house(plan, house);
    auto t2 = std::chrono::steady_clock::now();
    room_s = std::chrono::duration<double>(t1 - t0).count();
    house_s = std::chrono::duration<double>(t2 - t1).count();
    room_beacons = a.beacons.size();
    house_beacons = b.beacons.size();
  }
  state.counters["rooms_beacons"] = static_cast<double>(room_beacons);
  state.counters["house_beacons"] = static_cast<double>(house_beacons);
  state.counters["rooms_s"] = room_s;
  state.counters["house_s"] = house_s;
  state.counters["time_ratio"] = room_s > 0 ? house_s / room_s : 0.0;
}
BENCHMARK(BM_WholeHouseAgainstRooms)->Arg(0)->Arg(10)->Arg(200)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
