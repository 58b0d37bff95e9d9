// The Localizer's tests' shared bench (tests/core/test_core_*.cpp): a deployment in
// rectangles with the flights its beacons would time, the seed's test room, two posts in the
// middle of a room, and one cycle through a localizer.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "random.hpp"
#include "sappo/core/core.hpp"

namespace sappo::core::localizer_test {

using sappo::test::PortableRandom;

inline constexpr double kDeg = kPi<double> / 180.0;

struct Site {
  double x, y, yaw_deg, arc_deg = 90;
};

// A deployment in one or more rectangles, and the flights its beacons would time.
template <class T, class L = DefaultLimits>
struct Bench {
  Deployment<T, L> deployment;
  double temperature_c = 20.0;

  void add_room(double x0, double y0, double x1, double y1) {
    const Vec2<T> v[4] = {{T(x0), T(y0)}, {T(x1), T(y0)}, {T(x1), T(y1)}, {T(x0), T(y1)}};
    ASSERT_TRUE(deployment.add_room(v, 4));
  }
  void add(const Site& s, double latency_us = 0.0, int room = 0) {
    BeaconSite<T> b;
    b.id = static_cast<std::uint8_t>(deployment.beacon_count() + 1);
    b.position_m = {T(s.x), T(s.y)};
    b.yaw_rad = T(s.yaw_deg * kDeg);
    b.arc_rad = T(s.arc_deg * kDeg);
    b.transducers = static_cast<int>(s.arc_deg / 22.5);
    b.latency_us = T(latency_us);
    b.room = room;
    ASSERT_TRUE(deployment.add_beacon(b));
  }
  // The flight the model assumes: centre distance less both apothems projected on the line
  // between the centres, lifted to the slant, at the speed of sound, plus the latency.
  // `emitter_apothem` < 0: the ring's mean projection (the heading unknown).
  double tof_us(int beacon, double x, double y, double emitter_apothem = -1.0) const {
    const BeaconSite<T>& b = deployment.beacon(beacon);
    const double a_r = emitter_apothem >= 0 ? emitter_apothem : double(deployment.ring.mean_projected_apothem());
    const double h =
        double(deployment.model_floor_distance_m(beacon, {T(x), T(y)}, T(a_r), LocalizerOptions<T>().arc_margin_rad));
    const double dh = double(b.z_m) - double(deployment.emitter_z_m);
    return flight_from_horizontal_us(h, dh, double(b.latency_us), speed_of_sound(temperature_c));
  }
  std::vector<Reading<T>> readings(const std::vector<int>& beacons, double x, double y) const {
    std::vector<Reading<T>> out;
    for (int b : beacons) out.push_back({b, T(tof_us(b, x, y)), T(temperature_c)});
    return out;
  }
};

// The seed's test room (10 × 4.5 m) with a beacon in each corner facing the room.
template <class T, class L = DefaultLimits>
Bench<T, L> seed_room() {
  Bench<T, L> s;
  s.add_room(0, 0, 10, 4.5);
  s.add({0, 0, 45}, 120.0);
  s.add({0, 4.5, -45}, 80.0);
  s.add({10, 0, 135}, 0.0);
  s.add({10, 4.5, 225}, 200.0);
  return s;
}

// Each reading taken as it comes, one cycle one fix: the tests of the geometry and the
// gating do without the range tracker's start-up hold (tested on its own).
template <class T>
LocalizerOptions<T> at_once() {
  LocalizerOptions<T> o;
  o.hold_until_tracked = false;
  return o;
}

template <class T, class L>
Fix<T, L> run(Localizer<T, L>& loc, const std::vector<Reading<T>>& r, double t = 0.0) {
  Fix<T, L> fix;
  loc.update(Cycle<T>{T(t), r.data(), static_cast<int>(r.size())}, &fix);
  return fix;
}

// Two 360° beacons in the middle of a room: only the room polygon can reject a root.
inline Bench<double> posts() {
  Bench<double> s;
  s.add_room(0, 0, 10, 4.5);
  s.add({2, 1, 0, 360});
  s.add({6, 1, 0, 360});
  return s;
}

}  // namespace sappo::core::localizer_test
