#include "sappo/coverage/hearing.hpp"

#include <algorithm>
#include <cmath>

#include "beam_profile.hpp"
#include "sappo/core/beam.hpp"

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

namespace {

// SPEC §14's link for beacon b: k from the carrier and the speed of sound at the plan's
// temperature, α_air from ISO 9613-1 (humidity 50 % unless given) or its override, and R0
// given or calibrated so that both ends κ/2 off axis reach exactly the beacon's range.
BeamLink beam_link(const Beacon& b, const SystemParams& s) {
  namespace beam = core::beam;
  const double absorption = s.absorption_db_per_m ? *s.absorption_db_per_m
                                                  : beam::air_absorption_db_per_m(s.beam_frequency_hz, s.temperature_c,
                                                                                  s.humidity_pct.value_or(50.0));
  // The robot header's tables take theirs from the same function (firmware_config/src/model.cpp).
  const beam::Link<double> l =
      beam::plan_link(speed_of_sound(s.temperature_c), s.beam_frequency_hz, s.beam_piston_radius_m, s.beam_floor_db,
                      absorption, s.beam_r0_m.value_or(0.0), b.range_m, deg_to_rad(b.cone_deg));
  BeamLink link;
  link.k_a = l.k_a;
  link.floor_db = l.floor_db;
  link.absorption_db_m = l.absorption_db_m;
  link.r0_m = l.r0_m;
  link.cos_emitter = s.ring_sides > 0 ? std::cos(kPi / s.ring_sides) : 1.0;
  link.cos_tilt = std::cos(deg_to_rad(b.tilt_deg));
  link.sin_tilt = std::sin(deg_to_rad(b.tilt_deg));
  link.receivers = std::max(1, b.transducer_count());
  return link;
}

}  // namespace

HearingGeometry hearing_geometry(const Beacon& b, const SystemParams& s) {
  HearingGeometry g;
  g.model = hearing_model(s);
  g.position = b.position();
  g.beacon_z = b.z;
  g.emitter_z = s.emitter_height_m;
  g.yaw_rad = deg_to_rad(b.yaw_deg);
  g.arc_rad = deg_to_rad(b.arc_deg);
  const double dz = b.z - s.emitter_height_m;
  // Condition 1: slant range.
  const double horizontal_range = b.range_m > std::abs(dz) ? std::sqrt(b.range_m * b.range_m - dz * dz) : 0.0;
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
  if (g.model == HearingModel::beam) {
    g.beam = beam_link(b, s);
    g.profile = detail::shared_beam_profile(g);
    detail::profile_extent(*g.profile, g.arc_rad, g.d_min, g.d_max);
  }
  return g;
}

double blind_radius(const Beacon& beacon, const SystemParams& system) { return hearing_geometry(beacon, system).d_min; }

double beam_margin_db(const HearingGeometry& g, double d, double bearing_rad) {
  const BeamLink& l = g.beam;
  const double dz = g.beacon_z - g.emitter_z;
  const double s = std::hypot(d, dz);
  // cos ε and sin ε of the elevation below horizontal, ε = atan2(Δh, d).
  const double cos_e = s > 0.0 ? d / s : 1.0;
  const double sin_e = s > 0.0 ? dz / s : 0.0;
  // The best receiver: the gain only falls with the angle off axis, so it is the one whose
  // axis is nearest in azimuth (largest cos(β − ψ_i)).
  double best = -1.0;
  for (int i = 0; i < l.receivers; ++i) {
    const double psi = (i - (l.receivers - 1) / 2.0) * deg_to_rad(22.5);
    best = std::max(best, std::cos(bearing_rad - psi));
  }
  const double cos_r = l.cos_tilt * cos_e * best + l.sin_tilt * sin_e;
  const double cos_t = cos_e * l.cos_emitter;
  const core::beam::Link<double> link{l.k_a, l.floor_db, l.absorption_db_m, l.r0_m};
  return core::beam::margin_db_cos(link, s, cos_t, cos_r);
}

Region heard_region(const HearingGeometry& g, double max_step_rad) {
  if (g.hears_nothing()) return {};
  if (g.model == HearingModel::beam) return profile_region(*g.profile, g.position, g.yaw_rad);
  return geometry::annular_sector(g.position, g.d_min, g.d_max, g.yaw_rad - g.arc_rad / 2.0, g.arc_rad, max_step_rad);
}

bool heard_ignoring_sight(const HearingGeometry& g, Vec2 p) {
  const Vec2 v = p - g.position;
  const double d = geometry::norm(v);
  if (g.model == HearingModel::beam) {
    const double bearing = d == 0.0 ? 0.0 : std::remainder(std::atan2(v.y, v.x) - g.yaw_rad, 2.0 * kPi);
    return beam_margin_db(g, d, bearing) >= 0.0;
  }
  if (d < g.d_min || d > g.d_max) return false;
  if (g.arc_rad >= 2.0 * kPi) return true;
  if (d == 0.0) return true;
  double off = std::atan2(v.y, v.x) - g.yaw_rad;
  off = std::remainder(off, 2.0 * kPi);
  return std::abs(off) <= g.arc_rad / 2.0 + 1e-12;
}

double speed_of_sound(double temperature_c) { return 331.3 * std::sqrt(1.0 + temperature_c / 273.15); }

double range_sigma_m(const SystemParams& system) {
  return speed_of_sound(system.temperature_c) * system.sigma_tof_us * 1e-6;
}

}  // namespace sappo::coverage
