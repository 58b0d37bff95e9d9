// Region on top of Clipper 6 (Debian's libpolyclipping): integer Vatti clipping is exact and
// does not fail on the coincident and collinear edges that floor plans are made of.
#include "sappo/geometry/region.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sappo::geometry {
namespace {

namespace cl = ClipperLib;
constexpr double kArea = kFixedPerMetre * kFixedPerMetre;

cl::Paths to_clipper(const std::vector<FixedPath>& paths) {
  cl::Paths out;
  out.reserve(paths.size());
  for (const auto& path : paths) {
    cl::Path p;
    p.reserve(path.size());
    for (const auto& q : path) p.emplace_back(q.x, q.y);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<FixedPath> from_clipper(const cl::Paths& paths) {
  std::vector<FixedPath> out;
  out.reserve(paths.size());
  for (const auto& path : paths) {
    if (path.size() < 3) continue;
    FixedPath p;
    p.reserve(path.size());
    for (const auto& q : path) p.push_back({q.X, q.Y});
    out.push_back(std::move(p));
  }
  return out;
}

FixedPath ring_to_fixed(const Ring& ring) {
  FixedPath path;
  path.reserve(ring.size());
  for (const auto& v : ring) {
    auto q = to_fixed(v);
    if (path.empty() || !(path.back() == q)) path.push_back(q);
  }
  while (path.size() > 1 && path.front() == path.back()) path.pop_back();
  return path;
}

std::vector<FixedPath> boolean(const std::vector<FixedPath>& a, const std::vector<FixedPath>& b, cl::ClipType type) {
  cl::Clipper clipper;
  clipper.AddPaths(to_clipper(a), cl::ptSubject, true);
  clipper.AddPaths(to_clipper(b), cl::ptClip, true);
  cl::Paths solution;
  clipper.Execute(type, solution, cl::pftNonZero, cl::pftNonZero);
  return from_clipper(solution);
}

Ring path_to_ring(const cl::Path& path) {
  Ring ring;
  ring.reserve(path.size());
  for (const auto& q : path) ring.push_back(from_fixed({q.X, q.Y}));
  return ring;
}

void collect(const cl::PolyNode& node, MultiPolygon& out) {
  // `node` is an outer ring; its children are holes, whose children are outer rings again.
  Polygon polygon;
  polygon.outer = path_to_ring(node.Contour);
  if (signed_area(polygon.outer) < 0) std::reverse(polygon.outer.begin(), polygon.outer.end());
  for (const cl::PolyNode* hole : node.Childs) {
    Ring ring = path_to_ring(hole->Contour);
    if (signed_area(ring) > 0) std::reverse(ring.begin(), ring.end());
    polygon.holes.push_back(std::move(ring));
    for (const cl::PolyNode* island : hole->Childs) collect(*island, out);
  }
  out.push_back(std::move(polygon));
}

}  // namespace

Region Region::from_ring(const Ring& ring) {
  FixedPath path = ring_to_fixed(ring);
  if (path.size() < 3) return {};
  // Normalise through a union so that either orientation gives the same filled region; the
  // strictly simple union only where a point repeats (from_simple_paths: the strict pass is
  // quadratic in the ring's points, and rooms come with thousands).
  cl::Path cp;
  for (const auto& q : path) cp.emplace_back(q.x, q.y);
  if (!cl::Orientation(cp)) std::reverse(path.begin(), path.end());
  return from_simple_paths({std::move(path)});
}

Region Region::from_polygon(const Polygon& polygon) {
  Region outer = from_ring(polygon.outer);
  for (const auto& hole : polygon.holes) outer = difference(outer, from_ring(hole));
  return outer;
}

Region Region::from_polygons(const MultiPolygon& polygons) {
  std::vector<Region> parts;
  parts.reserve(polygons.size());
  for (const auto& p : polygons) parts.push_back(from_polygon(p));
  return union_all(parts);
}

// Whether any point occurs twice in a ring of the solution (where Clipper's strictly simple
// pass would split the ring).
static bool repeats_a_point(const cl::Paths& paths) {
  std::vector<std::pair<cl::cInt, cl::cInt>> points;
  for (const auto& path : paths) {
    points.clear();
    for (const auto& q : path) points.emplace_back(q.X, q.Y);
    std::sort(points.begin(), points.end());
    if (std::adjacent_find(points.begin(), points.end()) != points.end()) return true;
  }
  return false;
}

Region Region::from_paths(std::vector<FixedPath> paths) {
  cl::Paths solution;
  cl::SimplifyPolygons(to_clipper(paths), solution, cl::pftNonZero);
  Region r;
  r.paths_ = from_clipper(solution);
  return r;
}

Region Region::union_of_paths(std::vector<FixedPath> paths) {
  cl::Clipper clipper;
  clipper.AddPaths(to_clipper(paths), cl::ptSubject, true);
  cl::Paths solution;
  clipper.Execute(cl::ctUnion, solution, cl::pftNonZero, cl::pftNonZero);
  Region r;
  r.paths_ = from_clipper(solution);
  return r;
}

Region Region::from_simple_paths(std::vector<FixedPath> paths) {
  // SimplifyPolygons is a union with StrictlySimple, whose last pass over each output ring is
  // quadratic in its points (a covered region's 360-point sector: half the planner's time) and
  // splits rings only where they repeat a point. On simple rings the plain union gives the same
  // points (tests/geometry/test_region.cpp); where a point repeats, the strict union decides.
  const cl::Paths input = to_clipper(paths);
  Region plain = union_of_paths(std::move(paths));
  if (!repeats_a_point(input) && !repeats_a_point(to_clipper(plain.paths_))) return plain;
  cl::Paths solution;
  cl::SimplifyPolygons(input, solution, cl::pftNonZero);
  Region r;
  r.paths_ = from_clipper(solution);
  return r;
}

double Region::area() const {
  double sum = 0.0;
  for (const auto& path : paths_) {
    // Shoelace on integers; the products stay exact in long double for coordinates < 10⁹.
    long double twice = 0.0L;
    for (std::size_t i = 0, n = path.size(); i < n; ++i) {
      const auto& a = path[i];
      const auto& b = path[(i + 1) % n];
      twice += static_cast<long double>(a.x) * static_cast<long double>(b.y) -
               static_cast<long double>(b.x) * static_cast<long double>(a.y);
    }
    sum += static_cast<double>(twice / 2.0L);
  }
  return sum / kArea;
}

Box Region::bounds() const {
  Box box = Box::none();
  for (const auto& path : paths_) {
    for (const auto& q : path) box.extend(from_fixed(q));
  }
  return box;
}

bool Region::contains(Vec2 p) const {
  const auto q = to_fixed(p);
  const cl::IntPoint pt(q.x, q.y);
  int winding = 0;
  for (const auto& path : paths_) {
    cl::Path cp;
    cp.reserve(path.size());
    for (const auto& v : path) cp.emplace_back(v.x, v.y);
    const int where = cl::PointInPolygon(pt, cp);
    if (where == -1) return true;
    if (where == 1) winding += cl::Orientation(cp) ? 1 : -1;
  }
  return winding != 0;
}

MultiPolygon Region::polygons() const {
  cl::Clipper clipper;
  clipper.AddPaths(to_clipper(paths_), cl::ptSubject, true);
  cl::PolyTree tree;
  clipper.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
  MultiPolygon out;
  for (const cl::PolyNode* outer : tree.Childs) collect(*outer, out);
  return out;
}

Region Region::offset(double delta_m) const { return offset(delta_m, kOffsetArcTolerance_m); }

Region Region::offset(double delta_m, double arc_tolerance_m) const {
  cl::ClipperOffset offsetter(2.0, arc_tolerance_m * kFixedPerMetre);
  offsetter.AddPaths(to_clipper(paths_), cl::jtRound, cl::etClosedPolygon);
  cl::Paths solution;
  offsetter.Execute(solution, delta_m * kFixedPerMetre);
  Region r;
  r.paths_ = from_clipper(solution);
  return r;
}

Region Region::around_segments(std::span<const Segment> segments, double radius_m) {
  Region r;
  if (segments.empty() || radius_m <= 0.0) return r;
  cl::ClipperOffset offsetter(2.0, kOffsetArcTolerance_m * kFixedPerMetre);
  for (const auto& s : segments) {
    const auto a = to_fixed(s.a);
    const auto b = to_fixed(s.b);
    cl::Path path{cl::IntPoint(a.x, a.y), cl::IntPoint(b.x, b.y)};
    offsetter.AddPath(path, cl::jtRound, cl::etOpenRound);
  }
  cl::Paths solution;
  offsetter.Execute(solution, radius_m * kFixedPerMetre);
  r.paths_ = from_clipper(solution);
  return r;
}

Region intersection(const Region& a, const Region& b) {
  Region r;
  if (a.empty() || b.empty()) return r;
  r.paths_ = boolean(a.paths_, b.paths_, cl::ctIntersection);
  return r;
}

Region union_of(const Region& a, const Region& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  Region r;
  r.paths_ = boolean(a.paths_, b.paths_, cl::ctUnion);
  return r;
}

Region difference(const Region& a, const Region& b) {
  if (a.empty() || b.empty()) return a;
  Region r;
  r.paths_ = boolean(a.paths_, b.paths_, cl::ctDifference);
  return r;
}

Region Region::union_all(std::span<const Region> regions) {
  cl::Clipper clipper;
  bool any = false;
  for (const auto& region : regions) {
    if (region.empty()) continue;
    clipper.AddPaths(to_clipper(region.paths_), cl::ptSubject, true);
    any = true;
  }
  Region r;
  if (!any) return r;
  cl::Paths solution;
  clipper.Execute(cl::ctUnion, solution, cl::pftNonZero, cl::pftNonZero);
  r.paths_ = from_clipper(solution);
  return r;
}

Region Region::at_least(std::span<const Region> regions, int k) {
  Region r;
  if (k < 1) return r;
  cl::Clipper clipper;
  int nonempty = 0;
  std::int64_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool first = true;
  for (const auto& region : regions) {
    if (region.empty()) continue;
    ++nonempty;
    for (const auto& path : region.paths_) {
      for (const auto& q : path) {
        if (first) {
          x0 = x1 = q.x;
          y0 = y1 = q.y;
          first = false;
        }
        x0 = std::min(x0, q.x);
        y0 = std::min(y0, q.y);
        x1 = std::max(x1, q.x);
        y1 = std::max(y1, q.y);
      }
    }
    clipper.AddPaths(to_clipper(region.paths_), cl::ptSubject, true);
  }
  if (nonempty < k) return r;
  // Clockwise box, one unit larger than everything: winding −1 everywhere that matters.
  const cl::Path box{cl::IntPoint(x0 - 1, y0 - 1), cl::IntPoint(x0 - 1, y1 + 1), cl::IntPoint(x1 + 1, y1 + 1),
                     cl::IntPoint(x1 + 1, y0 - 1)};
  for (int i = 1; i < k; ++i) clipper.AddPath(box, cl::ptSubject, true);
  cl::Paths solution;
  clipper.Execute(cl::ctUnion, solution, cl::pftPositive, cl::pftPositive);
  r.paths_ = from_clipper(solution);
  return r;
}

Region annular_sector(Vec2 centre, double r_in, double r_out, double start_rad, double sweep_rad, double max_step_rad) {
  Region region;
  if (!(r_out > r_in) || !(sweep_rad > 0.0)) return region;
  const bool full = sweep_rad >= 2.0 * kPi - 1e-12;
  const double sweep = full ? 2.0 * kPi : sweep_rad;
  const int n = std::max(1, static_cast<int>(std::ceil(sweep / max_step_rad - 1e-9)));
  const double step = sweep / n;
  // Radius on which chords enclose exactly the sector's area: r'² sin δ = r² δ.
  const double equal_area = std::sqrt(step / std::sin(step));
  auto arc = [&](double r, bool reverse) {
    Ring pts;
    const double rr = r * equal_area;
    const int count = full ? n : n + 1;
    for (int k = 0; k < count; ++k) {
      const int i = reverse ? (full ? (n - k) % n : n - k) : k;
      const double t = start_rad + step * i;
      pts.push_back({centre.x + rr * std::cos(t), centre.y + rr * std::sin(t)});
    }
    return pts;
  };
  std::vector<FixedPath> paths;
  if (full) {
    paths.push_back(ring_to_fixed(arc(r_out, false)));
    if (r_in > 0.0) paths.push_back(ring_to_fixed(arc(r_in, true)));
  } else {
    Ring ring = arc(r_out, false);
    if (r_in > 0.0) {
      Ring inner = arc(r_in, true);
      ring.insert(ring.end(), inner.begin(), inner.end());
    } else {
      ring.push_back(centre);
    }
    paths.push_back(ring_to_fixed(ring));
  }
  return Region::from_simple_paths(std::move(paths));
}

double signed_area(const Ring& ring) {
  double twice = 0.0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    twice += cross(ring[i], ring[(i + 1) % n]);
  }
  return twice / 2.0;
}

Vec2 closest_point_on_segment(Vec2 p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = dot(d, d);
  if (len2 <= 0.0) return s.a;
  const double t = std::clamp(dot(p - s.a, d) / len2, 0.0, 1.0);
  return s.a + t * d;
}

double distance_to_segment(Vec2 p, const Segment& s) { return distance(p, closest_point_on_segment(p, s)); }

double distance_to_ring_boundary(const Ring& ring, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    best = std::min(best, distance_to_segment(p, {ring[i], ring[(i + 1) % n]}));
  }
  return best;
}

bool point_in_ring(const Ring& ring, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, n = ring.size(), j = n - 1; i < n; j = i++) {
    const Vec2 a = ring[i];
    const Vec2 b = ring[j];
    if (distance_to_segment(p, {a, b}) <= 1e-12) return true;
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

Box bounds_of(const Ring& ring) {
  Box box = Box::none();
  for (const auto& v : ring) box.extend(v);
  return box;
}

}  // namespace sappo::geometry
