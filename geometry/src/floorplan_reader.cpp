// The `sappo-floorplan` v1 reader (SPEC §4): rooms, obstacles, openings, outlets and the
// system parameters, with every rule that ties them together.
#include "sappo/geometry/io.hpp"

#include <algorithm>
#include <cmath>

#include "formats.hpp"
#include "ring_checks.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/walls.hpp"

namespace sappo::geometry {
namespace {

using detail::InputError;
using detail::kOnWall_m;
using detail::kSystemNumbers;
using detail::Node;
using detail::num;
using detail::point_text;
using detail::positive;
using detail::read_floorplan;
using detail::run_loader;

// Areas below this are rounding, not overlap (1 mm²).
constexpr double kAreaTolerance_m2 = 1e-6;

// An array of at most `limit` items, checked before any of them is read.
std::size_t bounded_size(const Node& array, std::size_t limit, const char* what) {
  const std::size_t n = array.size();
  if (n > limit) array.fail(limits::over_limit(what, static_cast<double>(n), static_cast<double>(limit)));
  return n;
}

// A user's id or name goes into files, firmware headers and the terminal: no control characters.
std::string checked_name(const Node& node) {
  std::string name = node.string();
  if (auto problem = name_problem(name); !problem.empty()) node.fail(problem);
  return name;
}

// Every polygon's vertices together, counted in the document before any polygon is checked,
// since the checks cost more than linear time in them.
void check_total_vertices(const Node& rooms) {
  std::size_t total = 0;
  auto add = [&](const nlohmann::json& ring) {
    if (ring.is_array()) total += ring.size();
  };
  for (const auto& room : rooms.json()) {
    if (!room.is_object()) continue;
    if (auto it = room.find("polygon"); it != room.end()) add(*it);
    auto obstacles = room.find("obstacles");
    if (obstacles == room.end() || !obstacles->is_array()) continue;
    for (const auto& o : *obstacles) {
      if (!o.is_object()) continue;
      if (auto it = o.find("polygon"); it != o.end()) add(*it);
    }
  }
  if (total > limits::kMaxTotalVertices) {
    rooms.fail(
        "the rooms' and obstacles' polygons " +
        limits::over_limit("vertices", static_cast<double>(total), static_cast<double>(limits::kMaxTotalVertices)) +
        " in all");
  }
}

Ring checked_ring(const Node& node) {
  Ring ring = node.ring();
  if (auto problem = detail::ring_problem(ring)) node.fail(*problem);
  if (signed_area(ring) < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

SystemParams read_system(const Node& node) {
  SystemParams s;
  node.expect_object({"beacon_height_m",
                      "emitter_height_m",
                      "arc_deg",
                      "cone_deg",
                      "tilt_deg",
                      "emitter_cone_deg",
                      "emitter_tilt_deg",
                      "transducer",
                      "range_m",
                      "ring_sides",
                      "ring_side_m",
                      "ring_gap_m",
                      "beacon_side_m",
                      "latency_us",
                      "sigma_tof_us",
                      "outlier_share",
                      "temperature_c",
                      "humidity_pct",
                      "min_cycle_ms",
                      "robot_radius_m",
                      "ceiling_height_m",
                      "hdop_max",
                      "target_fraction",
                      "cable_reach_m",
                      "route_half_width_m",
                      "hearing_model",
                      "beam_frequency_hz",
                      "beam_piston_radius_m",
                      "beam_floor_db",
                      "absorption_db_per_m",
                      "beam_r0_m"});
  for (const auto& f : kSystemNumbers) {
    if (auto v = node.find(f.name)) s.*f.member = v->number();
  }
  if (auto v = node.find("transducer")) s.transducer = v->string();
  if (auto v = node.find("ring_sides")) s.ring_sides = v->integer();
  if (auto v = node.find("humidity_pct")) s.humidity_pct = v->number();
  if (auto v = node.find("hearing_model")) {
    const std::string name = v->string();
    const auto model = hearing_model_named(name);
    if (!model) v->fail("must be \"sector\" or \"beam\", got \"" + name + "\"");
    s.hearing_model = *model;
  }
  if (auto v = node.find("absorption_db_per_m")) s.absorption_db_per_m = v->number();
  if (auto v = node.find("beam_r0_m")) s.beam_r0_m = v->number();
  // The range follows the transducer unless it is given (SPEC §2).
  if (!node.has("range_m")) {
    if (auto r = transducer_range_m(s.transducer)) s.range_m = *r;
  }
  if (FieldError why; !s.IsValid(&why)) throw InputError{node.path() + "." + why.field, why.rule};
  return s;
}

Obstacle read_obstacle(const Node& node, const Room& room) {
  node.expect_object({"name", "polygon", "height_m", "base_m"});
  Obstacle o;
  o.name = node.find("name") ? checked_name(node.at("name")) : std::string();
  o.polygon = checked_ring(node.at("polygon"));
  if (auto h = node.find("height_m")) {
    o.height_m = positive(*h);
    if (o.height_m > limits::kMaxObstacleHeight_m) {
      h->fail("must be at most " + num(limits::kMaxObstacleHeight_m) + " m, got " + num(o.height_m));
    }
  }
  if (auto b = node.find("base_m")) {
    o.base_m = b->number();
    if (!(o.base_m >= 0.0 && o.base_m < o.height_m)) {
      b->fail("must be at least 0 and below height_m " + num(o.height_m) + ", got " + num(o.base_m));
    }
  }
  const double outside = difference(Region::from_ring(o.polygon), Region::from_ring(room.polygon)).area();
  if (outside > kAreaTolerance_m2) {
    node.at("polygon").fail("obstacle '" + o.name + "' lies outside its room '" + room.id + "' (" + num(outside) +
                            " m² outside)");
  }
  return o;
}

Room read_room(const Node& node) {
  node.expect_object({"id", "name", "polygon", "obstacles", "no_mount", "outdoor"});
  Room room;
  room.id = checked_name(node.at("id"));
  if (room.id.empty()) node.at("id").fail("must not be empty");
  room.name = node.find("name") ? checked_name(node.at("name")) : room.id;
  room.polygon = checked_ring(node.at("polygon"));
  if (auto outdoor = node.find("outdoor")) room.outdoor = outdoor->boolean();
  if (auto obstacles = node.find("obstacles")) {
    const std::size_t n = bounded_size(*obstacles, limits::kMaxObstaclesPerRoom, "obstacles");
    for (std::size_t i = 0; i < n; ++i) {
      room.obstacles.push_back(read_obstacle((*obstacles)[i], room));
    }
  }
  if (auto stretches = node.find("no_mount")) {
    const std::size_t n = bounded_size(*stretches, limits::kMaxNoMountPerRoom, "no_mount stretches");
    for (std::size_t i = 0; i < n; ++i) {
      const Node s = (*stretches)[i];
      Segment seg = s.segment();
      if (!detail::segment_on_ring_boundary(room.polygon, seg, kOnWall_m)) {
        s.fail("no_mount stretch does not lie on the boundary of room '" + room.id + "'");
      }
      room.no_mount.push_back(seg);
    }
  }
  return room;
}

Opening read_opening(const Node& node, const FloorPlan& plan) {
  node.expect_object({"id", "rooms", "segment", "wall_thickness_m", "closed"});
  Opening o;
  o.id = checked_name(node.at("id"));
  if (o.id.empty()) node.at("id").fail("must not be empty");
  const Node rooms = node.at("rooms");
  if (rooms.size() != 2) rooms.fail("must name exactly two rooms");
  for (std::size_t i = 0; i < 2; ++i) {
    o.rooms[i] = rooms[i].string();
    if (plan.room_index(o.rooms[i]) < 0) rooms[i].fail("unknown room '" + printable(o.rooms[i]) + "'");
  }
  if (o.rooms[0] == o.rooms[1]) rooms.fail("an opening joins two different rooms");
  o.segment = node.at("segment").segment();
  if (auto t = node.find("wall_thickness_m")) {
    o.wall_thickness_m = t->number();
    if (o.wall_thickness_m < 0 || o.wall_thickness_m > 2.0) {
      t->fail("must be in [0, 2] m, got " + num(o.wall_thickness_m));
    }
  }
  if (auto c = node.find("closed")) o.closed = c->boolean();
  const Room& first = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[0]))];
  const Room& second = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[1]))];
  if (!detail::segment_on_ring_boundary(first.polygon, o.segment, kOnWall_m)) {
    node.at("segment").fail("does not lie on the boundary of its first room '" + first.id + "'");
  }
  if (!detail::segment_on_ring_boundary(second.polygon, opening_far_side(o, first), kOnWall_m)) {
    node.at("segment").fail(o.wall_thickness_m > 0 ? "its passage (" + num(o.wall_thickness_m) +
                                                         " m through the wall) does not reach "
                                                         "the boundary of room '" +
                                                         second.id + "'"
                                                   : "does not lie on the boundary of room '" + second.id +
                                                         "' (with wall_thickness_m 0 both rooms must touch along it)");
  }
  return o;
}

