// Fixes per second of the localization core on one core, on a realistic workload: the robot
// drives a loop through the seed's 10 × 4.5 m test room, one burst every 30 ms, its flights
// timed with 25 µs of jitter (8.6 mm), by two beacons on one wall or by all four corners.
// Every fix goes through the whole Localizer: latency, speed of sound, height projection,
// apothems, gating against the last fix, then circles or least squares, covariance and room.
// The same loops through the motion filter (--filter motion). Beside them, the bare solvers,
// and as the baseline least squares from the beacons' centroid instead of the closed-form start.
//   ./build/bench/bench_firmware_config
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "sappo/core/core.hpp"

namespace {

using namespace sappo::core;

constexpr int kCycles = 1024;

template <class T>
struct Workload {
  Deployment<T> deployment;
  std::vector<Reading<T>> readings;  // kCycles × beacons
  std::vector<Vec2<T>> truth;
  int beacons = 0;
};

template <class T>
Workload<T> make_workload(int beacons) {
  Workload<T> w;
  w.beacons = beacons;
  const Vec2<T> room[4] = {{T(0), T(0)}, {T(10), T(0)}, {T(10), T(4.5)}, {T(0), T(4.5)}};
  w.deployment.add_room(room, 4);
  const double sites[4][3] = {{0, 0, 45}, {10, 0, 135}, {0, 4.5, -45}, {10, 4.5, 225}};
  for (int b = 0; b < 4; ++b) {
    BeaconSite<T> s;
    s.id = static_cast<std::uint8_t>(b + 1);
    s.position_m = {T(sites[b][0]), T(sites[b][1])};
    s.yaw_rad = T(sites[b][2] * kPi<double> / 180);
    s.room = 0;
    w.deployment.add_beacon(s);
  }
  std::mt19937_64 rng(7);
  std::normal_distribution<double> jitter_us(0.0, 25.0);
  const double c = speed_of_sound(20.0);
  const double apothems = double(w.deployment.ring.mean_apothem() + w.deployment.receivers.apothem());
  for (int i = 0; i < kCycles; ++i) {
    // A 2π loop of about 10 m: ~1 cm per burst.
    const double a = 2 * kPi<double> * i / kCycles;
    const Vec2<double> p{5.0 + 2.0 * std::cos(a), 2.6 + 1.0 * std::sin(a)};
    w.truth.push_back({T(p.x), T(p.y)});
    for (int b = 0; b < beacons; ++b) {
      const auto& s = w.deployment.beacon(b);
      const double d = std::hypot(p.x - double(s.position_m.x), p.y - double(s.position_m.y));
      const double tof = flight_from_horizontal_us(d - apothems, 0.25, 0.0, c) + jitter_us(rng);
      w.readings.push_back({b, T(tof), T(20)});
    }
  }
  return w;
}

template <class T>
void fixes(benchmark::State& state, int beacons, RangeFilter filter = RangeFilter::kNone) {
  const Workload<T> w = make_workload<T>(beacons);
  LocalizerOptions<T> options;
  options.filter = filter;
  Localizer<T> localizer(w.deployment, options);
  Fix<T> fix;
  long cycle = 0;
  int usable = 0;
  double error2 = 0;
  for (auto _ : state) {
    const int i = static_cast<int>(cycle % kCycles);
    // Seconds since a recent epoch: a float clock must not run for days (its steps grow).
    const T t = T(0.03 * static_cast<double>(cycle % (1 << 20)));
    localizer.update(Cycle<T>{t, &w.readings[static_cast<std::size_t>(i * beacons)], beacons}, &fix);
    benchmark::DoNotOptimize(fix.position);
    if (fix.usable()) {
      ++usable;
      error2 += double(squared_norm(fix.position - w.truth[static_cast<std::size_t>(i)]));
    }
    ++cycle;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["usable"] = static_cast<double>(usable) / static_cast<double>(cycle);
  state.counters["rmse_mm"] = 1e3 * std::sqrt(error2 / (usable > 0 ? usable : 1));
}

void BM_TwoBeaconFix_double(benchmark::State& s) { fixes<double>(s, 2); }
void BM_TwoBeaconFix_float(benchmark::State& s) { fixes<float>(s, 2); }
void BM_FourBeaconFix_double(benchmark::State& s) { fixes<double>(s, 4); }
void BM_FourBeaconFix_float(benchmark::State& s) { fixes<float>(s, 4); }
// The same loops through the motion filter (two Kalman filters of the position, every range).
void BM_TwoBeaconFix_Motion_float(benchmark::State& s) { fixes<float>(s, 2, RangeFilter::kMotion); }
void BM_FourBeaconFix_Motion_float(benchmark::State& s) { fixes<float>(s, 4, RangeFilter::kMotion); }
BENCHMARK(BM_TwoBeaconFix_double);
BENCHMARK(BM_TwoBeaconFix_float);
BENCHMARK(BM_FourBeaconFix_double);
BENCHMARK(BM_FourBeaconFix_float);
BENCHMARK(BM_TwoBeaconFix_Motion_float);
BENCHMARK(BM_FourBeaconFix_Motion_float);

// The solvers alone, on the corrected ranges of the same workload.
std::vector<RangeObservation<double>> observations(int beacons) {
  const Workload<double> w = make_workload<double>(beacons);
  const double c = speed_of_sound(20.0);
  const double apothems = w.deployment.ring.mean_apothem() + w.deployment.receivers.apothem();
  std::vector<RangeObservation<double>> out;
  for (const auto& r : w.readings) {
    double h = 0;
    project_to_floor(slant_from_flight_m(r.tof_us, 0.0, c), 0.25, &h);
    out.push_back({w.deployment.beacon(r.beacon).position_m, h + apothems, 1.0 / (0.0086 * 0.0086)});
  }
  return out;
}

void BM_IntersectCircles(benchmark::State& state) {
  const auto obs = observations(2);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto ci = intersect_circles(obs[i].beacon, obs[i].range_m, obs[i + 1].beacon, obs[i + 1].range_m);
    benchmark::DoNotOptimize(ci);
    i = (i + 2) % obs.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IntersectCircles);

template <bool kClosedFormStart>
void least_squares(benchmark::State& state) {
  const auto obs = observations(4);
  std::size_t i = 0;
  long iterations = 0;
  for (auto _ : state) {
    Vec2<double> x{5.0, 2.25};  // baseline: the beacons' centroid
    if (kClosedFormStart) linearized_position(&obs[i], 4, &x);
    const auto summary = solve_ranges(&obs[i], 4, &x);
    benchmark::DoNotOptimize(x);
    iterations += summary.iterations;
    i = (i + 4) % obs.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["lm_iterations"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
}
void BM_LeastSquares4_ClosedFormStart(benchmark::State& s) { least_squares<true>(s); }
void BM_LeastSquares4_CentroidStart_Baseline(benchmark::State& s) { least_squares<false>(s); }
BENCHMARK(BM_LeastSquares4_ClosedFormStart);
BENCHMARK(BM_LeastSquares4_CentroidStart_Baseline);

}  // namespace

BENCHMARK_MAIN();
