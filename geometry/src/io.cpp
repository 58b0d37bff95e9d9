#include "sappo/geometry/io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "json_reader.hpp"
#include "ring_checks.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/walls.hpp"

namespace sappo::geometry {
namespace {

using detail::InputError;
using detail::Node;
using detail::num;
using detail::point_text;

// A beacon or opening endpoint counts as on a wall within this distance (SPEC §5: 1 cm).
constexpr double kOnWall_m = 0.01;
// Areas below this are rounding, not overlap (1 mm²).
constexpr double kAreaTolerance_m2 = 1e-6;
// How far (degrees) a wall beacon's arc may reach past the wall before it faces out of the room.
constexpr double kArcTolerance_deg = 1.0;

void check_format(const Node& root, std::string_view format) {
  const std::string got = root.at("format").string();
  if (got != format) {
    root.at("format").fail("must be \"" + std::string(format) + "\", got \"" + got + "\"");
  }
  const Node version = root.at("version");
  if (!version.json().is_number_integer() || version.integer() != 1) {
    version.fail("unsupported version " + version.json().dump() + " (this tool reads version 1)");
  }
}

Ring checked_ring(const Node& node) {
  Ring ring = node.ring();
  if (auto problem = detail::ring_problem(ring)) node.fail(*problem);
  if (signed_area(ring) < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

double positive(const Node& node) {
  const double v = node.number();
  if (!(v > 0)) node.fail("must be greater than 0, got " + num(v));
  return v;
}

// The numeric `system` parameters by their file names (SPEC §2), for reading and writing.
struct SystemNumber {
  const char* name;
  double SystemParams::*member;
};
constexpr SystemNumber kSystemNumbers[] = {
    {"beacon_height_m", &SystemParams::beacon_height_m},
    {"emitter_height_m", &SystemParams::emitter_height_m},
    {"arc_deg", &SystemParams::arc_deg},
    {"cone_deg", &SystemParams::cone_deg},
    {"tilt_deg", &SystemParams::tilt_deg},
    {"emitter_cone_deg", &SystemParams::emitter_cone_deg},
    {"emitter_tilt_deg", &SystemParams::emitter_tilt_deg},
    {"range_m", &SystemParams::range_m},
    {"ring_side_m", &SystemParams::ring_side_m},
    {"ring_gap_m", &SystemParams::ring_gap_m},
    {"beacon_side_m", &SystemParams::beacon_side_m},
    {"latency_us", &SystemParams::latency_us},
    {"sigma_tof_us", &SystemParams::sigma_tof_us},
    {"outlier_share", &SystemParams::outlier_share},
    {"temperature_c", &SystemParams::temperature_c},
    {"min_cycle_ms", &SystemParams::min_cycle_ms},
    {"robot_radius_m", &SystemParams::robot_radius_m},
    {"ceiling_height_m", &SystemParams::ceiling_height_m},
    {"hdop_max", &SystemParams::hdop_max},
    {"target_fraction", &SystemParams::target_fraction},
    {"cable_reach_m", &SystemParams::cable_reach_m},
};

SystemParams read_system(const Node& node) {
  SystemParams s;
  node.expect_object({"beacon_height_m", "emitter_height_m", "arc_deg", "cone_deg", "tilt_deg",
                      "emitter_cone_deg", "emitter_tilt_deg", "transducer", "range_m",
                      "ring_sides", "ring_side_m", "ring_gap_m", "beacon_side_m", "latency_us",
                      "sigma_tof_us", "outlier_share", "temperature_c", "humidity_pct",
                      "min_cycle_ms", "robot_radius_m", "ceiling_height_m", "hdop_max",
                      "target_fraction", "cable_reach_m"});
  for (const auto& f : kSystemNumbers) {
    if (auto v = node.find(f.name)) s.*f.member = v->number();
  }
  if (auto v = node.find("transducer")) s.transducer = v->string();
  if (auto v = node.find("ring_sides")) s.ring_sides = v->integer();
  if (auto v = node.find("humidity_pct")) s.humidity_pct = v->number();
  // The range follows the transducer unless it is given (SPEC §2).
  if (!node.has("range_m")) {
    if (auto r = transducer_range_m(s.transducer)) s.range_m = *r;
  }
  if (FieldError why; !s.IsValid(&why)) throw InputError{node.path() + "." + why.field, why.rule};
  return s;
}

Obstacle read_obstacle(const Node& node, const Room& room) {
  node.expect_object({"name", "polygon", "height_m"});
  Obstacle o;
  o.name = node.find("name") ? node.at("name").string() : std::string();
  o.polygon = checked_ring(node.at("polygon"));
  if (auto h = node.find("height_m")) o.height_m = positive(*h);
  const double outside =
      difference(Region::from_ring(o.polygon), Region::from_ring(room.polygon)).area();
  if (outside > kAreaTolerance_m2) {
    node.at("polygon").fail("obstacle '" + o.name + "' lies outside its room '" + room.id +
                            "' (" + num(outside) + " m² outside)");
  }
  return o;
}

Room read_room(const Node& node) {
  node.expect_object({"id", "name", "polygon", "obstacles", "no_mount"});
  Room room;
  room.id = node.at("id").string();
  if (room.id.empty()) node.at("id").fail("must not be empty");
  room.name = node.find("name") ? node.at("name").string() : room.id;
  room.polygon = checked_ring(node.at("polygon"));
  if (auto obstacles = node.find("obstacles")) {
    for (std::size_t i = 0; i < obstacles->size(); ++i) {
      room.obstacles.push_back(read_obstacle((*obstacles)[i], room));
    }
  }
  if (auto stretches = node.find("no_mount")) {
    for (std::size_t i = 0; i < stretches->size(); ++i) {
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
  o.id = node.at("id").string();
  if (o.id.empty()) node.at("id").fail("must not be empty");
  const Node rooms = node.at("rooms");
  if (rooms.size() != 2) rooms.fail("must name exactly two rooms");
  for (std::size_t i = 0; i < 2; ++i) {
    o.rooms[i] = rooms[i].string();
    if (plan.room_index(o.rooms[i]) < 0) rooms[i].fail("unknown room '" + o.rooms[i] + "'");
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
    node.at("segment").fail(
        o.wall_thickness_m > 0
            ? "its passage (" + num(o.wall_thickness_m) + " m through the wall) does not reach "
                  "the boundary of room '" + second.id + "'"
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
      if (boxes[i].min.x >= boxes[j].max.x || boxes[j].min.x >= boxes[i].max.x ||
          boxes[i].min.y >= boxes[j].max.y || boxes[j].min.y >= boxes[i].max.y) {
        continue;
      }
      const double overlap = intersection(regions[i], regions[j]).area();
      if (overlap > kAreaTolerance_m2) {
        rooms_node[i].at("polygon").fail("room '" + plan.rooms[i].id + "' overlaps room '" +
                                         plan.rooms[j].id + "' (rooms[" + std::to_string(j) +
                                         "]) by " + num(overlap) + " m²");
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

template <class T, class F>
void check_unique_ids(const Node& array, const std::vector<T>& items, F id_of, const char* what) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!seen.insert(id_of(items[i])).second) {
      array[i].at("id").fail(std::string("duplicate ") + what + " id '" + id_of(items[i]) + "'");
    }
  }
}

FloorPlan read_floorplan(const Node& root) {
  // The format first: a file of another kind gets that one message, not its keys' warnings.
  check_format(root, "sappo-floorplan");
  root.expect_object({"format", "version", "name", "rooms", "openings", "outlets", "system"});
  FloorPlan plan;
  plan.name = root.find("name") ? root.at("name").string() : std::string("Floor plan");
  if (auto system = root.find("system")) plan.system = read_system(*system);
  const Node rooms = root.at("rooms");
  if (rooms.size() == 0) rooms.fail("a floor plan needs at least one room");
  for (std::size_t i = 0; i < rooms.size(); ++i) plan.rooms.push_back(read_room(rooms[i]));
  check_unique_ids(rooms, plan.rooms, [](const Room& r) { return r.id; }, "room");
  check_overlaps(rooms, plan);
  if (auto openings = root.find("openings")) {
    for (std::size_t i = 0; i < openings->size(); ++i) {
      plan.openings.push_back(read_opening((*openings)[i], plan));
    }
    check_unique_ids(*openings, plan.openings, [](const Opening& o) { return o.id; }, "opening");
    check_opening_overlaps(*openings, plan);
  }
  if (auto outlets = root.find("outlets")) {
    for (std::size_t i = 0; i < outlets->size(); ++i) {
      const Vec2 p = (*outlets)[i].point();
      bool in_house = false;
      for (const auto& r : plan.rooms) {
        in_house = in_house || point_in_ring(r.polygon, p) ||
                   distance_to_ring_boundary(r.polygon, p) <= kOnWall_m;
      }
      if (!in_house) (*outlets)[i].fail("outlet " + point_text(p) + " is not in any room");
      plan.outlets.push_back(p);
    }
  }
  return plan;
}

// Angle of a direction in degrees in [0, 360).
double bearing_deg(Vec2 d) {
  double a = rad_to_deg(std::atan2(d.y, d.x));
  if (a < 0) a += 360.0;
  return a;
}

// Whether the arc [start, start + sweep] (degrees) lies inside [lo, lo + width], modulo 360.
bool arc_within(double start, double sweep, double lo, double width) {
  double rel = std::fmod(start - lo, 360.0);
  if (rel < 0) rel += 360.0;
  if (rel > 360.0 - kArcTolerance_deg) rel -= 360.0;
  return rel >= -kArcTolerance_deg && rel + sweep <= width + kArcTolerance_deg;
}

Beacon read_beacon(const Node& node, const FloorPlan& plan) {
  node.expect_object({"id", "room", "x", "y", "z", "yaw_deg", "arc_deg", "tilt_deg", "cone_deg",
                      "range_m", "transducer", "power"});
  const SystemParams& sys = plan.system;
  Beacon b;
  b.id = node.at("id").string();
  if (b.id.empty()) node.at("id").fail("must not be empty");
  b.room = node.at("room").string();
  if (plan.room_index(b.room) < 0) node.at("room").fail("unknown room '" + b.room + "'");
  b.x = node.at("x").number();
  b.y = node.at("y").number();
  b.yaw_deg = node.at("yaw_deg").number();
  b.z = node.find("z") ? node.at("z").number() : sys.beacon_height_m;
  if (!(b.z > 0.0 && b.z <= sys.ceiling_height_m)) {
    node.at("z").fail("must be above the floor and at most the ceiling height " +
                      num(sys.ceiling_height_m) + " m, got " + num(b.z));
  }
  b.arc_deg = node.find("arc_deg") ? node.at("arc_deg").number() : sys.arc_deg;
  if (!(b.arc_deg > 0.0 && b.arc_deg <= 360.0) || std::fmod(b.arc_deg, 22.5) != 0.0) {
    node.at("arc_deg").fail("must be a multiple of 22.5 in (0, 360] (one transducer per 22.5°), "
                            "got " + num(b.arc_deg));
  }
  b.tilt_deg = node.find("tilt_deg") ? node.at("tilt_deg").number() : sys.tilt_deg;
  if (b.tilt_deg < -90.0 || b.tilt_deg > 90.0) {
    node.at("tilt_deg").fail("must be in [-90, 90], got " + num(b.tilt_deg));
  }
  b.cone_deg = node.find("cone_deg") ? node.at("cone_deg").number() : sys.cone_deg;
  if (!(b.cone_deg > 0.0 && b.cone_deg < 180.0)) {
    node.at("cone_deg").fail("must be in (0, 180), got " + num(b.cone_deg));
  }
  b.transducer = sys.transducer;
  b.range_m = sys.range_m;
  if (auto t = node.find("transducer")) {
    b.transducer = t->string();
    auto r = transducer_range_m(b.transducer);
    if (!r) t->fail("unknown transducer '" + b.transducer + "' (known: hc-sr04, srf02, long-range)");
    b.range_m = *r;
  }
  if (auto r = node.find("range_m")) b.range_m = positive(*r);
  if (auto p = node.find("power")) {
    const std::string power = p->string();
    if (power == "mains") {
      b.power = Power::mains;
    } else if (power == "battery") {
      b.power = Power::battery;
    } else {
      p->fail("must be \"mains\" or \"battery\", got \"" + power + "\"");
    }
  } else {
    b.power = power_for(plan, b.position());
  }
  if (auto problem = check_beacon_placement(plan, b)) node.fail(*problem);
  return b;
}

std::vector<Beacon> read_beacon_array(const Node& array, const FloorPlan& plan) {
  std::vector<Beacon> beacons;
  for (std::size_t i = 0; i < array.size(); ++i) beacons.push_back(read_beacon(array[i], plan));
  check_unique_ids(array, beacons, [](const Beacon& b) { return b.id; }, "beacon");
  return beacons;
}

template <class T, class Reader>
Result<T> run_loader(std::string_view text, const std::string& source, Reader reader) {
  Result<T> out;
  try {
    const nlohmann::json doc = detail::parse_json_strict(text);
    Node root(doc, "", &out.warnings, &source);
    out.value = reader(root);
  } catch (const InputError& e) {
    out.error = Diagnostic{source, e.path.empty() ? "(document)" : e.path, e.message};
    out.value.reset();
  }
  return out;
}

}  // namespace

std::string Diagnostic::str() const { return file + ": " + path + ": " + message; }

std::optional<std::string> read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return os.str();
}

Result<FloorPlan> parse_floorplan(std::string_view text, const std::string& source) {
  auto out = run_loader<FloorPlan>(text, source, [](const Node& root) { return read_floorplan(root); });
  if (out.value) out.value->source = source;
  return out;
}

Result<FloorPlan> load_floorplan(const std::string& path) {
  auto text = read_text_file(path);
  if (!text) {
    Result<FloorPlan> out;
    out.error = Diagnostic{path, "(file)", "cannot be read"};
    return out;
  }
  return parse_floorplan(*text, path);
}

Result<std::vector<Beacon>> parse_beacons(std::string_view text, const std::string& source,
                                          const FloorPlan& plan) {
  return run_loader<std::vector<Beacon>>(text, source, [&](const Node& root) {
    check_format(root, "sappo-beacons");
    root.expect_object({"format", "version", "beacons"});
    return read_beacon_array(root.at("beacons"), plan);
  });
}

Result<PlanFile> parse_plan(std::string_view text, const std::string& source) {
  auto out = run_loader<PlanFile>(text, source, [&](const Node& root) {
    check_format(root, "sappo-plan");
    root.expect_object({"format", "version", "tool_version", "floorplan_file", "floorplan",
                        "settings", "beacons", "coverage", "rooms", "doorways"});
    PlanFile plan;
    plan.floorplan = read_floorplan(root.at("floorplan"));
    plan.floorplan.source = source;
    plan.beacons = read_beacon_array(root.at("beacons"), plan.floorplan);
    if (auto v = root.find("floorplan_file")) plan.floorplan_file = v->string();
    if (auto v = root.find("tool_version")) plan.tool_version = v->string();
    // The findings are the planner's record for people; they are kept, not interpreted.
    if (auto v = root.find("settings")) plan.settings_json = v->json().dump();
    if (auto v = root.find("coverage")) plan.coverage_json = v->json().dump();
    if (auto v = root.find("rooms")) plan.rooms_json = v->json().dump();
    if (auto v = root.find("doorways")) plan.doorways_json = v->json().dump();
    return plan;
  });
  return out;
}

Result<PlanFile> load_plan(const std::string& path) {
  auto text = read_text_file(path);
  if (!text) {
    Result<PlanFile> out;
    out.error = Diagnostic{path, "(file)", "cannot be read"};
    return out;
  }
  return parse_plan(*text, path);
}

std::string plan_to_json(const PlanFile& plan) {
  using oj = nlohmann::ordered_json;
  oj doc;
  doc["format"] = "sappo-plan";
  doc["version"] = 1;
  doc["tool_version"] = plan.tool_version;
  doc["floorplan_file"] = plan.floorplan_file;
  doc["floorplan"] = oj::parse(floorplan_to_json(plan.floorplan));
  doc["settings"] = oj::parse(plan.settings_json);
  doc["beacons"] = oj::parse(beacons_to_json(plan.beacons))["beacons"];
  doc["coverage"] = oj::parse(plan.coverage_json);
  doc["rooms"] = oj::parse(plan.rooms_json);
  doc["doorways"] = oj::parse(plan.doorways_json);
  return doc.dump(2) + "\n";
}

Result<std::vector<Beacon>> load_beacons(const std::string& path, const FloorPlan& plan) {
  auto text = read_text_file(path);
  if (!text) {
    Result<std::vector<Beacon>> out;
    out.error = Diagnostic{path, "(file)", "cannot be read"};
    return out;
  }
  return parse_beacons(*text, path, plan);
}

std::optional<std::string> check_beacon_placement(const FloorPlan& plan, const Beacon& b) {
  const int index = plan.room_index(b.room);
  if (index < 0) return "unknown room '" + b.room + "'";
  const Room& room = plan.rooms[static_cast<std::size_t>(index)];
  const Vec2 p = b.position();
  const double to_wall = distance_to_ring_boundary(room.polygon, p);
  const bool inside = point_in_ring(room.polygon, p);
  if (!inside && to_wall > kOnWall_m) {
    return "beacon " + point_text(p) + " lies outside its room '" + room.id + "' (" +
           num(to_wall * 100.0) + " cm from its boundary)";
  }
  for (const auto& o : room.obstacles) {
    if (o.height_m >= b.z && point_in_ring(o.polygon, p) &&
        distance_to_ring_boundary(o.polygon, p) > kOnWall_m) {
      return "beacon " + point_text(p) + " is inside obstacle '" + o.name + "' (" +
             num(o.height_m) + " m tall, the beacon hangs at " + num(b.z) + " m)";
    }
  }
  for (const auto& o : plan.openings) {
    const Segment& s = o.segment;
    if (distance_to_segment(p, s) <= kOnWall_m && distance(p, s.a) > kOnWall_m &&
        distance(p, s.b) > kOnWall_m) {
      return "beacon " + point_text(p) + " is on opening '" + o.id +
             "'; beacons are never mounted on an opening";
    }
  }
  if (to_wall > kOnWall_m) return std::nullopt;
  // On the wall: the arc must open into the room. At a corner (within 1 cm of a vertex) it
  // must fit the corner's interior angle, elsewhere the half-plane in front of the wall.
  const Ring& ring = room.polygon;
  const std::size_t n = ring.size();
  double lo = 0.0, width = 180.0;
  std::size_t nearest_edge = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = distance_to_segment(p, {ring[i], ring[(i + 1) % n]});
    if (d < best) {
      best = d;
      nearest_edge = i;
    }
  }
  std::optional<std::size_t> corner;
  for (std::size_t i = 0; i < n; ++i) {
    if (distance(p, ring[i]) <= kOnWall_m && (!corner || distance(p, ring[i]) < distance(p, ring[*corner]))) {
      corner = i;
    }
  }
  if (corner) {
    const std::size_t i = *corner;
    const Vec2 out = ring[(i + 1) % n] - ring[i];
    const Vec2 in = ring[(i + n - 1) % n] - ring[i];
    lo = bearing_deg(out);
    width = bearing_deg(in) - lo;
    if (width <= 0) width += 360.0;
  } else {
    lo = bearing_deg(ring[(nearest_edge + 1) % n] - ring[nearest_edge]);
  }
  if (!arc_within(b.yaw_deg - b.arc_deg / 2.0, b.arc_deg, lo, width)) {
    return "beacon on the wall of room '" + room.id + "' has its arc (yaw " + num(b.yaw_deg) +
           "° ± " + num(b.arc_deg / 2.0) + "°) facing out of the room: here the arc must lie within " +
           num(lo) + "°.." + num(std::fmod(lo + width, 360.0)) + "° (counter-clockwise)";
  }
  return std::nullopt;
}

namespace {

nlohmann::ordered_json point_json(Vec2 p) { return nlohmann::ordered_json::array({p.x, p.y}); }

nlohmann::ordered_json ring_json(const Ring& ring) {
  auto j = nlohmann::ordered_json::array();
  for (const auto& v : ring) j.push_back(point_json(v));
  return j;
}

nlohmann::ordered_json segment_json(const Segment& s) {
  return nlohmann::ordered_json::array({point_json(s.a), point_json(s.b)});
}

}  // namespace

std::string floorplan_to_json(const FloorPlan& plan) {
  using oj = nlohmann::ordered_json;
  oj doc;
  doc["format"] = "sappo-floorplan";
  doc["version"] = 1;
  doc["name"] = plan.name;
  doc["rooms"] = oj::array();
  for (const auto& r : plan.rooms) {
    oj room;
    room["id"] = r.id;
    room["name"] = r.name;
    room["polygon"] = ring_json(r.polygon);
    room["obstacles"] = oj::array();
    for (const auto& o : r.obstacles) {
      room["obstacles"].push_back({{"name", o.name}, {"polygon", ring_json(o.polygon)},
                                   {"height_m", o.height_m}});
    }
    room["no_mount"] = oj::array();
    for (const auto& s : r.no_mount) room["no_mount"].push_back(segment_json(s));
    doc["rooms"].push_back(std::move(room));
  }
  doc["openings"] = oj::array();
  for (const auto& o : plan.openings) {
    doc["openings"].push_back({{"id", o.id},
                               {"rooms", oj::array({o.rooms[0], o.rooms[1]})},
                               {"segment", segment_json(o.segment)},
                               {"wall_thickness_m", o.wall_thickness_m},
                               {"closed", o.closed}});
  }
  doc["outlets"] = oj::array();
  for (const auto& p : plan.outlets) doc["outlets"].push_back(point_json(p));
  const SystemParams& s = plan.system;
  oj sys;
  for (const auto& f : kSystemNumbers) sys[f.name] = s.*f.member;
  sys["transducer"] = s.transducer;
  sys["ring_sides"] = s.ring_sides;
  if (s.humidity_pct) sys["humidity_pct"] = *s.humidity_pct;
  doc["system"] = std::move(sys);
  return doc.dump(2) + "\n";
}

std::string beacons_to_json(const std::vector<Beacon>& beacons) {
  nlohmann::ordered_json doc;
  doc["format"] = "sappo-beacons";
  doc["version"] = 1;
  doc["beacons"] = nlohmann::ordered_json::array();
  for (const auto& b : beacons) {
    nlohmann::ordered_json j;
    j["id"] = b.id;
    j["room"] = b.room;
    j["x"] = b.x;
    j["y"] = b.y;
    j["z"] = b.z;
    j["yaw_deg"] = b.yaw_deg;
    j["arc_deg"] = b.arc_deg;
    j["tilt_deg"] = b.tilt_deg;
    j["cone_deg"] = b.cone_deg;
    j["range_m"] = b.range_m;
    j["transducer"] = b.transducer;
    j["power"] = std::string(to_string(b.power));
    doc["beacons"].push_back(std::move(j));
  }
  return doc.dump(2) + "\n";
}

}  // namespace sappo::geometry
