// Levels and rooms (§13): which level, the rooms' floors with overlaps given to the room drawn
// later, voids cut out, pieces and slivers, and rooms found between the walls when a home has none.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "mapping.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::sweethome::detail {
namespace {

using geometry::Box;
using geometry::MultiPolygon;
using geometry::Polygon;
using geometry::Vec2;

double ring_area(const std::vector<Vec2>& points) {
  double a = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    a += geometry::cross(points[i], points[(i + 1) % points.size()]);
  }
  return std::abs(a) / 2;
}

const Level* lowest(const Home& home) {
  const Level* best = nullptr;
  for (const auto& l : home.levels) {
    if (!best || l.elevation < best->elevation ||
        (l.elevation == best->elevation && l.elevation_index < best->elevation_index)) {
      best = &l;
    }
  }
  return best;
}

// A room without a ceiling is a double-height room, not outdoor, when this share of it lies
// under rooms without a floor on the levels above (the void of a mezzanine or a gallery).
constexpr double kUnderVoidShare = 0.4;

Ring box_ring(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// A polygon with holes becomes hole-free pieces, cut by vertical lines through the holes; the
// pieces are joined again by open openings along the cuts (added by the caller), so the cut is
// no wall for sound or the robot.
void split_holes(const Polygon& polygon, std::vector<Ring>& out) {
  if (polygon.holes.empty()) {
    out.push_back(polygon.outer);
    return;
  }
  const Box hole = geometry::bounds_of(polygon.holes.front());
  const Box all = geometry::bounds_of(polygon.outer);
  const double xc = (hole.min.x + hole.max.x) / 2;
  const Region whole = Region::from_polygon(polygon);
  for (const Ring& half : {box_ring(all.min.x - 1, all.min.y - 1, xc, all.max.y + 1),
                           box_ring(xc, all.min.y - 1, all.max.x + 1, all.max.y + 1)}) {
    for (const auto& p : intersection(whole, Region::from_ring(half)).polygons()) split_holes(p, out);
  }
}

std::string slug(const std::string& name) {
  std::string s;
  for (unsigned char c : name) {
    if (std::isalnum(c)) {
      s += static_cast<char>(std::tolower(c));
    } else if (!s.empty() && s.back() != '-') {
      s += '-';
    }
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s;
}

// The bound on the overlap cut's work (cut_overlaps): a thousand times what Debian's largest
// example home asks.
constexpr double kMaxOutlineCrossings = 5e6;

// One floor before it goes into the plan: its region and what it came from.
struct Floor {
  Region region;
  std::string name;  // empty: unnamed
  Where where;
  bool outdoor = false;
};

// The common ends of two collinear edges, or nothing when they share less than 5 cm.
std::optional<geometry::Segment> shared_stretch(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 d = a1 - a0;
  const double len = geometry::norm(d);
  if (len < 1e-9) return std::nullopt;
  const Vec2 u = (1.0 / len) * d;
  if (std::abs(geometry::cross(u, b0 - a0)) > 1e-6 || std::abs(geometry::cross(u, b1 - a0)) > 1e-6) return std::nullopt;
  const double t0 = geometry::dot(b0 - a0, u), t1 = geometry::dot(b1 - a0, u);
  const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(len, std::max(t0, t1));
  if (hi - lo < 0.05) return std::nullopt;
  return geometry::Segment{a0 + lo * u, a0 + hi * u};
}

void add_floor(Context& ctx, const Floor& floor, int unnamed_number, std::set<std::string>& ids) {
  MultiPolygon polygons = floor.region.polygons();
  std::vector<Ring> pieces;
  for (const auto& p : polygons) split_holes(p, pieces);
  std::vector<Ring> kept;
  for (auto& ring : pieces) {
    const double area = std::abs(geometry::signed_area(ring));
    if (area < kSliver_m2) {
      ctx.leave_out(floor.where, "a piece of " + geometry::general(area, 2) +
                                     " m² (under 0.25 m², left by overlapping rooms) dropped");
      continue;
    }
    kept.push_back(std::move(ring));
  }
  if (kept.empty()) {
    if (pieces.empty()) ctx.leave_out(floor.where, "wholly covered by rooms drawn after it");
    return;
  }
  const std::string base_name = floor.name.empty() ? "room-" + std::to_string(unnamed_number) : floor.name;
  std::string base_id = floor.name.empty() ? base_name : slug(floor.name);
  if (base_id.empty()) base_id = "room-" + std::to_string(unnamed_number);
  const std::size_t first = ctx.plan.rooms.size();
  for (std::size_t k = 0; k < kept.size(); ++k) {
    geometry::Room room;
    std::string id = kept.size() > 1 ? base_id + "-" + std::to_string(k + 1) : base_id;
    for (int n = 2; !ids.insert(id).second; ++n) id = base_id + "-" + std::to_string(n);
    room.id = id;
    room.name = kept.size() > 1 ? base_name + " (part " + std::to_string(k + 1) + ")" : base_name;
    room.polygon = kept[k];
    room.outdoor = floor.outdoor;
    ctx.check_count(floor.where, ctx.plan.rooms.size() + 1, geometry::limits::kMaxRooms, "rooms");
    ctx.add_polygon(floor.where, room.polygon.size());
    if (floor.outdoor) ctx.summary.outdoor_rooms.push_back(room.name);
    ctx.regions.push_back(Region::from_ring(room.polygon));
    ctx.plan.rooms.push_back(std::move(room));
  }
  // Pieces of one room cut apart around a hole touch along the cuts: open openings there.
  for (std::size_t i = first; i < ctx.plan.rooms.size(); ++i) {
    for (std::size_t j = first; j < i; ++j) {
      const Ring& a = ctx.plan.rooms[j].polygon;
      const Ring& b = ctx.plan.rooms[i].polygon;
      for (std::size_t p = 0; p < a.size(); ++p) {
        for (std::size_t q = 0; q < b.size(); ++q) {
          auto s = shared_stretch(a[p], a[(p + 1) % a.size()], b[q], b[(q + 1) % b.size()]);
          if (!s) continue;
          geometry::Opening o;
          o.id = ctx.plan.rooms[j].id + "-cut-" + std::to_string(ctx.plan.openings.size() + 1);
          o.rooms = {ctx.plan.rooms[j].id, ctx.plan.rooms[i].id};
          o.segment = *s;
          ctx.plan.openings.push_back(o);
        }
      }
    }
  }
}

std::size_t vertex_count(const Region& region) {
  std::size_t n = 0;
  for (const auto& path : region.paths()) n += path.size();
  return n;
}

// Overlaps: the room drawn later (on top) keeps the common area. Each floor loses the union of
// the later floors whose boxes meet its own (a sweep over the boxes sorted by their left edge),
// in one boolean: no growing union of everything drawn so far. The booleans' cost follows the
// crossings of the outlines, at most the product of two outlines' vertices per meeting pair;
// that sum is bounded before any boolean runs (star-shaped rooms piled on each other ask for
// hundreds of millions), so the cut takes bounded time whatever the home.
void cut_overlaps(const Home& home, std::vector<Floor>& floors) {
  const std::size_t n = floors.size();
  std::vector<Box> boxes(n);
  std::vector<std::size_t> vertices(n), by_left(n);
  for (std::size_t k = 0; k < n; ++k) {
    boxes[k] = floors[k].region.bounds();
    vertices[k] = vertex_count(floors[k].region);
    by_left[k] = k;
  }
  std::sort(by_left.begin(), by_left.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].min.x < boxes[b].min.x; });
  std::vector<std::vector<std::size_t>> later(n);  // the later floors whose boxes meet floor k's
  double crossings = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = by_left[a];
    for (std::size_t b = a + 1; b < n && boxes[by_left[b]].min.x <= boxes[i].max.x; ++b) {
      const std::size_t j = by_left[b];
      if (!geometry::overlaps(boxes[i], boxes[j])) continue;
      later[std::min(i, j)].push_back(std::max(i, j));
      crossings += static_cast<double>(vertices[i]) * static_cast<double>(vertices[j]);
      if (crossings > kMaxOutlineCrossings) {
        const Floor& f = floors[std::max(i, j)];
        throw HomeError({home.source, f.where.text(),
                         "rooms drawn over each other: their outlines may cross up to " +
                             geometry::general(crossings, 4) + " times, more than the limit of " +
                             geometry::general(kMaxOutlineCrossings, 4) +
                             " (a home's rooms lie side by side; draw these apart, or delete the copies)"});
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (later[k].empty()) continue;
    std::vector<Region> above;
    above.reserve(later[k].size());
    for (const std::size_t j : later[k]) above.push_back(floors[j].region);
    floors[k].region = difference(floors[k].region, Region::union_all(above));
  }
}

Ring checked_room_ring(const Home& home, const Room& room) {
  Ring ring;
  for (const auto& p : room.points) {
    const Vec2 q = plan_point(p);
    if (ring.empty() || geometry::distance(ring.back(), q) > 1e-6) ring.push_back(q);
  }
  while (ring.size() > 1 && geometry::distance(ring.front(), ring.back()) <= 1e-6) ring.pop_back();
  if (ring.size() < 3) {
    throw HomeError({home.source, room.where.text(),
                     "cannot be made a valid room: it has " + std::to_string(ring.size()) +
                         " distinct points, a room needs at least 3"});
  }
  if (Region::from_ring(ring).area() < 1e-4) {
    throw HomeError({home.source, room.where.text(),
                     "cannot be made a valid room: its points enclose no area (they lie on one line or "
                     "the outline cancels itself)"});
  }
  return ring;
}

}  // namespace

