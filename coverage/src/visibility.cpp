// The only translation unit that includes CGAL (it is slow to compile).
#include "visibility.hpp"

#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include <cmath>
#include <mutex>

#include "sappo/geometry/region.hpp"

namespace sappo::coverage::detail {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<K>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Point = K::Point_2;
using Halfedge = Arrangement::Halfedge_const_handle;
using Vertex = Arrangement::Vertex_const_handle;
using Face = Arrangement::Face_const_handle;
// Regularised: the output is the closure of the interior, without needles along walls
// that the query point's rays only graze.
using Visibility = CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true>;

constexpr double kTwoPi = 2.0 * geometry::kPi;

Vec2 to_vec(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

double angle_of(Vec2 d) { return std::atan2(d.y, d.x); }

double ccw_from(double from, double to) {
  double a = std::fmod(to - from, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a;
}

}  // namespace

struct VisibilityIndex::Impl {
  Arrangement arrangement;
  Visibility visibility;
  std::vector<std::pair<Halfedge, Segment>> edges;  // one halfedge per edge, in doubles
  std::mutex mutex;                                 // the visibility object keeps scratch state between calls

  explicit Impl(const std::vector<Segment>& walls) {
    std::vector<Traits::X_monotone_curve_2> curves;
    curves.reserve(walls.size());
    for (const auto& w : walls) {
      const Point a(w.a.x, w.a.y), b(w.b.x, w.b.y);
      if (a != b) curves.emplace_back(a, b);
    }
    // Aggregated insertion computes every overlap and crossing exactly.
    CGAL::insert(arrangement, curves.begin(), curves.end());
    visibility.attach(arrangement);
    for (auto e = arrangement.edges_begin(); e != arrangement.edges_end(); ++e) {
      Halfedge h = e;
      edges.push_back({h, {to_vec(h->source()->point()), to_vec(h->target()->point())}});
    }
  }

  std::optional<Ring> output(const Point& q, Halfedge he) {
    Arrangement out;
    auto face = visibility.compute_visibility(q, he, out);
    return ring_of(face);
  }

  std::optional<Ring> output(const Point& q, Face f) {
    Arrangement out;
    auto face = visibility.compute_visibility(q, f, out);
    return ring_of(face);
  }

  static std::optional<Ring> ring_of(Arrangement::Face_handle face) {
    if (face->is_unbounded() || !face->has_outer_ccb()) return std::nullopt;
    Ring ring;
    auto start = face->outer_ccb();
    auto c = start;
    do {
      ring.push_back(to_vec(c->target()->point()));
    } while (++c != start);
    return ring;
  }

  // The halfedge ending at v whose face holds the direction `facing` near v.
  std::optional<Halfedge> halfedge_at(Vertex v, Vec2 facing) const {
    const Vec2 at = to_vec(v->point());
    const double f = angle_of(facing);
    auto first = v->incident_halfedges();
    auto c = first;
    do {
      Halfedge he = c;
      if (!he->face()->is_unbounded()) {
        const double a0 = angle_of(to_vec(he->next()->target()->point()) - at);
        const double a1 = angle_of(to_vec(he->source()->point()) - at);
        double width = ccw_from(a0, a1);
        if (width == 0.0) width = kTwoPi;  // a wall's free end: the face surrounds it
        const double rel = ccw_from(a0, f);
        if (rel > 0.0 && rel < width) return he;
      }
    } while (++c != first);
    return std::nullopt;
  }

  std::optional<Ring> on_wall(const Point& q, Halfedge edge, Vec2 facing) {
    // Of the two halfedges of the wall, the one with the facing side on its left.
    const Vec2 d = to_vec(edge->target()->point()) - to_vec(edge->source()->point());
    const Vec2 left{-d.y, d.x};
    Halfedge he = geometry::dot(left, facing) > 0 ? edge : edge->twin();
    if (he->face()->is_unbounded()) return std::nullopt;
    return output(q, he);
  }

  std::optional<Ring> at_vertex(Vertex v, Vec2 facing) {
    auto he = halfedge_at(v, facing);
    if (!he) return std::nullopt;
    return output(v->point(), *he);
  }

  // A beacon in a corner: its rays start `nudge` from the corner towards its facing (Scene::
  // sight_origin, and the robot's core), so its region is what that point sees. From the corner
  // itself a reflex corner sees round both walls, also the wedge behind the beacon that the wall
  // ending there hides from the rays (under the sector outside every arc; the beam's floor hears
  // it: differential scene 24 before this).
  std::optional<Ring> from_corner(Vertex v, Vec2 facing, double nudge) {
    const Vec2 at = to_vec(v->point()) + nudge * facing;
    const Point o(at.x, at.y);
    CGAL::Arr_naive_point_location<Arrangement> locator(arrangement);
    const auto where = locator.locate(o);
    if (const Face* f = boost::get<Face>(&where); f && !(*f)->is_unbounded()) return output(o, *f);
    return at_vertex(v, facing);
  }

  std::optional<Ring> query(Vec2 from, Vec2 facing, double on_wall_m, double corner_nudge_m) {
    std::lock_guard<std::mutex> lock(mutex);
    // Nearest wall, in doubles (only the choice is made in doubles; the projection is exact).
    std::size_t best = edges.size();
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const double d = geometry::distance_to_segment(from, edges[i].second);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    const Point q(from.x, from.y);
    if (best < edges.size() && best_d <= on_wall_m) {
      const Halfedge e = edges[best].first;
      const Point& s = e->source()->point();
      const Point& t = e->target()->point();
      const K::Vector_2 v = t - s;
      const K::FT lambda = ((q - s) * v) / v.squared_length();
      // A beacon as near a wall's end as it may be to a wall hangs in the corner (SPEC §5; the
      // loaders judge its arc by the corner too). Projected on one of the walls instead, a
      // millimetre from a reflex corner, it would not see round the corner at all.
      if (lambda <= 0 || geometry::distance(from, edges[best].second.a) <= on_wall_m) {
        return from_corner(e->source(), facing, corner_nudge_m);
      }
      if (lambda >= 1 || geometry::distance(from, edges[best].second.b) <= on_wall_m) {
        return from_corner(e->target(), facing, corner_nudge_m);
      }
      return on_wall(s + lambda * v, e, facing);
    }
    CGAL::Arr_naive_point_location<Arrangement> locator(arrangement);
    const auto where = locator.locate(q);
    if (const Face* f = boost::get<Face>(&where)) {
      if ((*f)->is_unbounded()) return std::nullopt;
      return output(q, *f);
    }
    if (const Halfedge* h = boost::get<Halfedge>(&where)) return on_wall(q, *h, facing);
    if (const Vertex* v = boost::get<Vertex>(&where)) return at_vertex(*v, facing);
    return std::nullopt;
  }
};

VisibilityIndex::VisibilityIndex(const std::vector<Segment>& walls) : impl_(std::make_unique<Impl>(walls)) {}

VisibilityIndex::~VisibilityIndex() = default;

std::optional<Ring> VisibilityIndex::visible_polygon(Vec2 from, Vec2 facing, double on_wall_m,
                                                     double corner_nudge_m) const {
  return impl_->query(from, facing, on_wall_m, corner_nudge_m);
}

}  // namespace sappo::coverage::detail
