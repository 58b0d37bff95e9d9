// Exact, robust planar regions.
//
// A Region is a set of polygons with holes stored in fixed point (kFixedPerMetre units per
// metre, i.e. 0.1 µm). Boolean operations on integers are exact, so shared walls, collinear
// edges and beacons sitting on corners, the everyday degenerate cases of a floor plan, never
// make an operation fail or drop a piece. Rounding a vertex to the grid moves it by at most
// 0.07 µm, far below any length this tool reports.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sappo/geometry/types.hpp"

namespace sappo::geometry {

inline constexpr double kFixedPerMetre = 1e7;

struct FixedPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
  friend bool operator==(FixedPoint, FixedPoint) = default;
};
using FixedPath = std::vector<FixedPoint>;

// Largest distance between a true arc and the chords approximating it in offset().
inline constexpr double kOffsetArcTolerance_m = 1e-5;

class Region {
 public:
  Region() = default;
  static Region from_ring(const Ring& ring);
  static Region from_polygon(const Polygon& polygon);
  static Region from_polygons(const MultiPolygon& polygons);
  // Closed paths in fixed point with non-zero filling (orientation of holes opposite).
  static Region from_paths(std::vector<FixedPath> paths);
  // The same set by one non-zero union, without from_paths' strictly-simple pass (quadratic in
  // the vertices: 3 ms for a 1000-vertex star polygon): output as the booleans give it.
  static Region union_of_paths(std::vector<FixedPath> paths);
  // The same for rings known to be simple (annular sectors), by a faster road to the same
  // points: any other input may come out with other (equivalent) points.
  static Region from_simple_paths(std::vector<FixedPath> paths);

  bool empty() const { return paths_.empty(); }
  double area() const;  // m²
  Box bounds() const;
  // Point on the boundary counts as inside.
  bool contains(Vec2 p) const;
  MultiPolygon polygons() const;  // outer rings counter-clockwise, holes clockwise
  const std::vector<FixedPath>& paths() const { return paths_; }

  // Minkowski offset with round joins (delta < 0 erodes).
  Region offset(double delta_m) const;
  // The same with arcs in chords that stray at most `arc_tolerance_m` from them (coarser arcs
  // mean fewer vertices: the routes' visibility graph).
  Region offset(double delta_m, double arc_tolerance_m) const;
  // Union of discs of `radius` swept along each segment (capsules).
  static Region around_segments(std::span<const Segment> segments, double radius_m);

  friend Region intersection(const Region& a, const Region& b);
  friend Region union_of(const Region& a, const Region& b);
  friend Region difference(const Region& a, const Region& b);
  static Region union_all(std::span<const Region> regions);
  // Points covered by at least k of the regions (k ≥ 1), in one exact sweep: with every
  // region's own winding number 1 inside, k − 1 reversed copies of a box around everything
  // shift the winding so that "≥ k" becomes "positive".
  static Region at_least(std::span<const Region> regions, int k);

 private:
  std::vector<FixedPath> paths_;
};

Region intersection(const Region& a, const Region& b);
Region union_of(const Region& a, const Region& b);
Region difference(const Region& a, const Region& b);

inline FixedPoint to_fixed(Vec2 p) {
  return {static_cast<std::int64_t>(std::llround(p.x * kFixedPerMetre)),
          static_cast<std::int64_t>(std::llround(p.y * kFixedPerMetre))};
}
inline Vec2 from_fixed(FixedPoint p) {
  return {static_cast<double>(p.x) / kFixedPerMetre, static_cast<double>(p.y) / kFixedPerMetre};
}

// Polygon approximating the annular sector {centre + r·(cos t, sin t): r_in ≤ r ≤ r_out,
// start ≤ t ≤ start + sweep} (radians; sweep ≥ 2π gives an annulus or a disc). Each arc is
// cut into equal chords of at most max_step_rad, placed on a slightly larger radius so that
// every chord triangle has exactly the area of its circular sector: whole arcs keep their
// exact area, and a region cut by a straight wall errs by less than one chord's sagitta.
Region annular_sector(Vec2 centre, double r_in, double r_out, double start_rad, double sweep_rad, double max_step_rad);

// Ring helpers on plain doubles.
double signed_area(const Ring& ring);          // positive when counter-clockwise
bool point_in_ring(const Ring& ring, Vec2 p);  // boundary counts as inside
double distance_to_segment(Vec2 p, const Segment& s);
Vec2 closest_point_on_segment(Vec2 p, const Segment& s);
double distance_to_ring_boundary(const Ring& ring, Vec2 p);
Box bounds_of(const Ring& ring);

}  // namespace sappo::geometry
