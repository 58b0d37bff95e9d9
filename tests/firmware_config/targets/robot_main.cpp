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

// The flight the core's model assumes for a robot at p (centre distance less both apothems).
Real flight_us(const sappo::core::BeaconSite<Real>& b, Vec2<Real> p) {
  const Real d = sappo::core::norm(p - b.position_m) - the_deployment.ring.mean_apothem() -
                 the_deployment.receivers.apothem();
  return sappo::core::flight_from_horizontal_us(d, b.z_m - the_deployment.emitter_z_m, b.latency_us,
                                                sappo::core::speed_of_sound(Real(20)));
}

}  // namespace

int main() {
  const char* error = nullptr;
  if (!sappo_deployment::load(&the_deployment, &error)) return 1;
  sappo_deployment::Localizer<Real> localizer(the_deployment, sappo_deployment::options<Real>());
  int good = 0;
  for (int r = 0; r < the_deployment.room_count(); ++r) {
    // The room's vertex mean, and the beacons mounted in it.
    Vec2<Real> centre;
    const int n = the_deployment.room_vertex_count(r);
    for (int i = 0; i < n; ++i) centre = centre + the_deployment.room_vertices(r)[i];
    centre = (Real(1) / Real(n)) * centre;
    sappo::core::Reading<Real> readings[SAPPO_DEPLOYMENT_BEACONS];
    int count = 0;
    for (int b = 0; b < the_deployment.beacon_count(); ++b) {
      if (the_deployment.beacon(b).room == r) {
        readings[count++] = {b, flight_us(the_deployment.beacon(b), centre), Real(20)};
      }
    }
    localizer.reset();
    sappo_deployment::Fix<Real> fix;
    localizer.update(sappo::core::Cycle<Real>{Real(r), readings, count}, &fix);
    if (fix.usable()) {
      if (sappo::core::norm(fix.position - centre) > Real(1e-3)) return 2;  // wrong fix
      if (fix.room != r) return 3;
      ++good;
    }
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
