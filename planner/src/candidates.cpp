#include "sappo/planner/candidates.hpp"

#include <algorithm>
#include <cmath>

#include "sappo/geometry/region.hpp"
#include "sappo/geometry/walls.hpp"

namespace sappo::planner {
namespace {

using geometry::deg_to_rad;
using geometry::rad_to_deg;

// A stretch must be at least this long to be offered.
constexpr double kMinStretch_m = 0.05;
// Stretches keep this far from a corner, so that a beacon on them is judged as on a straight
// wall (the validation treats anything within 1 cm of a vertex as in the corner).
constexpr double kCornerTrim_m = 0.02;
// Interior angles this close to 180° are a straight wall, not a corner.
constexpr double kStraight_deg = 1.0;

double bearing_deg(Vec2 d) {
  double a = rad_to_deg(std::atan2(d.y, d.x));
  if (a < 0) a += 360.0;
  return a;
}

double normalise_deg(double a) {
  a = std::fmod(a, 360.0);
  if (a < 0) a += 360.0;
  return a;
}

using Interval = std::pair<double, double>;

// Where `cut` runs along `edge` (parallel, within 1 cm), as metres from edge.a.
std::optional<Interval> along(const Segment& edge, const Segment& cut) {
  const Vec2 d = edge.b - edge.a;
  const double len = geometry::norm(d);
  const Vec2 u = (1.0 / len) * d;
  const Vec2 c = cut.b - cut.a;
  if (std::abs(geometry::cross(u, c)) > 1e-3 * geometry::norm(c)) return std::nullopt;
  if (std::abs(geometry::cross(u, cut.a - edge.a)) > 0.01) return std::nullopt;
  double t0 = geometry::dot(cut.a - edge.a, u), t1 = geometry::dot(cut.b - edge.a, u);
  if (t0 > t1) std::swap(t0, t1);
  if (t1 < 0.0 || t0 > len) return std::nullopt;
  return Interval{t0, t1};
}

// Where furniture taller than the beacon stands against `edge`: the part of its footprint
// within kAgainstWall_m of the wall, projected onto it.
std::optional<Interval> blocked_by(const Segment& edge, const geometry::Obstacle& o) {
  const Vec2 d = edge.b - edge.a;
  const double len = geometry::norm(d);
  const Vec2 u = (1.0 / len) * d;
  const Vec2 inward{-u.y, u.x};  // rooms are counter-clockwise: the inside is on the left
  const geometry::Region strip =
      geometry::Region::from_ring({edge.a, edge.b, edge.b + kAgainstWall_m * inward, edge.a + kAgainstWall_m * inward});
  const geometry::Region touching = intersection(strip, geometry::Region::from_ring(o.polygon));
  if (touching.area() < 1e-8) return std::nullopt;
  double t0 = len, t1 = 0.0;
  for (const auto& poly : touching.polygons()) {
    for (const auto& v : poly.outer) {
      const double t = geometry::dot(v - edge.a, u);
      t0 = std::min(t0, t);
      t1 = std::max(t1, t);
    }
  }
  return Interval{t0, t1};
}

// [0, len] minus the intervals.
std::vector<Interval> remaining(double len, std::vector<Interval> cuts) {
  std::sort(cuts.begin(), cuts.end());
  std::vector<Interval> out;
  double from = 0.0;
  for (const auto& [a, b] : cuts) {
    if (a > from) out.push_back({from, std::min(a, len)});
    from = std::max(from, b);
    if (from >= len) break;
  }
  if (from < len) out.push_back({from, len});
  return out;
}

bool inside_any(double t, const std::vector<Interval>& cuts) {
  for (const auto& [a, b] : cuts) {
    if (t >= a && t <= b) return true;
  }
  return false;
}

}  // namespace

CandidateSpace candidate_space(const FloorPlan& plan, std::size_t room_index, double arc_deg) {
  CandidateSpace space;
  space.room = room_index;
  space.arc_deg = arc_deg;
  space.height_m = plan.system.beacon_height_m;
  const auto& room = plan.rooms[room_index];
  const auto& ring = room.polygon;
  const std::size_t n = ring.size();

  // What each edge loses: openings (open or closed: nobody mounts a beacon on a door),
  // no-mount stretches and tall furniture against the wall, each with a clearance.
  std::vector<std::vector<Interval>> blocked(n);
  std::vector<Segment> cuts(room.no_mount.begin(), room.no_mount.end());
  for (const auto& o : plan.openings) {
    if (o.rooms[0] == room.id) cuts.push_back(o.segment);
    if (o.rooms[1] == room.id) {
      const auto& first = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[0]))];
      cuts.push_back(geometry::opening_far_side(o, first));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Segment edge{ring[i], ring[(i + 1) % n]};
    for (const auto& c : cuts) {
      if (auto iv = along(edge, c)) {
        blocked[i].push_back({iv->first - kMountClearance_m, iv->second + kMountClearance_m});
      }
    }
    for (const auto& o : room.obstacles) {
      if (o.height_m < space.height_m || o.base_m > space.height_m) continue;
      if (auto iv = blocked_by(edge, o)) {
        blocked[i].push_back({iv->first - kMountClearance_m, iv->second + kMountClearance_m});
      }
    }
  }

  auto interior_angle = [&](std::size_t i) {
    const Vec2 v = ring[i];
    const double out = bearing_deg(ring[(i + 1) % n] - v);
    const double in = bearing_deg(ring[(i + n - 1) % n] - v);
    double width = in - out;
    if (width <= 0) width += 360.0;
    return std::pair<double, double>{out, width};
  };
  auto is_corner = [&](std::size_t i) { return std::abs(interior_angle(i).second - 180.0) > kStraight_deg; };

  for (std::size_t i = 0; i < n; ++i) {
    // The corner at vertex i, if it is free on both walls and wide enough for the arc.
    const auto [out, width] = interior_angle(i);
    const std::size_t prev = (i + n - 1) % n;
    const double prev_len = geometry::distance(ring[prev], ring[i]);
    if (is_corner(i) && width >= arc_deg - 1e-9 && !inside_any(0.0, blocked[i]) &&
        !inside_any(prev_len, blocked[prev])) {
      MountSite site;
      site.kind = MountSite::Kind::corner;
      site.span = {ring[i], ring[i]};
      site.edge = i;
      site.yaw_lo_deg = out + arc_deg / 2.0;
      site.yaw_hi_deg = out + width - arc_deg / 2.0;
      site.param_length = kCornerParamLength_m;
      space.sites.push_back(site);
    }
    // The free stretches of edge i (a 360° beacon never hangs on a wall).
    if (arc_deg > 180.0 + 1e-9) continue;
    const Segment edge{ring[i], ring[(i + 1) % n]};
    const double len = edge.length();
    auto cut = blocked[i];
    if (is_corner(i)) cut.push_back({-1.0, kCornerTrim_m});
    if (is_corner((i + 1) % n)) cut.push_back({len - kCornerTrim_m, len + 1.0});
    const Vec2 u = (1.0 / len) * (edge.b - edge.a);
    const double phi = bearing_deg(u);
    for (const auto& [t0, t1] : remaining(len, cut)) {
      if (t1 - t0 < kMinStretch_m) continue;
      MountSite site;
      site.kind = MountSite::Kind::stretch;
      site.span = {edge.a + t0 * u, edge.a + t1 * u};
      site.edge = i;
      site.yaw_lo_deg = phi + arc_deg / 2.0;
      site.yaw_hi_deg = phi + 180.0 - arc_deg / 2.0;
      site.param_length = t1 - t0;
      space.sites.push_back(site);
    }
  }
  for (const auto& s : space.sites) space.total_length += s.param_length;
  return space;
}

