// The hearing models for one beacon, reduced to plane geometry.
//
// Both models' conditions besides line of sight depend only on the horizontal distance d and
// the bearing of p from b. The sector (SPEC §3 conditions 1-3) is an annular sector:
// d_min ≤ d ≤ d_max and the bearing within yaw ± arc/2. The beam (SPEC §14) is a link margin
// M(d, bearing) ≥ 0, whose heard set is a polar profile: per bearing, intervals of distance.
// Condition 4 (line of sight) is the scene's business, the same for both.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/region.hpp"

namespace sappo::coverage {

using geometry::Beacon;
using geometry::Region;
using geometry::SystemParams;
using geometry::Vec2;

using geometry::HearingModel;
inline HearingModel hearing_model(const SystemParams& system) { return system.hearing_model; }

// The link of SPEC §14 for one beacon: what the margin needs besides the geometry.
struct BeamLink {
  double k_a = 0.0;  // wavenumber × piston radius
  double floor_db = -20.0;
  double absorption_db_m = 0.0;  // α_air
  double r0_m = 0.0;             // on-axis range (given, or calibrated from range and cone)
  double cos_emitter = 1.0;      // cos δ_t: the ring's worst heading, 180°/ring_sides off
  double cos_tilt = 1.0, sin_tilt = 0.0;
  int receivers = 4;  // arc / 22.5°, axes 22.5° apart centred on the yaw
};

// A heard set in polar coordinates about the beacon: at each bearing (radians relative to the
// yaw, ascending over [−π, π]; the last equals the first plus 2π) the closed intervals of
// horizontal distance heard. Between two bearings the boundary is the chord.
struct PolarProfile {
  struct Interval {
    double lo, hi;
  };
  std::vector<double> bearings;
  std::vector<std::vector<Interval>> heard;
  double base_step_rad = 0.0;  // the uniform step refined near changes of topology
};

struct HearingGeometry {
  HearingModel model = HearingModel::sector;
  BeamLink beam;                                // beam only
  std::shared_ptr<const PolarProfile> profile;  // beam only: shared by every equal beacon
  Vec2 position;
  double beacon_z = 0.0;
  double emitter_z = 0.0;
  double yaw_rad = 0.0;
  double arc_rad = 0.0;  // full horizontal arc; ≥ 2π means all around
  // Sector: the blind radius from the vertical cones, and min(horizontal range, outer cone
  // limit), < d_min when deaf. Beam: the radius round the foot within which no bearing of the
  // arc is heard (0 with the default floor), and the farthest distance heard at any bearing.
  double d_min = 0.0;
  double d_max = 0.0;
  bool hears_nothing() const { return !(d_max > d_min) && !(model == HearingModel::beam && d_max > 0.0); }
};

HearingGeometry hearing_geometry(const Beacon& beacon, const SystemParams& system);

// Horizontal radius of the near-field blind zone: with the defaults (Δh = 0.25 m, 30° cones)
// 0.25 / tan 15° = 0.933 m.
double blind_radius(const Beacon& beacon, const SystemParams& system);

// Everything but line of sight at p, by the geometry's model: conditions 1-3 of SPEC §3
// (range, arc, vertical cones, boundaries inclusive), or M ≥ 0 of SPEC §14.
bool heard_ignoring_sight(const HearingGeometry& g, Vec2 p);

// The link margin of SPEC §14 in dB at horizontal distance d and bearing `bearing_rad`
// relative to the beacon's yaw (beam geometries only).
double beam_margin_db(const HearingGeometry& g, double d, double bearing_rad);

// Where the beacon hears the robot before line of sight: the annular sector (arcs in equal-area
// chords of at most max_step_rad), or the beam's polar profile as polygons.
Region heard_region(const HearingGeometry& g, double max_step_rad);

// The polar profile of {margin(d, bearing) ≥ 0} for 0 ≤ d ≤ d_cap over the whole circle:
// bearings every base_step_rad, refined down to kMinStep_rad wherever the number of intervals
// changes or an end leaves the chords by 0.2 mm; per bearing, kProfileSamples samples of d (with
// the true extremum of any local minimum heard or maximum deaf) and bisection of every change
// of sign to 1e-9 m. An interval narrower than d_cap/kSamples between two samples can be
// missed. Public so that tests can feed it other margins (the sector's, as a brick wall).
using MarginFn = std::function<double(double d, double bearing_rad)>;
PolarProfile polar_profile(const MarginFn& margin, double d_cap, double base_step_rad);
inline constexpr int kProfileSamples = 512;
// The beam's base bearing step: the sector's chord step (Scene::kArcStep_rad).
inline constexpr double kBeamProfileStep_rad = 0.5 * geometry::kPi / 180.0;
inline constexpr double kProfileMinStep_rad = 1e-4;
// The profile as a region about `centre` with the yaw `yaw_rad`. Chords of the base step sit on
// radii scaled by sqrt(h/sin h), so a circular arc keeps its exact area (as annular_sector).
Region profile_region(const PolarProfile& profile, Vec2 centre, double yaw_rad);

// Speed of sound in air, m/s: 331.3·sqrt(1 + T/273.15) (SPEC §2).
double speed_of_sound(double temperature_c);

// Expected 1σ horizontal error per unit HDOP: c·σ_t (SPEC §3), metres.
double range_sigma_m(const SystemParams& system);

}  // namespace sappo::coverage
