#include "scene_generator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sappo/geometry/io.hpp"
#include "sappo/geometry/region.hpp"

namespace sappo::test {

std::uint64_t Draw::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Draw::uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }

int Draw::integer(int lo, int hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo + 1);
  return lo + static_cast<int>(next() % span);
}

namespace {

using geometry::Vec2;
using Ring = std::vector<Vec2>;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

double bearing_deg(Vec2 v) {
  double a = std::atan2(v.y, v.x) * 180.0 / kPi;
  return a < 0 ? a + 360.0 : a;
}
Vec2 unit_at_deg(double deg) { return {std::cos(deg * kPi / 180.0), std::sin(deg * kPi / 180.0)}; }
Vec2 unit(Vec2 v) { return (1.0 / geometry::norm(v)) * v; }
Vec2 left_normal(Vec2 v) { return {-v.y, v.x}; }

double ring_signed_area(const Ring& r) {
  double a = 0.0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) a += geometry::cross(r[i], r[(i + 1) % n]);
  return a / 2.0;
}

struct BeaconDraft {
  std::string room;
  Vec2 p;
  double yaw = 0.0;
  double arc = 90.0;
  std::optional<std::size_t> edge;  // the wall it hangs on (index of the edge from vertex i)
  json extra = json::object();      // z, tilt_deg, cone_deg, range_m when not the defaults
};

struct RoomDraft {
  RoomDraft(std::string room_id, Ring ring) : id(std::move(room_id)), polygon(std::move(ring)) {}
  std::string id;
  Ring polygon;  // counter-clockwise in the drawing frame
  json obstacles = json::array();
  std::vector<Ring> obstacle_rings;
};

struct Draft {
  std::string layout;
  std::vector<RoomDraft> rooms;
  json openings = json::array();
  std::vector<std::pair<Vec2, Vec2>> opening_spans;  // where no beacon may hang (both sides)
  std::vector<BeaconDraft> beacons;
  json system = json::object();
};

Ring rectangle(Vec2 origin, double w, double h) {
  return {origin, origin + Vec2{w, 0}, origin + Vec2{w, h}, origin + Vec2{0, h}};
}

void draw_rooms(Draw& d, Draft& draft) {
  const double which = d.uniform(0.0, 1.0);
  if (which < 0.25) {
    draft.layout = "rect";
    draft.rooms.push_back({"r0", rectangle({0, 0}, d.uniform(2.0, 12.0), d.uniform(2.0, 8.0))});
  } else if (which < 0.35) {
    draft.layout = "corridor";
    draft.rooms.push_back({"r0", rectangle({0, 0}, d.uniform(6.0, 14.0), d.uniform(1.0, 2.0))});
  } else if (which < 0.6) {
    draft.layout = "L";
    const double w = d.uniform(3.0, 12.0), h = d.uniform(3.0, 9.0);
    const double wn = d.uniform(0.3, 0.7) * w, hn = d.uniform(0.3, 0.7) * h;
    Ring ring{{0, 0}, {w, 0}, {w, h - hn}, {w - wn, h - hn}, {w - wn, h}, {0, h}};
    const bool fx = d.chance(0.5), fy = d.chance(0.5);
    for (auto& v : ring) v = {fx ? w - v.x : v.x, fy ? h - v.y : v.y};
    if (ring_signed_area(ring) < 0) std::reverse(ring.begin(), ring.end());
    draft.rooms.push_back({"r0", ring});
  } else {
    // Two or three rooms in a row, touching or behind a thick wall, each pair with a doorway
    // (open or closed) or none, sharing at least 1.3 m of wall.
    draft.layout = "row";
    const int n = d.integer(2, 3);
    double w = d.uniform(2.5, 7.0), h = d.uniform(2.5, 6.0), y0 = 0.0;
    draft.rooms.push_back({"r0", rectangle({0, 0}, w, h)});
    double x = w;
    for (int i = 1; i < n; ++i) {
      const double t = d.chance(0.5) ? 0.0 : d.uniform(0.08, 0.3);
      const double w2 = d.uniform(2.5, 7.0), h2 = d.uniform(2.5, 6.0);
      const double y2 = d.uniform(y0 - (h2 - 1.3), y0 + h - 1.3);
      const double lo = std::max(y0, y2) + 0.1, hi = std::min(y0 + h, y2 + h2) - 0.1;
      const double dw = std::min(d.uniform(0.7, 1.2), hi - lo);
      const double kind = d.uniform(0.0, 1.0);
      if (kind < 0.8 && dw > 0.3) {
        const double a = d.uniform(lo, hi - dw);
        draft.openings.push_back({{"id", "d" + std::to_string(i)},
                                  {"rooms", {"r" + std::to_string(i - 1), "r" + std::to_string(i)}},
                                  {"segment", {{x, a}, {x, a + dw}}},
                                  {"wall_thickness_m", t},
                                  {"closed", kind >= 0.55}});
        draft.opening_spans.push_back({{x, a}, {x, a + dw}});
        draft.opening_spans.push_back({{x + t, a}, {x + t, a + dw}});
      }
      x += t;
      draft.rooms.push_back({"r" + std::to_string(i), rectangle({x, y2}, w2, h2)});
      x += w2;
      y0 = y2;
      h = h2;
    }
  }
}

