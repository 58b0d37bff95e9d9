#include "house_from_bytes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace sappo::fuzz {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The bytes read in order; past their end, zeros (libFuzzer shortens inputs freely).
class Bytes {
 public:
  explicit Bytes(std::string_view s) : s_(s) {}
  unsigned u8() { return i_ < s_.size() ? static_cast<unsigned char>(s_[i_++]) : 0u; }
  double unit() { return (u8() * 256.0 + u8()) / 65535.0; }  // [0, 1] in 65 536 steps
  double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int pick(int n) { return static_cast<int>(u8() % static_cast<unsigned>(n)); }
  bool flag() { return (u8() & 1u) != 0; }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

// Most houses are drawn to the centimetre, as users draw them; some keep the bytes' full
// resolution (0.1 mm steps), where corners come close to collinear.
geometry::Vec2 snap(geometry::Vec2 p, bool centimetres) {
  if (!centimetres) return p;
  return {std::round(p.x * 100.0) / 100.0, std::round(p.y * 100.0) / 100.0};
}

// One room shaped like a star around (5, 5): its corners at increasing bearings, so it is
// simple unless two bearings lie half a turn apart; reflex corners wherever radii alternate.
geometry::Room star_room(Bytes& in, bool centimetres) {
  geometry::Room room;
  room.id = "s";
  const int n = 3 + in.pick(7);
  std::vector<double> steps(static_cast<std::size_t>(n));
  double total = 0.0;
  for (double& w : steps) total += (w = 1.0 + in.u8());
  double bearing = in.range(0.0, 2.0 * kPi);
  for (double w : steps) {
    const double r = in.range(0.3, 5.0);
    room.polygon.push_back(snap({5.0 + r * std::cos(bearing), 5.0 + r * std::sin(bearing)}, centimetres));
    bearing += 2.0 * kPi * w / total;
  }
  return room;
}

// A W × H block cut into up to three rooms by walls across it, a door in each wall.
void split_rooms(Bytes& in, bool centimetres, geometry::FloorPlan& plan) {
  const double w = in.range(1.0, 9.0), h = in.range(1.0, 7.0);
  const int rooms = 1 + in.pick(3);
  std::vector<double> cuts{0.0, w};
  for (int i = 1; i < rooms; ++i) cuts.push_back(snap({in.range(0.05, w - 0.05), 0.0}, centimetres).x);
  std::sort(cuts.begin(), cuts.end());
  const double top = snap({0.0, h}, centimetres).y, right = snap({w, 0.0}, centimetres).x;
  cuts.back() = right;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    geometry::Room room;
    room.id = "r" + std::to_string(i);
    room.polygon = {{cuts[i], 0.0}, {cuts[i + 1], 0.0}, {cuts[i + 1], top}, {cuts[i], top}};
    plan.rooms.push_back(room);
    if (i == 0) continue;
    geometry::Opening door;
    door.id = "d" + std::to_string(i);
    door.rooms = {"r" + std::to_string(i - 1), room.id};
    const double a = in.range(0.0, top), b = in.range(0.0, top);
    door.segment = {snap({cuts[i], std::min(a, b)}, centimetres), snap({cuts[i], std::max(a, b)}, centimetres)};
    door.closed = in.pick(4) == 0;
    if (in.pick(4) == 0) door.wall_thickness_m = in.range(0.0, 0.4);
    plan.openings.push_back(door);
  }
}

geometry::Vec2 centroid(const geometry::Ring& ring) {
  geometry::Vec2 c{0.0, 0.0};
  for (const auto& v : ring)
    c = {c.x + v.x / static_cast<double>(ring.size()), c.y + v.y / static_cast<double>(ring.size())};
  return c;
}

}  // namespace

DrawnHouse house_from_bytes(std::string_view bytes) {
  Bytes in(bytes);
  DrawnHouse out;
  geometry::FloorPlan& plan = out.floorplan;
  plan.name = "fuzzed";
  const bool centimetres = in.pick(4) != 0;
  if (in.flag()) {
    plan.rooms.push_back(star_room(in, centimetres));
  } else {
    split_rooms(in, centimetres, plan);
  }
  // Furniture: a rotated box between a room's middle and one of its corners (inside a convex
  // room, mostly inside a star), tall, low or hanging.
  for (int k = in.pick(4); k > 0; --k) {
    auto& room = plan.rooms[static_cast<std::size_t>(in.pick(static_cast<int>(plan.rooms.size())))];
    const geometry::Vec2 c = centroid(room.polygon);
    const geometry::Vec2 corner =
        room.polygon[static_cast<std::size_t>(in.pick(static_cast<int>(room.polygon.size())))];
    const double t = in.range(0.0, 0.9);
    const geometry::Vec2 at{c.x + t * (corner.x - c.x), c.y + t * (corner.y - c.y)};
    const double hx = in.range(0.02, 0.6), hy = in.range(0.02, 0.6), turn = in.range(0.0, kPi);
    geometry::Obstacle o;
    o.name = "o" + std::to_string(room.obstacles.size());
    for (auto [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double dx = sx * hx, dy = sy * hy;
      o.polygon.push_back(
          snap({at.x + dx * std::cos(turn) - dy * std::sin(turn), at.y + dx * std::sin(turn) + dy * std::cos(turn)},
               centimetres));
    }
    o.height_m = in.range(0.1, 3.0);
    if (in.pick(3) == 0) o.base_m = in.range(0.0, o.height_m - 0.05);
    room.obstacles.push_back(o);
  }
  auto& system = plan.system;
  system.robot_radius_m = in.range(0.05, 0.4);
  if (in.flag()) {
    system.hearing_model = geometry::HearingModel::beam;
    system.beam_floor_db = in.range(-40.0, -6.0);
    if (in.flag()) system.beam_piston_radius_m = in.range(0.003, 0.012);
    if (in.flag()) system.humidity_pct = in.range(0.0, 100.0);
  }
  // Beacons on a room's wall, facing into the room, mostly square to the wall, at most a quarter
  // turn off.
  for (int k = 1 + in.pick(5); k > 0; --k) {
    const auto& room = plan.rooms[static_cast<std::size_t>(in.pick(static_cast<int>(plan.rooms.size())))];
    const std::size_t n = room.polygon.size();
    const std::size_t e = static_cast<std::size_t>(in.pick(static_cast<int>(n)));
    const geometry::Vec2 a = room.polygon[e], b = room.polygon[(e + 1) % n];
    const double t = in.range(0.0, 1.0);
    geometry::Beacon beacon;
    beacon.id = "B" + std::to_string(out.beacons.size() + 1);
    beacon.room = room.id;
    beacon.x = a.x + t * (b.x - a.x);
    beacon.y = a.y + t * (b.y - a.y);
    // Counter-clockwise rooms have their inside to the left of each edge.
    const double inward = std::atan2(b.y - a.y, b.x - a.x) * 180.0 / kPi + 90.0;
    beacon.yaw_deg = std::round((inward + (in.pick(4) == 0 ? in.range(-45.0, 45.0) : 0.0)) * 100.0) / 100.0;
    if (in.pick(4) == 0) beacon.range_m = in.range(1.0, 12.0);
    out.beacons.push_back(beacon);
  }
  return out;
}

}  // namespace sappo::fuzz
