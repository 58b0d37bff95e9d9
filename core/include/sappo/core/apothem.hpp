// SAPPO localization core: the transducer arrays and the apothem correction (seed §12).
//
// A beacon times the flight between the robot's nearest emitter and its own nearest receiver,
// not between the two centres. Both arrays are regular polygons with a transducer in the middle
// of each side, so when the path runs along both apothems the centre-to-centre distance is the
// measured one plus the two apothems. That is the correction the core applies; when the path
// deviates from the apothems it overestimates slightly (seed figs. 40-45):
// apothem_correction_error() computes by how much, exactly.
//
// Robot ring (seed figs. 35-38): `sides` sides of `side_m`, cut in two halves along the robot's
// forward axis (the cut passes through two vertices when the side count is even) and moved
// apart by `gap_m`. In the robot's frame (x forward, y left) emitter k faces (k + ½)·360°/n and
// sits at apothem·(cos, sin) of that angle, shifted by ±gap/2 along y (left half up, right
// half down). Its distance from the ring centre is its modified apothem (seed eqs. 22-25).
//
// Beacon array (SPEC §2): one receiver per transducer on consecutive faces of a regular
// polygon of `faces_per_turn` faces of `side_m` (16 faces: one per 22.5° of arc, so a 90°
// beacon holds 4), the polygon centred on the beacon's plan position.
#pragma once


#include "sappo/core/geometry.hpp"
#include "sappo/core/scalar.hpp"

namespace sappo::core {

// Seed eq. 21: circumradius of a regular polygon of n sides of length l, r = l / (2 sin(180°/n)).
template <class T>
T polygon_circumradius(int sides, T side_m) {
  if (sides < 3) return T(0);
  return side_m / (T(2) * math::sin(kPi<T> / T(sides)));
}

// Seed eq. 20: apothem a = sqrt(r² − (l/2)²) = l / (2 tan(180°/n)); 0 for a point transducer
// (fewer than 3 sides or a side of 0).
template <class T>
T polygon_apothem(int sides, T side_m) {
  if (sides < 3) return T(0);
  const T r = polygon_circumradius(sides, side_m);
  const T half = side_m / T(2);
  return math::sqrt((r - half) * (r + half));
}

template <class T>
struct RingGeometry {
  int sides = 12;         // seed §12: DANI 12, RODI 8; 0 is a point emitter
  T side_m = T(0.045);
  T gap_m = T(0);         // between the two halves

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (sides != 0 && (sides < 3 || sides > 64)) why = "ring sides: must be 0 (point) or 3..64";
    else if (!(side_m >= T(0) && side_m <= T(1))) why = "ring side_m: must be in [0, 1]";
    else if (!(gap_m >= T(0) && gap_m <= T(1))) why = "ring gap_m: must be in [0, 1]";
    if (error) *error = why;
    return why == nullptr;
  }

  int emitter_count() const { return sides >= 3 ? sides : 1; }
  T apothem() const { return polygon_apothem(sides, side_m); }

  // Direction emitter k faces, robot frame, radians from the forward axis.
  T emitter_normal_rad(int k) const {
    return (T(k) + T(0.5)) * T(2) * kPi<T> / T(emitter_count());
  }

  // Position of emitter k relative to the ring centre, robot frame.
  Vec2<T> emitter_offset(int k) const {
    if (sides < 3) return {T(0), T(0)};
    const T phi = emitter_normal_rad(k);
    const T s = math::sin(phi);
    const T a = apothem();
    const T shift = s > T(1e-6) ? gap_m / T(2) : (s < T(-1e-6) ? -gap_m / T(2) : T(0));
    return {a * math::cos(phi), a * s + shift};
  }

  // Seed eqs. 22-25: the distance from the ring centre to emitter k.
  T modified_apothem(int k) const { return norm(emitter_offset(k)); }

  // The correction used when the robot's heading is unknown: the mean over the emitters
  // (all equal without a gap).
  T mean_apothem() const {
    if (sides < 3) return T(0);
    if (gap_m == T(0)) return apothem();
    T sum = T(0);
    for (int k = 0; k < sides; ++k) sum += modified_apothem(k);
    return sum / T(sides);
  }

  // The ring's part of the centre distance along a flight that leaves towards `bearing_rad`
  // (robot frame): the largest projection of an emitter's offset on that direction, the
  // nearest emitter's. The apothem itself only when that emitter faces the beacon squarely;
  // up to a(1 − cos(180°/n)) less when the beacon lies between two normals (seed figs. 40-44).
  T projected_apothem(T bearing_rad) const {
    if (sides < 3) return T(0);
    const Vec2<T> u{math::cos(bearing_rad), math::sin(bearing_rad)};
    T best = dot(emitter_offset(0), u);
    for (int k = 1; k < sides; ++k) {
      const T p = dot(emitter_offset(k), u);
      if (p > best) best = p;
    }
    return best;
  }

  // projected_apothem() averaged over every direction: what the ring adds on average when the
  // robot's heading is unknown. a·sin(π/n)/(π/n) without a gap (0.97 mm short of the apothem
  // for 12 sides of 45 mm); with a gap, the mean over `samples` directions.
  T mean_projected_apothem(int samples = 720) const {
    if (sides < 3) return T(0);
    if (gap_m == T(0)) {
      const T half = kPi<T> / T(sides);
      return apothem() * math::sin(half) / half;
    }
    T sum = T(0);
    for (int i = 0; i < samples; ++i) sum += projected_apothem((T(i) + T(0.5)) * T(2) * kPi<T> / T(samples));
    return sum / T(samples);
  }