double distance_to_spans(const Draft& draft, Vec2 p) {
  double best = 1e300;
  for (const auto& [a, b] : draft.opening_spans) best = std::min(best, geometry::distance_to_segment(p, {a, b}));
  return best;
}

// A beacon's optional fields, now and then away from the defaults.
json beacon_extras(Draw& d) {
  json e = json::object();
  if (d.chance(0.2)) e["z"] = d.uniform(0.4, 2.5);
  if (d.chance(0.25)) e["tilt_deg"] = d.uniform(-10.0, 30.0);
  if (d.chance(0.2)) e["cone_deg"] = d.pick(std::vector<double>{15.0, 20.0, 45.0, 60.0});
  if (d.chance(0.15)) e["range_m"] = d.pick(std::vector<double>{4.0, 6.0, 12.0});
  return e;
}

// Where a beacon may face from a point of a wall whose edge runs at bearing lo, the room on its
// left: the arc within [lo, lo + width].
double legal_yaw(Draw& d, double lo, double width, double arc) {
  const double room = width - arc;
  double t = d.uniform(0.0, 1.0);
  if (d.chance(0.2)) t = d.chance(0.5) ? 0.0 : 1.0;  // right at a limit
  return std::fmod(lo + arc / 2.0 + t * room + 720.0, 360.0);
}

bool draw_beacon(Draw& d, Draft& draft, BeaconDraft& b) {
  const RoomDraft& room = draft.rooms[static_cast<std::size_t>(d.integer(0, static_cast<int>(draft.rooms.size()) - 1))];
  const Ring& r = room.polygon;
  const std::size_t n = r.size();
  b.room = room.id;
  b.extra = beacon_extras(d);
  const double kind = d.uniform(0.0, 1.0);
  if (kind < 0.55) {
    std::vector<double> lengths;
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) total += geometry::distance(r[i], r[(i + 1) % n]);
    double at = d.uniform(0.0, total);
    std::size_t e = 0;
    for (; e + 1 < n; ++e) {
      const double len = geometry::distance(r[e], r[(e + 1) % n]);
      if (at < len) break;
      at -= len;
    }
    const Vec2 a = r[e], c = r[(e + 1) % n];
    const double len = geometry::distance(a, c);
    at = std::clamp(at, 0.03, len - 0.03);
    b.p = a + at * unit(c - a);
    // A beacon counts as on its wall within 1 cm (SPEC §5): hang some a few millimetres off it,
    // in front or behind, as a user's rounded coordinates put them.
    if (d.chance(0.4)) b.p = b.p + d.uniform(-0.009, 0.009) * left_normal(unit(c - a));
    b.edge = e;
    b.arc = d.chance(0.8) ? 90.0 : 180.0;
    b.yaw = legal_yaw(d, bearing_deg(c - a), 180.0, b.arc);
  } else if (kind < 0.85) {
    const std::size_t i = static_cast<std::size_t>(d.integer(0, static_cast<int>(n) - 1));
    const double lo = bearing_deg(r[(i + 1) % n] - r[i]);
    double width = bearing_deg(r[(i + n - 1) % n] - r[i]) - lo;
    if (width <= 0) width += 360.0;
    std::vector<double> arcs;
    for (double arc : {90.0, 180.0}) {
      if (arc <= width + 1e-9) arcs.push_back(arc);
    }
    if (arcs.empty()) return false;
    b.p = r[i];
    if (d.chance(0.4)) b.p = b.p + Vec2{d.uniform(-0.006, 0.006), d.uniform(-0.006, 0.006)};
    b.edge = i;
    b.arc = d.pick(arcs);
    b.yaw = legal_yaw(d, lo, width, b.arc);
  } else {
    const geometry::Box box = geometry::bounds_of(r);
    for (int tries = 0;; ++tries) {
      if (tries > 50) return false;
      b.p = {d.uniform(box.min.x, box.max.x), d.uniform(box.min.y, box.max.y)};
      if (geometry::point_in_ring(r, b.p) && geometry::distance_to_ring_boundary(r, b.p) > 0.3) break;
    }
    b.arc = d.pick(std::vector<double>{90.0, 180.0, 360.0, 360.0, 22.5 * d.integer(1, 15)});
    b.yaw = d.uniform(0.0, 360.0);
  }
  return distance_to_spans(draft, b.p) > 0.03;
}

