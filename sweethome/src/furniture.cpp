// Furniture (§13): obstacles with their rotated footprint and vertical extent, partition
// walls inside rooms, outlets, and the beacons an earlier export put into the home.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "mapping.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::sweethome::detail {
namespace {

using geometry::Vec2;

// Outlets by name or catalog id, in the languages Sweet Home 3D's catalogs come in.
constexpr std::array<const char*, 14> kOutletWords = {
    "outlet",    "socket", "plug",   "receptacle",  "prise",   "enchufe", "toma de corriente",
    "steckdose", "presa",  "tomada", "stopcontact", "gniazdk", "розетк",  "コンセント"};

// Pieces lower than this are rugs and mats: the robot drives over them and they hide nothing.
constexpr double kFlat_m = 0.03;
// A wall is a partition of a room (an obstacle in it) when this share of its footprint lies
// inside the room; walls around a room lie outside it, or half inside when rooms are drawn to
// the walls' middle lines.
constexpr double kPartitionShare = 0.6;

bool is_outlet(const Piece& p) {
  const std::string text = lower(p.name + " " + p.catalog_id);
  return std::any_of(kOutletWords.begin(), kOutletWords.end(),
                     [&](const char* w) { return text.find(w) != std::string::npos; });
}

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A beacon's number as an export wrote it: absent is the system's value; anything but a whole
// finite number ("1.5abc", "nan", "") is refused, naming the piece and the property.
double property(const Context& ctx, const Piece& p, const std::string& name, double fallback) {
  const auto it = p.properties.find("sappo." + name);
  if (it == p.properties.end()) return fallback;
  const char* text = it->second.c_str();
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || std::abs(v) > 1e6) {
    throw HomeError({ctx.home.source, p.where.text(),
                     "the property sappo." + name + "='" + shown(it->second) + "' is not a number"});
  }
  return v;
}

// A beacon piece from an export (export.cpp writes it): its box stands in front of the wall,
// its back on the beacon's point, turned to face the middle of the arc.
geometry::Beacon beacon_of(const Context& ctx, const Piece& p) {
  geometry::Beacon b;
  b.id = p.name.substr(0, p.name.size() - kBeaconSuffix.size());
  const Vec2 centre = plan_point(p.centre);
  // The piece's front (local +y in Sweet Home 3D) faces -90° - angle in the floor plan's frame.
  double yaw = std::fmod(-90.0 - geometry::rad_to_deg(p.angle), 360.0);
  if (yaw < 0) yaw += 360.0;
  if (yaw >= 360.0 - 1e-9) yaw = 0.0;
  b.yaw_deg = std::round(yaw * 1e4) / 1e4;
  const double y = geometry::deg_to_rad(b.yaw_deg);
  const Vec2 facing{std::cos(y), std::sin(y)};
  const Vec2 at = centre - (p.depth / 200.0) * facing;
  b.x = std::round(at.x * 1e5) / 1e5;
  b.y = std::round(at.y * 1e5) / 1e5;
  b.z = std::round((p.elevation + p.height / 2) * 1e3) / 1e5;
  const geometry::SystemParams& s = ctx.plan.system;
  b.arc_deg = property(ctx, p, "arc_deg", s.arc_deg);
  b.tilt_deg = property(ctx, p, "tilt_deg", s.tilt_deg);
  b.cone_deg = property(ctx, p, "cone_deg", s.cone_deg);
  b.range_m = property(ctx, p, "range_m", s.range_m);
  if (auto t = p.properties.find("sappo.transducer"); t != p.properties.end()) {
    if (const std::string why = geometry::name_problem(t->second); !why.empty()) {
      throw HomeError({ctx.home.source, p.where.text(), "the property sappo.transducer " + why});
    }
    b.transducer = t->second;
  }
  // The room: as recorded when it is still one of the plan's, else where the beacon stands.
  if (auto r = p.properties.find("sappo.room"); r != p.properties.end() && ctx.plan.room_index(r->second) >= 0) {
    b.room = r->second;
  } else {
    int best = -1;
    double nearest = 0.02;
    for (std::size_t i = 0; i < ctx.plan.rooms.size(); ++i) {
      const auto& ring = ctx.plan.rooms[i].polygon;
      const double d =
          geometry::point_in_ring(ring, {b.x, b.y}) ? 0.0 : geometry::distance_to_ring_boundary(ring, {b.x, b.y});
      if (d < nearest) nearest = d, best = static_cast<int>(i);
    }
    if (best >= 0) b.room = ctx.plan.rooms[static_cast<std::size_t>(best)].id;
  }
  b.power = geometry::power_for(ctx.plan, b.position());
  return b;
}

// Adds the parts of `footprint` inside each room as obstacles; false when none is inside.
bool add_obstacle(Context& ctx, const Where& where, const Region& footprint, const std::string& name, double base_m,
                  double top_m) {
  bool any = false;
  for (std::size_t i = 0; i < ctx.plan.rooms.size(); ++i) {
    const geometry::Box a = footprint.bounds(), b = ctx.regions[i].bounds();
    if (!geometry::overlaps(a, b)) continue;
    for (const auto& part : intersection(footprint, ctx.regions[i]).polygons()) {
      // Crumbs along a wall the piece touches are no obstacle (1 cm²).
      if (std::abs(geometry::signed_area(part.outer)) < 1e-4) continue;
      geometry::Obstacle o;
      o.name = name;
      o.polygon = part.outer;
      o.base_m = base_m;
      o.height_m = top_m;
      ctx.check_count(where, ctx.plan.rooms[i].obstacles.size() + 1, geometry::limits::kMaxObstaclesPerRoom,
                      "obstacles in room '" + shown(ctx.plan.rooms[i].name) + "'");
      ctx.add_polygon(where, o.polygon.size());
      ctx.plan.rooms[i].obstacles.push_back(std::move(o));
      ++ctx.summary.obstacles;
      any = true;
    }
  }
  return any;
}

}  // namespace

