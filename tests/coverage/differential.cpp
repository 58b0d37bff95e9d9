#include "differential.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sappo/coverage/coverage.hpp"

namespace sappo::test {
namespace {

using geometry::FloorPlan;
using geometry::Segment;
using geometry::Vec2;
using Ring = std::vector<Vec2>;

// Plane helpers written here again, so that the reference shares no code with the engine
// beyond Scene::hears.
double seg_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = geometry::dot(d, d);
  const double t = len2 > 0 ? std::clamp(geometry::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return geometry::norm(p - (a + t * d));
}

bool inside(const Ring& ring, Vec2 p) {  // even-odd; samples never sit on an edge
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double ring_distance(const Ring& ring, Vec2 p) {
  double best = 1e300;
  for (std::size_t i = 0; i < ring.size(); ++i)
    best = std::min(best, seg_distance(p, ring[i], ring[(i + 1) % ring.size()]));
  return best;
}

// SPEC §3's walls of a room: its boundary except where an open opening's passage meets it (the
// segment on the first room, the segment moved through the wall on the second), plus the two
// sides of the passage through a thick wall.
std::vector<Segment> walls_of(const FloorPlan& plan, std::size_t index) {
  const auto& room = plan.rooms[index];
  std::vector<Segment> cuts, walls;
  for (const auto& o : plan.openings) {
    if (o.closed || (o.rooms[0] != room.id && o.rooms[1] != room.id)) continue;
    Segment far = o.segment;
    if (o.wall_thickness_m > 0) {
      const auto& first = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[0]))].polygon;
      const Vec2 d = o.segment.b - o.segment.a;
      Vec2 n = (1.0 / geometry::norm(d)) * Vec2{d.y, -d.x};
      const Vec2 mid = 0.5 * (o.segment.a + o.segment.b);
      if (inside(first, mid + 1e-3 * n)) n = -1.0 * n;
      far = {o.segment.a + o.wall_thickness_m * n, o.segment.b + o.wall_thickness_m * n};
      walls.push_back({o.segment.a, far.a});
      walls.push_back({o.segment.b, far.b});
    }
    cuts.push_back(o.rooms[0] == room.id ? o.segment : far);
  }
  const Ring& r = room.polygon;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], b = r[(i + 1) % r.size()];
    const double len = geometry::distance(a, b);
    const Vec2 u = (1.0 / len) * (b - a);
    std::vector<std::pair<double, double>> gone;
    for (const auto& c : cuts) {
      if (seg_distance(c.a, a, b) > 0.01 || seg_distance(c.b, a, b) > 0.01) continue;
      double t0 = geometry::dot(c.a - a, u), t1 = geometry::dot(c.b - a, u);
      if (t0 > t1) std::swap(t0, t1);
      gone.push_back({std::max(t0, 0.0), std::min(t1, len)});
    }
    std::sort(gone.begin(), gone.end());
    double from = 0.0;
    for (const auto& [t0, t1] : gone) {
      if (t0 > from) walls.push_back({a + from * u, a + t0 * u});
      from = std::max(from, t1);
    }
    if (from < len) walls.push_back({a + from * u, b});
  }
  return walls;
}

struct Reference {
  const FloorPlan& plan;
  std::vector<std::vector<Segment>> walls;

  explicit Reference(const FloorPlan& p) : plan(p) {
    for (std::size_t r = 0; r < p.rooms.size(); ++r) walls.push_back(walls_of(p, r));
  }

  bool navigable_in(std::size_t r, Vec2 p) const {
    const auto& room = plan.rooms[r];
    if (!inside(room.polygon, p)) return false;
    const double radius = plan.system.robot_radius_m;
    for (const auto& w : walls[r]) {
      if (seg_distance(p, w.a, w.b) < radius) return false;
    }
    for (const auto& o : room.obstacles) {
      // Above the robot's emitter ring (a wall cabinet) it is not in the robot's way.
      if (o.base_m >= plan.system.emitter_height_m) continue;
      if (inside(o.polygon, p) || ring_distance(o.polygon, p) < radius) return false;
    }
    return true;
  }
  bool navigable(Vec2 p) const {
    for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
      if (navigable_in(r, p)) return true;
    }
    return false;
  }
};

double hdop_of(Vec2 p, const std::vector<const geometry::Beacon*>& heard, double ze) {
  double a = 0, b = 0, c = 0;
  for (const auto* bc : heard) {
    const double dx = p.x - bc->x, dy = p.y - bc->y, dz = bc->z - ze;
    const double s2 = dx * dx + dy * dy + dz * dz;
    a += dx * dx / s2;
    b += dx * dy / s2;
    c += dy * dy / s2;
  }
  const double det = a * c - b * b;
  return det > 1e-12 * (a + c) * (a + c) ? std::sqrt((a + c) / det) : INFINITY;
}

double region_edge_distance(const geometry::Region& region, Vec2 p) {
  double best = 1e300;
  for (const auto& path : region.paths()) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      best = std::min(
          best, seg_distance(p, geometry::from_fixed(path[i]), geometry::from_fixed(path[(i + 1) % path.size()])));
    }
  }
  return best;
}

// Whether the definition gives the same verdict a band's width around p: when it does not, p
// lies within the band of the definition's own edge (a sliver a beam grazing a doorway's jamb
// sees through, 30 µm wide, is one), and either verdict of the exact region is fair.
bool steady(const coverage::Scene& engine, const geometry::Beacon& beacon, Vec2 p, bool verdict, double band) {
  for (const Vec2 d : {Vec2{band, 0}, Vec2{-band, 0}, Vec2{0, band}, Vec2{0, -band}}) {
    if (engine.hears(beacon, p + d) != verdict) return false;
  }
  return true;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << std::fixed << v;
  return os.str();
}

}  // namespace

