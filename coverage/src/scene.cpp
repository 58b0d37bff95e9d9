#include "sappo/coverage/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "line_of_sight.hpp"
#include "sappo/geometry/walls.hpp"
#include "visibility.hpp"

namespace sappo::coverage {
namespace {

using geometry::Box;
using geometry::MultiPolygon;
using geometry::Obstacle;
using geometry::Ring;

// A beacon closer than this to a wall hangs on it (the validation tolerance, SPEC §5).
constexpr double kOnWall_m = 0.0101;

struct ObstacleRef {
  const Obstacle* obstacle;
  Box box;
};

// How an obstacle from `base` up to `top` shades a beacon at zb from an emitter at ze: the
// blocked points are p = b + s·(q − b) for q in the footprint and s in [s_lo, s_hi] (SPEC §3:
// the ray's height goes linearly from zb to ze; it is blocked where it passes between the
// obstacle's base and top, strictly).
struct ShadowSpan {
  bool any = false;
  double s_lo = 1.0;
  double s_hi = std::numeric_limits<double>::infinity();
};

ShadowSpan shadow_span(double zb, double ze, double base, double top) {
  ShadowSpan span;
  const double dz = zb - ze;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (dz > 0.0) {
    // Over q at fraction t of the way the ray is at zb − dz·t: below the top when
    // t > (zb − top)/dz, above the base when t < (zb − base)/dz; s = 1/t.
    if (top <= ze || base >= zb) return span;
    span.s_hi = top < zb ? dz / (zb - top) : kInf;
    span.s_lo = base > ze ? dz / (zb - base) : 1.0;
  } else if (dz < 0.0) {
    // Rising: above the base when t > (base − zb)/|dz|, below the top when t < (top − zb)/|dz|.
    if (top <= zb || base >= ze) return span;
    span.s_lo = top < ze ? (ze - zb) / (top - zb) : 1.0;
    span.s_hi = base > zb ? (ze - zb) / (base - zb) : kInf;
  } else {
    span.any = base < zb && zb < top;
    return span;
  }
  span.s_lo = std::max(span.s_lo, 1.0);
  span.any = span.s_lo < span.s_hi;
  return span;
}

}  // namespace

struct Scene::Impl {
  FloorPlan plan;
  std::vector<Segment> walls;
  std::vector<Region> rooms;
  std::vector<Region> navigable;
  std::vector<ObstacleRef> obstacles;
  Box bounds = Box::none();
  detail::VisibilityIndex visibility;
  detail::WallIndex wall_index;

  explicit Impl(FloorPlan p)
      : plan(std::move(p)), walls(geometry::house_walls(plan)), visibility(walls), wall_index(walls) {
    for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
      rooms.push_back(Region::from_ring(plan.rooms[i].polygon));
      bounds.extend(rooms.back().bounds());
      navigable.push_back(geometry::navigable_region(plan, i));
      for (const auto& o : plan.rooms[i].obstacles) {
        obstacles.push_back({&o, geometry::bounds_of(o.polygon)});
      }
    }
  }
};

Scene::Scene(FloorPlan plan) : impl_(std::make_shared<Impl>(std::move(plan))) {}

const FloorPlan& Scene::plan() const { return impl_->plan; }
const Region& Scene::room_region(std::size_t room) const { return impl_->rooms[room]; }
const Region& Scene::navigable(std::size_t room) const { return impl_->navigable[room]; }
const std::vector<Segment>& Scene::walls() const { return impl_->walls; }
const Box& Scene::bounds() const { return impl_->bounds; }

Region Scene::visibility(const Beacon& beacon) const {
  const double yaw = geometry::deg_to_rad(beacon.yaw_deg);
  auto ring =
      impl_->visibility.visible_polygon(beacon.position(), {std::cos(yaw), std::sin(yaw)}, kOnWall_m, kSightNudge_m);
  return ring ? Region::from_ring(*ring) : Region();
}