bool inside_room(const Ring& room, const Ring& footprint) {
  using geometry::Region;
  return difference(Region::from_ring(footprint), Region::from_ring(room)).area() < 1e-8;
}

double draw_height(Draw& d) {
  const double which = d.uniform(0.0, 1.0);
  if (which < 0.5) return d.uniform(0.3, 3.0);
  return d.pick(std::vector<double>{1.45, 1.70, 0.5, 1.0, 1.5, 1.6, 2.1, 3.0});
}

// A w × h rectangle with one side on the segment from `a` along unit u, extending along v.
Ring box_on(Vec2 a, Vec2 u, Vec2 v, double w, double h) { return {a, a + w * u, a + w * u + h * v, a + h * v}; }

std::optional<Ring> draw_obstacle(Draw& d, const Draft& draft, const RoomDraft& room) {
  const Ring& r = room.polygon;
  const std::size_t n = r.size();
  std::vector<const BeaconDraft*> mine;
  for (const auto& b : draft.beacons) {
    if (b.room == room.id) mine.push_back(&b);
  }
  double kind = d.uniform(0.0, 1.0);
  if (kind >= 0.5 && kind < 0.75 && mine.empty()) kind = 0.3;
  if (kind >= 0.75 && room.obstacle_rings.empty()) kind = 0.1;
  const double w = d.uniform(0.2, 2.0), h = d.uniform(0.2, 1.2);
  if (kind < 0.25) {  // anywhere
    const geometry::Box box = geometry::bounds_of(r);
    const Vec2 c{d.uniform(box.min.x, box.max.x), d.uniform(box.min.y, box.max.y)};
    const Vec2 u = d.chance(0.5) ? Vec2{1, 0} : unit_at_deg(d.uniform(0.0, 180.0));
    return box_on(c - 0.5 * w * u - 0.5 * h * left_normal(u), u, left_normal(u), w, h);
  }
  if (kind < 0.5) {  // flush against a wall
    const std::size_t e = static_cast<std::size_t>(d.integer(0, static_cast<int>(n) - 1));
    const Vec2 a = r[e], c = r[(e + 1) % n];
    const double len = geometry::distance(a, c);
    if (len < w + 0.01) return std::nullopt;
    const Vec2 u = unit(c - a);
    return box_on(a + d.uniform(0.0, len - w) * u, u, left_normal(u), w, h);
  }
  if (kind < 0.75) {  // at a beacon: beside it on its wall, or in front of it, in its blind zone
    const BeaconDraft& b = *d.pick(mine);
    if (b.edge && d.chance(0.5)) {
      const std::size_t e = *b.edge;
      Vec2 u = unit(r[(e + 1) % n] - r[e]);
      const Vec2 v = left_normal(u);
      if (d.chance(0.5)) u = -1.0 * u;
      const double gap = d.pick(std::vector<double>{0.0, 0.005, 0.02, 0.1, 0.4});
      const double ww = d.uniform(0.3, 1.5);
      Ring f = box_on(b.p + gap * u, u, v, ww, d.uniform(0.2, 0.6));
      if (ring_signed_area(f) < 0) std::reverse(f.begin(), f.end());
      return f;
    }
    const double off = b.arc >= 360.0 ? d.uniform(0.0, 360.0) : d.uniform(-b.arc / 2.0, b.arc / 2.0);
    const Vec2 c = b.p + d.uniform(0.15, 0.9) * unit_at_deg(b.yaw + off);
    const double s = d.uniform(0.1, 0.6), t = d.uniform(0.1, 0.6);
    const Vec2 u = unit_at_deg(d.uniform(0.0, 180.0));
    return box_on(c - 0.5 * s * u - 0.5 * t * left_normal(u), u, left_normal(u), s, t);
  }
  // Touching another obstacle along part of one of its edges, outside it.
  const Ring& other =
      room.obstacle_rings[static_cast<std::size_t>(d.integer(0, static_cast<int>(room.obstacle_rings.size()) - 1))];
  const std::size_t e = static_cast<std::size_t>(d.integer(0, static_cast<int>(other.size()) - 1));
  const Vec2 a = other[e], c = other[(e + 1) % other.size()];
  const double len = geometry::distance(a, c);
  const Vec2 u = unit(c - a);
  const double ww = std::min(w, len);
  // The obstacle's ring is counter-clockwise: its outside is on the right of each edge.
  return box_on(a + d.uniform(0.0, len - ww) * u, u, -1.0 * left_normal(u), ww, h);
}

