// SAPPO localization core: plane geometry (points, polygons, arcs).
//
// Part of the portable core (docs/firmware.md): header-only C++17, no heap, no exceptions, no
// I/O; the same code runs on the robot's microcontroller (T = float) and in the `sappo` tool
// (T = double). Depends on nothing but the C headers <math.h>, <float.h> and <stdint.h>.
#pragma once

#include "sappo/core/scalar.hpp"

// Bumped when a type or function of the core changes incompatibly; sappo_deployment.h checks it.
#define SAPPO_CORE_API_VERSION 4

namespace sappo::core {

template <class T>
inline constexpr T kPi = T(3.14159265358979323846);

template <class T>
struct Vec2 {
  T x = T(0);
  T y = T(0);

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(T s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, T s) { return {s * a.x, s * a.y}; }
};

template <class T>
constexpr T dot(Vec2<T> a, Vec2<T> b) { return a.x * b.x + a.y * b.y; }
template <class T>
constexpr T cross(Vec2<T> a, Vec2<T> b) { return a.x * b.y - a.y * b.x; }
template <class T>
constexpr T squared_norm(Vec2<T> a) { return a.x * a.x + a.y * a.y; }
template <class T>
inline T norm(Vec2<T> a) { return math::sqrt(a.x * a.x + a.y * a.y); }
template <class T>
inline Vec2<T> unit_vector(T angle_rad) { return {math::cos(angle_rad), math::sin(angle_rad)}; }

template <class T>
struct Box2 {
  Vec2<T> min{math::limits<T>::max(), math::limits<T>::max()};
  Vec2<T> max{math::limits<T>::lowest(), math::limits<T>::lowest()};

  void extend(Vec2<T> p) {
    if (p.x < min.x) min.x = p.x;
    if (p.y < min.y) min.y = p.y;
    if (p.x > max.x) max.x = p.x;
    if (p.y > max.y) max.y = p.y;
  }
  bool contains(Vec2<T> p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  bool overlaps(const Box2& b) const {
    return !(max.x < b.min.x || b.max.x < min.x || max.y < b.min.y || b.max.y < min.y);
  }
};

// Whether p lies inside the polygon v[0..n-1] (either orientation, no repeated closing vertex),
// by the crossing rule. Points exactly on an edge may go either way: the robot's centre stays
// `robot_radius_m` from every wall, so the callers never depend on the boundary.
template <class T>
bool inside_polygon(const Vec2<T>* v, int n, Vec2<T> p) {
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const Vec2<T> a = v[j];
    const Vec2<T> b = v[i];
    if ((b.y > p.y) != (a.y > p.y)) {
      // x of the edge at height p.y, compared without dividing: the sign of the denominator
      // decides the direction of the inequality.
      const T dy = b.y - a.y;
      const T lhs = (p.x - a.x) * dy;
      const T rhs = (b.x - a.x) * (p.y - a.y);
      if (dy > T(0) ? lhs < rhs : lhs > rhs) inside = !inside;
    }
  }
  return inside;
}

// A horizontal arc of directions, centre ± width/2, tested with two cross products instead of
// an atan2 per query (this runs for both roots of every two-beacon fix).
template <class T>
class ArcTest {
 public:
  ArcTest() = default;
  // width_rad ≥ 2π accepts every direction.
  ArcTest(T centre_rad, T width_rad) {
    if (width_rad >= T(2) * kPi<T>) {
      kind_ = Kind::kAll;
      return;
    }
    lo_ = unit_vector(centre_rad - width_rad / T(2));
    hi_ = unit_vector(centre_rad + width_rad / T(2));
    kind_ = width_rad <= kPi<T> ? Kind::kNarrow : Kind::kWide;
  }
  // Whether direction d (any length; the zero vector counts as inside) lies in the arc,
  // boundaries included.
  bool contains(Vec2<T> d) const {
    switch (kind_) {
      case Kind::kAll:
        return true;
      case Kind::kNarrow:  // at most a half turn: both boundary tests must pass
        return cross(lo_, d) >= T(0) && cross(d, hi_) >= T(0);
      case Kind::kWide:  // more than a half turn: outside only in the (narrow) complement
        return !(cross(hi_, d) > T(0) && cross(d, lo_) > T(0));
    }
    return true;
  }

 private:
  enum class Kind : uint8_t { kAll, kNarrow, kWide };
  Kind kind_ = Kind::kAll;
  Vec2<T> lo_;
  Vec2<T> hi_;
};

// Horizontal distances d > 0 at which the elevation atan2(dz, d) lies in [lo, hi] (radians,
// within ±π/2): an interval, since the elevation is monotonic in d. Empty: d_lo > d_hi.
template <class T>
void elevation_distances(T dz, T lo, T hi, T* d_lo, T* d_hi) {
  const T half_pi = kPi<T> / T(2);
  const T huge = math::limits<T>::max();
  if (lo > hi) {
    *d_lo = huge;
    *d_hi = T(0);
    return;
  }
  if (dz == T(0)) {  // the elevation is 0 at every distance
    const bool all = lo <= T(0) && T(0) <= hi;
    *d_lo = all ? T(0) : huge;
    *d_hi = all ? huge : T(0);
    return;
  }
  if (dz < T(0)) {  // mirror: ε ↦ −ε
    elevation_distances(-dz, -hi, -lo, d_lo, d_hi);
    return;
  }
  if (hi <= T(0)) {
    *d_lo = huge;
    *d_hi = T(0);
    return;
  }
  *d_lo = hi >= half_pi ? T(0) : dz / math::tan(hi);
  *d_hi = lo <= T(0) ? huge : dz / math::tan(lo);
}

}  // namespace sappo::core