CandidateSpace within_cable_reach(const CandidateSpace& space, const FloorPlan& plan) {
  CandidateSpace out = space;
  out.sites.clear();
  out.total_length = 0.0;
  const double reach = plan.system.cable_reach_m;
  for (const auto& site : space.sites) {
    if (site.kind == MountSite::Kind::corner) {
      if (geometry::power_for(plan, site.span.a) == geometry::Power::mains) out.sites.push_back(site);
      continue;
    }
    // Where |a + t·u − outlet| ≤ reach along the stretch, for any outlet.
    const double len = site.span.length();
    const Vec2 u = (1.0 / len) * (site.span.b - site.span.a);
    std::vector<Interval> reachable;
    for (const auto& o : plan.outlets) {
      const Vec2 w = site.span.a - o;
      const double bq = geometry::dot(w, u), cq = geometry::dot(w, w) - reach * reach;
      const double disc = bq * bq - cq;
      if (disc <= 0) continue;
      const double t0 = std::max(0.0, -bq - std::sqrt(disc)), t1 = std::min(len, -bq + std::sqrt(disc));
      if (t1 > t0) reachable.push_back({t0, t1});
    }
    // The complement of the complement: merge the reachable intervals.
    std::vector<Interval> gaps = remaining(len, reachable);
    for (const auto& [t0, t1] : remaining(len, gaps)) {
      if (t1 - t0 < kMinStretch_m) continue;
      MountSite part = site;
      // Keep a hair inside the reach so rounding never flips the power decision.
      const double a = t0 + (t0 > 0 ? 1e-3 : 0.0), b = t1 - (t1 < len ? 1e-3 : 0.0);
      part.span = {site.span.a + a * u, site.span.a + b * u};
      part.param_length = b - a;
      out.sites.push_back(part);
    }
  }
  for (const auto& s : out.sites) out.total_length += s.param_length;
  return out;
}