void draw_obstacles(Draw& d, Draft& draft) {
  for (auto& room : draft.rooms) {
    const int count = d.pick(std::vector<int>{0, 1, 1, 2, 2, 3, 4, 5});
    for (int k = 0, tries = 0; k < count && tries < 40; ++tries) {
      auto f = draw_obstacle(d, draft, room);
      if (!f) continue;
      if (ring_signed_area(*f) < 0) std::reverse(f->begin(), f->end());
      if (!inside_room(room.polygon, *f)) continue;
      const double height = draw_height(d);
      bool holds_beacon = false;
      for (const auto& b : draft.beacons) {
        const double z = b.extra.contains("z") ? b.extra["z"].get<double>() : 1.70;
        holds_beacon = holds_beacon || (b.room == room.id && height >= z && geometry::point_in_ring(*f, b.p) &&
                                        geometry::distance_to_ring_boundary(*f, b.p) > 0.011);
      }
      if (holds_beacon) continue;
      json poly = json::array();
      for (const Vec2 v : *f) poly.push_back({v.x, v.y});
      json obstacle = {{"name", "o" + std::to_string(k)}, {"polygon", poly}, {"height_m", height}};
      // Now and then hanging: a wall cabinet, a shelf, a pendant lamp.
      if (d.chance(0.15)) obstacle["base_m"] = d.uniform(0.2, 0.9) * height;
      room.obstacles.push_back(obstacle);
      room.obstacle_rings.push_back(*f);
      ++k;
    }
  }
}

// A rigid motion of the whole drawing, optionally mirrored: the engine must not care.
struct Motion {
  double angle = 0.0;
  bool mirror = false;
  Vec2 shift;
  Vec2 apply(Vec2 p) const {
    if (mirror) p.x = -p.x;
    const double c = std::cos(angle * kPi / 180.0), s = std::sin(angle * kPi / 180.0);
    return {c * p.x - s * p.y + shift.x, s * p.x + c * p.y + shift.y};
  }
  double yaw(double deg) const { return std::fmod((mirror ? 180.0 - deg : deg) + angle + 720.0, 360.0); }
};

json point_json(const Motion& m, Vec2 p) {
  const Vec2 q = m.apply(p);
  return {q.x, q.y};
}

