// The hearing model of SPEC §3 for one beacon, reduced to plane geometry.
//
// Conditions 1-3 of "beacon b hears p" depend only on the horizontal distance d and the
// bearing of p from b, so together they are an annular sector: d_min ≤ d ≤ d_max and the
// bearing within yaw ± arc/2. Condition 4 (line of sight) is the scene's business.
#pragma once

#include <limits>

#include "sappo/geometry/floorplan.hpp"

namespace sappo::coverage {

using geometry::Beacon;
using geometry::SystemParams;
using geometry::Vec2;

struct HearingGeometry {
  Vec2 position;
  double beacon_z = 0.0;
  double emitter_z = 0.0;
  double yaw_rad = 0.0;
  double arc_rad = 0.0;        // full horizontal arc; ≥ 2π means all around
  double d_min = 0.0;          // horizontal blind radius from the vertical cones
  double d_max = 0.0;          // min(horizontal range, outer cone limit); < d_min when deaf
  bool hears_nothing() const { return !(d_max > d_min); }
};

HearingGeometry hearing_geometry(const Beacon& beacon, const SystemParams& system);

// Horizontal radius of the near-field blind zone: with the defaults (Δh = 0.25 m, 30° cones)
// 0.25 / tan 15° = 0.933 m.
double blind_radius(const Beacon& beacon, const SystemParams& system);

// Conditions 1-3 of SPEC §3 at p (range, arc, vertical cones), boundaries inclusive.
bool in_range_and_arc(const HearingGeometry& g, Vec2 p);

// Speed of sound in air, m/s: 331.3·sqrt(1 + T/273.15) (SPEC §2).
double speed_of_sound(double temperature_c);

// Expected 1σ horizontal error per unit HDOP: c·σ_t (SPEC §3), metres.
double range_sigma_m(const SystemParams& system);

}  // namespace sappo::coverage