void check_overlaps(const Node& rooms_node, const FloorPlan& plan) {
  std::vector<Region> regions;
  std::vector<Box> boxes;
  for (const auto& r : plan.rooms) {
    regions.push_back(Region::from_ring(r.polygon));
    boxes.push_back(bounds_of(r.polygon));
  }
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (boxes[i].min.x >= boxes[j].max.x || boxes[j].min.x >= boxes[i].max.x || boxes[i].min.y >= boxes[j].max.y ||
          boxes[j].min.y >= boxes[i].max.y) {
        continue;
      }
      const double overlap = intersection(regions[i], regions[j]).area();
      if (overlap > kAreaTolerance_m2) {
        rooms_node[i].at("polygon").fail("room '" + plan.rooms[i].id + "' overlaps room '" + plan.rooms[j].id +
                                         "' (rooms[" + std::to_string(j) + "]) by " + num(overlap) + " m²");
      }
    }
  }
}

void check_opening_overlaps(const Node& node, const FloorPlan& plan) {
  for (std::size_t i = 0; i < plan.openings.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const Segment& a = plan.openings[i].segment;
      const Segment& b = plan.openings[j].segment;
      // Collinear and sharing more than a point.
      const Vec2 d = b.b - b.a;
      const double len = norm(d);
      const Vec2 u = (1.0 / len) * d;
      auto off = [&](Vec2 p) { return std::abs(cross(u, p - b.a)); };
      if (off(a.a) > 1e-6 || off(a.b) > 1e-6) continue;
      const double t0 = dot(a.a - b.a, u), t1 = dot(a.b - b.a, u);
      const double lo = std::max(std::min(t0, t1), 0.0), hi = std::min(std::max(t0, t1), len);
      if (hi - lo > 1e-6) {
        node[i].at("segment").fail("overlaps opening '" + plan.openings[j].id + "'");
      }
    }
  }
}