void Context::add_polygon(const Where& where, std::size_t n) {
  check_count(where, n, geometry::limits::kMaxRingVertices, "vertices in one polygon");
  vertices += n;
  check_count(where, vertices, geometry::limits::kMaxTotalVertices, "polygon vertices in the floor plan");
}

void Context::check_count(const Where& where, std::size_t n, std::size_t limit, const std::string& what) const {
  if (n > limit) {
    throw HomeError({home.source, where.text(),
                     "the floor plan would have " + std::to_string(n) + " " + what + ", more than the limit of " +
                         std::to_string(limit)});
  }
}

bool Context::on_level(const std::string& element_level) const {
  if (!level) return true;
  if (element_level.empty()) return level == lowest(home);
  return element_level == level->id;
}

int Context::room_at(Vec2 p) const {
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    if (geometry::point_in_ring(plan.rooms[i].polygon, p)) return static_cast<int>(i);
  }
  return -1;
}

const Level* choose_level(const Home& home, const ImportOptions& options) {
  if (home.levels.empty()) {
    if (!options.level.empty()) {
      throw HomeError({home.source, "--level", "this home has no levels; give no --level"});
    }
    return nullptr;
  }
  if (!options.level.empty()) {
    for (const auto& l : home.levels) {
      if (l.name == options.level || l.id == options.level) return &l;
    }
    std::string list;
    std::size_t listed = 0;
    for (const auto& l : home.levels) {
      if (++listed > 20) {
        list += ", and " + std::to_string(home.levels.size() - 20) + " more";
        break;
      }
      list += (list.empty() ? "" : ", ") + ("'" + shown(l.name) + "' (id " + shown(l.id) + ")");
    }
    throw HomeError(
        {home.source, "--level", "no level named or with id '" + shown(options.level) + "'; the levels are " + list});
  }
  // Default: the level with the most room floor area; ties go to the lower level.
  const Level* low = lowest(home);
  std::map<const Level*, double> area;
  for (const auto& r : home.rooms) {
    if (!r.floor_visible) continue;
    const Level* at = low;
    for (const auto& l : home.levels) {
      if (l.id == r.level) at = &l;
    }
    area[at] += ring_area(r.points);
  }
  const Level* best = nullptr;
  for (const auto& l : home.levels) {
    const double a = area[&l];
    if (!best || a > area[best] + 1e-6 ||
        (std::abs(a - area[best]) <= 1e-6 &&
         (l.elevation < best->elevation ||
          (l.elevation == best->elevation && l.elevation_index < best->elevation_index)))) {
      best = &l;
    }
  }
  return best;
}

