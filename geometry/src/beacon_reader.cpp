// The `sappo-beacons` v1 reader (SPEC §5) and the placement rules every beacon obeys, whether
// read from a file or placed by the planner.
#include "sappo/geometry/io.hpp"

#include <algorithm>
#include <cmath>

#include "formats.hpp"
#include "ring_checks.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/geometry/walls.hpp"

namespace sappo::geometry {
namespace {

using detail::check_format;
using detail::kOnWall_m;
using detail::Node;
using detail::num;
using detail::point_text;
using detail::positive;
using detail::read_beacon_array;
using detail::run_loader;

// How far (degrees) a wall beacon's arc may reach past the wall before it faces out of the room.
constexpr double kArcTolerance_deg = 1.0;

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
  node.expect_object({"id", "room", "x", "y", "z", "yaw_deg", "arc_deg", "tilt_deg", "cone_deg", "range_m",
                      "transducer", "power", "serves", "status"});
  const SystemParams& sys = plan.system;
  Beacon b;
  b.id = node.at("id").string();
  if (b.id.empty()) node.at("id").fail("must not be empty");
  if (auto problem = name_problem(b.id); !problem.empty()) node.at("id").fail(problem);
  b.room = node.at("room").string();
  if (plan.room_index(b.room) < 0) node.at("room").fail("unknown room '" + printable(b.room) + "'");
  b.x = node.at("x").coordinate();
  b.y = node.at("y").coordinate();
  b.yaw_deg = node.at("yaw_deg").number();
  if (!(std::abs(b.yaw_deg) <= limits::kMaxYaw_deg)) {
    node.at("yaw_deg").fail("must be within ±" + num(limits::kMaxYaw_deg) + "°, got " + num(b.yaw_deg));
  }
  b.z = node.find("z") ? node.at("z").number() : sys.beacon_height_m;
  if (!(b.z > 0.0 && b.z <= sys.ceiling_height_m)) {
    node.at("z").fail("must be above the floor and at most the ceiling height " + num(sys.ceiling_height_m) +
                      " m, got " + num(b.z));
  }
  b.arc_deg = node.find("arc_deg") ? node.at("arc_deg").number() : sys.arc_deg;
  if (!(b.arc_deg > 0.0 && b.arc_deg <= 360.0) || std::fmod(b.arc_deg, 22.5) != 0.0) {
    node.at("arc_deg").fail(
        "must be a multiple of 22.5 in (0, 360] (one transducer per 22.5°), "
        "got " +
        num(b.arc_deg));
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
  if (auto r = node.find("range_m")) {
    b.range_m = positive(*r);
    // The cap system.range_m has: no transducer reaches further, and the exact regions and
    // the grids grow with it.
    if (b.range_m > limits::kMaxBeaconRange_m) {
      r->fail("must be in (0, " + num(limits::kMaxBeaconRange_m) + "] m, got " + general(b.range_m));
    }
  }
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
  if (auto serves = node.find("serves")) {
    for (std::size_t i = 0; i < serves->size(); ++i) {
      const Node room = (*serves)[i];
      std::string id = room.string();
      if (plan.room_index(id) < 0) room.fail("unknown room '" + printable(id) + "'");
      if (std::find(b.serves.begin(), b.serves.end(), id) != b.serves.end())
        room.fail("room '" + printable(id) + "' is listed twice");
      b.serves.push_back(std::move(id));
    }
  }
  if (auto status = node.find("status")) {
    const std::string s = status->string();
    if (s == "kept") {
      b.status = BeaconStatus::kept;
    } else if (s == "new") {
      b.status = BeaconStatus::added;
    } else {
      status->fail("must be \"kept\" or \"new\", got \"" + printable(s) + "\"");
    }
  }
  if (auto problem = check_beacon_placement(plan, b)) node.fail(*problem);
  return b;
}

}  // namespace

std::vector<Beacon> detail::read_beacon_array(const Node& array, const FloorPlan& plan) {
  std::vector<Beacon> beacons;
  if (array.size() > limits::kMaxBeacons) {
    array.fail(
        limits::over_limit("beacons", static_cast<double>(array.size()), static_cast<double>(limits::kMaxBeacons)));
  }
  for (std::size_t i = 0; i < array.size(); ++i) beacons.push_back(read_beacon(array[i], plan));
  check_unique_ids(
      array, beacons, [](const Beacon& b) { return b.id; }, "beacon");
  return beacons;
}

Result<std::vector<Beacon>> parse_beacons(std::string_view text, const std::string& source, const FloorPlan& plan) {
  return run_loader<std::vector<Beacon>>(text, source, [&](const Node& root) {
    check_format(root, "sappo-beacons");
    root.expect_object({"format", "version", "beacons"});
    return read_beacon_array(root.at("beacons"), plan);
  });
}

Result<std::vector<Beacon>> load_beacons(const std::string& path, const FloorPlan& plan) {
  return detail::load_file<std::vector<Beacon>>(
      path, [&](std::string_view text, const std::string& source) { return parse_beacons(text, source, plan); });
}

std::optional<std::string> check_beacon_placement(const FloorPlan& plan, const Beacon& b) {
  const int index = plan.room_index(b.room);
  if (index < 0) return "unknown room '" + b.room + "'";
  const Room& room = plan.rooms[static_cast<std::size_t>(index)];
  const Vec2 p = b.position();
  const double to_wall = distance_to_ring_boundary(room.polygon, p);
  const bool inside = point_in_ring(room.polygon, p);
  if (!inside && to_wall > kOnWall_m) {
    return "beacon " + point_text(p) + " lies outside its room '" + room.id + "' (" + num(to_wall * 100.0) +
           " cm from its boundary)";
  }
  for (const auto& o : room.obstacles) {
    if (o.height_m >= b.z && o.base_m <= b.z && point_in_ring(o.polygon, p) &&
        distance_to_ring_boundary(o.polygon, p) > kOnWall_m) {
      return "beacon " + point_text(p) + " is inside obstacle '" + o.name + "' (" + num(o.height_m) +
             " m tall, the beacon hangs at " + num(b.z) + " m)";
    }
  }
  for (const auto& o : plan.openings) {
    const Segment& s = o.segment;
    if (distance_to_segment(p, s) <= kOnWall_m && distance(p, s.a) > kOnWall_m && distance(p, s.b) > kOnWall_m) {
      return "beacon " + point_text(p) + " is on opening '" + o.id + "'; beacons are never mounted on an opening";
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
    return "beacon on the wall of room '" + room.id + "' has its arc (yaw " + num(b.yaw_deg) + "° ± " +
           num(b.arc_deg / 2.0) + "°) facing out of the room: here the arc must lie within " + num(lo) + "°.." +
           num(std::fmod(lo + width, 360.0)) + "° (counter-clockwise)";
  }
  return std::nullopt;
}

}  // namespace sappo::geometry