DifferentialResult compare_with_definition(const GeneratedScene& scene, const DifferentialOptions& options) {
  DifferentialResult result;
  const FloorPlan& plan = scene.plan;
  const auto& beacons = scene.loaded_beacons;
  const coverage::Scene engine(plan);
  const auto exact = coverage::exact_coverage(engine, beacons);
  const auto report =
      coverage::summarize(engine, exact, coverage::coverage_grid(engine, beacons, exact.beacon_regions, 0.02), beacons);
  const Reference ref(plan);
  const double ze = plan.system.emitter_height_m, cell = options.cell_m;
  Draw jitter(scene.seed ^ 0xD1B54A32D192ED03ull);
  std::vector<const geometry::Beacon*> heard;

  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const auto& room = plan.rooms[r];
    RoomComparison cmp;
    cmp.room = room.id;
    long nav = 0, levels[3] = {0, 0, 0}, localizable = 0;
    geometry::Box box = geometry::Box::none();
    for (const Vec2 v : room.polygon) box.extend(v);
    for (double y = box.min.y; y < box.max.y; y += cell) {
      for (double x = box.min.x; x < box.max.x; x += cell) {
        const Vec2 p{x + jitter.uniform(0.0, cell), y + jitter.uniform(0.0, cell)};
        if (!inside(room.polygon, p)) continue;
        const bool is_nav = ref.navigable_in(r, p);
        ++result.samples;
        if (is_nav != engine.navigable(r).contains(p) &&
            region_edge_distance(engine.navigable(r), p) > options.boundary_band_m) {
          ++result.region_mismatches;
          if (result.problems.size() < 8) {
            result.problems.push_back("room " + room.id + ": navigable region says " + (is_nav ? "no" : "yes") +
                                      " at (" + fmt(p.x) + ", " + fmt(p.y) + "), the definition " +
                                      (is_nav ? "yes" : "no"));
          }
        }
        if (!is_nav) continue;
        ++nav;
        heard.clear();
        for (std::size_t b = 0; b < beacons.size(); ++b) {
          const bool direct = engine.hears(beacons[b], p);
          if (direct) heard.push_back(&beacons[b]);
          const auto& region = exact.beacon_regions[b];
          if (direct != region.contains(p) && region_edge_distance(region, p) > options.boundary_band_m &&
              steady(engine, beacons[b], p, direct, options.boundary_band_m)) {
            ++result.region_mismatches;
            if (result.problems.size() < 8) {
              result.problems.push_back(beacons[b].id + "'s exact region says " + (direct ? "deaf" : "heard") +
                                        " at (" + fmt(p.x) + ", " + fmt(p.y) + "), ray casting " +
                                        (direct ? "heard" : "deaf"));
            }
          }
        }
        const int k = static_cast<int>(heard.size());
        for (int l = 0; l < 3; ++l) levels[l] += k >= l + 1;
        if (k < 2) continue;
        const double hdop = hdop_of(p, heard, ze);
        // Ambiguous: the hearing beacons on one line, the mirror image of p across it
        // navigable somewhere in the house and heard by all of them.
        bool ambiguous = false;
        const Vec2 a = heard[0]->position(),
                   u = (1.0 / geometry::distance(a, heard[1]->position())) * (heard[1]->position() - a);
        bool collinear = true;
        for (const auto* bc : heard) collinear = collinear && std::abs(geometry::cross(u, bc->position() - a)) <= 1e-6;
        if (collinear) {
          const Vec2 rel = p - a;
          const Vec2 mirror = a + (2.0 * geometry::dot(rel, u)) * u - rel;
          if (geometry::distance(mirror, p) > 1e-9 && ref.navigable(mirror)) {
            ambiguous = true;
            for (const auto* bc : heard) ambiguous = ambiguous && engine.hears(*bc, mirror);
          }
        }
        localizable += !ambiguous && hdop <= plan.system.hdop_max;
      }
    }
    const double per = cell * cell;
    cmp.navigable_exact = engine.navigable(r).area();
    cmp.navigable_reference = static_cast<double>(nav) * per;
    for (int l = 0; l < 3; ++l) {
      cmp.covered_exact[l] = exact.room_levels[r][static_cast<std::size_t>(l)].area();
      cmp.covered_reference[l] = static_cast<double>(levels[l]) * per;
    }
    cmp.share_grid = report.rooms[r].localizable_fraction;
    cmp.share_reference = nav ? static_cast<double>(localizable) / static_cast<double>(nav) : 0.0;

    auto check_area = [&](const std::string& what, double e, double f) {
      const double bar = std::max(options.area_relative * e, options.area_absolute_m2);
      if (std::abs(e - f) > bar) {
        result.problems.push_back("room " + room.id + ": " + what + " exact " + fmt(e) + " m², point by point " +
                                  fmt(f) + " m² (allowed ±" + fmt(bar) + ")");
      }
    };
    check_area("navigable", cmp.navigable_exact, cmp.navigable_reference);
    for (int l = 0; l < 3; ++l)
      check_area("covered-" + std::to_string(l + 1), cmp.covered_exact[l], cmp.covered_reference[l]);
    if (cmp.navigable_exact >= options.min_share_area_m2 &&
        std::abs(cmp.share_grid - cmp.share_reference) > options.share_tolerance) {
      result.problems.push_back("room " + room.id + ": localizable share on the grid " + fmt(cmp.share_grid) +
                                ", point by point " + fmt(cmp.share_reference));
    }
    result.rooms.push_back(cmp);
  }
  return result;
}

}  // namespace sappo::test