Ring wall_footprint(const Wall& wall, const std::string& source) {
  const double t = wall.thickness / 2;
  Ring ring;
  if (wall.arc_extent && std::abs(*wall.arc_extent) > 1e-6 && geometry::distance(wall.start, wall.end) > 1e-3) {
    // Sweet Home 3D's arc circle centre (Wall.getArcCircleCenter), in its own frame.
    const double extent = *wall.arc_extent;
    const double chord = geometry::distance(wall.start, wall.end);
    const double to_centre_angle =
        std::abs(extent) > geometry::kPi ? -(geometry::kPi + extent) / 2 : (geometry::kPi - extent) / 2;
    const double centre_distance = -std::tan(to_centre_angle) * chord / 2;
    const Vec2 mid = 0.5 * (wall.start + wall.end);
    const double angle = std::atan2(wall.start.x - wall.end.x, wall.end.y - wall.start.y);
    const Vec2 c{mid.x + centre_distance * std::cos(angle), mid.y + centre_distance * std::sin(angle)};
    const double r = geometry::distance(c, wall.start);
    // An extent a hair short of a full turn puts the centre of a short chord's arc thousands of
    // kilometres away: a wall no floor plan can hold, refused before any point is made.
    if (!(r + t <= limits::kMaxCoordinate_cm) || std::abs(c.x) + r + t > limits::kMaxCoordinate_cm ||
        std::abs(c.y) + r + t > limits::kMaxCoordinate_cm) {
      throw HomeError({source, wall.where.text(),
                       "its arc (arcExtent " + geometry::general(extent, 8) + " rad over a " +
                           geometry::general(chord, 6) + " cm chord) has a radius of " + geometry::general(r / 1e5, 4) +
                           " km and leaves the ±10 km a floor plan may span"});
    }
    const double a0 = std::atan2(wall.start.y - c.y, wall.start.x - c.x);
    const double a1 = std::atan2(wall.end.y - c.y, wall.end.x - c.x);
    // The sweep from start to end whose size is the arc extent (either way round).
    double ccw = std::fmod(a1 - a0 + 4 * geometry::kPi, 2 * geometry::kPi);
    double sweep = std::abs(ccw - std::abs(extent)) < std::abs((2 * geometry::kPi - ccw) - std::abs(extent))
                       ? ccw
                       : ccw - 2 * geometry::kPi;
    // Chords of at most 5 cm, and never more than kMaxArcChords of them: the cost is bounded
    // whatever the radius (at the limit, a 30 m quarter circle has 6.5 cm chords).
    const int steps = static_cast<int>(
        std::clamp(std::ceil(std::abs(sweep) * (r + t) / 5.0), 4.0, static_cast<double>(limits::kMaxArcChords)));
    std::vector<Vec2> outer, inner;
    for (int k = 0; k <= steps; ++k) {
      const double a = a0 + sweep * k / steps;
      const Vec2 dir{std::cos(a), std::sin(a)};
      outer.push_back(plan_point(c + (r + t) * dir));
      inner.push_back(plan_point(c + std::max(0.0, r - t) * dir));
    }
    ring = outer;
    ring.insert(ring.end(), inner.rbegin(), inner.rend());
    return ring;
  }
  const Vec2 d = wall.end - wall.start;
  const double len = geometry::norm(d);
  if (len < 1e-6) return ring;
  const Vec2 u = (1.0 / len) * d, n{-u.y, u.x};
  // Joined ends reach over the joint, so that walls meeting at a corner close it.
  const Vec2 s = wall.start - (wall.joined_at_start ? t : 0.0) * u;
  const Vec2 e = wall.end + (wall.joined_at_end ? t : 0.0) * u;
  for (const Vec2 p : {s + t * n, e + t * n, e - t * n, s - t * n}) ring.push_back(plan_point(p));
  return ring;
}