// A point of room `room_id` (inside its polygon or on its boundary), for stations and routes.
std::size_t room_of_point(const Node& room_node, const FloorPlan& plan) {
  const std::string id = room_node.string();
  const int r = plan.room_index(id);
  if (r < 0) room_node.fail("unknown room '" + printable(id) + "'");
  return static_cast<std::size_t>(r);
}

void check_in_room(const Node& point_node, Vec2 p, const Room& room) {
  if (point_in_ring(room.polygon, p) || distance_to_ring_boundary(room.polygon, p) <= kOnWall_m) return;
  point_node.fail("point " + point_text(p) + " is not in room '" + room.id + "'");
}

// Stations name the ends of routes beside the openings and "centre": none may take those names.
void read_stations(const Node& array, FloorPlan& plan) {
  const std::size_t n = bounded_size(array, limits::kMaxOutlets, "stations");
  for (std::size_t i = 0; i < n; ++i) {
    const Node node = array[i];
    node.expect_object({"id", "room", "point"});
    Station s;
    s.id = checked_name(node.at("id"));
    if (s.id.empty()) node.at("id").fail("must not be empty");
    if (s.id == "centre") node.at("id").fail("\"centre\" names a room's centre among the ends of its routes");
    for (const auto& o : plan.openings) {
      if (o.id == s.id)
        node.at("id").fail("opening '" + printable(o.id) + "' has this id: a route's end names one or the other");
    }
    const std::size_t r = room_of_point(node.at("room"), plan);
    s.room = plan.rooms[r].id;
    s.point = node.at("point").point();
    check_in_room(node.at("point"), s.point, plan.rooms[r]);
    plan.stations.push_back(std::move(s));
  }
  check_unique_ids(
      array, plan.stations, [](const Station& s) { return s.id; }, "station");
}

