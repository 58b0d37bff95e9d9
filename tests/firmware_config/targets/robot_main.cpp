// The robot's side: load sappo_deployment.h into the localization core and localize in every
// room from the flights its own beacons would time. Built by the test suite for a Cortex-M4
// (single-precision FPU, no exceptions, no RTTI, no heap: the image is checked for malloc and
// operator new) and for the host, where it runs: exit code 0 means every fix came out right.
#include "sappo_deployment.h"

#include "sappo/core/core.hpp"

namespace {

using Real = float;  // the robot's FPU is single precision
using sappo::core::Vec2;

sappo_deployment::Deployment<Real> the_deployment;
volatile Real sink;  // keeps the results alive without I/O

// The flight the core's model assumes for a robot at p (centre distance less both apothems,
// projected on the line between the centres).
Real flight_us(int beacon, Vec2<Real> p, Real ring_apothem) {
  const sappo::core::BeaconSite<Real>& b = the_deployment.beacon(beacon);
  const Real d =
      the_deployment.model_floor_distance_m(beacon, p, ring_apothem, sappo_deployment::options<Real>().arc_margin_rad);
  return sappo::core::flight_from_horizontal_us(d, b.z_m - the_deployment.emitter_z_m, b.latency_us,
                                                sappo::core::speed_of_sound(Real(20)));
}

// SPEC §3's HDOP at p for the beacons heard[0..count): rows ((x − x_b)/s, (y − y_b)/s).
Real hdop_at(Vec2<Real> p, const int* heard, int count) {
  Real a = 0, b = 0, c = 0;
  for (int k = 0; k < count; ++k) {
    const sappo::core::BeaconSite<Real>& site = the_deployment.beacon(heard[k]);
    const Vec2<Real> d = p - site.position_m;
    const Real dz = site.z_m - the_deployment.emitter_z_m;
    const Real s2 = d.x * d.x + d.y * d.y + dz * dz;
    a += d.x * d.x / s2;
    b += d.x * d.y / s2;
    c += d.y * d.y / s2;
  }
  const Real det = a * c - b * b;
  return det > Real(1e-6) * (a + c) * (a + c) ? sappo::core::math::sqrt((a + c) / det) : Real(1e30);
}

}  // namespace

int main() {
  const char* error = nullptr;
  if (!sappo_deployment::load(&the_deployment, &error)) return 1;
  sappo_deployment::Localizer<Real> localizer(the_deployment, sappo_deployment::options<Real>());
  const Real ring_apothem = the_deployment.ring.mean_projected_apothem();
  int good = 0;
  for (int r = 0; r < the_deployment.room_count(); ++r) {
    // Points of a 0.5 m grid over the room where the robot fits and two or more beacons hear
    // it: from a cold start (no last fix) each must give the exact position and the room, or,
    // when two beacons leave both mirror roots possible, offer the truth as one of them.
    Vec2<Real> lo = the_deployment.room_vertices(r)[0], hi = lo;
    for (int i = 1; i < the_deployment.room_vertex_count(r); ++i) {
      const Vec2<Real> v = the_deployment.room_vertices(r)[i];
      lo = {v.x < lo.x ? v.x : lo.x, v.y < lo.y ? v.y : lo.y};
      hi = {v.x > hi.x ? v.x : hi.x, v.y > hi.y ? v.y : hi.y};
    }
    int good_here = 0;
    sappo_deployment::Fix<Real> fix;
    for (Real y = lo.y + Real(0.25); y < hi.y; y += Real(0.5)) {
      for (Real x = lo.x + Real(0.25); x < hi.x; x += Real(0.5)) {
        const Vec2<Real> p{x, y};
        if (the_deployment.room_at(p) != r || !the_deployment.navigable(p, Real(0))) continue;
        sappo::core::Reading<Real> readings[SAPPO_DEPLOYMENT_BEACONS];
        int heard[SAPPO_DEPLOYMENT_BEACONS];
        int count = 0;
        for (int b = 0; b < the_deployment.beacon_count(); ++b) {
          if (!the_deployment.hears(b, p)) continue;
          heard[count] = b;
          readings[count++] = {b, flight_us(b, p, ring_apothem), Real(20)};
        }
        if (count < 2) continue;
        localizer.reset();
        localizer.update(sappo::core::Cycle<Real>{Real(r), readings, count}, &fix);
        if (fix.status == sappo::core::FixStatus::kPoorGeometry) continue;  // HDOP above the limit
        // Two circles that nearly touch (p almost on the line of its two beacons: under the
        // beam model a beacon hears the robot at its foot) leave both roots centimetres from p
        // for a fraction of a millimetre of the apothems' model; the core calls them ambiguous
        // before it gets to their HDOP, which is far above the limit there.
        if (fix.status == sappo::core::FixStatus::kAmbiguous &&
            hdop_at(p, heard, count) > Real(SAPPO_HDOP_MAX_MILLI) / Real(1000))
          continue;
        if (fix.status == sappo::core::FixStatus::kAmbiguous) {
          // Two beacons and both mirror roots in reach: the truth must be one of them.
          if (sappo::core::norm(fix.position - p) > Real(1e-3) && sappo::core::norm(fix.alternative - p) > Real(1e-3))
            return 2;
          ++good_here;
          continue;
        }
        if (!fix.usable() || sappo::core::norm(fix.position - p) > Real(1e-3)) return 2;  // wrong fix
        if (fix.room != r) return 3;
        // The next burst: the echo wait, or (SAPPO_QUIET_CYCLE) once no wall bounce can beat
        // a direct path, between the replies being in (here 5 ms) and the echo wait.
        const Real latest = Real(SAPPO_MIN_CYCLE_MS) / Real(1000);
        const Real next = sappo_deployment::next_burst_delay_s(localizer, Real(0.005), Real(20));
        if (SAPPO_QUIET_CYCLE ? !(next >= Real(0.005) && next <= latest) : !(next == latest)) return 6;
        const Real quiet = localizer.quiet_delay_s(Real(0.005), latest, Real(20));
        if (!(quiet >= Real(0.005) && quiet <= latest)) return 6;
        ++good_here;
      }
    }
    if (good_here == 0) return 5;
    good += good_here;
    sink = fix.position.x + fix.position.y;
    // What the firmware does on entering room r: wake its battery beacons (seed §10.5).
    const sappo_room_t& room = sappo_rooms[r];
    for (unsigned w = 0; w < room.wake_count; ++w) {
      const unsigned id = sappo_wake_ids[room.first_wake + w];
      const int index = the_deployment.index_of_id(static_cast<uint8_t>(id));
      if (index < 0 || sappo_beacons[index].power != SAPPO_POWER_BATTERY) return 4;
      sink = Real(sappo_beacons[index].pipe_address[0]);
    }
    for (unsigned k = 0; k < room.neighbour_count; ++k) {
      sink = Real(sappo_room_neighbours[room.first_neighbour + k]);
    }
    sink = Real(sappo_room_names[r][0]) + Real(sappo_beacon_names[0][0]);
  }
  sink = Real(sappo_nrf_robot_address[0]) + Real(SAPPO_NRF_CHANNEL) + Real(SAPPO_SYNC_HOUSE_CODE) +
         Real(SAPPO_WAKE_BURST_MS) + Real(SAPPO_SLEEP_PERIOD_MS) + Real(SAPPO_MIN_CYCLE_MS);
  return good > 0 ? 0 : 5;
}