void emit(const Draft& draft, const Motion& m, GeneratedScene& out) {
  json rooms = json::array();
  for (const auto& room : draft.rooms) {
    json poly = json::array();
    for (const Vec2 v : room.polygon) poly.push_back(point_json(m, v));
    json obstacles = room.obstacles;
    for (auto& o : obstacles) {
      for (auto& v : o["polygon"]) v = point_json(m, {v[0].get<double>(), v[1].get<double>()});
    }
    rooms.push_back({{"id", room.id}, {"name", room.id}, {"polygon", poly}, {"obstacles", obstacles}});
  }
  json openings = draft.openings;
  for (auto& o : openings) {
    for (auto& v : o["segment"]) v = point_json(m, {v[0].get<double>(), v[1].get<double>()});
  }
  out.floorplan = {{"format", "sappo-floorplan"},
                   {"version", 1},
                   {"name", "generated " + std::to_string(out.seed)},
                   {"rooms", rooms},
                   {"openings", openings},
                   {"system", draft.system}};
  out.beacons = json::array();
  int id = 1;
  for (const auto& b : draft.beacons) {
    const Vec2 p = m.apply(b.p);
    json j = {{"id", "B" + std::to_string(id++)}, {"room", b.room},  {"x", p.x}, {"y", p.y},
              {"yaw_deg", m.yaw(b.yaw)},          {"arc_deg", b.arc}};
    for (const auto& [k, v] : b.extra.items()) j[k] = v;
    out.beacons.push_back(j);
  }
}

bool load(GeneratedScene& scene) {
  auto plan = geometry::parse_floorplan(scene.floorplan.dump(), "generated.json");
  if (!plan.ok()) return false;
  json doc = {{"format", "sappo-beacons"}, {"version", 1}, {"beacons", scene.beacons}};
  auto beacons = geometry::parse_beacons(doc.dump(), "generated.beacons.json", *plan.value);
  if (!beacons.ok()) return false;
  scene.plan = *plan.value;
  scene.loaded_beacons = *beacons.value;
  return true;
}

}  // namespace

GeneratedScene generate_scene(std::uint64_t seed) {
  GeneratedScene scene;
  scene.seed = seed;
  for (int attempt = 0; attempt < 100; ++attempt) {
    Draw d(seed * 1000003u + static_cast<std::uint64_t>(attempt));
    Draft draft;
    draw_rooms(d, draft);
    if (d.chance(0.5)) draft.system["robot_radius_m"] = d.pick(std::vector<double>{0.0, 0.1, 0.35});
    if (d.chance(0.2)) draft.system["emitter_height_m"] = d.uniform(0.5, 2.0);
    const int beacons = d.pick(std::vector<int>{1, 2, 2, 2, 3, 3, 3, 4, 4, 5});
    for (int k = 0, tries = 0; k < beacons && tries < 50; ++tries) {
      BeaconDraft b;
      if (!draw_beacon(d, draft, b)) continue;
      draft.beacons.push_back(b);
      ++k;
    }
    draw_obstacles(d, draft);
    Motion m;
    if (d.chance(0.6)) {
      m.angle = d.pick(std::vector<double>{90.0, 180.0, 270.0, d.uniform(0.0, 360.0)});
      m.mirror = d.chance(0.3);
      m.shift = {d.uniform(-30.0, 30.0), d.uniform(-30.0, 30.0)};
    }
    scene.layout = draft.layout;
    emit(draft, m, scene);
    scene.attempts = attempt;
    if (load(scene)) return scene;
  }
  throw std::runtime_error("scene " + std::to_string(seed) + ": no drawing the loaders accept in 100 attempts");
}

GeneratedScene scene_from_json(const nlohmann::json& record) {
  GeneratedScene scene;
  scene.seed = record.value("seed", std::uint64_t{0});
  scene.layout = record.value("layout", std::string("record"));
  scene.floorplan = record.at("floorplan");
  scene.beacons = record.at("beacons");
  if (!load(scene)) throw std::runtime_error("regression scene " + std::to_string(scene.seed) + " no longer loads");
  return scene;
}

nlohmann::json scene_to_json(const GeneratedScene& scene) {
  return {{"seed", scene.seed}, {"layout", scene.layout}, {"floorplan", scene.floorplan}, {"beacons", scene.beacons}};
}

}  // namespace sappo::test