void map_rooms(Context& ctx) {
  const Home& home = ctx.home;
  std::vector<Floor> floors;
  std::vector<const Room*> rooms;
  for (const auto& r : home.rooms) {
    if (ctx.on_level(r.level)) rooms.push_back(&r);
  }
  // Rooms without a floor on the levels above: what lies under them is open to the upper level
  // (a double-height living room under a mezzanine's void), not to the sky.
  std::vector<Region> open_above;
  if (ctx.level) {
    for (const auto& r : home.rooms) {
      if (r.floor_visible || r.points.size() < 3) continue;
      for (const auto& l : home.levels) {
        if (l.id == r.level && l.elevation > ctx.level->elevation) {
          Ring ring;
          for (const auto& p : r.points) ring.push_back(plan_point(p));
          open_above.push_back(Region::from_ring(ring));
        }
      }
    }
  }
  const Region all_open_above = Region::union_all(open_above);
  for (const Room* r : rooms) {
    const Ring ring = checked_room_ring(home, *r);
    // Non-zero filling: an outline that crosses itself covers what it encloses.
    Region region = Region::from_ring(ring);
    if (!r->floor_visible) {
      // Not a floor: a void or a room drawn for its ceiling only. It takes nothing from the
      // rooms it overlaps: Sweet Home 3D shows their floors there.
      ctx.leave_out(r->where, "its floor is not visible: not a floor (a void, or a room drawn for its ceiling)");
      continue;
    }
    bool outdoor = !r->ceiling_visible;
    if (outdoor && intersection(region, all_open_above).area() >= kUnderVoidShare * region.area()) {
      outdoor = false;
      ctx.summary.left_out.push_back(r->where.text() +
                                     ": no ceiling, but under an open upper floor: a double-height room, not outdoor");
    }
    floors.push_back({std::move(region), r->name, r->where, outdoor});
  }
  if (rooms.empty()) {
    // No rooms: the areas the walls enclose, as Sweet Home 3D finds them on a double click.
    std::vector<Region> walls;
    for (const auto& w : home.walls) {
      if (!ctx.on_level(w.level)) continue;
      Ring f = wall_footprint(w, home.source);
      if (f.size() >= 3) walls.push_back(Region::from_ring(f));
    }
    const Region all_walls = Region::union_all(walls);
    int small = 0;
    for (const auto& p : all_walls.polygons()) {
      for (const auto& hole : p.holes) {
        Region inside = difference(Region::from_ring(hole), all_walls);
        if (inside.area() < kSliver_m2) {
          ++small;
          continue;
        }
        floors.push_back({std::move(inside), "", Where{"walls", "", 0}, false});
      }
    }
    if (floors.empty()) {
      throw HomeError({home.source, ctx.level ? "level '" + shown(ctx.level->name) + "'" : "home",
                       "has no rooms and no walls that close an area: nothing to plan (draw the rooms, or "
                       "close the walls, in Sweet Home 3D)"});
    }
    if (small > 0)
      ctx.summary.left_out.push_back(std::to_string(small) + " areas under 0.25 m² enclosed by walls (joints, shafts)");
    ctx.summary.rooms_from_walls = true;
    // Reading order: top to bottom, then left to right, so room-1 is where the eye starts.
    std::stable_sort(floors.begin(), floors.end(), [](const Floor& a, const Floor& b) {
      const Box ba = a.region.bounds(), bb = b.region.bounds();
      return ba.max.y != bb.max.y ? ba.max.y > bb.max.y : ba.min.x < bb.min.x;
    });
  }
  cut_overlaps(home, floors);
  std::set<std::string> ids;
  for (std::size_t k = 0; k < floors.size(); ++k) add_floor(ctx, floors[k], static_cast<int>(k) + 1, ids);
  if (ctx.plan.rooms.empty()) {
    throw HomeError({home.source, ctx.level ? "level '" + shown(ctx.level->name) + "'" : "home",
                     "no room is left with a floor of 0.25 m² or more: nothing to plan"});
  }
}

}  // namespace sappo::sweethome::detail
