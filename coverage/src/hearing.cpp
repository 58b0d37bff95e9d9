#include "sappo/coverage/hearing.hpp"

#include <algorithm>
#include <cmath>

namespace sappo::coverage {
namespace {

using geometry::deg_to_rad;
using geometry::kPi;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Horizontal distances d > 0 at which the elevation ε = atan2(Δh, d) lies in [lo, hi]
// (radians, |lo|,|hi| ≤ π/2). ε is monotonic in d, so the answer is an interval.
void distance_interval(double dz, double lo, double hi, double& d_lo, double& d_hi) {
  if (lo > hi) {
    d_lo = kInf;
    d_hi = 0.0;
    return;
  }
  if (dz == 0.0) {  // ε = 0 everywhere
    d_lo = 0.0;
    d_hi = (lo <= 0.0 && 0.0 <= hi) ? kInf : 0.0;
    if (d_hi == 0.0) d_lo = kInf;
    return;
  }
  if (dz < 0.0) {  // mirror: ε ↦ −ε
    distance_interval(-dz, -hi, -lo, d_lo, d_hi);
    return;
  }
  // dz > 0: ε ∈ (0, π/2], decreasing in d; d = dz / tan ε.
  if (hi <= 0.0) {
    d_lo = kInf;
    d_hi = 0.0;
    return;
  }
  d_lo = hi >= kPi / 2 ? 0.0 : dz / std::tan(hi);
  d_hi = lo <= 0.0 ? kInf : dz / std::tan(lo);
}

}  // namespace

HearingGeometry hearing_geometry(const Beacon& b, const SystemParams& s) {
  HearingGeometry g;
  g.position = b.position();
  g.beacon_z = b.z;
  g.emitter_z = s.emitter_height_m;
  g.yaw_rad = deg_to_rad(b.yaw_deg);
  g.arc_rad = deg_to_rad(b.arc_deg);
  const double dz = b.z - s.emitter_height_m;
  // Condition 1: slant range.
  const double horizontal_range =
      b.range_m > std::abs(dz) ? std::sqrt(b.range_m * b.range_m - dz * dz) : 0.0;
  // Condition 3: elevation inside the beacon's cone (axis tilted down by tilt) and inside the
  // robot ring's cone (axis at emitter_tilt above horizontal, seen from the robot the beacon
  // is at elevation +ε when it is higher).
  const double beacon_half = deg_to_rad(b.cone_deg) / 2.0;
  const double ring_half = deg_to_rad(s.emitter_cone_deg) / 2.0;
  const double tilt = deg_to_rad(b.tilt_deg);
  const double ring_tilt = deg_to_rad(s.emitter_tilt_deg);
  const double lo = std::max({tilt - beacon_half, ring_tilt - ring_half, -kPi / 2});
  const double hi = std::min({tilt + beacon_half, ring_tilt + ring_half, kPi / 2});
  double d_lo = 0.0, d_hi = 0.0;
  distance_interval(dz, lo, hi, d_lo, d_hi);
  g.d_min = d_lo;
  g.d_max = std::min(d_hi, horizontal_range);
  return g;
}

double blind_radius(const Beacon& beacon, const SystemParams& system) {
  return hearing_geometry(beacon, system).d_min;
}

bool in_range_and_arc(const HearingGeometry& g, Vec2 p) {
  const Vec2 v = p - g.position;
  const double d = geometry::norm(v);
  if (d < g.d_min || d > g.d_max) return false;
  if (g.arc_rad >= 2.0 * kPi) return true;
  if (d == 0.0) return true;
  double off = std::atan2(v.y, v.x) - g.yaw_rad;
  off = std::remainder(off, 2.0 * kPi);
  return std::abs(off) <= g.arc_rad / 2.0 + 1e-12;
}

double speed_of_sound(double temperature_c) {
  return 331.3 * std::sqrt(1.0 + temperature_c / 273.15);
}

double range_sigma_m(const SystemParams& system) {
  return speed_of_sound(system.temperature_c) * system.sigma_tof_us * 1e-6;
}

}  // namespace sappo::coverage