void map_furniture(Context& ctx) {
  for (const auto& p : ctx.home.pieces) {
    const bool door_or_window = p.kind == Piece::Kind::door_or_window || p.door_or_window_flag;
    if (door_or_window || !ctx.on_level(p.level)) continue;
    if (ends_with(p.name, kBeaconSuffix)) {
      ctx.beacons.push_back(beacon_of(ctx, p));
      ++ctx.summary.beacons;
      continue;
    }
    if (!p.visible) {
      ctx.leave_out(p.where, "invisible");
      continue;
    }
    if (is_outlet(p)) {
      // Outlets sit in or on the wall: take the nearest point of a room within 30 cm.
      const Vec2 c = plan_point(p.centre);
      int best = -1;
      double nearest = 0.30;
      Vec2 at = c;
      for (std::size_t i = 0; i < ctx.plan.rooms.size(); ++i) {
        const auto& ring = ctx.plan.rooms[i].polygon;
        if (geometry::point_in_ring(ring, c)) {
          best = static_cast<int>(i), nearest = 0, at = c;
          break;
        }
        for (std::size_t k = 0; k < ring.size(); ++k) {
          const geometry::Segment s{ring[k], ring[(k + 1) % ring.size()]};
          const double d = geometry::distance_to_segment(c, s);
          if (d < nearest) nearest = d, best = static_cast<int>(i), at = geometry::closest_point_on_segment(c, s);
        }
      }
      if (best < 0) {
        ctx.leave_out(p.where, "an outlet more than 30 cm from every room");
        continue;
      }
      ctx.check_count(p.where, ctx.plan.outlets.size() + 1, geometry::limits::kMaxOutlets, "outlets");
      ctx.plan.outlets.push_back(at);
      ++ctx.summary.outlets;
      continue;
    }
    const double base = std::max(0.0, p.elevation / 100.0);
    const double top = (p.elevation + p.height) / 100.0;
    if (p.width <= 0 || p.depth <= 0 || top <= base) {
      ctx.leave_out(p.where, "no width, depth or height");
      continue;
    }
    if (top < kFlat_m) {
      ctx.leave_out(p.where, "lower than 3 cm (a rug or mat the robot drives over)");
      continue;
    }
    // A floor plan's obstacles reach at most 100 m up: a piece beyond is no furniture of a
    // home (Sweet Home 3D draws it anyway), so it is listed rather than refusing the home. Pieces
    // above the level's height stay: a double-height room's uplight hides what it hides.
    if (top > geometry::limits::kMaxObstacleHeight_m) {
      ctx.leave_out(p.where, "reaches " + geometry::general(top, 4) +
                                 " m up, higher than a floor plan's obstacles may (" +
                                 geometry::general(geometry::limits::kMaxObstacleHeight_m, 4) + " m)");
      continue;
    }
    Ring footprint;
    for (const Vec2 c : p.corners()) footprint.push_back(plan_point(c));
    if (!add_obstacle(ctx, p.where, Region::from_ring(footprint), p.name, base, top)) {
      ctx.leave_out(p.where, "outside every room of this level");
    }
  }
  // Walls standing inside a room (a partial partition, a free-standing wall) hide like furniture.
  for (const auto& w : ctx.home.walls) {
    if (!ctx.on_level(w.level)) continue;
    const Ring ring = wall_footprint(w, ctx.home.source);
    if (ring.size() < 3) continue;
    const Region footprint = Region::from_ring(ring);
    const double area = footprint.area();
    for (std::size_t i = 0; i < ctx.plan.rooms.size() && area > 0; ++i) {
      if (!geometry::overlaps(footprint.bounds(), ctx.regions[i].bounds())) continue;
      const Region inside = intersection(footprint, ctx.regions[i]);
      if (inside.area() < kPartitionShare * area) continue;
      for (const auto& part : inside.polygons()) {
        if (std::abs(geometry::signed_area(part.outer)) < 1e-4) continue;
        geometry::Obstacle o;
        o.name = "wall " + w.id;
        o.polygon = part.outer;
        o.height_m = w.height / 100.0;
        if (o.height_m > geometry::limits::kMaxObstacleHeight_m || o.height_m <= 0) {
          ctx.leave_out(w.where, "a partition wall " + geometry::general(o.height_m, 4) + " m high (not in (0, " +
                                     geometry::general(geometry::limits::kMaxObstacleHeight_m, 4) + "] m)");
          break;
        }
        ctx.check_count(w.where, ctx.plan.rooms[i].obstacles.size() + 1, geometry::limits::kMaxObstaclesPerRoom,
                        "obstacles in room '" + shown(ctx.plan.rooms[i].name) + "'");
        ctx.add_polygon(w.where, o.polygon.size());
        ctx.plan.rooms[i].obstacles.push_back(std::move(o));
        ++ctx.summary.obstacles;
      }
    }
  }
}

}  // namespace sappo::sweethome::detail