Region Scene::obstacle_shadows(const Beacon& beacon, const Box& within) const {
  const Vec2 b = sight_origin(beacon);
  const HearingGeometry g = hearing_geometry(beacon, system());
  const double reach = std::max(g.d_max, 0.0) + 1.0;  // the model's farthest distance heard
  std::vector<Region> parts;
  std::vector<Ring> rings;
  for (const auto& ref : impl_->obstacles) {
    const ShadowSpan span =
        shadow_span(beacon.z, system().emitter_height_m, ref.obstacle->base_m, ref.obstacle->height_m);
    if (!span.any) continue;
    // A shadow lies at or beyond its footprint as seen from the beacon (s ≥ 1 below): an
    // obstacle whose box is out of the beacon's reach shades nothing it hears. (Cheap, so that
    // a furnished building's far rooms cost nothing; the culling by the shadow's own extent
    // follows.)
    const double dx = std::max({ref.box.min.x - b.x, 0.0, b.x - ref.box.max.x});
    const double dy = std::max({ref.box.min.y - b.y, 0.0, b.y - ref.box.max.y});
    if (std::hypot(dx, dy) > reach) continue;
    // Blocked set {b + s(q − b) : q ∈ F, s ∈ [s_lo, s_hi]} = s_lo-scaled copy of the sweep
    // for s ∈ [1, s_hi/s_lo]: the footprint itself plus, for each edge the rays leave the
    // footprint through (b on its inner side), the trapezoid that edge sweeps.
    // The footprint less the beacon's body (kBody_m around it), as rings with the footprint
    // on their left (outer rings counter-clockwise, holes clockwise).
    Region base = Region::from_ring(ref.obstacle->polygon);
    std::vector<Ring> boundary{ref.obstacle->polygon};
    const bool touches_body = geometry::point_in_ring(ref.obstacle->polygon, b) ||
                              geometry::distance_to_ring_boundary(ref.obstacle->polygon, b) < kBody_m;
    if (touches_body) {
      base = difference(base, geometry::annular_sector(b, 0.0, kBody_m, 0.0, 2.0 * geometry::kPi, kArcStep_rad));
      boundary.clear();
      for (const auto& polygon : base.polygons()) {
        boundary.push_back(polygon.outer);
        boundary.insert(boundary.end(), polygon.holes.begin(), polygon.holes.end());
      }
    }
    const double s_max = span.s_hi / span.s_lo;
    rings.clear();
    for (Ring ring : boundary) {
      for (auto& v : ring) v = b + span.s_lo * (v - b);
      for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 v0 = ring[i], v1 = ring[(i + 1) % n];
        if (geometry::cross(v1 - v0, b - v0) <= 0.0) continue;  // rays enter here, or graze
        const double near = geometry::distance_to_segment(b, {v0, v1});
        if (near < 1e-9) continue;
        const double s = std::isfinite(s_max) ? s_max : std::max(1.0, reach / near);
        rings.push_back({v0, v1, b + s * (v1 - b), b + s * (v0 - b)});
      }
    }
    // Cull by the shadow's own extent, not the footprint's: an obstacle nearer the beacon
    // than the region (inside its blind zone) still shades the region beyond it.
    Box shadow_box = base.bounds();
    for (const auto& ring : rings) {
      for (const Vec2 v : ring) shadow_box.extend(v);
    }
    if (!geometry::overlaps(shadow_box, within)) continue;
    if (span.s_lo != 1.0) {
      // The footprint itself scaled about the beacon, as its edges were.
      MultiPolygon scaled = base.polygons();
      for (auto& polygon : scaled) {
        for (auto& v : polygon.outer) v = b + span.s_lo * (v - b);
        for (auto& hole : polygon.holes) {
          for (auto& v : hole) v = b + span.s_lo * (v - b);
        }
      }
      base = Region::from_polygons(scaled);
    }
    parts.push_back(std::move(base));
    for (const auto& ring : rings) parts.push_back(Region::from_ring(ring));
  }
  return Region::union_all(parts);
}

