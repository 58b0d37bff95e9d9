// The navigable floor (geometry::navigable_region, SPEC §3: the robot's centre at least
// robot_radius_m from every wall and from every obstacle in its way) against the construction
// it replaced, built here from the definition: the room less a rounded strip of that radius
// around each wall (geometry::room_walls: the boundary less its open openings, with the jambs
// of thick walls) and each obstacle grown by it. The new one shrinks the room and adds the
// openings' strips back; the two must cover the same floor on rooms a user draws (random
// scenes with doors, thick walls, closed doors, furniture) and on a room of many short walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_generator.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/walls.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

geometry::Region by_strips(const geometry::FloorPlan& plan, std::size_t index) {
  const auto& room = plan.rooms[index];
  const double r = plan.system.robot_radius_m;
  std::vector<geometry::Region> blocked;
  const auto walls = geometry::room_walls(plan, index);
  if (r > 0.0) blocked.push_back(geometry::Region::around_segments(walls, r));
  for (const auto& o : room.obstacles) {
    if (!o.in_the_robots_way(plan.system.emitter_height_m)) continue;
    const auto footprint = geometry::Region::from_ring(o.polygon);
    blocked.push_back(r > 0.0 ? footprint.offset(r) : footprint);
  }
  return geometry::difference(geometry::Region::from_ring(room.polygon), geometry::Region::union_all(blocked));
}

// Area where the two differ, against the tolerance of the arcs' chords (Clipper draws each
// arc within 10 µm: a strip of that width along the region's outline, twice).
void expect_same_floor(const geometry::FloorPlan& plan, const std::string& what) {
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    const auto fast = geometry::navigable_region(plan, i);
    const auto slow = by_strips(plan, i);
    const double apart = geometry::difference(fast, slow).area() + geometry::difference(slow, fast).area();
    double perimeter = 0.0;
    const auto& ring = plan.rooms[i].polygon;
    for (std::size_t k = 0; k < ring.size(); ++k) perimeter += geometry::distance(ring[k], ring[(k + 1) % ring.size()]);
    for (const auto& o : plan.rooms[i].obstacles) {
      for (std::size_t k = 0; k < o.polygon.size(); ++k)
        perimeter += geometry::distance(o.polygon[k], o.polygon[(k + 1) % o.polygon.size()]);
    }
    EXPECT_LE(apart, 2.0 * 1e-5 * perimeter + 1e-9)
        << what << ", room " << plan.rooms[i].id << ": " << apart << " m² apart";
    EXPECT_NEAR(fast.area(), slow.area(), 2.0 * 1e-5 * perimeter + 1e-9) << what << ", room " << plan.rooms[i].id;
  }
}

TEST(NavigableRegion, AgreesWithTheStripsAroundEachWallOnRandomScenes) {
  int with_openings = 0;
  for (std::uint64_t seed = 61000; seed < 61150; ++seed) {
    const auto scene = generate_scene(seed);
    with_openings += scene.plan.openings.empty() ? 0 : 1;
    expect_same_floor(scene.plan, "seed " + std::to_string(seed));
  }
  EXPECT_GT(with_openings, 50);  // the openings' strips are what the new construction adds back
}

TEST(NavigableRegion, AgreesOnTheExampleHouseAndAWavyRoomOfManyWalls) {
  expect_same_floor(example_house(), "example house");
  // A round room with a wavy wall: 1 500 walls 1.7 cm long, waves smaller than the robot.
  geometry::FloorPlan plan;
  geometry::Room room;
  room.id = "wavy";
  const int n = 1500;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n, r = 4.0 + 0.05 * std::sin(40.0 * a);
    room.polygon.push_back({5.0 + r * std::cos(a), 5.0 + r * std::sin(a)});
  }
  plan.rooms.push_back(room);
  expect_same_floor(plan, "wavy room");
  EXPECT_NEAR(geometry::navigable_region(plan, 0).area(), M_PI * 3.8 * 3.8, 0.5);
}

// house_walls by brute force: every vertex against every other and every wall, in index order
// (the first vertex within kWeld_m welds), as it was before the grid.
std::vector<geometry::Segment> house_walls_brute_force(const geometry::FloorPlan& plan) {
  using geometry::Vec2;
  std::vector<geometry::Segment> all;
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    const auto w = geometry::room_walls(plan, i);
    all.insert(all.end(), w.begin(), w.end());
  }
  std::vector<Vec2> vertices;
  auto vertex_of = [&](Vec2 p) {
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      if (geometry::distance(vertices[v], p) <= geometry::kWeld_m) return v;
    }
    vertices.push_back(p);
    return vertices.size() - 1;
  };
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  for (const auto& w : all) ends.emplace_back(vertex_of(w.a), vertex_of(w.b));
  for (const auto& [a, b] : ends) {
    if (a == b) continue;
    const geometry::Segment s{vertices[a], vertices[b]};
    const Vec2 d = s.b - s.a;
    std::vector<std::pair<double, std::size_t>> cuts{{0.0, a}, {1.0, b}};
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      if (v == a || v == b) continue;
      const double t = geometry::dot(vertices[v] - s.a, d) / geometry::dot(d, d);
      if (t > 0.0 && t < 1.0 && geometry::distance_to_segment(vertices[v], s) <= geometry::kWeld_m)
        cuts.emplace_back(t, v);
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k].second != cuts[k + 1].second) {
        pieces.emplace_back(std::min(cuts[k].second, cuts[k + 1].second), std::max(cuts[k].second, cuts[k + 1].second));
      }
    }
  }
  std::sort(pieces.begin(), pieces.end());
  pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
  std::vector<geometry::Segment> walls;
  for (const auto& [u, v] : pieces) walls.push_back({vertices[u], vertices[v]});
  return walls;
}

void expect_same_walls(const geometry::FloorPlan& plan, const std::string& what) {
  const auto fast = geometry::house_walls(plan), slow = house_walls_brute_force(plan);
  ASSERT_EQ(fast.size(), slow.size()) << what;
  for (std::size_t i = 0; i < fast.size(); ++i) {
    EXPECT_TRUE(fast[i].a == slow[i].a && fast[i].b == slow[i].b) << what << ", wall " << i;
  }
}

TEST(HouseWalls, TheGridWeldsAndSplitsAsTheBruteForceDoes) {
  for (std::uint64_t seed = 62000; seed < 62150; ++seed)
    expect_same_walls(generate_scene(seed).plan, "seed " + std::to_string(seed));
  expect_same_walls(example_house(), "example house");
  // Rooms whose copies of a shared wall lie a fraction of a millimetre apart, and vertices of
  // one room on the middle of another's wall: what the weld and the split exist for.
  geometry::FloorPlan plan = plan_from_text(R"({"format": "sappo-floorplan", "version": 1, "rooms": [
    {"id": "a", "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]]},
    {"id": "b", "polygon": [[4.0004, 0.5], [7, 0.5], [7, 2], [4.0004, 2]]},
    {"id": "c", "polygon": [[0, 3.0009], [2, 3.0009], [2, 5], [0, 5]]}]})");
  expect_same_walls(plan, "near walls");
  EXPECT_GT(geometry::house_walls(plan).size(), 12u);  // a's walls split where b and c meet them
}

}  // namespace
}  // namespace sappo::test