void read_routes(const Node& array, FloorPlan& plan) {
  const std::size_t n = bounded_size(array, limits::kMaxOpenings, "routes");
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Node node = array[i];
    node.expect_object({"id", "room", "points"});
    Route route;
    route.id = checked_name(node.at("id"));
    if (route.id.empty()) node.at("id").fail("must not be empty");
    const std::size_t r = room_of_point(node.at("room"), plan);
    route.room = plan.rooms[r].id;
    const Node points = node.at("points");
    const std::size_t m = bounded_size(points, limits::kMaxRingVertices, "points");
    if (m < 2) points.fail("a route needs at least two points, got " + std::to_string(m));
    total += m;
    if (total > limits::kMaxTotalVertices) {
      points.fail(
          "the routes' points " +
          limits::over_limit("points", static_cast<double>(total), static_cast<double>(limits::kMaxTotalVertices)) +
          " in all");
    }
    for (std::size_t k = 0; k < m; ++k) {
      const Vec2 p = points[k].point();
      check_in_room(points[k], p, plan.rooms[r]);
      if (k > 0 && distance(p, route.points.back()) <= 0.0) points[k].fail("repeats the point before it");
      route.points.push_back(p);
    }
    plan.routes.push_back(std::move(route));
  }
  check_unique_ids(
      array, plan.routes, [](const Route& r) { return r.id; }, "route");
}

}  // namespace

FloorPlan detail::read_floorplan(const Node& root) {
  // The format first: a file of another kind gets that one message, not its keys' warnings.
  check_format(root, "sappo-floorplan");
  root.expect_object(
      {"format", "version", "name", "north_deg", "rooms", "openings", "outlets", "stations", "routes", "system"});
  FloorPlan plan;
  plan.name = root.find("name") ? checked_name(root.at("name")) : std::string("Floor plan");
  if (auto north = root.find("north_deg")) {
    plan.north_deg = north->number();
    if (!(*plan.north_deg >= 0.0 && *plan.north_deg < 360.0)) {
      north->fail("must be in [0, 360) degrees, got " + num(*plan.north_deg));
    }
  }
  if (auto system = root.find("system")) plan.system = read_system(*system);
  const Node rooms = root.at("rooms");
  if (rooms.size() == 0) rooms.fail("a floor plan needs at least one room");
  bounded_size(rooms, limits::kMaxRooms, "rooms");
  check_total_vertices(rooms);
  for (std::size_t i = 0; i < rooms.size(); ++i) plan.rooms.push_back(read_room(rooms[i]));
  check_unique_ids(
      rooms, plan.rooms, [](const Room& r) { return r.id; }, "room");
  check_overlaps(rooms, plan);
  if (auto openings = root.find("openings")) {
    const std::size_t n = bounded_size(*openings, limits::kMaxOpenings, "openings");
    for (std::size_t i = 0; i < n; ++i) {
      plan.openings.push_back(read_opening((*openings)[i], plan));
    }
    check_unique_ids(
        *openings, plan.openings, [](const Opening& o) { return o.id; }, "opening");
    check_opening_overlaps(*openings, plan);
  }
  if (auto outlets = root.find("outlets")) {
    const std::size_t n = bounded_size(*outlets, limits::kMaxOutlets, "outlets");
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = (*outlets)[i].point();
      bool in_house = false;
      for (const auto& r : plan.rooms) {
        in_house = in_house || point_in_ring(r.polygon, p) || distance_to_ring_boundary(r.polygon, p) <= kOnWall_m;
      }
      if (!in_house) (*outlets)[i].fail("outlet " + point_text(p) + " is not in any room");
      plan.outlets.push_back(p);
    }
  }
  if (auto stations = root.find("stations")) read_stations(*stations, plan);
  if (auto routes = root.find("routes")) read_routes(*routes, plan);
  return plan;
}

Result<FloorPlan> parse_floorplan(std::string_view text, const std::string& source) {
  auto out = run_loader<FloorPlan>(text, source, [](const Node& root) { return read_floorplan(root); });
  if (out.value) out.value->source = source;
  return out;
}

Result<FloorPlan> load_floorplan(const std::string& path) {
  return detail::load_file<FloorPlan>(path, parse_floorplan);
}

}  // namespace sappo::geometry
