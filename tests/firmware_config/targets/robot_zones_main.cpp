// The robot's side in a house of radio zones: sappo_deployment::Zones listens to one zone at a
// time and must localize all along a walk that crosses zone borders. Built for a Cortex-M4
// (no heap, no doubles: checked by the test) and for the host, where it runs the walk:
// WALK_X0, WALK_Y0 → WALK_X1, WALK_Y0 → WALK_X1, WALK_Y1 (metres; -D on the command line)
// at 0.5 m/s, a burst every 30 ms. The flights come from every beacon of the house that hears
// the robot (each zone's own beacons, loaded zone by zone); the robot gets those that report
// on the channel it listens to: its zone's members. Exit code 0: every fix right.
#include "sappo_deployment.h"

#include "sappo/core/core.hpp"

namespace {

using Real = float;  // the robot's FPU is single precision
using sappo::core::Vec2;

sappo_deployment::Zones<Real> the_zones;
volatile Real sink;

}  // namespace

#ifdef SAPPO_RUN_WALK
#include <stdio.h>

namespace {

// The truth: every zone's table in double, its home members being every beacon once.
sappo_deployment::ZoneDeployment<double> truth[SAPPO_ZONES];
// member_index[z][i]: beacon i's index in zone z's table, or -1.
int member_index[SAPPO_ZONES][SAPPO_DEPLOYMENT_BEACONS];

double flight_us(const sappo_deployment::ZoneDeployment<double>& d, int k, Vec2<double> p, double ring_apothem) {
  const sappo::core::BeaconSite<double>& b = d.beacon(k);
  const double floor_m =
      d.model_floor_distance_m(k, p, ring_apothem, sappo_deployment::options<double>().arc_margin_rad);
  return sappo::core::flight_from_horizontal_us(floor_m, b.z_m - d.emitter_z_m, b.latency_us,
                                                sappo::core::speed_of_sound(20.0));
}

int walk() {
  for (int z = 0; z < static_cast<int>(SAPPO_ZONES); ++z) {
    if (!sappo_deployment::load_zone(&truth[z], z)) return 1;
    for (int i = 0; i < static_cast<int>(SAPPO_DEPLOYMENT_BEACONS); ++i) member_index[z][i] = -1;
    for (int k = 0; k < sappo_zones[z].member_count; ++k)
      member_index[z][sappo_zone_members[sappo_zones[z].first_member + k]] = k;
  }
  if (!the_zones.enter(0, sappo_deployment::options<Real>())) return 1;
  const double ring_apothem = truth[0].ring.mean_projected_apothem();
  const double legs[3][2] = {{WALK_X0, WALK_Y0}, {WALK_X1, WALK_Y0}, {WALK_X1, WALK_Y1}};
  const double step = 0.5 * 0.030;
  int cycle = 0, fixes = 0, poor = 0, switches = 0, missed = 0, worst_cycle = -1;
  double worst = 0.0;
  bool started = false;
  for (int leg = 0; leg < 2; ++leg) {
    const double dx = legs[leg + 1][0] - legs[leg][0], dy = legs[leg + 1][1] - legs[leg][1];
    const double length = sqrt(dx * dx + dy * dy);
    for (double s = 0.0; s < length; s += step, ++cycle) {
      const Vec2<double> p{legs[leg][0] + dx * s / length, legs[leg][1] + dy * s / length};
      sappo::core::Reading<Real> readings[SAPPO_ZONE_MAX_BEACONS];
      int count = 0;
      const int zone = the_zones.zone();
      for (int z = 0; z < static_cast<int>(SAPPO_ZONES); ++z) {
        for (int k = 0; k < sappo_zones[z].home_count; ++k) {
          if (!truth[z].hears(k, p)) continue;
          const int house = sappo_zone_members[sappo_zones[z].first_member + k];
          const int j = member_index[zone][house];
          if (j < 0) {
            ++missed;  // it hears the robot, but does not report on this zone's channel
            continue;
          }
          readings[count++] = {j, Real(flight_us(truth[z], k, p, ring_apothem)), Real(20)};
        }
      }
      sappo_deployment::ZoneFix<Real> fix;
      if (the_zones.update(sappo::core::Cycle<Real>{Real(cycle) * Real(0.030), readings, count}, &fix)) ++switches;
      if (fix.status == sappo::core::FixStatus::kPoorGeometry) {
        // The house's own geometry (HDOP above the plan's limit, as in some of these doorways),
        // not the zones': the zone gave every reading (missed stays 0).
        ++poor;
        continue;
      }
      if (!fix.usable()) {
        if (started) {
          printf("cycle %d at (%.3f, %.3f), zone %d: no usable fix (status %d, %d readings)\n", cycle, p.x, p.y, zone,
                 static_cast<int>(fix.status), count);
          return 2;
        }
        continue;
      }
      started = true;
      ++fixes;
      const double ex = double(fix.position.x) - p.x, ey = double(fix.position.y) - p.y;
      const double e = sqrt(ex * ex + ey * ey);
      if (e > worst) worst = e, worst_cycle = cycle;
    }
  }
  printf(
      "walk: %d cycles, %d usable fixes, %d of poor geometry, %d zone switches, %d readings missed, worst fix "
      "%.4f m off (cycle %d)\n",
      cycle, fixes, poor, switches, missed, worst, worst_cycle);
  if (missed > 0) return 3;
  if (worst > 0.005) return 4;
  if (switches < WALK_MIN_SWITCHES) return 5;
  if (poor * 20 > cycle) return 6;  // more than 5 %: something else is wrong
  return 0;
}

}  // namespace

int main() { return walk(); }

#else

// On the robot's compiler: the zone machinery in the image (the walk needs the host's stdio).
int main() {
  if (!the_zones.enter(0, sappo_deployment::options<Real>())) return 1;
  sappo::core::Reading<Real> readings[2] = {{0, Real(5000), Real(20)}, {1, Real(6000), Real(20)}};
  sappo_deployment::ZoneFix<Real> fix;
  the_zones.update(sappo::core::Cycle<Real>{Real(0), readings, 2}, &fix);
  sink = fix.position.x + Real(the_zones.channel()) +
         sappo_deployment::next_burst_delay_s(the_zones.localizer(), Real(0.005), Real(20));
  return the_zones.zone();
}

#endif