Region Scene::covered_region(const Beacon& beacon) const {
  const HearingGeometry g = hearing_geometry(beacon, system());
  if (g.hears_nothing()) return {};
  Region covered = intersection(heard_region(g, kArcStep_rad), visibility(beacon));
  if (covered.empty()) return covered;
  return difference(covered, obstacle_shadows(beacon, covered.bounds()));
}

bool Scene::wall_between(Vec2 from, Vec2 to, double skip_m) const {
  return impl_->wall_index.blocked(from, to, skip_m);
}

Vec2 Scene::sight_origin(const Beacon& beacon) const {
  const Vec2 b = beacon.position();
  const auto wall = impl_->wall_index.nearest(b, kOnWall_m);
  if (!wall) return b;
  // On the wall (at its end: in the corner), then a hair towards where the beacon faces, so
  // that its own wall blocks exactly the rays that leave the side it faces, as the visibility
  // polygon of a beacon on a wall has it.
  const Vec2 d = wall->b - wall->a;
  const double t = std::clamp(geometry::dot(b - wall->a, d) / geometry::dot(d, d), 0.0, 1.0);
  Vec2 on = wall->a + t * d;
  if (geometry::distance(b, wall->a) <= kOnWall_m)
    on = wall->a;
  else if (geometry::distance(b, wall->b) <= kOnWall_m)
    on = wall->b;
  const double yaw = geometry::deg_to_rad(beacon.yaw_deg);
  return on + kSightNudge_m * Vec2{std::cos(yaw), std::sin(yaw)};
}

bool Scene::hears(const Beacon& beacon, Vec2 p) const {
  const HearingGeometry g = hearing_geometry(beacon, system());
  if (!heard_ignoring_sight(g, p)) return false;
  const Vec2 from = sight_origin(beacon);
  if (wall_between(from, p, 0.0)) return false;
  return !obstacle_between(from, beacon.z, p, system().emitter_height_m, kBody_m);
}

bool Scene::obstacle_between(Vec2 from, double z_from, Vec2 to, double z_to, double skip_m) const {
  for (const auto& ref : impl_->obstacles) {
    const Obstacle& o = *ref.obstacle;
    if (!shadow_span(z_from, z_to, o.base_m, o.height_m).any) continue;
    Box seg_box = Box::none();
    seg_box.extend(from);
    seg_box.extend(to);
    if (!geometry::overlaps(ref.box, seg_box)) continue;
    // Where the segment from→to passes over the footprint's interior: cut it where it crosses
    // the footprint's edges and keep the pieces whose middle is inside. (Touching a corner
    // or running along an edge is not passing over it.)
    std::vector<double> cuts{0.0, 1.0};
    const Vec2 r = to - from;
    for (std::size_t i = 0, n = o.polygon.size(); i < n; ++i) {
      const Vec2 a0 = o.polygon[i], a1 = o.polygon[(i + 1) % n];
      const Vec2 s = a1 - a0;
      const double den = geometry::cross(r, s);
      if (den == 0.0) continue;
      const double t = geometry::cross(a0 - from, s) / den;
      const double u = geometry::cross(a0 - from, r) / den;
      if (t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0) cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
    const double length = geometry::norm(r);
    const double t_skip = length > 0.0 ? skip_m / length : 1.0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k + 1] - cuts[k] <= 1e-12 || cuts[k + 1] <= t_skip) continue;
      const Vec2 mid = from + (0.5 * (cuts[k] + cuts[k + 1])) * r;
      if (!geometry::point_in_ring(o.polygon, mid) || geometry::distance_to_ring_boundary(o.polygon, mid) <= 1e-12) {
        continue;
      }
      // The ray's height is linear in t: over this piece it spans the heights at its ends, and
      // is blocked where that span meets the obstacle's, open at both ends.
      const double z0 = z_from + (z_to - z_from) * std::max(cuts[k], t_skip);
      const double z1 = z_from + (z_to - z_from) * cuts[k + 1];
      const double lo = std::min(z0, z1), hi = std::max(z0, z1);
      if (lo < o.height_m && hi > o.base_m) return true;
    }
  }
  return false;
}

}  // namespace sappo::coverage