  // The emitter whose normal is closest to a direction given in the robot frame (radians).
  int facing_emitter(T bearing_rad) const {
    const int n = emitter_count();
    // Emitter k faces (k + ½)·360°/n, so it is the nearest for bearings in [k, k + 1)·360°/n.
    T turns = bearing_rad / (T(2) * kPi<T>);
    turns -= math::floor(turns);
    int k = static_cast<int>(math::floor(turns * T(n)));
    if (k < 0) k = 0;
    if (k >= n) k = n - 1;
    return k;
  }
};

// A beacon's receivers' normals (`transducers` of them spread evenly over yaw_rad ± arc_rad/2),
// for the cosine of the deviation δ between the line to a robot and the nearest normal: at
// most half a receiver's angle inside the arc; beyond it δ grows, and it is taken as at most
// `most_rad` more than that half, where the beacon stops hearing (the localizer's arc margin).
// Built once per beacon, it answers without trigonometry: the first normal, the turn from one
// to the next, their count, and the least cosine counted.
template <class T>
struct ReceiverNormals {
  Vec2<T> first{T(1), T(0)};
  T turn_cos = T(1), turn_sin = T(0);
  int count = 1;
  T least_cos = T(1);

  ReceiverNormals() = default;
  ReceiverNormals(T yaw_rad, T arc_rad, int transducers, T most_rad) {
    count = transducers > 0 ? transducers : 1;
    const T step = arc_rad / T(count);
    first = unit_vector(yaw_rad - arc_rad / T(2) + step / T(2));
    turn_cos = math::cos(step);
    turn_sin = math::sin(step);
    least_cos = math::cos(step / T(2) + most_rad);
  }

  // cos δ for a unit vector u from the beacon towards the robot: the largest cosine between
  // u and a normal (the nearest normal's), no less than the cap's.
  T nearest_cos(Vec2<T> u) const {
    Vec2<T> n = first;
    T best = least_cos;
    for (int j = 0; j < count; ++j) {
      const T c = dot(n, u);
      if (c > best) best = c;
      n = {n.x * turn_cos - n.y * turn_sin, n.x * turn_sin + n.y * turn_cos};
    }
    return best;
  }
};

template <class T>
struct ReceiverArray {
  int faces_per_turn = 16;  // one face per 22.5° transducer
  T side_m = T(0.045);

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (faces_per_turn < 3 || faces_per_turn > 64) why = "receiver faces_per_turn: must be 3..64";
    else if (!(side_m >= T(0) && side_m <= T(1))) why = "receiver side_m: must be in [0, 1]";
    if (error) *error = why;
    return why == nullptr;
  }
  T apothem() const { return polygon_apothem(faces_per_turn, side_m); }

  // The array's part of the centre distance along a flight from a robot at `bearing_rad`
  // (floor plan frame) from a beacon whose `transducers` receivers spread evenly over
  // yaw_rad ± arc_rad/2: the apothem projected on the line to the robot, a·cos δ with δ the
  // deviation of the nearest receiver's normal from it (ReceiverNormals).
  T projected_apothem(T yaw_rad, T arc_rad, int transducers, T bearing_rad, T most_rad) const {
    return apothem() * ReceiverNormals<T>(yaw_rad, arc_rad, transducers, most_rad).nearest_cos(unit_vector(bearing_rad));
  }
};

// The error of the apothem correction (seed figs. 43-44), metres, ≥ 0: centres `distance_m`
// apart horizontally; the emitter's normal deviates `robot_deviation_rad` from the line between
// the centres and the receiver's normal `beacon_deviation_rad` (to the same side). The measured
// transducer distance plus both apothems, minus the true centre distance. The height difference
// drops out: the core removes it (eq. 14) before adding the apothems.
template <class T>
T apothem_correction_error(T apothem_robot_m, T apothem_beacon_m, T distance_m,
                           T robot_deviation_rad, T beacon_deviation_rad) {
  const Vec2<T> emitter = apothem_robot_m * unit_vector(robot_deviation_rad);
  const Vec2<T> receiver = Vec2<T>{distance_m, T(0)} +
                           apothem_beacon_m * Vec2<T>{-math::cos(beacon_deviation_rad),
                                                      math::sin(beacon_deviation_rad)};
  return norm(receiver - emitter) + apothem_robot_m + apothem_beacon_m - distance_m;
}

// The flight a beacon actually times, metres: the shortest slant between any emitter of the
// ring (centre `robot_m` at height emitter_z_m, heading `heading_rad`) and any receiver of the
// beacon (centre `beacon_m` at beacon_z_m; `transducers` receivers spread evenly over
// yaw ± arc/2). For simulators: the core's correction assumes the aligned path instead.
template <class T>
T shortest_flight_m(const RingGeometry<T>& ring, Vec2<T> robot_m, T heading_rad, T emitter_z_m,
                    const ReceiverArray<T>& array, Vec2<T> beacon_m, T beacon_z_m, T yaw_rad,
                    T arc_rad, int transducers) {
  const T c = math::cos(heading_rad);
  const T s = math::sin(heading_rad);
  const T dh = beacon_z_m - emitter_z_m;
  const T ab = array.apothem();
  const int nr = transducers > 0 ? transducers : 1;
  T best = math::limits<T>::max();
  for (int j = 0; j < nr; ++j) {
    const T normal = yaw_rad - arc_rad / T(2) + (T(j) + T(0.5)) * arc_rad / T(nr);
    const Vec2<T> receiver = beacon_m + ab * unit_vector(normal);
    for (int k = 0; k < ring.emitter_count(); ++k) {
      const Vec2<T> o = ring.emitter_offset(k);
      const Vec2<T> emitter = robot_m + Vec2<T>{c * o.x - s * o.y, s * o.x + c * o.y};
      const T d2 = squared_norm(receiver - emitter) + dh * dh;
      if (d2 < best) best = d2;
    }
  }
  return math::sqrt(best);
}

}  // namespace sappo::core
