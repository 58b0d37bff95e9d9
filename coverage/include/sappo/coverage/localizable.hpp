// SPEC §3's "localizable", once: the coverage grid, the planner's objective, the point
// evaluation and the maps all decide it here, so that the planner optimises exactly what the
// report states. Inline: the planner calls it for every cell it scores.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>

#include "sappo/geometry/floorplan.hpp"

namespace sappo::coverage {

using geometry::Beacon;
using geometry::Vec2;

// HDOP at p (SPEC §3) for the n beacons hearing[0..n) of `beacons`, the emitter at height ze:
// sqrt(trace((HᵀH)⁻¹)) with rows ((x − x_b)/s, (y − y_b)/s), s the slant range; +inf where
// the geometry is singular.
inline double hdop_at(Vec2 p, std::span<const Beacon> beacons, const int* hearing, int n, double ze) {
  double a = 0.0, b = 0.0, c = 0.0;
  for (int k = 0; k < n; ++k) {
    const Beacon& bc = beacons[static_cast<std::size_t>(hearing[k])];
    const double dx = p.x - bc.x, dy = p.y - bc.y, dz = bc.z - ze;
    const double s2 = dx * dx + dy * dy + dz * dz;
    if (s2 <= 0.0) return std::numeric_limits<double>::infinity();
    a += dx * dx / s2;
    b += dx * dy / s2;
    c += dy * dy / s2;
  }
  const double det = a * c - b * b;
  // Relative test: collinear geometry leaves det at rounding level of (a + c)².
  if (!(det > 1e-12 * (a + c) * (a + c))) return std::numeric_limits<double>::infinity();
  return std::sqrt((a + c) / det);
}

// Mirror ambiguity's candidate (SPEC §3): when the n beacons hearing[0..n) of `beacons` lie on
// one line (always so for two), the mirror image of p across it; nothing otherwise.
inline std::optional<Vec2> mirror_image(Vec2 p, std::span<const Beacon> beacons, const int* hearing, int n) {
  if (n < 2) return std::nullopt;
  const Vec2 u0 = beacons[static_cast<std::size_t>(hearing[0])].position();
  const Vec2 d = beacons[static_cast<std::size_t>(hearing[1])].position() - u0;
  const double len = geometry::norm(d);
  if (!(len > 1e-9)) return std::nullopt;
  const Vec2 u = (1.0 / len) * d;
  for (int k = 2; k < n; ++k) {
    const Vec2 q = beacons[static_cast<std::size_t>(hearing[k])].position();
    if (std::abs(geometry::cross(u, q - u0)) > 1e-6) return std::nullopt;
  }
  const Vec2 rel = p - u0;
  const Vec2 mirror = u0 + (2.0 * geometry::dot(rel, u)) * u - rel;
  if (!(geometry::distance(mirror, p) > 1e-9)) return std::nullopt;
  return mirror;
}

// SPEC §3 at one point.
struct PointCoverage {
  int count = 0;  // beacons that hear p
  double hdop = std::numeric_limits<double>::infinity();
  bool ambiguous = false;
  bool localizable = false;  // navigable, not ambiguous, HDOP within hdop_max
};

// Localizable(p) (SPEC §3) from its parts: the one place the rule is written.
inline bool is_localizable(int count, bool navigable, bool ambiguous, double hdop, double hdop_max) {
  return count >= 2 && navigable && !ambiguous && hdop <= hdop_max;
}

// The verdict at p from the n beacons hearing[0..n) that hear it. `all_hear_mirror(m)` says
// whether m is in the house's navigable region and heard by every one of those beacons: each
// caller answers it its own way (masks on a grid, ray casting at a point).
template <class AllHearMirror>
PointCoverage judge_point(Vec2 p, bool navigable, std::span<const Beacon> beacons, const int* hearing, int n,
                          double emitter_z, double hdop_max, AllHearMirror&& all_hear_mirror) {
  PointCoverage c;
  c.count = n;
  if (n < 2) return c;
  c.hdop = hdop_at(p, beacons, hearing, n, emitter_z);
  if (const auto mirror = mirror_image(p, beacons, hearing, n)) c.ambiguous = all_hear_mirror(*mirror);
  c.localizable = is_localizable(n, navigable, c.ambiguous, c.hdop, hdop_max);
  return c;
}

}  // namespace sappo::coverage