Beacon CandidateSpace::beacon_at(double u, double v, const FloorPlan& plan) const {
  double s = std::clamp(u, 0.0, 1.0) * total_length;
  std::size_t i = 0;
  while (i + 1 < sites.size() && s > sites[i].param_length) {
    s -= sites[i].param_length;
    ++i;
  }
  const MountSite& site = sites[i];
  Vec2 p = site.span.a;
  if (site.kind == MountSite::Kind::stretch) {
    const double t = std::clamp(s / site.param_length, 0.0, 1.0);
    p = site.span.a + t * (site.span.b - site.span.a);
  }
  const auto& sys = plan.system;
  Beacon b;
  b.room = plan.rooms[room].id;
  b.x = p.x;
  b.y = p.y;
  b.z = height_m;
  b.yaw_deg = normalise_deg(site.yaw_lo_deg + std::clamp(v, 0.0, 1.0) * (site.yaw_hi_deg - site.yaw_lo_deg));
  b.arc_deg = arc_deg;
  b.tilt_deg = sys.tilt_deg;
  b.cone_deg = sys.cone_deg;
  b.range_m = sys.range_m;
  b.transducer = sys.transducer;
  b.power = geometry::power_for(plan, p);
  return b;
}

double CandidateSpace::u_of(std::size_t index, double along_m) const {
  double s = 0.0;
  for (std::size_t i = 0; i < index; ++i) s += sites[i].param_length;
  return total_length > 0 ? std::clamp((s + along_m) / total_length, 0.0, 1.0) : 0.0;
}

std::string compass_point(double bearing, double north_deg) {
  static const char* names[] = {"N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE",
                                "S", "SSW", "SW", "WSW", "W", "WNW", "NW", "NNW"};
  // Compass headings run clockwise from north; ours counter-clockwise from the plan's x axis.
  const double heading = normalise_deg(north_deg - bearing);
  return names[static_cast<int>(std::floor(heading / 22.5 + 0.5)) % 16];
}

std::string describe_wall_position(const FloorPlan& plan, std::size_t room_index, Vec2 p) {
  static const char* sides[] = {"north", "north-east", "east", "south-east",
                                "south", "south-west", "west", "north-west"};
  const double north = plan.north();
  auto side_name = [north](double bearing) {
    const double heading = normalise_deg(north - bearing);
    return sides[static_cast<int>(std::floor(heading / 45.0 + 0.5)) % 8];
  };
  const auto& ring = plan.rooms[room_index].polygon;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (geometry::distance(p, ring[i]) <= 0.01) {
      // A corner is named by where it points: against the bisector of its interior angle.
      const Vec2 out = ring[(i + 1) % n] - ring[i], in = ring[(i + n - 1) % n] - ring[i];
      const Vec2 bisector = (1.0 / geometry::norm(out)) * out + (1.0 / geometry::norm(in)) * in;
      std::string name = side_name(bearing_deg(-1.0 * bisector));
      name += " corner";
      return name;
    }
  }
  std::size_t best = 0;
  double best_d = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = geometry::distance_to_segment(p, {ring[i], ring[(i + 1) % n]});
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  const Vec2 a = ring[best], b = ring[(best + 1) % n];
  const Vec2 dir = b - a;
  const double outward = bearing_deg({dir.y, -dir.x});
  // Measure from the end an installer finds first on a plan: the west end of an east-west
  // wall, the south end of a north-south one (by the compass when the plan says where north
  // is; the plan's axes are east and north otherwise).
  Vec2 east{1.0, 0.0}, up{0.0, 1.0};
  if (plan.north_deg) {
    const double north_rad = geometry::deg_to_rad(*plan.north_deg);
    up = {std::cos(north_rad), std::sin(north_rad)};
    east = {up.y, -up.x};
  }
  const bool horizontal = std::abs(geometry::dot(dir, east)) >= std::abs(geometry::dot(dir, up));
  const Vec2 ref = horizontal ? (geometry::dot(a, east) <= geometry::dot(b, east) ? a : b)
                              : (geometry::dot(a, up) <= geometry::dot(b, up) ? a : b);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s wall, %.2f m from the %s corner", side_name(outward), geometry::distance(p, ref),
                horizontal ? "west" : "south");
  return buf;
}

}  // namespace sappo::planner
