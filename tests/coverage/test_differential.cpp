// The coverage engine against the definition of SPEC §3 point by point, on random scenes
// (scene_generator.hpp) and on the scenes that once failed (tests/data/differential_regressions.json).
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <map>

#include "differential.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

// CI draws seeds 1..kBlocks·kPerBlock; the long run (differential_run) draws others.
constexpr int kPerBlock = 50;
constexpr int kBlocks = 6;

void expect_agrees(const GeneratedScene& scene) {
  const DifferentialResult r = compare_with_definition(scene);
  EXPECT_GT(r.samples, 0) << "scene " << scene.seed << " has no samples";
  if (!r.ok()) {
    std::string why;
    for (const auto& p : r.problems) why += "\n  " + p;
    ADD_FAILURE() << "scene " << scene.seed << " (" << scene.layout << ") disagrees with the definition:" << why
                  << "\nas a regression record:\n"
                  << scene_to_json(scene).dump();
  }
}

class RandomScenes : public ::testing::TestWithParam<int> {};

TEST_P(RandomScenes, ExactAreasAndSharesAgreeWithTheDefinitionPointByPoint) {
  for (int k = 0; k < kPerBlock; ++k) {
    expect_agrees(generate_scene(static_cast<std::uint64_t>(GetParam() * kPerBlock + k + 1)));
  }
}
INSTANTIATE_TEST_SUITE_P(Blocks, RandomScenes, ::testing::Range(0, kBlocks));

// The same scenes heard by the beam link model (SPEC §14): its polar profiles against Scene::hears
// evaluating the margin at every sample. Fewer blocks: the profile's own accuracy is tested
// against an integration in test_beam; here what is tested is the plumbing under every
// layout, opening and obstacle (shadows culled by the beam's reach, several beacons, k-levels).
constexpr int kBeamBlocks = 2;
// Scene 24 has a beacon on a reflex corner of an L facing away from the upper arm, where the
// beam's floor hears 2.7 m behind it. Its region was once computed from the corner itself (all
// 270° round it), its rays from 0.1 mm towards the facing, which the wall ending there hides
// from the wedge behind the beacon; the region is now what the rays' origin sees
// (VisibilityIndex::from_corner), and the scene is tested with the others.

GeneratedScene beam_scene(std::uint64_t seed) {
  GeneratedScene scene = generate_scene(seed);
  scene.plan.system.hearing_model = geometry::HearingModel::beam;
  scene.floorplan["system"]["hearing_model"] = "beam";
  scene.layout += " (beam)";
  return scene;
}

class RandomScenesBeam : public ::testing::TestWithParam<int> {};

TEST_P(RandomScenesBeam, ExactAreasAndSharesAgreeWithTheBeamModelPointByPoint) {
  for (int k = 0; k < kPerBlock; ++k) {
    const auto seed = static_cast<std::uint64_t>(GetParam() * kPerBlock + k + 1);
    expect_agrees(beam_scene(seed));
  }
}

INSTANTIATE_TEST_SUITE_P(Blocks, RandomScenesBeam, ::testing::Range(0, kBeamBlocks));

class Regressions : public ::testing::TestWithParam<Record> {};

TEST_P(Regressions, AgreeWithTheDefinition) { expect_agrees(scene_from_json(GetParam().data)); }
INSTANTIATE_TEST_SUITE_P(Scenes, Regressions,
                         ::testing::ValuesIn(load_records("differential_regressions.json", "scenes")), record_name);

TEST(Generator, DrawsEveryKindOfScene) {
  // The differential test is only as good as what it draws: every layout, every arc, openings
  // of each kind, obstacles of many heights, beacons off the default height and tilt.
  std::map<std::string, int> layouts;
  int open = 0, closed = 0, thick = 0, obstacles = 0, tall = 0, low = 0, arcs360 = 0, arcs180 = 0, tilted = 0,
      moved_z = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const auto s = generate_scene(seed);
    ++layouts[s.layout];
    for (const auto& o : s.plan.openings) {
      open += !o.closed;
      closed += o.closed;
      thick += o.wall_thickness_m > 0;
    }
    for (const auto& room : s.plan.rooms) {
      for (const auto& o : room.obstacles) {
        ++obstacles;
        tall += o.height_m > 1.70;
        low += o.height_m < 1.45;
      }
    }
    for (const auto& b : s.loaded_beacons) {
      arcs360 += b.arc_deg == 360.0;
      arcs180 += b.arc_deg == 180.0;
      tilted += b.tilt_deg != 0.0;
      moved_z += b.z != 1.70;
    }
  }
  for (const char* l : {"rect", "L", "corridor", "row"}) EXPECT_GT(layouts[l], 20) << l;
  EXPECT_GT(open, 30);
  EXPECT_GT(closed, 20);
  EXPECT_GT(thick, 30);
  EXPECT_GT(obstacles, 400);
  EXPECT_GT(tall, 100);
  EXPECT_GT(low, 100);
  EXPECT_GT(arcs360, 20);
  EXPECT_GT(arcs180, 40);
  EXPECT_GT(tilted, 100);
  EXPECT_GT(moved_z, 60);
}

}  // namespace
}  // namespace sappo::test
