#include "ring_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sappo/geometry/region.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::geometry::detail {
namespace {

__extension__ typedef __int128 i128;  // GCC/Clang extension: exact products of 64-bit values

// Orientation on the fixed-point grid with 128-bit products: exact, so a polygon is judged
// simple or not without any tolerance.
int orient(FixedPoint a, FixedPoint b, FixedPoint c) {
  const i128 v = static_cast<i128>(b.x - a.x) * (c.y - a.y) - static_cast<i128>(b.y - a.y) * (c.x - a.x);
  return (v > 0) - (v < 0);
}

bool on_segment(FixedPoint a, FixedPoint b, FixedPoint p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_meet(FixedPoint a, FixedPoint b, FixedPoint c, FixedPoint d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

Vec2 meeting_point(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 r = b - a, s = d - c;
  const double den = cross(r, s);
  if (std::abs(den) < 1e-18) {
    // Collinear overlap: report the first endpoint lying on the other segment.
    for (Vec2 p : {c, d})
      if (distance_to_segment(p, {a, b}) < 1e-9) return p;
    return a;
  }
  const double t = cross(c - a, s) / den;
  return a + t * r;
}

}  // namespace

std::string num(double v) { return compact(v); }

std::string point_text(Vec2 p) {
  // Appending (rather than "(" + ...) sidesteps GCC 12's false -Wrestrict (bug 105329).
  std::string s = "(";
  s += num(p.x);
  s += ", ";
  s += num(p.y);
  s += ")";
  return s;
}

namespace {

// Whether two edges of the closed ring q fold back onto each other (adjacent) or meet
// (not adjacent): edges taken in order of their least x, each against the edges still open
// there.
bool folds_or_crosses(const std::vector<FixedPoint>& q) {
  const std::size_t n = q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const FixedPoint a = q[i], b = q[(i + 1) % n], c = q[(i + 2) % n];
    if (orient(a, b, c) == 0 &&
        (static_cast<i128>(b.x - a.x) * (c.x - b.x) + static_cast<i128>(b.y - a.y) * (c.y - b.y)) < 0) {
      return true;
    }
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  auto lo = [&](std::size_t e) { return std::min(q[e].x, q[(e + 1) % n].x); };
  auto hi = [&](std::size_t e) { return std::max(q[e].x, q[(e + 1) % n].x); };
  std::sort(order.begin(), order.end(), [&](std::size_t u, std::size_t v) { return lo(u) < lo(v); });
  std::vector<std::size_t> open;
  for (const std::size_t e : order) {
    const auto x = lo(e);
    std::size_t kept = 0;
    for (const std::size_t f : open) {
      if (hi(f) < x) continue;
      open[kept++] = f;
      const std::size_t i = std::min(e, f), j = std::max(e, f);
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent: the fold check above
      if (segments_meet(q[i], q[(i + 1) % n], q[j], q[(j + 1) % n])) return true;
    }
    open.resize(kept);
    open.push_back(e);
  }
  return false;
}

}  // namespace

std::optional<std::string> ring_problem(const Ring& ring) {
  const std::size_t n = ring.size();
  std::vector<FixedPoint> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = to_fixed(ring[i]);
  for (std::size_t i = 1; i < n; ++i) {
    if (q[i] == q[i - 1]) {
      return "vertex " + std::to_string(i) + " repeats vertex " + std::to_string(i - 1);
    }
  }
  std::vector<FixedPoint> distinct = q;
  std::sort(distinct.begin(), distinct.end(),
            [](FixedPoint a, FixedPoint b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 3) {
    return "needs at least 3 distinct vertices, has " + std::to_string(distinct.size());
  }
  // All vertices on one line: a zero-area polygon, whatever its folds.
  bool collinear = true;
  for (std::size_t i = 2; i < n && collinear; ++i) collinear = orient(q[0], q[1], q[i]) == 0;
  if (collinear) return "has zero area (all vertices lie on one line)";
  // The message names the first fold or crossing in edge order, which only the search over
  // every pair below finds; a sweep over the edges' x-extents says first whether there is one,
  // so that a valid ring of thousands of walls is not checked pair by pair.
  if (!folds_or_crosses(q)) {
    if (std::abs(signed_area(ring)) < 1e-6) return "has zero area";
    return std::nullopt;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const FixedPoint a = q[i], b = q[(i + 1) % n];
    // Adjacent edges share a vertex; they are wrong only when they fold back on each other.
    const FixedPoint c = q[(i + 2) % n];
    if (orient(a, b, c) == 0 &&
        (static_cast<i128>(b.x - a.x) * (c.x - b.x) + static_cast<i128>(b.y - a.y) * (c.y - b.y)) < 0) {
      return "self-intersecting at vertex " + std::to_string((i + 1) % n) +
             ": the edges on either side of it fold back onto each other";
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      const FixedPoint d0 = q[j], d1 = q[(j + 1) % n];
      if (segments_meet(a, b, d0, d1)) {
        const Vec2 at = meeting_point(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n]);
        return "self-intersecting at vertex " + std::to_string(j) + ": edge " + std::to_string(j) + "-" +
               std::to_string((j + 1) % n) + " meets edge " + std::to_string(i) + "-" + std::to_string((i + 1) % n) +
               " at " + point_text(at);
      }
    }
  }
  if (std::abs(signed_area(ring)) < 1e-6) return "has zero area";
  return std::nullopt;
}

bool segment_on_ring_boundary(const Ring& ring, const Segment& segment, double tolerance) {
  // Dense sampling is exact enough here: the tolerance is a centimetre and samples are
  // a few millimetres apart, so a segment cannot leave the boundary between two samples by more.
  const double len = segment.length();
  const int samples = std::max(2, static_cast<int>(std::ceil(len / 0.002)));
  for (int k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) / samples;
    const Vec2 p = segment.a + t * (segment.b - segment.a);
    if (distance_to_ring_boundary(ring, p) > tolerance) return false;
  }
  return true;
}

}  // namespace sappo::geometry::detail
